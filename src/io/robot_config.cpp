#include "placecover/io/robot_config.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "placecover/core/error.hpp"
#include "placecover/core/log.hpp"
#include "placecover/geometry/se3.hpp"
#include "placecover/io/yaml_util.hpp"
#include "placecover/robot/urdf_loader.hpp"

namespace placecover::io {

namespace {
// Joint values, coupling factors and offsets (rad or m, or a plain factor): within the URDF
// joint-limit range.
constexpr NumberRange kJointValueRange{-limits::kMaxJointLimit, limits::kMaxJointLimit};
// A mass (kg): [0, limits::kMaxMass].
constexpr NumberRange kMassRange{0.0, limits::kMaxMass, false, "kg"};
// The stability margin (m): [0, limits::kMaxLength].
constexpr NumberRange kMarginRange{0.0, limits::kMaxLength, false, "m"};
// The tool's footprint width (m): (0, limits::kMaxLength].
constexpr NumberRange kToolWidthRange{0.0, limits::kMaxLength, true, "m"};
// Joint limits of `joint_limits` (docs/limits.md) and the scale factors.
constexpr NumberRange kVelocityRange{0.0, limits::kMaxJointVelocity, true, "rad/s or m/s"};
constexpr NumberRange kAccelerationRange{0.0, limits::kMaxJointAcceleration, true,
                                         "rad/s^2 or m/s^2"};
constexpr NumberRange kJerkRange{0.0, limits::kMaxJointJerk, true, "rad/s^3 or m/s^3"};
constexpr NumberRange kScaleRange{0.0, 1.0, true, ""};

// The base model (`base:`): speeds > 0, an optional acceleration (0: none), a setup time >= 0.
constexpr NumberRange kBaseSpeedRange{0.0, limits::kMaxJointVelocity, true, "m/s"};
constexpr NumberRange kBaseYawRateRange{0.0, limits::kMaxJointVelocity, true, "rad/s"};
constexpr NumberRange kBaseAccelerationRange{0.0, limits::kMaxJointAcceleration, false, "m/s^2"};
constexpr NumberRange kSetupTimeRange{0.0, limits::kMaxIlpTimeLimit, false, "s"};

constexpr const char* kVelocityFactor = "default_velocity_scaling_factor";
constexpr const char* kAccelerationFactor = "default_acceleration_scaling_factor";

// One limit of a MoveIt joint_limits entry: `max_KIND` when `has_KIND_limits` is true (or absent
// while `max_KIND` is given), else 0 (none; the value, often 0, must still be a number).
double limitValue(const YamlNode& entry, const std::string& kind, const NumberRange& range) {
  const std::string has = "has_" + kind + "_limits";
  const std::string max = "max_" + kind;
  const bool given = entry.has(has) ? entry[has].asBool() : entry.has(max);
  if (!given) {
    if (entry.has(max)) entry[max].asDouble();
    return 0.0;
  }
  if (!entry.has(max)) entry.fail("'" + has + "' is true but '" + max + "' is missing");
  return entry[max].asDoubleIn(range);
}

// `joint_limits` in MoveIt's joint_limits.yaml format (per joint: has_velocity_limits,
// max_velocity, has_acceleration_limits, max_acceleration, ...; docs/robot-config.md).
void readJointLimits(const YamlNode& limits, robot::RobotDescription& d) {
  if (!limits.isMap()) limits.fail("expected a mapping of joint name to its limits");
  for (const auto& name : limits.keys()) {
    const YamlNode entry = limits[name];
    const auto it = std::find_if(d.joints.begin(), d.joints.end(),
                                 [&](const robot::Joint& j) { return j.name == name; });
    if (it == d.joints.end()) entry.fail("unknown joint '" + name + "' (not in the URDF)");
    if (it->type == robot::JointType::kFixed) entry.fail("joint '" + name + "' is fixed");
    if (!entry.isMap()) entry.fail("expected a mapping of MoveIt joint limit keys");
    entry.allowOnly({"has_velocity_limits", "max_velocity", "has_acceleration_limits",
                     "max_acceleration", "has_deceleration_limits", "max_deceleration",
                     "has_jerk_limits", "max_jerk", "has_position_limits", "min_position",
                     "max_position", "has_effort_limits", "max_effort", "angle_wraps",
                     "has_soft_limits", "k_position", "k_velocity", "soft_lower_limit",
                     "soft_upper_limit"});
    const double v = limitValue(entry, "velocity", kVelocityRange);
    if (v > 0.0 && (it->max_velocity <= 0.0 || v < it->max_velocity)) {
      it->max_velocity = v;
    } else if (v > it->max_velocity) {
      std::ostringstream msg;
      msg << "max_velocity " << v << " is above the URDF's " << it->max_velocity
          << ": the URDF's (the lower) is used";
      entry["max_velocity"].warn(msg.str());
    }
    const double a = limitValue(entry, "acceleration", kAccelerationRange);
    const double dec = limitValue(entry, "deceleration", kAccelerationRange);
    it->max_acceleration = a > 0.0 && dec > 0.0 ? std::min(a, dec) : std::max(a, dec);
    it->max_jerk = limitValue(entry, "jerk", kJerkRange);
  }
}

// `joint_limits` (a MoveIt joint_limits.yaml file, or its content inline), the MoveIt default
// scaling factors and `velocity_scale` / `acceleration_scale`.
void readLimits(const YamlNode& root, robot::RobotDescription& d) {
  double velocity_factor = root.getDoubleIn(kVelocityFactor, 1.0, kScaleRange);
  double acceleration_factor = root.getDoubleIn(kAccelerationFactor, 1.0, kScaleRange);
  if (root.has("joint_limits")) {
    const YamlNode jl = root["joint_limits"];
    if (jl.raw().IsScalar()) {
      const auto file = root.dir() / jl.asString();
      for (const char* key : {kVelocityFactor, kAccelerationFactor}) {
        if (root.has(key)) {
          root[key].fail("given here while joint_limits names a file: set it in " + file.string() +
                         " (or use velocity_scale / acceleration_scale)");
        }
      }
      const YamlNode doc = YamlNode::loadFile(file);
      doc.allowOnly({"joint_limits", kVelocityFactor, kAccelerationFactor});
      velocity_factor = doc.getDoubleIn(kVelocityFactor, 1.0, kScaleRange);
      acceleration_factor = doc.getDoubleIn(kAccelerationFactor, 1.0, kScaleRange);
      readJointLimits(doc["joint_limits"], d);
    } else {
      readJointLimits(jl, d);
    }
  }
  d.velocity_scale = velocity_factor * root.getDoubleIn("velocity_scale", 1.0, kScaleRange);
  d.acceleration_scale =
      acceleration_factor * root.getDoubleIn("acceleration_scale", 1.0, kScaleRange);
}

std::vector<std::pair<std::string, double>> readJointValues(const YamlNode& n) {
  std::vector<std::pair<std::string, double>> out;
  if (!n.isMap()) n.fail("expected a mapping of joint name to value");
  for (const auto& k : n.keys()) out.emplace_back(k, n[k].asDoubleIn(kJointValueRange));
  return out;
}

// Warnings about a loaded model that is valid but probably not what was meant.
void warnAboutModel(const robot::RobotModel& m, const std::string& file) {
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
// `tool.geometry`: one box, cylinder or sphere, posed by xyz/rpy in the tool frame.
robot::Shape readToolGeometry(const YamlNode& g) {
  if (!g.isMap()) g.fail("expected a mapping with one of 'box', 'cylinder' or 'sphere'");
  g.allowOnly({"box", "cylinder", "sphere", "xyz", "rpy"});
  const int kinds =
      (g.has("box") ? 1 : 0) + (g.has("cylinder") ? 1 : 0) + (g.has("sphere") ? 1 : 0);
  if (kinds != 1) g.fail("needs exactly one of 'box', 'cylinder' or 'sphere'");
  robot::Shape shape;
  const auto positiveValue = [](const YamlNode& n, const std::string& key) {
    return n[key].asDoubleIn(kLengthRange);
  };
  if (g.has("box")) {
    const YamlNode b = g["box"];
    b.allowOnly({"size"});
    shape.type = robot::ShapeType::kBox;
    shape.size = b["size"].asVector3In(kLengthRange);
  } else if (g.has("cylinder")) {
    const YamlNode c = g["cylinder"];
    c.allowOnly({"radius", "length"});
    shape.type = robot::ShapeType::kCylinder;
    shape.size = Eigen::Vector3d(positiveValue(c, "radius"), positiveValue(c, "length"), 0.0);
  } else {
    const YamlNode sp = g["sphere"];
    sp.allowOnly({"radius"});
    shape.type = robot::ShapeType::kSphere;
    shape.size = Eigen::Vector3d(positiveValue(sp, "radius"), 0.0, 0.0);
  }
  shape.X_LS = geometry::poseFromXyzRpy(
      g.getVector3In("xyz", Eigen::Vector3d::Zero(), kCoordinateRange), g.getRpy("rpy"));
  return shape;  // X_LS in the tool frame here; the caller puts it in the link frame
}

// Sides of the polygon a `circle` footprint becomes (circumscribed: it contains the disc).
constexpr int kCircleSides = 16;

// `base.footprint` (docs/robot-config.md): `polygon` (convex, base frame) or `circle` (radius about
// the base axis), `height` and an optional `bottom`.
robot::BaseFootprint readFootprint(const YamlNode& f) {
  if (!f.isMap()) f.fail("expected a mapping with 'polygon' or 'circle', and 'height'");
  f.allowOnly({"polygon", "circle", "height", "bottom"});
  if (f.has("polygon") == f.has("circle")) f.fail("expected exactly one of 'polygon' and 'circle'");
  robot::BaseFootprint fp;
  if (f.has("circle")) {
    const double r = f["circle"].asDoubleIn(kLengthRange) / std::cos(M_PI / kCircleSides);
    for (int k = 0; k < kCircleSides; ++k) {
      const double a = 2.0 * M_PI * k / kCircleSides;
      fp.polygon.emplace_back(r * std::cos(a), r * std::sin(a));
    }
  } else {
    const YamlNode poly = f["polygon"];
    if (!poly.isSequence() || poly.size() < 3) poly.fail("expected a list of >= 3 [x, y] points");
    for (std::size_t i = 0; i < poly.size(); ++i) {
      fp.polygon.push_back(poly.at(i).asVector2In(kCoordinateRange));
    }
    const std::size_t n = fp.polygon.size();
    double area = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d& a = fp.polygon[i];
      const Eigen::Vector2d& b = fp.polygon[(i + 1) % n];
      area += a.x() * b.y() - a.y() * b.x();
    }
    if (!(std::abs(area) > 1e-9)) poly.fail("the polygon has no area");
    if (area < 0.0) std::reverse(fp.polygon.begin(), fp.polygon.end());
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d e1 = fp.polygon[(i + 1) % n] - fp.polygon[i];
      const Eigen::Vector2d e2 = fp.polygon[(i + 2) % n] - fp.polygon[(i + 1) % n];
      if (e1.x() * e2.y() - e1.y() * e2.x() < -1e-12) {
        poly.fail("the polygon is not convex (give its convex hull)");
      }
    }
  }
  fp.height = f["height"].asDoubleIn(kLengthRange);
  fp.bottom = f.getDoubleIn("bottom", 0.0, kCoordinateRange);
  return fp;
}

// `base:` (docs/robot-config.md): the base's motion model, speed limits, setup time and footprint.
robot::BaseModel readBase(const YamlNode& b) {
  if (!b.isMap()) b.fail("expected a mapping with 'motion', 'max_speed', 'max_yaw_rate', ...");
  b.allowOnly({"motion", "turning_radius", "reverse", "max_speed", "max_yaw_rate",
               "max_acceleration", "setup_time", "footprint"});
  robot::BaseModel base;
  const std::string motion = b["motion"].asString();
  if (motion == "holonomic") {
    base.motion = robot::BaseMotion::kHolonomic;
  } else if (motion == "diff_drive") {
    base.motion = robot::BaseMotion::kDiffDrive;
  } else if (motion == "car") {
    base.motion = robot::BaseMotion::kCar;
  } else {
    b["motion"].fail("unknown motion '" + motion + "' (expected holonomic | diff_drive | car)");
  }
  if (base.motion == robot::BaseMotion::kCar) {
    base.turning_radius = b["turning_radius"].asDoubleIn(kLengthRange);
    base.reverse = b.getBool("reverse", true);
  } else {
    for (const char* key : {"turning_radius", "reverse"}) {
      if (b.has(key)) b[key].fail("is only for motion: car (motion is '" + motion + "')");
    }
  }
  base.max_speed = b["max_speed"].asDoubleIn(kBaseSpeedRange);
  base.max_yaw_rate = b["max_yaw_rate"].asDoubleIn(kBaseYawRateRange);
  base.max_acceleration = b.getDoubleIn("max_acceleration", 0.0, kBaseAccelerationRange);
  base.setup_time = b.getDoubleIn("setup_time", 0.0, kSetupTimeRange);
  if (b.has("footprint")) base.footprint = readFootprint(b["footprint"]);
  return base;
}
}  // namespace

