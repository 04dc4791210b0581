// Robot and motion blocks of the report data (see report_internal.hpp).
#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "placecover/core/error.hpp"
#include "placecover/coverage/coverage_types.hpp"
#include "placecover/io/report.hpp"
#include "placecover/io/yaml_util.hpp"
#include "placecover/robot/kinematics.hpp"
#include "report_internal.hpp"

namespace placecover::io::report_detail {

namespace fs = std::filesystem;

namespace {

std::string readBinary(const fs::path& path, const std::string& who) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(who, "cannot read '" + path.string() + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Same rules as the URDF loader: package://NAME/rest in ROOT/NAME/rest, ROOT/rest or
/// ROOT/NAME/rest; file:// and relative paths against the URDF's folder.
fs::path resolveMesh(const std::string& uri, const fs::path& urdf_dir,
                     const std::vector<fs::path>& roots) {
  const std::string pkg = "package://";
  const std::string file = "file://";
  std::error_code ec;
  if (uri.rfind(pkg, 0) == 0) {
    const std::string rest = uri.substr(pkg.size());
    const auto slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    const std::string tail = slash == std::string::npos ? "" : rest.substr(slash + 1);
    for (const auto& root : roots) {
      for (const fs::path& c : {root / name / tail, root / tail, root / rest}) {
        if (fs::is_regular_file(c, ec)) return c;
      }
    }
    return {};
  }
  fs::path p = uri.rfind(file, 0) == 0 ? fs::path(uri.substr(file.size())) : fs::path(uri);
  return p.is_relative() ? urdf_dir / p : p;
}

std::string lowerExtension(const fs::path& p) {
  std::string ext = p.extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

/// Renames every visual mesh to "mesh-N.ext" (inlined into @p meshes), drops textures.
void inlineMeshes(tinyxml2::XMLDocument& doc, const fs::path& urdf_file,
                  const std::vector<fs::path>& roots, nlohmann::json& meshes) {
  std::vector<tinyxml2::XMLElement*> stack;
  if (doc.RootElement() != nullptr) stack.push_back(doc.RootElement());
  std::map<std::string, std::string> renamed;  // resolved path -> key
  while (!stack.empty()) {
    auto* e = stack.back();
    stack.pop_back();
    for (auto* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
      if (std::string(c->Name()) == "texture") {
        c->DeleteAttribute("filename");
      }
      stack.push_back(c);
    }
    const auto* geometry = e->Parent();
    const auto* visual = geometry == nullptr ? nullptr : geometry->Parent();
    if (std::string(e->Name()) != "mesh" || visual == nullptr || visual->ToElement() == nullptr ||
        std::string(visual->ToElement()->Name()) != "visual") {
      continue;
    }
    const char* filename = e->Attribute("filename");
    if (filename == nullptr) continue;
    const fs::path path = resolveMesh(filename, urdf_file.parent_path(), roots);
    std::error_code ec;
    if (path.empty() || !fs::is_regular_file(path, ec)) {
      throw ParseError(urdf_file.string(), std::string("mesh '") + filename + "' not found");
    }
    auto [it, fresh] = renamed.emplace(fs::weakly_canonical(path, ec).string(), "");
    if (fresh) {
      it->second = "mesh-" + std::to_string(renamed.size() - 1) + lowerExtension(path);
      meshes[it->second] = base64Encode(readBinary(path, urdf_file.string()));
    }
    e->SetAttribute("filename", it->second.c_str());
  }
}

double jointSpeed(const robot::RobotModel& model, int planning_index) {
  const auto& j = model.joints()[static_cast<std::size_t>(
      model.planningJoints()[static_cast<std::size_t>(planning_index)])];
  return j.max_velocity > 0.0 ? j.max_velocity : 1.0;
}

}  // namespace

nlohmann::json robotData(const Scenario& scenario) {
  const auto& model = *scenario.robot;
  const YamlNode config = YamlNode::loadFile(scenario.robot_file);
  std::vector<fs::path> roots;
  if (config.has("package_roots")) {
    for (const auto& p : config["package_roots"].asStringList()) roots.push_back(config.dir() / p);
  }
  const fs::path urdf_file = config.dir() / config["urdf"].asString();
  const std::string xml = readBinary(urdf_file, scenario.robot_file.string());
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
    throw ParseError(urdf_file.string(),
                     "malformed XML at line " + std::to_string(doc.ErrorLineNum()));
  }
  nlohmann::json meshes = nlohmann::json::object();
  inlineMeshes(doc, urdf_file, roots, meshes);
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);

