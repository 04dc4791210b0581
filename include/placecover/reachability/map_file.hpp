#pragma once
/// @file
/// The reachability map file (.pcrm, docs/reachability.md): a little-endian header, a
/// zstd-compressed payload and an FNV-1a checksum. Loading validates everything and fails with a
/// one-line ParseError naming the file and the reason.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "placecover/reachability/reachability_map.hpp"

namespace placecover::reachability {

/// The 8 bytes every map file starts with.
inline constexpr std::string_view kMapMagic{"PCRMAP\r\n", 8};
/// The format version this build writes and reads.
inline constexpr std::uint32_t kMapFormatVersion = 1;

/// The whole file as bytes (deterministic: the same map gives the same bytes).
std::string serializeMap(const ReachabilityMap& map);

/// Parses file bytes. @p source names the file in errors. When @p expected_hash is given, a map
/// with another mapHash() is rejected ("built for another robot or settings").
/// @throws ParseError "SOURCE: REASON" for bad magic, unsupported version, truncation, checksum
/// mismatch, a corrupt payload, inconsistent grid data or a hash mismatch.
ReachabilityMap parseMap(std::string_view bytes, const std::string& source,
                         std::optional<std::uint64_t> expected_hash = std::nullopt);

/// Writes serializeMap(map) atomically (temp file + rename). @throws Error naming the path.
void saveMap(const std::filesystem::path& path, const ReachabilityMap& map);

/// Reads and parses a map file. @throws ParseError as parseMap, or when the file can't be read.
ReachabilityMap loadMap(const std::filesystem::path& path,
                        std::optional<std::uint64_t> expected_hash = std::nullopt);

/// "0x" and 16 lower-case hex digits.
std::string hashToString(std::uint64_t hash);

}  // namespace placecover::reachability
