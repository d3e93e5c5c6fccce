// The per-vertex kernels behind vertex_quadrics.h (native/src/simd/leaf_kernels.h): each against its
// definition, and the AVX2 build against the baseline one, bit for bit (the decimation and a
// refit must agree whichever runs).
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "mesh_fixtures.h"
#include "simd/leaf_kernels.h"
#include "simplify/sphere_fit.h"
#include "spheremesh/mesh_adjacency.h"
#include "spheremesh/vertex_quadrics.h"

using namespace spheremesh;

namespace {

// A capsule with every vertex jittered, and curvature importance: no symmetry to hide behind.
struct Fixture {
  TriangleMesh mesh;
  MeshAdjacency adjacency;
  Eigen::VectorXd importance;
  Fixture() {
    mesh = fixtures::capsule(3.0, 0.5, 24, 12, 6);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> jitter(-0.02, 0.02);
    for (Eigen::Index i = 0; i < mesh.vertices.rows(); ++i)
      for (int c = 0; c < 3; ++c) mesh.vertices(i, c) += jitter(random);
    adjacency = mesh_adjacency(mesh);
    importance = importance_kernel(mesh, adjacency, 1.0);
  }
};

}  // namespace

// The cell of vertex i: the vertex, its edges' midpoints, its triangles' centroids.
TEST(LeafKernels, CellIntervalsAreThoseOfTheCellCorners) {
  const Fixture f;
  WidthProjections projections;
  width_projections(f.mesh.vertices, projections);
  const auto& directions = width_directions();
  for (int i = 0; i < f.mesh.vertices.rows(); ++i) {
    std::vector<Eigen::Vector3d> corners = {f.mesh.vertices.row(i).transpose()};
    for (int k = f.adjacency.triangle_offsets[i]; k < f.adjacency.triangle_offsets[i + 1]; ++k) {
      const int t = f.adjacency.vertex_triangles[k];
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (int c = 0; c < 3; ++c) {
        const Eigen::Vector3d x = f.mesh.vertices.row(f.mesh.triangles(t, c)).transpose();
        centroid += x / 3.0;
        if (f.mesh.triangles(t, c) != i) corners.push_back(0.5 * (corners[0] + x));
      }
      corners.push_back(centroid);
    }
    const WidthIntervals w = vertex_width(f.mesh, f.adjacency, projections, i);
    for (int d = 0; d < kWidthDirectionCount; ++d) {
      double low = 1e300, high = -1e300;
      for (const Eigen::Vector3d& x : corners) {
        low = std::min(low, x.dot(directions[d]));
        high = std::max(high, x.dot(directions[d]));
      }
      ASSERT_NEAR(w.low[d], low, 1e-6) << i << " " << d;
      ASSERT_NEAR(w.high[d], high, 1e-6) << i << " " << d;
    }
  }
}

// Q_i = sum over its triangles of w_{i,t} Q_t (SphereQuadric::from_plane), plus the point pull,
// summed in triangle order: the same bits as that sum written out.
TEST(LeafKernels, CellQuadricIsTheWeightedSumOfItsPlanes) {
  const Fixture f;
  const double point_pull = 1e-2;
  std::vector<TrianglePlane> planes;
  triangle_planes(f.mesh, f.importance, planes);
  for (int i = 0; i < f.mesh.vertices.rows(); ++i) {
    SphereQuadric expected;
    double cell_weight = 0.0;
    for (int k = f.adjacency.triangle_offsets[i]; k < f.adjacency.triangle_offsets[i + 1]; ++k) {
      const int t = f.adjacency.vertex_triangles[k];
      Eigen::Vector3d x[3];
      int at = 0;
      for (int c = 0; c < 3; ++c) {
        x[c] = f.mesh.vertices.row(f.mesh.triangles(t, c)).transpose();
        if (f.mesh.triangles(t, c) == i) at = c;
      }
      const Eigen::Vector3d cross = (x[1] - x[0]).cross(x[2] - x[0]);
      const double double_area = cross.norm();
      const double w = double_area / 6.0 *
                       (11.0 / 18.0 * f.importance[i] +
                        7.0 / 36.0 * (f.importance[f.mesh.triangles(t, (at + 1) % 3)] +
                                      f.importance[f.mesh.triangles(t, (at + 2) % 3)]));
      const SphereQuadric plane =
          SphereQuadric::from_plane((x[0] + x[1] + x[2]) / 3.0, cross / double_area, 1.0);
      for (int m = 0; m < 10; ++m) expected.a[m] += w * plane.a[m];
      for (int m = 0; m < 4; ++m) expected.b[m] += w * plane.b[m];
      expected.c += w * plane.c;
      cell_weight += w;
    }
    expected += SphereQuadric::from_point(f.mesh.vertices.row(i).transpose(), point_pull * cell_weight);
    const SphereQuadric q = vertex_quadric(f.mesh, f.adjacency, planes, point_pull, i);
    ASSERT_EQ(std::memcmp(&q, &expected, sizeof q), 0) << i;
  }
}

