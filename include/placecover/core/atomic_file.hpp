#pragma once
/// @file
/// Safe file output: write to a temporary file next to the target, then rename over it, so a
/// crash or an error never leaves a half-written output; never replace anything that is not a
/// regular file; and names that become folders are made safe first.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace placecover {

/// Checks that @p path may be replaced by writeFileAtomic: it does not exist or is a regular
/// file, and its folder does not exist or is a folder. A folder, device node, FIFO, socket or
/// symbolic link (to anything, even a regular file: a link is neither followed nor replaced by a
/// regular file) at @p path is refused. Nothing is created or written.
/// @throws Error "PATH: refusing to replace a device node (not a regular file)" and the like.
void checkReplaceable(const std::filesystem::path& path);

/// Writes @p contents to @p path atomically: checkReplaceable(path), then the temp file
/// `PATH.tmp.PID` in the same folder (created exclusively, links not followed), then rename over
/// @p path. Creates missing parent folders. Removes orphan temp files of @p path first
/// (removeOrphanTempFiles).
/// @throws Error naming the path (and the system's reason) when checking or writing fails.
void writeFileAtomic(const std::filesystem::path& path, std::string_view contents);

/// The temp file writeFileAtomic uses for @p path in process @p pid: `PATH.tmp.PID`.
std::filesystem::path tempFilePath(const std::filesystem::path& path, long pid);

/// Removes the orphan temp files of @p path: regular files `NAME.tmp.PID` in the folder of
/// @p path (NAME its file name) whose process PID no longer runs, or runs but started after the
/// file was last written (the PID was reused, e.g. by this process). Temp files of other live
/// writers are kept. Errors are ignored (cleaning is best effort). Returns the number removed.
std::size_t removeOrphanTempFiles(const std::filesystem::path& path);

/// @p name made safe as one folder name below an output root: every run of characters outside
/// [A-Za-z0-9._-] becomes one '_', leading '.', '_' and '-' are dropped (no "..", no hidden
/// folder, no option-like name) and the result is cut to 100 characters; @p fallback when
/// nothing is left. E.g. "../../x" -> "x", "my scenario" -> "my_scenario".
std::string safeFolderName(std::string_view name, std::string_view fallback = "scenario");

}  // namespace placecover
