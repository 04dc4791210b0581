#pragma once
/// @file
/// Wall-clock stopwatch and per-phase timing accumulators.

#include <chrono>

namespace placecover {

/// Monotonic stopwatch, started on construction.
class Stopwatch {
 public:
  Stopwatch() : start_(Clock::now()) {}
  /// Restarts the stopwatch.
  void reset() { start_ = Clock::now(); }
  /// Seconds since construction or the last reset().
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_;
};

/// Adds the lifetime of this object (in seconds) to a counter.
class ScopedTimer {
 public:
  explicit ScopedTimer(double& accumulator) : acc_(accumulator) {}
  ~ScopedTimer() { acc_ += sw_.seconds(); }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  double& acc_;
  Stopwatch sw_;
};

}  // namespace placecover
