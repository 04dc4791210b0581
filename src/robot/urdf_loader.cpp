#include "placecover/robot/urdf_loader.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <numbers>
#include <sstream>
#include <string_view>
#include <utility>
#include <vector>

#include "placecover/core/error.hpp"
#include "placecover/core/limits.hpp"
#include "placecover/core/log.hpp"

namespace placecover::robot {

namespace {

// Captures urdfdom's console_bridge errors so they end up in our one-line message.
class CaptureHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*file*/,
           int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error.empty()) {
      first_error = text;
    }
  }
  std::string first_error;
};

std::mutex& parserMutex() {
  static std::mutex m;
  return m;
}

Eigen::Isometry3d toIso(const urdf::Pose& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return X;
}

std::string firstLine(const std::string& s) {
  std::string line = s.substr(0, s.find('\n'));
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
  return line;
}

// "malformed XML at line N: mismatched element (XMLElement name=link)".
std::string xmlError(const tinyxml2::XMLDocument& doc) {
  std::string kind = doc.ErrorName();
  const std::string prefix = "XML_ERROR_";
  if (kind.rfind(prefix, 0) == 0) kind = kind.substr(prefix.size());
  for (auto& c : kind) c = c == '_' ? ' ' : static_cast<char>(std::tolower(c));
  std::string detail = firstLine(doc.ErrorStr());
  const auto pos = detail.find("Line number=");
  detail = pos == std::string::npos ? "" : detail.substr(detail.find(": ", pos) + 2);
  return limits::printable("malformed XML at line " + std::to_string(doc.ErrorLineNum()) + ": " +
                           kind + (detail.empty() ? "" : " (" + detail + ")"));
}

std::filesystem::path resolveUri(const std::string& uri, const std::string& source,
                                 const std::filesystem::path& base_dir, const UrdfOptions& opt) {
  namespace fs = std::filesystem;
  const std::string pkg = "package://";
  const std::string file = "file://";
  std::error_code ec;
  if (uri.rfind(pkg, 0) == 0) {
    const std::string rest = uri.substr(pkg.size());
    const std::string name = rest.substr(0, rest.find('/'));
    const std::string tail =
        rest.find('/') == std::string::npos ? "" : rest.substr(rest.find('/') + 1);
    fs::path package_dir;  // the first root holding a folder NAME: the package was found
    for (const auto& root : opt.package_roots) {
      for (const fs::path& candidate : {root / name / tail, root / tail, root / rest}) {
        if (fs::is_regular_file(candidate, ec)) return candidate;
      }
      if (package_dir.empty() && fs::is_directory(root / name, ec)) package_dir = root / name;
    }
    if (!opt.require_meshes) return {};
    if (!package_dir.empty()) {
      throw ParseError(source, "cannot resolve mesh '" + uri + "': package '" + name +
                                   "' found at " + package_dir.string() + ", but it has no file '" +
                                   tail + "' (looked for " + (package_dir / tail).string() + ")");
    }
    if (opt.package_roots.empty()) {
      throw ParseError(source, "cannot resolve mesh '" + uri + "' (package '" + name +
                                   "' not found: no package_roots given in the robot config)");
    }
    throw ParseError(source, "cannot resolve mesh '" + uri + "' (package '" + name +
                                 "' not found in " + std::to_string(opt.package_roots.size()) +
                                 " package roots)");
  }
  fs::path p = uri.rfind(file, 0) == 0 ? fs::path(uri.substr(file.size())) : fs::path(uri);
  if (p.is_relative()) p = base_dir / p;
  if (opt.require_meshes && !fs::is_regular_file(p, ec)) {
    throw ParseError(source, "mesh file '" + uri + "' not found (looked for " + p.string() + ")");
  }
  return p;
}

bool toShape(const urdf::Geometry& g, const urdf::Pose& origin, const std::string& source,
             const std::filesystem::path& base_dir, const UrdfOptions& opt, Shape& s) {
  s.X_LS = toIso(origin);
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(g);
      s.type = ShapeType::kBox;
      s.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      return true;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      s.type = ShapeType::kCylinder;
      s.size = Eigen::Vector3d(c.radius, c.length, 0.0);
      return true;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sp = static_cast<const urdf::Sphere&>(g);
      s.type = ShapeType::kSphere;
      s.size = Eigen::Vector3d(sp.radius, 0.0, 0.0);
      return true;
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(g);
      s.type = ShapeType::kMesh;
      s.mesh_path = resolveUri(m.filename, source, base_dir, opt);
      s.scale = Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z);
      return !s.mesh_path.empty();
    }
  }
  return false;
}

