// libFuzzer harness: the reachability map file parser (reachability::parseMap on the bytes), in
// the three input layouts of map_format.hpp. A map it accepts must survive serializeMap ->
// parseMap unchanged, and answer quality queries at every voxel (bounded) without leaving its
// buffers. Expected: a map or a placecover::Error.
#include <zstd.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "fuzz_support.hpp"
#include "map_format.hpp"
#include "placecover/reachability/map_file.hpp"

namespace {

constexpr const char* kHarness = "fuzz_map";
constexpr std::size_t kMaxQueries = 4096;

using placecover::fuzz::MapLayout;

// The map file bytes an input stands for (map_format.hpp); empty: not a valid layout.
std::string fileBytes(const std::uint8_t* data, std::size_t size) {
  const unsigned selector = data[0];
  std::string body = placecover::fuzz::bytesOf(data + 1, size - 1);
  switch (static_cast<MapLayout>(selector % 3)) {
    case MapLayout::kRaw:
      return body;
    case MapLayout::kChecksummed:
      placecover::fuzz::appendU64(body, placecover::fuzz::mapChecksum(body));
      return body;
    case MapLayout::kStructured:
      break;
  }
  if (body.size() < 4) return {};
  std::uint32_t n = 0;
  std::memcpy(&n, body.data(), 4);
  if (n > body.size() - 4) return {};
  std::string out = body.substr(4, n);
  const std::string_view payload = std::string_view(body).substr(4 + std::size_t{n});
  std::string packed(ZSTD_compressBound(payload.size()), '\0');
  const std::size_t m =
      ZSTD_compress(packed.data(), packed.size(), payload.data(), payload.size(), 1);
  if (ZSTD_isError(m) != 0U) return {};
  packed.resize(m);
  if (out.size() >= 8) placecover::fuzz::storeU64(out, out.size() - 8, packed.size());
  if (out.size() >= 16 && (selector / 3) % 2 == 1) {
    placecover::fuzz::storeU64(out, out.size() - 16, payload.size());
  }
  out += packed;
  placecover::fuzz::appendU64(out, placecover::fuzz::mapChecksum(out));
  return out;
}

void queryEveryVoxel(const placecover::reachability::ReachabilityMap& map) {
  const auto& g = map.grid();
  const std::size_t voxels = g.numVoxels();
  const std::size_t step = std::max<std::size_t>(1, voxels / kMaxQueries);
  const Eigen::Vector3d axis(0.3, -0.5, 0.8);
  for (std::size_t v = 0; v < voxels; v += step) {
    const auto i = static_cast<int>(v % static_cast<std::size_t>(g.dims.x()));
    const auto j = static_cast<int>((v / static_cast<std::size_t>(g.dims.x())) %
                                    static_cast<std::size_t>(g.dims.y()));
    const auto k = static_cast<int>(
        v / (static_cast<std::size_t>(g.dims.x()) * static_cast<std::size_t>(g.dims.y())));
    const Eigen::Vector3d p =
        (g.min_key.cast<double>() + Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5)) * g.resolution;
    const float q = map.quality(p);
    const float qd = map.quality(p, axis);
    if (!(q >= 0.0F && q <= 1.0F && qd >= 0.0F && qd <= 1.0F)) {
      placecover::fuzz::contractViolated(kHarness, "a quality outside [0, 1]");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  placecover::fuzz::initialize();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string bytes = fileBytes(data, size);
  if (bytes.empty()) return 0;
  return placecover::fuzz::runOne(kHarness, [&] {
    namespace rm = placecover::reachability;
    const rm::ReachabilityMap map = rm::parseMap(bytes, "fuzz.pcrm");
    queryEveryVoxel(map);
    const std::string again = rm::serializeMap(map);
    try {
      const rm::ReachabilityMap copy = rm::parseMap(again, "fuzz.pcrm (written back)");
      if (copy.numFilled() != map.numFilled() || copy.grid().dims != map.grid().dims ||
          rm::serializeMap(copy) != again) {
        placecover::fuzz::contractViolated(kHarness, "the map read back differs");
      }
    } catch (const placecover::Error& e) {
      placecover::fuzz::contractViolated(
          kHarness, std::string("an accepted map cannot be read back after saving: ") + e.what());
    }
  });
}
