#include "placecover/io/robot_config.hpp"

#include "placecover/core/error.hpp"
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
}  // namespace

std::shared_ptr<const robot::RobotModel> loadRobotConfig(const std::filesystem::path& path) {
  const YamlNode root = YamlNode::loadFile(path);
  root.allowOnly({"name", "urdf", "srdf", "package_roots", "base_link", "tool", "planning_joints",
                  "locked_joints", "couplings", "transport", "support_polygon", "stability_margin",
                  "payload"});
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
  d.X_LT = geometry::poseFromXyzRpy(tool.getVector3("xyz", Eigen::Vector3d::Zero()),
                                    tool.getVector3("rpy", Eigen::Vector3d::Zero()));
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
  return std::make_shared<const robot::RobotModel>(std::move(d));
}

}  // namespace placecover::io
