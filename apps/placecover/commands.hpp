#pragma once
/// @file
/// Subcommands of the placecover CLI; each registers itself on the CLI11 app and runs when chosen.

namespace CLI {
class App;
}

namespace placecover::app {

/// Exit codes of the command-line contract.
inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInternal = 3;

/// Adds `robot check ROBOT.yaml`.
void addRobotCommands(CLI::App& app, int& exit_code);
void addReachmapCommands(CLI::App& app, int& exit_code);

/// Adds `evaluate SCENARIO.yaml --runs N`.
void addEvaluateCommand(CLI::App& app, int& exit_code);

/// Adds `bound SCENARIO.yaml [--coverage F] [--out DIR]`.
void addBoundCommand(CLI::App& app, int& exit_code);

/// Adds `plan SCENARIO.yaml`.
void addPlanCommand(CLI::App& app, int& exit_code);

/// Adds `report DIR/solution.json|DIR/summary.json [--out FILE]`.
void addReportCommand(CLI::App& app, int& exit_code);

/// Adds `export DIR/solution.json --format joint_trajectory|csv [--dt S] [--out FILE]`.
void addExportCommand(CLI::App& app, int& exit_code);

}  // namespace placecover::app
