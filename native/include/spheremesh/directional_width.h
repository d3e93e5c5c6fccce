#pragma once
// Directional width of a region (paper §3.1): per fixed direction k_j the interval
// [min x.k_j, max x.k_j] over the corners of the region's barycentric cells. Merging two regions
// is a component-wise min/max; the width estimate is the smallest interval length.
#include <array>

#include <Eigen/Core>

namespace spheremesh {

/// 30 directions spread evenly over a hemisphere (antipodes are redundant) plus the 3 axes.
constexpr int kWidthDirectionCount = 33;
const std::array<Eigen::Vector3d, kWidthDirectionCount>& width_directions();

// min and max written as plain selects, which the compiler vectorises (std::min's reference
// semantics and NaN rules keep it from doing so without -ffast-math).
inline float lesser(float a, float b) { return a < b ? a : b; }
inline float greater(float a, float b) { return a > b ? a : b; }

// Whole cache lines (padded), as SphereQuadric.
struct alignas(64) WidthIntervals {
  // float: the bound only needs a few digits, and halving the size helps the collapse loop.
  std::array<float, kWidthDirectionCount> low;
  std::array<float, kWidthDirectionCount> high;

  /// The empty interval set (width() of it is meaningless until something is included).
  static WidthIntervals empty();
  /// Extends every interval to cover the given projections (one per direction).
  void include(const std::array<float, kWidthDirectionCount>& projections);
  void merge(const WidthIntervals& other);
  /// min_j (high_j - low_j), 0 for a point or a planar region.
  double width() const;
};

/// The bound on a region's sphere radius: 3/4 of its directional width.
constexpr double kRadiusBoundFactor = 0.75;

}  // namespace spheremesh
