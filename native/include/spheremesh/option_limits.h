#pragma once
// The documented range of every numeric option. Each is checked where the option is used, so
// that no value the help allows can exhaust memory or time, and none outside it is clamped.
#include <sstream>
#include <string>

#include "spheremesh/errors.h"

namespace spheremesh {

struct OptionRange {
  const char* name;
  double low, high;
};

// Decimation (collapse_hierarchy.h). Enrichment also has a budget of added pairs (decimation.cpp).
constexpr OptionRange kSigmaRange{"sigma", 0.0, 1000.0};
constexpr OptionRange kEnrichmentRange{"enrichment", 0.0, 0.5};
constexpr OptionRange kPointPullRange{"point_pull", 0.0, 1000.0};
// The curvature importance K_sigma per vertex (vertex_quadrics.h) is held to this: on a sliver's
// corner the discrete curvature is unbounded, and weights near 1e303 overflow the quadrics'
// sums (a stored hierarchy holding one refitted to infinite spheres). Far above what smooth
// parts give (sigma 1000 on a feature 1e-4 diagonals wide: 1e11).
constexpr OptionRange kImportanceRange{"importance", 1.0, 1e12};
// The last fit (level_refinement.h): time is linear in iterations.
constexpr OptionRange kRefineIterationsRange{"refine iterations", 0, 100};
constexpr OptionRange kPeakWeightRange{"peak_weight", 0.0, 1e6};
// The measure (approximation_error.h): samples take about 100 bytes each; the boundary grid
// about 8 bytes per point, so 512 cells a side is about 1 GB.
constexpr OptionRange kSamplesRange{"sample count", 1, 1e7};
constexpr OptionRange kBoundaryResolutionRange{"boundary resolution", 2, 512};
// Skinning (skinning_weights.h), as a fraction of the bounding-box diagonal: below, weights do
// not reach a region's neighbours; above, they are uniform.
constexpr OptionRange kSpreadRange{"spread", 1e-3, 10.0};

/// Throws InputError "NAME must be in [LOW, HIGH], got VALUE" unless value is in the range
/// (NaN never is).
inline void check_option(const OptionRange& range, double value) {
  if (value >= range.low && value <= range.high) return;
  std::ostringstream message;
  message.precision(15);  // whole numbers in full: 20000000, not 2e+07
  message << range.name << " must be in [" << range.low << ", " << range.high << "], got " << value;
  throw InputError(message.str());
}

}  // namespace spheremesh
