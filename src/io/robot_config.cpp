#include "placecover/io/robot_config.hpp"

#include "placecover/core/error.hpp"
#include "placecover/core/log.hpp"
#include "placecover/geometry/se3.hpp"
#include "placecover/io/yaml_util.hpp"
#include "placecover/robot/urdf_loader.hpp"

namespace placecover::io {

namespace {
std::vector<std::pair<std::string, double>> readJointValues(const YamlNode& n) {
  std::vector<std::pair<std::string, double>> out;
  if (!n.isMap()) n.fail("expected a mapping of joint name to value");
  for (const auto& k : n.keys()) out.emplace_back(k, n[k].asDouble());
  return out;
}

// Continuous joints the planning joints move: limited to [-pi, pi] without wrap-around.
void warnContinuous(const robot::RobotModel& m, const std::string& file) {
  std::string names;
  int count = 0;
  for (const auto& j : m.joints()) {
    if (j.type != robot::JointType::kContinuous || j.dof < 0) continue;
    if (m.couplingMatrix().row(j.dof).isZero(0.0)) continue;  // locked: a constant value
    names += (names.empty() ? "'" : ", '") + j.name + "'";
    ++count;
  }
  if (count == 0) return;
  log::warn(file + ": continuous joint" + (count > 1 ? "s " : " ") + names +
            (count > 1 ? " are" : " is") +
            " planned as revolute with limits [-pi, pi] and no wrap-around (docs/robot-config.md)");
}

// Warnings about a loaded model that is valid but probably not what was meant.
void warnAboutModel(const robot::RobotModel& m, const std::string& file) {
  warnContinuous(m, file);
  double link_mass = 0.0;
  for (const auto& l : m.links()) link_mass += l.inertial.mass;
  if (m.totalMass() <= 0.0) {
    log::warn(file + ": robot '" + m.name() +
              "' has no mass (no <inertial> in the URDF): its centre of mass is undefined and "
              "static stability is not checked");
  } else if (link_mass <= 0.0 && !m.supportPolygon().empty()) {
    log::warn(file + ": no link of robot '" + m.name() +
              "' has a mass (no <inertial> in the URDF): static stability counts only the "
              "payload");
  }
}
}  // namespace

std::shared_ptr<const robot::RobotModel> loadRobotConfig(const std::filesystem::path& path) {
  const YamlNode root = YamlNode::loadFile(path);
  root.allowOnly({"name", "urdf", "srdf", "package_roots", "base_link", "tool", "planning_joints",
                  "locked_joints", "couplings", "transport", "support_polygon", "stability_margin",
                  "payload", "acm"});
  const auto dir = root.dir();
  robot::UrdfOptions options;
  if (root.has("package_roots")) {
    for (const auto& p : root["package_roots"].asStringList()) {
      options.package_roots.push_back(dir / p);
    }
  }
  const auto urdf_path = dir / root["urdf"].asString();
  robot::RobotDescription d = robot::loadUrdf(urdf_path, options);
  d.source = path.string();
  d.name = root.getString("name", d.name);
  d.base_link = root["base_link"].asString();

  const YamlNode tool = root["tool"];
  tool.allowOnly({"link", "xyz", "rpy", "axis"});
  d.tool_link = tool["link"].asString();
  d.X_LT =
      geometry::poseFromXyzRpy(tool.getVector3("xyz", Eigen::Vector3d::Zero()), tool.getRpy("rpy"));
  d.tool_axis_T = tool.getVector3("axis", Eigen::Vector3d::UnitZ());

  const YamlNode planning = root["planning_joints"];
  d.planning_joints = planning.asStringList();
  if (d.planning_joints.empty()) planning.fail("needs at least one joint");
  if (root.has("locked_joints")) d.locked_values = readJointValues(root["locked_joints"]);
  if (root.has("transport")) d.transport = readJointValues(root["transport"]);
  if (root.has("couplings")) {
    const YamlNode cs = root["couplings"];
    if (!cs.isSequence()) cs.fail("expected a list");
    for (std::size_t i = 0; i < cs.size(); ++i) {
      const YamlNode c = cs.at(i);
      c.allowOnly({"joint", "terms", "offset"});
      robot::JointCoupling jc;
      jc.joint = c["joint"].asString();
      jc.terms = readJointValues(c["terms"]);
      jc.offset = c.getDouble("offset", 0.0);
      d.couplings.push_back(std::move(jc));
    }
  }
  if (root.has("support_polygon")) {
    const YamlNode poly = root["support_polygon"];
    if (!poly.isSequence()) poly.fail("expected a list of [x, y] points");
    for (std::size_t i = 0; i < poly.size(); ++i) {
      d.support_polygon.push_back(poly.at(i).asVector2());
    }
  }
  d.stability_margin = root.getDouble("stability_margin", 0.0);
  if (root.has("payload")) {
    const YamlNode p = root["payload"];
    p.allowOnly({"mass", "link", "xyz"});
    d.payload_mass = p["mass"].asDouble();
    d.payload_link = p.getString("link", d.tool_link);
    d.payload_p_LC = p.getVector3("xyz", Eigen::Vector3d::Zero());
  }
  if (root.has("srdf")) {
    auto pairs = robot::loadSrdfDisabledCollisions(dir / root["srdf"].asString());
    d.disabled_collisions.insert(d.disabled_collisions.end(), pairs.begin(), pairs.end());
  }
  const std::string acm = root.getString("acm", "sampled");
  if (acm != "sampled" && acm != "conservative") {
    root["acm"].fail("unknown name '" + acm + "' (expected sampled | conservative)");
  }
  d.acm_mode = acm == "conservative" ? robot::AcmMode::kConservative : robot::AcmMode::kSampled;
  auto model = std::make_shared<const robot::RobotModel>(std::move(d));
  warnAboutModel(*model, path.string());
  return model;
}

}  // namespace placecover::io
