#include "fuzz_support.hpp"

#include <cxxabi.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <memory>
#include <system_error>
#include <typeinfo>

#include "placecover/core/log.hpp"

namespace placecover::fuzz {

namespace {

std::string demangle(const char* name) {
  int status = 0;
  std::unique_ptr<char, decltype(&std::free)> out(
      abi::__cxa_demangle(name, nullptr, nullptr, &status), &std::free);
  return status == 0 && out ? std::string(out.get()) : std::string(name);
}

std::filesystem::path scratchBase() {
  if (const char* env = std::getenv("PLACECOVER_FUZZ_TMPDIR"); env != nullptr && *env != '\0') {
    return env;
  }
  std::error_code ec;
  if (std::filesystem::is_directory("/dev/shm", ec) && ::access("/dev/shm", W_OK) == 0) {
    return "/dev/shm";
  }
  return std::filesystem::temp_directory_path();
}

void removeScratch() {
  std::error_code ec;
  std::filesystem::remove_all(scratchDir(), ec);
}

}  // namespace

bool verbose() {
  static const bool on = [] {
    const char* env = std::getenv("PLACECOVER_FUZZ_VERBOSE");
    return env != nullptr && *env != '\0';
  }();
  return on;
}

void initialize(bool enter_source_dir) {
  log::setLevel(log::Level::kOff);
  ::setenv("PLACECOVER_MAX_MEMORY", "1073741824", /*overwrite=*/0);
  if (!enter_source_dir) return;
  std::error_code ec;
  std::filesystem::current_path(sourceDir(), ec);
  if (ec) {
    std::fprintf(stderr, "fuzz: cannot enter the source folder %s: %s\n", sourceDir().c_str(),
                 ec.message().c_str());
    std::abort();
  }
}

void abortOnUnexpectedException(const char* harness) {
  try {
    throw;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: exception of the exit-3 class (not a placecover::Error): %s: %s\n",
                 harness, demangle(typeid(e).name()).c_str(), e.what());
  } catch (...) {
    const std::type_info* t = abi::__cxa_current_exception_type();
    std::fprintf(stderr, "%s: exception of the exit-3 class: %s\n", harness,
                 t != nullptr ? demangle(t->name()).c_str() : "unknown type");
  }
  std::fflush(stderr);
  std::abort();
}

void contractViolated(const char* harness, const std::string& what) {
  std::fprintf(stderr, "%s: contract violated: %s\n", harness, what.c_str());
  std::fflush(stderr);
  std::abort();
}

void checkMesh(const char* harness, const geometry::TriangleMesh& mesh, const std::string& what) {
  const auto n = static_cast<long>(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!mesh.vertices[i].allFinite()) {
      contractViolated(harness, what + ": vertex " + std::to_string(i) + " is not finite");
    }
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3i& f = mesh.triangles[t];
    if ((f.array() < 0).any() || (f.array() >= n).any()) {
      contractViolated(harness, what + ": triangle " + std::to_string(t) + " indexes past the " +
                                    std::to_string(n) + " vertices");
    }
  }
  const auto [lo, hi] = mesh.bounds();
  if (!std::isfinite(mesh.area()) || !lo.allFinite() || !hi.allFinite()) {
    contractViolated(harness, what + ": area or bounds are not finite");
  }
}

const std::filesystem::path& scratchDir() {
  static const std::filesystem::path dir = [] {
    auto d = scratchBase() / ("placecover-fuzz-" + std::to_string(::getpid()));
    std::error_code ec;
    std::filesystem::create_directories(d, ec);
    if (ec) {
      std::fprintf(stderr, "fuzz: cannot create %s: %s\n", d.c_str(), ec.message().c_str());
      std::abort();
    }
    std::atexit(removeScratch);
    return d;
  }();
  return dir;
}

void writeFile(const std::filesystem::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
}

const std::filesystem::path& sourceDir() {
  static const std::filesystem::path dir = [] {
    const char* env = std::getenv("PLACECOVER_SOURCE_DIR");
    return std::filesystem::path(env != nullptr && *env != '\0' ? env : PLACECOVER_SOURCE_DIR);
  }();
  return dir;
}

}  // namespace placecover::fuzz
