#pragma once
/// @file
/// The self-contained HTML report (docs/report.md): the data document the viewer reads, built from
/// solution.json (or an evaluation's summary.json) plus the scenario it names, and the page that
/// inlines that document and the viewer bundle.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace placecover::io {

/// Format name and version of the embedded data document (checked by the viewer).
inline constexpr const char* kReportFormat = "placecover-report";
inline constexpr int kReportVersion = 1;

/// Where the report's inputs come from.
struct ReportOptions {
  /// Scenario file to use instead of the one the solution names (empty: the solution's
  /// scenario.file, relative to the working folder, else to the solution's folder).
  std::filesystem::path scenario;
};

/// Builds the data document of a solution: scenario meta data, metrics, the robot (URDF text
/// with meshes inlined as base64), environment and target meshes, target points with the
/// partial solution that covers each, candidate poses, per placement the root pose, full joint
/// waypoints with times, the dense tool-focus path and guard points, and the chart series.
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
