#include "placecover/robot/robot_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>

#include "placecover/core/error.hpp"
#include "placecover/core/hash.hpp"
#include "placecover/core/limits.hpp"

namespace placecover::robot {

namespace {
std::string fmtNum(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}
}  // namespace

RobotModel::RobotModel(RobotDescription d) : name_(d.name), source_(d.source) {
  resolveTree(d);
  resolveDofs(d);
  resolveTool(d);
  resolveMisc(d);
  computeHash();
}

const char* toString(BaseMotion motion) {
  switch (motion) {
    case BaseMotion::kHolonomic:
      return "holonomic";
    case BaseMotion::kDiffDrive:
      return "diff_drive";
    case BaseMotion::kCar:
      return "car";
    case BaseMotion::kNone:
      break;
  }
  return "none";
}

void RobotModel::fail(const std::string& what) const {
  throw ParseError(source_.empty() ? name_ : source_, what);
}

int RobotModel::linkIndex(const std::string& name) const {
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int RobotModel::jointIndex(const std::string& name) const {
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

std::vector<std::string> RobotModel::planningJointNames() const {
  std::vector<std::string> names;
  for (int j : planning_joints_) names.push_back(joints_[static_cast<std::size_t>(j)].name);
  return names;
}

bool RobotModel::withinLimits(const Eigen::VectorXd& q, double eps) const {
  if (continuous_.empty()) {
    return ((q.array() >= lower_.array() - eps) && (q.array() <= upper_.array() + eps)).all();
  }
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    if (continuous_[static_cast<std::size_t>(i)]) continue;  // no stops: any angle
    if (!(q[i] >= lower_[i] - eps && q[i] <= upper_[i] + eps)) return false;
  }
  return true;
}

void RobotModel::expand(const Eigen::VectorXd& q, Eigen::VectorXd& q_full) const {
  q_full.noalias() = coupling_A_ * q;
  q_full += coupling_b_;
}

// Orders links topologically (root first) and joints so that each joint follows its parent's.
void RobotModel::resolveTree(RobotDescription& d) {
  if (d.links.empty()) fail("robot has no link");
  const std::size_t n = d.links.size();
  std::vector<int> parent_joint(n, -1);
  for (std::size_t j = 0; j < d.joints.size(); ++j) {
    const Joint& jt = d.joints[j];
    if (jt.child_link < 0 || static_cast<std::size_t>(jt.child_link) >= n || jt.parent_link < 0 ||
        static_cast<std::size_t>(jt.parent_link) >= n) {
      fail("joint '" + jt.name + "' connects unknown links");
    }
    if (parent_joint[static_cast<std::size_t>(jt.child_link)] >= 0) {
      fail("link '" + d.links[static_cast<std::size_t>(jt.child_link)].name +
           "' has two parent joints");
    }
    parent_joint[static_cast<std::size_t>(jt.child_link)] = static_cast<int>(j);
  }
  std::vector<int> roots;
  for (std::size_t i = 0; i < n; ++i) {
    if (parent_joint[i] < 0) roots.push_back(static_cast<int>(i));
  }
  if (roots.size() != 1) {
    fail("robot must have exactly one root link, found " + std::to_string(roots.size()));
  }
  std::vector<std::vector<int>> children(n);
  for (std::size_t j = 0; j < d.joints.size(); ++j) {
    children[static_cast<std::size_t>(d.joints[j].parent_link)].push_back(static_cast<int>(j));
  }
  std::vector<int> new_index(n, -1);
  std::vector<int> order{roots.front()};
  std::vector<int> joint_order;
  for (std::size_t k = 0; k < order.size(); ++k) {
    new_index[static_cast<std::size_t>(order[k])] = static_cast<int>(k);
    for (int j : children[static_cast<std::size_t>(order[k])]) {
      joint_order.push_back(j);
      order.push_back(d.joints[static_cast<std::size_t>(j)].child_link);
    }
  }
  if (order.size() != n) fail("robot kinematic graph has a cycle");
  for (int old : order) links_.push_back(std::move(d.links[static_cast<std::size_t>(old)]));
  for (int j : joint_order) {
    Joint jt = d.joints[static_cast<std::size_t>(j)];
    jt.parent_link = new_index[static_cast<std::size_t>(jt.parent_link)];
    jt.child_link = new_index[static_cast<std::size_t>(jt.child_link)];
    if (jt.type != JointType::kFixed) {
      if (!jt.axis.allFinite() || jt.axis.norm() < 1e-12) {
        fail("joint '" + jt.name + "' has no axis");
      }
      jt.axis.normalize();
    }
    if (jt.type == JointType::kContinuous) {
      jt.lower = -std::numbers::pi;
      jt.upper = std::numbers::pi;
    }
    if (!std::isfinite(jt.lower) || !std::isfinite(jt.upper)) {
      fail("joint '" + jt.name + "' has a non-finite limit");
    }
    if (jt.type != JointType::kFixed && (std::abs(jt.lower) > limits::kMaxJointLimit ||
                                         std::abs(jt.upper) > limits::kMaxJointLimit)) {
      fail("joint '" + jt.name + "' has limits [" + fmtNum(jt.lower) + ", " + fmtNum(jt.upper) +
           "] beyond +-" + fmtNum(limits::kMaxJointLimit) + " (rad or m; docs/limits.md)");
    }
    if (jt.type != JointType::kFixed && jt.lower > jt.upper) {
      fail("joint '" + jt.name + "' has lower limit " + fmtNum(jt.lower) + " > upper limit " +
           fmtNum(jt.upper));
    }
    joints_.push_back(std::move(jt));
  }
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    links_[static_cast<std::size_t>(joints_[j].child_link)].parent_joint = static_cast<int>(j);
  }
  links_[0].parent_joint = -1;
}

// Assigns full-vector indices and builds the affine map q_full = A q + b from planning joints,
// couplings, URDF mimic and locked values (in that priority).
void RobotModel::resolveDofs(const RobotDescription& d) {
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    if (joints_[j].type == JointType::kFixed) continue;
    joints_[j].dof = static_cast<int>(dof_joint_.size());
    dof_joint_.push_back(static_cast<int>(j));
  }
  const int nd = numDofs();
  if (d.planning_joints.empty()) fail("no planning joints given");
  std::vector<int> planning_of_dof(static_cast<std::size_t>(nd), -1);
  for (const auto& name : d.planning_joints) {
    const int j = jointIndex(name);
    if (j < 0) fail("planning joint '" + name + "' is not a joint of the robot");
    const Joint& jt = joints_[static_cast<std::size_t>(j)];
    if (jt.type == JointType::kFixed) fail("planning joint '" + name + "' is a fixed joint");
    if (!jt.mimic_joint.empty()) {
      fail("planning joint '" + name + "' is a URDF mimic joint of '" + jt.mimic_joint +
           "' (planning it would drop the mimic relation): plan '" + jt.mimic_joint +
           "' instead, or use a coupling");
    }
    if (planning_of_dof[static_cast<std::size_t>(jt.dof)] >= 0) {
      fail("planning joint '" + name + "' is listed twice");
    }
    planning_of_dof[static_cast<std::size_t>(jt.dof)] = static_cast<int>(planning_joints_.size());
    planning_joints_.push_back(j);
    planning_dofs_.push_back(jt.dof);
  }
  const int np = numPlanning();
  coupling_A_ = Eigen::MatrixXd::Zero(nd, np);
  coupling_b_ = Eigen::VectorXd::Zero(nd);
  dof_lower_.resize(nd);
  dof_upper_.resize(nd);
  for (int k = 0; k < nd; ++k) {
    dof_lower_[k] =
        joints_[static_cast<std::size_t>(dof_joint_[static_cast<std::size_t>(k)])].lower;
    dof_upper_[k] =
        joints_[static_cast<std::size_t>(dof_joint_[static_cast<std::size_t>(k)])].upper;
  }
  std::map<std::string, const JointCoupling*> coupling_of;
  for (const auto& c : d.couplings) {
    const int j = jointIndex(c.joint);
    if (j < 0) fail("coupling of unknown joint '" + c.joint + "'");
    if (joints_[static_cast<std::size_t>(j)].type == JointType::kFixed) {
      fail("coupled joint '" + c.joint + "' is a fixed joint");
    }
    if (planning_of_dof[static_cast<std::size_t>(joints_[static_cast<std::size_t>(j)].dof)] >= 0) {
      fail("coupled joint '" + c.joint + "' is also a planning joint");
    }
    if (coupling_of.count(c.joint) != 0) fail("joint '" + c.joint + "' has two couplings");
    if (!std::isfinite(c.offset)) fail("coupling of '" + c.joint + "' has a non-finite offset");
    for (const auto& [term, coef] : c.terms) {
      const int tj = jointIndex(term);
      if (tj < 0) fail("coupling of '" + c.joint + "' refers to unknown joint '" + term + "'");
      const int tdof = joints_[static_cast<std::size_t>(tj)].dof;
      if (tdof < 0 || planning_of_dof[static_cast<std::size_t>(tdof)] < 0) {
        fail("coupling of '" + c.joint + "' refers to '" + term +
             "', which is not a planning joint");
      }
      if (!std::isfinite(coef)) fail("coupling of '" + c.joint + "' has a non-finite coefficient");
    }
    coupling_of[c.joint] = &c;
  }
  std::map<std::string, double> locked;
  for (const auto& [name, value] : d.locked_values) {
    const int j = jointIndex(name);
    if (j < 0) fail("locked joint '" + name + "' is not a joint of the robot");
    if (!std::isfinite(value)) fail("locked joint '" + name + "' has a non-finite value");
    const int dof = joints_[static_cast<std::size_t>(j)].dof;
    if (dof >= 0 && planning_of_dof[static_cast<std::size_t>(dof)] >= 0) {
      fail("joint '" + name + "' is both a planning joint and a locked joint");
    }
    if (coupling_of.count(name) != 0) {
      fail("joint '" + name + "' is both a coupled joint and a locked joint");
    }
    locked[name] = value;
  }
  // Resolve each dof recursively (mimic chains), detecting cycles.
  std::vector<int> state(static_cast<std::size_t>(nd), 0);  // 0 todo, 1 in progress, 2 done
  std::function<void(int)> resolve = [&](int k) {
    auto ks = static_cast<std::size_t>(k);
    if (state[ks] == 2) return;
    const Joint& jt = joints_[static_cast<std::size_t>(dof_joint_[ks])];
    if (state[ks] == 1) fail("mimic joints form a cycle at '" + jt.name + "'");
    state[ks] = 1;
    if (planning_of_dof[ks] >= 0) {
      coupling_A_(k, planning_of_dof[ks]) = 1.0;
    } else if (auto it = coupling_of.find(jt.name); it != coupling_of.end()) {
      for (const auto& [term, coef] : it->second->terms) {
        const int tdof = joints_[static_cast<std::size_t>(jointIndex(term))].dof;
        coupling_A_(k, planning_of_dof[static_cast<std::size_t>(tdof)]) += coef;
      }
      coupling_b_[k] = it->second->offset;
    } else if (!jt.mimic_joint.empty()) {
      const int mj = jointIndex(jt.mimic_joint);
      if (mj < 0 || joints_[static_cast<std::size_t>(mj)].dof < 0) {
        fail("joint '" + jt.name + "' mimics unknown joint '" + jt.mimic_joint + "'");
      }
      const int mk = joints_[static_cast<std::size_t>(mj)].dof;
      resolve(mk);
      coupling_A_.row(k) = jt.mimic_multiplier * coupling_A_.row(mk);
      coupling_b_[k] = jt.mimic_multiplier * coupling_b_[mk] + jt.mimic_offset;
    } else if (auto lt = locked.find(jt.name); lt != locked.end()) {
      coupling_b_[k] = lt->second;
    } else {
      coupling_b_[k] = std::clamp(0.0, jt.lower, jt.upper);
    }
    state[ks] = 2;
  };
  for (int k = 0; k < nd; ++k) resolve(k);
  dof_terms_.resize(static_cast<std::size_t>(nd));
  for (int k = 0; k < nd; ++k) {
    for (int i = 0; i < np; ++i) {
      if (coupling_A_(k, i) != 0.0) {
        dof_terms_[static_cast<std::size_t>(k)].emplace_back(i, coupling_A_(k, i));
      }
    }
  }

