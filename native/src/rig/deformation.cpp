#include "spheremesh/deformation.h"

#include <limits>
#include <string>

#include <Eigen/Geometry>

#include "spheremesh/errors.h"

namespace spheremesh {
namespace {

using Affine = Eigen::Matrix<double, 3, 4>;  // [A | b]

void check_transforms(const SphereTransforms& transforms, Eigen::Index sphere_count) {
  const auto check_rows = [&](Eigen::Index rows, const char* what) {
    if (rows != sphere_count)
      throw InputError(std::string("deformation: expected ") + std::to_string(sphere_count) +
                       " " + what + " (one per sphere), got " + std::to_string(rows));
  };
  check_rows(transforms.translations.rows(), "translations");
  check_rows(transforms.rotations.rows(), "rotations");
  check_rows(transforms.scales.size(), "scales");
  if (!transforms.translations.allFinite() || !transforms.rotations.allFinite() ||
      !transforms.scales.allFinite())
    throw InputError("deformation: a sphere transform is not finite");
  if (sphere_count > 0 && !(transforms.scales.minCoeff() > 0))
    throw InputError("deformation: sphere scales must be positive");
  for (Eigen::Index s = 0; s < sphere_count; ++s)
    if (!(transforms.rotations.row(s).norm() > 0))
      throw InputError("deformation: sphere " + std::to_string(s) + " has a zero quaternion");
}

Eigen::Quaterniond rotation_of(const SphereTransforms& transforms, int sphere) {
  const auto q = transforms.rotations.row(sphere);
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
}

Eigen::Vector3d centre_of(const SphereMesh& sphere_mesh, int sphere) {
  return sphere_mesh.spheres.row(sphere).head<3>().transpose();
}

Eigen::Vector3d moved_centre(const SphereMesh& sphere_mesh, const SphereTransforms& transforms,
                             int sphere) {
  return centre_of(sphere_mesh, sphere) + transforms.translations.row(sphere).transpose();
}

// x' = q + t + s R (x - q)  as  A x + b.
Affine sphere_affine(const SphereMesh& sphere_mesh, const SphereTransforms& transforms, int sphere) {
  const Eigen::Matrix3d linear =
      transforms.scales[sphere] * rotation_of(transforms, sphere).toRotationMatrix();
  Affine affine;
  affine.leftCols<3>() = linear;
  affine.col(3) = moved_centre(sphere_mesh, transforms, sphere) - linear * centre_of(sphere_mesh, sphere);
  return affine;
}

// The mean of two rotations (the normalised sum of same-hemisphere quaternions).
Eigen::Quaterniond mean_rotation(const Eigen::Quaterniond& p, Eigen::Quaterniond q) {
  if (p.dot(q) < 0) q.coeffs() = -q.coeffs();
  return Eigen::Quaterniond(p.coeffs() + q.coeffs()).normalized();
}

Affine edge_affine(const SphereMesh& sphere_mesh, const SphereTransforms& transforms, int a, int b) {
  const Eigen::Vector3d rest_a = centre_of(sphere_mesh, a);
  const Eigen::Vector3d rest_axis = centre_of(sphere_mesh, b) - rest_a;
  const Eigen::Vector3d moved_a = moved_centre(sphere_mesh, transforms, a);
  const Eigen::Vector3d moved_axis = moved_centre(sphere_mesh, transforms, b) - moved_a;
  const Eigen::Quaterniond turn = mean_rotation(rotation_of(transforms, a), rotation_of(transforms, b));
  const double across = 0.5 * (transforms.scales[a] + transforms.scales[b]);
  const double rest_length = rest_axis.norm();
  Eigen::Matrix3d linear = across * turn.toRotationMatrix();
  if (rest_length > 0) {
    // Swing the turned axis onto the new one, and stretch along the rest axis to its length.
    const Eigen::Vector3d dir = rest_axis / rest_length;
    const Eigen::Vector3d turned = turn * rest_axis;
    const Eigen::Matrix3d swing = moved_axis.norm() > 0
        ? Eigen::Quaterniond::FromTwoVectors(turned, moved_axis).toRotationMatrix()
        : Eigen::Matrix3d::Identity();
    const double stretch = moved_axis.norm() / rest_length;
    const Eigen::Matrix3d scale =
        stretch * dir * dir.transpose() + across * (Eigen::Matrix3d::Identity() - dir * dir.transpose());
    linear = swing * turn.toRotationMatrix() * scale;
  }
  Affine affine;
  affine.leftCols<3>() = linear;
  affine.col(3) = moved_a - linear * rest_a;
  return affine;
}

Eigen::Vector3d unit_normal(const Eigen::Matrix3d& corners) {
  const Eigen::Vector3d n = (corners.col(1) - corners.col(0)).cross(corners.col(2) - corners.col(0));
  const double length = n.norm();
  return length > 0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
}

// Umeyama's similarity from the three rest centres to the moved ones. A fourth pair, the
// centroid lifted along each triangle's normal by its rms radius, pins the out-of-plane
// rotation even for a sliver and keeps the fit from choosing a reflection.
Affine triangle_affine(const SphereMesh& sphere_mesh, const SphereTransforms& transforms,
                       const Eigen::Vector3i& corners) {
  Eigen::Matrix<double, 3, 4> rest, moved;
  for (int c = 0; c < 3; ++c) {
    rest.col(c) = centre_of(sphere_mesh, corners[c]);
    moved.col(c) = moved_centre(sphere_mesh, transforms, corners[c]);
  }
  const auto lift = [](Eigen::Matrix<double, 3, 4>& points, const Eigen::Vector3d& normal) {
    const Eigen::Vector3d centroid = points.leftCols<3>().rowwise().mean();
    const double rms = std::sqrt((points.leftCols<3>().colwise() - centroid).squaredNorm() / 3.0);
    points.col(3) = centroid + rms * normal;
  };
  const auto turn = [&] {
    return mean_rotation(
        mean_rotation(rotation_of(transforms, corners[0]), rotation_of(transforms, corners[1])),
        rotation_of(transforms, corners[2]));
  };
  const Eigen::Vector3d rest_centroid = rest.leftCols<3>().rowwise().mean();
  const double rest_spread = (rest.leftCols<3>().colwise() - rest_centroid).squaredNorm();
  if (!(rest_spread >= std::numeric_limits<double>::min())) {
    // Three spheres at one point (to double precision): Umeyama would divide by their spread.
    // The triangle moves like a sphere there, by its corners' mean rotation and scale.
    const double scale = (transforms.scales[corners[0]] + transforms.scales[corners[1]] +
                          transforms.scales[corners[2]]) / 3.0;
    const Eigen::Matrix3d linear = scale * turn().toRotationMatrix();
    Affine affine;
    affine.leftCols<3>() = linear;
    affine.col(3) = moved.leftCols<3>().rowwise().mean() - linear * rest_centroid;
    return affine;
  }
  const Eigen::Vector3d rest_normal = unit_normal(rest.leftCols<3>());
  Eigen::Vector3d moved_normal = unit_normal(moved.leftCols<3>());
  // Collapsed onto a line: turn the rest normal with the spheres.
  if (moved_normal.isZero()) moved_normal = turn() * rest_normal;
  lift(rest, rest_normal);
  lift(moved, moved_normal);
  const Eigen::Matrix4d similarity = Eigen::umeyama(rest, moved, true);
  return similarity.topRows<3>();
}

}  // namespace

SphereTransforms SphereTransforms::identity(int sphere_count) {
  SphereTransforms transforms;
  transforms.translations.setZero(sphere_count, 3);
  transforms.rotations.setZero(sphere_count, 4);
  transforms.rotations.col(0).setOnes();
  transforms.scales.setOnes(sphere_count);
  return transforms;
}

PrimitiveTransforms primitive_transforms(const SphereMesh& sphere_mesh,
                                         const SphereTransforms& transforms) {
  const int sphere_count = static_cast<int>(sphere_mesh.spheres.rows());
  const int edge_count = static_cast<int>(sphere_mesh.edges.rows());
  validate_sphere_mesh(sphere_mesh);
  check_transforms(transforms, sphere_count);
  PrimitiveTransforms result(control_primitive_count(sphere_mesh), 12);
  const auto store = [&](int primitive, const Affine& affine) {
    Eigen::Map<Eigen::Matrix<double, 3, 4, Eigen::RowMajor>>(result.row(primitive).data()) = affine;
  };
  for (int s = 0; s < sphere_count; ++s) store(s, sphere_affine(sphere_mesh, transforms, s));
  for (int e = 0; e < edge_count; ++e)
    store(sphere_count + e,
          edge_affine(sphere_mesh, transforms, sphere_mesh.edges(e, 0), sphere_mesh.edges(e, 1)));
  for (int t = 0; t < sphere_mesh.triangles.rows(); ++t)
    store(sphere_count + edge_count + t,
          triangle_affine(sphere_mesh, transforms, sphere_mesh.triangles.row(t).transpose()));
  return result;
}

Vertices blend_skin(const Vertices& rest_vertices, const SkinningWeights& weights,
                    const PrimitiveTransforms& transforms) {
  const Eigen::Index n = rest_vertices.rows();
  if (weights.primitives.rows() != n || weights.weights.rows() != n ||
      weights.primitives.cols() != weights.weights.cols())
    throw InputError("deformation: expected weights of shape (" + std::to_string(n) +
                     ", K) for both indices and weights");
  if (weights.primitives.size() > 0 &&
      (weights.primitives.maxCoeff() >= transforms.rows() || weights.primitives.minCoeff() < -1))
    throw InputError("deformation: a weight names a primitive outside the " +
                     std::to_string(transforms.rows()) + " transforms");
  Vertices deformed(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    Eigen::Matrix<double, 3, 4, Eigen::RowMajor> blended = Eigen::Matrix<double, 3, 4, Eigen::RowMajor>::Zero();
    for (Eigen::Index k = 0; k < weights.primitives.cols(); ++k) {
      const int primitive = weights.primitives(i, k);
      if (primitive < 0) continue;
      blended += weights.weights(i, k) *
                 Eigen::Map<const Eigen::Matrix<double, 3, 4, Eigen::RowMajor>>(transforms.row(primitive).data());
    }
    deformed.row(i) = (blended.leftCols<3>() * rest_vertices.row(i).transpose() + blended.col(3)).transpose();
  }
  return deformed;
}

}  // namespace spheremesh
