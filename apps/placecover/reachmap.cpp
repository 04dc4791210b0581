// `placecover reachmap build|info|slice`: build, inspect and picture reachability maps.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "placecover/collision/collision_model.hpp"
#include "placecover/io/robot_config.hpp"
#include "placecover/reachability/map_file.hpp"
#include "placecover/reachability/map_slice.hpp"
#include "reachmap_print.hpp"

namespace placecover::app {

namespace {

struct BuildArgs {
  std::string robot, out;
  reachability::BuildSettings settings;
};

void runBuild(const BuildArgs& a) {
  const auto model = io::loadRobotConfig(a.robot);
  const collision::CollisionModel collision(model);
  ProgressBar bar;
  reachability::BuildReport report;
  const auto map = reachability::buildMap(
      collision, a.settings,
      [&bar](const reachability::GrowthPoint& g, std::uint64_t total) { bar.update(g, total); },
      &report);
  bar.finish();
  reachability::saveMap(a.out, map);
  printBuildSummary(a.robot, a.out, map, report);
}

void addBuild(CLI::App& parent, int& exit_code) {
  auto* cmd = parent.add_subcommand("build", "build a robot's reachability map by sampling");
  static BuildArgs a;
  cmd->add_option("ROBOT", a.robot, "robot config YAML")->required();
  cmd->add_option("--out,-o", a.out, "output map file (.pcrm)")->required();
  cmd->add_option("--samples", a.settings.samples, "configurations to sample")
      ->capture_default_str()
      ->check(kSamplesCheck);
  cmd->add_option("--resolution", a.settings.resolution, "voxel edge (m)")
      ->capture_default_str()
      ->check(kResolutionCheck);
  cmd->add_option("--seed", a.settings.seed, "random seed")
      ->capture_default_str()
      ->check(kSeedCheck);
  cmd->add_option("--threads", a.settings.threads, "worker threads (0: all cores)")
      ->capture_default_str()
      ->check(kThreadsCheck);
  cmd->add_option("--directions", a.settings.num_directions, "tool-axis direction bins")
      ->capture_default_str()
      ->check(CLI::Range(reachability::kMinDirections, reachability::kMaxDirections));
  cmd->callback([&exit_code] {
    runBuild(a);
    exit_code = kExitOk;
  });
}

void addInfo(CLI::App& parent, int& exit_code) {
  auto* cmd = parent.add_subcommand("info", "print what a reachability map file holds");
  static std::string file;
  cmd->add_option("FILE", file, "map file (.pcrm)")->required();
  cmd->callback([&exit_code] {
    printMapInfo(file, reachability::loadMap(file));
    exit_code = kExitOk;
  });
}

void addSlice(CLI::App& parent, int& exit_code) {
  auto* cmd = parent.add_subcommand("slice", "picture a 2D cut of a map (SVG or PNG)");
  static std::string file, axis = "z", out;
  static double at = 0.0;
  cmd->add_option("FILE", file, "map file (.pcrm)")->required();
  cmd->add_option("--axis", axis, "axis the cut is perpendicular to")
      ->capture_default_str()
      ->check(CLI::IsMember({"x", "y", "z"}));
  cmd->add_option("--at", at, "coordinate of the cut along the axis (m, base frame)")
      ->required()
      ->check(kCoordinateCheck);
  cmd->add_option("--out,-o", out, "picture file (.svg or .png)")->required();
  cmd->callback([&exit_code] {
    const auto map = reachability::loadMap(file);
    const auto slice = reachability::sliceMap(map, reachability::parseSliceAxis(axis), at);
    reachability::writeSliceImage(out, slice);
    std::printf("wrote %s: %s cut in [%.3f, %.3f) m, %d x %d cells of %.3f m, %zu reached\n",
                out.c_str(), axis.c_str(), slice.layer_min, slice.layer_max, slice.width,
                slice.height, slice.cell, slice.filled);
    exit_code = kExitOk;
  });
}

}  // namespace

void addReachmapCommands(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("reachmap", "reachability maps: build, info, slice");
  cmd->require_subcommand(1);
  addBuild(*cmd, exit_code);
  addInfo(*cmd, exit_code);
  addSlice(*cmd, exit_code);
}

}  // namespace placecover::app
