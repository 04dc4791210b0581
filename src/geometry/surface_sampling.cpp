#include "placecover/geometry/surface_sampling.hpp"

#include <algorithm>
#include <cmath>

#include "placecover/core/error.hpp"

namespace placecover::geometry {

SurfaceSamples sampleSurface(const TriangleMesh& mesh, std::size_t count, Rng& rng) {
  std::vector<double> cumulative(mesh.triangles.size());
  double total = 0.0;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    total += 0.5 * (mesh.vertices[static_cast<std::size_t>(t[1])] - a)
                       .cross(mesh.vertices[static_cast<std::size_t>(t[2])] - a)
                       .norm();
    cumulative[i] = total;
  }
  SurfaceSamples out;
  if (count == 0) return out;
  if (!(total > 0.0)) throw InvalidArgument("sampleSurface: the surface has zero area");
  out.points.reserve(count);
  out.normals.reserve(count);
  out.triangles.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    const double r = rng.uniform() * total;
    const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), r);
    const auto ti = static_cast<std::size_t>(std::min<std::ptrdiff_t>(
        it - cumulative.begin(), static_cast<std::ptrdiff_t>(cumulative.size()) - 1));
    const auto& t = mesh.triangles[ti];
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(t[2])];
    double u = rng.uniform();
    double v = rng.uniform();
    if (u + v > 1.0) {
      u = 1.0 - u;
      v = 1.0 - v;
    }
    out.points.emplace_back(a + u * (b - a) + v * (c - a));
    out.normals.push_back((b - a).cross(c - a).normalized());
    out.triangles.push_back(static_cast<int>(ti));
  }
  return out;
}

}  // namespace placecover::geometry
