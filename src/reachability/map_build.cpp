#include "placecover/reachability/map_build.hpp"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <utility>

#include "placecover/collision/collision.hpp"
#include "placecover/core/error.hpp"
#include "placecover/core/hash.hpp"
#include "placecover/core/limits.hpp"
#include "placecover/core/rng.hpp"
#include "placecover/core/timer.hpp"
#include "placecover/robot/ik.hpp"
#include "placecover/robot/joint_space.hpp"
#include "voxel_accumulator.hpp"

namespace placecover::reachability {

namespace {

// Bumped whenever the sampling, binning or quantisation changes (invalidates cached maps).
constexpr std::uint64_t kAlgorithmVersion = 1;
// Largest dense grid a build may produce (bytes of the position grid).
constexpr std::size_t kMaxVoxels = limits::kMaxVoxels;

void validate(const BuildSettings& s) {
  if (!(s.resolution > 0.0) || !std::isfinite(s.resolution)) {
    throw InvalidArgument("buildMap: expected a resolution > 0 m, got " +
                          std::to_string(s.resolution));
  }
  if (s.num_directions < kMinDirections || s.num_directions > kMaxDirections) {
    throw InvalidArgument("buildMap: expected " + std::to_string(kMinDirections) + ".." +
                          std::to_string(kMaxDirections) + " directions, got " +
                          std::to_string(s.num_directions));
  }
  if (s.samples == 0 || s.samples > limits::kMaxSamples) {
    throw InvalidArgument("buildMap: expected 1.." + std::to_string(limits::kMaxSamples) +
                          " samples (docs/limits.md), got " + std::to_string(s.samples));
  }
  if (s.threads < 0) {
    throw InvalidArgument("buildMap: expected threads >= 0, got " + std::to_string(s.threads));
  }
}

// Chunk indices at which the growth report is taken: doublings, then evenly spread ones.
std::vector<std::uint64_t> checkpointChunks(std::uint64_t num_chunks, int even) {
  std::set<std::uint64_t> ends{num_chunks};
  for (std::uint64_t c = 1; c < num_chunks; c *= 2U) ends.insert(c);
  const auto n = static_cast<std::uint64_t>(std::max(1, even));
  for (std::uint64_t i = 1; i <= n; ++i) {
    ends.insert(std::max<std::uint64_t>(1, i * num_chunks / n));
  }
  return {ends.begin(), ends.end()};
}

// Full dofs whose (coupled or locked) value must stay inside its URDF limits.
std::vector<int> limitedDofs(const robot::RobotModel& model) {
  std::vector<int> dofs;
  for (int k = 0; k < model.numDofs(); ++k) {
    const auto& jt = model.joints()[static_cast<std::size_t>(model.dofJoint(k))];
    if (jt.type == robot::JointType::kContinuous) continue;
    if (model.dofLower()[k] < model.dofUpper()[k]) dofs.push_back(k);
  }
  return dofs;
}

struct Worker {
  Worker(const collision::CollisionModel& cm, int num_directions)
      : rd(cm.robot()), cd(cm), acc(num_directions), q(cm.robot().numPlanning()) {}
  robot::RobotData rd;
  collision::CollisionData cd;
  detail::VoxelAccumulator acc;
  Eigen::VectorXd q;
  std::uint64_t valid = 0, colliding = 0, violating = 0, out_of_range = 0;
};

class Sampler {
 public:
  Sampler(const collision::CollisionModel& cm, const BuildSettings& s)
      : cm_(cm),
        model_(cm.robot()),
        s_(s),
        dirs_(s.num_directions),
        limited_(limitedDofs(model_)),
        check_self_(!cm.checkedLinkPairs().empty()),
        inv_res_(1.0 / s.resolution) {}

  const DirectionSet& directions() const { return dirs_; }

  void runChunk(std::uint64_t chunk, Worker& w) const {
    Rng rng(deriveSeed(s_.seed, {chunk}));
    const std::uint64_t begin = chunk * kSamplesPerChunk;
    const std::uint64_t end = std::min(s_.samples, begin + kSamplesPerChunk);
    for (std::uint64_t i = begin; i < end; ++i) sample(rng, w);
  }

