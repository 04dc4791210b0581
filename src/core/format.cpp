#include "placecover/core/format.hpp"

#include <sstream>

namespace placecover {

std::string formatNumber(double v, int precision) {
  std::ostringstream out;
  out.precision(precision);
  out << v;
  return out.str();
}

}  // namespace placecover
