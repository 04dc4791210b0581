#pragma once
/// @file
/// solution.json (fields listed in docs/solution-format.md and the DESIGN's CLI contract), and
/// the provenance blocks (`placecover_version`, `inputs`) it shares with bound.json and
/// summary.json.

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "placecover/io/scenario_run.hpp"

namespace placecover::io {

/// Name of the content hash of `inputs` (FNV-1a, 64 bit, over the file's bytes; 16 hex digits).
inline constexpr const char* kInputHashAlgorithm = "fnv1a64";

/// The content hash of @p bytes as `inputs` writes it: FNV-1a 64 (placecover::Hasher::bytes,
/// no length prefix) as 16 lowercase hex digits.
std::string contentHash(std::string_view bytes);

/// The bytes of @p path, or nothing when it is not a regular file or cannot be read.
std::optional<std::string> tryReadFile(const std::filesystem::path& path);

/// Size and content hash of a file.
struct FileDigest {
  std::uint64_t bytes = 0;
  std::string hash;  ///< contentHash of the file's bytes
};

/// The digest of @p path, read in chunks (never held in memory whole), or nothing when it is not
/// a regular file or cannot be read.
std::optional<FileDigest> digestFile(const std::filesystem::path& path);

/// One file a scenario was loaded from.
struct InputFile {
  std::string role;            ///< "scenario" | "robot_config" | "urdf" | "srdf" | "mesh"
  std::filesystem::path path;  ///< absolute, lexically normal
};

/// The files @p scenario was built from, in this order: the scenario file, its robot config, the
/// URDF and (when named) the SRDF of that config, then every distinct `mesh` file of the
/// environment and the targets in scenario order. @p scenario_text is the scenario's YAML (mesh
/// names are read from it, resolved against scenario.file's folder); the robot config is read
/// from disk for the URDF and SRDF names (left out when it cannot be read).
std::vector<InputFile> scenarioInputFiles(const Scenario& scenario, std::string_view scenario_text);

/// `inputs` of @p scenario, whose YAML is @p scenario_text: {"hash_algorithm", "scenario",
/// "robot_config", "urdf", ["srdf"], "meshes": [...]}, each file {"path", "bytes", "hash"}, the
/// scenario with its "text" when @p with_scenario_text. The scenario's bytes and hash are those
/// of @p scenario_text; the other files are read now (a file that cannot be read is left out).
nlohmann::json inputsToJson(const Scenario& scenario, const std::string& scenario_text,
                            bool with_scenario_text);

/// inputsToJson with the scenario text read from scenario.file now (the scenario entry is left
/// out when it cannot be read).
nlohmann::json inputsToJson(const Scenario& scenario, bool with_scenario_text);

/// The resolved settings of @p scenario (solution.json key `config`).
nlohmann::json configToJson(const Scenario& scenario);

/// The `metrics` object of a solution (counts, runtimes in s, selection statistics).
nlohmann::json metricsToJson(const pipeline::PreparedProblem& problem,
                             const placement::Solution& sol, double map_seconds,
                             double setup_seconds);

/// The part of a solution document that needs no files: format, versions, `interrupted`,
/// `metrics`, joint names, transport, partial solutions, target points, candidate poses
/// (docs/solution-format.md). solutionToJson() adds `scenario`, `config` and `inputs`.
nlohmann::json planToJson(const pipeline::PreparedProblem& problem, const placement::Solution& sol,
                          double map_seconds, double setup_seconds);

/// The solution document: metrics, partial solutions (base pose, guards, trajectory), target
/// points, candidate poses with their initial reachable-point counts, the resolved `config`, the
/// `placecover_version` and the `inputs` (with the scenario text).
nlohmann::json solutionToJson(const PreparedScenario& prepared, const placement::Solution& sol);

/// Writes @p doc to @p path atomically (temp file + rename).
void writeJson(const std::filesystem::path& path, const nlohmann::json& doc);

}  // namespace placecover::io
