#pragma once
/// @file
/// The --threads option of the planning commands.

#include <tbb/global_control.h>

#include <memory>

namespace placecover::app {

/// Limits TBB to @p threads workers while the result lives (0: no limit, all cores).
inline std::unique_ptr<tbb::global_control> limitThreads(int threads) {
  if (threads <= 0) return nullptr;
  return std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                               static_cast<std::size_t>(threads));
}

}  // namespace placecover::app
