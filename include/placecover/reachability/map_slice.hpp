#pragma once
/// @file
/// 2D cuts of a reachability map and their pictures (paper Fig. 3): voxels coloured by quality
/// from blue (low) to red (high), unreached voxels left white.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "placecover/reachability/reachability_map.hpp"

namespace placecover::reachability {

/// The axis a cut is perpendicular to.
enum class SliceAxis { kX, kY, kZ };

/// One voxel layer of a map. The picture plane has axes (u, v) = (y, z) for an x cut, (x, z) for
/// a y cut and (x, y) for a z cut.
struct MapSlice {
  SliceAxis axis = SliceAxis::kZ;
  double at = 0.0;         ///< requested coordinate along the axis (m, base frame)
  double layer_min = 0.0;  ///< the voxel layer holding it spans [layer_min, layer_max)
  double layer_max = 0.0;
  int width = 0;               ///< cells along u
  int height = 0;              ///< cells along v
  double u0 = 0.0, v0 = 0.0;   ///< lower corner of the cut (m)
  double cell = 0.0;           ///< cell edge (m) = map resolution
  std::vector<float> quality;  ///< width * height values, u fastest, v ascending; 0 unreached
  std::size_t filled = 0;      ///< reached cells
  std::string robot_name;
};

/// The voxel layer of @p map containing coordinate @p at along @p axis.
/// @throws InvalidArgument when @p at is outside the map's bounds on that axis.
MapSlice sliceMap(const ReachabilityMap& map, SliceAxis axis, double at);

/// Parses "x", "y" or "z". @throws InvalidArgument otherwise.
SliceAxis parseSliceAxis(const std::string& name);
/// "x", "y" or "z".
const char* toString(SliceAxis axis);

/// RGB colour of a quality in [0, 1] on the jet scale: blue, cyan, green, yellow, red.
std::array<std::uint8_t, 3> qualityColor(float quality);

/// An SVG picture of @p slice: one square per reached cell, axes in metres, a colour bar.
std::string sliceToSvg(const MapSlice& slice);
/// A PNG picture of @p slice (libpng), @p pixels_per_cell pixels per cell edge (0: automatic,
/// about 600 px wide), with a colour bar on the right.
std::string sliceToPng(const MapSlice& slice, int pixels_per_cell = 0);

/// Writes the SVG or PNG picture of @p slice, chosen by the extension of @p path (.svg, .png),
/// atomically. @throws InvalidArgument for another extension, Error when writing fails.
void writeSliceImage(const std::filesystem::path& path, const MapSlice& slice);

}  // namespace placecover::reachability