JointType toJointType(const urdf::Joint& j, const std::string& source) {
  switch (j.type) {
    case urdf::Joint::REVOLUTE:
      return JointType::kRevolute;
    case urdf::Joint::CONTINUOUS:
      return JointType::kContinuous;
    case urdf::Joint::PRISMATIC:
      return JointType::kPrismatic;
    case urdf::Joint::FIXED:
      return JointType::kFixed;
    case urdf::Joint::FLOATING:
      throw ParseError(source, "joint '" + j.name +
                                   "' is floating; placecover models the base pose itself "
                                   "(make the joint fixed)");
    case urdf::Joint::PLANAR:
      throw ParseError(source, "joint '" + j.name + "' is planar, which is not supported");
    default:
      break;
  }
  throw ParseError(source, "joint '" + j.name + "' has an unknown type");
}

// "joint 'j1'" / "link 'l1' <collision>": where an <origin> sits, for warnings.
std::string originOwner(const TiXmlElement& origin) {
  std::string where;
  for (const TiXmlNode* n = origin.Parent(); n != nullptr; n = n->Parent()) {
    const TiXmlElement* e = n->ToElement();
    if (e == nullptr) break;
    const std::string tag = e->Value();
    const char* name = e->Attribute("name");
    if ((tag == "joint" || tag == "link") && name != nullptr) {
      std::string out = tag;
      out.append(" '").append(name).append("'").append(where);
      return out;
    }
    std::string outer = " <";
    outer.append(tag).append(">").append(where);
    where = std::move(outer);
  }
  return where.empty() ? std::string("<robot>") : where.substr(1);
}

// Collects the <origin rpy="..."> elements with an angle beyond 2 pi in magnitude.
void collectDegreeOrigins(const TiXmlElement& e, std::vector<std::string>& out) {
  for (const auto* c = e.FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
    const char* rpy = std::string(c->Value()) == "origin" ? c->Attribute("rpy") : nullptr;
    if (rpy != nullptr) {
      std::istringstream in(rpy);
      double v = 0.0;
      while (in >> v) {
        if (std::abs(v) > 2.0 * std::numbers::pi + 1e-9) {
          out.push_back(originOwner(*c) + " <origin rpy=\"" + rpy + "\">");
          break;
        }
      }
    }
    collectDegreeOrigins(*c, out);
  }
}

// One warning for all the <origin rpy> that look like degrees (URDF angles are radians).
void warnDegreeOrigins(const std::vector<std::string>& found, const std::string& source) {
  if (found.empty()) return;
  std::string list = found.front();
  if (found.size() > 1) list += " and " + std::to_string(found.size() - 1) + " more origins";
  log::warn(source + ": " + list +
            ": an angle above 2 pi in magnitude looks like degrees (URDF rpy is in radians)");
}

// The numeric attributes urdfdom reads (and the robot model uses): tag, attribute.
constexpr std::array<std::pair<const char*, const char*>, 30> kNumericAttributes{{
    {"origin", "xyz"},
    {"origin", "rpy"},
    {"axis", "xyz"},
    {"mass", "value"},
    {"inertia", "ixx"},
    {"inertia", "ixy"},
    {"inertia", "ixz"},
    {"inertia", "iyy"},
    {"inertia", "iyz"},
    {"inertia", "izz"},
    {"box", "size"},
    {"cylinder", "radius"},
    {"cylinder", "length"},
    {"sphere", "radius"},
    {"mesh", "scale"},
    {"limit", "lower"},
    {"limit", "upper"},
    {"limit", "effort"},
    {"limit", "velocity"},
    {"mimic", "multiplier"},
    {"mimic", "offset"},
    {"dynamics", "damping"},
    {"dynamics", "friction"},
    {"safety_controller", "soft_lower_limit"},
    {"safety_controller", "soft_upper_limit"},
    {"safety_controller", "k_velocity"},
    {"safety_controller", "k_position"},
    {"calibration", "rising"},
    {"calibration", "falling"},
    {"color", "rgba"},
}};

