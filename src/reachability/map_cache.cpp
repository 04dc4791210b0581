#include "placecover/reachability/map_cache.hpp"

#include <cctype>
#include <string>

#include "placecover/core/error.hpp"
#include "placecover/core/log.hpp"
#include "placecover/reachability/map_file.hpp"

namespace placecover::reachability {

namespace {
std::string sanitize(const std::string& name) {
  std::string s;
  for (char c : name) {
    s += std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '-' ? c : '_';
  }
  return s.empty() ? "robot" : s;
}
}  // namespace

std::filesystem::path cacheFile(const collision::CollisionModel& collision,
                                const BuildSettings& settings, const CacheSettings& cache) {
  const std::filesystem::path dir = cache.dir.empty() ? collision::defaultCacheDir() : cache.dir;
  return dir /
         ("reachmap_" + sanitize(collision.robot().name()) + "_" +
          hashToString(mapHash(collision, settings)).substr(2) + "_" +
          std::to_string(settings.samples) + "_" + hashToString(settings.seed).substr(2) + ".pcrm");
}

CachedMap loadOrBuildMap(const collision::CollisionModel& collision, const BuildSettings& settings,
                         const CacheSettings& cache, const BuildProgress& progress) {
  CachedMap out;
  out.file = cacheFile(collision, settings, cache);
  std::error_code ec;
  if (cache.read && std::filesystem::exists(out.file, ec)) {
    try {
      auto map = std::make_shared<ReachabilityMap>(loadMap(out.file, mapHash(collision, settings)));
      if (map->metadata().samples == settings.samples && map->metadata().seed == settings.seed) {
        out.map = std::move(map);
        out.from_cache = true;
        return out;
      }
      log::warn(out.file.string() + ": cached map has other samples or seed, rebuilding it");
    } catch (const ParseError& e) {
      log::warn(std::string(e.what()) + "; rebuilding the cached map");
    }
  }
  out.map = std::make_shared<ReachabilityMap>(buildMap(collision, settings, progress, &out.report));
  if (!cache.read && !cache.write) out.file.clear();
  if (cache.write) {
    try {
      saveMap(out.file, *out.map);
    } catch (const Error& e) {
      log::warn(std::string("cannot write the reachability map cache: ") + e.what());
    }
  }
  return out;
}

}  // namespace placecover::reachability
