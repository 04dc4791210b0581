#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <iostream>

#include "commands.hpp"
#include "placecover/core/error.hpp"

namespace {

int run(int argc, char** argv) {
  using namespace placecover::app;
  CLI::App app{"placecover: combined base placement and coverage planning for mobile manipulators"};
  app.require_subcommand(1);
  int exit_code = kExitOk;
  addRobotCommands(app, exit_code);
  addReachmapCommands(app, exit_code);
  addPlanCommand(app, exit_code);
  addReportCommand(app, exit_code);
  addEvaluateCommand(app, exit_code);
  addBoundCommand(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "placecover: " << e.what() << " (run with --help for usage)\n";
    return kExitBadInput;
  } catch (const placecover::Error& e) {
    std::cerr << "placecover: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "placecover: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  // Anything that escapes run() (setting up the CLI, printing help, reporting an error, or an
  // exception not derived from std::exception) is an internal error.
  try {
    return run(argc, argv);
  } catch (...) {
    std::fputs("placecover: internal error\n", stderr);
    return placecover::app::kExitInternal;
  }
}
