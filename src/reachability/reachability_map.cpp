#include "placecover/reachability/reachability_map.hpp"

#include <algorithm>
#include <string>

#include "placecover/core/error.hpp"

namespace placecover::reachability {

namespace {
void checkSizes(const char* function, std::size_t a, std::size_t b, const char* what) {
  if (a != b) {
    throw InvalidArgument(std::string("ReachabilityMap::") + function + ": expected " +
                          std::to_string(a) + " " + what + ", got " + std::to_string(b));
  }
}
}  // namespace

ReachabilityMap::ReachabilityMap(MapMetadata metadata, GridSpec grid, DirectionSet directions,
                                 std::vector<std::uint8_t> position_codes,
                                 std::vector<std::uint8_t> direction_codes)
    : meta_(std::move(metadata)),
      grid_(std::move(grid)),
      dirs_(std::move(directions)),
      position_(std::move(position_codes)),
      dir_codes_(std::move(direction_codes)),
      dir_count_(static_cast<std::size_t>(dirs_.size())) {
  if (!(grid_.resolution > 0.0) || !std::isfinite(grid_.resolution) ||
      (grid_.dims.array() < 0).any()) {
    throw InvalidArgument("ReachabilityMap: expected a resolution > 0 and dims >= 0, got " +
                          std::to_string(grid_.resolution));
  }
  checkSizes("ReachabilityMap", grid_.numVoxels(), position_.size(), "position codes");
  if (dir_count_ == 0) throw InvalidArgument("ReachabilityMap: expected >= 1 direction, got 0");
  const std::size_t words = (position_.size() + 63U) / 64U;
  bits_.assign(words, 0);
  rank_.assign(words, 0);
  std::size_t count = 0;
  for (std::size_t w = 0; w < words; ++w) {
    rank_[w] = static_cast<std::uint32_t>(count);
    const std::size_t end = std::min(position_.size(), (w + 1) * 64U);
    for (std::size_t v = w * 64U; v < end; ++v) {
      if (position_[v] != 0) bits_[w] |= std::uint64_t{1} << (v & 63U);
    }
    count += static_cast<std::size_t>(std::popcount(bits_[w]));
  }
  filled_ = count;
  checkSizes("ReachabilityMap", filled_ * dir_count_, dir_codes_.size(), "direction codes");
  inv_res_ = 1.0 / grid_.resolution;
  for (int i = 0; i < 3; ++i) {
    key0_[static_cast<std::size_t>(i)] = grid_.min_key[i];
    dimd_[static_cast<std::size_t>(i)] = grid_.dims[i];
  }
}

float ReachabilityMap::quality(const Eigen::Vector3d& p_B, const Eigen::Vector3d& direction_B,
                               double max_angle) const {
  const std::int64_t v = voxelIndex(p_B);
  if (v < 0 || position_[static_cast<std::size_t>(v)] == 0) return 0.0F;
  const std::uint8_t* codes = &dir_codes_[rank(static_cast<std::size_t>(v)) * dir_count_];
  // When any bin lies in the cone the nearest one does too, so the nearest bin only matters
  // when the cone holds no reached bin.
  const std::uint8_t best =
      dirs_.maxWithin(direction_B, std::cos(max_angle) * direction_B.norm(), codes);
  return kCodeScale * (best > 0 ? best : codes[dirs_.nearest(direction_B)]);
}

void ReachabilityMap::quality(std::span<const Eigen::Vector3d> p_B, std::span<float> out) const {
  checkSizes("quality", p_B.size(), out.size(), "outputs");
  for (std::size_t i = 0; i < p_B.size(); ++i) out[i] = quality(p_B[i]);
}

void ReachabilityMap::quality(std::span<const Eigen::Vector3d> p_B,
                              std::span<const Eigen::Vector3d> direction_B,
                              std::span<float> out) const {
  checkSizes("quality", p_B.size(), direction_B.size(), "directions");
  checkSizes("quality", p_B.size(), out.size(), "outputs");
  for (std::size_t i = 0; i < p_B.size(); ++i) out[i] = quality(p_B[i], direction_B[i]);
}

void ReachabilityMap::qualityWorld(const Eigen::Isometry3d& X_WB,
                                   std::span<const Eigen::Vector3d> p_W,
                                   std::span<float> out) const {
  checkSizes("qualityWorld", p_W.size(), out.size(), "outputs");
  const Eigen::Isometry3d X_BW = X_WB.inverse();
  for (std::size_t i = 0; i < p_W.size(); ++i) out[i] = quality(X_BW * p_W[i]);
}

void ReachabilityMap::qualityWorld(const Eigen::Isometry3d& X_WB,
                                   std::span<const Eigen::Vector3d> p_W,
                                   std::span<const Eigen::Vector3d> direction_W,
                                   std::span<float> out) const {
  checkSizes("qualityWorld", p_W.size(), direction_W.size(), "directions");
  checkSizes("qualityWorld", p_W.size(), out.size(), "outputs");
  const Eigen::Isometry3d X_BW = X_WB.inverse();
  for (std::size_t i = 0; i < p_W.size(); ++i) {
    out[i] = quality(X_BW * p_W[i], X_BW.linear() * direction_W[i]);
  }
}

Eigen::Vector3d ReachabilityMap::voxelCenter(std::size_t v) const {
  const auto nx = static_cast<std::size_t>(grid_.dims.x());
  const auto ny = static_cast<std::size_t>(grid_.dims.y());
  const std::size_t ix = v % nx, iy = (v / nx) % ny, iz = v / (nx * ny);
  const Eigen::Vector3d idx(static_cast<double>(ix), static_cast<double>(iy),
                            static_cast<double>(iz));
  return grid_.minCorner() + (idx.array() + 0.5).matrix() * grid_.resolution;
}

std::vector<std::uint64_t> ReachabilityMap::histogram(int bins) const {
  if (bins <= 0) {
    throw InvalidArgument("ReachabilityMap::histogram: expected bins > 0, got " +
                          std::to_string(bins));
  }
  std::vector<std::uint64_t> h(static_cast<std::size_t>(bins), 0);
  for (std::uint8_t c : position_) {
    if (c == 0) continue;
    const int b = std::min(bins - 1, (c - 1) * bins / 255);
    ++h[static_cast<std::size_t>(b)];
  }
  return h;
}

std::size_t ReachabilityMap::memoryBytes() const {
  return position_.capacity() + bits_.capacity() * sizeof(std::uint64_t) +
         rank_.capacity() * sizeof(std::uint32_t) + dir_codes_.capacity() +
         static_cast<std::size_t>(dirs_.size()) * 4 * sizeof(double) + sizeof(*this);
}

}  // namespace placecover::reachability
