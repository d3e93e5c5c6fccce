// refine_level_spheres: the last fit of an extracted level against its input.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <vector>

#include "closed_form_shapes.h"
#include "spheremesh/approximation_error.h"
#include "spheremesh/errors.h"
#include "spheremesh/level_refinement.h"

namespace spheremesh {
namespace {

const ErrorSampling kSampling{20000, 64};

// A sphere-mesh of lone spheres (x y z r each), no edges or triangles.
SphereMesh lone_spheres(std::initializer_list<Eigen::Vector4d> spheres) {
  SphereMesh mesh;
  mesh.spheres.resize(static_cast<Eigen::Index>(spheres.size()), 4);
  Eigen::Index row = 0;
  for (const Eigen::Vector4d& sphere : spheres) mesh.spheres.row(row++) = sphere.transpose();
  mesh.edges.resize(0, 2);
  mesh.triangles.resize(0, 3);
  return mesh;
}

// One sphere, off centre and too small, against a unit icosphere whose vertices all lie on the
// unit sphere: with the input → union term alone (no pull, no union → input term, no peak
// phase) the known answer is the unit sphere itself (objective 0). The measured error must fall
// with it.
TEST(LevelRefinement, OneSphereMovesOntoTheSphereItApproximates) {
  const TriangleMesh input = test_shapes::icosphere(3, 1.0);
  const SphereMesh one = lone_spheres({{0.1, -0.05, 0.0, 0.7}});
  const std::vector<int> vertex_sphere(input.vertices.rows(), 0);
  const ApproximationError before = measure_error(input, one, kSampling);
  LevelRefinementOptions options;
  options.iterations = 20;
  options.proximity = 0.0;
  options.surface_weight = 0.0;
  options.peak_weight = 0.0;  // it would trade the means for the chord sag's maximum
  SphereMesh refined = one;
  const double value = refine_level_spheres(input, vertex_sphere, refined, options);
  EXPECT_LT(value, 1e-8);
  EXPECT_LT(refined.spheres.row(0).head<3>().norm(), 1e-3);
  EXPECT_NEAR(refined.spheres(0, 3), 1.0, 1e-3);
  const ApproximationError after = measure_error(input, refined, kSampling);
  EXPECT_LT(after.hausdorff, 0.1 * before.hausdorff);
  EXPECT_LT(after.mean_input_to_approximation, 0.1 * before.mean_input_to_approximation);
}

// The cap z > 0.9 of a unit icosphere: its vertices lie on the unit sphere, and its
// directional width is about 0.1 (its depth along z).
TriangleMesh unit_sphere_cap() {
  const TriangleMesh sphere = test_shapes::icosphere(4, 1.0);
  std::vector<int> index(sphere.vertices.rows(), -1);
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
  for (Eigen::Index t = 0; t < sphere.triangles.rows(); ++t) {
    bool inside = true;
    for (int k = 0; k < 3; ++k) inside = inside && sphere.vertices(sphere.triangles(t, k), 2) > 0.9;
    if (!inside) continue;
    Eigen::Vector3i triangle;
    for (int k = 0; k < 3; ++k) {
      int& i = index[sphere.triangles(t, k)];
      if (i < 0) {
        i = static_cast<int>(vertices.size());
        vertices.push_back(sphere.vertices.row(sphere.triangles(t, k)).transpose());
      }
      triangle[k] = i;
    }
    triangles.push_back(triangle);
  }
  return fixtures::from_lists(vertices, triangles);
}

// A small sphere under the cap: the answer is the unit sphere (input → union term alone), a
// radius ten times the cap's width. radius_bound_factor 0.75 (the decimation's bound) keeps it
// at 0.75 W̃; a loose factor lets it get there.
TEST(LevelRefinement, RadiusBoundFactorBoundsTheRadiusByTheRegionsWidth) {
  const TriangleMesh cap = unit_sphere_cap();
  ASSERT_GT(cap.triangles.rows(), 20);
  const double depth = 1.0 - cap.vertices.col(2).minCoeff();
  ASSERT_LT(depth, 0.11);
  const SphereMesh small = lone_spheres({{0.0, 0.0, 0.8, 0.05}});
  const std::vector<int> vertex_sphere(cap.vertices.rows(), 0);
  LevelRefinementOptions options;
  options.iterations = 30;
  options.proximity = 0.0;
  options.surface_weight = 0.0;
  options.no_worse_than_decimation = false;  // a unit sphere over a cap: H21 rises, M12 falls
  for (const double factor : {0.75, 20.0}) {
    options.radius_bound_factor = factor;
    SphereMesh refined = small;
    refine_level_spheres(cap, vertex_sphere, refined, options);
    if (factor < 1.0) {
      EXPECT_LE(refined.spheres(0, 3), 0.75 * depth + 1e-9);
    } else {
      EXPECT_NEAR(refined.spheres(0, 3), 1.0, 1e-2);
      EXPECT_LT(refined.spheres.row(0).head<3>().norm(), 1e-2);
    }
  }
  options.radius_bound_factor = -1.0;
  SphereMesh refined = small;
  EXPECT_THROW(refine_level_spheres(cap, vertex_sphere, refined, options), InputError);
}

// A unit sphere off the centre of a unit icosphere wants to go to the centre; the move bound
// (factor × max(region width ≈ 2, radius 1), plus what the radius grew) stops it on the way,
// along its move.
TEST(LevelRefinement, MoveBoundFactorBoundsHowFarACentreGoes) {
  const TriangleMesh input = test_shapes::icosphere(3, 1.0);
  const Eigen::Vector3d start_centre(0.3, 0.0, 0.0);
  const SphereMesh start = lone_spheres({{start_centre.x(), 0.0, 0.0, 1.0}});
  const std::vector<int> vertex_sphere(input.vertices.rows(), 0);
  const double width = 2.0 * input.vertices.col(0).maxCoeff();  // the icosphere's, about 2
  LevelRefinementOptions options;
  options.iterations = 20;
  for (const double factor : {0.05, 1e6}) {
    options.move_bound_factor = factor;
    SphereMesh refined = start;
    refine_level_spheres(input, vertex_sphere, refined, options);
    const Eigen::Vector3d centre = refined.spheres.row(0).head<3>().transpose();
    if (factor < 1.0) {
      const double bound = factor * width + std::max(0.0, refined.spheres(0, 3) - 1.0);
      EXPECT_LE((centre - start_centre).norm(), bound * (1.0 + 1e-9));
      EXPECT_NEAR(centre.x(), start_centre.x() - bound, 0.02 * bound);  // on it, toward the centre
    } else {
      EXPECT_LT(centre.norm(), 5e-3);
    }
  }
  options.move_bound_factor = -1.0;
  SphereMesh refined = start;
  EXPECT_THROW(refine_level_spheres(input, vertex_sphere, refined, options), InputError);
}

// One sphere too large for a unit icosphere (radius 1.3, off centre), with the default options:
// both terms want the unit sphere; the union → input term, measured by M21, is what the
// sphere's excess costs, and it must fall tenfold. The answer is the unit sphere up to the
// pull toward the start (weight 0.01 of the area) and the icosphere's chord sag (~3e-3).
TEST(LevelRefinement, ASphereTooLargeShrinksOntoTheSphereItApproximates) {
  const TriangleMesh input = test_shapes::icosphere(3, 1.0);
  const SphereMesh one = lone_spheres({{0.05, 0.0, -0.03, 1.3}});
  const std::vector<int> vertex_sphere(input.vertices.rows(), 0);
  const ApproximationError before = measure_error(input, one, kSampling);
  LevelRefinementOptions options;
  options.iterations = 20;
  SphereMesh refined = one;
  refine_level_spheres(input, vertex_sphere, refined, options);
  EXPECT_LT(refined.spheres.row(0).head<3>().norm(), 5e-3);
  EXPECT_NEAR(refined.spheres(0, 3), 1.0, 5e-3);
  const ApproximationError after = measure_error(input, refined, kSampling);
  EXPECT_LT(after.mean_approximation_to_input, 0.1 * before.mean_approximation_to_input);
  EXPECT_LT(after.max_approximation_to_input, 0.1 * before.max_approximation_to_input);
}

// A unit sphere that fits a unit icosphere, and a lone sphere bulging out of it (centre 1.5,
// radius 0.3) that no vertex has as its nearest primitive: the input → union term cannot see
// it (it stays exactly where it is without the union → input term), only the union → input
// term can, and it must pull the bulge in: its farthest point is 0.8 from the input.
TEST(LevelRefinement, ABulgeNoVertexSeesIsPulledIn) {
  const TriangleMesh input = test_shapes::icosphere(3, 1.0);
  const SphereMesh bulge = lone_spheres({{0.0, 0.0, 0.0, 1.0}, {1.5, 0.0, 0.0, 0.3}});
  const std::vector<int> vertex_sphere(input.vertices.rows(), 0);
  const ApproximationError before = measure_error(input, bulge, kSampling);
  EXPECT_GT(before.max_approximation_to_input, 0.75);

  LevelRefinementOptions blind;
  blind.surface_weight = 0.0;
  SphereMesh unseen = bulge;
  refine_level_spheres(input, vertex_sphere, unseen, blind);
  EXPECT_TRUE(unseen.spheres.row(1) == bulge.spheres.row(1)) << "no vertex term reaches the bulge";

  LevelRefinementOptions objective_only;  // M12 may rise a little: the terms alone are tested
  objective_only.no_worse_than_decimation = false;
  SphereMesh refined = bulge;
  refine_level_spheres(input, vertex_sphere, refined, objective_only);
  const ApproximationError after = measure_error(input, refined, kSampling);
  EXPECT_LT(after.max_approximation_to_input, 0.1 * before.max_approximation_to_input);
  EXPECT_LT(after.mean_approximation_to_input, 0.5 * before.mean_approximation_to_input);
  EXPECT_LE(after.mean_input_to_approximation, before.mean_input_to_approximation + 1e-3);
}

// A hollow shell of slabs inside the unit sphere (regions: each input vertex to its nearest
// shell sphere). Each step is kept only if it lowers the objective, so the result is never worse
// than the start, whatever the number of steps, and the same call gives the same bits. (The
// peak phase, off here, changes the objective: its threshold depends on the first phase.)
TEST(LevelRefinement, NeverRaisesTheObjectiveAndIsDeterministic) {
  const TriangleMesh input = test_shapes::icosphere(3, 1.0);
  const SphereMesh shell = test_shapes::hollow_shell(0.85, 0.05);
  std::vector<int> vertex_sphere(input.vertices.rows());
  for (Eigen::Index i = 0; i < input.vertices.rows(); ++i) {
    Eigen::Index nearest;
    (shell.spheres.leftCols<3>().rowwise() - input.vertices.row(i)).rowwise().squaredNorm().minCoeff(&nearest);
    vertex_sphere[i] = static_cast<int>(nearest);
  }
  LevelRefinementOptions none;
  none.iterations = 0;
  none.peak_weight = 0.0;
  SphereMesh start = shell;
  const double initial = refine_level_spheres(input, vertex_sphere, start, none);
  EXPECT_TRUE(start.spheres == shell.spheres) << "0 iterations change nothing";
  double previous = initial;
  for (int iterations : {1, 3, 6}) {
    LevelRefinementOptions options;
    options.iterations = iterations;
    options.peak_weight = 0.0;
    SphereMesh refined = shell, again = shell;
    const double value = refine_level_spheres(input, vertex_sphere, refined, options);
    EXPECT_LE(value, previous);
    previous = value;
    refine_level_spheres(input, vertex_sphere, again, options);
    EXPECT_TRUE(again.spheres == refined.spheres);
    EXPECT_TRUE(refined.triangles == shell.triangles);
    EXPECT_GE(refined.spheres.col(3).minCoeff(), 0.0);
  }
  EXPECT_LT(previous, 0.5 * initial);
  const ApproximationError before = measure_error(input, shell, kSampling);
  SphereMesh refined = shell;
  refine_level_spheres(input, vertex_sphere, refined);
  const ApproximationError after = measure_error(input, refined, kSampling);
  EXPECT_LT(after.mean_input_to_approximation, before.mean_input_to_approximation);
}

// A unit icosphere with one vertex pulled out to radius 1.5 (a spike), approximated by one
// sphere. The squared terms weigh the spike by its small area and leave it about 0.5 outside
// the sphere; the peak phase (distances beyond 0.7 of the largest pay 1000 times more) trades
// the means for the maximum: the sphere moves and grows toward the spike, and the maximum must
// fall to near the threshold (measured 0.496 → 0.354), the mean rising by far less than the
// maximum falls (measured 0.006 → 0.060).
TEST(LevelRefinement, PeakPhaseLowersTheLargestDistance) {
  TriangleMesh input = test_shapes::icosphere(3, 1.0);
  input.vertices.row(0) *= 1.5;
  const SphereMesh one = lone_spheres({{0.0, 0.0, 0.0, 1.0}});
  const std::vector<int> vertex_sphere(input.vertices.rows(), 0);
  LevelRefinementOptions squared_only, with_peak_term;
  squared_only.peak_weight = 0.0;
  // The peak term trades M12 for H by design; the judgement against the decimation's spheres
  // (which keep M12 lower) would undo it.
  squared_only.no_worse_than_decimation = with_peak_term.no_worse_than_decimation = false;
  SphereMesh without_peak = one, with_peak = one;
  refine_level_spheres(input, vertex_sphere, without_peak, squared_only);
  refine_level_spheres(input, vertex_sphere, with_peak, with_peak_term);
  const ApproximationError before = measure_error(input, without_peak, kSampling);
  const ApproximationError after = measure_error(input, with_peak, kSampling);
  EXPECT_GT(before.hausdorff, 0.45);
  EXPECT_LT(after.hausdorff, 0.75 * before.hausdorff);
  EXPECT_LT(after.mean_input_to_approximation - before.mean_input_to_approximation,
            0.5 * (before.hausdorff - after.hausdorff));
  const Eigen::Vector3d towards_spike = input.vertices.row(0).transpose().normalized();
  EXPECT_GT((with_peak.spheres.row(0).head<3>() - without_peak.spheres.row(0).head<3>()).dot(towards_spike), 0.0);
}

// The two cases above where the objective trades one figure for another (a unit sphere over a
// cap: M12 falls, H21 rises; the peak term on a spike: H falls, M12 rises). With the default
// judgement the result must be no worse than the start on any of H, M12 and M21, as the
// measure judges them, and the cap's fit (which is better on M12) must not be thrown away
// whole: the first phase's or the start's spheres are what may be kept.
TEST(LevelRefinement, DefaultNeverEndsWorseThanTheDecimationsSpheres) {
  TriangleMesh spike = test_shapes::icosphere(3, 1.0);
  spike.vertices.row(0) *= 1.5;
  const TriangleMesh cap = unit_sphere_cap();
  LevelRefinementOptions cap_options;
  cap_options.surface_weight = 0.0;
  cap_options.radius_bound_factor = 20.0;
  const struct {
    const TriangleMesh& input;
    SphereMesh start;
    LevelRefinementOptions options;
  } cases[] = {{spike, lone_spheres({{0.0, 0.0, 0.0, 1.0}}), {}},
               {cap, lone_spheres({{0.0, 0.0, 0.8, 0.05}}), cap_options}};
  for (const auto& c : cases) {
    SphereMesh refined = c.start;
    refine_level_spheres(c.input, std::vector<int>(c.input.vertices.rows(), 0), refined, c.options);
    const ApproximationError before = measure_error(c.input, c.start), after = measure_error(c.input, refined);
    EXPECT_LE(after.hausdorff, before.hausdorff);
    EXPECT_LE(after.mean_input_to_approximation, before.mean_input_to_approximation);
    EXPECT_LE(after.mean_approximation_to_input, before.mean_approximation_to_input);
  }
}

// Levels of no volume (radius-0 spheres: a point, a sheet of no thickness) have no boundary
// mesh for the peak rounds to sample (and no surface the measure accepts); the fit must still
// run and grow them onto the input.
TEST(LevelRefinement, LevelsOfNoVolumeAreFitted) {
  const TriangleMesh sphere = test_shapes::icosphere(2, 1.0);
  SphereMesh point = lone_spheres({{0.0, 0.0, 0.0, 0.0}});
  refine_level_spheres(sphere, std::vector<int>(sphere.vertices.rows(), 0), point);
  EXPECT_GT(point.spheres(0, 3), 0.5);

  const TriangleMesh box = fixtures::box(1.0, 1.0, 0.2, 3);
  SphereMesh sheet = lone_spheres({{-0.4, -0.4, 0.0, 0.0}, {0.4, -0.4, 0.0, 0.0}, {0.0, 0.4, 0.0, 0.0}});
  sheet.triangles.resize(1, 3);
  sheet.triangles << 0, 1, 2;
  std::vector<int> nearest(box.vertices.rows());
  for (Eigen::Index i = 0; i < box.vertices.rows(); ++i) {
    Eigen::Index s;
    (sheet.spheres.leftCols<3>().rowwise() - box.vertices.row(i)).rowwise().squaredNorm().minCoeff(&s);
    nearest[i] = static_cast<int>(s);
  }
  const SphereMesh start = sheet;
  const double value = refine_level_spheres(box, nearest, sheet);
  EXPECT_TRUE(std::isfinite(value));
  EXPECT_TRUE(sheet.spheres.allFinite());
  EXPECT_GT(sheet.spheres.col(3).minCoeff(), 0.05) << "the sheet thickens toward the box's half height, 0.1";
  SphereMesh thin = start;  // thick enough for the measure to see
  thin.spheres.col(3).setConstant(0.03);
  const ApproximationError before = measure_error(box, thin, kSampling), after = measure_error(box, sheet, kSampling);
  EXPECT_LT(after.mean_input_to_approximation, before.mean_input_to_approximation);
  EXPECT_LT(after.hausdorff, before.hausdorff);
}

TEST(LevelRefinement, RejectsAPeakThresholdOutsideZeroToOne) {
  const TriangleMesh input = test_shapes::icosphere(1, 1.0);
  const std::vector<int> vertex_sphere(input.vertices.rows(), 0);
  for (double threshold : {0.0, 1.5, -0.2}) {
    LevelRefinementOptions options;
    options.peak_threshold = threshold;
    SphereMesh one = lone_spheres({{0.0, 0.0, 0.0, 1.0}});
    EXPECT_THROW(refine_level_spheres(input, vertex_sphere, one, options), InputError) << threshold;
  }
}

TEST(LevelRefinement, RejectsMismatchedRegions) {
  const TriangleMesh input = test_shapes::icosphere(1, 1.0);
  SphereMesh shell = test_shapes::hollow_shell(0.85, 0.05);
  EXPECT_THROW(refine_level_spheres(input, std::vector<int>(3, 0), shell), InputError);
  EXPECT_THROW(refine_level_spheres(input, std::vector<int>(input.vertices.rows(), 99), shell), InputError);
}

}  // namespace
}  // namespace spheremesh