// One number of an attribute: false when it is not a number at all.
bool parseNumber(std::string_view token, double& v) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const auto r = std::from_chars(token.data(), token.data() + token.size(), v);
  if (r.ptr != token.data() + token.size()) return false;
  if (r.ec == std::errc::result_out_of_range) {
    // Overflow is infinite, underflow is (about) zero.
    v = std::strtod(std::string(token).c_str(), nullptr);
    return true;
  }
  return r.ec == std::errc();
}

// "must be within +-LIMIT (UNIT; docs/limits.md)" when |v| > limit, else "".
std::string magnitudeError(double v, double limit, const char* unit) {
  if (std::abs(v) <= limit) return "";
  std::ostringstream msg;
  msg << "must be within +-" << limit << " (" << unit << "; docs/limits.md)";
  return msg.str();
}

// What one numeric attribute value must satisfy besides being finite ("" when it does).
std::string rangeError(const std::string& tag, const std::string& attr, double v) {
  if (tag == "box" || tag == "cylinder" || tag == "sphere") {
    if (!(v > 0.0)) return "must be > 0";
    return magnitudeError(v, limits::kMaxLength, "m");
  }
  if (tag == "mesh" && v == 0.0) return "must not be 0";
  if (tag == "mesh") return magnitudeError(v, limits::kMaxMeshScale, "a factor");
  if (tag == "mass" && v < 0.0) return "must be >= 0";
  if (tag == "mass") return magnitudeError(v, limits::kMaxMass, "kg");
  if (tag == "origin" && attr == "xyz") return magnitudeError(v, limits::kMaxCoordinate, "m");
  if (tag == "origin" && attr == "rpy") return magnitudeError(v, limits::kMaxAngle, "rad");
  if ((tag == "limit" && (attr == "lower" || attr == "upper")) || tag == "mimic") {
    return magnitudeError(v, limits::kMaxJointLimit, "rad or m");
  }
  return "";
}

// Every number urdfdom would read is finite and in its range (urdfdom itself takes a NaN mass
// as no inertial and a NaN size as a shape): fails naming the element.
void checkNumbers(const TiXmlElement& e, const std::string& source) {
  for (const auto* c = e.FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
    const std::string tag = c->Value();
    for (const auto& [t, attr] : kNumericAttributes) {
      const char* text = tag == t ? c->Attribute(attr) : nullptr;
      if (text == nullptr) continue;
      std::istringstream in(text);
      std::string token;
      while (in >> token) {
        // A token that is not a number is refused here too: urdfdom 3.0 logs the text of its own
        // parse error as a printf format, so a '%n' in such a value crashed it (fuzz_urdf).
        double v = 0.0;
        std::string why = !parseNumber(token, v) ? "'" + token + "' is not a number"
                          : std::isfinite(v)     ? rangeError(tag, attr, v)
                                                 : "expected a finite number";
        if (why.empty()) continue;
        std::string what = originOwner(*c);
        what += " <";
        what += tag;
        what += " ";
        what += attr;
        what += "=\"";
        what += text;
        what += "\">: ";
        what += why;
        throw ParseError(source, limits::printable(what));
      }
    }
    checkNumbers(*c, source);
  }
}

// Joints that form a cycle (a link that is its own ancestor) are refused before urdfdom reads the
// file: urdfdom links them with shared_ptr and, when it then fails on a later joint, drops a model
// that keeps itself alive (a leak; found by fuzz/urdf_fuzzer).
void checkJointTree(const TiXmlElement& robot, const std::string& source) {
  std::map<std::string, std::vector<std::string>, std::less<>> children;
  for (const auto* j = robot.FirstChildElement("joint"); j != nullptr;
       j = j->NextSiblingElement("joint")) {
    const auto* parent = j->FirstChildElement("parent");
    const auto* child = j->FirstChildElement("child");
    const char* p = parent != nullptr ? parent->Attribute("link") : nullptr;
    const char* c = child != nullptr ? child->Attribute("link") : nullptr;
    if (p != nullptr && c != nullptr) children[p].emplace_back(c);
  }
  // Iterative depth-first search (a chain may be as long as the file): a link still open on the
  // path is reached again only through a cycle.
  enum class Mark { kOpen, kDone };
  std::map<std::string_view, Mark> mark;
  for (const auto& [start, unused] : children) {
    if (mark.count(start) != 0) continue;
    std::vector<std::pair<std::string_view, std::size_t>> stack{{start, 0}};
    mark[start] = Mark::kOpen;
    while (!stack.empty()) {
      auto& [link, next] = stack.back();
      const auto it = children.find(link);
      if (it == children.end() || next >= it->second.size()) {
        mark[link] = Mark::kDone;
        stack.pop_back();
        continue;
      }
      const std::string_view child = it->second[next++];
      const auto m = mark.find(child);
      if (m == mark.end()) {
        mark[child] = Mark::kOpen;
        stack.emplace_back(child, 0);
      } else if (m->second == Mark::kOpen) {
        throw ParseError(source,
                         limits::printable("the joints form a cycle through link '" +
                                           std::string(child) + "' (a URDF must be a tree)"));
      }
    }
  }
}

}  // namespace

