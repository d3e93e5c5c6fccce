// The measure on real meshes (docs/data.md) against a second, independent way of computing it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string>

#include "measure/sphere_mesh_distance.h"
#include "measure/surface_sampling.h"
#include "measure/triangle_mesh_distance.h"
#include "spheremesh/approximation.h"
#include "spheremesh/approximation_error.h"
#include "spheremesh/boundary_mesh.h"
#include "spheremesh/mesh_io.h"

namespace spheremesh {
namespace {

std::string real_mesh_dir() {
  if (const char* dir = std::getenv("SPHEREMESH_MESH_DIR")) return dir;
  const char* home = std::getenv("HOME");
  return std::string(home ? home : ".") + "/.cache/spheremesh/meshes";
}

struct RealMeshCase {
  const char* file;
  int spheres;
};

class MeasurementOnRealMeshes : public testing::TestWithParam<RealMeshCase> {};

// The measure against a second way of computing it: input → approximation by brute force over
// every primitive (no tree) for points outside the union and its enclosed voids, and the
// distance to a finer outer boundary mesh for points inside either; approximation → input from
// that finer outer boundary mesh taken as a plain triangle mesh (no signed distance, no
// projection, another grid, its own flood fill of the exterior; the same sample count,
// because maxima over samples of different densities differ by more than the bar). Both must
// agree within 0.05% of the diagonal, the bar; this is what makes Table 1 trustworthy on
// shapes with creases, thin parts and sheets. (Needles thinner than a cell are missing from
// any boundary mesh, which is why outside points are not measured through one.)
TEST_P(MeasurementOnRealMeshes, SphereMeshPathAgreesWithBruteForceAndDenseBoundaryMesh) {
  const std::string path = real_mesh_dir() + "/" + GetParam().file;
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " missing: run tools/fetch_meshes.py";
  const Approximation approximation = approximate(read_mesh(path), GetParam().spheres, DecimationOptions{});
  const TriangleMesh& input = approximation.prepared.mesh;
  const SphereMesh& sphere_mesh = approximation.level.sphere_mesh;
  ErrorSampling sampling;  // the default boundary resolution: the one evaluate uses
  sampling.samples = 150000;
  const ApproximationError measured = measure_error(input, sphere_mesh, sampling);

  const BoundaryMesh dense_boundary = boundary_mesh(sphere_mesh, 384, true);
  const TriangleMesh dense_outer = boundary_part(dense_boundary, false);
  const ApproximationError dense = measure_error(input, dense_outer, ErrorSampling{150000, 0});
  const SphereMeshDistance primitives(sphere_mesh);
  const TriangleMeshDistance to_dense_boundary(dense_boundary.mesh), to_dense_outer(dense_outer);
  auto brute_force_distance = [&](const Eigen::Vector3d& p) {
    double signed_distance = std::numeric_limits<double>::infinity();
    for (const SphereMeshPrimitive& primitive : primitives.primitives())
      signed_distance = std::min(signed_distance, distance_to_primitive(sphere_mesh, primitive, p).signed_distance);
    const bool in_void = dense_boundary.on_enclosed_void[to_dense_boundary.closest(p).triangle];
    return signed_distance >= 0.0 && !in_void ? signed_distance : to_dense_outer.closest(p).distance;
  };
  const Vertices samples = sample_surface(input, 150000);
  double forward_mean = 0.0, forward_max = 0.0;
  for (Eigen::Index s = 0; s < samples.rows(); ++s) {
    const double d = brute_force_distance(samples.row(s).transpose());
    forward_mean += d / samples.rows();
    forward_max = std::max(forward_max, d);
  }
  for (Eigen::Index v = 0; v < input.vertices.rows(); ++v)
    forward_max = std::max(forward_max, brute_force_distance(input.vertices.row(v).transpose()));

  const double percent = 100.0 / measured.bounding_box_diagonal;
  RecordProperty("hausdorff_percent", std::to_string(measured.hausdorff * percent));
  RecordProperty("m12_percent", std::to_string(measured.mean_input_to_approximation * percent));
  RecordProperty("m21_percent", std::to_string(measured.mean_approximation_to_input * percent));
  EXPECT_NEAR(measured.max_input_to_approximation * percent, forward_max * percent, 0.05);
  EXPECT_NEAR(measured.mean_input_to_approximation * percent, forward_mean * percent, 0.05);
  EXPECT_NEAR(measured.max_approximation_to_input * percent, dense.max_approximation_to_input * percent, 0.05);
  EXPECT_NEAR(measured.mean_approximation_to_input * percent, dense.mean_approximation_to_input * percent, 0.05);
}

// The maxima are refined around the worst samples, so they no longer depend on where the
// samples fall: elk used to give a Hausdorff distance of 2.864 % with 100k samples and 2.944 %
// with 150k (a maximum inside a triangle, found only when a sample came near it).
TEST(MeasurementOnRealMeshes, MaximaDoNotDependOnTheSampleCount) {
  const std::string path = real_mesh_dir() + "/elk.off";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " missing: run tools/fetch_meshes.py";
  const Approximation approximation = approximate(read_mesh(path), 45, DecimationOptions{});
  ErrorSampling fewer, more;
  fewer.samples = 100000;
  more.samples = 150000;
  const ApproximationError a = measure_error(approximation.prepared.mesh, approximation.level.sphere_mesh, fewer);
  const ApproximationError b = measure_error(approximation.prepared.mesh, approximation.level.sphere_mesh, more);
  const double percent = 100.0 / a.bounding_box_diagonal;
  EXPECT_NEAR(a.max_input_to_approximation * percent, b.max_input_to_approximation * percent, 0.002);
  EXPECT_NEAR(a.max_approximation_to_input * percent, b.max_approximation_to_input * percent, 0.002);
}

INSTANTIATE_TEST_SUITE_P(PaperModels, MeasurementOnRealMeshes,
                         testing::Values(RealMeshCase{"elephant.off", 45}, RealMeshCase{"elk.off", 45},
                                         RealMeshCase{"eight.off", 50}),
                         [](const testing::TestParamInfo<RealMeshCase>& info) {
                           std::string name = info.param.file;
                           return name.substr(0, name.find('.'));
                         });

}  // namespace
}  // namespace spheremesh
