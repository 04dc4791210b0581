#include "placecover/io/config_json.hpp"

#include <cmath>

#include "placecover/core/error.hpp"
#include "placecover/pipeline/settings.hpp"

namespace placecover::io {

namespace {
nlohmann::json valueJson(const pipeline::SettingRef& ref) {
  return std::visit(
      [](auto* p) {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, pipeline::NameList>) {
          return *p ? nlohmann::json(**p) : nlohmann::json(nullptr);
        } else {
          return nlohmann::json(*p);
        }
      },
      ref);
}

// Reads @p v into @p ref; returns the problem or "".
std::string readValue(const nlohmann::json& v, const pipeline::Setting& s) {
  return std::visit(
      [&](auto* p) -> std::string {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, std::string>) {
          if (!v.is_string()) return "expected a name";
          *p = v.get<std::string>();
        } else if constexpr (std::is_same_v<T, bool>) {
          if (!v.is_boolean()) return "expected true or false";
          *p = v.get<bool>();
        } else if constexpr (std::is_same_v<T, double>) {
          if (!v.is_number() || !std::isfinite(v.get<double>())) return "expected a finite number";
          *p = v.get<double>();
        } else if constexpr (std::is_same_v<T, pipeline::NameList>) {
          if (v.is_null()) {
            p->reset();
            return "";
          }
          if (!v.is_array()) return "expected a list of names or null";
          std::vector<std::string> names;
          for (const auto& e : v) {
            if (!e.is_string()) return "expected a list of names or null";
            names.push_back(e.get<std::string>());
          }
          *p = std::move(names);
        } else if constexpr (std::is_same_v<T, int>) {
          if (!v.is_number_integer() || v.get<std::int64_t>() < std::numeric_limits<int>::min() ||
              v.get<std::int64_t>() > std::numeric_limits<int>::max()) {
            return "expected an integer";
          }
          *p = v.get<int>();
        } else {
          if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<std::int64_t>() >= 0)) {
            return "expected an integer >= 0";
          }
          *p = v.get<std::uint64_t>();
        }
        return "";
      },
      s.ref);
}

const nlohmann::json* lookup(const nlohmann::json& doc, const pipeline::Setting& s) {
  const std::string key(s.info->key);
  if (s.info->section.empty()) return doc.contains(key) ? &doc[key] : nullptr;
  const std::string section(s.info->section);
  if (!doc.contains(section) || !doc[section].is_object()) return nullptr;
  const nlohmann::json& sec = doc[section];
  return sec.contains(key) ? &sec[key] : nullptr;
}

[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& what) {
  throw ParseError(source, "key '" + key + "': " + what);
}

// Unknown sections and keys (io-only keys such as reachability.path are allowed).
void checkKeys(const nlohmann::json& doc, pipeline::PlannerConfig& probe,
               const std::string& source) {
  if (!doc.is_object()) throw ParseError(source, "config: expected an object");
  const auto settings = pipeline::settingsOf(probe);
  const auto known = [&](const std::string& section, const std::string& key) {
    if (section == "reachability" && key == "path") return true;
    for (const auto& s : settings) {
      if (s.info->section == section && s.info->key == key) return true;
    }
    return false;
  };
  for (const auto& [name, value] : doc.items()) {
    if (name == "task" || name == "algorithm" || name == "reachability") {
      if (!value.is_object()) fail(source, name, "expected a mapping");
      for (const auto& item : value.items()) {
        if (!known(name, item.key())) fail(source, name + "." + item.key(), "unknown setting");
      }
    } else if (!known("", name)) {
      fail(source, name, "unknown setting");
    }
  }
}
}  // namespace

nlohmann::json plannerConfigToJson(const pipeline::PlannerConfig& config) {
  pipeline::PlannerConfig copy = config;
  nlohmann::json doc = nlohmann::json::object();
  for (const pipeline::Setting& s : pipeline::settingsOf(copy)) {
    const std::string key(s.info->key);
    if (s.info->section.empty()) {
      doc[key] = valueJson(s.ref);
    } else {
      doc[std::string(s.info->section)][key] = valueJson(s.ref);
    }
  }
  return doc;
}

void plannerConfigFromJson(const nlohmann::json& doc, pipeline::PlannerConfig& config,
                           const std::string& source) {
  checkKeys(doc, config, source);
  if (doc.contains("algorithm") && doc["algorithm"].contains("mode")) {
    const nlohmann::json& mode = doc["algorithm"]["mode"];
    if (!mode.is_string() || (mode != "paper" && mode != "best")) {
      fail(source, "algorithm.mode", "expected paper or best");
    }
    const bool keep_clearance = doc.contains("task") && doc["task"].contains("clearance");
    pipeline::applyMode(config, mode.get<std::string>(), keep_clearance);
  }
  for (const pipeline::Setting& s : pipeline::settingsOf(config)) {
    if (const nlohmann::json* v = lookup(doc, s)) {
      const std::string what = readValue(*v, s);
      if (!what.empty()) fail(source, s.path(), what);
    }
  }
  const pipeline::ConfigProblem p = pipeline::checkConfig(config);
  if (!p.key.empty()) fail(source, p.key, p.what);
}

}  // namespace placecover::io
