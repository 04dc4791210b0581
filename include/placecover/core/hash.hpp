#pragma once
/// @file
/// A stable 64-bit content hash (FNV-1a) for cache keys: same bytes, same hash, on every run.

#include <cstdint>
#include <cstring>
#include <string_view>
#include <type_traits>

namespace placecover {

/// Incremental FNV-1a 64-bit hasher.
class Hasher {
 public:
  /// Feeds raw bytes.
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      h_ = (h_ ^ p[i]) * 0x100000001b3ULL;
    }
  }
  /// Feeds a string with its length (so "ab","c" differs from "a","bc").
  void str(std::string_view s) {
    value(static_cast<std::uint64_t>(s.size()));
    bytes(s.data(), s.size());
  }
  /// Feeds a trivially copyable value; doubles are normalised so -0.0 hashes like 0.0.
  template <typename T>
  void value(T v) {
    static_assert(std::is_trivially_copyable_v<T>);
    if constexpr (std::is_floating_point_v<T>) {
      if (v == T(0)) v = T(0);
    }
    bytes(&v, sizeof(T));
  }
  /// The hash of everything fed so far.
  std::uint64_t digest() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

}  // namespace placecover
