#include "placecover/pipeline/bound.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "placecover/collision/acm.hpp"
#include "placecover/core/atomic_file.hpp"
#include "placecover/core/error.hpp"
#include "placecover/core/hash.hpp"
#include "placecover/core/timer.hpp"
#include "placecover/pipeline/registry.hpp"

namespace placecover::pipeline {

namespace {
constexpr char kMagic[8] = {'P', 'C', 'V', 'R', 'E', 'L', '0', '1'};

void hashVec(Hasher& h, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) h.value(v[i]);
}

struct CachedRelation {
  std::vector<placement::Bitset> sets;
  std::size_t bound_pairs = 0;
};

void put(std::string& out, std::uint64_t v) { out.append(reinterpret_cast<const char*>(&v), 8); }

std::string encode(std::uint64_t key, const CachedRelation& r, std::size_t n_points) {
  std::string out(kMagic, sizeof(kMagic));
  put(out, key);
  put(out, r.sets.size());
  put(out, n_points);
  put(out, r.bound_pairs);
  for (const auto& s : r.sets) {
    for (std::uint64_t w : s.words()) put(out, w);
  }
  Hasher h;
  h.bytes(out.data(), out.size());
  put(out, h.digest());
  return out;
}

// The cached relation, or nothing when the file is missing, of another key or corrupt.
std::optional<CachedRelation> decode(const std::string& in, std::uint64_t key, std::size_t n_poses,
                                     std::size_t n_points) {
  const std::size_t words = (n_points + 63) / 64;
  constexpr std::size_t kHeader = sizeof(kMagic) + std::size_t{8} * 4;
  const std::size_t expected = kHeader + n_poses * words * 8 + 8;
  if (in.size() != expected || std::memcmp(in.data(), kMagic, sizeof(kMagic)) != 0) return {};
  auto get = [&](std::size_t offset) {
    std::uint64_t v = 0;
    std::memcpy(&v, in.data() + offset, 8);
    return v;
  };
  Hasher h;
  h.bytes(in.data(), in.size() - 8);
  if (h.digest() != get(in.size() - 8)) return {};
  if (get(8) != key || get(16) != n_poses || get(24) != n_points) return {};
  CachedRelation r;
  r.bound_pairs = get(32);
  std::size_t offset = kHeader;
  std::vector<std::uint64_t> w(words);
  for (std::size_t g = 0; g < n_poses; ++g) {
    for (auto& x : w) {
      x = get(offset);
      offset += 8;
    }
    placement::Bitset s(n_points);
    s.assignWords(w);
    r.sets.push_back(std::move(s));
  }
  return r;
}

std::string readAll(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return {};
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

CoverBound solveFor(const std::vector<placement::Bitset>& sets, std::size_t n_points,
                    std::size_t coverable, double coverage, double time_limit_s) {
  CoverBound b;
  b.coverage = coverage;
  placement::SetCoverSettings cs;
  cs.time_limit_s = time_limit_s;
  if (coverage < 1.0) {
    const auto required =
        static_cast<std::size_t>(std::ceil(coverage * static_cast<double>(n_points) - 1e-9));
    if (required > coverable) {
      b.feasible = false;
      return b;
    }
    cs.coverage =
        coverable == 0
            ? 1.0
            : std::min(1.0, static_cast<double>(required) / static_cast<double>(coverable));
  }
  b.cover = placement::solveSetCover(sets, n_points, cs);
  return b;
}

}  // namespace

std::uint64_t relationSettingsKey(const PlannerConfig& config,
                                  const std::vector<const SettingRow*>& table) {
  PlannerConfig c = config;  // SettingRow::ref binds a mutable config
  Hasher h;
  for (const SettingRow* row : table) {
    if (!affectsRelation(*row)) continue;
    h.str(row->path);
    std::visit(
        [&h](auto* v) {
          using T = std::remove_pointer_t<decltype(v)>;
          if constexpr (std::is_same_v<T, std::string>) {
            h.str(*v);
          } else if constexpr (std::is_same_v<T, NameList>) {
            h.value(v->has_value());
            if (*v) {
              h.value(static_cast<std::uint64_t>((*v)->size()));
              for (const std::string& name : **v) h.str(name);
            }
          } else {
            h.value(*v);
          }
        },
        row->ref(c));
  }
  return h.digest();
}

std::uint64_t relationKey(const PreparedProblem& p, const PlannerConfig& config,
                          placement::VerifyEffort effort) {
  Hasher h;
  // 3: the settings part is relationSettingsKey(); 2: witnesses of every found configuration.
  h.str("placecover-verified-relation-4");  // 4: the seed library of the default effort
  // Each effort's own version, so a change of one keeps the other's cache files.
  // default 1: the library's slack attempt, 2: the slack disc; exhaustive 1: the slack ring.
  h.str(effort == placement::VerifyEffort::kExhaustive ? "exhaustive-1" : "default-2");
  h.str("padding-2");  // the end effector is exempt from task.clearance
  h.value(p.robot->hash());
  for (const auto& pair : p.collision->acm().pairs()) {  // robot config `acm` changes them
    h.value(pair.link_a);
    h.value(pair.link_b);
  }
  h.value(p.environment_hash);  // meshes and their clearances
  for (std::size_t i = 0; i < p.targets->size(); ++i) {
    hashVec(h, p.targets->p_W[i]);
    hashVec(h, p.targets->n_W[i]);
  }
  for (const auto& X : p.G) {
    for (int i = 0; i < 16; ++i) h.value(X.matrix().data()[i]);
  }
  PlannerConfig c = config;
  c.seed = p.seed;  // the seed the targets and the relation were drawn with
  h.value(relationSettingsKey(c));
  // The verification's settings that are no settings rows (fixed in code, or by the effort).
  placement::VerifySettings vs;
  vs.effort = effort;
  h.value(vs.ik.max_iterations);
  h.value(vs.ik.stall_window);
  h.value(vs.ik.position_tolerance);
  h.value(vs.ik.orientation_tolerance);
  h.value(vs.oriented_bound);
  h.value(static_cast<int>(effort));
  const auto& grid = p.map->grid();
  h.value(grid.resolution);
  h.bytes(grid.min_key.data(), sizeof(int) * 3);
  h.bytes(grid.dims.data(), sizeof(int) * 3);
  h.value(static_cast<std::uint64_t>(p.map->numFilled()));
  return h.digest();
}

void checkBoundSettings(const BoundSettings& settings) {
  if (settings.coverage && !(*settings.coverage > 0.0 && *settings.coverage <= 1.0)) {
    throw InvalidArgument("--coverage: expected a fraction in (0, 1], got " +
                          std::to_string(*settings.coverage));
  }
  if (!(settings.time_limit_s > 0.0)) {
    throw InvalidArgument("--time-limit: expected > 0 s, got " +
                          std::to_string(settings.time_limit_s));
  }
}

BoundResult computeBound(const PreparedProblem& p, const PlannerConfig& config,
                         const BoundSettings& settings, const StatusCallback& status) {
  checkBoundSettings(settings);
  if (!p.validator || !p.targets || !p.map) {
    throw InvalidArgument("computeBound: expected a prepared problem with targets and a map");
  }
  Stopwatch total;
  BoundResult r;
  const std::size_t n = p.targets->size();
  r.target_points = n;
  r.candidate_poses = p.G.size();
  r.effort = settings.effort;
  placement::VerifySettings vs = verifiedPlanSettings(config).verify;
  vs.effort = settings.effort;
  const std::uint64_t key = relationKey(p, config, settings.effort);
  char name[48];
  std::snprintf(name, sizeof(name), "relation-%016llx.pcvr", static_cast<unsigned long long>(key));
  const auto file = collision::defaultCacheDir() / name;
  r.cache_file = file.string();
  Stopwatch sw;
  std::optional<CachedRelation> cached;
  if (settings.use_cache) cached = decode(readAll(file), key, p.G.size(), n);
  if (cached) {
    r.from_cache = true;
    if (status) status("verified relation from cache " + file.string());
  } else {
    if (status) {
      status("verifying " + std::to_string(p.G.size()) + " poses x " + std::to_string(n) +
             " points (IK + validity" +
             (settings.effort == placement::VerifyEffort::kExhaustive ? ", exhaustive" : "") + ")");
    }
    placement::VerifiedRelation rel(p.validator, *p.targets, p.G, *p.map, config.task, vs, p.seed);
    rel.verifyEverything();
    cached.emplace();
    for (std::size_t g = 0; g < rel.size(); ++g) cached->sets.push_back(rel.coverable(g));
    cached->bound_pairs = rel.stats().bound_pairs;
    r.pairs_checked = rel.stats().pairs_checked;
    if (settings.use_cache) writeFileAtomic(file, encode(key, *cached, n));
  }
  r.bound_pairs = cached->bound_pairs;
  placement::Bitset coverable(n);
  for (const auto& s : cached->sets) {
    coverable.unite(s);
    r.pairs_coverable += s.count();
  }
  r.coverable_points = coverable.count();
  r.relation_s = sw.seconds();
  sw.reset();
  r.full = solveFor(cached->sets, n, r.coverable_points, 1.0, settings.time_limit_s);
  if (settings.coverage && *settings.coverage < 1.0) {
    r.partial =
        solveFor(cached->sets, n, r.coverable_points, *settings.coverage, settings.time_limit_s);
  }
  r.solve_s = sw.seconds();
  r.total_s = total.seconds();
  return r;
}

}  // namespace placecover::pipeline
