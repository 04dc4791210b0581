#include "placecover/reachability/map_slice.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "placecover/core/error.hpp"

namespace placecover::reachability {

namespace {
// (cut axis, u axis, v axis) indices.
std::array<int, 3> axesOf(SliceAxis axis) {
  switch (axis) {
    case SliceAxis::kX:
      return {0, 1, 2};
    case SliceAxis::kY:
      return {1, 0, 2};
    case SliceAxis::kZ:
      break;
  }
  return {2, 0, 1};
}
}  // namespace

SliceAxis parseSliceAxis(const std::string& name) {
  if (name == "x") return SliceAxis::kX;
  if (name == "y") return SliceAxis::kY;
  if (name == "z") return SliceAxis::kZ;
  throw InvalidArgument("slice axis: expected x, y or z, got '" + name + "'");
}

const char* toString(SliceAxis axis) {
  switch (axis) {
    case SliceAxis::kX:
      return "x";
    case SliceAxis::kY:
      return "y";
    case SliceAxis::kZ:
      break;
  }
  return "z";
}

MapSlice sliceMap(const ReachabilityMap& map, SliceAxis axis, double at) {
  const GridSpec& g = map.grid();
  const auto [a, u, v] = axesOf(axis);
  const double key = std::floor(at * (1.0 / g.resolution)) - g.min_key[a];
  if (!(key >= 0.0 && key < g.dims[a])) {
    char buf[200];
    std::snprintf(buf, sizeof(buf),
                  "sliceMap: %s = %.3f m is outside the map, which spans [%.3f, %.3f] m",
                  toString(axis), at, g.minCorner()[a], g.maxCorner()[a]);
    throw InvalidArgument(buf);
  }
  MapSlice s;
  s.axis = axis;
  s.at = at;
  s.layer_min = (g.min_key[a] + key) * g.resolution;
  s.layer_max = s.layer_min + g.resolution;
  s.width = g.dims[u];
  s.height = g.dims[v];
  s.u0 = g.minCorner()[u];
  s.v0 = g.minCorner()[v];
  s.cell = g.resolution;
  s.robot_name = map.metadata().robot_name;
  s.quality.assign(static_cast<std::size_t>(s.width) * static_cast<std::size_t>(s.height), 0.0F);
  const std::array<std::size_t, 3> stride{
      1, static_cast<std::size_t>(g.dims.x()),
      static_cast<std::size_t>(g.dims.x()) * static_cast<std::size_t>(g.dims.y())};
  const std::size_t base = static_cast<std::size_t>(key) * stride[static_cast<std::size_t>(a)];
  for (int j = 0; j < s.height; ++j) {
    for (int i = 0; i < s.width; ++i) {
      const std::size_t vox = base +
                              static_cast<std::size_t>(i) * stride[static_cast<std::size_t>(u)] +
                              static_cast<std::size_t>(j) * stride[static_cast<std::size_t>(v)];
      const float q = ReachabilityMap::kCodeScale * map.positionCodes()[vox];
      s.quality[static_cast<std::size_t>(j) * static_cast<std::size_t>(s.width) +
                static_cast<std::size_t>(i)] = q;
      if (q > 0.0F) ++s.filled;
    }
  }
  return s;
}

std::array<std::uint8_t, 3> qualityColor(float quality) {
  const double t = std::clamp(static_cast<double>(quality), 0.0, 1.0);
  auto channel = [t](double centre) {
    const double c = std::clamp(1.5 - std::abs(4.0 * t - centre), 0.0, 1.0);
    return static_cast<std::uint8_t>(std::lround(255.0 * c));
  };
  return {channel(3.0), channel(2.0), channel(1.0)};
}

}  // namespace placecover::reachability
