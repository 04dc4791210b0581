#pragma once
// Internal: on-disk cache of the sampled ACM pairs ("never" / "always").

#include <cstdint>
#include <filesystem>
#include <optional>
#include <utility>
#include <vector>

#include "placecover/collision/acm.hpp"
#include "placecover/collision/collision_model.hpp"

namespace placecover::collision {

/// Cache key: format version, RobotModel::hash(), samples, seed, flags and the candidate pairs.
std::uint64_t acmCacheKey(const robot::RobotModel& model, const CollisionSettings& settings,
                          const std::vector<std::pair<int, int>>& candidates);

/// The cache file for @p key.
std::filesystem::path acmCacheFile(const robot::RobotModel& model,
                                   const CollisionSettings& settings, std::uint64_t key);

/// Reads the sampled pairs; std::nullopt (with a warning if the file exists) when the file is
/// missing, corrupt, for another key, or names a pair that is not a candidate.
std::optional<std::vector<AllowedPair>> readAcmCache(
    const std::filesystem::path& file, std::uint64_t key, const robot::RobotModel& model,
    const std::vector<std::pair<int, int>>& candidates);

/// Writes the sampled pairs atomically; a failure is logged as a warning (the cache is optional).
void writeAcmCache(const std::filesystem::path& file, std::uint64_t key,
                   const robot::RobotModel& model, int samples,
                   const std::vector<AllowedPair>& pairs);

}  // namespace placecover::collision
