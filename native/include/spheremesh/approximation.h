#pragma once
// The one-call entry point: raw mesh in, sphere-mesh out.
#include "spheremesh/collapse_hierarchy.h"
#include "spheremesh/decimation.h"
#include "spheremesh/mesh_preparation.h"

namespace spheremesh {

struct Approximation {
  PreparedMesh prepared;
  CollapseHierarchy hierarchy;  // the whole hierarchy
  SphereMeshLevel level;        // at the requested sphere count
};

/// prepare_mesh, build_hierarchy (whole), extract_level(sphere_count). Throws InputError when
/// sphere_count is outside [hierarchy.min_spheres(), #prepared vertices].
Approximation approximate(const TriangleMesh& input, int sphere_count,
                          const DecimationOptions& options, const ProgressCallback& progress = {});

}  // namespace spheremesh
