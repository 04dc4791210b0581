#include "plan_list.hpp"

#include <sstream>

#include "placecover/pipeline/registry.hpp"
#include "placecover/pipeline/settings.hpp"

namespace placecover::app {

namespace {
// "  key [unit]: best default / paper default; allowed; meaning".
void printRow(std::ostringstream& out, const pipeline::SettingRow& r, const char* indent) {
  out << indent << r.path;
  if (!r.unit.empty()) out << " [" << r.unit << "]";
  const std::string b = pipeline::valueText(r.best);
  const std::string p = pipeline::valueText(r.paper);
  out << ": " << b;
  if (p != b) out << " / " << p;
  const std::string allowed = pipeline::rangeText(r);
  if (!allowed.empty()) out << "; " << allowed;
  out << "; " << r.doc << "\n";
}
}  // namespace

std::string planListing() {
  std::ostringstream out;
  out << "strategies (scenario key algorithm.<kind>; indented: the settings a strategy "
         "declares):\n";
  std::string_view kind;
  for (const pipeline::StrategyInfo& s : pipeline::strategies()) {
    if (s.kind != kind) {
      kind = s.kind;
      out << "  " << kind << ":\n";
    }
    out << "    " << s.name << std::string(s.name.size() < 14 ? 14 - s.name.size() : 1, ' ')
        << s.description << "\n";
    for (const pipeline::SettingRow& r : s.settings) printRow(out, r, "      ");
  }
  out << "\nsettings (key [unit]: best default / paper default; allowed; meaning):\n";
  for (const pipeline::SettingRow& r : pipeline::coreSettings()) printRow(out, r, "  ");
  return out.str();
}

}  // namespace placecover::app
