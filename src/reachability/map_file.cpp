#include "placecover/reachability/map_file.hpp"

#include <zstd.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "placecover/core/atomic_file.hpp"
#include "placecover/core/error.hpp"
#include "placecover/core/format.hpp"
#include "placecover/core/hash.hpp"
#include "placecover/core/limits.hpp"

namespace placecover::reachability {

static_assert(std::endian::native == std::endian::little, "map files are little-endian");

namespace {

constexpr int kZstdLevel = 5;
constexpr std::size_t kGrowthPointBytes = 3 * sizeof(std::uint64_t);

class Writer {
 public:
  template <typename T>
  void put(T v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void str(const std::string& s) {
    put(static_cast<std::uint32_t>(s.size()));
    out_ += s;
  }
  void raw(std::string_view s) { out_.append(s); }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

class Reader {
 public:
  Reader(std::string_view bytes, const std::string& source) : b_(bytes), source_(source) {}
  template <typename T>
  T get(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, b_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string str(const char* what) {
    const auto n = get<std::uint32_t>(what);
    need(n, what);
    std::string s(b_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  std::size_t pos() const { return pos_; }
  std::size_t remaining() const { return b_.size() - pos_; }
  [[noreturn]] void fail(const std::string& why) const {
    throw ParseError(source_, limits::printable(why));
  }
  const std::string& source() const { return source_; }

 private:
  void need(std::size_t n, const char* what) const {
    if (b_.size() - pos_ < n) {
      fail("truncated file: ends inside the header (" + std::string(what) + ")");
    }
  }
  std::string_view b_;
  const std::string& source_;
  std::size_t pos_ = 0;
};

std::uint64_t checksum(std::string_view bytes) {
  Hasher h;
  h.bytes(bytes.data(), bytes.size());
  return h.digest();
}

void writeHeader(Writer& w, const ReachabilityMap& map, std::size_t raw, std::size_t packed) {
  const MapMetadata& m = map.metadata();
  const GridSpec& g = map.grid();
  w.str(m.robot_name);
  w.put(m.robot_hash);
  w.put(m.map_hash);
  w.put(m.samples);
  w.put(m.valid_samples);
  w.put(m.seed);
  w.put(m.max_manipulability);
  w.put(static_cast<std::uint32_t>(m.manipulability.kind));
  w.put(m.manipulability.rotation_weight);
  // 0: no penalty, 1: every joint's limits, 2: continuous joints left out (continuous_free).
  w.put(static_cast<std::uint32_t>(
      m.manipulability.penalize_joint_limits ? (m.manipulability.continuous_free ? 2 : 1) : 0));
  w.put(m.manipulability.joint_limit_k);
  w.put(g.resolution);
  for (int i = 0; i < 3; ++i) w.put(static_cast<std::int32_t>(g.min_key[i]));
  for (int i = 0; i < 3; ++i) w.put(static_cast<std::int32_t>(g.dims[i]));
  w.put(static_cast<std::uint32_t>(map.directions().size()));
  for (const auto& d : map.directions().directions()) {
    for (int i = 0; i < 3; ++i) w.put(d[i]);
  }
  w.put(static_cast<std::uint64_t>(map.numFilled()));
  w.put(static_cast<std::uint32_t>(m.growth.size()));
  for (const auto& p : m.growth) {
    w.put(p.samples);
    w.put(p.valid_samples);
    w.put(p.filled_voxels);
  }
  w.put(static_cast<std::uint64_t>(raw));
  w.put(static_cast<std::uint64_t>(packed));
}

// Everything the header says, before the payload is read.
struct Header {
  MapMetadata meta;
  GridSpec grid;
  std::uint32_t num_dirs = 0;
  std::vector<Eigen::Vector3d> dirs;
  std::uint64_t filled = 0, raw = 0, packed = 0;
};

Header readHeader(Reader& r) {
  Header h;
  MapMetadata& m = h.meta;
  m.robot_name = r.str("robot name");
  m.robot_hash = r.get<std::uint64_t>("robot hash");
  m.map_hash = r.get<std::uint64_t>("map hash");
  m.samples = r.get<std::uint64_t>("samples");
  m.valid_samples = r.get<std::uint64_t>("valid samples");
  m.seed = r.get<std::uint64_t>("seed");
  m.max_manipulability = r.get<double>("max manipulability");
  const auto kind = r.get<std::uint32_t>("manipulability kind");
  if (kind > static_cast<std::uint32_t>(robot::ManipulabilityKind::kFull)) {
    r.fail("corrupt header: manipulability kind " + std::to_string(kind));
  }
  m.manipulability.kind = static_cast<robot::ManipulabilityKind>(kind);
  m.manipulability.rotation_weight = r.get<double>("rotation weight");
  const auto penalty = r.get<std::uint32_t>("joint-limit penalty");
  if (penalty > 2) r.fail("corrupt header: joint-limit penalty " + std::to_string(penalty));
  m.manipulability.penalize_joint_limits = penalty != 0;
  m.manipulability.continuous_free = penalty == 2;
  m.manipulability.joint_limit_k = r.get<double>("joint-limit k");
  h.grid.resolution = r.get<double>("resolution");
  for (int i = 0; i < 3; ++i) h.grid.min_key[i] = r.get<std::int32_t>("grid origin");
  for (int i = 0; i < 3; ++i) h.grid.dims[i] = r.get<std::int32_t>("grid size");
  h.num_dirs = r.get<std::uint32_t>("direction count");
  if (h.num_dirs < kMinDirections || h.num_dirs > kMaxDirections) {
    r.fail("corrupt header: " + std::to_string(h.num_dirs) + " directions");
  }
  for (std::uint32_t i = 0; i < h.num_dirs; ++i) {
    Eigen::Vector3d d;
    for (int k = 0; k < 3; ++k) d[k] = r.get<double>("directions");
    h.dirs.push_back(d);
  }
  h.filled = r.get<std::uint64_t>("filled voxels");
  const auto growth = r.get<std::uint32_t>("growth count");
  if (growth > r.remaining() / kGrowthPointBytes) {
    r.fail("truncated file: ends inside the header (growth)");
  }
  m.growth.reserve(growth);
  for (std::uint32_t i = 0; i < growth; ++i) {
    GrowthPoint p;
    p.samples = r.get<std::uint64_t>("growth");
    p.valid_samples = r.get<std::uint64_t>("growth");
    p.filled_voxels = r.get<std::uint64_t>("growth");
    m.growth.push_back(p);
  }
  h.raw = r.get<std::uint64_t>("payload size");
  h.packed = r.get<std::uint64_t>("compressed size");
  return h;
}

// Finite numbers where the header holds doubles (NaN passes every "a > b" check unnoticed).
void checkNumbers(const Reader& r, const Header& h) {
  const MapMetadata& m = h.meta;
  if (!(std::isfinite(m.max_manipulability) && m.max_manipulability >= 0.0)) {
    r.fail("corrupt header: max manipulability " + formatNumber(m.max_manipulability));
  }
  if (!std::isfinite(m.manipulability.rotation_weight) ||
      !std::isfinite(m.manipulability.joint_limit_k)) {
    r.fail("corrupt header: manipulability settings are not finite");
  }
  for (const auto& d : h.dirs) {
    if (!d.allFinite()) r.fail("corrupt header: a direction is not finite");
  }
}

// Grid and payload sizes that agree with each other, within the voxel cap and the memory of the
// machine, checked before anything is allocated for the payload.
void checkGrid(const Reader& r, const Header& h, std::string_view packed) {
  if (!(h.grid.resolution > 0.0) || !std::isfinite(h.grid.resolution) ||
      (h.grid.dims.array() < 0).any()) {
    r.fail("corrupt header: bad grid (resolution " + formatNumber(h.grid.resolution) + ")");
  }
  constexpr int kKeyRange = 1 << 21;  // the builder's voxel keys are within +-2^20
  if ((h.grid.min_key.array().abs() > kKeyRange).any() || (h.grid.dims.array() > kKeyRange).any()) {
    r.fail("corrupt header: grid keys out of range");
  }
  const double dense = static_cast<double>(h.grid.dims.x()) * h.grid.dims.y() * h.grid.dims.z();
  if (dense > static_cast<double>(limits::kMaxVoxels)) {
    r.fail("corrupt header: a grid of " + formatNumber(dense) + " voxels is above the limit of " +
           std::to_string(limits::kMaxVoxels) + " (docs/limits.md)");
  }
  const std::uint64_t voxels = h.grid.numVoxels();
  if (h.filled > voxels || h.raw != voxels + h.filled * static_cast<std::uint64_t>(h.num_dirs)) {
    r.fail("corrupt header: payload size " + std::to_string(h.raw) + " does not match a grid of " +
           std::to_string(voxels) + " voxels with " + std::to_string(h.filled) + " filled");
  }
  const unsigned long long framed = ZSTD_getFrameContentSize(packed.data(), packed.size());
  if (framed == ZSTD_CONTENTSIZE_ERROR) r.fail("corrupt payload: not a zstd frame");
  if (framed != ZSTD_CONTENTSIZE_UNKNOWN && framed != h.raw) {
    r.fail("corrupt payload: the compressed frame holds " + std::to_string(framed) +
           " bytes, the header says " + std::to_string(h.raw));
  }
  // The decompressed payload, the position and direction codes, the bitmap and its rank index.
  const double bytes = 2.0 * static_cast<double>(h.raw) + static_cast<double>(voxels) * 0.1875;
  limits::checkMemory(bytes, r.source(),
                      "loading a map of " + std::to_string(voxels) + " voxels (" +
                          std::to_string(h.filled) + " filled x " + std::to_string(h.num_dirs) +
                          " directions)");
}

// The stored direction set is the Fibonacci set of its size.
void checkDirections(const Reader& r, const Header& h, const DirectionSet& expected) {
  for (std::uint32_t i = 0; i < h.num_dirs; ++i) {
    if (!((expected[static_cast<int>(i)] - h.dirs[i]).norm() <= 1e-9)) {
      r.fail("direction set differs from the Fibonacci set of " + std::to_string(h.num_dirs));
    }
  }
}

}  // namespace

std::string hashToString(std::uint64_t hash) {
  char buf[24];
  std::snprintf(buf, sizeof(buf), "0x%016llx", static_cast<unsigned long long>(hash));
  return buf;
}

std::string serializeMap(const ReachabilityMap& map) {
  std::string raw(map.positionCodes().begin(), map.positionCodes().end());
  raw.append(map.directionCodes().begin(), map.directionCodes().end());
  std::string packed(ZSTD_compressBound(raw.size()), '\0');
  const std::size_t n =
      ZSTD_compress(packed.data(), packed.size(), raw.data(), raw.size(), kZstdLevel);
  if (ZSTD_isError(n) != 0U) {
    throw Error(std::string("serializeMap: zstd failed: ") + ZSTD_getErrorName(n));
  }
  packed.resize(n);
  Writer w;
  w.raw(kMapMagic);
  w.put(kMapFormatVersion);
  writeHeader(w, map, raw.size(), packed.size());
  w.raw(packed);
  w.put(checksum(w.bytes()));
  return std::move(w.bytes());
}

ReachabilityMap parseMap(std::string_view bytes, const std::string& source,
                         std::optional<std::uint64_t> expected_hash) {
  Reader r(bytes, source);
  if (bytes.size() < kMapMagic.size() || bytes.substr(0, kMapMagic.size()) != kMapMagic) {
    r.fail("not a placecover reachability map (bad magic)");
  }
  r.get<std::array<char, 8>>("magic");
  const auto version = r.get<std::uint32_t>("format version");
  if (version != kMapFormatVersion) {
    r.fail("unsupported format version " + std::to_string(version) + " (this build reads " +
           std::to_string(kMapFormatVersion) + ")");
  }
  Header h = readHeader(r);
  const std::uint64_t expected_size = r.pos() + h.packed + sizeof(std::uint64_t);
  if (h.packed > bytes.size() || bytes.size() < expected_size) {
    r.fail("truncated file: expected " + std::to_string(expected_size) + " bytes, got " +
           std::to_string(bytes.size()));
  }
  if (bytes.size() > expected_size) {
    r.fail("corrupt file: " + std::to_string(bytes.size() - expected_size) +
           " unexpected bytes after the checksum");
  }
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + expected_size - sizeof(stored), sizeof(stored));
  if (checksum(bytes.substr(0, expected_size - sizeof(stored))) != stored) {
    r.fail("checksum mismatch: the file is corrupted");
  }
  if (expected_hash && *expected_hash != h.meta.map_hash) {
    r.fail("map hash " + hashToString(h.meta.map_hash) + " of robot '" + h.meta.robot_name +
           "' does not match the expected " + hashToString(*expected_hash) +
           " (built for another robot model or settings; rebuild it)");
  }
  checkNumbers(r, h);
  checkGrid(r, h, bytes.substr(r.pos(), h.packed));
  DirectionSet directions(static_cast<int>(h.num_dirs));
  checkDirections(r, h, directions);
  std::string raw(h.raw, '\0');
  const std::size_t n = ZSTD_decompress(raw.data(), raw.size(), bytes.data() + r.pos(), h.packed);
  if (ZSTD_isError(n) != 0U || n != h.raw) {
    r.fail(std::string("corrupt payload: ") +
           (ZSTD_isError(n) != 0U ? ZSTD_getErrorName(n) : "wrong decompressed size"));
  }
  const std::size_t voxels = h.grid.numVoxels();
  std::vector<std::uint8_t> pos(raw.begin(), raw.begin() + static_cast<std::ptrdiff_t>(voxels));
  std::vector<std::uint8_t> dirs(raw.begin() + static_cast<std::ptrdiff_t>(voxels), raw.end());
  try {
    ReachabilityMap map(std::move(h.meta), h.grid, std::move(directions), std::move(pos),
                        std::move(dirs));
    if (map.numFilled() != h.filled) r.fail("corrupt payload: filled voxel count disagrees");
    return map;
  } catch (const InvalidArgument& e) {
    r.fail(std::string("corrupt payload: ") + e.what());
  }
}

void saveMap(const std::filesystem::path& path, const ReachabilityMap& map) {
  writeFileAtomic(path, serializeMap(map));
}

ReachabilityMap loadMap(const std::filesystem::path& path,
                        std::optional<std::uint64_t> expected_hash) {
  const std::string bytes = limits::readInputFile(path, limits::kMaxMapFileBytes, "the map file");
  return parseMap(bytes, path.string(), expected_hash);
}

}  // namespace placecover::reachability
