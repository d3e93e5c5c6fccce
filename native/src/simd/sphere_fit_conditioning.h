#pragma once
// fit_sphere's conditioning tests (simplify/sphere_fit.cpp), shared with the four-lane fits
// (leaf_kernels.h), which must decide as it does. Kept beside the kernels so that simd/ needs
// nothing from the folders that use it. No Eigen here: the AVX kernels rename it.

namespace spheremesh {

// A Cholesky pivot below this fraction of its diagonal entry counts as singular: relative, so
// the test means the same for a model in millimetres or in kilometres (docs/design.md, Sphere fit).
constexpr double kFitRelativePivot = 1e-9;
// A "solution" farther than this many times the problem's own size from the merged pair is the
// mark of a nearly free direction (a tube's axis) rather than a real optimum.
constexpr double kFitMaxRelativeReach = 100.0;

}  // namespace spheremesh
