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

const nlohmann::json* lookup(const nlohmann::json& doc, const pipeline::SettingRow& row) {
  const std::string key(row.key());
  if (row.section().empty()) return doc.contains(key) ? &doc[key] : nullptr;
  const std::string section(row.section());
  if (!doc.contains(section) || !doc[section].is_object()) return nullptr;
  const nlohmann::json& sec = doc[section];
  return sec.contains(key) ? &sec[key] : nullptr;
}

[[noreturn]] void fail(const std::string& source, std::string_view key, const std::string& what) {
  throw ParseError(source, "key '" + std::string(key) + "': " + what);
}

// A JSON object {"seed": 1, "task": {...}, ...} for pipeline::applySettings.
class JsonSettings final : public pipeline::SettingReader {
 public:
  JsonSettings(const nlohmann::json& doc, const std::string& source) : doc_(doc), source_(source) {}

  bool has(const pipeline::SettingRow& row) const override { return lookup(doc_, row) != nullptr; }

  void read(const pipeline::SettingRow& row, const pipeline::SettingRef& ref) override {
    const std::string what = readValue(*lookup(doc_, row), ref);
    if (!what.empty()) fail(row.path, what);
  }

  [[noreturn]] void fail(std::string_view path, const std::string& what) const override {
    io::fail(source_, path, what);
  }

 private:
  // Reads @p v into @p ref; returns the problem or "".
  static std::string readValue(const nlohmann::json& v, const pipeline::SettingRef& ref) {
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
            if (!v.is_number() || !std::isfinite(v.get<double>())) {
              return "expected a finite number";
            }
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
        ref);
  }

  const nlohmann::json& doc_;
  const std::string& source_;
};

// Unknown sections and keys (io-only keys such as reachability.path are allowed).
void checkKeys(const nlohmann::json& doc, const std::string& source) {
  if (!doc.is_object()) throw ParseError(source, "config: expected an object");
  const auto known = [&](const std::string& path) {
    return path == "reachability.path" || pipeline::findSetting(path) != nullptr;
  };
  for (const auto& [name, value] : doc.items()) {
    if (name == "task" || name == "algorithm" || name == "reachability") {
      if (!value.is_object()) fail(source, name, "expected a mapping");
      for (const auto& item : value.items()) {
        if (!known(name + "." + item.key()))
          fail(source, name + "." + item.key(), "unknown setting");
      }
    } else if (!known(name)) {
      fail(source, name, "unknown setting");
    }
  }
}
}  // namespace

nlohmann::json plannerConfigToJson(const pipeline::PlannerConfig& config) {
  pipeline::PlannerConfig copy = config;
  nlohmann::json doc = nlohmann::json::object();
  for (const pipeline::SettingRow* r : pipeline::allSettings()) {
    const std::string key(r->key());
    if (r->section().empty()) {
      doc[key] = valueJson(r->ref(copy));
    } else {
      doc[std::string(r->section())][key] = valueJson(r->ref(copy));
    }
  }
  return doc;
}

void plannerConfigFromJson(const nlohmann::json& doc, pipeline::PlannerConfig& config,
                           const std::string& source, pipeline::GivenKeys* given) {
  checkKeys(doc, source);
  JsonSettings reader(doc, source);
  pipeline::GivenKeys keys;
  pipeline::applySettings(config, reader, given != nullptr ? *given : keys);
}

}  // namespace placecover::io
