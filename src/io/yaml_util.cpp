#include "placecover/io/yaml_util.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>

#include "placecover/core/error.hpp"
#include "placecover/core/limits.hpp"
#include "placecover/core/log.hpp"

namespace placecover::io {

namespace {

std::string lineOf(const YAML::Node& n) { return std::to_string(n.Mark().line + 1); }

// Every mapping key a plain scalar and given once. Iterative, one frame per open collection (the
// depth is whatever yaml-cpp accepted): memory grows with the depth, not with the node count, and
// a key path is spelt out only for a message. Runs after checkDocuments, which bounded the
// expanded node count and refused cycles (recursive aliases), so the walk ends.
void checkTree(const YAML::Node& root, const std::string& file) {
  struct Frame {
    YAML::Node node;
    YAML::const_iterator it;
    std::string label;                         // ".key" or "[i]" ("" for the root)
    std::size_t index = 0;                     // sequences: the next child's index
    std::map<std::string, std::string> lines;  // mappings: key -> line of its first use
  };
  std::vector<Frame> open;
  const auto path = [&](const std::string& last) {
    std::string p;
    for (const auto& f : open) p += f.label;
    p += last;
    return p.empty() || p.front() != '.' ? p : p.substr(1);
  };
  const auto enter = [&](const YAML::Node& n, std::string label) {
    if (n.IsMap() || n.IsSequence()) open.push_back({n, n.begin(), std::move(label), 0, {}});
  };
  enter(root, "");
  while (!open.empty()) {
    Frame& f = open.back();
    if (f.it == f.node.end()) {
      open.pop_back();
      continue;
    }
    const auto kv = *f.it;
    ++f.it;
    if (f.node.IsSequence()) {
      enter(kv, "[" + std::to_string(f.index++) + "]");  // f is invalid from here on
      continue;
    }
    if (!kv.first.IsScalar()) {
      const std::string where = path("");
      throw ParseError(
          file, limits::printable((where.empty() ? "" : "key '" + where + "': ") + "line " +
                                  lineOf(kv.first) +
                                  ": a complex key (a list, mapping or null) is not allowed; "
                                  "keys must be plain names"));
    }
    const std::string& key = kv.first.Scalar();
    const auto [it, fresh] = f.lines.emplace(key, lineOf(kv.first));
    if (!fresh) {
      throw ParseError(file,
                       limits::printable("key '" + path("." + key) + "' is given twice (lines " +
                                         it->second + " and " + lineOf(kv.first) + ")"));
    }
    enter(kv.second, "." + key);  // f is invalid from here on
  }
}

// Records whether a document holds anything and where its first node is; counts its nodes with
// every alias expanded (an alias adds its anchor's count, saturating above the limit) and notes
// the first alias inside the collection it names, which yaml-cpp would turn into a cycle.
class DocumentScan : public YAML::EventHandler {
 public:
  bool content = false;
  YAML::Mark start;
  std::uint64_t nodes = 0;              // of this document, at most limits::kMaxYamlNodes + 1
  std::uint64_t distinct = 0;           // nodes yaml-cpp builds (an alias shares its anchor's)
  std::optional<YAML::Mark> recursion;  // the first recursive alias

