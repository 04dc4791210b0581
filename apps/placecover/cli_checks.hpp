#pragma once
/// @file
/// Checks of the numeric command-line arguments the subcommands share (docs/limits.md). They run
/// on the argument text before CLI11 converts it, so "-1" or 2^64 never wraps into a valid value.

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

#include "placecover/core/limits.hpp"

namespace placecover::app {

/// Decimal digits only (no sign, no 0x or leading-0 octal) into @p v; false on anything else or
/// on overflow of 64 bits.
inline bool parseDecimal(const std::string& text, std::uint64_t& v) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return false;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  return r.ec == std::errc() && r.ptr == text.data() + text.size();
}

/// A decimal integer in [@p lo, @p hi()] (@p hi is called when the option is checked); the
/// message is "expected NOUN in LO..HI NOTE (docs/limits.md), got 'TEXT'".
template <typename Hi>
CLI::Validator decimalIn(std::uint64_t lo, Hi hi, const std::string& noun,
                         const std::string& note = "") {
  return CLI::Validator(
      [lo, hi, noun, note](std::string& text) -> std::string {
        std::uint64_t v = 0;
        const auto top = static_cast<std::uint64_t>(hi());
        if (parseDecimal(text, v) && v >= lo && v <= top) return {};
        return "expected " + noun + " in " + std::to_string(lo) + ".." + std::to_string(top) +
               note + " (docs/limits.md), got '" + limits::printable(text) + "'";
      },
      noun);
}

/// --seed: a decimal integer in 0..2^64-1.
inline const CLI::Validator kSeedCheck = decimalIn(
    0, [] { return UINT64_MAX; }, "a seed");

/// --threads: 0 (all cores) or up to limits::maxThreads().
inline const CLI::Validator kThreadsCheck = decimalIn(
    0, [] { return limits::maxThreads(); }, "a thread count", " (0: all cores)");

/// --samples (reachmap build): 1..limits::kMaxSamples.
inline const CLI::Validator kSamplesCheck = decimalIn(
    1, [] { return limits::kMaxSamples; }, "a sample count");

/// --runs (evaluate): 1..limits::kMaxRuns.
inline const CLI::Validator kRunsCheck = decimalIn(
    1, [] { return limits::kMaxRuns; }, "a run count");

/// A finite decimal number in [@p lo, @p hi] ((@p lo, @p hi] when @p lo_open); the message is
/// "expected NOUN in [LO, HI] (UNIT; docs/limits.md), got 'TEXT'".
inline CLI::Validator numberIn(double lo, double hi, bool lo_open, const std::string& noun,
                               const std::string& unit) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double v = 0.0;
        const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
        if (r.ec == std::errc() && r.ptr == text.data() + text.size() && std::isfinite(v) &&
            (lo_open ? v > lo : v >= lo) && v <= hi) {
          return {};
        }
        std::ostringstream msg;
        msg << "expected " << noun << " in " << (lo_open ? "(" : "[") << lo << ", " << hi << "] ("
            << (unit.empty() ? "" : unit + "; ") << "docs/limits.md), got '"
            << limits::printable(text) << "'";
        return msg.str();
      },
      noun);
}

/// --coverage (evaluate, bound): a fraction in (0, 1] (NaN is refused: CLI::Range let it pass).
inline const CLI::Validator kCoverageCheck = numberIn(0.0, 1.0, true, "a fraction", "");

/// --time-limit (bound): (0, limits::kMaxTimeLimit] s.
inline const CLI::Validator kTimeLimitCheck =
    numberIn(0.0, limits::kMaxTimeLimit, true, "a time limit", "s");

/// A coordinate (reachmap slice --at): within +-limits::kMaxCoordinate m.
inline const CLI::Validator kCoordinateCheck =
    numberIn(-limits::kMaxCoordinate, limits::kMaxCoordinate, false, "a coordinate", "m");

/// --resolution (reachmap build): a finite number >= limits::kMinResolution (m), so that the
/// tool positions of any robot within +-1 km fall into the voxel key range (no empty map).
inline const CLI::Validator kResolutionCheck(
    [](std::string& text) -> std::string {
      double v = 0.0;
      const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
      if (r.ec == std::errc() && r.ptr == text.data() + text.size() && std::isfinite(v) &&
          v >= limits::kMinResolution) {
        return {};
      }
      std::ostringstream msg;
      msg << "expected a resolution >= " << limits::kMinResolution << " m (docs/limits.md), got '"
          << limits::printable(text) << "'";
      return msg.str();
    },
    "resolution");

}  // namespace placecover::app