  lower_.resize(np);
  upper_.resize(np);
  transport_.resize(np);
  for (int i = 0; i < np; ++i) {
    const Joint& jt =
        joints_[static_cast<std::size_t>(planning_joints_[static_cast<std::size_t>(i)])];
    lower_[i] = jt.lower;
    upper_[i] = jt.upper;
    transport_[i] = std::clamp(0.0, jt.lower, jt.upper);
    if (jt.type == JointType::kContinuous) {
      continuous_.resize(static_cast<std::size_t>(np), false);
      continuous_[static_cast<std::size_t>(i)] = true;
    }
  }
  for (const auto& [name, value] : d.transport) {
    const int j = jointIndex(name);
    const int k = j < 0 ? -1 : joints_[static_cast<std::size_t>(j)].dof;
    if (k < 0 || planning_of_dof[static_cast<std::size_t>(k)] < 0) {
      fail("transport joint '" + name + "' is not a planning joint");
    }
    const int i = planning_of_dof[static_cast<std::size_t>(k)];
    if (!std::isfinite(value) || value < lower_[i] - 1e-9 || value > upper_[i] + 1e-9) {
      fail("transport value " + fmtNum(value) + " of '" + name + "' is outside its limits [" +
           fmtNum(lower_[i]) + ", " + fmtNum(upper_[i]) + "]");
    }
    transport_[i] = value;
  }
}

