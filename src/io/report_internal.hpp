#pragma once
// Pieces of the report data shared by report.cpp, report_robot.cpp and trajectory_export.cpp
// (not installed).

#include <Eigen/Geometry>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "placecover/geometry/mesh.hpp"
#include "placecover/io/scenario.hpp"
#include "placecover/pipeline/export.hpp"

namespace placecover::io::report_detail {

/// Typed access to a JSON document that throws ParseError(file, "key 'a.b': problem").
class JsonReader {
 public:
  JsonReader(const nlohmann::json& j, std::string file, std::string path = "")
      : j_(j), file_(std::move(file)), path_(std::move(path)) {}
  JsonReader operator[](const std::string& key) const;
  JsonReader at(std::size_t i) const;
  bool has(const std::string& key) const { return j_.is_object() && j_.contains(key); }
  std::size_t size() const;  ///< array length (throws when not an array)
  double number() const;     ///< finite number
  std::int64_t integer() const;
  std::string string() const;
  std::vector<double> numbers() const;  ///< array of finite numbers
  const nlohmann::json& raw() const { return j_; }
  [[noreturn]] void fail(const std::string& what) const;

 private:
  const nlohmann::json& j_;
  std::string file_, path_;
};

/// The JSON document of @p path (a regular file of at most limits::kMaxTextFileBytes).
/// @throws ParseError naming the file: missing, not a regular file, too large, "malformed JSON"
nlohmann::json readJsonFile(const std::filesystem::path& path);

/// The stored trajectory of solution.json's partial solution @p partial (docs/solution-format.md:
/// index, pose_index, base_pose, trajectory.waypoints and trajectory.timing) with @p joints
/// planning joints: the one reader of `trajectory.timing` (export, and the report's speed chart).
/// @throws ParseError naming the key: missing timing (planned before issue 23), sizes that do not
/// fit, limits <= 0
pipeline::StoredTrajectory storedTrajectoryOf(const JsonReader& partial, std::size_t joints);

/// Rounds @p v to a multiple of @p step (shorter JSON; positions to 10 um, times to 0.1 ms).
double rounded(double v, double step = 1e-5);

/// {"name", "vertices": base64 float32 xyz, "indices": base64 uint32, counts}.
nlohmann::json meshData(const std::string& name, const geometry::TriangleMesh& mesh);

/// The robot block: name, URDF text with every visual mesh renamed to "mesh-N.ext" and the file
/// inlined (base64) under robot.meshes, full joint names (dof order), root, base and tool links.
/// @throws ParseError naming the robot config or URDF when a file cannot be read
nlohmann::json robotData(const Scenario& scenario);

/// Motion of one placement: full joint waypoints, their times (s: @p waypoint_times, the timed
/// trajectory's time at each waypoint, when it has one per waypoint; else each segment takes the
/// time of its slowest joint at the URDF velocity limit), and the dense tool-focus polyline with
/// the times of its vertices. @p waypoints are planning configurations.
nlohmann::json motionData(const robot::RobotModel& model, const Eigen::Isometry3d& X_WB,
                          const std::vector<Eigen::VectorXd>& waypoints, double standoff,
                          const std::vector<double>& waypoint_times = {});

}  // namespace placecover::io::report_detail
