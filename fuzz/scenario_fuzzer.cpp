// libFuzzer harness: the scenario reader (io::loadScenarioText, the parser behind loadScenario).
// The input is the YAML text; it is read as if it were a file in the first folder of
// SOURCE/scenarios/, so the bundled scenarios' relative names (../../robots/humanoid/robot.yaml,
// ../../tests/...) resolve. Expected: a Scenario or a placecover::Error.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz_support.hpp"
#include "placecover/io/scenario.hpp"

namespace {

constexpr const char* kHarness = "fuzz_scenario";
std::filesystem::path g_path;

void checkScenario(const placecover::io::Scenario& s) {
  using placecover::fuzz::checkMesh;
  using placecover::fuzz::contractViolated;
  for (const auto& e : s.environment) checkMesh(kHarness, e.mesh, "environment '" + e.name + "'");
  for (const auto& t : s.targets) checkMesh(kHarness, t.mesh, "target '" + t.name + "'");
  for (const auto& X : s.explicit_poses) {
    if (!X.matrix().allFinite()) contractViolated(kHarness, "a placement pose is not finite");
  }
  for (const auto& r : s.regions) {
    if (!r.min.allFinite() || !r.max.allFinite() || !std::isfinite(r.spacing) ||
        !std::isfinite(r.yaw_offset)) {
      contractViolated(kHarness, "a placement grid is not finite");
    }
  }
  if (s.robot == nullptr) contractViolated(kHarness, "no robot model");
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  placecover::fuzz::initialize();
  // A file in an existing scenario folder (the file itself is never read): relative names
  // resolve through it, e.g. ../../robots/humanoid/robot.yaml.
  const auto scenarios = placecover::fuzz::sourceDir() / "scenarios";
  std::vector<std::filesystem::path> dirs;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(scenarios, ec)) {
    if (e.is_directory()) dirs.push_back(e.path());
  }
  std::sort(dirs.begin(), dirs.end());
  g_path = (dirs.empty() ? scenarios : dirs.front()) / "fuzz_input.yaml";
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = placecover::fuzz::bytesOf(data, size);
  return placecover::fuzz::runOne(
      kHarness, [&] { checkScenario(placecover::io::loadScenarioText(text, g_path)); });
}
