#include "collada_check.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "placecover/core/error.hpp"

namespace placecover::geometry::detail {

namespace {

using tinyxml2::XMLElement;

constexpr std::uint64_t kUnbounded = std::numeric_limits<std::uint64_t>::max();

class ColladaChecker {
 public:
  ColladaChecker(const tinyxml2::XMLDocument& doc, std::string file, std::uint64_t bytes)
      : file_(std::move(file)), bytes_(bytes) {
    index(doc.RootElement());
  }

  void checkAll(const XMLElement* e) {
    for (; e != nullptr; e = e->NextSiblingElement()) {
      const std::string_view name = e->Name();
      if (name == "float_array" || name == "int_array" || name == "bool_array" ||
          name == "Name_array" || name == "IDREF_array") {
        checkArray(*e);
      } else if (name == "accessor") {
        checkAccessor(*e);
      } else if (isPrimitive(name)) {
        checkPrimitive(*e);
      }
      checkAll(e->FirstChildElement());
    }
  }

 private:
  static bool isPrimitive(std::string_view name) {
    return name == "triangles" || name == "polylist" || name == "polygons" || name == "lines" ||
           name == "linestrips" || name == "trifans" || name == "tristrips";
  }

  void index(const XMLElement* e) {
    for (; e != nullptr; e = e->NextSiblingElement()) {
      if (const char* id = e->Attribute("id"); id != nullptr) ids_.emplace(id, e);
      index(e->FirstChildElement());
    }
  }

  [[noreturn]] void fail(const XMLElement& e, const std::string& what) const {
    throw ParseError(file_, "Collada <" + std::string(e.Name()) + "> at line " +
                                std::to_string(e.GetLineNum()) + ": " + what);
  }

