#pragma once
/// @file
/// The input-limits policy (docs/limits.md): caps on input file sizes and on every count a job
/// allocates memory or time for, the memory estimate check, and reading input files (regular
/// files only, size-capped). Every violation is a ParseError naming the file (and key).

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace placecover::limits {

/// One mebibyte (bytes).
inline constexpr std::uint64_t kMiB = std::uint64_t{1} << 20U;

/// Text inputs: scenario and robot YAML, URDF, SRDF, solution and summary JSON.
inline constexpr std::uint64_t kMaxTextFileBytes = 256 * kMiB;
/// Mesh files (STL, OBJ, DAE), checked before assimp opens them.
inline constexpr std::uint64_t kMaxMeshFileBytes = 1024 * kMiB;
/// Reachability map files (.pcrm).
inline constexpr std::uint64_t kMaxMapFileBytes = 4096 * kMiB;
/// YAML nodes visited when a file is checked (aliases count every time they are used).
inline constexpr std::uint64_t kMaxYamlNodes = std::uint64_t{1} << 24U;

/// algorithm.target_points.
inline constexpr int kMaxTargetPoints = 1'000'000;
/// Candidate base poses: placements.poses plus every grid region's positions x yaw_count.
inline constexpr std::uint64_t kMaxCandidatePoses = 200'000;
/// algorithm.n_guards: guard candidates drawn (and held) per sampled point.
inline constexpr int kMaxGuardsPerPoint = 1000;
/// algorithm.f_max: consecutive guard failures before a placement stops.
inline constexpr int kMaxGuardFailures = 100'000;
/// Reachability map samples (reachability.samples, `reachmap build --samples`).
inline constexpr std::uint64_t kMaxSamples = 1'000'000'000;
/// Voxels of a map's dense position grid (bytes of the grid; built or read).
inline constexpr std::uint64_t kMaxVoxels = std::uint64_t{1} << 30U;
/// Finest map resolution (m): keeps every pose within +-1048 m in the voxel key range.
inline constexpr double kMinResolution = 1e-3;
/// Finest edge re-validation step (rad or m, algorithm.edge_check_step).
inline constexpr double kMinCheckStep = 1e-4;
/// Largest magnitude of a URDF joint limit (rad or m).
inline constexpr double kMaxJointLimit = 1e4;
/// Largest joint velocity limit (rad/s or m/s): URDF `<limit velocity>`, robot config
/// `joint_limits` max_velocity. 10^4 rad/s is 95 000 rpm, far above any actuator.
inline constexpr double kMaxJointVelocity = 1e4;
/// Largest joint acceleration limit (rad/s^2 or m/s^2), robot config `joint_limits`.
inline constexpr double kMaxJointAcceleration = 1e6;
/// Largest joint jerk limit (rad/s^3 or m/s^3), robot config `joint_limits`.
inline constexpr double kMaxJointJerk = 1e8;
/// Smallest and largest sampling step of `placecover export --dt` and `pc.export` (s).
inline constexpr double kMinExportStep = 1e-4;
inline constexpr double kMaxExportStep = 10.0;
/// Most samples of one exported trajectory (duration / step + 2): about 1 GB of YAML.
inline constexpr double kMaxExportSamples = 1e7;
/// Largest clearance (task.clearance, task.tool_clearance, an environment item's clearance), m:
/// the robot geometry is padded by it.
inline constexpr double kMaxClearance = 10.0;
/// Largest task length (m): task.coverage_radius and task.standoff (a spray footprint of
/// metres, never beyond a robot's reach).
inline constexpr double kMaxTaskLength = 10.0;
/// Coarsest map resolution (m, reachability.resolution): a voxel larger than any robot's reach
/// holds no information.
inline constexpr double kMaxResolution = 10.0;
/// Coarsest edge re-validation step (rad or m, algorithm.edge_check_step).
inline constexpr double kMaxCheckStep = 1.0;
/// Longest BiRRT time per edge (s, algorithm.edge_time_limit): an hour.
inline constexpr double kMaxEdgeTimeLimit = 3600.0;
/// Longest CBC time of the set-cover step (s, algorithm.ilp_time_limit): a day.
inline constexpr double kMaxIlpTimeLimit = 86400.0;
/// Shortcut attempts per edge (algorithm.simplification_steps): each is a collision-checked
/// segment, so the cap bounds the time per edge.
inline constexpr int kMaxSimplificationSteps = 1'000'000;
/// BiRRT samples per edge (algorithm.edge_max_samples): the trees hold every sample (about 200
/// bytes each), so 10^7 samples are about 2 GB.
inline constexpr std::uint64_t kMaxEdgeSamples = 10'000'000;
/// The thread cap is the larger of this and 4 x the hardware threads.
inline constexpr int kMinThreadCap = 256;
/// Largest magnitude of a coordinate (m): positions (`xyz`) of environment items and targets,
/// placement poses, grid extents, and the offsets of robot.yaml and URDF origins.
inline constexpr double kMaxCoordinate = 1e4;
/// Largest length (m): box and rectangle edges, radii, cylinder lengths, grid spacings, the
/// reach of a scaled scenario mesh from its frame, the stability margin.
inline constexpr double kMaxLength = 1e4;
/// Largest magnitude of an angle (rad): `rpy`, placement yaws, `yaw_offset`, URDF `rpy`.
inline constexpr double kMaxAngle = 1e4;
/// Largest magnitude of a mesh scale factor (scenario `scale`, URDF `<mesh scale>`).
inline constexpr double kMaxMeshScale = 1e4;
/// Largest mass (kg): URDF link masses and the robot.yaml payload.
inline constexpr double kMaxMass = 1e6;
/// Largest `evaluate --runs`: every run's metrics and partial-solution curve are kept.
inline constexpr std::uint64_t kMaxRuns = 100'000;
/// Largest CBC time limit of `bound --time-limit` (s; 11.6 days).
inline constexpr double kMaxTimeLimit = 1e6;

/// Largest --threads value: max(kMinThreadCap, 4 x std::thread::hardware_concurrency()).
int maxThreads();

/// Memory a job may use (bytes): the physical memory (sysconf), lowered by the environment
/// variable PLACECOVER_MAX_MEMORY (bytes) when set. 0 when unknown (no check).
std::uint64_t memoryLimitBytes();

/// @throws ParseError(@p file, "@p what needs an estimated N of memory, more than the M ...")
/// when @p estimate_bytes exceeds memoryLimitBytes().
void checkMemory(double estimate_bytes, const std::string& file, const std::string& what);

/// "12.3 MiB" style size.
std::string formatBytes(double bytes);

/// The byte offset of the first byte of @p text that is not part of valid UTF-8 (overlong
/// forms, surrogates and code points above U+10FFFF are invalid), or npos when it is all valid.
std::size_t firstInvalidUtf8(std::string_view text);

/// @throws ParseError(@p file, "not UTF-8 text: ...") when @p text is not valid UTF-8, naming the
/// byte and its offset, and the encoding when a byte order mark says it (UTF-16, UTF-32).
void checkUtf8(std::string_view text, const std::string& file);

/// @p text with every byte that is not printable ASCII or part of valid UTF-8 (and every
/// control character) written as \xNN, so an error line never carries raw binary.
std::string printable(std::string_view text);

/// Checks that @p path is a regular file (symbolic links followed) of at most @p max_bytes and
/// returns its size. @p what names the file in "cannot open WHAT" (e.g. "file", "URDF file").
/// @throws ParseError(path, ...) when it is missing, unreadable, a directory, a device, a FIFO or
/// a socket, or too large.
std::uint64_t checkInputFile(const std::filesystem::path& path, std::uint64_t max_bytes,
                             std::string_view what = "file");

/// Reads the whole of @p path after the checks of checkInputFile (never blocks on a FIFO,
/// never reads past @p max_bytes). @throws ParseError(path, ...).
std::string readInputFile(const std::filesystem::path& path, std::uint64_t max_bytes,
                          std::string_view what = "file");

}  // namespace placecover::limits
