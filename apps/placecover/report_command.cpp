// `placecover report DIR/solution.json|DIR/summary.json [--out FILE] [--scenario FILE]`.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.hpp"
#include "placecover/core/error.hpp"
#include "placecover/core/limits.hpp"
#include "placecover/io/report.hpp"
#include "placecover/pipeline/export.hpp"
#include "placecover/pipeline/timing.hpp"

#ifndef PLACECOVER_VIEWER_BUNDLE
#define PLACECOVER_VIEWER_BUNDLE "viewer/dist/bundle.js"
#endif

namespace placecover::app {

namespace {
// The report's speed chart of one partial solution (io::ReportOptions::speed_chart).
nlohmann::json speedChart(const std::string& file, const pipeline::StoredTrajectory& stored) {
  try {
    const pipeline::SpeedRatios r =
        pipeline::speedRatios(stored.waypoints, pipeline::timingOf(stored));
    return {{"t", r.t}, {"ratio", r.ratio}};
  } catch (const InvalidArgument& e) {
    throw ParseError(file, "key 'partial_solutions[" + std::to_string(stored.index) +
                               "].trajectory.timing': " + e.what());
  }
}

struct ReportCliOptions {
  std::string input;
  std::string out;
  std::string scenario;
};

/// The viewer bundle: $PLACECOVER_VIEWER_BUNDLE, else the build's path, else the one an install
/// puts beside the binary (<prefix>/share/placecover/viewer/bundle.js).
std::filesystem::path viewerBundle() {
  const char* env = std::getenv("PLACECOVER_VIEWER_BUNDLE");
  if (env != nullptr && *env != '\0') return env;
  std::filesystem::path built(PLACECOVER_VIEWER_BUNDLE);
  std::error_code ec;
  if (std::filesystem::is_regular_file(built, ec)) return built;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    auto installed = exe.parent_path().parent_path() / "share/placecover/viewer/bundle.js";
    if (std::filesystem::is_regular_file(installed, ec)) return installed;
  }
  return built;
}
}  // namespace

void addReportCommand(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<ReportCliOptions>();
  auto* cmd = app.add_subcommand(
      "report", "write a self-contained HTML report (3D view, playback, metrics, charts)");
  cmd->add_option("INPUT", opts->input, "solution.json of `plan` or summary.json of `evaluate`")
      ->required();
  cmd->add_option("--out", opts->out, "output HTML file (default: report.html beside INPUT)");
  cmd->add_option("--scenario", opts->scenario,
                  "scenario file (default: the one the solution names)");
  cmd->callback([opts, &exit_code] {
    const std::filesystem::path input = opts->input;
    const std::filesystem::path out =
        opts->out.empty() ? input.parent_path() / "report.html" : std::filesystem::path(opts->out);
    io::ReportOptions options;
    options.scenario = opts->scenario;
    options.warn = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
    options.speed_chart = [file = input.string()](const pipeline::StoredTrajectory& stored) {
      return speedChart(file, stored);
    };
    limits::checkInputFile(input, limits::kMaxTextFileBytes);  // no device, FIFO or huge file
    io::writeReport(input, out, viewerBundle(), options);
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(out, ec);
    std::printf("wrote %s (%.1f MB)\n", out.string().c_str(),
                ec ? 0.0 : static_cast<double>(bytes) / 1e6);
    exit_code = kExitOk;
  });
}

}  // namespace placecover::app