static std::vector<int> chainTo(const std::vector<Link>& links, const std::vector<Joint>& joints,
                                int link) {
  std::vector<int> chain;
  for (int l = link; links[static_cast<std::size_t>(l)].parent_joint >= 0;) {
    const int j = links[static_cast<std::size_t>(l)].parent_joint;
    chain.push_back(j);
    l = joints[static_cast<std::size_t>(j)].parent_link;
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

void RobotModel::resolveTool(const RobotDescription& d) {
  base_link_ = d.base_link.empty() ? 0 : linkIndex(d.base_link);
  if (base_link_ < 0) fail("unknown base link '" + d.base_link + "'");
  tool_.link = linkIndex(d.tool_link);
  if (tool_.link < 0) fail("unknown tool link '" + d.tool_link + "'");
  if (!d.X_LT.matrix().allFinite()) fail("tool offset is not finite");
  tool_.X_LT = d.X_LT;
  if (!d.tool_axis_T.allFinite() || d.tool_axis_T.norm() < 1e-9) fail("tool axis is zero");
  tool_.axis_T = d.tool_axis_T.normalized();
  tool_chain_ = chainTo(links_, joints_, tool_.link);
  base_chain_ = chainTo(links_, joints_, base_link_);
  Eigen::Isometry3d X_RB = Eigen::Isometry3d::Identity();
  for (int j : base_chain_) {
    const Joint& jt = joints_[static_cast<std::size_t>(j)];
    X_RB = X_RB * jt.X_PJ;
    if (jt.dof >= 0) {
      const double v = coupling_b_[jt.dof];
      if (jt.type == JointType::kPrismatic) {
        X_RB.translate(jt.axis * v);
      } else {
        X_RB.rotate(Eigen::AngleAxisd(v, jt.axis));
      }
    }
  }
  X_BR_ = X_RB.inverse();
  for (int j : base_chain_) {
    const int dof = joints_[static_cast<std::size_t>(j)].dof;
    if (dof >= 0 && !coupling_A_.row(dof).isZero()) {
      fail("base link '" + d.base_link + "' moves with planning joint via '" +
           joints_[static_cast<std::size_t>(j)].name + "'");
    }
  }
}

void RobotModel::resolveMisc(const RobotDescription& d) {
  base_ = d.base;
  tool_width_ = d.tool_width;
  for (const auto& [a, b] : d.disabled_collisions) {
    const int ia = linkIndex(a);
    const int ib = linkIndex(b);
    if (ia < 0 || ib < 0) {
      fail("disabled collision pair names unknown link '" + (ia < 0 ? a : b) + "'");
    }
    disabled_.emplace_back(std::min(ia, ib), std::max(ia, ib));
  }
  std::sort(disabled_.begin(), disabled_.end());
  disabled_.erase(std::unique(disabled_.begin(), disabled_.end()), disabled_.end());

  support_ = d.support_polygon;
  if (!support_.empty()) {
    if (support_.size() < 3) fail("support polygon needs at least 3 points");
    double area2 = 0.0;
    for (std::size_t i = 0; i < support_.size(); ++i) {
      const auto& p = support_[i];
      const auto& q = support_[(i + 1) % support_.size()];
      if (!p.allFinite()) fail("support polygon has a non-finite point");
      area2 += p.x() * q.y() - q.x() * p.y();
    }
    if (std::abs(area2) < 1e-12) fail("support polygon has zero area");
    if (area2 < 0) std::reverse(support_.begin(), support_.end());
    for (std::size_t i = 0; i < support_.size(); ++i) {
      const Eigen::Vector2d e1 = support_[(i + 1) % support_.size()] - support_[i];
      const Eigen::Vector2d e2 =
          support_[(i + 2) % support_.size()] - support_[(i + 1) % support_.size()];
      if (e1.x() * e2.y() - e1.y() * e2.x() < -1e-12) fail("support polygon is not convex");
    }
  }
  if (!std::isfinite(d.stability_margin) || d.stability_margin < 0) {
    fail("stability margin must be >= 0, got " + fmtNum(d.stability_margin));
  }
  margin_ = d.stability_margin;
  acm_mode_ = d.acm_mode;
  const auto scale = [this](double v, const char* what) {
    if (!(v > 0.0 && v <= 1.0)) fail(std::string(what) + " must be in (0, 1], got " + fmtNum(v));
    return v;
  };
  velocity_scale_ = scale(d.velocity_scale, "velocity scale");
  acceleration_scale_ = scale(d.acceleration_scale, "acceleration scale");
  if (!std::isfinite(d.payload_mass) || d.payload_mass < 0) {
    fail("payload mass must be >= 0, got " + fmtNum(d.payload_mass));
  }
  payload_.mass = d.payload_mass;
  payload_.p_LC = d.payload_p_LC;
  if (d.payload_mass > 0) {
    payload_.link = d.payload_link.empty() ? tool_.link : linkIndex(d.payload_link);
    if (payload_.link < 0) fail("unknown payload link '" + d.payload_link + "'");
  }
  total_mass_ = payload_.mass;
  for (const auto& l : links_) {
    if (!std::isfinite(l.inertial.mass) || l.inertial.mass < 0) {
      fail("link '" + l.name + "' has mass " + fmtNum(l.inertial.mass));
    }
    total_mass_ += l.inertial.mass;
  }
}

namespace {
void hashPose(Hasher& h, const Eigen::Isometry3d& X) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 4; ++j) h.value(X.matrix()(i, j));
  }
}

