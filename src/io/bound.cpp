#include "placecover/io/bound.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "placecover/core/atomic_file.hpp"
#include "placecover/core/error.hpp"
#include "placecover/core/hash.hpp"
#include "placecover/core/timer.hpp"
#include "placecover/core/version.hpp"
#include "placecover/io/solution_json.hpp"

namespace placecover::io {

namespace {
constexpr char kMagic[8] = {'P', 'C', 'V', 'R', 'E', 'L', '0', '1'};

void hashVec(Hasher& h, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) h.value(v[i]);
}

// Everything the verified relation depends on.
std::uint64_t relationKey(const PreparedScenario& p, const placement::VerifySettings& vs) {
  Hasher h;
  h.str("placecover-verified-relation-4");  // 3: the seed library, 4: its slack attempt
  h.value(p.scenario.robot->hash());
  for (const auto& pair : p.collision->acm().pairs()) {  // robot config `acm` changes them
    h.value(pair.link_a);
    h.value(pair.link_b);
  }
  for (const auto& e : p.scenario.environment) {
    for (const auto& v : e.mesh.vertices) hashVec(h, v);
    for (const auto& t : e.mesh.triangles) h.bytes(t.data(), sizeof(int) * 3);
  }
  for (std::size_t i = 0; i < p.targets->size(); ++i) {
    hashVec(h, p.targets->p_W[i]);
    hashVec(h, p.targets->n_W[i]);
  }
  for (const auto& X : p.G) {
    for (int i = 0; i < 16; ++i) h.value(X.matrix().data()[i]);
  }
  const auto& task = p.scenario.task;
  h.value(task.coverage_radius);
  h.value(task.normal_tolerance);
  h.value(task.standoff);
  if (task.clearance > 0.0) h.value(task.clearance);  // keeps the keys of clearance-0 caches
  if (task.tool_clearance > 0.0) {
    h.str("tool_clearance");
    h.value(task.tool_clearance);
  }
  if (task.clearance_exempt_links) {
    h.str("clearance_exempt_links");
    for (const auto& name : *task.clearance_exempt_links) h.str(name);
  }
  // Padding version 2: the end effector is exempt from task.clearance (it was padded before).
  if (task.clearance > 0.0) h.str("padding-2");
  for (const auto& e : p.scenario.environment) {
    if (e.clearance) h.value(*e.clearance);
  }
  h.value(vs.reach_dilation);
  h.value(vs.ik.max_attempts);
  h.value(vs.ik.max_iterations);
  if (vs.ik.stall_window > 0) h.value(vs.ik.stall_window);
  h.value(static_cast<int>(vs.effort));
  const auto& grid = p.map->grid();
  h.value(grid.resolution);
  h.bytes(grid.min_key.data(), sizeof(int) * 3);
  h.bytes(grid.dims.data(), sizeof(int) * 3);
  h.value(static_cast<std::uint64_t>(p.map->numFilled()));
  h.value(p.seed);
  return h.digest();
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

nlohmann::json coverJson(const PreparedScenario& p, const CoverBound& b) {
  nlohmann::json j = {{"coverage", b.coverage}, {"feasible", b.feasible}};
  if (!b.feasible) return j;
  const auto& c = b.cover;
  nlohmann::json poses = nlohmann::json::array();
  for (int g : c.chosen) {
    const auto& X = p.G[static_cast<std::size_t>(g)];
    poses.push_back({{"pose_index", g},
                     {"x", X.translation().x()},
                     {"y", X.translation().y()},
                     {"yaw", std::atan2(X.linear()(1, 0), X.linear()(0, 0))}});
  }
  j["optimum_placements"] = c.status == placement::SetCoverStatus::kOptimal
                                ? nlohmann::json(c.chosen.size())
                                : nlohmann::json(nullptr);
  j["best_placements"] = c.chosen.size();
  j["lower_bound"] = c.lower_bound;
  j["gap"] = static_cast<int>(c.chosen.size()) - c.lower_bound;
  j["status"] = placement::toString(c.status);
  j["greedy_placements"] = c.greedy_count;
  j["covered_points"] = c.covered;
  j["required_points"] = c.required;
  j["solve_s"] = c.runtime_s;
  j["placements"] = poses;
  return j;
}
}  // namespace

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

BoundResult computeBound(const PreparedScenario& p, const BoundSettings& settings,
                         const StatusCallback& status) {
  checkBoundSettings(settings);
  Stopwatch total;
  BoundResult r;
  const std::size_t n = p.targets->size();
  r.target_points = n;
  r.candidate_poses = p.G.size();
  r.effort = settings.effort;
  placement::VerifySettings vs = verifiedSettings(p.scenario).verify;
  vs.effort = settings.effort;
  const std::uint64_t key = relationKey(p, vs);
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
    placement::VerifiedRelation rel(p.validator, *p.targets, p.G, *p.map, p.scenario.task, vs,
                                    p.seed);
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

nlohmann::json boundSummaryJson(const BoundResult& r) {
  const auto& c = r.full.cover;
  const bool optimal = c.status == placement::SetCoverStatus::kOptimal;
  return {{"status", placement::toString(c.status)},
          {"best_placements", c.chosen.size()},
          {"optimum_placements", optimal ? nlohmann::json(c.chosen.size()) : nlohmann::json()},
          {"lower_bound", c.lower_bound},
          {"coverable_points", r.coverable_points},
          {"pairs_checked", r.pairs_checked},
          {"runtime_s", r.total_s}};
}

nlohmann::json boundToJson(const PreparedScenario& p, const BoundResult& r) {
  nlohmann::json doc;
  doc["format"] = "placecover-bound";
  doc["version"] = 1;
  doc["scenario"] = {
      {"name", p.scenario.name}, {"file", p.scenario.file.string()}, {"seed", p.seed}};
  const CoverBound& f = r.full;
  doc["optimum_placements"] = f.cover.status == placement::SetCoverStatus::kOptimal
                                  ? nlohmann::json(f.cover.chosen.size())
                                  : nlohmann::json(nullptr);
  doc["best_placements"] = f.cover.chosen.size();
  doc["lower_bound"] = f.cover.lower_bound;
  doc["status"] = placement::toString(f.cover.status);
  doc["coverage"] = r.target_points == 0 ? 0.0
                                         : static_cast<double>(r.coverable_points) /
                                               static_cast<double>(r.target_points);
  doc["target_points"] = r.target_points;
  doc["coverable_points"] = r.coverable_points;
  doc["candidate_poses"] = r.candidate_poses;
  doc["bound_pairs"] = r.bound_pairs;
  doc["pairs_checked"] = r.pairs_checked;
  doc["pairs_coverable"] = r.pairs_coverable;
  doc["relation_from_cache"] = r.from_cache;
  doc["effort"] = r.effort == placement::VerifyEffort::kExhaustive ? "exhaustive" : "default";
  doc["runtime_s"] = {{"total", r.total_s}, {"relation", r.relation_s}, {"solve", r.solve_s}};
  doc["full"] = coverJson(p, f);
  if (r.partial) doc["partial"] = coverJson(p, *r.partial);
  doc["config"] = configToJson(p.scenario);
  doc["placecover_version"] = kVersion;
  doc["inputs"] = inputsToJson(p.scenario, false);
  return doc;
}

}  // namespace placecover::io
