#include "plan_list.hpp"

#include <cmath>
#include <sstream>

#include "placecover/pipeline/registry.hpp"
#include "placecover/pipeline/settings.hpp"

namespace placecover::app {

namespace {
std::string range(const pipeline::SettingInfo& info, const pipeline::Setting& s) {
  const auto names = pipeline::allowedNames(info);
  if (!names.empty()) {
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : " | ") + n;
    return out;
  }
  if (std::holds_alternative<bool*>(s.ref) || std::holds_alternative<std::string*>(s.ref) ||
      std::holds_alternative<pipeline::NameList*>(s.ref)) {
    return "";
  }
  const bool lo = std::isfinite(info.min);
  const bool hi = std::isfinite(info.max);
  std::ostringstream out;
  if (lo && hi) {
    out << (info.min_open ? "(" : "[") << info.min << ", " << info.max
        << (info.max_open ? ")" : "]");
  } else if (lo) {
    out << (info.min_open ? "> " : ">= ") << info.min;
  } else if (hi) {
    out << (info.max_open ? "< " : "<= ") << info.max;
  }
  return out.str();
}
}  // namespace

std::string planListing() {
  std::ostringstream out;
  out << "strategies (scenario key algorithm.<kind>):\n";
  std::string_view kind;
  for (const pipeline::StrategyInfo& s : pipeline::strategies()) {
    if (s.kind != kind) {
      kind = s.kind;
      out << "  " << kind << ":\n";
    }
    out << "    " << s.name << std::string(s.name.size() < 14 ? 14 - s.name.size() : 1, ' ')
        << s.description << "\n";
  }
  pipeline::PlannerConfig best;
  pipeline::PlannerConfig paper;
  pipeline::applyMode(paper, "paper");
  const auto paper_settings = pipeline::settingsOf(paper);
  const auto best_settings = pipeline::settingsOf(best);
  out << "\nsettings (key [unit]: best default / paper default; allowed; meaning):\n";
  for (std::size_t i = 0; i < best_settings.size(); ++i) {
    const pipeline::Setting& s = best_settings[i];
    out << "  " << s.path();
    if (!s.info->unit.empty()) out << " [" << s.info->unit << "]";
    const std::string b = pipeline::valueText(s);
    const std::string p = pipeline::valueText(paper_settings[i]);
    out << ": " << b;
    if (p != b) out << " / " << p;
    const std::string allowed = range(*s.info, s);
    if (!allowed.empty()) out << "; " << allowed;
    out << "; " << s.info->doc << "\n";
  }
  return out.str();
}

}  // namespace placecover::app
