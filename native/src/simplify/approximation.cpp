#include "spheremesh/approximation.h"

#include <string>

#include "spheremesh/errors.h"

namespace spheremesh {

Approximation approximate(const TriangleMesh& input, int sphere_count,
                          const DecimationOptions& options, const ProgressCallback& progress) {
  Approximation result;
  result.prepared = prepare_mesh(input);
  const int n = static_cast<int>(result.prepared.mesh.vertices.rows());
  if (sphere_count < 1 || sphere_count > n) {
    throw InputError("cannot make " + std::to_string(sphere_count) +
                     " spheres from a mesh of " + std::to_string(n) + " usable vertices");
  }
  DecimationOptions whole = options;
  whole.target_spheres = 0;
  result.hierarchy = build_hierarchy(result.prepared.mesh, whole, progress);
  result.level = extract_level(result.hierarchy, sphere_count);
  return result;
}

}  // namespace spheremesh
