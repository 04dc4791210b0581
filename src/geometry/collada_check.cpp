#include "collada_check.hpp"

#include <algorithm>
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <pugixml.hpp>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "placecover/core/error.hpp"

namespace placecover::geometry::detail {

namespace {

// Nodes as assimp reads them: by name, whatever their type (a <?p ...?> instruction counts as a
// <p> for assimp, which compares child names only).
using Node = pugi::xml_node;

constexpr std::uint64_t kUnbounded = std::numeric_limits<std::uint64_t>::max();

// pugixml parses any depth without recursion, but the checks below and assimp's reader recurse:
// 200 000 nested <node>s (a 2.6 MB file) overflowed the stack of a first version of this check.
// tinyxml2, which read the file before, refused more than 100 levels, so no file that loaded
// before is refused by this.
constexpr std::size_t kMaxDepth = 100;

std::uint64_t lineAt(const std::string& xml, std::ptrdiff_t offset) {
  const auto end = xml.begin() + std::clamp<std::ptrdiff_t>(offset, 0, std::ssize(xml));
  return 1 + static_cast<std::uint64_t>(std::count(xml.begin(), end, '\n'));
}

/// Refuses a document whose elements nest deeper than kMaxDepth (an iterative walk).
void checkDepth(const pugi::xml_document& doc, const std::string& xml, const std::string& file) {
  std::size_t depth = 1;
  for (pugi::xml_node n = doc.first_child(); n;) {
    if (const pugi::xml_node child = n.first_child()) {
      if (++depth > kMaxDepth && child.type() == pugi::node_element) {
        throw ParseError(file, "Collada <" + std::string(child.name()) + "> at line " +
                                   std::to_string(lineAt(xml, child.offset_debug())) +
                                   ": elements nested deeper than " + std::to_string(kMaxDepth) +
                                   " levels");
      }
      n = child;
      continue;
    }
    while (n && !n.next_sibling()) {
      n = n.parent();
      --depth;
    }
    if (n) n = n.next_sibling();
  }
}

class ColladaChecker {
 public:
  ColladaChecker(const std::string& xml, std::string file)
      : xml_(xml), file_(std::move(file)), bytes_(xml.size()) {}

  void checkDocument(const Node& collada) {
    index(collada);
    checkAll(collada);
  }

 private:
  static bool isPrimitive(std::string_view name) {
    return name == "triangles" || name == "polylist" || name == "polygons" || name == "lines" ||
           name == "linestrips" || name == "trifans" || name == "tristrips";
  }

  void index(const Node& e) {
    if (const auto id = e.attribute("id"); id) ids_.emplace(id.value(), e);
    for (const Node& child : e.children()) index(child);
  }

  void checkAll(const Node& e) {
    const std::string_view name = e.name();
    if (name == "float_array" || name == "int_array" || name == "bool_array" ||
        name == "Name_array" || name == "IDREF_array") {
      checkArray(e);
    } else if (name == "accessor") {
      checkAccessor(e);
    } else if (isPrimitive(name)) {
      checkPrimitive(e);
    }
    for (const Node& child : e.children()) checkAll(child);
  }

  /// The line of @p e's name in the file (pugixml keeps the offset of every parsed node).
  std::uint64_t lineOf(const Node& e) const {
    const std::ptrdiff_t offset = e.offset_debug();
    return offset < 0 ? 0 : lineAt(xml_, offset);
  }

  [[noreturn]] void fail(const Node& e, const std::string& what) const {
    throw ParseError(file_, "Collada <" + std::string(e.name()) + "> at line " +
                                std::to_string(lineOf(e)) + ": " + what);
  }

  std::uint64_t count(const Node& e, const char* attribute) const {
    const auto a = e.attribute(attribute);
    if (!a) fail(e, std::string("no '") + attribute + "' attribute");
    const char* text = a.value();
    const auto value = number(text);
    if (!value) fail(e, std::string("'") + attribute + "' is not a non-negative integer");
    // Each counted item takes at least one byte of the file: more is a corrupt header (and
    // products such as 3 x count could wrap).
    if (*value > bytes_) {
      fail(e, std::string("'") + attribute + "' of " + text + " is more than the file's " +
                  std::to_string(bytes_) + " bytes can hold");
    }
    return *value;
  }

