#include "placecover/io/yaml_util.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>

#include "placecover/core/error.hpp"
#include "placecover/core/limits.hpp"
#include "placecover/core/log.hpp"

namespace placecover::io {

namespace {

std::string lineOf(const YAML::Node& n) { return std::to_string(n.Mark().line + 1); }

// Every mapping key a plain scalar and given once, at most limits::kMaxYamlNodes nodes (aliases
// counted at every use). Iterative (the depth is whatever yaml-cpp accepted); only collections
// are queued.
void checkTree(const YAML::Node& root, const std::string& file) {
  std::vector<std::pair<YAML::Node, std::string>> todo{{root, ""}};
  std::uint64_t visited = 1;
  const auto count = [&](std::size_t n) {
    visited += n;
    if (visited > limits::kMaxYamlNodes) {
      throw ParseError(file, "more than " + std::to_string(limits::kMaxYamlNodes) +
                                 " YAML nodes (aliases count at every use; docs/limits.md)");
    }
  };
  const auto queue = [&](const YAML::Node& n, const std::string& path) {
    if (n.IsMap() || n.IsSequence()) todo.emplace_back(n, path);
  };
  while (!todo.empty()) {
    const auto [node, path] = std::move(todo.back());
    todo.pop_back();
    if (node.IsSequence()) {
      count(node.size());
      std::size_t i = 0;
      for (const auto& child : node) queue(child, path + "[" + std::to_string(i++) + "]");
      continue;
    }
    count(2 * node.size());
    std::map<std::string, std::string> lines;  // key -> line of its first use
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) {
        throw ParseError(
            file, limits::printable((path.empty() ? "" : "key '" + path + "': ") + "line " +
                                    lineOf(kv.first) +
                                    ": a complex key (a list, mapping or null) is not allowed; "
                                    "keys must be plain names"));
      }
      const std::string& key = kv.first.Scalar();
      std::string child = path;
      if (!child.empty()) child += '.';
      child += key;
      const auto [it, fresh] = lines.emplace(key, lineOf(kv.first));
      if (!fresh) {
        throw ParseError(file, limits::printable("key '" + child + "' is given twice (lines " +
                                                 it->second + " and " + lineOf(kv.first) + ")"));
      }
      queue(kv.second, child);
    }
  }
}

// Records whether a document holds anything and where its first node is.
class DocumentScan : public YAML::EventHandler {
 public:
  bool content = false;
  YAML::Mark start;
  void OnDocumentStart(const YAML::Mark& /*mark*/) override { content = false; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& /*mark*/, YAML::anchor_t /*anchor*/) override {}
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t /*anchor*/) override { node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t /*anchor*/,
                const std::string& /*value*/) override {
    node(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& /*tag*/,
                       YAML::anchor_t /*anchor*/, YAML::EmitterStyle::value /*style*/) override {
    node(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t /*anchor*/,
                  YAML::EmitterStyle::value /*style*/) override {
    node(mark);
  }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& mark) {
    if (!content) start = mark;
    content = true;
  }
};

// One document only (empty ones after it are fine). Bounded: yaml-cpp 0.7 reports empty
// documents forever after a stray ',' behind a flow mapping ("{a: 1},"), where LoadAll never
// returns. @throws YAML::Exception for malformed YAML.
void checkDocuments(const std::string& text, const std::string& file) {
  constexpr int kMaxDocuments = 1000;
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentScan scan;
  int documents = 0;
  int second_line = -1;
  while (parser.HandleNextDocument(scan)) {
    ++documents;
    if (documents > 1 && scan.content && second_line < 0) second_line = scan.start.line + 1;
    if (documents > kMaxDocuments) {
      throw ParseError(file, "malformed YAML: more than " + std::to_string(kMaxDocuments) +
                                 " documents (a stray character after the document?)");
    }
  }
  if (second_line > 0) {
    throw ParseError(file, "holds " + std::to_string(documents) +
                               " YAML documents (a second one starts at line " +
                               std::to_string(second_line) + "); expected one");
  }
}

}  // namespace

YamlNode YamlNode::loadFile(const std::filesystem::path& file) {
  return loadText(limits::readInputFile(file, limits::kMaxTextFileBytes), file.string());
}

YamlNode YamlNode::loadText(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    checkDocuments(text, file);
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ParseError(file, limits::printable("malformed YAML at line " +
                                             std::to_string(e.mark.line + 1) + ": " + e.msg));
  }
  if (!root || root.IsNull()) throw ParseError(file, "file is empty");
  if (!root.IsMap()) throw ParseError(file, "top level must be a mapping of keys");
  checkTree(root, file);
  return {root, file, ""};
}

void YamlNode::fail(const std::string& what) const {
  throw ParseError(
      file_, limits::printable((path_.empty() ? std::string() : "key '" + path_ + "': ") + what));
}

void YamlNode::warn(const std::string& what) const {
  log::warn(file_ + ": " +
            limits::printable((path_.empty() ? std::string() : "key '" + path_ + "': ") + what));
}

void YamlNode::warnIfDegrees(double value_rad) const {
  if (std::abs(value_rad) <= 2.0 * std::numbers::pi + 1e-9) return;
  std::ostringstream v;
  v << value_rad;
  warn("angle " + v.str() +
       " is above 2 pi in magnitude and looks like degrees (angles are in "
       "radians)");
}