  nlohmann::json names = nlohmann::json::array();
  for (int d = 0; d < model.numDofs(); ++d) {
    names.push_back(model.joints()[static_cast<std::size_t>(model.dofJoint(d))].name);
  }
  const auto& links = model.links();
  return {{"name", model.name()},
          {"urdf_file", urdf_file.filename().string()},
          {"urdf", std::string(printer.CStr())},
          {"meshes", meshes},
          {"joint_names", names},
          {"root_link", links.front().name},
          {"base_link", links[static_cast<std::size_t>(model.baseLink())].name},
          {"tool_link", links[static_cast<std::size_t>(model.tool().link)].name}};
}

nlohmann::json motionData(const robot::RobotModel& model, const Eigen::Isometry3d& X_WB,
                          const std::vector<Eigen::VectorXd>& waypoints, double standoff,
                          const std::vector<double>& waypoint_times) {
  const bool timed = waypoint_times.size() == waypoints.size();
  constexpr double kStep = 0.02;  // rad or m between tool-path samples
  constexpr int kMaxSubdivisions = 64;
  robot::RobotData data(model);
  Eigen::VectorXd q_full(model.numDofs());
  nlohmann::json full = nlohmann::json::array();
  nlohmann::json times = nlohmann::json::array();
  nlohmann::json path = nlohmann::json::array();
  nlohmann::json path_times = nlohmann::json::array();
  const auto addFocus = [&](const Eigen::VectorXd& q, double t) {
    robot::toolForwardKinematics(model, data, q);
    const Eigen::Vector3d p = coverage::toolFocus(model, data, X_WB, standoff);
    for (int k = 0; k < 3; ++k) path.push_back(rounded(p[k]));
    path_times.push_back(rounded(t, 1e-4));
  };
  double t = 0.0;
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const Eigen::VectorXd& q = waypoints[i];
    if (i > 0) {
      const Eigen::VectorXd dq = q - waypoints[i - 1];
      double dt = 0.0;
      if (timed) {
        dt = std::max(0.0, waypoint_times[i] - waypoint_times[i - 1]);
      } else {
        for (Eigen::Index j = 0; j < dq.size(); ++j) {
          dt = std::max(dt, std::abs(dq[j]) / jointSpeed(model, static_cast<int>(j)));
        }
      }
      // Clamped as a double: a far-off waypoint (1e300 rad) must not overflow the int.
      const int n = static_cast<int>(std::clamp(std::ceil(dq.cwiseAbs().maxCoeff() / kStep), 1.0,
                                                static_cast<double>(kMaxSubdivisions)));
      for (int s = 1; s <= n; ++s) {
        const double f = static_cast<double>(s) / n;
        addFocus(waypoints[i - 1] + f * dq, t + f * dt);
      }
      t += dt;
    } else {
      addFocus(q, 0.0);
    }
    model.expand(q, q_full);
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index d = 0; d < q_full.size(); ++d) row.push_back(rounded(q_full[d], 1e-6));
    full.push_back(row);
    times.push_back(rounded(t, 1e-4));
  }
  return {{"waypoints", full},
          {"times", times},
          {"duration_s", rounded(t, 1e-4)},
          {"focus_path", path},
          {"focus_times", path_times}};
}

}  // namespace placecover::io::report_detail
