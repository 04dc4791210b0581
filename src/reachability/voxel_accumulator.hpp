#pragma once
// Build-time voxel store: an open-addressing hash map from a packed voxel key to a block of
// floats (best manipulability overall, then per direction bin; -1 = not reached). Merging two
// accumulators takes the element-wise max, so the result is independent of merge order.

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <vector>

namespace placecover::reachability::detail {

/// Voxel lattice coordinates must satisfy |k| < kKeyLimit to be packed.
inline constexpr std::int64_t kKeyLimit = std::int64_t{1} << 20;

/// Packs lattice coordinates (each |k| < kKeyLimit) into one non-zero 64-bit key.
inline std::uint64_t packKey(std::int64_t x, std::int64_t y, std::int64_t z) {
  return (static_cast<std::uint64_t>(x + kKeyLimit) << 42U) |
         (static_cast<std::uint64_t>(y + kKeyLimit) << 21U) |
         static_cast<std::uint64_t>(z + kKeyLimit);
}

/// Inverse of packKey.
inline Eigen::Vector3i unpackKey(std::uint64_t key) {
  constexpr std::uint64_t kMask = (std::uint64_t{1} << 21U) - 1U;
  return {static_cast<int>(static_cast<std::int64_t>(key >> 42U) - kKeyLimit),
          static_cast<int>(static_cast<std::int64_t>((key >> 21U) & kMask) - kKeyLimit),
          static_cast<int>(static_cast<std::int64_t>(key & kMask) - kKeyLimit)};
}

class VoxelAccumulator {
 public:
  explicit VoxelAccumulator(int num_directions)
      : stride_(static_cast<std::size_t>(num_directions) + 1U) {
    rehash(1024);
  }

  std::size_t size() const { return keys_.size(); }
  std::size_t stride() const { return stride_; }
  std::uint64_t key(std::size_t i) const { return keys_[i]; }
  const float* block(std::size_t i) const { return &values_[i * stride_]; }

  /// Records manipulability @p m at voxel @p key, direction bin @p dir.
  void update(std::uint64_t key, int dir, float m) {
    float* b = &values_[findOrInsert(key) * stride_];
    b[0] = std::max(b[0], m);
    b[1 + dir] = std::max(b[1 + dir], m);
  }

  /// Element-wise max of @p other into this.
  void merge(const VoxelAccumulator& other) {
    for (std::size_t i = 0; i < other.size(); ++i) {
      float* b = &values_[findOrInsert(other.keys_[i]) * stride_];
      const float* o = other.block(i);
      for (std::size_t k = 0; k < stride_; ++k) b[k] = std::max(b[k], o[k]);
    }
  }

  /// Empties the store, keeping its capacity.
  void clear() {
    std::fill(slots_.begin(), slots_.end(), kEmpty);
    keys_.clear();
    values_.clear();
  }

 private:
  static constexpr std::uint32_t kEmpty = 0xffffffffU;

  static std::size_t slotOf(std::uint64_t key, std::size_t mask) {
    key ^= key >> 33U;
    key *= 0xff51afd7ed558ccdULL;
    key ^= key >> 33U;
    return static_cast<std::size_t>(key) & mask;
  }

  std::size_t findOrInsert(std::uint64_t key) {
    const std::size_t mask = slots_.size() - 1U;
    for (std::size_t s = slotOf(key, mask);; s = (s + 1U) & mask) {
      const std::uint32_t idx = slots_[s];
      if (idx == kEmpty) {
        slots_[s] = static_cast<std::uint32_t>(keys_.size());
        keys_.push_back(key);
        values_.resize(values_.size() + stride_, -1.0F);
        const std::size_t index = keys_.size() - 1U;
        if (keys_.size() * 2U > slots_.size()) rehash(slots_.size() * 2U);
        return index;
      }
      if (keys_[idx] == key) return idx;
    }
  }

  void rehash(std::size_t num_slots) {
    slots_.assign(num_slots, kEmpty);
    const std::size_t mask = num_slots - 1U;
    for (std::size_t i = 0; i < keys_.size(); ++i) {
      std::size_t s = slotOf(keys_[i], mask);
      while (slots_[s] != kEmpty) s = (s + 1U) & mask;
      slots_[s] = static_cast<std::uint32_t>(i);
    }
  }

  std::size_t stride_;
  std::vector<std::uint32_t> slots_;
  std::vector<std::uint64_t> keys_;
  std::vector<float> values_;
};

}  // namespace placecover::reachability::detail
