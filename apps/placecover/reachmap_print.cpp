#include "reachmap_print.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "placecover/reachability/map_file.hpp"

namespace placecover::app {

namespace {
using reachability::ReachabilityMap;

void printGrid(const ReachabilityMap& map) {
  const auto& g = map.grid();
  const Eigen::Vector3d lo = g.minCorner(), hi = g.maxCorner();
  std::printf(
      "resolution %.3f m, grid %d x %d x %d voxels, bounds [%.3f %.3f %.3f] .. "
      "[%.3f %.3f %.3f] m (base frame)\n",
      g.resolution, g.dims.x(), g.dims.y(), g.dims.z(), lo.x(), lo.y(), lo.z(), hi.x(), hi.y(),
      hi.z());
  const double total = static_cast<double>(std::max<std::size_t>(1, g.numVoxels()));
  std::printf(
      "filled voxels %zu of %zu (%.1f %%), %d tool-axis directions (bin radius %.1f deg), "
      "memory %s\n",
      map.numFilled(), g.numVoxels(), 100.0 * static_cast<double>(map.numFilled()) / total,
      map.directions().size(), map.directions().binRadius() * 180.0 / M_PI,
      formatBytes(map.memoryBytes()).c_str());
}

void printGrowth(const ReachabilityMap& map, const std::vector<double>* seconds) {
  const auto& growth = map.metadata().growth;
  if (growth.empty()) return;
  std::printf("growth (samples -> filled voxels):\n");
  const auto last = static_cast<double>(growth.back().filled_voxels);
  for (std::size_t i = 0; i < growth.size(); ++i) {
    const auto& p = growth[i];
    std::printf("  %12llu samples %10llu valid %10llu voxels %6.2f %%",
                static_cast<unsigned long long>(p.samples),
                static_cast<unsigned long long>(p.valid_samples),
                static_cast<unsigned long long>(p.filled_voxels),
                last > 0 ? 100.0 * static_cast<double>(p.filled_voxels) / last : 0.0);
    if (seconds != nullptr && i < seconds->size()) std::printf("  %8.2f s", (*seconds)[i]);
    std::printf("\n");
  }
  for (std::size_t i = 0; i < growth.size(); ++i) {
    if (static_cast<double>(growth[i].filled_voxels) >= 0.99 * last) {
      std::printf("99 %% of the final voxels after %llu samples",
                  static_cast<unsigned long long>(growth[i].samples));
      if (seconds != nullptr && i < seconds->size()) std::printf(" (%.2f s)", (*seconds)[i]);
      std::printf("\n");
      break;
    }
  }
}
}  // namespace

ProgressBar::ProgressBar() : tty_(::isatty(2) == 1) {}

void ProgressBar::update(const reachability::GrowthPoint& g, std::uint64_t total) {
  if (!tty_) return;
  constexpr int kWidth = 40;
  const double f = total > 0 ? static_cast<double>(g.samples) / static_cast<double>(total) : 1.0;
  const int n = static_cast<int>(std::lround(f * kWidth));
  std::string bar(static_cast<std::size_t>(n), '#');
  bar.resize(kWidth, '.');
  std::fprintf(stderr, "\r[%s] %5.1f %% %llu/%llu samples, %llu voxels", bar.c_str(), 100.0 * f,
               static_cast<unsigned long long>(g.samples), static_cast<unsigned long long>(total),
               static_cast<unsigned long long>(g.filled_voxels));
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressBar::finish() {
  if (drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

std::string formatBytes(std::uint64_t bytes) {
  char buf[32];
  const auto b = static_cast<double>(bytes);
  if (bytes < 1024U) {
    std::snprintf(buf, sizeof(buf), "%llu B", static_cast<unsigned long long>(bytes));
  } else if (b < 1024.0 * 1024.0) {
    std::snprintf(buf, sizeof(buf), "%.1f KiB", b / 1024.0);
  } else {
    std::snprintf(buf, sizeof(buf), "%.2f MiB", b / (1024.0 * 1024.0));
  }
  return buf;
}

void printBuildSummary(const std::string& robot_file, const std::filesystem::path& out,
                       const ReachabilityMap& map, const reachability::BuildReport& r) {
  const auto& m = map.metadata();
  std::printf("reachability map of robot %s (%s) -> %s\n", m.robot_name.c_str(), robot_file.c_str(),
              out.string().c_str());
  std::printf(
      "map hash %s, robot hash %s, seed %llu\n", reachability::hashToString(m.map_hash).c_str(),
      reachability::hashToString(m.robot_hash).c_str(), static_cast<unsigned long long>(m.seed));
  const double n = static_cast<double>(std::max<std::uint64_t>(1, r.samples));
  std::printf(
      "samples %llu: %llu counted, %.1f %% self-colliding, %.1f %% beyond coupled joint "
      "limits; %d threads, %.2f s (%.0f samples/s)\n",
      static_cast<unsigned long long>(r.samples), static_cast<unsigned long long>(r.valid_samples),
      100.0 * r.self_colliding / n, 100.0 * r.limit_violating / n, r.threads, r.seconds,
      r.samplesPerSecond());
  printGrid(map);
  std::error_code ec;
  const auto size = std::filesystem::file_size(out, ec);
  if (!ec) std::printf("file %s\n", formatBytes(size).c_str());
  printGrowth(map, &r.checkpoint_seconds);
}

void printMapInfo(const std::filesystem::path& file, const ReachabilityMap& map) {
  const auto& m = map.metadata();
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  std::printf("file %s (%s), format version %u\n", file.string().c_str(),
              formatBytes(ec ? 0 : size).c_str(), reachability::kMapFormatVersion);
  std::printf("robot %s, robot hash %s, map hash %s\n", m.robot_name.c_str(),
              reachability::hashToString(m.robot_hash).c_str(),
              reachability::hashToString(m.map_hash).c_str());
  printGrid(map);
  static const char* kKinds[] = {"translation", "rotation", "full"};
  std::printf(
      "samples %llu (%llu counted), seed %llu; quality = manipulability (%s%s) / %.6g\n",
      static_cast<unsigned long long>(m.samples), static_cast<unsigned long long>(m.valid_samples),
      static_cast<unsigned long long>(m.seed), kKinds[static_cast<int>(m.manipulability.kind)],
      m.manipulability.penalize_joint_limits ? ", joint-limit penalty" : "", m.max_manipulability);
  constexpr int kBins = 10;
  const auto h = map.histogram(kBins);
  const std::uint64_t peak = std::max<std::uint64_t>(1, *std::max_element(h.begin(), h.end()));
  std::printf("quality histogram (reached voxels):\n");
  for (int b = 0; b < kBins; ++b) {
    const auto c = h[static_cast<std::size_t>(b)];
    const std::string bar(static_cast<std::size_t>(40 * c / peak), '#');
    std::printf("  %.1f-%.1f %10llu %s\n", b / 10.0, (b + 1) / 10.0,
                static_cast<unsigned long long>(c), bar.c_str());
  }
  printGrowth(map, nullptr);
}

}  // namespace placecover::app
