// Reachability maps under the input-limits policy (docs/limits.md, issue 12): crafted headers
// with a valid checksum are refused before anything is allocated for them, non-finite header
// numbers are refused, only regular files are read, builds never wrap or write an empty map.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "../support/temp_dir.hpp"
#include "placecover/core/error.hpp"
#include "placecover/core/hash.hpp"
#include "placecover/reachability/map_file.hpp"
#include "reach_test_util.hpp"

namespace placecover::reachability {
namespace {

using ::testing::HasSubstr;

// Byte offsets of the header fields a crafted file changes (docs/reachability.md, file format).
struct Layout {
  std::size_t max_manipulability = 0, dims = 0, dirs = 0, filled = 0, raw = 0;
  std::uint32_t num_dirs = 0;
};

template <typename T>
T read(const std::string& b, std::size_t at) {
  T v;
  std::memcpy(&v, b.data() + at, sizeof(T));
  return v;
}

template <typename T>
void write(std::string& b, std::size_t at, T v) {
  std::memcpy(b.data() + at, &v, sizeof(T));
}

Layout layoutOf(const std::string& b) {
  Layout l;
  std::size_t p = 12;                  // magic, version
  p += 4 + read<std::uint32_t>(b, p);  // robot name
  p += 5 * 8;                          // robot hash, map hash, samples, valid, seed
  l.max_manipulability = p;
  p += 8 + 4 + 8 + 4 + 8 + 8 + 12;  // m_max, kind, weight, penalty, k, res, min key
  l.dims = p;
  p += 12;
  l.num_dirs = read<std::uint32_t>(b, p);
  l.dirs = p + 4;
  p += 4 + 24 * static_cast<std::size_t>(l.num_dirs);
  l.filled = p;
  p += 8;
  p += 4 + 24 * static_cast<std::size_t>(read<std::uint32_t>(b, p));  // growth
  l.raw = p;
  return l;
}

// A valid checksum over the changed bytes.
void reseal(std::string& b) {
  Hasher h;
  h.bytes(b.data(), b.size() - 8);
  write(b, b.size() - 8, h.digest());
}

class MapLimits : public ::testing::Test {
 protected:
  void SetUp() override {
    static const std::string bytes =
        serializeMap(buildMap(*testing::planarArm(), testing::quickSettings(3000)));
    bytes_ = bytes;
    layout_ = layoutOf(bytes_);
  }
  // The message loading @p bytes throws ("" when none); anything but a ParseError fails.
  std::string loadError(std::string bytes) {
    reseal(bytes);
    const auto path = dir_.write("crafted.pcrm", bytes);
    try {
      loadMap(path);
    } catch (const ParseError& e) {
      EXPECT_THAT(e.what(), HasSubstr(path.string() + ": "));
      return e.what();
    }
    return "";
  }
  // The header claims a grid of dims voxels with @p filled of them reached.
  std::string withGrid(int nx, int ny, int nz, std::uint64_t filled) const {
    std::string b = bytes_;
    write(b, layout_.dims, nx);
    write(b, layout_.dims + 4, ny);
    write(b, layout_.dims + 8, nz);
    write(b, layout_.filled, filled);
    const std::uint64_t voxels = std::uint64_t(nx) * std::uint64_t(ny) * std::uint64_t(nz);
    write(b, layout_.raw, voxels + filled * layout_.num_dirs);  // sizes that agree
    return b;
  }
  testing::TempDir dir_;
  std::string bytes_;
  Layout layout_;
};

TEST_F(MapLimits, UnchangedMapLoads) { EXPECT_EQ(loadError(bytes_), ""); }

TEST_F(MapLimits, HugeGridIsRefusedBeforeAllocation) {
  // Before: the 1290^3 grid passed the 2^31 voxel check and parseMap allocated the claimed
  // payload (std::bad_alloc, exit 3).
  EXPECT_THAT(loadError(withGrid(1290, 1290, 1290, 1290ULL * 1290 * 1290)),
              HasSubstr("corrupt header: a grid of 2.14669e+09 voxels is above the limit of "
                        "1073741824 (docs/limits.md)"));
}

TEST_F(MapLimits, PayloadSizeMustMatchTheCompressedFrame) {
  EXPECT_THAT(loadError(withGrid(1000, 1000, 1000, 0)),
              HasSubstr("corrupt payload: the compressed frame holds "));
}

TEST_F(MapLimits, MemoryEstimateIsCheckedBeforeAllocation) {
  // A header and a zstd frame header that agree on a 4 M voxel payload, on a machine said to
  // have 1 MB.
  std::string b = withGrid(200, 200, 100, 0).substr(0, layout_.raw);
  const std::uint64_t raw = 200ULL * 200 * 100;
  std::string frame = "\x28\xb5\x2f\xfd\xe0";  // magic, single segment, 8-byte content size
  frame.append(reinterpret_cast<const char*>(&raw), 8);
  frame.append("\x01\x00\x00", 3);  // one empty raw block, the last
  b.append(reinterpret_cast<const char*>(&raw), 8);
  const std::uint64_t packed = frame.size();
  b.append(reinterpret_cast<const char*>(&packed), 8);
  b += frame;
  b.append(8, '\0');
  ::setenv("PLACECOVER_MAX_MEMORY", "1000000", 1);
  const std::string msg = loadError(b);
  ::unsetenv("PLACECOVER_MAX_MEMORY");
  EXPECT_THAT(msg, HasSubstr("loading a map of 4000000 voxels (0 filled x 48 directions) needs an "
                             "estimated 8.3 MiB of memory, more than the 976.6 KiB this machine "
                             "has (docs/limits.md)"));
}

TEST_F(MapLimits, NonFiniteHeaderNumbersAreRefused) {
  // Before: accepted ((a - b).norm() > eps is false for NaN).
  std::string b = bytes_;
  write(b, layout_.max_manipulability, std::numeric_limits<double>::quiet_NaN());
  EXPECT_THAT(loadError(b), HasSubstr("corrupt header: max manipulability nan"));
  b = bytes_;
  write(b, layout_.dirs + 8, std::numeric_limits<double>::quiet_NaN());
  EXPECT_THAT(loadError(b), HasSubstr("corrupt header: a direction is not finite"));
  b = bytes_;
  write(b, layout_.dirs + 8, read<double>(b, layout_.dirs + 8) + 1e-3);
  EXPECT_THAT(loadError(b), HasSubstr("direction set differs from the Fibonacci set"));
}

TEST_F(MapLimits, OnlyRegularFilesAreRead) {
  // Before: a directory threw std::ios_base::failure (exit 3); /dev/zero and FIFOs never ended.
  EXPECT_THROW(loadMap(dir_.path()), ParseError);
  try {
    loadMap("/dev/zero");
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_STREQ(e.what(), "/dev/zero: not a regular file (a character device)");
  }
  const auto fifo = dir_.path() / "map.pcrm";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THROW(loadMap(fifo), ParseError);
}

TEST(MapBuildLimits, SampleCountsAboveTheCapAreRefused) {
  // Before: the chunk count wrapped to 0 and the header said 2^64-1 samples.
  BuildSettings s = testing::quickSettings(std::numeric_limits<std::uint64_t>::max());
  try {
    buildMap(*testing::planarArm(), s);
    FAIL() << "no error";
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(e.what(), HasSubstr("buildMap: expected 1..1000000000 samples"));
  }
}

TEST(MapBuildLimits, ResolutionWithoutAnyVoxelIsRefused) {
  // Before: an empty map (0 voxels) was returned and written.
  BuildSettings s = testing::quickSettings(2000);
  s.resolution = 1e-7;
  try {
    buildMap(*testing::planarArm(), s);
    FAIL() << "no error";
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(e.what(), HasSubstr("buildMap: no sample reached the map"));
  }
}

}  // namespace
}  // namespace placecover::reachability
