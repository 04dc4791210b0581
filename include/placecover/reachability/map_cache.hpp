#pragma once
/// @file
/// The map cache: "the map of this robot at this resolution" is loaded from the cache folder when
/// a file with the same hash, sample count and seed is there, else built and stored.

#include <filesystem>
#include <memory>

#include "placecover/reachability/map_build.hpp"

namespace placecover::reachability {

/// Where and whether to cache.
struct CacheSettings {
  /// Cache folder; empty: collision::defaultCacheDir() ($PLACECOVER_CACHE_DIR, else
  /// $XDG_CACHE_HOME/placecover, else ~/.cache/placecover).
  std::filesystem::path dir;
  bool read = true;   ///< use a cached file when valid
  bool write = true;  ///< store a freshly built map
};

/// A map from the cache or a fresh build.
struct CachedMap {
  std::shared_ptr<const ReachabilityMap> map;
  bool from_cache = false;
  std::filesystem::path file;  ///< the cache file (read or written; empty when unused)
  BuildReport report;          ///< of the build (empty when from the cache)
};

/// The cache file of a map: DIR/reachmap_<robot>_<maphash>_<samples>_<seed>.pcrm.
std::filesystem::path cacheFile(const collision::CollisionModel& collision,
                                const BuildSettings& settings, const CacheSettings& cache = {});

/// Loads the cached map of @p collision with @p settings, or builds and stores it. A cache file
/// that fails to load (corrupt, other version) is logged as a warning and rebuilt.
/// @throws as buildMap; a failing cache write is logged, not thrown.
CachedMap loadOrBuildMap(const collision::CollisionModel& collision, const BuildSettings& settings,
                         const CacheSettings& cache = {}, const BuildProgress& progress = {});

}  // namespace placecover::reachability
