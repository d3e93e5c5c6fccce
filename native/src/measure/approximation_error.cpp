// Metro-style two-sided sampling of surface distances.
#include "spheremesh/approximation_error.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <vector>

#include "core/parallel_exceptions.h"
#include "measure/measured_union.h"
#include "measure/sphere_mesh_distance.h"
#include "measure/surface_sampling.h"
#include "measure/triangle_mesh_distance.h"
#include "spheremesh/boundary_mesh.h"
#include "spheremesh/errors.h"
#include "spheremesh/mesh_adjacency.h"
#include "spheremesh/option_limits.h"

namespace spheremesh {

namespace {

struct OneSided {
  double mean = 0.0;
  double max = 0.0;
};

// distance(p) at every row of `points`, in parallel (the queries are independent).
template <class DistanceToOther>
Eigen::VectorXd distances_at(const Vertices& points, const DistanceToOther& distance) {
  Eigen::VectorXd result(points.rows());
  ParallelExceptions errors;  // distance() may throw (reaches_exterior refuses unmarked voids)
#pragma omp parallel for schedule(dynamic, 256)
  for (Eigen::Index p = 0; p < points.rows(); ++p)
    errors.run([&] { result[p] = distance(Eigen::Vector3d(points.row(p).transpose())); });
  errors.rethrow();
  return result;
}

// A piece of a triangle in the search for the maximum: its corners, the distance at its
// centroid and how far the distance can rise inside it (the centroid's farthest corner: the
// distance to a set is 1-Lipschitz).
struct TrianglePiece {
  Eigen::Vector3d a, b, c;
  double centroid_value, rise;
  double bound() const { return centroid_value + rise; }
  bool operator<(const TrianglePiece& other) const { return bound() < other.bound(); }
};

constexpr size_t kSeedTriangles = 128;        // at most, before adding their one-rings
constexpr int kRefinementEvaluations = 32768; // distance evaluations the search may spend
constexpr double kMaximumTolerance = 1e-6;    // of the surface's box diagonal: close enough

// Raises `maximum` towards the true maximum of distance() over `surface`: the triangles of
// the kSeedTriangles highest points and their one-rings (which may hold no point) are split
// 1-to-4, most promising piece first, until no piece can beat the maximum by the tolerance or
// the evaluations are spent. Sampling alone misses a maximum inside a triangle
// (the union is not convex, so a triangle's farthest point can lie anywhere in it) and finds
// it only as closely as the samples fall; this makes it independent of the sample count.
// `point_triangle[i]` is point i's triangle (-1: none), `values[i]` its distance.
template <class DistanceToOther>
double refine_maximum(const TriangleMesh& surface, const MeshAdjacency& adjacency,
                      const std::vector<int>& point_triangle, const Eigen::VectorXd& values, double maximum,
                      const DistanceToOther& distance) {
  const double tolerance = kMaximumTolerance * bounding_box_diagonal(surface.vertices);
  auto corner = [&](int t, int k) -> Eigen::Vector3d { return surface.vertices.row(surface.triangles(t, k)).transpose(); };
  // The distinct triangles of the highest values: a peak's own triangle has the best
  // chance of holding the maximum, whatever the sizes of the other triangles.
  std::vector<int> order(values.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int i, int j) { return values[i] > values[j]; });
  std::vector<int> seed_triangles;
  for (size_t n = 0; n < order.size() && seed_triangles.size() < kSeedTriangles; ++n) {
    const int t = point_triangle[order[n]];
    if (t >= 0 && std::find(seed_triangles.begin(), seed_triangles.end(), t) == seed_triangles.end())
      seed_triangles.push_back(t);
  }
  for (size_t s = 0, count = seed_triangles.size(); s < count; ++s) {
    for (int k = 0; k < 3; ++k) {
      const int v = surface.triangles(seed_triangles[s], k);
      for (int n = adjacency.triangle_offsets[v]; n < adjacency.triangle_offsets[v + 1]; ++n)
        seed_triangles.push_back(adjacency.vertex_triangles[n]);
    }
  }
  std::sort(seed_triangles.begin(), seed_triangles.end());
  seed_triangles.erase(std::unique(seed_triangles.begin(), seed_triangles.end()), seed_triangles.end());

  auto piece = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const Eigen::Vector3d centroid = (a + b + c) / 3.0;
    const double rise = std::sqrt(std::max({(a - centroid).squaredNorm(), (b - centroid).squaredNorm(),
                                            (c - centroid).squaredNorm()}));
    return TrianglePiece{a, b, c, distance(centroid), rise};
  };
  std::priority_queue<TrianglePiece> pieces;
  for (int t : seed_triangles) {
    const TrianglePiece whole = piece(corner(t, 0), corner(t, 1), corner(t, 2));
    maximum = std::max(maximum, whole.centroid_value);
    pieces.push(whole);
  }
  for (int evaluations = 0; !pieces.empty() && evaluations < kRefinementEvaluations; evaluations += 4) {
    const TrianglePiece top = pieces.top();
    if (top.bound() <= maximum + tolerance) break;
    pieces.pop();
    const Eigen::Vector3d ab = 0.5 * (top.a + top.b), bc = 0.5 * (top.b + top.c), ca = 0.5 * (top.c + top.a);
    for (const TrianglePiece& child : {piece(top.a, ab, ca), piece(ab, top.b, bc), piece(ca, bc, top.c), piece(ab, bc, ca)}) {
      maximum = std::max(maximum, child.centroid_value);
      pieces.push(child);
    }
  }
  return maximum;
}

