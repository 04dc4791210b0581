// The Python module's settings dicts: a dict's values as settings for pipeline::applySettings
// (Python types to C++ types; keys, modes, ranges and rules are the settings table's), the
// resolved settings as a dict, and pc.settings() (the rows). Reference: docs/python.md.

#include <utility>

#include "bindings.hpp"
#include "placecover/core/error.hpp"
#include "placecover/pipeline/registry.hpp"
#include "placecover/pipeline/settings.hpp"

namespace placecover::python {

namespace {

std::string typeName(const py::handle& v) {
  return py::str(py::type::handle_of(v).attr("__name__")).cast<std::string>();
}

bool isBool(const py::handle& v) {
  return PyBool_Check(v.ptr()) || typeName(v) == "bool_";  // numpy.bool_ too
}

// The (dotted key, value) pairs of a nested or flat dict.
void flatten(const py::handle& obj, const std::string& prefix,
             std::vector<std::pair<std::string, py::handle>>& out) {
  if (!py::isinstance<py::dict>(obj)) {
    throw InvalidArgument("config: expected a dict" +
                          (prefix.empty() ? std::string() : " at '" + prefix + "'") + ", got " +
                          typeName(obj));
  }
  for (const auto& [k, v] : py::reinterpret_borrow<py::dict>(obj)) {
    if (!py::isinstance<py::str>(k)) {
      throw InvalidArgument("config: keys must be strings, got " + typeName(k));
    }
    const std::string key = prefix + k.cast<std::string>();
    if (py::isinstance<py::dict>(v)) {
      flatten(v, key + ".", out);
    } else {
      out.emplace_back(key, v);
    }
  }
}

// A dict (nested by section or with dotted keys) for pipeline::applySettings.
class DictSettings final : public pipeline::SettingReader {
 public:
  explicit DictSettings(const py::handle& dict) {
    flatten(dict, "", pairs_);
    for (const auto& [path, value] : pairs_) {
      if (pipeline::findSetting(path) == nullptr) {
        throw InvalidArgument("config: " + pipeline::unknownSetting(path) +
                              " (pc.settings() lists every setting)");
      }
    }
  }

  bool has(const pipeline::SettingRow& row) const override { return value(row) != nullptr; }

  void read(const pipeline::SettingRow& row, const pipeline::SettingRef& ref) override {
    const py::handle v = *value(row);
    const auto expected = [&](const char* what) {
      fail(row.path, std::string("expected ") + what + ", got " + typeName(v));
    };
    if (auto* const* i = std::get_if<int*>(&ref)) {
      const long long n = integer(row, v);
      if (n < std::numeric_limits<int>::min() || n > std::numeric_limits<int>::max()) {
        fail(row.path, "out of range");
      }
      **i = static_cast<int>(n);
    } else if (auto* const* u = std::get_if<std::uint64_t*>(&ref)) {
      if (isBool(v) || !PyIndex_Check(v.ptr())) expected("a non-negative integer");
      const py::int_ number(py::reinterpret_borrow<py::object>(v));
      const unsigned long long n = PyLong_AsUnsignedLongLong(number.ptr());
      if (PyErr_Occurred() != nullptr) {
        PyErr_Clear();
        fail(row.path, "expected a non-negative integer, got " + py::repr(v).cast<std::string>());
      }
      **u = n;
    } else if (auto* const* d = std::get_if<double*>(&ref)) {
      if (isBool(v) || py::isinstance<py::str>(v) ||
          !(PyFloat_Check(v.ptr()) || PyIndex_Check(v.ptr()) || py::hasattr(v, "__float__"))) {
        expected("a number");
      }
      **d = py::float_(py::reinterpret_borrow<py::object>(v)).cast<double>();
    } else if (auto* const* b = std::get_if<bool*>(&ref)) {
      if (!isBool(v)) expected("True or False");
      **b = PyObject_IsTrue(v.ptr()) == 1;
    } else if (auto* const* str = std::get_if<std::string*>(&ref)) {
      if (!py::isinstance<py::str>(v)) expected("a string");
      **str = v.cast<std::string>();
    } else if (auto* const* list = std::get_if<pipeline::NameList*>(&ref)) {
      if (v.is_none()) {
        (*list)->reset();
        return;
      }
      if (py::isinstance<py::str>(v) || !py::isinstance<py::sequence>(v)) {
        expected("a list of strings or None");
      }
      std::vector<std::string> names;
      for (const py::handle e : py::reinterpret_borrow<py::sequence>(v)) {
        if (!py::isinstance<py::str>(e)) expected("a list of strings or None");
        names.push_back(e.cast<std::string>());
      }
      **list = std::move(names);
    }
  }

  [[noreturn]] void fail(std::string_view path, const std::string& what) const override {
    throw InvalidArgument("config: " + std::string(path) + ": " + what);
  }

 private:
  const py::handle* value(const pipeline::SettingRow& row) const {
    for (const auto& [path, v] : pairs_) {
      if (path == row.path) return &v;
    }
    return nullptr;
  }

  long long integer(const pipeline::SettingRow& row, const py::handle& v) const {
    if (isBool(v) || !PyIndex_Check(v.ptr())) {
      fail(row.path, "expected an integer, got " + typeName(v));
    }
    const py::int_ i(py::reinterpret_borrow<py::object>(v));
    int overflow = 0;
    const long long n = PyLong_AsLongLongAndOverflow(i.ptr(), &overflow);
    if (overflow != 0) fail(row.path, "integer out of range");
    return n;
  }

  std::vector<std::pair<std::string, py::handle>> pairs_;
};

}  // namespace

py::dict configToDict(pipeline::PlannerConfig config) {
  py::dict out;
  for (const pipeline::SettingRow* r : pipeline::allSettings()) {
    py::object value;
    std::visit([&](auto* p) { value = py::cast(*p); }, r->ref(config));
    const py::str key(std::string(r->key()));
    if (r->section().empty()) {
      out[key] = value;
      continue;
    }
    const py::str section(std::string(r->section()));
    if (!out.contains(section)) out[section] = py::dict();
    out[section][key] = value;
  }
  return out;
}

pipeline::PlannerConfig configFromDict(pipeline::PlannerConfig c, const py::handle& dict,
                                       pipeline::GivenKeys* given) {
  if (dict.is_none()) {
    pipeline::validateConfig(c);
    return c;
  }
  DictSettings reader(dict);
  pipeline::GivenKeys keys;
  pipeline::applySettings(c, reader, given != nullptr ? *given : keys);
  return c;
}

py::list settingsTable() {
  pipeline::PlannerConfig defaults;
  py::list out;
  const char* types[] = {"int", "int", "float", "bool", "str", "list[str] | None"};
  for (const pipeline::SettingRow* r : pipeline::allSettings()) {
    const pipeline::SettingRef ref = r->ref(defaults);
    py::dict row;
    row["path"] = std::string(r->path);
    row["section"] = std::string(r->section());
    row["key"] = std::string(r->key());
    row["type"] = types[ref.index()];
    row["unit"] = std::string(r->unit);
    row["doc"] = std::string(r->doc);
    std::visit([&](auto* p) { row["default"] = *p; }, ref);
    row["min"] = r->range.min;
    row["max"] = r->range.max;
    row["choices"] = pipeline::allowedNames(*r);
    out.append(row);
  }
  return out;
}

}  // namespace placecover::python