std::shared_ptr<const robot::RobotModel> loadRobotConfig(const std::filesystem::path& path) {
  const YamlNode root = YamlNode::loadFile(path);
  root.allowOnly({"name",
                  "urdf",
                  "srdf",
                  "package_roots",
                  "base_link",
                  "tool",
                  "planning_joints",
                  "locked_joints",
                  "couplings",
                  "transport",
                  "support_polygon",
                  "stability_margin",
                  "payload",
                  "acm",
                  "joint_limits",
                  "velocity_scale",
                  "acceleration_scale",
                  kVelocityFactor,
                  kAccelerationFactor,
                  "base"});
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
  tool.allowOnly({"link", "xyz", "rpy", "axis", "geometry", "width"});
  d.tool_link = tool["link"].asString();
  d.X_LT = geometry::poseFromXyzRpy(
      tool.getVector3In("xyz", Eigen::Vector3d::Zero(), kCoordinateRange), tool.getRpy("rpy"));
  d.tool_axis_T = tool.getVector3In("axis", Eigen::Vector3d::UnitZ(), kCoordinateRange);
  if (tool.has("width")) d.tool_width = tool.getDoubleIn("width", 0.0, kToolWidthRange);
  if (tool.has("geometry")) {
    // An extra collision shape of the tool link (so the ACM, the environment checks and the
    // robot hash treat it as link geometry). An unknown link is reported by RobotModel.
    robot::Shape shape = readToolGeometry(tool["geometry"]);
    shape.X_LS = d.X_LT * shape.X_LS;
    for (auto& link : d.links) {
      if (link.name == d.tool_link) link.collisions.push_back(shape);
    }
  }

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
      jc.offset = c.getDoubleIn("offset", 0.0, kJointValueRange);
      d.couplings.push_back(std::move(jc));
    }
  }
  if (root.has("support_polygon")) {
    const YamlNode poly = root["support_polygon"];
    if (!poly.isSequence()) poly.fail("expected a list of [x, y] points");
    for (std::size_t i = 0; i < poly.size(); ++i) {
      d.support_polygon.push_back(poly.at(i).asVector2In(kCoordinateRange));
    }
  }
  d.stability_margin = root.getDoubleIn("stability_margin", 0.0, kMarginRange);
  if (root.has("payload")) {
    const YamlNode p = root["payload"];
    p.allowOnly({"mass", "link", "xyz"});
    d.payload_mass = p["mass"].asDoubleIn(kMassRange);
    d.payload_link = p.getString("link", d.tool_link);
    d.payload_p_LC = p.getVector3In("xyz", Eigen::Vector3d::Zero(), kCoordinateRange);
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
  readLimits(root, d);
  if (root.has("base")) d.base = readBase(root["base"]);
  auto model = std::make_shared<const robot::RobotModel>(std::move(d));
  warnAboutModel(*model, path.string());
  return model;
}

}  // namespace placecover::io
