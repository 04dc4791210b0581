#pragma once
/// @file
/// The self-contained HTML report (docs/report.md): the data document the viewer reads, built from
/// solution.json (or an evaluation's summary.json) plus the scenario it names, and the page that
/// inlines that document and the viewer bundle.

#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "placecover/pipeline/export.hpp"

namespace placecover::io {

/// Format name and version of the embedded data document (checked by the viewer).
inline constexpr const char* kReportFormat = "placecover-report";
inline constexpr int kReportVersion = 1;

/// Where the report's inputs come from.
struct ReportOptions {
  /// Scenario file to use instead of the one the solution records (its file is then read from
  /// disk as it is now). Empty: the scenario text recorded in solution.json
  /// (`inputs.scenario.text`), its relative files resolved against the folder of the solution's
  /// scenario.file (relative to the working folder, else to the solution's folder, else the
  /// absolute `inputs.scenario.path`); solutions without recorded text: that file from disk.
  std::filesystem::path scenario;
  /// Receives one line per input file recorded in the solution's `inputs` whose content on disk
  /// now differs from the recorded hash, or that is missing, e.g. "warning: robots/x/robot.yaml
  /// changed since the plan (recorded hash H, now N); the report uses the plan's scenario text
  /// but the current robot files". Empty: each line goes to log::warn.
  std::function<void(const std::string&)> warn;
  /// Optional: the speed chart of one partial solution, from its stored trajectory (read by the
  /// same reader as `export`): {"t": [s], "ratio": [[|qd_j| / v_j per sample] per joint]}. io
  /// runs no algorithm, so the caller samples the trajectory (the CLI: pipeline::speedRatios of
  /// pipeline::timingOf). Empty, or a solution without timing: no chart.
  std::function<nlohmann::json(const pipeline::StoredTrajectory& stored)> speed_chart;
};

/// Builds the data document of a solution: scenario meta data, metrics, the robot (URDF text
/// with meshes inlined as base64), environment and target meshes, target points with the
/// partial solution that covers each, candidate poses, per placement the root pose, full joint
/// waypoints with times, the dense tool-focus path and guard points, and the chart series.
/// Settings come from the solution's `config` (task.coverage_radius, task.standoff) when present,
/// else from the scenario; input files that changed since the plan are reported through
/// ReportOptions::warn.
/// @param solution a parsed placecover-solution document
/// @param solution_file its path (named in errors; resolves a relative scenario.file)
/// @throws ParseError "solution_file: problem" for a missing or mistyped key, out-of-range ids,
///         joint names that do not match the scenario's robot, or a scenario that cannot be loaded
nlohmann::json solutionReportData(const nlohmann::json& solution,
                                  const std::filesystem::path& solution_file,
                                  const ReportOptions& options = {});

/// Builds the data document for an input file, detected by its "format" field:
/// "placecover-solution" (solution.json) or "placecover-evaluation" (summary.json: the report of
/// its first run's solution plus the mean/std metrics and the Fig. 7 / Fig. 8 series of all runs).
/// @throws ParseError naming @p input for a missing file, malformed JSON or a bad document
nlohmann::json loadReportData(const std::filesystem::path& input,
                              const ReportOptions& options = {});

/// The HTML page: @p data as an inline JSON script (every '<' escaped) and @p bundle_js as an
/// inline classic script ("</script" escaped). No external references.
std::string renderReportHtml(const nlohmann::json& data, std::string_view bundle_js);

/// Standard base64 (RFC 4648, with padding) of @p bytes.
std::string base64Encode(std::string_view bytes);

/// Reads @p input and the viewer bundle, writes the page to @p out atomically.
/// @throws ParseError for bad input; Error when the bundle is missing (names scripts/setup.sh)
///         or @p out cannot be written. Nothing is written on error.
void writeReport(const std::filesystem::path& input, const std::filesystem::path& out,
                 const std::filesystem::path& bundle, const ReportOptions& options = {});

}  // namespace placecover::io