  static std::optional<std::uint64_t> number(std::string_view s) {
    std::uint64_t v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
    return v;
  }

  /// Calls @p f(token, position) for each whitespace-separated token of @p e's text; returns how
  /// many there are (no copy of the text: a <p> list may hold most of a large file).
  template <class F>
  static std::uint64_t forEachToken(const Node& e, F&& f) {
    // assimp reads the text of a node as text() does: its first PCDATA or CDATA child.
    const std::string_view s(e.text().get());
    std::uint64_t n = 0;
    std::size_t i = 0;
    while (i < s.size()) {
      while (i < s.size() && isSpace(s[i])) ++i;
      std::size_t j = i;
      while (j < s.size() && !isSpace(s[j])) ++j;
      if (j > i) f(s.substr(i, j - i), n++);
      i = j;
    }
    return n;
  }
  static std::uint64_t tokenCount(const Node& e) {
    return forEachToken(e, [](std::string_view, std::uint64_t) {});
  }

  static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

  /// Arrays hold exactly 'count' values (assimp reserves 'count' before it reads them).
  void checkArray(const Node& e) const {
    const std::uint64_t n = count(e, "count");
    const std::uint64_t got = tokenCount(e);
    if (got != n) {
      fail(e,
           "count=\"" + std::to_string(n) + "\" but it holds " + std::to_string(got) + " values");
    }
  }

  /// An accessor reads count x stride values from offset on: they must lie in its array.
  void checkAccessor(const Node& e) const {
    const std::uint64_t n = count(e, "count");
    const std::uint64_t stride = e.attribute("stride") ? count(e, "stride") : 1;
    const std::uint64_t offset = e.attribute("offset") ? count(e, "offset") : 0;
    const Node array = resolve(e, "source");
    if (!array) return;  // another file's array: assimp resolves (or refuses) it
    const std::uint64_t size = count(array, "count");
    const bool fits = n == 0 || (stride > 0 && offset <= size && n <= (size - offset) / stride);
    if (!fits) {
      fail(e, "count=\"" + std::to_string(n) + "\" stride=\"" + std::to_string(stride) +
                  "\" offset=\"" + std::to_string(offset) + "\" reads past its array of " +
                  std::to_string(size) + " values");
    }
  }

  /// The element a "#id" attribute names; a null node for a reference into another file.
  Node resolve(const Node& e, const char* attribute) const {
    const auto a = e.attribute(attribute);
    if (!a) fail(e, std::string("no '") + attribute + "' attribute");
    const char* ref = a.value();
    const std::string_view s(ref);
    if (s.empty() || s.front() != '#') return {};
    const auto it = ids_.find(std::string(s.substr(1)));
    if (it == ids_.end()) fail(e, std::string("'") + attribute + "' names no element: " + ref);
    return it->second;
  }

  /// How many elements an index into the <source> or <vertices> @p target may address; nullopt
  /// when that is not known here (an external reference, a source without accessor).
  std::optional<std::uint64_t> addressable(const Node& input, const Node& target) const {
    if (!target) return std::nullopt;
    const std::string_view name = target.name();
    if (name == "vertices") {
      // One index addresses every input of <vertices> at once: the smallest of them bounds it.
      std::optional<std::uint64_t> least;
      for (const Node& in : target.children("input")) {
        const auto n = addressable(in, resolve(in, "source"));
        if (n && (!least || *n < *least)) least = n;
      }
      return least;
    }
    if (name != "source") fail(input, "'source' names a <" + std::string(name) + ">");
    const Node accessor = target.child("technique_common").child("accessor");
    if (!accessor) return std::nullopt;
    return count(accessor, "count");
  }

