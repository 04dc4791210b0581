// Independent check of exported trajectories (issue 23 targets): reads a solution.json and the CSV
// that `placecover export --format csv --dt 0.001` wrote of it, and checks every partial solution
// from the exported positions alone, with its own differentiation and its own path geometry (no
// code of the time parameteriser or the export):
// - velocity: forward differences of the positions, max_j |dq_j / dt| / v_j <= 1 + 1e-6;
// - acceleration: second differences (non-uniform steps), max_j |q''_j| / a_j <= 1.01;
// - deviation: every sample within the blend deviation of the validated path (the polyline of
//   the stored waypoints, continuous joints unwrapped here; the bound of a segment is the larger
//   stored blend deviation of its two waypoints, + 1e-9);
// - validity: every sample valid under the state validator at the partial's base pose (the robot
//   and world of the scenario, the task settings the solution was planned with);
// - the first and last samples at the first and last waypoints, at rest, times strictly
//   increasing, one row per joint value;
// - the stored limits equal the robot's (motion::limitsOf: URDF and robot config, scaled).
// The limits v_j, a_j are the robot's. Also counts the samples at which a continuous joint crosses
// an odd multiple of pi (a wrap across +-pi).
// Usage: trajectory_check SCENARIO.yaml DIR/solution.json EXPORT.csv [--header]
// Prints one Markdown row (with --header, the table header first); exit 0 when every check
// holds, 1 on a violation (each named on stderr, at most 5 per kind), 2 on bad input.
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "placecover/io/config_json.hpp"
#include "placecover/io/scenario.hpp"
#include "placecover/io/scenario_run.hpp"
#include "placecover/motion/time_parameterization.hpp"
#include "placecover/pipeline/problem.hpp"

namespace {

constexpr double kVelocityTol = 1e-6;
constexpr double kAccelerationTol = 0.01;
constexpr double kDeviationTol = 1e-9;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

[[noreturn]] void badInput(const std::string& what) {
  std::fprintf(stderr, "trajectory_check: %s\n", what.c_str());
  std::exit(2);
}

Eigen::VectorXd vec(const nlohmann::json& a) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(a.size()));
  for (std::size_t i = 0; i < a.size(); ++i) v[static_cast<Eigen::Index>(i)] = a[i].get<double>();
  return v;
}

// One partial solution's exported samples (positions only are used for the checks).
struct Samples {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> q, qd;
};

