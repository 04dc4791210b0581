#pragma once
// The message of the ParseError a reader call throws, for tests of bad input.

#include <string>

#include "placecover/core/error.hpp"

namespace placecover::testing {

/// The what() of the ParseError @p f throws, or "(no error)".
template <typename F>
std::string parseErrorOf(F&& f) {
  try {
    f();
  } catch (const ParseError& e) {
    return e.what();
  }
  return "(no error)";
}

/// The bundled humanoid's robot.yaml (absolute path) for scenario texts.
inline std::string humanoidRobotYaml() {
  return std::string(PLACECOVER_SOURCE_DIR) + "/robots/humanoid/robot.yaml";
}

}  // namespace placecover::testing