  std::uint64_t count(const XMLElement& e, const char* attribute) const {
    const char* text = e.Attribute(attribute);
    if (text == nullptr) fail(e, std::string("no '") + attribute + "' attribute");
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
  static std::uint64_t forEachToken(const XMLElement& e, F&& f) {
    const char* text = e.GetText();
    if (text == nullptr) return 0;
    const std::string_view s(text);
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
  static std::uint64_t tokenCount(const XMLElement& e) {
    return forEachToken(e, [](std::string_view, std::uint64_t) {});
  }

  static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

  /// Arrays hold exactly 'count' values (assimp reserves 'count' before it reads them).
  void checkArray(const XMLElement& e) const {
    const std::uint64_t n = count(e, "count");
    const std::uint64_t got = tokenCount(e);
    if (got != n) {
      fail(e,
           "count=\"" + std::to_string(n) + "\" but it holds " + std::to_string(got) + " values");
    }
  }

  /// An accessor reads count x stride values from offset on: they must lie in its array.
  void checkAccessor(const XMLElement& e) const {
    const std::uint64_t n = count(e, "count");
    const std::uint64_t stride = e.Attribute("stride") != nullptr ? count(e, "stride") : 1;
    const std::uint64_t offset = e.Attribute("offset") != nullptr ? count(e, "offset") : 0;
    const XMLElement* array = resolve(e, "source");
    if (array == nullptr) return;  // another file's array: assimp resolves (or refuses) it
    const std::uint64_t size = count(*array, "count");
    const bool fits = n == 0 || (stride > 0 && offset <= size && n <= (size - offset) / stride);
    if (!fits) {
      fail(e, "count=\"" + std::to_string(n) + "\" stride=\"" + std::to_string(stride) +
                  "\" offset=\"" + std::to_string(offset) + "\" reads past its array of " +
                  std::to_string(size) + " values");
    }
  }

  /// The element a "#id" attribute names; nullptr for a reference into another file.
  const XMLElement* resolve(const XMLElement& e, const char* attribute) const {
    const char* ref = e.Attribute(attribute);
    if (ref == nullptr) fail(e, std::string("no '") + attribute + "' attribute");
    const std::string_view s(ref);
    if (s.empty() || s.front() != '#') return nullptr;
    const auto it = ids_.find(std::string(s.substr(1)));
    if (it == ids_.end()) fail(e, std::string("'") + attribute + "' names no element: " + ref);
    return it->second;
  }

  /// How many elements an index into the <source> or <vertices> @p target may address; nullopt
  /// when that is not known here (an external reference, a source without accessor).
  std::optional<std::uint64_t> addressable(const XMLElement& input,
                                           const XMLElement* target) const {
    if (target == nullptr) return std::nullopt;
    const std::string_view name = target->Name();
    if (name == "vertices") {
      // One index addresses every input of <vertices> at once: the smallest of them bounds it.
      std::optional<std::uint64_t> least;
      for (const XMLElement* in = target->FirstChildElement("input"); in != nullptr;
           in = in->NextSiblingElement("input")) {
        const auto n = addressable(*in, resolve(*in, "source"));
        if (n && (!least || *n < *least)) least = n;
      }
      return least;
    }
    if (name != "source") fail(input, "'source' names a <" + std::string(name) + ">");
    const XMLElement* common = target->FirstChildElement("technique_common");
    const XMLElement* accessor =
        common != nullptr ? common->FirstChildElement("accessor") : nullptr;
    if (accessor == nullptr) return std::nullopt;
    return count(*accessor, "count");
  }

  /// Inputs, <p> lists and counts of one primitive agree, and every index is in range: assimp
  /// 5.2 aborts, or allocates gigabytes, on primitives that break this.
  void checkPrimitive(const XMLElement& e) const {
    const std::string_view name = e.Name();
    // limit[o]: indices at offset o of each vertex stay below it (the smallest source there).
    std::vector<std::uint64_t> limit;
    for (const XMLElement* in = e.FirstChildElement("input"); in != nullptr;
         in = in->NextSiblingElement("input")) {
      const std::uint64_t offset = count(*in, "offset");
      if (offset >= 1024) fail(*in, "offset " + std::to_string(offset) + " is implausible");
      if (offset >= limit.size()) limit.resize(offset + 1, kUnbounded);
      const auto n = addressable(*in, resolve(*in, "source"));
      if (n) limit[offset] = std::min(limit[offset], *n);
    }
    if (limit.empty()) fail(e, "no <input> (assimp cannot read such a primitive)");
    const std::uint64_t stride = limit.size();
    const std::uint64_t n = count(e, "count");
    std::vector<const XMLElement*> lists;
    for (const XMLElement* p = e.FirstChildElement(); p != nullptr; p = p->NextSiblingElement()) {
      const std::string_view child = p->Name();
      if (child == "p") lists.push_back(p);
      if (child == "ph" && p->FirstChildElement("p") != nullptr) {
        lists.push_back(p->FirstChildElement("p"));  // a polygon with holes: <ph><p/><h/>...</ph>
      }
    }
    if (lists.empty() && n > 0) fail(e, "no <p> indices (assimp cannot read such a primitive)");
    std::uint64_t total = 0;
    for (const XMLElement* p : lists) {
      const std::uint64_t size = tokenCount(*p);
      if (size % stride != 0) {
        fail(*p, std::to_string(size) + " indices, not a multiple of the " +
                     std::to_string(stride) + " inputs per vertex");
      }
      forEachToken(*p, [&](std::string_view token, std::uint64_t k) {
        const auto v = number(token);
        if (!v) fail(*p, "index " + std::to_string(k) + " is not a non-negative integer");
        if (const std::uint64_t bound = limit[k % stride]; *v >= bound) {
          fail(*p, "index " + std::to_string(*v) + " at position " + std::to_string(k) +
                       " is out of range: its source has " + std::to_string(bound) + " elements");
        }
      });
      total += size / stride;
    }
    std::optional<std::uint64_t> expected;
    if (name == "triangles") expected = 3 * n;
    if (name == "lines") expected = 2 * n;
    if (name == "polylist") {
      const XMLElement* vcount = e.FirstChildElement("vcount");
      std::uint64_t sum = 0;
      const std::uint64_t entries =
          vcount == nullptr ? 0 : forEachToken(*vcount, [&](std::string_view c, std::uint64_t) {
            const auto v = number(c);
            if (!v || *v > (std::uint64_t{1} << 32)) fail(*vcount, "a count is not a vertex count");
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

  std::string file_;
  std::uint64_t bytes_;
  std::map<std::string, const XMLElement*, std::less<>> ids_;
};

}  // namespace

void checkCollada(const std::string& xml, const std::string& file) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    throw ParseError(file, std::string("not well-formed Collada XML (line ") +
                               std::to_string(doc.ErrorLineNum()) + "): " + doc.ErrorName());
  }
  if (doc.RootElement() == nullptr || std::string_view(doc.RootElement()->Name()) != "COLLADA") {
    throw ParseError(file, "not a Collada document (the root element is not <COLLADA>)");
  }
  ColladaChecker checker(doc, file, xml.size());
  checker.checkAll(doc.RootElement());
}

}  // namespace placecover::geometry::detail
