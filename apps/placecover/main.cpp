#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "commands.hpp"
#include "messages.hpp"
#include "placecover/core/error.hpp"

namespace {

// The first word of @p argv that names no subcommand where one is expected ("frobnicate" in
// `placecover frobnicate`), with the names expected in @p expected; empty when there is none.
std::string unknownSubcommand(CLI::App& app, int argc, char** argv, std::string& expected) {
  CLI::App* current = &app;
  for (int i = 1; i < argc; ++i) {
    std::string word = argv[i];
    if (word.empty() || word[0] == '-') return {};
    const std::vector<CLI::App*> subs =
        current->get_subcommands([](CLI::App* s) { return !s->get_name().empty(); });
    if (subs.empty()) return {};
    CLI::App* next = nullptr;
    expected.clear();
    for (CLI::App* s : subs) {
      if (s->check_name(word)) next = s;
      expected += (expected.empty() ? "" : ", ") + s->get_name();
    }
    if (next == nullptr) return word;
    current = next;
  }
  return {};
}

int run(int argc, char** argv) {
  using namespace placecover::app;
  CLI::App app{"placecover: combined base placement and coverage planning for mobile manipulators"};
  app.require_subcommand(1);
  int exit_code = kExitOk;
  addRobotCommands(app, exit_code);
  addReachmapCommands(app, exit_code);
  addPlanCommand(app, exit_code);
  addReportCommand(app, exit_code);
  addExportCommand(app, exit_code);
  addEvaluateCommand(app, exit_code);
  addBoundCommand(app, exit_code);
  std::string expected;
  const std::string unknown = unknownSubcommand(app, argc, argv, expected);
  if (!unknown.empty()) {
    errorLine("error", "unknown subcommand '" + unknown + "' (expected " + expected +
                           "; run with --help for usage)");
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    errorLine("error", std::string(e.what()) + " (run with --help for usage)");
    return kExitBadInput;
  } catch (const placecover::Error& e) {
    errorLine("error", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    errorLine("internal error", e.what());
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