RobotDescription parseUrdf(const std::string& xml, const std::string& source,
                           const std::filesystem::path& base_dir, const UrdfOptions& options) {
  // Names from the file end up in UTF-8 output (solution.json, messages).
  limits::checkUtf8(xml, source);
  std::vector<std::string> degree_origins;
  {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
      throw ParseError(source, xmlError(doc));
    }
    if (doc.RootElement() == nullptr || std::string(doc.RootElement()->Name()) != "robot") {
      throw ParseError(source, "not a URDF: the root element must be <robot>");
    }
  }
  {
    // The checks read the tree urdfdom will build: TinyXML 1's, from the same call urdfdom makes.
    // tinyxml2 (above, for its messages) reads some texts otherwise: TinyXML 1 takes a byte such
    // as 0xEE as the start of a 3-byte character and swallows the "<p" of a <parent> after it, so
    // the checks would see another joint tree or miss an element that urdfdom reads (fuzz_robot).
    TiXmlDocument doc;
    doc.Parse(xml.c_str());
    if (doc.Error()) {
      std::string why = firstLine(doc.ErrorDesc());
      if (!why.empty() && why.back() == '.') why.pop_back();
      throw ParseError(source,
                       limits::printable("malformed XML at line " + std::to_string(doc.ErrorRow()) +
                                         ": " + why + " (TinyXML, which urdfdom uses)"));
    }
    const TiXmlElement* robot = doc.FirstChildElement("robot");
    if (robot == nullptr) throw ParseError(source, "not a URDF: the root element must be <robot>");
    collectDegreeOrigins(*robot, degree_origins);
    checkNumbers(*robot, source);
    checkJointTree(*robot, source);
  }
  urdf::ModelInterfaceSharedPtr urdf_model;
  {
    // urdfdom 3.0 builds some messages with names and values from the file inside the printf
    // format (a material without a colour, for one), and console_bridge formats a message only
    // when a handler is set. So a file with a '%' is read with no handler: no message, no format.
    const bool has_percent = xml.find('%') != std::string::npos;
    std::lock_guard<std::mutex> lock(parserMutex());
    CaptureHandler handler;
    if (has_percent) {
      console_bridge::noOutputHandler();
    } else {
      console_bridge::useOutputHandler(&handler);
    }
    try {
      urdf_model = urdf::parseURDF(xml);
    } catch (...) {
      console_bridge::restorePreviousOutputHandler();
      throw;
    }
    console_bridge::restorePreviousOutputHandler();
    if (!urdf_model) {
      std::string reason = "urdfdom rejected it";
      if (has_percent) {
        reason +=
            " (its reason is not shown: the file has a '%', which urdfdom's messages would read as "
            "a printf format)";
      } else if (!handler.first_error.empty()) {
        reason = firstLine(handler.first_error);
      }
      throw ParseError(source, limits::printable("invalid URDF: " + reason));
    }
  }
  warnDegreeOrigins(degree_origins, source);
  RobotDescription d;
  d.name = urdf_model->getName();
  d.source = source;
  std::map<std::string, int> link_index;
  for (const auto& [name, link] : urdf_model->links_) {
    Link l;
    l.name = name;
    if (link->inertial) {
      l.inertial.mass = link->inertial->mass;
      l.inertial.p_LC = toIso(link->inertial->origin).translation();
    }
    for (const auto& c : link->collision_array) {
      Shape s;
      if (c && c->geometry && toShape(*c->geometry, c->origin, source, base_dir, options, s)) {
        l.collisions.push_back(s);
      }
    }
    for (const auto& v : link->visual_array) {
      Shape s;
      if (v && v->geometry && toShape(*v->geometry, v->origin, source, base_dir, options, s)) {
        l.visuals.push_back(s);
      }
    }
    link_index[name] = static_cast<int>(d.links.size());
    d.links.push_back(std::move(l));
  }
  for (const auto& [name, joint] : urdf_model->joints_) {
    Joint j;
    j.name = name;
    j.type = toJointType(*joint, source);
    j.parent_link = link_index.at(joint->parent_link_name);
    j.child_link = link_index.at(joint->child_link_name);
    j.X_PJ = toIso(joint->parent_to_joint_origin_transform);
    j.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z);
    if (joint->limits) {
      j.lower = joint->limits->lower;
      j.upper = joint->limits->upper;
      j.max_velocity = joint->limits->velocity;
    } else if (j.type == JointType::kRevolute || j.type == JointType::kPrismatic) {
      throw ParseError(source, "joint '" + name + "' has no <limit>");
    }
    if (j.type != JointType::kFixed && j.type != JointType::kContinuous && j.lower > j.upper) {
      std::ostringstream msg;
      msg << "joint '" << name << "' has lower limit " << j.lower << " > upper limit " << j.upper;
      throw ParseError(source, msg.str());
    }
    if (joint->mimic) {
      j.mimic_joint = joint->mimic->joint_name;
      j.mimic_multiplier = joint->mimic->multiplier;
      j.mimic_offset = joint->mimic->offset;
    }
    d.joints.push_back(std::move(j));
  }
  // Defaults: base = root, tool = deepest link, planning = every movable non-mimic joint.
  const auto root = urdf_model->getRoot();
  d.base_link = root ? root->name : "";
  int best_depth = -1;
  for (const auto& [name, link] : urdf_model->links_) {
    // urdfdom accepts joints that form a cycle (a link that is its own ancestor): a chain longer
    // than the number of links is one.
    int depth = 0;
    const int most = static_cast<int>(urdf_model->links_.size());
    for (auto p = link->getParent(); p; p = p->getParent()) {
      if (++depth > most) {
        throw ParseError(source, limits::printable("the joints form a cycle through link '" + name +
                                                   "' (a URDF must be a tree)"));
      }
    }
    if (depth > best_depth) {
      best_depth = depth;
      d.tool_link = name;
    }
  }
  for (const auto& j : d.joints) {
    if (j.type != JointType::kFixed && j.mimic_joint.empty()) d.planning_joints.push_back(j.name);
  }
  return d;
}