 private:
  void sample(Rng& rng, Worker& w) const {
    robot::randomConfiguration(model_, rng, w.q);
    robot::forwardKinematics(model_, w.rd, w.q);
    for (int k : limited_) {
      const double v = w.rd.q_full[k];
      if (v < model_.dofLower()[k] - 1e-9 || v > model_.dofUpper()[k] + 1e-9) {
        ++w.violating;
        return;
      }
    }
    if (check_self_ && collision::selfCollision(cm_, w.cd, w.rd)) {
      ++w.colliding;
      return;
    }
    robot::toolJacobian(model_, w.rd, w.q);
    const double m = robot::manipulability(model_, w.rd, w.q, s_.manipulability);
    if (!std::isfinite(m)) {  // degenerate limits or kinematics: no quality to store
      ++w.out_of_range;
      return;
    }
    const Eigen::Vector3d p = w.rd.X_BT.translation();
    const double kx = std::floor(p.x() * inv_res_);
    const double ky = std::floor(p.y() * inv_res_);
    const double kz = std::floor(p.z() * inv_res_);
    constexpr auto kLim = static_cast<double>(detail::kKeyLimit);
    if (!(std::abs(kx) < kLim && std::abs(ky) < kLim && std::abs(kz) < kLim)) {
      ++w.out_of_range;
      return;
    }
    const Eigen::Vector3d axis_B = w.rd.X_BT.linear() * model_.tool().axis_T;
    w.acc.update(detail::packKey(static_cast<std::int64_t>(kx), static_cast<std::int64_t>(ky),
                                 static_cast<std::int64_t>(kz)),
                 dirs_.nearest(axis_B), static_cast<float>(m));
    ++w.valid;
  }

  const collision::CollisionModel& cm_;
  const robot::RobotModel& model_;
  const BuildSettings& s_;
  DirectionSet dirs_;
  std::vector<int> limited_;
  bool check_self_;
  double inv_res_;
};

std::uint8_t quantize(float m, double m_max) {
  if (m < 0.0F) return 0;
  if (!(m_max > 0.0)) return 1;
  const long c = std::lround(255.0 * static_cast<double>(m) / m_max);
  return static_cast<std::uint8_t>(std::clamp(c, 1L, 255L));
}

// Turns the merged accumulator into the immutable map (dense position grid over the bounding
// box of the reached voxels, direction blocks in voxel order).
ReachabilityMap assemble(const detail::VoxelAccumulator& acc, const BuildSettings& s,
                         const DirectionSet& dirs, MapMetadata meta) {
  GridSpec grid;
  grid.resolution = s.resolution;
  const std::size_t n = acc.size();
  float m_max = 0.0F;
  if (n > 0) {
    Eigen::Vector3i lo = detail::unpackKey(acc.key(0));
    Eigen::Vector3i hi = lo;
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3i k = detail::unpackKey(acc.key(i));
      lo = lo.cwiseMin(k);
      hi = hi.cwiseMax(k);
      m_max = std::max(m_max, acc.block(i)[0]);
    }
    grid.min_key = lo;
    grid.dims = hi - lo + Eigen::Vector3i::Ones();
  }
  if (grid.numVoxels() > kMaxVoxels) {
    throw InvalidArgument("buildMap: the workspace needs " + std::to_string(grid.numVoxels()) +
                          " voxels at resolution " + std::to_string(s.resolution) + " m (limit " +
                          std::to_string(kMaxVoxels) + "); use a coarser one");
  }
  meta.max_manipulability = m_max;
  std::vector<std::pair<std::size_t, std::size_t>> order(n);  // (voxel, entry)
  const auto nx = static_cast<std::size_t>(grid.dims.x());
  const auto ny = static_cast<std::size_t>(grid.dims.y());
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3i k = detail::unpackKey(acc.key(i)) - grid.min_key;
    order[i] = {(static_cast<std::size_t>(k.z()) * ny + static_cast<std::size_t>(k.y())) * nx +
                    static_cast<std::size_t>(k.x()),
                i};
  }
  std::sort(order.begin(), order.end());
  std::vector<std::uint8_t> pos(grid.numVoxels(), 0);
  const auto d = static_cast<std::size_t>(dirs.size());
  std::vector<std::uint8_t> dcodes(n * d, 0);
  for (std::size_t j = 0; j < n; ++j) {
    const float* b = acc.block(order[j].second);
    pos[order[j].first] = quantize(b[0], m_max);
    for (std::size_t k = 0; k < d; ++k) dcodes[j * d + k] = quantize(b[1 + k], m_max);
  }
  return {std::move(meta), grid, dirs, std::move(pos), std::move(dcodes)};
}

}  // namespace

