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
  bool has_mission = false;  ///< the solution has a `mission` (docs/solution-format.md)
  std::vector<int> order;    ///< mission.order: partial solution indices in visiting order
  std::vector<pipeline::StoredLeg> legs;  ///< mission.legs, in driving order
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

/// The text of a mission in @p format: the partial solutions' trajectories (in mission order)
/// with the base legs between them, in driving order (docs/export.md); formatTrajectories when
/// @p stored has no mission. joint_trajectory: a `placecover-base-leg` document per leg (a
/// MultiDOFJointTrajectory of the base) before the partial solution it drives to; CSV: the
/// columns leg, base_x, base_y, base_yaw added, one row per leg sample (the arm holding the
/// positions it ended the previous partial solution with, or starts the next with).
/// @param trajectories one per partial solution of @p stored, in its order
/// @param legs the sampled legs (a leg without a path is not there)
std::string formatMission(const StoredSolution& stored,
                          const std::vector<pipeline::SampledTrajectory>& trajectories,
                          const std::vector<pipeline::SampledLeg>& legs, ExportFormat format);

}  // namespace placecover::io
