#pragma once
/// @file
/// `placecover export` (docs/export.md): the stored trajectories of a solution.json, and the
/// formats they are written in: a trajectory_msgs/JointTrajectory-style document per partial
/// solution (YAML or JSON) with the base pose as a MultiDOFJointTrajectory-style transform, or
/// CSV. Parsing and formatting only: pipeline::sampleStoredTrajectory rebuilds the samples.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "placecover/pipeline/export.hpp"

namespace placecover::io {

/// The joint names and the partial solutions' stored trajectories of a solution.json.
struct StoredSolution {
  std::vector<std::string> joint_names;
  std::vector<pipeline::StoredTrajectory> partials;
};

/// Reads @p file (solution.json of `plan`).
/// @throws ParseError naming the file and the key: missing or malformed file, a partial solution
/// without `trajectory.timing` (planned before issue 23), sizes that do not match
StoredSolution readStoredSolution(const std::filesystem::path& file);
/// readStoredSolution of a parsed solution document; errors name @p source.
StoredSolution storedSolutionOf(const nlohmann::json& doc, const std::string& source);

/// Output formats of `placecover export`.
enum class ExportFormat { kJointTrajectoryYaml, kJointTrajectoryJson, kCsv };

/// The format of @p format (joint_trajectory | csv) with @p encoding (yaml | json, "" for
/// joint_trajectory: by the extension of @p out, .yaml / .yml / .json, and YAML when @p out is
/// empty). @throws InvalidArgument naming what does not fit
ExportFormat exportFormat(const std::string& format, const std::string& encoding,
                          const std::filesystem::path& out);

/// The text of @p trajectories in @p format. joint_trajectory: one document per partial solution
/// (YAML: a stream of documents; JSON: an array of them); CSV: a header row, then one row per
/// sample (partial, t, positions, velocities, accelerations).
std::string formatTrajectories(const std::vector<std::string>& joint_names,
                               const std::vector<pipeline::SampledTrajectory>& trajectories,
                               ExportFormat format);

}  // namespace placecover::io