// Reads the CSV: header partial,t,<n positions>,<n velocities>,<n accelerations>, and with a
// mission four more columns leg,base_x,base_y,base_yaw (docs/export.md); a base leg's rows (an
// empty `partial`) are skipped: this checks the arm's trajectories.
std::map<int, Samples> readCsv(const std::string& file, std::size_t n) {
  std::ifstream in(file);
  if (!in) badInput("cannot read " + file);
  std::string line;
  std::getline(in, line);
  if (line.rfind("partial,t,", 0) != 0) badInput(file + ": no CSV header partial,t,...");
  const bool mission = line.find(",leg,base_x,base_y,base_yaw") != std::string::npos;
  const std::size_t columns = 2 + 3 * n + (mission ? 4 : 0);
  std::map<int, Samples> out;
  std::vector<std::string> fields;
  std::vector<double> row;
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    fields.clear();
    std::size_t start = 0;
    for (;;) {
      const std::size_t comma = line.find(',', start);
      fields.push_back(line.substr(start, comma == std::string::npos ? comma : comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    const std::string where = file + ":" + std::to_string(line_no);
    if (fields.size() != columns) {
      badInput(where + ": expected " + std::to_string(columns) + " values, got " +
               std::to_string(fields.size()));
    }
    if (mission && fields[0].empty()) continue;  // a base leg's sample
    row.clear();
    for (std::size_t k = 0; k < 2 + 3 * n; ++k) {
      char* end = nullptr;
      row.push_back(std::strtod(fields[k].c_str(), &end));
      if (fields[k].empty() || *end != '\0') badInput(where + ": not a number");
    }
    Samples& s = out[static_cast<int>(row[0])];
    s.t.push_back(row[1]);
    const auto ni = static_cast<Eigen::Index>(n);
    s.q.push_back(Eigen::Map<const Eigen::VectorXd>(row.data() + 2, ni));
    s.qd.push_back(Eigen::Map<const Eigen::VectorXd>(row.data() + 2 + n, ni));
  }
  return out;
}

// The point of segment [a, b] nearest q.
Eigen::VectorXd nearestOnSegment(const Eigen::VectorXd& q, const Eigen::VectorXd& a,
                                 const Eigen::VectorXd& b) {
  const Eigen::VectorXd d = b - a;
  const double len2 = d.squaredNorm();
  const double f = len2 > 0.0 ? std::clamp((q - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return a + f * d;
}

struct Totals {
  std::size_t samples = 0, invalid = 0, crossings = 0, failures = 0;
  std::size_t invalid_on_path = 0;  // of the invalid samples: the nearest path point is invalid too
  double velocity_ratio = 0.0, acceleration_ratio = 0.0, exported_velocity_ratio = 0.0;
  double deviation_excess = -1.0;  // max over samples of (distance - bound); <= tol passes
  double max_distance = 0.0;       // max distance from the polyline
  double duration = 0.0;
};

int reported = 0;
void violation(Totals& tot, const std::string& what) {
  ++tot.failures;
  if (reported++ < 20) std::fprintf(stderr, "trajectory_check: %s\n", what.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  namespace pc = placecover;
  if (argc < 4 || argc > 5 || (argc == 5 && std::strcmp(argv[4], "--header") != 0)) {
    std::fprintf(stderr,
                 "usage: trajectory_check SCENARIO.yaml DIR/solution.json EXPORT.csv [--header]\n");
    return 2;
  }
  if (argc == 5) {
    std::printf(
        "| solution | mode | partials | samples | duration | max v ratio (differences) | max v "
        "ratio (exported) | max a ratio | max dist. from path | dist. - blend bound | invalid "
        "samples (path invalid there too) | pi crossings | failures |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  }
  std::ifstream sin(argv[2]);
  if (!sin) badInput(std::string("cannot read ") + argv[2]);
  const nlohmann::json doc = nlohmann::json::parse(sin);
  const auto names = doc.at("joint_names").get<std::vector<std::string>>();
  const std::size_t n = names.size();

  // The world the plan was validated in: the scenario with the solution's settings.
  pc::io::Scenario scenario = pc::io::loadScenario(argv[1]);
  pc::pipeline::PlannerConfig config = scenario.config;
  pc::io::plannerConfigFromJson(doc.at("config"), config, argv[2]);
  const pc::pipeline::Problem problem = pc::io::problemOf(scenario);
  const pc::pipeline::PreparedWorld world =
      pc::pipeline::prepareWorld(problem.robot, problem.environment, config.task);
  const pc::motion::TimingLimits robot_limits = pc::motion::limitsOf(*problem.robot);
  if (problem.robot->planningJointNames() != names) badInput("joint names differ from the robot's");
  const Eigen::VectorXd& vmax = robot_limits.max_velocity;
  const Eigen::VectorXd& amax = robot_limits.max_acceleration;

  const std::map<int, Samples> csv = readCsv(argv[3], n);
  Totals tot;
  const auto& parts = doc.at("partial_solutions");
  if (csv.size() != parts.size()) {
    violation(tot, "the export has " + std::to_string(csv.size()) + " partials, the solution " +
                       std::to_string(parts.size()));
  }
  tbb::enumerable_thread_specific<pc::constraints::ValidatorData> vdata(
      [&] { return pc::constraints::ValidatorData(*world.validator); });
  for (const auto& part : parts) {
    const int index = part.at("index").get<int>();
    const std::string where = "partial " + std::to_string(index);
    const auto it = csv.find(index);
    if (it == csv.end()) {
      violation(tot, where + ": not in the export");
      continue;
    }
    const Samples& s = it->second;
    const auto& tr = part.at("trajectory");
    const auto& timing = tr.at("timing");
    if (vec(timing.at("max_velocity")) != vmax || vec(timing.at("max_acceleration")) != amax) {
      violation(tot, where + ": stored limits differ from the robot's");
    }
    const auto continuous = timing.at("continuous").get<std::vector<bool>>();
    const auto dev = timing.at("blend_deviation").get<std::vector<double>>();
    // The validated path: the stored waypoints, each continuous joint moved by whole turns to
    // within pi of the previous waypoint.
    std::vector<Eigen::VectorXd> w;
    for (const auto& x : tr.at("waypoints")) w.push_back(vec(x));
    for (std::size_t k = 1; k < w.size(); ++k) {
      for (std::size_t j = 0; j < continuous.size(); ++j) {
        if (!continuous[j]) continue;
        const auto jj = static_cast<Eigen::Index>(j);
        w[k][jj] += kTwoPi * std::round((w[k - 1][jj] - w[k][jj]) / kTwoPi);
      }
    }
    const auto& bp = part.at("base_pose");
    const auto qw = bp.at("quaternion_wxyz").get<std::vector<double>>();
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
    X_WB.linear() = Eigen::Quaterniond(qw[0], qw[1], qw[2], qw[3]).normalized().toRotationMatrix();
    X_WB.translation() = Eigen::Vector3d(bp.at("x").get<double>(), bp.at("y").get<double>(),
                                         bp.at("z").get<double>());

    const std::size_t m = s.t.size();
    tot.samples += m;
    tot.duration += s.t.back();
    if (m < 2) violation(tot, where + ": fewer than 2 samples");
    if (s.t.front() != 0.0) violation(tot, where + ": does not start at t = 0");
    if ((s.q.front() - w.front()).norm() > 1e-9 || (s.q.back() - w.back()).norm() > 1e-9) {
      violation(tot, where + ": does not start and end at the first and last waypoints");
    }
    if (s.qd.front().norm() != 0.0 || s.qd.back().norm() != 0.0) {
      violation(tot, where + ": not at rest at both ends");
    }
    for (std::size_t k = 0; k + 1 < m; ++k) {
      if (!(s.t[k + 1] > s.t[k])) {
        violation(tot, where + ": times not strictly increasing at sample " + std::to_string(k));
        break;
      }
    }
    // Own differentiation of the exported positions.
    for (std::size_t k = 0; k + 1 < m; ++k) {
      const double h1 = s.t[k + 1] - s.t[k];
      if (!(h1 > 0.0)) continue;
      const Eigen::VectorXd v1 = (s.q[k + 1] - s.q[k]) / h1;
      const double vr = v1.cwiseAbs().cwiseQuotient(vmax).maxCoeff();
      tot.velocity_ratio = std::max(tot.velocity_ratio, vr);
      if (vr > 1.0 + kVelocityTol) {
        violation(tot, where + ": velocity " + std::to_string(vr) +
                           " x the limit at t = " + std::to_string(s.t[k]));
      }
      tot.exported_velocity_ratio =
          std::max(tot.exported_velocity_ratio, s.qd[k].cwiseAbs().cwiseQuotient(vmax).maxCoeff());
      if (k == 0) continue;
      const double h0 = s.t[k] - s.t[k - 1];
      const Eigen::VectorXd v0 = (s.q[k] - s.q[k - 1]) / h0;
      const Eigen::VectorXd a = 2.0 * (v1 - v0) / (h0 + h1);
      const double ar = a.cwiseAbs().cwiseQuotient(amax).maxCoeff();
      tot.acceleration_ratio = std::max(tot.acceleration_ratio, ar);
      if (ar > 1.0 + kAccelerationTol) {
        violation(tot, where + ": acceleration " + std::to_string(ar) +
                           " x the limit at t = " + std::to_string(s.t[k]));
      }
    }
    // Deviation from the validated path, and validity, per sample (in parallel).
    std::vector<double> excess(m, 0.0), distance(m, 0.0);
    std::vector<pc::constraints::Validity> valid(m, pc::constraints::Validity::kValid);
    std::vector<char> path_invalid(m, 0);
    tbb::parallel_for(std::size_t{0}, m, [&](std::size_t k) {
      double best_excess = std::numeric_limits<double>::infinity();
      double best = std::numeric_limits<double>::infinity();
      Eigen::VectorXd nearest = w[0];
      for (std::size_t i = 0; i + 1 < w.size(); ++i) {
        const Eigen::VectorXd p = nearestOnSegment(s.q[k], w[i], w[i + 1]);
        const double d = (s.q[k] - p).norm();
        if (d < best) nearest = p;
        best = std::min(best, d);
        best_excess = std::min(best_excess, d - std::max(dev[i], dev[i + 1]));
      }
      if (w.size() == 1) best = best_excess = (s.q[k] - w[0]).norm();
      excess[k] = best_excess;
      distance[k] = best;
      valid[k] = world.validator->check(vdata.local(), s.q[k], X_WB);
      // An invalid sample: is the validated path (its nearest point) invalid there as well?
      if (valid[k] != pc::constraints::Validity::kValid) {
        path_invalid[k] = !world.validator->isValid(vdata.local(), nearest, X_WB);
      }
    });
    for (std::size_t k = 0; k < m; ++k) {
      tot.deviation_excess = std::max(tot.deviation_excess, excess[k]);
      tot.max_distance = std::max(tot.max_distance, distance[k]);
      if (excess[k] > kDeviationTol) {
        violation(tot,
                  where + ": " + std::to_string(excess[k]) +
                      " beyond the blend deviation of the path at t = " + std::to_string(s.t[k]));
      }
      if (valid[k] != pc::constraints::Validity::kValid) {
        ++tot.invalid;
        tot.invalid_on_path += path_invalid[k] != 0 ? 1 : 0;
        violation(tot, where + ": invalid state (" + pc::constraints::toString(valid[k]) + ", " +
                           std::to_string(distance[k]) + " from the path, which is " +
                           (path_invalid[k] ? "invalid" : "valid") +
                           " there) at t = " + std::to_string(s.t[k]));
      }
      if (k == 0) continue;
      for (std::size_t j = 0; j < continuous.size(); ++j) {
        const auto jj = static_cast<Eigen::Index>(j);
        if (continuous[j] && std::floor((s.q[k - 1][jj] + std::numbers::pi) / kTwoPi) !=
                                 std::floor((s.q[k][jj] + std::numbers::pi) / kTwoPi)) {
          ++tot.crossings;
        }
      }
    }
  }
  std::string mode = doc.at("config").at("algorithm").at("mode").get<std::string>();
  std::printf(
      "| %s | %s | %zu | %zu | %.2f s | %.9f | %.9f | %.4f | %.4f | %.1e | %zu (%zu) | %zu | %zu "
      "|\n",
      argv[2], mode.c_str(), parts.size(), tot.samples, tot.duration, tot.velocity_ratio,
      tot.exported_velocity_ratio, tot.acceleration_ratio, tot.max_distance, tot.deviation_excess,
      tot.invalid, tot.invalid_on_path, tot.crossings, tot.failures);
  return tot.failures == 0 ? 0 : 1;
}
