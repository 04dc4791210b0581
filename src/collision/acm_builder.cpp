// Builds the allowed-collision matrix: adjacent and fixed-rigid pairs, SRDF and user pairs, static
// pairs (no planning joint in between), the optional "default" pairs, then the sampled
// never/always pairs (cached on disk; skipped for a robot with AcmMode::kConservative). The first
// reason found for a pair is kept.
#include <string>
#include <vector>

#include "acm_cache.hpp"
#include "fcl_types.hpp"
#include "placecover/core/error.hpp"
#include "placecover/core/log.hpp"
#include "placecover/core/rng.hpp"
#include "placecover/core/timer.hpp"
#include "placecover/robot/ik.hpp"
#include "placecover/robot/kinematics.hpp"

namespace placecover::collision {
namespace {

using LinkPairs = std::vector<std::pair<int, int>>;

/// Checks one link pair at the current (base frame) poses.
bool linksCollide(const CollisionModel::Robot& geom, CollisionData::Impl& data, int a, int b) {
  for (int i : geom.link_shapes[static_cast<std::size_t>(a)]) {
    for (int j : geom.link_shapes[static_cast<std::size_t>(b)]) {
      if (shapesCollide(data, i, j)) return true;
    }
  }
  return false;
}

bool hasGeometry(const CollisionModel::Robot& geom, int l) {
  return !geom.link_shapes[static_cast<std::size_t>(l)].empty();
}

/// Pairs (a < b) of links with geometry that are still checked.
LinkPairs checkedPairs(const CollisionModel::Robot& geom) {
  LinkPairs out;
  const int n = geom.acm.numLinks();
  for (int a = 0; a < n; ++a) {
    if (!hasGeometry(geom, a)) continue;
    for (int b = a + 1; b < n; ++b) {
      if (hasGeometry(geom, b) && !geom.acm.allowed(a, b)) out.emplace_back(a, b);
    }
  }
  return out;
}

/// Adjacent: links connected by a joint, skipping links without geometry (MoveIt's connection
/// graph: the neighbours of a geometry-less link are adjacent to each other).
void allowAdjacent(const robot::RobotModel& model, CollisionModel::Robot& geom) {
  const std::size_t n = model.links().size();
  std::vector<std::vector<int>> graph(n);
  for (const robot::Joint& j : model.joints()) {
    graph[static_cast<std::size_t>(j.parent_link)].push_back(j.child_link);
    graph[static_cast<std::size_t>(j.child_link)].push_back(j.parent_link);
  }
  for (int l = 0; l < static_cast<int>(n); ++l) {
    if (!hasGeometry(geom, l)) continue;
    std::vector<char> seen(n, 0);
    seen[static_cast<std::size_t>(l)] = 1;
    std::vector<int> stack = graph[static_cast<std::size_t>(l)];
    while (!stack.empty()) {
      const int m = stack.back();
      stack.pop_back();
      if (seen[static_cast<std::size_t>(m)]) continue;
      seen[static_cast<std::size_t>(m)] = 1;
      if (hasGeometry(geom, m)) {
        geom.acm.allow(l, m, AllowReason::kAdjacent);
        continue;
      }
      for (int k : graph[static_cast<std::size_t>(m)]) stack.push_back(k);
    }
  }
}

/// The farthest ancestor reachable through joints for which @p rigid holds.
template <typename Pred>
std::vector<int> rigidRoots(const robot::RobotModel& model, Pred rigid) {
  std::vector<int> root(model.links().size());
  for (std::size_t l = 0; l < root.size(); ++l) {
    int r = static_cast<int>(l);
    for (int j = model.links()[l].parent_joint; j >= 0 && rigid(model.joints()[j]);
         j = model.links()[static_cast<std::size_t>(r)].parent_joint) {
      r = model.joints()[static_cast<std::size_t>(j)].parent_link;
    }
    root[l] = r;
  }
  return root;
}

/// Rigid: links attached through a chain of fixed joints.
void allowRigid(const robot::RobotModel& model, CollisionModel::Robot& geom) {
  const auto root =
      rigidRoots(model, [](const robot::Joint& j) { return j.type == robot::JointType::kFixed; });
  for (const auto& [a, b] : checkedPairs(geom)) {
    if (root[static_cast<std::size_t>(a)] == root[static_cast<std::size_t>(b)]) {
      geom.acm.allow(a, b, AllowReason::kRigid);
    }
  }
}

/// Static: the relative pose does not depend on the planning joints (only fixed, locked or
/// constant joints in between); classified by one check at the transport configuration.
void allowStatic(const robot::RobotModel& model, CollisionModel::Robot& geom,
                 CollisionData::Impl& data, robot::RobotData& rd) {
  const Eigen::MatrixXd& A = model.couplingMatrix();
  const auto root = rigidRoots(model, [&A](const robot::Joint& j) {
    return j.type == robot::JointType::kFixed || j.dof < 0 || A.row(j.dof).isZero(0.0);
  });
  robot::forwardKinematics(model, rd, model.transport());
  updatePoses(geom, data, rd, Eigen::Isometry3d::Identity());
  for (const auto& [a, b] : checkedPairs(geom)) {
    const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
    if (root[ua] != root[ub]) continue;
    const bool hit = linksCollide(geom, data, a, b);
    geom.acm.allow(a, b, hit ? AllowReason::kStaticColliding : AllowReason::kStatic);
    if (hit) {
      log::warn("CollisionModel: links '" + model.links()[ua].name + "' and '" +
                model.links()[ub].name +
                "' always collide (no planning joint moves them apart); pair disabled");
    }
  }
}

void allowNamed(const robot::RobotModel& model, CollisionModel::Robot& geom,
                const std::vector<std::pair<std::string, std::string>>& pairs) {
  for (const auto& [na, nb] : pairs) {
    const int a = model.linkIndex(na), b = model.linkIndex(nb);
    if (a < 0 || b < 0) {
      throw InvalidArgument("CollisionSettings::allowed_pairs: robot '" + model.name() +
                            "' has no link '" + (a < 0 ? na : nb) + "'");
    }
    geom.acm.allow(a, b, AllowReason::kUser);
  }
}

void allowDefault(const robot::RobotModel& model, CollisionModel::Robot& geom,
                  CollisionData::Impl& data, robot::RobotData& rd) {
  robot::forwardKinematics(model, rd, model.transport());
  updatePoses(geom, data, rd, Eigen::Isometry3d::Identity());
  for (const auto& [a, b] : checkedPairs(geom)) {
    if (linksCollide(geom, data, a, b)) geom.acm.allow(a, b, AllowReason::kDefault);
  }
}

/// Samples random planning configurations; a pair is decided as soon as it was seen both
/// colliding and free. Returns the never (and, if enabled, always) colliding pairs.
std::vector<AllowedPair> samplePairs(const robot::RobotModel& model,
                                     const CollisionSettings& settings,
                                     const CollisionModel::Robot& geom, CollisionData::Impl& data,
                                     robot::RobotData& rd, const LinkPairs& candidates) {
  struct State {
    int a, b;
    bool hit = false, free = false;
  };
  std::vector<State> all;
  for (const auto& [a, b] : candidates) all.push_back({a, b});
  std::vector<std::size_t> active(all.size());
  for (std::size_t i = 0; i < active.size(); ++i) active[i] = i;
  Rng rng(deriveSeed(settings.acm_seed, {0xacULL}));
  Eigen::VectorXd q(model.numPlanning());
  for (int s = 0; s < settings.acm_samples && !active.empty(); ++s) {
    robot::randomConfiguration(model, rng, q);
    robot::forwardKinematics(model, rd, q);
    updatePoses(geom, data, rd, Eigen::Isometry3d::Identity());
    for (std::size_t k = 0; k < active.size();) {
      State& st = all[active[k]];
      (linksCollide(geom, data, st.a, st.b) ? st.hit : st.free) = true;
      const bool decided = st.hit && (st.free || !settings.disable_always_colliding);
      if (decided) {
        active[k] = active.back();
        active.pop_back();
      } else {
        ++k;
      }
    }
  }
  std::vector<AllowedPair> out;
  for (const State& st : all) {
    if (!st.hit) {
      out.push_back({st.a, st.b, AllowReason::kNever});
    } else if (!st.free && settings.disable_always_colliding) {
      out.push_back({st.a, st.b, AllowReason::kAlways});
    }
  }
  return out;
}

void allowSampled(const robot::RobotModel& model, const CollisionSettings& settings,
                  CollisionModel::Robot& geom, CollisionData::Impl& data, robot::RobotData& rd) {
  // Conservative mode checks every pair the structure and the SRDF do not rule out.
  if (model.acmMode() == robot::AcmMode::kConservative) return;
  const LinkPairs candidates = checkedPairs(geom);
  if (settings.acm_samples <= 0 || candidates.empty() || model.numPlanning() == 0) return;
  AcmInfo& info = geom.acm_info;
  info.sampled = true;
  info.samples = settings.acm_samples;
  std::uint64_t key = 0;
  std::optional<std::vector<AllowedPair>> pairs;
  if (settings.use_cache) {
    key = acmCacheKey(model, settings, candidates);
    info.cache_file = acmCacheFile(model, settings, key);
    pairs = readAcmCache(info.cache_file, key, model, candidates);
    info.from_cache = pairs.has_value();
  }
  if (!pairs) {
    pairs = samplePairs(model, settings, geom, data, rd, candidates);
    if (settings.use_cache) writeAcmCache(info.cache_file, key, model, info.samples, *pairs);
  }
  for (const AllowedPair& p : *pairs) geom.acm.allow(p.link_a, p.link_b, p.reason);
}

}  // namespace

void buildAcm(const robot::RobotModel& model, const CollisionSettings& settings,
              CollisionModel::Robot& geom) {
  Stopwatch sw;
  geom.acm = AllowedCollisionMatrix(static_cast<int>(model.links().size()));
  CollisionData::Impl data;
  initData(geom, data);
  robot::RobotData rd(model);

  allowAdjacent(model, geom);
  allowRigid(model, geom);
  for (const auto& [a, b] : model.disabledCollisions()) geom.acm.allow(a, b, AllowReason::kSrdf);
  allowNamed(model, geom, settings.allowed_pairs);
  allowStatic(model, geom, data, rd);
  if (settings.disable_default_colliding) allowDefault(model, geom, data, rd);
  allowSampled(model, settings, geom, data, rd);

  geom.checked_links = checkedPairs(geom);
  geom.checked_shapes.clear();
  for (const auto& [a, b] : geom.checked_links) {
    for (int i : geom.link_shapes[static_cast<std::size_t>(a)]) {
      for (int j : geom.link_shapes[static_cast<std::size_t>(b)]) {
        geom.checked_shapes.emplace_back(i, j);
      }
    }
  }
  geom.acm_info.seconds = sw.seconds();
  log::debug("CollisionModel: robot '" + model.name() +
             "': " + std::to_string(geom.checked_links.size()) + " link pairs checked, " +
             std::to_string(geom.acm.pairs().size()) + " allowed (" +
             std::to_string(geom.acm.count(AllowReason::kNever)) + " never colliding" +
             (geom.acm_info.from_cache ? ", from cache" : "") + ")");
}

}  // namespace placecover::collision