  /// Inputs, <p> lists and counts of one primitive agree, and every index is in range: assimp
  /// 5.2 aborts, or allocates gigabytes, on primitives that break this.
  void checkPrimitive(const Node& e) const {
    const std::string_view name = e.name();
    // limit[o]: indices at offset o of each vertex stay below it (the smallest source there).
    std::vector<std::uint64_t> limit;
    for (const Node& in : e.children("input")) {
      const std::uint64_t offset = count(in, "offset");
      if (offset >= 1024) fail(in, "offset " + std::to_string(offset) + " is implausible");
      if (offset >= limit.size()) limit.resize(offset + 1, kUnbounded);
      const auto n = addressable(in, resolve(in, "source"));
      if (n) limit[offset] = std::min(limit[offset], *n);
    }
    if (limit.empty()) fail(e, "no <input> (assimp cannot read such a primitive)");
    const std::uint64_t stride = limit.size();
    const std::uint64_t n = count(e, "count");
    std::vector<Node> lists;
    for (const Node& p : e.children()) {
      const std::string_view child = p.name();
      if (child == "p") lists.push_back(p);
      if (child == "ph" && p.child("p")) {
        lists.push_back(p.child("p"));  // a polygon with holes: <ph><p/><h/>...</ph>
      }
    }
    if (lists.empty() && n > 0) fail(e, "no <p> indices (assimp cannot read such a primitive)");
    std::uint64_t total = 0;
    for (const Node& p : lists) {
      const std::uint64_t size = tokenCount(p);
      if (size % stride != 0) {
        fail(p, std::to_string(size) + " indices, not a multiple of the " + std::to_string(stride) +
                    " inputs per vertex");
      }
      forEachToken(p, [&](std::string_view token, std::uint64_t k) {
        const auto v = number(token);
        if (!v) fail(p, "index " + std::to_string(k) + " is not a non-negative integer");
        if (const std::uint64_t bound = limit[k % stride]; *v >= bound) {
          fail(p, "index " + std::to_string(*v) + " at position " + std::to_string(k) +
                      " is out of range: its source has " + std::to_string(bound) + " elements");
        }
      });
      total += size / stride;
    }
    std::optional<std::uint64_t> expected;
    if (name == "triangles") expected = 3 * n;
    if (name == "lines") expected = 2 * n;
    if (name == "polylist") {
      const Node vcount = e.child("vcount");
      std::uint64_t sum = 0;
      const std::uint64_t entries =
          !vcount ? 0 : forEachToken(vcount, [&](std::string_view c, std::uint64_t) {
            const auto v = number(c);
            if (!v || *v > (std::uint64_t{1} << 32)) fail(vcount, "a count is not a vertex count");
            sum += *v;
          });
      if (entries != n) {
        fail(e, "count=\"" + std::to_string(n) + "\" but <vcount> has " + std::to_string(entries) +
                    " entries");
      }
      expected = sum;
    }
    if (expected && total != *expected) {
      fail(e, "count=\"" + std::to_string(n) + "\" needs " + std::to_string(*expected) +
                  " vertices, <p> holds " + std::to_string(total));
    }
    if (!expected && lists.size() != n) {
      fail(e, "count=\"" + std::to_string(n) + "\" but it has " + std::to_string(lists.size()) +
                  " <p> lists");
    }
  }

  const std::string& xml_;
  std::string file_;
  std::uint64_t bytes_;
  std::map<std::string, Node, std::less<>> ids_;
};

}  // namespace

void checkCollada(const std::string& xml, const std::string& file) {
  // The same parser and call as assimp 5.2's XmlParser (pugixml, load_string with parse_full):
  // the check must see the tree assimp reads. tinyxml2, used before, read some declarations and
  // DOCTYPEs differently and hid elements from the check (finding 12 in docs/benchmarks.md).
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_string(xml.c_str(), pugi::parse_full);
  if (!parsed) {
    throw ParseError(file, "not well-formed Collada XML (line " +
                               std::to_string(lineAt(xml, parsed.offset)) +
                               "): " + parsed.description());
  }
  checkDepth(doc, xml, file);
  // assimp reads the first top-level node named COLLADA and ignores the rest.
  const pugi::xml_node collada = doc.child("COLLADA");
  if (!collada) {
    throw ParseError(file, "not a Collada document (no <COLLADA> element at the top level)");
  }
  ColladaChecker(xml, file).checkDocument(collada);
}

}  // namespace placecover::geometry::detail
