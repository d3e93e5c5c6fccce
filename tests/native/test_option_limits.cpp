// Every numeric option of every entry point is refused outside its documented range
// (option_limits.h) with a message naming it, and never clamped.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "input_error_message.h"
#include "mesh_fixtures.h"
#include "spheremesh/approximation.h"
#include "spheremesh/approximation_error.h"
#include "spheremesh/boundary_mesh.h"
#include "spheremesh/level_refinement.h"
#include "spheremesh/option_limits.h"
#include "spheremesh/skinning_weights.h"

namespace {

using namespace spheremesh;
using test::input_error_message;

const double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(OptionLimits, CheckOptionNamesTheOptionItsRangeAndTheValue) {
  EXPECT_EQ(input_error_message([] { check_option(kSigmaRange, -1.0); }), "sigma must be in [0, 1000], got -1");
  EXPECT_EQ(input_error_message([] { check_option(kSigmaRange, kNaN); }), "sigma must be in [0, 1000], got nan");
  EXPECT_EQ(input_error_message([] { check_option(kSigmaRange, 1000.0); }), "");
  EXPECT_EQ(input_error_message([] { check_option(kSigmaRange, 0.0); }), "");
}

TEST(OptionLimits, DecimationRefusesEachOptionOutOfRange) {
  const TriangleMesh mesh = fixtures::capsule(2.0, 0.5, 16, 8, 4);
  const auto message_for = [&](void (*change)(DecimationOptions&)) {
    DecimationOptions options;
    change(options);
    return input_error_message([&] { build_hierarchy(mesh, options); });
  };
  EXPECT_EQ(message_for([](DecimationOptions& o) { o.sigma = 1e4; }), "sigma must be in [0, 1000], got 10000");
  EXPECT_EQ(message_for([](DecimationOptions& o) { o.enrichment = 0.9; }), "enrichment must be in [0, 0.5], got 0.9");
  EXPECT_EQ(message_for([](DecimationOptions& o) { o.enrichment = 1e-300; }),
            "enrichment must be 0 (off) or at least 1e-06");
  EXPECT_EQ(message_for([](DecimationOptions& o) { o.point_pull = -1.0; }),
            "point_pull must be in [0, 1000], got -1");
  EXPECT_EQ(message_for([](DecimationOptions& o) { o.enrichment = 0.05; }), "");
  // In range, but linking each of the 2,562 vertices to most others: refused by the pair budget.
  DecimationOptions enriched;
  enriched.enrichment = 0.5;
  EXPECT_EQ(input_error_message([&] { build_hierarchy(fixtures::icosphere(4), enriched); }),
            "enrichment 0.5 adds more than 655872 pairs of vertices (at most 256 per vertex and 16777216 in all), "
            "too many to decimate; use a smaller distance (typically 0.01 to 0.03)");
}

TEST(OptionLimits, LastFitMeasureAndSkinningRefuseOptionsOutOfRange) {
  const TriangleMesh mesh = fixtures::capsule(2.0, 0.5, 16, 8, 4);
  Approximation approximation = approximate(mesh, 4, DecimationOptions{});
  LevelRefinementOptions refinement;
  refinement.iterations = 101;
  EXPECT_EQ(input_error_message([&] {
              refine_level_spheres(approximation.prepared.mesh, approximation.level.vertex_sphere,
                                   approximation.level.sphere_mesh, refinement);
            }),
            "refine iterations must be in [0, 100], got 101");
  refinement = {};
  refinement.peak_weight = std::numeric_limits<double>::infinity();
  EXPECT_EQ(input_error_message([&] {
              refine_level_spheres(approximation.prepared.mesh, approximation.level.vertex_sphere,
                                   approximation.level.sphere_mesh, refinement);
            }),
            "peak_weight must be in [0, 1000000], got inf");
  refinement = {};
  refinement.surface_resolution = 1024;
  EXPECT_EQ(input_error_message([&] {
              refine_level_spheres(approximation.prepared.mesh, approximation.level.vertex_sphere,
                                   approximation.level.sphere_mesh, refinement);
            }),
            "boundary resolution must be in [2, 512], got 1024");

  ErrorSampling sampling;
  sampling.boundary_resolution = 2048;  // once 9.3 GB
  EXPECT_EQ(input_error_message([&] { measure_error(mesh, approximation.level.sphere_mesh, sampling); }),
            "boundary resolution must be in [2, 512], got 2048");
  EXPECT_EQ(input_error_message([&] { boundary_mesh(approximation.level.sphere_mesh, 1); }),
            "boundary resolution must be in [2, 512], got 1");
  sampling = {};
  sampling.samples = 20000000;
  EXPECT_EQ(input_error_message([&] { measure_error(mesh, approximation.level.sphere_mesh, sampling); }),
            "sample count must be in [1, 10000000], got 20000000");

  EXPECT_EQ(input_error_message([&] { SkinningSolver(approximation.prepared.mesh, 0.0); }),
            "spread must be in [0.001, 10], got 0");
  EXPECT_EQ(input_error_message([&] { SkinningSolver(approximation.prepared.mesh, 1e300); }),
            "spread must be in [0.001, 10], got 1e+300");
}

}  // namespace