  void OnDocumentStart(const YAML::Mark& /*mark*/) override {
    content = false;
    nodes = 0;
    distinct = 0;
    recursion.reset();
    open_.clear();
    count_.clear();
    is_open_.clear();
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { leaf(mark, anchor); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    node(mark);
    if (anchor < is_open_.size() && is_open_[anchor]) {
      if (!recursion) recursion = mark;
      return;
    }
    add(anchor < count_.size() ? count_[anchor] : 1);
  }
  void OnScalar(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t anchor,
                const std::string& /*value*/) override {
    leaf(mark, anchor);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value /*style*/) override {
    begin(mark, anchor);
  }
  void OnSequenceEnd() override { end(); }
  void OnMapStart(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value /*style*/) override {
    begin(mark, anchor);
  }
  void OnMapEnd() override { end(); }

 private:
  struct Open {
    YAML::anchor_t anchor;
    std::uint64_t nodes;
  };
  std::vector<Open> open_;            // the collections not ended yet, outermost first
  std::vector<std::uint64_t> count_;  // anchor -> nodes of the node it names
  std::vector<bool> is_open_;         // anchor -> its collection has not ended yet

  void node(const YAML::Mark& mark) {
    if (!content) start = mark;
    content = true;
  }
  static std::uint64_t sum(std::uint64_t a, std::uint64_t b) {
    constexpr std::uint64_t kCap = limits::kMaxYamlNodes + 1;
    return std::min(std::min(a, kCap) + std::min(b, kCap), kCap);
  }
  void add(std::uint64_t n) {
    std::uint64_t& to = open_.empty() ? nodes : open_.back().nodes;
    to = sum(to, n);
  }
  void name(YAML::anchor_t anchor, std::uint64_t n, bool still_open) {
    if (anchor == YAML::NullAnchor) return;
    if (anchor >= count_.size()) {
      count_.resize(anchor + 1, 1);
      is_open_.resize(anchor + 1, false);
    }
    count_[anchor] = n;
    is_open_[anchor] = still_open;
  }
  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor) {
    node(mark);
    ++distinct;
    name(anchor, 1, false);
    add(1);
  }
  void begin(const YAML::Mark& mark, YAML::anchor_t anchor) {
    node(mark);
    ++distinct;
    name(anchor, 1, true);
    open_.push_back({anchor, 1});
  }
  void end() {
    if (open_.empty()) return;
    const Open done = open_.back();
    open_.pop_back();
    name(done.anchor, done.nodes, false);
    add(done.nodes);
  }
};

// Memory of one node of a loaded yaml-cpp 0.7 tree (measured with the CLI: 470-530 bytes per
// node for 4 M scalars in block lists, flow lists and mappings; rounded up).
constexpr double kYamlNodeBytes = 550.0;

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
    if (scan.recursion) {
      throw ParseError(file, "line " + std::to_string(scan.recursion->line + 1) +
                                 ": an alias inside the collection it names (a recursive alias)");
    }
    if (scan.nodes > limits::kMaxYamlNodes) {
      throw ParseError(file, "more than " + std::to_string(limits::kMaxYamlNodes) +
                                 " YAML nodes (aliases count at every use; docs/limits.md)");
    }
    limits::checkMemory(static_cast<double>(scan.distinct) * kYamlNodeBytes, file,
                        "the YAML tree of " + std::to_string(scan.distinct) + " nodes");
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
  // yaml-cpp reads UTF-16 and UTF-32 too, but the text is kept (solution.json records it) and
  // its strings name things in UTF-8 output: one encoding, checked first.
  limits::checkUtf8(text, file);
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
  Eigen::Vector3d rpy = n.asVector3In(kAngleRange);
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

namespace {
// "12", "0.25", "1e+300": the shortest text that reads back as the value (6 significant digits).
std::string numberText(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}
}  // namespace

double YamlNode::asDoubleIn(const NumberRange& r) const {
  const double v = asDouble();
  if (!r.contains(v)) {
    const std::string unit = *r.unit != '\0' ? std::string(r.unit) + "; " : std::string();
    fail("must be in " + std::string(r.lo_open ? "(" : "[") + numberText(r.lo) + ", " +
         numberText(r.hi) + "] (" + unit + "docs/limits.md), got " + numberText(v));
  }
  return v;
}

Eigen::Vector3d YamlNode::asVector3In(const NumberRange& r) const {
  if (!node_.IsSequence() || node_.size() != 3) fail("expected a list of 3 numbers");
  return {at(0).asDoubleIn(r), at(1).asDoubleIn(r), at(2).asDoubleIn(r)};
}

Eigen::Vector2d YamlNode::asVector2In(const NumberRange& r) const {
  if (!node_.IsSequence() || node_.size() != 2) fail("expected a list of 2 numbers");
  return {at(0).asDoubleIn(r), at(1).asDoubleIn(r)};
}

double YamlNode::getDoubleIn(const std::string& key, double fallback, const NumberRange& r) const {
  return has(key) ? (*this)[key].asDoubleIn(r) : fallback;
}

Eigen::Vector3d YamlNode::getVector3In(const std::string& key, const Eigen::Vector3d& fallback,
                                       const NumberRange& r) const {
  return has(key) ? (*this)[key].asVector3In(r) : fallback;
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