// Mean of distance(p) over the area samples of `surface`; max over those, the vertices when
// `with_vertices` (an input's corners are where its maxima often sit; a boundary mesh's are
// arbitrary grid crossings) and the refinement around the worst of them. Sums run in a fixed
// order, so the figures do not depend on the number of threads.
template <class DistanceToOther>
OneSided measure_one_side(const TriangleMesh& surface, int sample_count, bool with_vertices,
                          const DistanceToOther& distance) {
  std::vector<int> point_triangle;
  const Vertices samples = sample_surface(surface, sample_count, point_triangle);
  Eigen::VectorXd values = distances_at(samples, distance);
  OneSided result;
  result.mean = values.sum() / std::max<Eigen::Index>(1, values.size());
  const MeshAdjacency adjacency = mesh_adjacency(surface);
  if (with_vertices) {
    const Eigen::VectorXd at_vertices = distances_at(surface.vertices, distance);
    values.conservativeResize(values.size() + at_vertices.size());
    for (Eigen::Index v = 0; v < at_vertices.size(); ++v) {
      values[samples.rows() + v] = at_vertices[v];
      const int first = adjacency.triangle_offsets[v];
      point_triangle.push_back(first < adjacency.triangle_offsets[v + 1] ? adjacency.vertex_triangles[first] : -1);
    }
  }
  result.max = values.size() > 0 ? values.maxCoeff() : 0.0;
  result.max = refine_maximum(surface, adjacency, point_triangle, values, result.max, distance);
  return result;
}

void check_sampled_surface(const TriangleMesh& mesh, const char* what, const ErrorSampling& sampling) {
  validate_mesh(mesh);
  check_option(kSamplesRange, sampling.samples);
  if (sample_surface(mesh, 1).rows() == 0) throw InputError(std::string(what) + " has no surface area");
}

ApproximationError combine(const TriangleMesh& input, const OneSided& forward, const OneSided& backward) {
  ApproximationError error;
  error.max_input_to_approximation = forward.max;
  error.max_approximation_to_input = backward.max;
  error.hausdorff = std::max(forward.max, backward.max);
  error.mean_input_to_approximation = forward.mean;
  error.mean_approximation_to_input = backward.mean;
  error.bounding_box_diagonal = bounding_box_diagonal(input.vertices);
  return error;
}

double surface_area(const TriangleMesh& mesh) {
  double area = 0.0;
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(t, 0)), b = mesh.vertices.row(mesh.triangles(t, 1)),
                          c = mesh.vertices.row(mesh.triangles(t, 2));
    area += 0.5 * (b - a).cross(c - a).norm();
  }
  return area;
}

}  // namespace

ApproximationError measure_error(const TriangleMesh& input, const TriangleMesh& approximation,
                                 const ErrorSampling& sampling) {
  check_sampled_surface(input, "the input", sampling);
  check_sampled_surface(approximation, "the approximation", sampling);
  const TriangleMeshDistance to_input(input), to_approximation(approximation);
  const OneSided forward = measure_one_side(input, sampling.samples, true, [&](const Eigen::Vector3d& p) {
    return to_approximation.closest(p).distance;
  });
  const OneSided backward = measure_one_side(approximation, sampling.samples, true, [&](const Eigen::Vector3d& p) {
    return to_input.closest(p).distance;
  });
  return combine(input, forward, backward);
}

ApproximationError measure_error(const TriangleMesh& input, const SphereMesh& approximation,
                                 const ErrorSampling& sampling) {
  check_sampled_surface(input, "the input", sampling);
  const SphereMeshDistance to_union(approximation);
  if (to_union.primitives().empty()) throw InputError("the sphere-mesh has no sphere");
  const MeasuredUnion surface(to_union, sampling.boundary_resolution);
  check_sampled_surface(surface.boundary().mesh, "the sphere-mesh (all radii 0?)", sampling);
  const TriangleMeshDistance to_input(input);
  const OneSided forward = measure_one_side(input, sampling.samples, true,
                                            [&](const Eigen::Vector3d& p) { return surface.distance_from(p); });
  const OneSided backward = measure_one_side(surface.outer(), sampling.samples, false, [&](const Eigen::Vector3d& p) {
    return to_input.closest(surface.onto_exact_surface(p)).distance;
  });
  ApproximationError error = combine(input, forward, backward);
  if (surface.voids().triangles.rows() > 0) {
    error.enclosed_void_area_fraction = surface_area(surface.voids()) / surface_area(surface.boundary().mesh);
    const Eigen::VectorXd void_distances = distances_at(surface.voids().vertices, [&](const Eigen::Vector3d& p) {
      return to_input.closest(p).distance;
    });
    error.max_enclosed_void_to_input = void_distances.maxCoeff();
  }
  return error;
}

}  // namespace spheremesh
