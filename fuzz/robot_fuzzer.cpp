// libFuzzer harness: the robot config loader (io::loadRobotConfig: robot.yaml, the URDF and SRDF
// it names, the validated RobotModel), then kinematics at the transport configuration.
//
// Input: the robot.yaml text, optionally followed by a line "#@urdf" and the URDF text, then a
// line "#@srdf" and the SRDF text. They are written to a scratch folder as robot.yaml,
// robot.urdf and robot.srdf (a missing part: an empty file) beside mesh.stl (a box); the seeds
// (scripts/fuzz.sh) name exactly these files. Expected: a model or a placecover::Error.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_support.hpp"
#include "placecover/io/robot_config.hpp"
#include "robot_support.hpp"

namespace {

constexpr const char* kHarness = "fuzz_robot";
constexpr std::string_view kUrdfMark = "\n#@urdf\n";
constexpr std::string_view kSrdfMark = "\n#@srdf\n";

// Splits @p s at the first @p mark: (before, after); no mark: (s, "").
std::pair<std::string_view, std::string_view> splitAt(std::string_view s, std::string_view mark) {
  const auto at = s.find(mark);
  if (at == std::string_view::npos) return {s, {}};
  return {s.substr(0, at), s.substr(at + mark.size())};
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  placecover::fuzz::initialize();
  placecover::fuzz::writeFile(placecover::fuzz::scratchDir() / "mesh.stl",
                              placecover::fuzz::boxStl());
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input = placecover::fuzz::bytesOf(data, size);
  const auto [yaml, rest] = splitAt(input, kUrdfMark);
  const auto [urdf, srdf] = splitAt(rest, kSrdfMark);
  const auto& dir = placecover::fuzz::scratchDir();
  placecover::fuzz::writeFile(dir / "robot.yaml", yaml);
  placecover::fuzz::writeFile(dir / "robot.urdf", urdf);
  placecover::fuzz::writeFile(dir / "robot.srdf", srdf);
  return placecover::fuzz::runOne(kHarness, [&] {
    const auto model = placecover::io::loadRobotConfig(dir / "robot.yaml");
    placecover::fuzz::exerciseModel(kHarness, *model);
  });
}
