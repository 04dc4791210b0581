#pragma once
// Text output of the `reachmap` commands (kept out of reachmap.cpp so CLI11 is parsed once).

#include <cstdint>
#include <filesystem>
#include <string>

#include "placecover/reachability/map_build.hpp"

namespace placecover::app {

/// A progress bar on stderr when it is a terminal (no-op otherwise).
class ProgressBar {
 public:
  ProgressBar();
  /// Redraws the bar for @p g of @p total samples.
  void update(const reachability::GrowthPoint& g, std::uint64_t total);
  /// Ends the bar's line.
  void finish();

 private:
  bool tty_ = false;
  bool drawn_ = false;
};

/// "1.23 MB" style size.
std::string formatBytes(std::uint64_t bytes);

/// The summary of `reachmap build`.
void printBuildSummary(const std::string& robot_file, const std::filesystem::path& out,
                       const reachability::ReachabilityMap& map,
                       const reachability::BuildReport& report);

/// The report of `reachmap info`.
void printMapInfo(const std::filesystem::path& file, const reachability::ReachabilityMap& map);

}  // namespace placecover::app