/// FNV hash of a file's bytes; a marker hash when the file cannot be read (the collision model
/// reports that file when it loads the mesh).
std::uint64_t fileContentHash(const std::filesystem::path& path) {
  Hasher h;
  std::error_code ec;
  std::ifstream in;
  if (std::filesystem::is_regular_file(path, ec)) in.open(path, std::ios::binary);
  if (!in) {
    h.str("unreadable");
    return h.digest();
  }
  std::array<char, 1 << 16> buf{};
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    h.bytes(buf.data(), static_cast<std::size_t>(in.gcount()));
  }
  return h.digest();
}
}  // namespace

void RobotModel::computeHash() {
  Hasher h;
  h.str("placecover-robot-v2");
  h.str(name_);
  std::map<std::filesystem::path, std::uint64_t> mesh_contents;  // links often share a mesh
  for (const auto& l : links_) {
    h.str(l.name);
    h.value(l.parent_joint);
    for (const auto& s : l.collisions) {
      h.value(static_cast<int>(s.type));
      for (int i = 0; i < 3; ++i) h.value(s.size[i]);
      for (int i = 0; i < 3; ++i) h.value(s.scale[i]);
      h.str(s.mesh_path.filename().string());
      if (s.type == ShapeType::kMesh) {
        auto it = mesh_contents.find(s.mesh_path);
        if (it == mesh_contents.end()) {
          it = mesh_contents.emplace(s.mesh_path, fileContentHash(s.mesh_path)).first;
        }
        h.value(it->second);
      }
      hashPose(h, s.X_LS);
    }
  }
  for (const auto& j : joints_) {
    h.str(j.name);
    h.value(static_cast<int>(j.type));
    h.value(j.parent_link);
    h.value(j.child_link);
    hashPose(h, j.X_PJ);
    for (int i = 0; i < 3; ++i) h.value(j.axis[i]);
    h.value(j.lower);
    h.value(j.upper);
  }
  for (int j : planning_joints_) h.value(j);
  for (Eigen::Index i = 0; i < coupling_A_.size(); ++i) h.value(coupling_A_.data()[i]);
  for (Eigen::Index i = 0; i < coupling_b_.size(); ++i) h.value(coupling_b_[i]);
  h.value(base_link_);
  h.value(tool_.link);
  hashPose(h, tool_.X_LT);
  for (int i = 0; i < 3; ++i) h.value(tool_.axis_T[i]);
  for (const auto& [a, b] : disabled_) {
    h.value(a);
    h.value(b);
  }
  hash_ = h.digest();
}

}  // namespace placecover::robot