Eigen::Vector3d YamlNode::getRpy(const std::string& key) const {
  if (!has(key)) return Eigen::Vector3d::Zero();
  const YamlNode n = (*this)[key];
  Eigen::Vector3d rpy = n.asVector3();
  for (int i = 0; i < 3; ++i) {
    if (std::abs(rpy[i]) > 2.0 * std::numbers::pi + 1e-9) {
      n.warnIfDegrees(rpy[i]);
      break;
    }
  }
  return rpy;
}

bool YamlNode::has(const std::string& key) const {
  return node_.IsMap() && node_[key] && !node_[key].IsNull();
}

YamlNode YamlNode::operator[](const std::string& key) const {
  const std::string child = path_.empty() ? key : path_ + "." + key;
  if (!node_.IsMap()) fail("expected a mapping");
  if (!node_[key]) {
    throw ParseError(file_, limits::printable("missing required key '" + child + "'"));
  }
  return {node_[key], file_, child};
}

void YamlNode::allowOnly(const std::vector<std::string>& allowed) const {
  if (!node_.IsMap()) fail("expected a mapping");
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) fail("a complex key (a list, mapping or null) is not allowed");
    const std::string& key = kv.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      throw ParseError(file_, limits::printable("unknown key '" +
                                                (path_.empty() ? key : path_ + "." + key) + "'"));
    }
  }
}

void YamlNode::allowOnly(std::initializer_list<const char*> allowed) const {
  if (!node_.IsMap()) fail("expected a mapping");
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) fail("a complex key (a list, mapping or null) is not allowed");
    const std::string& key = kv.first.Scalar();
    bool ok = false;
    for (const char* a : allowed) ok = ok || key == a;
    if (!ok) {
      throw ParseError(file_, limits::printable("unknown key '" +
                                                (path_.empty() ? key : path_ + "." + key) + "'"));
    }
  }
}

YamlNode YamlNode::at(std::size_t i) const {
  if (!node_.IsSequence()) fail("expected a list");
  return {node_[i], file_, path_ + "[" + std::to_string(i) + "]"};
}

std::vector<std::string> YamlNode::keys() const {
  if (!node_.IsMap()) fail("expected a mapping");
  std::vector<std::string> out;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) fail("a complex key (a list, mapping or null) is not allowed");
    out.push_back(kv.first.Scalar());
  }
  return out;
}

double YamlNode::asDouble() const {
  if (!node_.IsScalar()) fail("expected a number");
  double v = 0;
  if (!YAML::convert<double>::decode(node_, v)) {
    fail("expected a number, got '" + node_.Scalar() + "'");
  }
  if (!std::isfinite(v)) fail("expected a finite number, got '" + node_.Scalar() + "'");
  return v;
}

int YamlNode::asInt() const {
  if (!node_.IsScalar()) fail("expected an integer");
  int v = 0;
  if (!YAML::convert<int>::decode(node_, v)) {
    fail("expected an integer, got '" + node_.Scalar() + "'");
  }
  return v;
}

std::uint64_t YamlNode::asUint64() const {
  if (!node_.IsScalar()) fail("expected a non-negative integer");
  std::uint64_t v = 0;
  if (!YAML::convert<std::uint64_t>::decode(node_, v) || node_.Scalar().front() == '-') {
    fail("expected a non-negative integer, got '" + node_.Scalar() + "'");
  }
  return v;
}

bool YamlNode::asBool() const {
  bool v = false;
  if (!node_.IsScalar() || !YAML::convert<bool>::decode(node_, v)) fail("expected true or false");
  return v;
}

std::string YamlNode::asString() const {
  if (!node_.IsScalar()) fail("expected a string");
  return node_.Scalar();
}

std::vector<std::string> YamlNode::asStringList() const {
  if (!node_.IsSequence()) fail("expected a list of strings");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < node_.size(); ++i) out.push_back(at(i).asString());
  return out;
}

Eigen::Vector3d YamlNode::asVector3() const {
  if (!node_.IsSequence() || node_.size() != 3) fail("expected a list of 3 numbers");
  return {at(0).asDouble(), at(1).asDouble(), at(2).asDouble()};
}

Eigen::Vector2d YamlNode::asVector2() const {
  if (!node_.IsSequence() || node_.size() != 2) fail("expected a list of 2 numbers");
  return {at(0).asDouble(), at(1).asDouble()};
}

double YamlNode::getDouble(const std::string& key, double fallback) const {
  return has(key) ? (*this)[key].asDouble() : fallback;
}
int YamlNode::getInt(const std::string& key, int fallback) const {
  return has(key) ? (*this)[key].asInt() : fallback;
}
bool YamlNode::getBool(const std::string& key, bool fallback) const {
  return has(key) ? (*this)[key].asBool() : fallback;
}
std::string YamlNode::getString(const std::string& key, const std::string& fallback) const {
  return has(key) ? (*this)[key].asString() : fallback;
}
Eigen::Vector3d YamlNode::getVector3(const std::string& key,
                                     const Eigen::Vector3d& fallback) const {
  return has(key) ? (*this)[key].asVector3() : fallback;
}

std::filesystem::path YamlNode::dir() const {
  return std::filesystem::absolute(std::filesystem::path(file_)).parent_path();
}

}  // namespace placecover::io
