// libFuzzer harness: the URDF parser (robot::parseUrdf on the text) and the model built from its
// description (robot::RobotModel with the default planning data), then kinematics at the
// transport configuration. Mesh names (and package://NAME/ names: the scratch folder is the package
// root) resolve against a scratch folder holding mesh.stl (a box).
// Expected: a model or a placecover::Error.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "placecover/robot/robot_model.hpp"
#include "placecover/robot/urdf_loader.hpp"
#include "robot_support.hpp"

namespace {
constexpr const char* kHarness = "fuzz_urdf";
}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  placecover::fuzz::initialize();
  placecover::fuzz::writeFile(placecover::fuzz::scratchDir() / "mesh.stl",
                              placecover::fuzz::boxStl());
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml = placecover::fuzz::bytesOf(data, size);
  return placecover::fuzz::runOne(kHarness, [&] {
    placecover::robot::UrdfOptions options;
    options.package_roots = {placecover::fuzz::scratchDir()};
    auto d =
        placecover::robot::parseUrdf(xml, "fuzz.urdf", placecover::fuzz::scratchDir(), options);
    d.source = "fuzz.urdf";
    const placecover::robot::RobotModel model(std::move(d));
    placecover::fuzz::exerciseModel(kHarness, model);
  });
}
