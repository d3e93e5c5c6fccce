#include "spheremesh/directional_width.h"

#include <cmath>
#include <limits>

namespace spheremesh {

const std::array<Eigen::Vector3d, kWidthDirectionCount>& width_directions() {
  static const std::array<Eigen::Vector3d, kWidthDirectionCount> directions = [] {
    std::array<Eigen::Vector3d, kWidthDirectionCount> d;
    // A Fibonacci spiral over the upper hemisphere: equal-area bands in z, golden-angle turns.
    const int spiral = kWidthDirectionCount - 3;
    const double golden_angle = M_PI * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < spiral; ++i) {
      const double z = (i + 0.5) / spiral;
      const double ring = std::sqrt(1.0 - z * z);
      const double phi = golden_angle * i;
      d[i] = Eigen::Vector3d(ring * std::cos(phi), ring * std::sin(phi), z);
    }
    d[spiral] = Eigen::Vector3d::UnitX();
    d[spiral + 1] = Eigen::Vector3d::UnitY();
    d[spiral + 2] = Eigen::Vector3d::UnitZ();
    return d;
  }();
  return directions;
}

WidthIntervals WidthIntervals::empty() {
  WidthIntervals w;
  w.low.fill(std::numeric_limits<float>::max());
  w.high.fill(std::numeric_limits<float>::lowest());
  return w;
}

void WidthIntervals::include(const std::array<float, kWidthDirectionCount>& projections) {
#pragma omp simd
  for (int j = 0; j < kWidthDirectionCount; ++j) {
    low[j] = lesser(low[j], projections[j]);
    high[j] = greater(high[j], projections[j]);
  }
}

void WidthIntervals::merge(const WidthIntervals& other) {
#pragma omp simd
  for (int j = 0; j < kWidthDirectionCount; ++j) {
    low[j] = lesser(low[j], other.low[j]);
    high[j] = greater(high[j], other.high[j]);
  }
}

double WidthIntervals::width() const {
  float smallest = std::numeric_limits<float>::max();
#pragma omp simd reduction(min : smallest)
  for (int j = 0; j < kWidthDirectionCount; ++j) smallest = lesser(smallest, high[j] - low[j]);
  return smallest > 0.0f ? smallest : 0.0;
}

}  // namespace spheremesh