// The refit's fused merge is WidthIntervals::merge followed by width(); the decimation's
// merged_width is that width, with the intervals left as they were.
TEST(LeafKernels, MergeIntervalsIsMergeThenWidth) {
  const Fixture f;
  WidthProjections projections;
  width_projections(f.mesh.vertices, projections);
  const int n = static_cast<int>(f.mesh.vertices.rows());
  for (int i = 0; i + 1 < n; ++i) {
    WidthIntervals expected = vertex_width(f.mesh, f.adjacency, projections, i);
    const WidthIntervals other = vertex_width(f.mesh, f.adjacency, projections, (7 * i + 3) % n);
    const WidthIntervals unmerged = expected;
    WidthIntervals merged = expected;
    const double merged_width = leaf_kernels().merged_width(
        merged.low.data(), merged.high.data(), other.low.data(), other.high.data());
    ASSERT_EQ(std::memcmp(&merged, &unmerged, sizeof merged), 0) << i;
    const double width = leaf_kernels().merge_intervals(merged.low.data(), merged.high.data(),
                                                        other.low.data(), other.high.data());
    expected.merge(other);
    ASSERT_EQ(std::memcmp(&merged, &expected, sizeof merged), 0) << i;
    ASSERT_EQ(width, expected.width()) << i;
    ASSERT_EQ(merged_width, width) << i;
  }
}

// The refit's variant reads each triangle's centroid projections, made once, instead of
// averaging its corners at each of them: the same bits, in both builds.
TEST(LeafKernels, CellIntervalsFromCentroidsGiveTheSameBits) {
  const Fixture f;
  const int n = static_cast<int>(f.mesh.vertices.rows()), m = static_cast<int>(f.mesh.triangles.rows());
  const LeafMeshView mesh = {f.mesh.vertices.data(), f.mesh.triangles.data(),
                             f.adjacency.neighbour_offsets.data(), f.adjacency.neighbours.data(),
                             f.adjacency.triangle_offsets.data(), f.adjacency.vertex_corners.data()};
  const std::vector<const LeafKernels*> builds = runnable_leaf_kernels();
  std::vector<float> projections(33 * n);
  baseline_kernel::leaf_kernels.projections(f.mesh.vertices.data(), 0, n, projections.data());
  std::vector<float> reference_centroids;
  for (const LeafKernels* kernels : builds) {
    std::vector<float> centroids(33 * m);
    kernels->centroid_projections(projections.data(), f.mesh.triangles.data(), 0, m, centroids.data());
    if (reference_centroids.empty()) reference_centroids = centroids;
    ASSERT_EQ(std::memcmp(centroids.data(), reference_centroids.data(), centroids.size() * sizeof(float)), 0);
    for (int i = 0; i < n; ++i) {
      float low[2][33], high[2][33];
      kernels->cell_intervals(mesh, projections.data(), i, low[0], high[0]);
      kernels->cell_intervals_from_centroids(mesh, projections.data(), centroids.data(), i, low[1], high[1]);
      ASSERT_EQ(std::memcmp(low[0], low[1], sizeof low[0]), 0) << i;
      ASSERT_EQ(std::memcmp(high[0], high[1], sizeof high[0]), 0) << i;
    }
  }
}

