#include "known_issues.hpp"

#include <tinyxml2.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/parser.h>

#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

namespace placecover::fuzz {

namespace {

// Ignores every event: only the document count matters.
class NullHandler : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

bool parseXml(tinyxml2::XMLDocument& doc, std::string_view xml) {
  return doc.Parse(xml.data(), xml.size()) == tinyxml2::XML_SUCCESS;
}

}  // namespace

bool skipKnown() {
  static const bool on = [] {
    const char* env = std::getenv("PLACECOVER_FUZZ_SKIP_KNOWN");
    return env != nullptr && *env != '\0' && std::string_view(env) != "0";
  }();
  return on;
}

bool yamlLoadAllLoops(std::string_view text) {
  constexpr int kMaxDocuments = 4096;
  std::istringstream in{std::string(text)};
  try {
    YAML::Parser parser(in);
    NullHandler handler;
    for (int i = 0; i < kMaxDocuments; ++i) {
      if (!parser.HandleNextDocument(handler)) return false;
    }
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}

bool urdfHasJointCycle(std::string_view xml) {
  tinyxml2::XMLDocument doc;
  if (!parseXml(doc, xml) || doc.RootElement() == nullptr) return false;
  std::map<std::string, std::string> parent_of;
  for (const auto* j = doc.RootElement()->FirstChildElement("joint"); j != nullptr;
       j = j->NextSiblingElement("joint")) {
    const auto* p = j->FirstChildElement("parent");
    const auto* c = j->FirstChildElement("child");
    const char* pl = p != nullptr ? p->Attribute("link") : nullptr;
    const char* cl = c != nullptr ? c->Attribute("link") : nullptr;
    if (pl != nullptr && cl != nullptr) parent_of.emplace(cl, pl);
  }
  for (const auto& [link, _] : parent_of) {
    std::set<std::string> seen{link};
    for (auto it = parent_of.find(link); it != parent_of.end(); it = parent_of.find(it->second)) {
      if (!seen.insert(it->second).second) return true;
    }
  }
  return false;
}

bool colladaPrimitiveWithoutInputs(std::string_view xml) {
  // A text scan (assimp reads Collada with its own lenient XML parser): the body of every
  // primitive element must hold an <input and a <p.
  static constexpr std::string_view kPrimitives[] = {"triangles",  "polylist", "polygons", "lines",
                                                     "linestrips", "trifans",  "tristrips"};
  for (const std::string_view name : kPrimitives) {
    const std::string open = "<" + std::string(name);
    const std::string close = "</" + std::string(name);
    for (auto at = xml.find(open); at != std::string_view::npos; at = xml.find(open, at + 1)) {
      const auto tag_end = xml.find('>', at);
      if (tag_end == std::string_view::npos) return false;
      if (xml[tag_end - 1] == '/') return true;  // <triangles .../>
      const auto body_end = xml.find(close, tag_end);
      const std::string_view body =
          xml.substr(tag_end, body_end == std::string_view::npos ? xml.npos : body_end - tag_end);
      const bool has_p =
          body.find("<p>") != std::string_view::npos || body.find("<p ") != std::string_view::npos;
      if (body.find("<input") == std::string_view::npos || !has_p) {
        return true;
      }
    }
  }
  return false;
}

bool jsonNumberOverflows(std::string_view text) {
  try {
    (void)nlohmann::json::parse(text);
  } catch (const nlohmann::json::out_of_range&) {
    return true;
  } catch (const nlohmann::json::exception&) {
  }
  return false;
}

bool reportHitsKnownIssue(std::string_view text) {
  if (jsonNumberOverflows(text)) return true;
  try {
    const auto doc = nlohmann::json::parse(text);
    const auto* t = doc.is_object() ? &doc : nullptr;
    for (const char* key : {"inputs", "scenario", "text"}) {
      if (t == nullptr || !t->is_object() || !t->contains(key)) return false;
      t = &(*t)[key];
    }
    return t->is_string() && yamlLoadAllLoops(t->get<std::string>());
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

}  // namespace placecover::fuzz
