// libFuzzer harness: the mesh loader (geometry::loadMesh, assimp underneath).
//
// Input: one selector byte, then the file's bytes. selector % 3 picks the extension the file is
// written with (0 .stl, 1 .obj, 2 .dae: assimp chooses its importer by it), (selector / 3) % 2
// the scale ((1, 1, 1) or the mirroring (-1, 2, 0.5)). Expected: a mesh that keeps loadMesh's
// promises (finite vertices, indices in range, at least one triangle) or a placecover::Error.
#include <array>
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "placecover/geometry/mesh.hpp"

namespace {

constexpr const char* kHarness = "fuzz_mesh";
constexpr std::array<const char*, 3> kExtensions = {".stl", ".obj", ".dae"};

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  placecover::fuzz::initialize();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const unsigned selector = data[0];
  const auto path = placecover::fuzz::scratchDir() /
                    (std::string("mesh") + kExtensions[selector % kExtensions.size()]);
  placecover::fuzz::writeFile(path, placecover::fuzz::bytesOf(data + 1, size - 1));
  const Eigen::Vector3d scale =
      (selector / 3) % 2 == 0 ? Eigen::Vector3d::Ones() : Eigen::Vector3d(-1.0, 2.0, 0.5);
  return placecover::fuzz::runOne(kHarness, [&] {
    const auto mesh = placecover::geometry::loadMesh(path, scale);
    if (mesh.empty()) placecover::fuzz::contractViolated(kHarness, "a mesh without triangles");
    placecover::fuzz::checkMesh(kHarness, mesh, path.filename().string());
  });
}