// The AVX2 and AVX-512 builds (those this processor runs) give the baseline's bits.
TEST(LeafKernels, WiderBuildsGiveTheBaselineBits) {
  const std::vector<const LeafKernels*> builds = runnable_leaf_kernels();
  if (builds.size() < 2) GTEST_SKIP() << "no AVX2 or AVX-512 build or processor";
  const Fixture f;
  const int n = static_cast<int>(f.mesh.vertices.rows()), m = static_cast<int>(f.mesh.triangles.rows());
  std::vector<double> corner_importance(3 * m);
  for (int t = 0; t < m; ++t)
    for (int k = 0; k < 3; ++k)
      corner_importance[3 * t + k] = f.importance[f.mesh.triangles(t, k)];
  const LeafMeshView mesh = {f.mesh.vertices.data(), f.mesh.triangles.data(),
                             f.adjacency.neighbour_offsets.data(), f.adjacency.neighbours.data(),
                             f.adjacency.triangle_offsets.data(), f.adjacency.vertex_corners.data()};
  const LeafKernels& base = *builds[0];
  std::vector<float> p_base(33 * n);
  base.projections(f.mesh.vertices.data(), 0, n, p_base.data());
  std::vector<double> planes_base(kPlaneDoubles * m);
  base.planes(f.mesh.vertices.data(), f.mesh.triangles.data(), corner_importance.data(), 0, m, planes_base.data());
  for (size_t b = 1; b < builds.size(); ++b) {
    SCOPED_TRACE("build " + std::to_string(b));
    const LeafKernels& wide = *builds[b];
    std::vector<float> p_wide(33 * n);
    wide.projections(f.mesh.vertices.data(), 0, n, p_wide.data());
    ASSERT_EQ(std::memcmp(p_base.data(), p_wide.data(), p_base.size() * sizeof(float)), 0);
    std::vector<double> planes_wide(kPlaneDoubles * m);
    wide.planes(f.mesh.vertices.data(), f.mesh.triangles.data(), corner_importance.data(), 0, m, planes_wide.data());
    ASSERT_EQ(std::memcmp(planes_base.data(), planes_wide.data(), planes_base.size() * sizeof(double)), 0);
    for (int i = 0; i < n; ++i) {
      float low[2][33], high[2][33];
      base.cell_intervals(mesh, p_base.data(), i, low[0], high[0]);
      wide.cell_intervals(mesh, p_base.data(), i, low[1], high[1]);
      ASSERT_EQ(std::memcmp(low[0], low[1], sizeof low[0]), 0) << i;
      ASSERT_EQ(std::memcmp(high[0], high[1], sizeof high[0]), 0) << i;
      double q[2][15];
      base.cell_quadric(mesh, planes_base.data(), 1e-2, i, q[0]);
      wide.cell_quadric(mesh, planes_base.data(), 1e-2, i, q[1]);
      ASSERT_EQ(std::memcmp(q[0], q[1], sizeof q[0]), 0) << i;
      if (i == 0) continue;
      for (int k = 0; k < 2; ++k) (k == 0 ? base : wide).cell_intervals(mesh, p_base.data(), i - 1, low[k], high[k]);
      float other_low[33], other_high[33];
      base.cell_intervals(mesh, p_base.data(), i, other_low, other_high);
      const double merged_base = base.merged_width(low[0], high[0], other_low, other_high);
      const double merged_wide = wide.merged_width(low[1], high[1], other_low, other_high);
      ASSERT_EQ(merged_base, merged_wide) << i;
      const double width_base = base.merge_intervals(low[0], high[0], other_low, other_high);
      const double width_wide = wide.merge_intervals(low[1], high[1], other_low, other_high);
      ASSERT_EQ(std::memcmp(low[0], low[1], sizeof low[0]), 0) << i;
      ASSERT_EQ(width_base, width_wide) << i;
    }
  }
}

namespace {

// Fitting problems of four kinds: regions of spheres (free optimum), too small a bound (r
// clamped to it), inward normals (r clamped to 0), and flat regions, which fit_sphere() leaves
// to its segment fallback. The quadric is the sum of two halves, as a pair's is.
enum Kind { kRegion, kTightBound, kInward, kFlat };
struct Problem {
  SphereQuadric first, second, quadric;  // quadric = first + second
  double max_radius;
  Eigen::Vector3d u, v;
  Kind kind;
};

class ProblemMaker {
 public:
  Problem operator()(Kind kind) {
    const Eigen::Vector3d centre(unit_(random_), unit_(random_), unit_(random_));
    const double radius = positive_(random_);
    Problem p{SphereQuadric(), SphereQuadric(), SphereQuadric(),
              kind == kTightBound ? 0.5 * radius : 2.0 * radius + 1.0,
              centre + 0.3 * Eigen::Vector3d(unit_(random_), unit_(random_), unit_(random_)),
              centre + 0.3 * Eigen::Vector3d(unit_(random_), unit_(random_), unit_(random_)), kind};
    const Eigen::Vector3d flat_normal = random_normal();
    for (int k = 0; k < 12; ++k) {
      const Eigen::Vector3d n = kind == kFlat ? flat_normal : random_normal();
      const Eigen::Vector3d point = kind == kFlat ? centre : Eigen::Vector3d(centre + radius * n);
      (k % 2 ? p.second : p.first) +=
          SphereQuadric::from_plane(point, kind == kInward ? Eigen::Vector3d(-n) : n, positive_(random_));
    }
    p.quadric = p.first + p.second;
    return p;
  }

 private:
  Eigen::Vector3d random_normal() {
    return Eigen::Vector3d(normal_(random_), normal_(random_), normal_(random_)).normalized();
  }
  std::mt19937 random_{11};
  std::uniform_real_distribution<double> unit_{-1.0, 1.0}, positive_{0.2, 2.0};
  std::normal_distribution<double> normal_;
};

}  // namespace

