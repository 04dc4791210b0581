#pragma once
/// @file
/// Atomic file output: write to a temporary file next to the target, then rename over it, so a
/// crash or an error never leaves a half-written output.

#include <filesystem>
#include <string_view>

namespace placecover {

/// Writes @p contents to @p path atomically (temp file in the same folder + rename).
/// Creates missing parent folders. @throws Error naming the path when writing fails.
void writeFileAtomic(const std::filesystem::path& path, std::string_view contents);

}  // namespace placecover
