#pragma once
// Greedy decimation of a triangle mesh into a sphere-mesh with the spherical quadric error
// metric (paper §3): QSlim-like collapses with constrained sphere fits.
#include <functional>

#include "spheremesh/collapse_hierarchy.h"
#include "spheremesh/triangle_mesh.h"

namespace spheremesh {

/// Called now and then with the fraction of the work done (0..1); return false to cancel
/// (the decimation then throws Cancelled). May be empty.
using ProgressCallback = std::function<bool(double fraction)>;

/// Decimates a prepared mesh (see prepare_mesh) and records every collapse. With
/// options.target_spheres = 0 it runs until no candidate pair is left, so every level is in
/// the record. Throws InputError on a mesh without triangles or bad options.
CollapseHierarchy build_hierarchy(const TriangleMesh& prepared_mesh,
                                  const DecimationOptions& options,
                                  const ProgressCallback& progress = {});

}  // namespace spheremesh
