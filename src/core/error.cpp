#include "placecover/core/error.hpp"

namespace placecover {

ParseError::ParseError(const std::string& file, const std::string& what)
    : Error(file + ": " + what), file_(file) {}

}  // namespace placecover
