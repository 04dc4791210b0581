#pragma once
/// @file
/// Interruption of the planning commands: while a StopOnSignal lives, the first SIGINT or SIGTERM
/// only sets a stop flag (the planners poll it, finish the partial solution they are planning and
/// return what is done); the handler then restores the default actions, so a second signal
/// (either one) ends the process at once. A signal ignored when the process started (SIGINT of
/// a background job of a shell without job control) stays ignored.

#include <functional>
#include <string>

namespace placecover::app {

/// Catches SIGINT and SIGTERM (sigaction) from construction to destruction; the previous actions
/// are restored on destruction. One instance at a time.
class StopOnSignal {
 public:
  StopOnSignal();
  ~StopOnSignal();
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

  /// The signal caught (SIGINT or SIGTERM), or 0.
  static int caught();
  /// True once a signal was caught.
  static bool requested() { return caught() != 0; }
  /// A thread-safe, async-signal-safe check for CombinedProgress::should_stop.
  static std::function<bool()> check();
  /// The exit code of the command-line contract for the caught signal: 128 + signal number
  /// (130 for SIGINT, 143 for SIGTERM); 0 when none was caught.
  static int exitCode();
  /// "SIGINT" | "SIGTERM" | "a signal" (none caught).
  static const char* name();
  /// Seconds since the signal was caught (0 when none was).
  static double secondsSince();
  /// "interrupted by SIGINT (stopped after 0.12 s)": the name and secondsSince().
  static std::string note();
};

}  // namespace placecover::app
