/// @file
/// Cross-checks placecover's forward kinematics and tool Jacobian against orocos-KDL on every
/// real robot description in the models directory (and on the repository's robot configs and a
/// synthetic URDF with non-trivial mimic joints). KDL is only a test oracle: this binary must
/// never load OMPL (dependency notes, gotcha 2), which a test below checks at run time.

#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/tree.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#ifdef PLACECOVER_HAVE_KDL_PARSER
#include <kdl_parser/kdl_parser.hpp>
#endif

#include "placecover/core/rng.hpp"
#include "placecover/io/robot_config.hpp"
#include "placecover/robot/kinematics.hpp"
#include "placecover/robot/robot_model.hpp"
#include "placecover/robot/urdf_loader.hpp"

namespace placecover {
namespace {

namespace fs = std::filesystem;
using robot::RobotData;
using robot::RobotDescription;
using robot::RobotModel;

constexpr double kTol = 1e-9;  // m, rad, and Jacobian entries (m/rad or rad/rad)
constexpr int kRandomConfigs = 200;

// End-effector links to test per URDF file stem (INDEX.md "EE link for coverage", plus links whose
// chain contains prismatic or mimic joints). Unknown robots use the loader's default tool link.
const std::map<std::string, std::vector<std::string>>& toolLinksByRobot() {
  static const std::map<std::string, std::vector<std::string>> kTools = {
      {"panda", {"panda_link8", "panda_hand", "panda_rightfinger"}},
      {"pr2",
       {"r_gripper_tool_frame", "l_gripper_tool_frame", "r_wrist_roll_link",
        "r_gripper_l_finger_tip_frame"}},
      {"fetch", {"gripper_link", "wrist_roll_link", "l_gripper_finger_link"}},
      {"ur5", {"tool0", "ee_link"}},
      {"tiago", {"arm_tool_link", "hand_palm_link", "hand_tool_link"}},
      {"tiago_no_hand", {"arm_tool_link"}},
      {"husky_dual_ur5",
       {"l_ur5_arm_tool0", "r_ur5_arm_tool0", "l_ur5_arm_ee_link", "r_ur5_arm_ee_link"}},
  };
  return kTools;
}

fs::path modelsDir() {
  if (const char* env = std::getenv("PLACECOVER_MODELS_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  return fs::path(PLACECOVER_SOURCE_DIR) / ".." / "shared" / "models";
}

fs::path sourceDir() {
  if (const char* env = std::getenv("PLACECOVER_SOURCE_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  return PLACECOVER_SOURCE_DIR;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Every <folder>/*.urdf except the byte-identical upstream copies (*.orig.urdf), sorted.
std::vector<fs::path> modelUrdfs(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& sub : fs::directory_iterator(dir)) {
    if (!sub.is_directory()) continue;
    for (const auto& f : fs::directory_iterator(sub.path())) {
      const std::string name = f.path().filename().string();
      if (f.is_regular_file() && endsWith(name, ".urdf") && !endsWith(name, ".orig.urdf")) {
        out.push_back(f.path());
      }
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// ---------------------------------------------------------------- KDL side

KDL::Frame toKdl(const urdf::Pose& p) {
  return {KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
          KDL::Vector(p.position.x, p.position.y, p.position.z)};
}

KDL::Vector toKdl(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

KDL::Rotation toKdl(const Eigen::Matrix3d& R) {
  return {R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)};
}

Eigen::Isometry3d toEigen(const KDL::Frame& F) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = F.M(r, c);
    X.translation()[r] = F.p(r);
  }
  return X;
}

// urdfdom -> KDL::Tree, written after kdl_parser's treeFromUrdfModel; used when kdl_parser is not
// installed, and cross-checked against kdl_parser when it is.
KDL::Joint ownKdlJoint(const urdf::Joint& j) {
  const KDL::Frame F = toKdl(j.parent_to_joint_origin_transform);
  const KDL::Vector axis(j.axis.x, j.axis.y, j.axis.z);
  switch (j.type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
      return {j.name, F.p, F.M * axis, KDL::Joint::RotAxis};
    case urdf::Joint::PRISMATIC:
      return {j.name, F.p, F.M * axis, KDL::Joint::TransAxis};
    default:
      return KDL::Joint(j.name, KDL::Joint::None);
  }
}

void addOwnChildren(const urdf::Link& link, KDL::Tree& tree) {
  for (const auto& child : link.child_links) {
    const urdf::Joint& j = *child->parent_joint;
    tree.addSegment(
        KDL::Segment(child->name, ownKdlJoint(j), toKdl(j.parent_to_joint_origin_transform)),
        link.name);
    addOwnChildren(*child, tree);
  }
}

KDL::Tree ownKdlTree(const urdf::ModelInterface& m) {
  KDL::Tree tree(m.getRoot()->name);
  addOwnChildren(*m.getRoot(), tree);
  return tree;
}

KDL::Tree kdlTree(const urdf::ModelInterface& m) {
#ifdef PLACECOVER_HAVE_KDL_PARSER
  KDL::Tree tree;
  EXPECT_TRUE(kdl_parser::treeFromUrdfModel(m, tree)) << "kdl_parser rejected " << m.getName();
  return tree;
#else
  return ownKdlTree(m);
#endif
}

urdf::ModelInterfaceSharedPtr parseWithUrdfdom(const std::string& xml) {
  urdf::ModelInterfaceSharedPtr m = urdf::parseURDF(xml);
  if (!m) throw std::runtime_error("urdfdom rejected the URDF");
  return m;
}

// ---------------------------------------------------------------- expected joint values

// Value of every movable joint and its derivative w.r.t. the planning vector q.
struct JointValues {
  std::map<std::string, double> value;
  std::map<std::string, Eigen::RowVectorXd> coef;
};
using ValueFn = std::function<void(const Eigen::VectorXd& q, JointValues& out)>;

double urdfLower(const urdf::Joint& j) {
  if (j.type == urdf::Joint::CONTINUOUS || !j.limits) return -std::numbers::pi;
  return j.limits->lower;
}
double urdfUpper(const urdf::Joint& j) {
  if (j.type == urdf::Joint::CONTINUOUS || !j.limits) return std::numbers::pi;
  return j.limits->upper;
}
bool movable(const urdf::Joint& j) { return j.type != urdf::Joint::FIXED; }

// Joint values computed straight from the URDF (not from our model): planning joints take q, URDF
// mimic joints follow value = multiplier * master + offset, locked joints their value, all other
// joints 0 clamped into their limits.
ValueFn urdfValueFn(urdf::ModelInterfaceSharedPtr m, std::vector<std::string> planning,
                    std::map<std::string, double> locked) {
  return [m = std::move(m), planning = std::move(planning), locked = std::move(locked)](
             const Eigen::VectorXd& q, JointValues& out) {
    out.value.clear();
    out.coef.clear();
    const auto np = static_cast<Eigen::Index>(planning.size());
    for (std::size_t i = 0; i < planning.size(); ++i) {
      out.value[planning[i]] = q[static_cast<Eigen::Index>(i)];
      out.coef[planning[i]] = Eigen::RowVectorXd::Unit(np, static_cast<Eigen::Index>(i));
    }
    std::function<void(const urdf::Joint&)> resolve = [&](const urdf::Joint& j) {
      if (out.value.count(j.name) != 0) return;
      if (j.mimic) {
        const urdf::Joint& master = *m->getJoint(j.mimic->joint_name);
        resolve(master);
        out.value[j.name] = j.mimic->multiplier * out.value[master.name] + j.mimic->offset;
        out.coef[j.name] = j.mimic->multiplier * out.coef[master.name];
      } else if (auto it = locked.find(j.name); it != locked.end()) {
        out.value[j.name] = it->second;
        out.coef[j.name] = Eigen::RowVectorXd::Zero(np);
      } else {
        out.value[j.name] = std::clamp(0.0, urdfLower(j), urdfUpper(j));
        out.coef[j.name] = Eigen::RowVectorXd::Zero(np);
      }
    };
    for (const auto& [name, j] : m->joints_) {
      if (movable(*j)) resolve(*j);
    }
  };
}

// Joint values taken from the model's own affine map (for robot configs with couplings).
ValueFn modelValueFn(const RobotModel& model) {
  return [&model](const Eigen::VectorXd& q, JointValues& out) {
    Eigen::VectorXd q_full;
    model.expand(q, q_full);
    for (int k = 0; k < model.numDofs(); ++k) {
      const std::string& name = model.joints()[static_cast<std::size_t>(model.dofJoint(k))].name;
      out.value[name] = q_full[k];
      out.coef[name] = model.couplingMatrix().row(k);
    }
  };
}

// ---------------------------------------------------------------- comparison

double rotationAngle(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond quat(R);
  return 2.0 * std::atan2(quat.vec().norm(), std::abs(quat.w()));
}

struct Errors {
  int configs = 0;
  double q_full = 0, tool_pos = 0, tool_rot = 0, link_pos = 0, link_rot = 0, jac = 0;
  std::string worst_link;

  void pose(const Eigen::Isometry3d& ours, const Eigen::Isometry3d& kdl, double& pos, double& rot) {
    pos = std::max(pos, (ours.translation() - kdl.translation()).norm());
    rot = std::max(rot, rotationAngle(ours.linear().transpose() * kdl.linear()));
  }
};

// Names of the movable joints of a chain, in chain order.
std::vector<std::string> chainJointNames(const KDL::Chain& chain) {
  std::vector<std::string> names;
  for (const auto& s : chain.segments) {
    if (s.getJoint().getType() != KDL::Joint::None) names.push_back(s.getJoint().getName());
  }
  return names;
}

// Runs FK / Jacobian on the lower and upper limit configurations, the transport configuration and
// kRandomConfigs uniform random configurations and records the largest deviations from KDL.
Errors compareWithKdl(const RobotModel& model, const KDL::Tree& tree, const ValueFn& values,
                      std::uint64_t seed) {
  Errors err;
  const std::string root = tree.getRootSegment()->first;
  const std::string base = model.links()[static_cast<std::size_t>(model.baseLink())].name;
  const std::string tool = model.links()[static_cast<std::size_t>(model.tool().link)].name;
  KDL::Chain chain;
  if (!tree.getChain(root, tool, chain)) {
    ADD_FAILURE() << "KDL has no chain " << root << " -> " << tool;
    return err;
  }
  KDL::TreeFkSolverPos_recursive tree_fk(tree);
  KDL::ChainFkSolverPos_recursive chain_fk(chain);
  KDL::ChainJntToJacSolver jac_solver(chain);
  KDL::JntArray q_tree(tree.getNrOfJoints());
  KDL::JntArray q_chain(chain.getNrOfJoints());
  KDL::Jacobian J_kdl(chain.getNrOfJoints());
  std::vector<std::pair<unsigned int, std::string>> tree_joints;
  for (const auto& [name, element] : tree.getSegments()) {
    const KDL::Joint& j = GetTreeElementSegment(element).getJoint();
    if (j.getType() != KDL::Joint::None) {
      tree_joints.emplace_back(GetTreeElementQNr(element), j.getName());
    }
  }
  const std::vector<std::string> chain_joints = chainJointNames(chain);
  EXPECT_EQ(tree_joints.size(), static_cast<std::size_t>(model.numDofs()));

  std::vector<Eigen::VectorXd> configs = {model.lowerLimits(), model.upperLimits(),
                                          model.transport()};
  Rng rng(seed);
  for (int c = 0; c < kRandomConfigs; ++c) {
    Eigen::VectorXd q(model.numPlanning());
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      q[i] = rng.uniform(model.lowerLimits()[i], model.upperLimits()[i]);
    }
    configs.push_back(q);
  }

  RobotData data(model);
  JointValues jv;
  const Eigen::Isometry3d& X_LT = model.tool().X_LT;
  for (const Eigen::VectorXd& q : configs) {
    values(q, jv);
    for (const auto& [q_nr, name] : tree_joints) q_tree(q_nr) = jv.value.at(name);
    for (std::size_t k = 0; k < chain_joints.size(); ++k) {
      q_chain(static_cast<unsigned int>(k)) = jv.value.at(chain_joints[k]);
    }

    forwardKinematics(model, data, q);
    for (int k = 0; k < model.numDofs(); ++k) {
      const std::string& name = model.joints()[static_cast<std::size_t>(model.dofJoint(k))].name;
      err.q_full = std::max(err.q_full, std::abs(data.q_full[k] - jv.value.at(name)));
    }

    KDL::Frame F;
    EXPECT_GE(tree_fk.JntToCart(q_tree, F, base), 0);
    const Eigen::Isometry3d X_BR = toEigen(F).inverse();
    for (std::size_t i = 0; i < model.links().size(); ++i) {
      EXPECT_GE(tree_fk.JntToCart(q_tree, F, model.links()[i].name), 0) << model.links()[i].name;
      const double before = err.link_pos + err.link_rot;
      err.pose(data.X_BL[i], X_BR * toEigen(F), err.link_pos, err.link_rot);
      if (err.link_pos + err.link_rot > before) err.worst_link = model.links()[i].name;
    }

    EXPECT_GE(chain_fk.JntToCart(q_chain, F), 0);
    const Eigen::Isometry3d X_RL = toEigen(F);
    const Eigen::Isometry3d X_BT = X_BR * X_RL * X_LT;
    err.pose(data.X_BT, X_BT, err.tool_pos, err.tool_rot);
    toolForwardKinematics(model, data, q);
    err.pose(data.X_BT, X_BT, err.tool_pos, err.tool_rot);
    toolJacobian(model, data, q);
    err.pose(data.X_BT, X_BT, err.tool_pos, err.tool_rot);

    // KDL: root frame, reference point at the tool link origin. Move it to the tool origin, express
    // it in the base frame, then fold joint columns into planning columns (mimic, couplings).
    EXPECT_GE(jac_solver.JntToJac(q_chain, J_kdl), 0);
    J_kdl.changeRefPoint(toKdl(Eigen::Vector3d(X_RL.linear() * X_LT.translation())));
    J_kdl.changeBase(toKdl(Eigen::Matrix3d(X_BR.linear())));
    Eigen::Matrix<double, 6, Eigen::Dynamic> J_expected =
        Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, model.numPlanning());
    for (std::size_t k = 0; k < chain_joints.size(); ++k) {
      J_expected += J_kdl.data.col(static_cast<Eigen::Index>(k)) * jv.coef.at(chain_joints[k]);
    }
    err.jac = std::max(err.jac, (J_expected - data.J).cwiseAbs().maxCoeff());
    ++err.configs;
  }
  return err;
}

void expectWithinTolerance(const Errors& e, const std::string& label) {
  std::printf(
      "[ oracle ] %-58s %4d cfg  q %.1e  tool %.1e m %.1e rad  links %.1e m %.1e rad  J %.1e\n",
      label.c_str(), e.configs, e.q_full, e.tool_pos, e.tool_rot, e.link_pos, e.link_rot, e.jac);
  EXPECT_GT(e.configs, 0) << label;
  EXPECT_LE(e.q_full, kTol) << label << ": joint values differ from the URDF mimic/locked rules";
  EXPECT_LE(e.tool_pos, kTol) << label << ": tool position";
  EXPECT_LE(e.tool_rot, kTol) << label << ": tool orientation";
  EXPECT_LE(e.link_pos, kTol) << label << ": link position (worst link " << e.worst_link << ")";
  EXPECT_LE(e.link_rot, kTol) << label << ": link orientation (worst link " << e.worst_link << ")";
  EXPECT_LE(e.jac, kTol) << label << ": tool Jacobian";
}

// ---------------------------------------------------------------- test cases per URDF

// Movable joints on the root -> link path, in order (from urdfdom).
std::vector<const urdf::Joint*> urdfChain(const urdf::ModelInterface& m, const std::string& link) {
  std::vector<const urdf::Joint*> chain;
  for (auto l = m.getLink(link); l && l->parent_joint; l = l->getParent()) {
    chain.push_back(l->parent_joint.get());
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

// Variant 1: base = root, tool = the link itself, planning = every movable non-mimic joint.
void checkAllJoints(const urdf::ModelInterfaceSharedPtr& m, const KDL::Tree& tree,
                    RobotDescription d, const std::string& tool, const std::string& label) {
  d.base_link = m->getRoot()->name;
  d.tool_link = tool;
  d.X_LT = Eigen::Isometry3d::Identity();
  d.planning_joints.clear();
  for (const auto& [name, j] : m->joints_) {
    if (movable(*j) && !j->mimic) d.planning_joints.push_back(name);
  }
  const RobotModel model(d);
  ASSERT_EQ(model.planningJointNames(), d.planning_joints);
  const ValueFn fn = urdfValueFn(m, d.planning_joints, {});
  expectWithinTolerance(compareWithKdl(model, tree, fn, 11), label + " all-joints");
}

// Variant 2: base = a link a third of the way down the tool chain (moved by locked joints), a
// non-trivial tool offset, planning = the remaining non-mimic chain joints, every other movable
// non-mimic joint locked at a random value within its limits.
void checkLockedBaseOffset(const urdf::ModelInterfaceSharedPtr& m, const KDL::Tree& tree,
                           RobotDescription d, const std::string& tool, const std::string& label) {
  const auto chain = urdfChain(*m, tool);
  std::vector<const urdf::Joint*> movable_chain;
  for (const auto* j : chain) {
    if (movable(*j)) movable_chain.push_back(j);
  }
  std::size_t k = movable_chain.size() / 3;
  std::string base = m->getRoot()->name;
  // A mimic joint in the base chain could follow a planning joint: keep the root as base then.
  const bool mimic_in_base = std::any_of(movable_chain.begin(), movable_chain.begin() + k,
                                         [](const urdf::Joint* j) { return j->mimic != nullptr; });
  if (mimic_in_base) k = 0;
  if (k > 0) base = movable_chain[k]->parent_link_name;
  std::vector<std::string> base_chain_names;
  for (const auto* j : urdfChain(*m, base)) base_chain_names.push_back(j->name);
  auto onBaseChain = [&](const std::string& n) {
    return std::find(base_chain_names.begin(), base_chain_names.end(), n) != base_chain_names.end();
  };
  std::vector<std::string> planning;
  for (const auto* j : movable_chain) {
    if (!j->mimic && !onBaseChain(j->name)) planning.push_back(j->name);
  }
  if (planning.empty()) {
    std::printf("[ oracle ] %s locked-base-offset: no planning joint left, skipped\n",
                label.c_str());
    return;
  }
  Rng rng(deriveSeed(7, {chain.size()}));
  std::map<std::string, double> locked;
  for (const auto& [name, j] : m->joints_) {
    if (!movable(*j) || j->mimic) continue;
    if (std::find(planning.begin(), planning.end(), name) != planning.end()) continue;
    locked[name] = rng.uniform(urdfLower(*j), urdfUpper(*j));
  }
  d.base_link = base;
  d.tool_link = tool;
  d.X_LT = Eigen::Translation3d(0.03, -0.05, 0.12) *
           Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, -1.0, 0.4).normalized());
  d.planning_joints = planning;
  d.locked_values.assign(locked.begin(), locked.end());
  const RobotModel model(d);
  const ValueFn fn = urdfValueFn(m, planning, locked);
  expectWithinTolerance(compareWithKdl(model, tree, fn, 23),
                        label + " base=" + base + " locked+offset");
}

void checkUrdf(const fs::path& path) {
  SCOPED_TRACE(path.string());
  const urdf::ModelInterfaceSharedPtr m = parseWithUrdfdom(readFile(path));
  const KDL::Tree tree = kdlTree(*m);
  const RobotDescription d = robot::loadUrdf(path);
  const std::string stem = path.stem().string();
  std::vector<std::string> tools;
  if (auto it = toolLinksByRobot().find(stem); it != toolLinksByRobot().end()) {
    tools = it->second;
  } else {
    std::printf("[ oracle ] %s: no end-effector list, using the default tool link %s\n",
                stem.c_str(), d.tool_link.c_str());
    tools = {d.tool_link};
  }
  for (const auto& tool : tools) {
    SCOPED_TRACE(tool);
    ASSERT_TRUE(m->getLink(tool)) << stem << " has no link " << tool;
    const std::string label = stem + "/";
    checkAllJoints(m, tree, d, tool, label + tool);
    checkLockedBaseOffset(m, tree, d, tool, label + tool);
  }
}

// ---------------------------------------------------------------- tests

TEST(KdlOracle, ProcessDoesNotLoadOmpl) {
  std::ifstream maps("/proc/self/maps");
  if (!maps) GTEST_SKIP() << "/proc/self/maps not readable";
  std::string line;
  while (std::getline(maps, line)) {
    EXPECT_EQ(line.find("libompl"), std::string::npos)
        << "the KDL oracle must not share a process with OMPL: " << line;
  }
}

TEST(KdlOracle, EveryModelUrdfMatchesKdl) {
  const fs::path dir = modelsDir();
  if (!fs::is_directory(dir)) {
    std::printf(
        "\n*** SKIPPED: PLACECOVER_MODELS_DIR %s not found: the KDL oracle did not run on "
        "real robots ***\n\n",
        dir.string().c_str());
    GTEST_SKIP() << "PLACECOVER_MODELS_DIR " << dir << " not found";
  }
  const auto urdfs = modelUrdfs(dir);
  ASSERT_FALSE(urdfs.empty()) << "no URDF in " << dir;
  for (const auto& p : urdfs) checkUrdf(p);
}

// Non-unit axes, large rpy angles, mimic with multiplier/offset, a mimic of a mimic, a prismatic
// mimic with a negative axis, and a side branch: cases the real models do not have.
constexpr const char* kSyntheticUrdf = R"(<robot name="synthetic">
  <link name="root"/><link name="a"/><link name="b"/><link name="c"/><link name="d"/>
  <link name="e"/><link name="f"/><link name="tip"/><link name="side"/>
  <joint name="j1" type="revolute"><parent link="root"/><child link="a"/>
    <origin xyz="0.1 -0.2 0.3" rpy="0.4 -1.2 2.9"/><axis xyz="1 1 0"/>
    <limit lower="-2" upper="2.5" effort="1" velocity="1"/></joint>
  <joint name="j2" type="prismatic"><parent link="a"/><child link="b"/>
    <origin xyz="0 0.5 0" rpy="3.0 0.1 -0.7"/><axis xyz="0 -1 0"/>
    <limit lower="-0.3" upper="0.6" effort="1" velocity="1"/></joint>
  <joint name="j3" type="revolute"><parent link="b"/><child link="c"/>
    <origin xyz="0.2 0 0.1" rpy="1.5707963 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
    <mimic joint="j1" multiplier="-2" offset="0.3"/></joint>
  <joint name="j4" type="prismatic"><parent link="c"/><child link="d"/>
    <origin xyz="0 0 0.4" rpy="0 0.3 0"/><axis xyz="0 0 -3"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
    <mimic joint="j2" multiplier="0.5" offset="-0.1"/></joint>
  <joint name="j5" type="continuous"><parent link="d"/><child link="e"/>
    <origin xyz="-0.1 0.05 0.2" rpy="-2.5 0.8 1.1"/><axis xyz="0.3 -0.4 0.5"/></joint>
  <joint name="j6" type="revolute"><parent link="e"/><child link="f"/>
    <origin xyz="0 0.1 0" rpy="0 0 0.5"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
    <mimic joint="j3" multiplier="1.5" offset="0.2"/></joint>
  <joint name="j7" type="revolute"><parent link="f"/><child link="g"/>
    <origin xyz="0.05 0 0.1" rpy="0.2 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-1.5" upper="1.5" effort="1" velocity="1"/></joint>
  <link name="g"/>
  <joint name="tip_fixed" type="fixed"><parent link="g"/><child link="tip"/>
    <origin xyz="0.0 0.0 0.15" rpy="0.1 0.2 0.3"/></joint>
  <joint name="side_joint" type="revolute"><parent link="b"/><child link="side"/>
    <origin xyz="0 -0.3 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)";

TEST(KdlOracle, SyntheticMimicChainMatchesKdl) {
  const urdf::ModelInterfaceSharedPtr m = parseWithUrdfdom(kSyntheticUrdf);
  const KDL::Tree tree = kdlTree(*m);
  const RobotDescription d =
      robot::parseUrdf(kSyntheticUrdf, "synthetic", fs::temp_directory_path());
  for (const std::string tool : {"tip", "side", "d"}) {
    SCOPED_TRACE(tool);
    checkAllJoints(m, tree, d, tool, "synthetic/" + tool);
    checkLockedBaseOffset(m, tree, d, tool, "synthetic/" + tool);
  }
}

#ifdef PLACECOVER_HAVE_KDL_PARSER
// Keeps the fallback converter honest: it must build the same tree as kdl_parser.
TEST(KdlOracle, OwnConverterAgreesWithKdlParser) {
  const fs::path dir = modelsDir();
  if (!fs::is_directory(dir)) GTEST_SKIP() << "PLACECOVER_MODELS_DIR " << dir << " not found";
  for (const auto& p : modelUrdfs(dir)) {
    SCOPED_TRACE(p.string());
    const auto m = parseWithUrdfdom(readFile(p));
    const KDL::Tree a = kdlTree(*m);
    const KDL::Tree b = ownKdlTree(*m);
    ASSERT_EQ(a.getNrOfJoints(), b.getNrOfJoints());
    ASSERT_EQ(a.getNrOfSegments(), b.getNrOfSegments());
    KDL::TreeFkSolverPos_recursive fa(a);
    KDL::TreeFkSolverPos_recursive fb(b);
    KDL::JntArray qa(a.getNrOfJoints());
    KDL::JntArray qb(b.getNrOfJoints());
    Rng rng(5);
    std::map<std::string, double> value;
    for (const auto& [name, j] : m->joints_) value[name] = rng.uniform(-1.0, 1.0);
    for (const auto& [name, e] : a.getSegments()) {
      const KDL::Joint& j = GetTreeElementSegment(e).getJoint();
      if (j.getType() != KDL::Joint::None) qa(GetTreeElementQNr(e)) = value[j.getName()];
    }
    for (const auto& [name, e] : b.getSegments()) {
      const KDL::Joint& j = GetTreeElementSegment(e).getJoint();
      if (j.getType() != KDL::Joint::None) qb(GetTreeElementQNr(e)) = value[j.getName()];
    }
    for (const auto& [name, e] : a.getSegments()) {
      KDL::Frame Fa;
      KDL::Frame Fb;
      ASSERT_GE(fa.JntToCart(qa, Fa, name), 0);
      ASSERT_GE(fb.JntToCart(qb, Fb, name), 0) << name;
      EXPECT_TRUE(KDL::Equal(Fa, Fb, 1e-12)) << name;
    }
  }
}
#endif

// The repository's robot configs (robots/*/robot.yaml): tool offsets, locked joints and
// couplings come from the model; FK and Jacobian are checked against KDL.
TEST(KdlOracle, RobotConfigsMatchKdl) {
  const fs::path dir = sourceDir() / "robots";
  std::vector<fs::path> configs;
  if (fs::is_directory(dir)) {
    for (const auto& sub : fs::directory_iterator(dir)) {
      const fs::path cfg = sub.path() / "robot.yaml";
      if (fs::is_regular_file(cfg)) configs.push_back(cfg);
    }
  }
  std::sort(configs.begin(), configs.end());
  if (configs.empty()) GTEST_SKIP() << "no robots/*/robot.yaml under " << sourceDir();
  int checked = 0;
  for (const auto& cfg : configs) {
    SCOPED_TRACE(cfg.string());
    const fs::path urdf_path =
        cfg.parent_path() / YAML::LoadFile(cfg.string())["urdf"].as<std::string>();
    // Configs of the real models in ../shared/models (robots/fetch) need that folder.
    if (!fs::is_regular_file(urdf_path)) continue;
    const auto model = io::loadRobotConfig(cfg);
    ++checked;
    const auto m = parseWithUrdfdom(readFile(urdf_path));
    const KDL::Tree tree = kdlTree(*m);
    expectWithinTolerance(compareWithKdl(*model, tree, modelValueFn(*model), 31),
                          cfg.parent_path().filename().string() + "/robot.yaml");
  }
  EXPECT_GE(checked, 2) << "the bundled robots (humanoid, manlift) must always be checked";
}

}  // namespace
}  // namespace placecover
