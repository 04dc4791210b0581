#pragma once
/// @file
/// What every libFuzzer harness in fuzz/ shares (fuzz/README.md): the exception policy of the
/// command-line contract, contract checks on what a parser returns, a scratch folder for inputs
/// that must be files, and quiet logging.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

#include "placecover/core/error.hpp"
#include "placecover/geometry/mesh.hpp"

namespace placecover::fuzz {

/// Once per process, from LLVMFuzzerInitialize: logging off; PLACECOVER_MAX_MEMORY = 1 GiB unless
/// already set, so that the input-limits memory check refuses jobs the fuzzer's -rss_limit_mb
/// (2048 MB in scripts/fuzz.sh) would otherwise kill. With @p enter_source_dir the working folder
/// becomes sourceDir() (relative paths on the command line, such as corpus folders, then resolve
/// against it: scripts/fuzz.sh passes absolute ones).
void initialize(bool enter_source_dir = false);

/// Aborts (libFuzzer then saves the input) after printing the exception in flight, which is not a
/// placecover::Error: the CLI would exit 3 ("internal error") on it. Call only inside a catch.
[[noreturn]] void abortOnUnexpectedException(const char* harness);

/// Aborts after printing "@p harness: contract violated: @p what": a parser accepted the input
/// but returned something it promises never to return (a non-finite vertex, an index out of range).
[[noreturn]] void contractViolated(const char* harness, const std::string& what);

/// True when $PLACECOVER_FUZZ_VERBOSE is set: runOne then prints the outcome of every input
/// ("accepted" or the error message), to check what the seeds reach.
bool verbose();

/// Runs @p body on one input. placecover::Error (bad input, exit 2) is the expected outcome of
/// most inputs; every other exception aborts (abortOnUnexpectedException). Returns 0 for
/// LLVMFuzzerTestOneInput.
template <typename Body>
int runOne(const char* harness, Body&& body) noexcept {
  try {
    body();
    if (verbose()) std::fprintf(stderr, "%s: accepted\n", harness);
  } catch (const Error& e) {
    if (verbose()) std::fprintf(stderr, "%s: rejected: %s\n", harness, e.what());
  } catch (...) {
    abortOnUnexpectedException(harness);
  }
  return 0;
}

/// Checks what loadMesh promises of a mesh it returns: finite vertices, every triangle index in
/// range; and that area() and bounds() are finite. @p what names the mesh in a violation.
void checkMesh(const char* harness, const geometry::TriangleMesh& mesh, const std::string& what);

/// This process's scratch folder: $PLACECOVER_FUZZ_TMPDIR (scripts/fuzz.sh sets it), else
/// /dev/shm or the system temp folder, plus "placecover-fuzz-PID". Created on first use and
/// removed at a normal exit.
const std::filesystem::path& scratchDir();

/// Replaces @p path's content with @p bytes. Aborts when it cannot (the environment is broken;
/// the input is not at fault, but every following run would be meaningless).
void writeFile(const std::filesystem::path& path, std::string_view bytes);

/// The project source folder ($PLACECOVER_SOURCE_DIR, else the one the harness was built from).
const std::filesystem::path& sourceDir();

/// @p data as a string.
inline std::string bytesOf(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace placecover::fuzz
