// `placecover export DIR/solution.json --format joint_trajectory|csv [--dt S] [--out FILE]
// [--encoding yaml|json]` (docs/export.md).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "placecover/core/atomic_file.hpp"
#include "placecover/core/error.hpp"
#include "placecover/core/limits.hpp"
#include "placecover/io/trajectory_export.hpp"

namespace placecover::app {

namespace {
struct ExportOptions {
  std::string input;
  std::string format;
  std::string encoding;
  double dt = 0.01;
  std::string out;
};

}  // namespace

void addExportCommand(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<ExportOptions>();
  auto* cmd = app.add_subcommand(
      "export",
      "write the timed trajectories of a solution for a controller (JointTrajectory "
      "YAML/JSON or CSV)");
  cmd->add_option("SOLUTION", opts->input, "solution.json of `plan`")->required();
  cmd->add_option("--format", opts->format, "joint_trajectory | csv")
      ->required()
      ->check(CLI::IsMember({"joint_trajectory", "csv"}));
  cmd->add_option("--encoding", opts->encoding,
                  "yaml | json for joint_trajectory (default: by the --out extension, else yaml)")
      ->check(CLI::IsMember({"yaml", "json"}));
  cmd->add_option("--dt", opts->dt, "sampling step (s, default 0.01); the exact end is added")
      ->check(
          numberIn(limits::kMinExportStep, limits::kMaxExportStep, false, "a sampling step", "s"));
  cmd->add_option("--out", opts->out, "output file (default: stdout)");
  cmd->callback([opts, &exit_code] {
    const io::ExportFormat format = io::exportFormat(opts->format, opts->encoding, opts->out);
    if (!opts->out.empty()) checkReplaceable(opts->out);  // before the work, not after it
    const io::StoredSolution stored = io::readStoredSolution(opts->input);
    std::vector<pipeline::SampledTrajectory> sampled;
    std::vector<pipeline::SampledLeg> legs;
    std::vector<std::string> left_out;
    try {
      sampled = pipeline::sampleStoredTrajectories(stored.partials, opts->dt);
      legs = pipeline::sampleStoredLegs(stored.legs, opts->dt, &left_out);
    } catch (const InvalidArgument& e) {
      throw ParseError(opts->input, e.what());
    }
    for (const std::string& line : left_out) {
      std::fprintf(stderr, "placecover: warning: %s: %s\n", opts->input.c_str(), line.c_str());
    }
    const std::string text = io::formatMission(stored, sampled, legs, format);
    if (opts->out.empty()) {
      std::fwrite(text.data(), 1, text.size(), stdout);
    } else {
      writeFileAtomic(opts->out, text);
      std::fprintf(stderr, "wrote %s (%zu partial solutions, %zu base legs)\n", opts->out.c_str(),
                   sampled.size(), legs.size());
    }
    exit_code = kExitOk;
  });
}

}  // namespace placecover::app
