#pragma once
/// @file
/// The map harness's input layouts (fuzz_map and its seed tool fuzz_map_seeds share them).
///
/// Byte 0 selects the layout (selector % 3), the rest is the body:
///  - kRaw: the body is the whole map file, as parseMap reads it.
///  - kChecksummed: the body is a map file without its last 8 bytes; the harness appends the
///    FNV-1a checksum, so mutations get past the checksum test.
///  - kStructured: the body is a little-endian u32 N, N header bytes (magic up to and including
///    the "compressed size" field) and the uncompressed payload. The harness zstd-compresses the
///    payload, writes its compressed size into the header's last 8 bytes (and, when
///    (selector / 3) % 2 == 1, its raw size into the 8 before), appends the checksum: mutations
///    then reach the grid and payload checks and the ReachabilityMap constructor.

#include <cstdint>
#include <string>
#include <string_view>

#include "placecover/core/hash.hpp"

namespace placecover::fuzz {

enum class MapLayout : std::uint8_t { kRaw = 0, kChecksummed = 1, kStructured = 2 };

/// The checksum parseMap expects in a map file's last 8 bytes, over everything before them.
inline std::uint64_t mapChecksum(std::string_view bytes) {
  Hasher h;
  h.bytes(bytes.data(), bytes.size());
  return h.digest();
}

/// Appends the 8 little-endian bytes of @p v.
inline void appendU64(std::string& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFFU));
}

/// Overwrites the 8 bytes at @p at with @p v (little-endian).
inline void storeU64(std::string& out, std::size_t at, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out[at + i] = static_cast<char>((v >> (8 * i)) & 0xFFU);
}

}  // namespace placecover::fuzz