RobotDescription loadUrdf(const std::filesystem::path& path, const UrdfOptions& options) {
  const std::string xml = limits::readInputFile(path, limits::kMaxTextFileBytes, "URDF file");
  if (xml.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw ParseError(path.string(), "URDF file is empty");
  }
  return parseUrdf(xml, path.string(), std::filesystem::absolute(path).parent_path(), options);
}

std::vector<std::pair<std::string, std::string>> loadSrdfDisabledCollisions(
    const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw ParseError(path.string(), "SRDF file not found");
  const std::string xml = limits::readInputFile(path, limits::kMaxTextFileBytes, "SRDF file");
  limits::checkUtf8(xml, path.string());
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
    throw ParseError(path.string(), xmlError(doc));
  }
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (root == nullptr || std::string(root->Name()) != "robot") {
    throw ParseError(path.string(), "not an SRDF: the root element must be <robot>");
  }
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const auto* e = root->FirstChildElement("disable_collisions"); e != nullptr;
       e = e->NextSiblingElement("disable_collisions")) {
    const char* a = e->Attribute("link1");
    const char* b = e->Attribute("link2");
    if (a == nullptr || b == nullptr) {
      throw ParseError(path.string(), "<disable_collisions> at line " +
                                          std::to_string(e->GetLineNum()) +
                                          " needs link1 and link2");
    }
    pairs.emplace_back(a, b);
  }
  return pairs;
}

}  // namespace placecover::robot