int BuildReport::checkpointReaching(double fraction) const {
  if (growth.empty()) return -1;
  const double target = fraction * static_cast<double>(growth.back().filled_voxels);
  for (std::size_t i = 0; i < growth.size(); ++i) {
    if (static_cast<double>(growth[i].filled_voxels) >= target) return static_cast<int>(i);
  }
  return -1;
}

std::uint64_t mapHash(const collision::CollisionModel& collision, const BuildSettings& s) {
  Hasher h;
  h.str("placecover-reachmap");
  h.value(kAlgorithmVersion);
  h.value(kSamplesPerChunk);
  h.value(collision.robot().hash());
  for (const auto& p : collision.acm().pairs()) {
    h.value(p.link_a);
    h.value(p.link_b);
  }
  h.value(s.resolution);
  h.value(s.num_directions);
  h.value(static_cast<int>(s.manipulability.kind));
  h.value(s.manipulability.rotation_weight);
  h.value(static_cast<int>(s.manipulability.penalize_joint_limits));
  h.value(s.manipulability.joint_limit_k);
  // Only where it changes the qualities, so that the other maps keep their keys (and files).
  if (s.manipulability.penalize_joint_limits && s.manipulability.continuous_free &&
      robot::JointSpace(collision.robot(), true).any()) {
    h.str("continuous-free");
  }
  return h.digest();
}

ReachabilityMap buildMap(const collision::CollisionModel& collision, const BuildSettings& settings,
                         const BuildProgress& progress, BuildReport* report) {
  validate(settings);
  Stopwatch clock;
  const Sampler sampler(collision, settings);
  tbb::enumerable_thread_specific<Worker> workers(
      [&] { return Worker(collision, settings.num_directions); });
  detail::VoxelAccumulator merged(settings.num_directions);
  const std::uint64_t num_chunks =
      settings.samples / kSamplesPerChunk + (settings.samples % kSamplesPerChunk != 0 ? 1 : 0);
  BuildReport local;
  tbb::task_arena arena(settings.threads > 0 ? settings.threads : tbb::task_arena::automatic);
  local.threads = arena.max_concurrency();
  std::uint64_t chunk_begin = 0;
  for (std::uint64_t chunk_end : checkpointChunks(num_chunks, settings.checkpoints)) {
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::uint64_t>(chunk_begin, chunk_end, 1),
                        [&](const tbb::blocked_range<std::uint64_t>& r) {
                          Worker& w = workers.local();
                          for (std::uint64_t c = r.begin(); c != r.end(); ++c) {
                            sampler.runChunk(c, w);
                          }
                        });
    });
    GrowthPoint g;
    g.samples = std::min(settings.samples, chunk_end * kSamplesPerChunk);
    for (Worker& w : workers) {
      merged.merge(w.acc);
      w.acc.clear();
      g.valid_samples += w.valid;
    }
    g.filled_voxels = merged.size();
    local.growth.push_back(g);
    local.checkpoint_seconds.push_back(clock.seconds());
    if (progress) progress(g, settings.samples);
    chunk_begin = chunk_end;
  }
  for (const Worker& w : workers) {
    local.valid_samples += w.valid;
    local.self_colliding += w.colliding;
    local.limit_violating += w.violating;
    local.out_of_range += w.out_of_range;
  }
  local.samples = settings.samples;
  if (merged.size() == 0 && local.valid_samples == 0 && local.out_of_range > 0) {
    throw InvalidArgument(
        "buildMap: no sample reached the map: the tool positions of all " +
        std::to_string(local.out_of_range) + " samples within limits and collision-free lie " +
        "beyond the voxel key range at resolution " + std::to_string(settings.resolution) +
        " m (use a coarser resolution, >= " + std::to_string(limits::kMinResolution) + " m)");
  }
  MapMetadata meta;
  meta.robot_name = collision.robot().name();
  meta.robot_hash = collision.robot().hash();
  meta.map_hash = mapHash(collision, settings);
  meta.samples = settings.samples;
  meta.valid_samples = local.valid_samples;
  meta.seed = settings.seed;
  meta.manipulability = settings.manipulability;
  meta.growth = local.growth;
  ReachabilityMap map = assemble(merged, settings, sampler.directions(), std::move(meta));
  local.seconds = clock.seconds();
  if (report != nullptr) *report = std::move(local);
  return map;
}

}  // namespace placecover::reachability
