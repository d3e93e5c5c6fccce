#pragma once
// Deformation by a sphere-mesh level (paper §5; docs/skinning.md): the user transforms spheres, the
// edges and triangles follow them, and the mesh follows every primitive by linear blend
// skinning with the weights of skinning_weights.h.
#include <Eigen/Core>

#include "spheremesh/skinning_weights.h"
#include "spheremesh/sphere_mesh.h"

namespace spheremesh {

/// One transform per sphere, about the sphere's rest centre q:  x' = q + t + s R (x - q).
struct SphereTransforms {
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> translations;  // #S x 3: t
  Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor> rotations;     // #S x 4: w x y z
  Eigen::VectorXd scales;                                                  // #S: s > 0

  /// #S identity transforms (t = 0, R = I, s = 1).
  static SphereTransforms identity(int sphere_count);
};

/// Affine transforms x' = A x + b, one per control primitive, row-major 3 x 4 blocks [A | b].
using PrimitiveTransforms = Eigen::Matrix<double, Eigen::Dynamic, 12, Eigen::RowMajor>;

/// The transform of every control primitive of `sphere_mesh` (numbered as in
/// control_primitive_count) from its spheres' transforms:
///  - a sphere: its own transform;
///  - a wire edge (a, b): a bone from a to b, stretched along its axis to join the moved
///    centres, turned by the mean of the two spheres' rotations followed by the least rotation
///    onto the new axis, and scaled across the axis by the mean of the two sphere scales;
///  - a triangle: the best similarity (Umeyama) from its three rest centres, plus a point off
///    its plane along the normal, to their transformed images; a triangle whose three centres
///    coincide moves like a sphere, by their mean rotation and scale.
/// A rigid motion applied to every sphere alike gives every primitive that motion.
/// Rotations need not be normalised (they are); scales must be finite and positive.
/// Throws InputError when the sphere-mesh is invalid (validate_sphere_mesh: an index out of
/// range, a repeated sphere, ...), an array's row count differs from #S or a value is not finite.
PrimitiveTransforms primitive_transforms(const SphereMesh& sphere_mesh,
                                         const SphereTransforms& transforms);

/// Linear blend skinning: v_i' = sum_k w_ik (A_p v_i + b_p), p = weights.primitives(i, k);
/// index -1 slots are skipped. `rest_vertices` #V x 3 (the shape the weights and the level's
/// spheres belong to). Returns #V x 3. Throws InputError on mismatched sizes or a primitive
/// index outside `transforms`.
Vertices blend_skin(const Vertices& rest_vertices, const SkinningWeights& weights,
                    const PrimitiveTransforms& transforms);

}  // namespace spheremesh