// Four lanes at a time, the same spheres as fit_sphere() wherever the kernel settles a lane.
TEST(LeafKernels, FitSpheresGivesFitSphereBits) {
  ProblemMaker problem;
  const std::vector<const LeafKernels*> builds = runnable_leaf_kernels();
  for (const LeafKernels* kernels : builds) {
    int settled_by_kind[4] = {0, 0, 0, 0}, lanes_by_kind[4] = {0, 0, 0, 0};
    for (int batch = 0; batch < 400; ++batch) {
      Problem problems[4];
      FitLanes lanes;
      for (int lane = 0; lane < 4; ++lane) {
        const Problem& p = problems[lane] = problem(static_cast<Kind>((batch + lane) % 4));
        for (int k = 0; k < 10; ++k) lanes.a[k][lane] = p.quadric.a[k];
        for (int k = 0; k < 4; ++k) lanes.b[k][lane] = p.quadric.b[k];
        lanes.c[lane] = p.quadric.c;
        lanes.max_radius[lane] = p.max_radius;
        for (int e = 0; e < 3; ++e) {
          lanes.u[e][lane] = p.u[e];
          lanes.v[e][lane] = p.v[e];
        }
      }
      double spheres[16];
      const int settled = kernels->fit_spheres(lanes, spheres);
      for (int lane = 0; lane < 4; ++lane) {
        const Problem& p = problems[lane];
        ++lanes_by_kind[p.kind];
        if (!(settled >> lane & 1)) continue;
        ++settled_by_kind[p.kind];
        const Eigen::Vector4d expected = fit_sphere(p.quadric, p.max_radius, p.u, p.v).sphere;
        ASSERT_EQ(std::memcmp(expected.data(), spheres + 4 * lane, 4 * sizeof(double)), 0)
            << "batch " << batch << " lane " << lane << " kind " << p.kind;
      }
    }
    // Every kind but the flat one is settled: the kernel takes the paths it claims.
    EXPECT_EQ(settled_by_kind[kRegion], lanes_by_kind[kRegion]);
    EXPECT_EQ(settled_by_kind[kTightBound], lanes_by_kind[kTightBound]);
    EXPECT_EQ(settled_by_kind[kInward], lanes_by_kind[kInward]);
    EXPECT_EQ(settled_by_kind[kFlat], 0);
  }
}

// The decimation's pair fits, four lanes at a time: fit_sphere_with_bound_floor()'s sphere and
// cost, bit for bit, wherever the kernel settles a lane. With the floor below the true bound, a
// lane whose free radius is above the floor is not settled: the true bound decides it.
TEST(LeafKernels, FitPairsGivesFitSphereWithBoundFloorBits) {
  ProblemMaker problem;
  for (const LeafKernels* kernels : runnable_leaf_kernels()) {
    int settled_by_kind[4] = {0, 0, 0, 0}, lanes_by_kind[4] = {0, 0, 0, 0};
    for (int batch = 0; batch < 400; ++batch) {
      Problem problems[4];
      PairFitLanes lanes;
      for (int lane = 0; lane < 4; ++lane) {
        const Problem& p = problems[lane] = problem(static_cast<Kind>((batch + lane) % 4));
        lanes.first_quadric[lane] = p.first.a;
        lanes.second_quadric[lane] = p.second.a;
        lanes.first_centre[lane] = p.u.data();
        lanes.second_centre[lane] = p.v.data();
        lanes.radius_floor[lane] = batch % 2 ? 0.5 * p.max_radius : p.max_radius;
      }
      double spheres[16], costs[4];
      const int settled = kernels->fit_pairs(lanes, spheres, costs);
      for (int lane = 0; lane < 4; ++lane) {
        const Problem& p = problems[lane];
        ++lanes_by_kind[p.kind];
        if (!(settled >> lane & 1)) continue;
        ++settled_by_kind[p.kind];
        const SphereFit expected = fit_sphere_with_bound_floor(
            p.quadric, lanes.radius_floor[lane], [&] { return p.max_radius; }, p.u, p.v);
        ASSERT_EQ(std::memcmp(expected.sphere.data(), spheres + 4 * lane, 4 * sizeof(double)), 0)
            << "batch " << batch << " lane " << lane << " kind " << p.kind;
        ASSERT_EQ(std::memcmp(&expected.cost, costs + lane, sizeof(double)), 0)
            << "batch " << batch << " lane " << lane << " kind " << p.kind;
      }
    }
    // Free optima within the floor and radii clamped to 0 are settled; a radius clamped to the
    // bound, above the floor, and flat regions are not.
    EXPECT_EQ(settled_by_kind[kRegion], lanes_by_kind[kRegion]);
    EXPECT_EQ(settled_by_kind[kTightBound], 0);
    EXPECT_EQ(settled_by_kind[kInward], lanes_by_kind[kInward]);
    EXPECT_EQ(settled_by_kind[kFlat], 0);
  }
}
