#include "spheremesh/level_refinement.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "core/parallel_exceptions.h"
#include "measure/measured_union.h"
#include "measure/sphere_mesh_distance.h"
#include "measure/surface_sampling.h"
#include "measure/triangle_mesh_distance.h"
#include "spheremesh/directional_width.h"
#include "spheremesh/errors.h"
#include "spheremesh/option_limits.h"
#include "spheremesh/vertex_quadrics.h"

namespace spheremesh {

namespace {

// Sums over residuals run in parallel over chunks of this many, each chunk summed in order and
// the chunks' sums added in chunk order: the same bits whatever the number of threads.
constexpr int kChunkSize = 1024;
// About this many samples of the union's boundary per evaluation (the union → input term).
constexpr double kSurfaceSampleBudget = 20000.0;
// Phases on the peak term, each on the boundary sampled anew (docs/design.md, "Peak
// rounds", which has the figures): a round can raise the largest distance where its samples
// did not look, and the next, on the boundary sampled around the moved spheres, can lower it
// again; the best round is kept.
constexpr int kPeakRounds = 2;
// Input points of the fit (InputPoints): past this many vertices, this many samples instead.
constexpr int kFitPointBudget = 8192;

// One residual ρ of the objective Σ weight · ρ², linearised: it depends on `count` spheres (0:
// on none, e.g. a vertex at a core point) through their interpolation weights λ_k, with
// ∂ρ/∂(centre_k, radius_k) = λ_k · jacobian.
struct Residual {
  std::array<int, 3> sphere{};
  std::array<double, 3> lambda{};
  int count = 0;
  Eigen::Vector4d jacobian = Eigen::Vector4d::Zero();
  double value = 0.0, weight = 0.0;
  double cost = 0.0;   // its term of the objective (weight · value² unless a robust loss)
  double area = 0.0;   // the area it stands for (an input point's): its weight in the peak term
  int primitive = -1;  // the nearest primitive (SphereMeshDistance::primitives() numbering)
};

// The spheres of a primitive (1, 2 or 3).
int primitive_spheres(const SphereMesh& sphere_mesh, SphereMeshPrimitive primitive, std::array<int, 3>& spheres) {
  if (primitive.kind == PrimitiveKind::sphere) {
    spheres[0] = primitive.index;
    return 1;
  }
  if (primitive.kind == PrimitiveKind::edge) {
    spheres[0] = sphere_mesh.edges(primitive.index, 0);
    spheres[1] = sphere_mesh.edges(primitive.index, 1);
    return 2;
  }
  for (int k = 0; k < 3; ++k) spheres[k] = sphere_mesh.triangles(primitive.index, k);
  return 3;
}

// The weights of a core point (on the primitive's simplex of centres) over its spheres.
void core_weights(const SphereMesh& sphere_mesh, int count, const std::array<int, 3>& spheres,
                  const Eigen::Vector3d& core, std::array<double, 3>& weight) {
  if (count == 1) {
    weight[0] = 1.0;
    return;
  }
  const Eigen::Vector3d a = sphere_mesh.spheres.row(spheres[0]).head<3>().transpose();
  const Eigen::Vector3d b = sphere_mesh.spheres.row(spheres[1]).head<3>().transpose();
  if (count == 2) {
    const double length2 = (b - a).squaredNorm();
    const double t = length2 > 0.0 ? std::clamp((core - a).dot(b - a) / length2, 0.0, 1.0) : 0.5;
    weight[0] = 1.0 - t;
    weight[1] = t;
    return;
  }
  const Eigen::Vector3d c = sphere_mesh.spheres.row(spheres[2]).head<3>().transpose();
  const Eigen::Vector3d e1 = b - a, e2 = c - a, r = core - a;
  const double g11 = e1.dot(e1), g12 = e1.dot(e2), g22 = e2.dot(e2), det = g11 * g22 - g12 * g12;
  if (!(det > 1e-12 * g11 * g22)) {
    weight = {1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0};
    return;
  }
  double u = std::max(0.0, (g22 * e1.dot(r) - g12 * e2.dot(r)) / det);
  double v = std::max(0.0, (g11 * e2.dot(r) - g12 * e1.dot(r)) / det);
  if (u + v > 1.0) {
    const double sum = u + v;
    u /= sum;
    v /= sum;
  }
  weight = {1.0 - u - v, u, v};
}

// Σ cost over `residuals`, in fixed chunks (see kChunkSize).
double cost_sum(const std::vector<Residual>& residuals) {
  const int count = static_cast<int>(residuals.size());
  const int chunks = (count + kChunkSize - 1) / kChunkSize;
  std::vector<double> chunk_sum(chunks, 0.0);
#pragma omp parallel for schedule(static)
  for (int chunk = 0; chunk < chunks; ++chunk) {
    double sum = 0.0;
    for (int i = chunk * kChunkSize; i < std::min(count, (chunk + 1) * kChunkSize); ++i)
      sum += residuals[i].cost;
    chunk_sum[chunk] = sum;
  }
  double sum = 0.0;
  for (double s : chunk_sum) sum += s;
  return sum;
}

// Input → union: per input point i (a vertex, or a point inside a triangle), ρ_i = its signed
// distance d_i to the union, weight a_i (the area it stands for), linearised on its nearest
// primitive at the nearest interpolated sphere: d = |p − Σ λ_k c_k| − Σ λ_k r_k, so
// ∂d/∂c_k = −λ_k u, ∂d/∂r_k = −λ_k (u = (p − core) / |p − core|). Fills one residual per point
// of `which` (every point if null), in parallel, each written by one thread. `hint` (per point,
// or empty) is where each search starts: the nearest primitive before the spheres moved.
void input_residuals(const SphereMesh& sphere_mesh, const Vertices& points, const Eigen::VectorXd& area,
                     const std::vector<int>& hint, std::vector<Residual>& residuals,
                     const std::vector<int>* which = nullptr) {
  const SphereMeshDistance to_union(sphere_mesh);
  const int n = which ? static_cast<int>(which->size()) : static_cast<int>(points.rows());
  residuals.assign(n, Residual{});
#pragma omp parallel for schedule(dynamic, 256)
  for (int j = 0; j < n; ++j) {
    const int i = which ? (*which)[j] : j;
    if (!(area[i] > 0.0)) continue;
    Residual& residual = residuals[j];
    const Eigen::Vector3d p = points.row(i).transpose();
    const SphereMeshClosest closest = to_union.closest(p, hint.empty() ? -1 : hint[i]);
    residual.primitive = closest.primitive_number;
    residual.value = closest.signed_distance;
    residual.weight = residual.area = area[i];
    residual.cost = area[i] * residual.value * residual.value;
    Eigen::Vector3d direction = p - closest.core_point;
    const double length = direction.norm();
    if (!(length > 0.0)) continue;  // at a core point: no direction to linearise along
    direction /= length;
    residual.count = primitive_spheres(sphere_mesh, closest.primitive, residual.sphere);
    core_weights(sphere_mesh, residual.count, residual.sphere, closest.core_point, residual.lambda);
    residual.jacobian << -direction, -1.0;
  }
}

// The union → input term's settings, in the input's units.
struct SurfaceTerm {
  double weight = 0.0;     // β; 0 = no term
  double scale = 0.0;      // σ of the robust loss
  double tolerance = 0.0;  // a sample deeper than this inside the union is covered
  int resolution = 2;      // q of surface_samples
};

// A point of one piece of the union's boundary: x = Σ λ_k (c_k + r_k n) over `count` spheres,
// for the piece's fixed parameters (λ, and the normal n's place on the piece), `area` the
// surface it stands for.
struct SurfaceSample {
  std::array<int, 3> sphere{};
  std::array<double, 3> lambda{};
  int count = 0;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  double area = 0.0;
};

// Samples of the pieces whose union holds the union's boundary: every sphere's surface
// (4q² Fibonacci directions), every edge's lateral cone (q positions × 4q angles), every
// triangle's two tangent faces (q² sub-triangle centroids each). The layout depends on the
// complex and q only (a degenerate piece gives samples of no area), so sample j is the same
// point of the same piece from one evaluation to the next. The caller decides which samples
// are on the boundary.
std::vector<SurfaceSample> surface_samples(const SphereMesh& sphere_mesh,
                                           const std::vector<std::pair<int, int>>& complex_edges, int q) {
  const Spheres& spheres = sphere_mesh.spheres;
  const int sphere_count = static_cast<int>(spheres.rows());
  std::vector<SurfaceSample> samples;
  const double pi = 3.14159265358979323846, golden_angle = pi * (3.0 - std::sqrt(5.0));
  const int sphere_directions = 4 * q * q;
  for (int s = 0; s < sphere_count; ++s) {
    const double r = spheres(s, 3);
    for (int m = 0; m < sphere_directions; ++m) {
      SurfaceSample sample;
      const double z = 1.0 - (2.0 * m + 1.0) / sphere_directions, ring = std::sqrt(std::max(0.0, 1.0 - z * z));
      sample.normal << ring * std::cos(m * golden_angle), ring * std::sin(m * golden_angle), z;
      sample.sphere[0] = s;
      sample.lambda[0] = 1.0;
      sample.count = 1;
      sample.area = 4.0 * pi * r * r / sphere_directions;
      samples.push_back(sample);
    }
  }
  for (const auto& [a, b] : complex_edges) {
    const Eigen::Vector3d c0 = spheres.row(a).head<3>().transpose(), c1 = spheres.row(b).head<3>().transpose();
    const double r0 = spheres(a, 3), r1 = spheres(b, 3), length = (c1 - c0).norm();
    const int positions = q, angles = 4 * q;
    if (!(length > std::abs(r0 - r1)) || !(r0 + r1 > 0.0)) {  // one sphere holds the other, or a segment
      samples.resize(samples.size() + positions * angles);
      continue;
    }
    const Eigen::Vector3d axis = (c1 - c0) / length, across = axis.unitOrthogonal(), third = axis.cross(across);
    const double sine = (r0 - r1) / length, cosine = std::sqrt(1.0 - sine * sine);
    for (int i = 0; i < positions; ++i) {
      const double t = (i + 0.5) / positions, radius = (1.0 - t) * r0 + t * r1;
      for (int j = 0; j < angles; ++j) {
        const double phi = 2.0 * pi * (j + 0.5 * (i % 2)) / angles;
        SurfaceSample sample;
        sample.normal = sine * axis + cosine * (std::cos(phi) * across + std::sin(phi) * third);
        sample.sphere = {a, b, 0};
        sample.lambda = {1.0 - t, t, 0.0};
        sample.count = 2;
        sample.area = 2.0 * pi * radius * length * cosine * cosine / (positions * angles);
        samples.push_back(sample);
      }
    }
  }
  for (Eigen::Index tri = 0; tri < sphere_mesh.triangles.rows(); ++tri) {
    const std::array<int, 3> corner = {sphere_mesh.triangles(tri, 0), sphere_mesh.triangles(tri, 1),
                                       sphere_mesh.triangles(tri, 2)};
    const Slab faces = slab(spheres.row(corner[0]).transpose(), spheres.row(corner[1]).transpose(),
                            spheres.row(corner[2]).transpose());
    if (!faces.has_faces) {  // collinear centres or no common tangent plane: the edges' cones hold it
      samples.resize(samples.size() + 2 * q * q);
      continue;
    }
    for (double side : {1.0, -1.0}) {
      const Eigen::Vector3d normal = faces.in_plane_normal + side * faces.out_of_plane * faces.normal;
      std::array<Eigen::Vector3d, 3> touch;
      for (int k = 0; k < 3; ++k) touch[k] = spheres.row(corner[k]).head<3>().transpose() + spheres(corner[k], 3) * normal;
      const double face_area = 0.5 * (touch[1] - touch[0]).cross(touch[2] - touch[0]).norm();
      const auto add = [&](double u, double v) {
        SurfaceSample sample;
        sample.normal = normal;
        sample.sphere = corner;
        sample.lambda = {1.0 - u - v, u, v};
        sample.count = 3;
        sample.area = face_area / (q * q);
        samples.push_back(sample);
      };
      for (int i = 0; i < q; ++i)
        for (int j = 0; i + j < q; ++j) {
          add((i + 1.0 / 3.0) / q, (j + 1.0 / 3.0) / q);
          if (i + j + 1 < q) add((i + 2.0 / 3.0) / q, (j + 2.0 / 3.0) / q);
        }
    }
  }
  return samples;
}

// The surface sample's point x = Σ λ_k (c_k + r_k n).
Eigen::Vector3d sample_point(const Spheres& spheres, const SurfaceSample& sample) {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (int k = 0; k < sample.count; ++k)
    x += sample.lambda[k] *
         (spheres.row(sample.sphere[k]).head<3>().transpose() + spheres(sample.sphere[k], 3) * sample.normal);
  return x;
}

// The input point nearest to x, the search starting from triangle `hint` (nearest at the last
// evaluation, or -1): its distance bounds the search (if nothing is closer, it is the nearest).
TriangleMeshClosest closest_from(const TriangleMeshDistance& to_input, const Eigen::Vector3d& x, int hint) {
  if (hint < 0) return to_input.closest(x);
  const TriangleMesh& input = to_input.mesh();
  const auto corner = [&](int k) -> Eigen::Vector3d { return input.vertices.row(input.triangles(hint, k)).transpose(); };
  const Eigen::Vector3d on_hint = closest_point_on_triangle(x, corner(0), corner(1), corner(2));
  const TriangleMeshClosest nearest = to_input.closest(x, (on_hint - x).norm());
  return nearest.triangle >= 0 ? nearest : TriangleMeshClosest{(on_hint - x).norm(), on_hint, hint};
}

// Union → input: per sample of the union's boundary (surface_samples, dropping those deeper
// than `tolerance` inside another primitive), ρ = its distance e to the input, with the robust
// cost β·area·σ²·log(1 + e²/σ²) (≈ β·area·e² for e ≪ σ, bounded growth for far points such as
// the walls of a hollow shell, which only a flood fill could tell from an open crevice) and its
// iteratively reweighted weight β·area / (1 + e²/σ²). x moves with the spheres as
// Σ λ_k (c_k + r_k n) with n held (its normal velocity is exact: n·δc(λ) + δr(λ)), so
// ∂e/∂c_k = λ_k u, ∂e/∂r_k = λ_k u·n, u = (x − y) / e, y the nearest input point.
void surface_residuals(const SphereMesh& sphere_mesh, const TriangleMeshDistance& to_input,
                       const std::vector<Eigen::Vector3d>& input_normals,
                       const std::vector<std::pair<int, int>>& complex_edges, const SurfaceTerm& term,
                       const std::vector<Residual>& previous, std::vector<Residual>& residuals) {
  residuals.clear();
  if (!(term.weight > 0.0)) return;
  const SphereMeshDistance to_union(sphere_mesh);
  const std::vector<SurfaceSample> samples = surface_samples(sphere_mesh, complex_edges, term.resolution);
  const int count = static_cast<int>(samples.size());
  const bool hinted = static_cast<int>(previous.size()) == count;
  residuals.assign(count, Residual{});
  const Spheres& spheres = sphere_mesh.spheres;
#pragma omp parallel for schedule(dynamic, 256)
  for (int i = 0; i < count; ++i) {
    const SurfaceSample& sample = samples[i];
    if (!(sample.area > 0.0)) continue;
    const Eigen::Vector3d x = sample_point(spheres, sample);
    if (to_union.signed_distance(x, -term.tolerance) < -term.tolerance) continue;  // covered
    const TriangleMeshClosest nearest = closest_from(to_input, x, hinted ? previous[i].primitive : -1);
    const double e = nearest.distance, ratio = e * e / (term.scale * term.scale);
    const Eigen::Vector3d u = e > 0.0 ? Eigen::Vector3d((x - nearest.closest_point) / e) : Eigen::Vector3d::Zero();
    // An inner wall (a hollow shell's, a crevice's): the sample is on one side of the input
    // (u·N, N its nearest triangle's normal; on a face u = ±N) and the union's boundary faces
    // the other way (u·n). At an edge or a corner of the input, u·N has the same sign for
    // every triangle there that the point is nearest to, so the test does not depend on
    // which one the search returns.
    if (nearest.triangle >= 0 && u.dot(sample.normal) * u.dot(input_normals[nearest.triangle]) < 0.0) continue;
    Residual& residual = residuals[i];
    residual.primitive = nearest.triangle;
    residual.value = e;
    residual.weight = term.weight * sample.area / (1.0 + ratio);
    residual.cost = term.weight * sample.area * term.scale * term.scale * std::log1p(ratio);
    if (!(e > 0.0)) continue;
    residual.count = sample.count;
    residual.sphere = sample.sphere;
    residual.lambda = sample.lambda;
    residual.jacobian << u, u.dot(sample.normal);
  }
}

// A sphere-mesh's surface as the measure sees it (MeasuredUnion at
// LevelRefinementOptions::surface_resolution, by default the measure's), with the distance it was
// built from: which parts of the union are outer boundary and which are enclosed voids depends on
// the grid, and the peak rounds and the judgement must see the parts `spheremesh evaluate` measures.
struct MeasuredSurface {
  MeasuredSurface(const SphereMesh& sphere_mesh, int resolution)
      : to_union(sphere_mesh), surface(to_union, resolution) {}
  MeasuredSurface(const MeasuredSurface&) = delete;  // `surface` refers to `to_union`
  MeasuredSurface& operator=(const MeasuredSurface&) = delete;
  const SphereMeshDistance to_union;
  const MeasuredUnion surface;
};

// Samples of the measured surface for the peak term: the outer boundary mesh's vertices (on the
// exact surface), each as the point Σ λ_k (c_k + r_k n) of its nearest primitive (λ at the
// nearest interpolated sphere, n from that sphere's centre), standing for a third of its
// triangles' area. The spheres then move each sample with the boundary.
std::vector<SurfaceSample> seen_boundary_samples(const MeasuredSurface& measured) {
  const SphereMesh& sphere_mesh = measured.to_union.sphere_mesh();
  const TriangleMesh& outer = measured.surface.outer();
  const int count = static_cast<int>(outer.vertices.rows());
  const Eigen::VectorXd area = vertex_areas(outer);
  std::vector<SurfaceSample> samples(count);
#pragma omp parallel for schedule(dynamic, 256)
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d p = outer.vertices.row(i).transpose();
    const SphereMeshClosest closest = measured.to_union.closest(p);
    const Eigen::Vector3d radial = p - closest.core_point;
    if (!(radial.norm() > 0.0)) continue;  // a sample of no area
    SurfaceSample& sample = samples[i];
    sample.count = primitive_spheres(sphere_mesh, closest.primitive, sample.sphere);
    core_weights(sphere_mesh, sample.count, sample.sphere, closest.core_point, sample.lambda);
    sample.normal = radial.normalized();
    sample.area = area[i];
  }
  return samples;
}

// Points inside the input's triangles for the peak term, which must see the farthest input
// points, not only the vertices: per triangle its centroid, its edges' midpoints and the
// midpoints between the centroid and each corner, each standing for a seventh of its area.
struct TrianglePoints {
  static constexpr int per_triangle = 7;
  Vertices points;
  Eigen::VectorXd area;
  Eigen::Matrix<double, Eigen::Dynamic, 3> corner_distance;  // per point, to its triangle's corners
};

TrianglePoints triangle_points(const TriangleMesh& mesh) {
  const Eigen::Index count = mesh.triangles.rows();
  TrianglePoints result;
  result.points.resize(TrianglePoints::per_triangle * count, 3);
  result.area.resize(TrianglePoints::per_triangle * count);
  result.corner_distance.resize(TrianglePoints::per_triangle * count, 3);
  for (Eigen::Index t = 0; t < count; ++t) {
    const Eigen::RowVector3d a = mesh.vertices.row(mesh.triangles(t, 0)), b = mesh.vertices.row(mesh.triangles(t, 1)),
                             c = mesh.vertices.row(mesh.triangles(t, 2));
    const std::array<Eigen::RowVector3d, TrianglePoints::per_triangle> points = {
        (a + b + c) / 3.0,         (a + b) / 2.0,             (b + c) / 2.0,            (c + a) / 2.0,
        (4.0 * a + b + c) / 6.0, (a + 4.0 * b + c) / 6.0, (a + b + 4.0 * c) / 6.0};
    const double share = 0.5 * (b - a).cross(c - a).norm() / TrianglePoints::per_triangle;
    for (int k = 0; k < TrianglePoints::per_triangle; ++k) {
      const Eigen::Index i = TrianglePoints::per_triangle * t + k;
      result.points.row(i) = points[k];
      result.area[i] = share;
      result.corner_distance.row(i) << (points[k] - a).norm(), (points[k] - b).norm(), (points[k] - c).norm();
    }
  }
  return result;
}

// The largest |ρ| over input points' residuals.
double largest_distance(const std::vector<Residual>& residuals) {
  double largest = 0.0;
  for (const Residual& residual : residuals)
    if (residual.area > 0.0) largest = std::max(largest, std::abs(residual.value));
  return largest;
}

// The peak term of input points: per residual farther than `threshold`, ρ = the excess (with
// the distance's sign and Jacobian), weight `weight` × the area it stands for.
void peak_residuals(const std::vector<Residual>& sources, double threshold, double weight,
                    std::vector<Residual>& peaks) {
  for (const Residual& source : sources) {
    const double excess = std::abs(source.value) - threshold;
    if (!(excess > 0.0) || source.count == 0) continue;
    Residual peak = source;
    peak.value = std::copysign(excess, source.value);
    peak.weight = weight * source.area;
    peak.cost = peak.weight * excess * excess;
    peaks.push_back(peak);
  }
}

// One dense sample of the union's boundary for the peak term, as last evaluated.
struct PeakSample {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();      // where
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  // u, from its nearest input point
  double distance = -1.0;                               // to the input; < 0: not known (covered)
  int triangle = -1;                                    // its nearest input triangle
};

// Union → input, for the peak term: per sample of seen_boundary_samples farther than
// `threshold` from the input, ρ = the excess, weight `weight` × its area, linearised as in
// surface_residuals. A sample is searched only if the bound from its last evaluation
// (distance + how far it moved, the distance being 1-Lipschitz) could pass the threshold;
// otherwise its last state is carried, which keeps the bound valid. In parallel, each state
// written by one thread; `peaks` appended in sample order.
void peak_surface_residuals(const SphereMesh& sphere_mesh, const TriangleMeshDistance& to_input,
                            const std::vector<SurfaceSample>& samples, double tolerance, double threshold, double weight,
                            const std::vector<PeakSample>& previous, std::vector<PeakSample>& state,
                            std::vector<Residual>& peaks) {
  const SphereMeshDistance to_union(sphere_mesh);
  const int count = static_cast<int>(samples.size());
  const bool known = static_cast<int>(previous.size()) == count;
  state.assign(count, PeakSample{});
#pragma omp parallel for schedule(dynamic, 512)
  for (int i = 0; i < count; ++i) {
    if (!(samples[i].area > 0.0)) continue;
    const Eigen::Vector3d x = sample_point(sphere_mesh.spheres, samples[i]);
    if (known && previous[i].distance >= 0.0 && previous[i].distance + (x - previous[i].point).norm() <= threshold) {
      state[i] = previous[i];
      continue;
    }
    state[i].point = x;
    if (to_union.signed_distance(x, -tolerance) < -tolerance) continue;  // covered
    const TriangleMeshClosest nearest = closest_from(to_input, x, known ? previous[i].triangle : -1);
    state[i].distance = nearest.distance;
    state[i].triangle = nearest.triangle;
    if (nearest.distance > 0.0) state[i].direction = (x - nearest.closest_point) / nearest.distance;
  }
  for (int i = 0; i < count; ++i) {
    const double excess = state[i].distance - threshold;
    if (!(excess > 0.0)) continue;  // a carried state is within the threshold
    const SurfaceSample& sample = samples[i];
    Residual peak;
    peak.count = sample.count;
    peak.sphere = sample.sphere;
    peak.lambda = sample.lambda;
    peak.value = excess;
    peak.weight = weight * sample.area;
    peak.cost = peak.weight * excess * excess;
    peak.jacobian << state[i].direction, state[i].direction.dot(sample.normal);
    peaks.push_back(peak);
  }
}

// Which 4×4 blocks of the normal matrix can be non-zero: (s, s) and (s, t) for spheres s < t
// sharing a wire edge or a triangle. Compressed rows: row s lists s, then its t > s, sorted.
struct BlockPattern {
  std::vector<int> row_start, column;

  int block(int s, int t) const {  // s <= t, (s, t) in the pattern
    const auto first = column.begin() + row_start[s], last = column.begin() + row_start[s + 1];
    return static_cast<int>(std::lower_bound(first, last, t) - column.begin());
  }
};

BlockPattern block_pattern(const SphereMesh& sphere_mesh) {
  const int sphere_count = static_cast<int>(sphere_mesh.spheres.rows());
  std::vector<std::vector<int>> neighbours(sphere_count);
  const auto link = [&](int a, int b) { neighbours[std::min(a, b)].push_back(std::max(a, b)); };
  for (Eigen::Index e = 0; e < sphere_mesh.edges.rows(); ++e) link(sphere_mesh.edges(e, 0), sphere_mesh.edges(e, 1));
  for (Eigen::Index t = 0; t < sphere_mesh.triangles.rows(); ++t)
    for (int k = 0; k < 3; ++k) link(sphere_mesh.triangles(t, k), sphere_mesh.triangles(t, (k + 1) % 3));
  BlockPattern pattern;
  pattern.row_start.push_back(0);
  for (int s = 0; s < sphere_count; ++s) {
    std::vector<int>& row = neighbours[s];
    row.push_back(s);
    std::sort(row.begin(), row.end());
    row.erase(std::unique(row.begin(), row.end()), row.end());
    pattern.column.insert(pattern.column.end(), row.begin(), row.end());
    pattern.row_start.push_back(static_cast<int>(pattern.column.size()));
  }
  return pattern;
}

// Gauss-Newton normal equations J^T W J and gradient J^T W ρ (the objective's half gradient),
// summed in residual order (deterministic). `blocks` is indexed as the pattern.
void accumulate_normal_equations(const BlockPattern& pattern, const std::vector<Residual>& residuals,
                                 std::vector<Eigen::Matrix4d>& blocks, Eigen::VectorXd& gradient) {
  for (const Residual& residual : residuals) {
    if (residual.count == 0) continue;
    const Eigen::Matrix4d outer = residual.weight * residual.jacobian * residual.jacobian.transpose();
    const Eigen::Vector4d along = residual.weight * residual.value * residual.jacobian;
    for (int k = 0; k < residual.count; ++k) {
      const int s = residual.sphere[k];
      gradient.segment<4>(4 * s) += residual.lambda[k] * along;
      for (int l = 0; l < residual.count; ++l) {
        const int t = residual.sphere[l];
        if (t < s) continue;
        blocks[pattern.block(s, t)] += (residual.lambda[k] * residual.lambda[l]) * outer;
      }
    }
  }
}

// The lower triangle of the normal matrix (4 #S square), with `diagonal_extra` added to its
// diagonal. Every pattern entry is stored (zeros too), so the sparsity pattern is the same at
// every call and one symbolic analysis serves all factorisations.
Eigen::SparseMatrix<double> lower_normal_matrix(const BlockPattern& pattern, const std::vector<Eigen::Matrix4d>& blocks,
                                                const Eigen::VectorXd& diagonal_extra) {
  const int sphere_count = static_cast<int>(pattern.row_start.size()) - 1;
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(16 * pattern.column.size());
  for (int s = 0; s < sphere_count; ++s) {
    for (int b = pattern.row_start[s]; b < pattern.row_start[s + 1]; ++b) {
      const int t = pattern.column[b];
      for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col) {
          if (t == s && row < col) continue;
          double value = blocks[b](row, col);
          if (t == s && row == col) value += diagonal_extra[4 * s + row];
          entries.emplace_back(4 * t + row, 4 * s + col, value);
        }
    }
  }
  Eigen::SparseMatrix<double> matrix(4 * sphere_count, 4 * sphere_count);
  matrix.setFromTriplets(entries.begin(), entries.end());
  return matrix;
}

// Per input vertex its barycentric area; per sphere its region's area, its radius bound
// (radius_bound_factor times the region's directional width over its vertices, never below the
// radius the decimation gave) and its move bound (move_bound_factor times the larger of that
// width and that radius).
struct RegionMeasures {
  Eigen::VectorXd vertex_area, region_area, radius_bound;
  Eigen::VectorXd move_bound;  // how far the centre may go from the decimation's
};

RegionMeasures region_measures(const TriangleMesh& mesh, const std::vector<int>& vertex_sphere,
                               const SphereMesh& sphere_mesh, const LevelRefinementOptions& options) {
  const Eigen::Index n = mesh.vertices.rows();
  const int sphere_count = static_cast<int>(sphere_mesh.spheres.rows());
  RegionMeasures measures;
  const Eigen::VectorXd& area = measures.vertex_area = vertex_areas(mesh);
  measures.region_area = Eigen::VectorXd::Zero(sphere_count);
  WidthProjections projections;
  width_projections(mesh.vertices, projections);
  std::vector<WidthIntervals> widths(sphere_count, WidthIntervals::empty());
  for (Eigen::Index i = 0; i < n; ++i) {
    widths[vertex_sphere[i]].include(projections[i]);
    measures.region_area[vertex_sphere[i]] += area[i];
  }
  measures.radius_bound.resize(sphere_count);
  measures.move_bound.resize(sphere_count);
  for (int s = 0; s < sphere_count; ++s) {
    const double width = measures.region_area[s] > 0.0 ? widths[s].width() : 0.0;
    const double radius = sphere_mesh.spheres(s, 3);
    measures.radius_bound[s] = std::max(radius, options.radius_bound_factor * width);
    measures.move_bound[s] = options.move_bound_factor * std::max(radius, width);
  }
  return measures;
}

// Unit normal per input triangle (zero for a triangle of no area).
std::vector<Eigen::Vector3d> triangle_normals(const TriangleMesh& mesh) {
  std::vector<Eigen::Vector3d> normals(mesh.triangles.rows());
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(t, 0)), b = mesh.vertices.row(mesh.triangles(t, 1)),
                          c = mesh.vertices.row(mesh.triangles(t, 2));
    normals[t] = (b - a).cross(c - a).normalized();
  }
  return normals;
}

// The union → input term's settings for this sphere-mesh and input: a sampling density giving
// about kSurfaceSampleBudget samples (q from 1 to 4), lengths scaled by the input's diagonal.
SurfaceTerm surface_term(const LevelRefinementOptions& options, const TriangleMesh& mesh, const SphereMesh& sphere_mesh,
                         std::size_t complex_edge_count) {
  const double diagonal = bounding_box_diagonal(mesh.vertices);
  SurfaceTerm term;
  term.weight = options.surface_weight;
  term.scale = options.surface_scale * diagonal;
  term.tolerance = 1e-7 * diagonal;
  const double per_q2 = 4.0 * sphere_mesh.spheres.rows() + 4.0 * complex_edge_count + 2.0 * sphere_mesh.triangles.rows();
  term.resolution = std::clamp(static_cast<int>(std::sqrt(kSurfaceSampleBudget / std::max(1.0, per_q2))), 1, 4);
  return term;
}

// The input points the fit's objective sums over: the vertices, each standing for its
// barycentric area, or, past kFitPointBudget vertices, that many area-uniform samples, each
// standing for an equal share of the area. A level has a few hundred unknowns, which a fixed
// number of points determines as well as a million: the fit's cost then stops growing with the
// input, and LastFit::judge still checks every vertex once.
struct InputPoints {
  Vertices points;
  Eigen::VectorXd area;
  bool are_vertices = true;  // point i is vertex i (the peak term's triangle points need it)
};

InputPoints fit_points(const TriangleMesh& mesh, const Eigen::VectorXd& vertex_area) {
  InputPoints fit;
  if (mesh.vertices.rows() <= kFitPointBudget) {
    fit.points = mesh.vertices;
    fit.area = vertex_area;
    return fit;
  }
  fit.are_vertices = false;
  fit.points = sample_surface(mesh, kFitPointBudget);
  fit.area = Eigen::VectorXd::Constant(fit.points.rows(), vertex_area.sum() / std::max<Eigen::Index>(1, fit.points.rows()));
  return fit;
}

// The measure's three figures (spheremesh evaluate), as the fit judges a result: in the input's
// units, the Hausdorff distance (the larger one-sided maximum) and the two area-weighted means,
// with the measure's distances to the measure's surface (MeasuredSurface).
constexpr double kUnbounded = std::numeric_limits<double>::infinity();

struct Judgement {
  double hausdorff = 0.0, mean_input_to_union = 0.0, mean_union_to_input = 0.0;

  bool no_worse_than(const Judgement& other) const {
    return hausdorff <= other.hausdorff && mean_input_to_union <= other.mean_input_to_union &&
           mean_union_to_input <= other.mean_union_to_input;
  }
};

// The largest distance and the area-weighted mean of the distances over a set of points, summed
// in fixed chunks (kChunkSize) so that the figures do not depend on the number of threads.
struct DistanceSummary {
  double largest = 0.0, mean = 0.0;
};

template <class Distance>
DistanceSummary summarise_distances(int count, const Distance& distance_and_area) {
  const int chunks = (count + kChunkSize - 1) / kChunkSize;
  std::vector<double> weighted(chunks, 0.0), weight(chunks, 0.0), largest(chunks, 0.0);
  ParallelExceptions errors;  // MeasuredUnion::distance_from may throw
#pragma omp parallel for schedule(dynamic)
  for (int chunk = 0; chunk < chunks; ++chunk) {
    errors.run([&] {
      for (int i = chunk * kChunkSize; i < std::min(count, (chunk + 1) * kChunkSize); ++i) {
        const auto [distance, area] = distance_and_area(i);
        if (!(area > 0.0)) continue;
        weighted[chunk] += area * distance;
        weight[chunk] += area;
        largest[chunk] = std::max(largest[chunk], distance);
      }
    });
  }
  errors.rethrow();
  DistanceSummary summary;
  double total_weight = 0.0;
  for (int chunk = 0; chunk < chunks; ++chunk) {
    summary.mean += weighted[chunk];
    total_weight += weight[chunk];
    summary.largest = std::max(summary.largest, largest[chunk]);
  }
  summary.mean = total_weight > 0.0 ? summary.mean / total_weight : 0.0;
  return summary;
}

// The last fit of one level, as a sequence of phases over shared state: the first phase on the
// squared and robust terms, the peak rounds, and the judgement that keeps a result no worse
// than the decimation's spheres. See refine_level_spheres for the objective.
class LastFit {
 public:
  LastFit(const TriangleMesh& mesh, const std::vector<int>& vertex_sphere, SphereMesh& sphere_mesh,
          const LevelRefinementOptions& options);

  // Runs every phase; returns the kept spheres' objective (with their round's peak term).
  double run();

 private:
  // What the objective is at one configuration of the spheres, with what the next evaluation
  // starts its searches from.
  struct Evaluation {
    std::vector<Residual> points, surface, peaks;
    std::vector<PeakSample> boundary;       // per sample of peak_.boundary
    std::vector<Residual> triangle_points;  // of the points `triangle_point`, in that order
    std::vector<int> triangle_point;
    double value = 0.0;
  };
  // The peak term (the rounds after the first phase): distances beyond a threshold (a fraction
  // of the largest) pay peak_weight times more, which lowers the maximum (the Hausdorff
  // distance), which the squared and robust terms only trade against the means.
  struct PeakTerm {
    bool on = false;
    double threshold = 0.0;
    std::vector<SurfaceSample> boundary;  // the measured surface's samples (seen_boundary_samples)
  };

  static void validate(const TriangleMesh& mesh, const std::vector<int>& vertex_sphere, const SphereMesh& sphere_mesh,
                       const LevelRefinementOptions& options);
  void evaluate(const SphereMesh& spheres, const Evaluation* previous, Evaluation& out) const;
  void evaluate_peak_terms(const SphereMesh& spheres, const Evaluation* previous, Evaluation& out) const;
  double pull_value(const Spheres& spheres) const;
  bool gauss_newton_step();
  bool clamped_trial(const Eigen::VectorXd& step, SphereMesh& trial) const;
  void run_phase();
  void run_peak_rounds();
  double round_start_largest();
  Judgement judge(const MeasuredSurface& measured) const;
  void keep_no_worse_than_decimation(const SphereMesh& after_first_phase);

  const TriangleMesh& mesh_;
  SphereMesh& sphere_mesh_;  // the level's spheres, moved in place
  const LevelRefinementOptions& options_;
  const int sphere_count_;
  const Spheres original_;  // the decimation's spheres
  const RegionMeasures regions_;
  const InputPoints fit_;
  const TrianglePoints inside_;  // between the vertices, when the fit's points are the vertices
  const BlockPattern pattern_;
  std::vector<std::pair<int, int>> complex_edges_;  // the complex's edges (the pattern's off-diagonal blocks)
  SurfaceTerm term_;
  const TriangleMeshDistance to_input_;
  const std::vector<Eigen::Vector3d> input_normals_;
  // The measured surface of the kept round's spheres (each peak round measures the surface anew
  // at its start), for the judgement; and whether that round is the first phase's result.
  std::unique_ptr<const MeasuredSurface> kept_surface_;
  bool kept_first_phase_ = false;

  // The normal equations: the complex never changes, so neither does their pattern, and one
  // symbolic analysis (fill-reducing ordering) serves every factorisation.
  std::vector<Eigen::Matrix4d> blocks_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> solver_;
  bool analysed_ = false;
  double damping_ = 1e-3;

  PeakTerm peak_;
  Evaluation current_, trial_;
};

LastFit::LastFit(const TriangleMesh& mesh, const std::vector<int>& vertex_sphere, SphereMesh& sphere_mesh,
                 const LevelRefinementOptions& options)
    : mesh_((validate(mesh, vertex_sphere, sphere_mesh, options), mesh)),
      sphere_mesh_(sphere_mesh),
      options_(options),
      sphere_count_(static_cast<int>(sphere_mesh.spheres.rows())),
      original_(sphere_mesh.spheres),
      regions_(region_measures(mesh, vertex_sphere, sphere_mesh, options)),
      fit_(fit_points(mesh, regions_.vertex_area)),
      inside_(fit_.are_vertices && options.iterations > 0 ? triangle_points(mesh) : TrianglePoints{}),
      pattern_(block_pattern(sphere_mesh)),
      to_input_(mesh),
      input_normals_(triangle_normals(mesh)),
      blocks_(pattern_.column.size()) {
  for (int s = 0; s < sphere_count_; ++s)
    for (int b = pattern_.row_start[s] + 1; b < pattern_.row_start[s + 1]; ++b)
      complex_edges_.emplace_back(s, pattern_.column[b]);
  term_ = surface_term(options, mesh, sphere_mesh, complex_edges_.size());
}

void LastFit::validate(const TriangleMesh& mesh, const std::vector<int>& vertex_sphere, const SphereMesh& sphere_mesh,
                       const LevelRefinementOptions& options) {
  validate_mesh(mesh);
  validate_sphere_mesh(sphere_mesh);
  const int sphere_count = static_cast<int>(sphere_mesh.spheres.rows());
  if (static_cast<Eigen::Index>(vertex_sphere.size()) != mesh.vertices.rows())
    throw InputError("refine_level_spheres: vertex_sphere must have one entry per mesh vertex");
  for (int s : vertex_sphere)
    if (s < 0 || s >= sphere_count) throw InputError("refine_level_spheres: vertex_sphere out of range");
  check_option(kRefineIterationsRange, options.iterations);
  check_option(kPeakWeightRange, options.peak_weight);
  check_option(kBoundaryResolutionRange, options.surface_resolution);
  const auto non_negative = [](double x) { return x >= 0.0 && std::isfinite(x); };
  if (!non_negative(options.proximity) || !non_negative(options.surface_weight) ||
      !(options.surface_scale > 0.0 && std::isfinite(options.surface_scale)) ||
      !non_negative(options.radius_bound_factor) || !non_negative(options.move_bound_factor) ||
      !(options.peak_threshold > 0.0 && options.peak_threshold <= 1.0))
    throw InputError(
        "refine_level_spheres: proximity, surface_weight, radius_bound_factor and "
        "move_bound_factor must be finite and >= 0, surface_scale finite and > 0, "
        "peak_threshold in (0, 1]");
}

double LastFit::run() {
  evaluate(sphere_mesh_, nullptr, current_);
  if (options_.iterations == 0) return current_.value;
  run_phase();
  const SphereMesh after_first_phase = sphere_mesh_;
  if (options_.peak_weight > 0.0) run_peak_rounds();
  if (options_.no_worse_than_decimation) keep_no_worse_than_decimation(after_first_phase);
  return current_.value;
}

// The pull toward the decimation's spheres: Σ_s proximity · area_s · |s − s_original|².
double LastFit::pull_value(const Spheres& spheres) const {
  double sum = 0.0;
  for (int s = 0; s < sphere_count_; ++s)
    sum += options_.proximity * regions_.region_area[s] * (spheres.row(s) - original_.row(s)).squaredNorm();
  return sum;
}

void LastFit::evaluate(const SphereMesh& spheres, const Evaluation* previous, Evaluation& out) const {
  static const std::vector<Residual> no_residuals;
  std::vector<int> hint;
  if (previous) {
    hint.resize(previous->points.size());
    for (std::size_t i = 0; i < hint.size(); ++i) hint[i] = previous->points[i].primitive;
  }
  input_residuals(spheres, fit_.points, fit_.area, hint, out.points);
  if (term_.weight > 0.0)
    surface_residuals(spheres, to_input_, input_normals_, complex_edges_, term_,
                      previous ? previous->surface : no_residuals, out.surface);
  out.value = cost_sum(out.points) + cost_sum(out.surface) + pull_value(spheres.spheres);
  out.triangle_points.clear();
  out.triangle_point.clear();
  out.peaks.clear();
  if (peak_.on) evaluate_peak_terms(spheres, previous, out);
}

// The peak term over the fit's points, the triangle points that could pass the threshold and
// the seen boundary's samples; added to out.value.
void LastFit::evaluate_peak_terms(const SphereMesh& spheres, const Evaluation* previous, Evaluation& out) const {
  static const std::vector<PeakSample> no_samples;
  // The distance is 1-Lipschitz: no point is farther from the union than a corner of its
  // triangle plus the way to that corner, so only points that could pass the threshold are
  // searched.
  for (Eigen::Index i = 0; i < inside_.points.rows(); ++i) {
    const Eigen::Index t = i / TrianglePoints::per_triangle;
    double bound = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
      const Residual& corner = out.points[mesh_.triangles(t, k)];
      if (corner.area > 0.0) bound = std::min(bound, std::abs(corner.value) + inside_.corner_distance(i, k));
    }
    if (bound > peak_.threshold) out.triangle_point.push_back(static_cast<int>(i));
  }
  std::vector<int> hint(inside_.points.rows(), -1);
  if (previous)
    for (std::size_t j = 0; j < previous->triangle_point.size(); ++j)
      hint[previous->triangle_point[j]] = previous->triangle_points[j].primitive;
  input_residuals(spheres, inside_.points, inside_.area, hint, out.triangle_points, &out.triangle_point);
  for (const std::vector<Residual>* part : {&out.points, &out.triangle_points})
    peak_residuals(*part, peak_.threshold, options_.peak_weight, out.peaks);
  if (term_.weight > 0.0)
    peak_surface_residuals(spheres, to_input_, peak_.boundary, term_.tolerance, peak_.threshold,
                           options_.peak_weight * term_.weight, previous ? previous->boundary : no_samples,
                           out.boundary, out.peaks);
  out.value += cost_sum(out.peaks);
}

// The trial spheres after `step`: every radius clamped to [0, its bound], every centre's move
// from the decimation's to its move bound. False if the step is not finite.
bool LastFit::clamped_trial(const Eigen::VectorXd& step, SphereMesh& trial) const {
  trial = sphere_mesh_;
  for (int s = 0; s < sphere_count_; ++s) {
    for (int c = 0; c < 4; ++c) trial.spheres(s, c) += step[4 * s + c];
    trial.spheres(s, 3) = std::clamp(trial.spheres(s, 3), 0.0, regions_.radius_bound[s]);
    // A step past the move bound ends on it, in the step's direction from the start. The bound
    // grows with the radius: a sphere growing into a thick part may follow its skin.
    const Eigen::RowVector3d move = trial.spheres.row(s).head<3>() - original_.row(s).head<3>();
    const double distance = move.norm();
    const double bound = regions_.move_bound[s] + std::max(0.0, trial.spheres(s, 3) - original_(s, 3));
    if (distance > bound) trial.spheres.row(s).head<3>() = original_.row(s).head<3>() + move * (bound / distance);
  }
  return trial.spheres.allFinite();
}

// One damped Gauss-Newton step on the current objective; false if no try lowered it.
bool LastFit::gauss_newton_step() {
  const int unknowns = 4 * sphere_count_;
  std::fill(blocks_.begin(), blocks_.end(), Eigen::Matrix4d::Zero());
  Eigen::VectorXd gradient = Eigen::VectorXd::Zero(unknowns);
  for (const std::vector<Residual>* part : {&current_.points, &current_.surface, &current_.peaks})
    accumulate_normal_equations(pattern_, *part, blocks_, gradient);
  for (int s = 0; s < sphere_count_; ++s)
    gradient.segment<4>(4 * s) += options_.proximity * regions_.region_area[s] *
                                  (sphere_mesh_.spheres.row(s) - original_.row(s)).transpose();
  Eigen::VectorXd normal_diagonal(unknowns);
  for (int s = 0; s < sphere_count_; ++s) normal_diagonal.segment<4>(4 * s) = blocks_[pattern_.row_start[s]].diagonal();
  const double mean_diagonal = normal_diagonal.sum() / unknowns;

  SphereMesh trial;
  for (int attempt = 0; attempt < 8; ++attempt) {
    Eigen::VectorXd diagonal_extra(unknowns);
    for (int k = 0; k < unknowns; ++k)
      diagonal_extra[k] =
          damping_ * (normal_diagonal[k] + 1e-6 * mean_diagonal) + options_.proximity * regions_.region_area[k / 4];
    const Eigen::SparseMatrix<double> system = lower_normal_matrix(pattern_, blocks_, diagonal_extra);
    if (!analysed_) {
      solver_.analyzePattern(system);
      analysed_ = true;
    }
    solver_.factorize(system);
    Eigen::VectorXd step;
    if (solver_.info() == Eigen::Success) step = solver_.solve(-gradient);
    if (step.size() != unknowns || !clamped_trial(step, trial)) {
      damping_ *= 10.0;
      continue;
    }
    evaluate(trial, &current_, trial_);
    if (trial_.value < current_.value) {
      sphere_mesh_ = std::move(trial);
      std::swap(current_, trial_);
      damping_ = std::max(1e-6, damping_ * 0.3);
      return true;
    }
    damping_ *= 10.0;
  }
  return false;
}

void LastFit::run_phase() {
  damping_ = 1e-3;
  for (int iteration = 0; iteration < options_.iterations; ++iteration)
    if (!gauss_newton_step()) break;
}

// The largest distance at the current spheres, over the fit's points and the seen boundary's
// samples, then over the triangles' points that could exceed it (the Lipschitz bound of
// evaluate_peak_terms). Leaves current_ evaluated with the threshold at that largest.
double LastFit::round_start_largest() {
  current_.boundary.clear();  // every sample is searched
  peak_.threshold = std::numeric_limits<double>::infinity();
  evaluate(sphere_mesh_, &current_, trial_);
  double largest = largest_distance(trial_.points);
  for (const PeakSample& sample : trial_.boundary) largest = std::max(largest, sample.distance);
  peak_.threshold = largest;
  evaluate(sphere_mesh_, &trial_, current_);
  return std::max(largest, largest_distance(current_.triangle_points));
}

// Rounds: measure the largest distance, run a phase on the peak term beyond a fraction of it.
// A phase can raise the largest distance elsewhere, so the result is the round whose spheres
// measured the smallest maximum.
void LastFit::run_peak_rounds() {
  peak_.on = true;
  SphereMesh best = sphere_mesh_;
  Evaluation best_evaluation;
  double best_largest = std::numeric_limits<double>::infinity();
  for (int round = 0;; ++round) {
    // A phase moves the boundary: it is measured anew around the round's spheres.
    auto measured = std::make_unique<const MeasuredSurface>(sphere_mesh_, options_.surface_resolution);
    peak_.boundary = seen_boundary_samples(*measured);
    const double largest = round_start_largest();
    if (!(largest < best_largest)) {
      sphere_mesh_ = std::move(best);
      current_ = std::move(best_evaluation);
      return;
    }
    kept_surface_ = std::move(measured);
    kept_first_phase_ = round == 0;
    best = sphere_mesh_;
    best_largest = largest;
    peak_.threshold = options_.peak_threshold * largest;
    evaluate(sphere_mesh_, &current_, trial_);  // the objective with the peak term
    std::swap(current_, trial_);
    best_evaluation = current_;
    if (round == kPeakRounds) return;
    run_phase();
  }
}

// The three figures at `spheres`: input → union at every vertex of the input (and, where the
// fit's points are the vertices, the triangles' points that could exceed their maximum), union
// → input at every vertex of the outer boundary mesh (on the exact surface), each standing for a
// third of its triangles' area.
Judgement LastFit::judge(const MeasuredSurface& measured) const {
  const MeasuredUnion& surface = measured.surface;
  // A union without volume (radius-0 spheres) has no boundary to measure, and the measure refuses
  // it: its figures count as unbounded, so that any fit with volume may replace it.
  if (surface.outer().triangles.rows() == 0) return Judgement{kUnbounded, kUnbounded, kUnbounded};
  const auto distance_at = [&](const auto& point) { return surface.distance_from(Eigen::Vector3d(point.transpose())); };
  const int vertex_count = static_cast<int>(mesh_.vertices.rows());
  Eigen::VectorXd vertex_distance(vertex_count);
  const Eigen::VectorXd& vertex_area = regions_.vertex_area;
  const DistanceSummary input = summarise_distances(vertex_count, [&](int i) {
    vertex_distance[i] = distance_at(mesh_.vertices.row(i));
    return std::pair{vertex_distance[i], vertex_area[i]};
  });
  // Sampled fits: their points too (the vertices alone can miss a maximum inside a large
  // triangle); else the triangles' points where the corners' distances plus the way to them
  // allow more than the vertices' maximum.
  const DistanceSummary fit = summarise_distances(fit_.are_vertices ? 0 : static_cast<int>(fit_.points.rows()),
                                                  [&](int i) { return std::pair{distance_at(fit_.points.row(i)), 1.0}; });
  const DistanceSummary inside = summarise_distances(static_cast<int>(inside_.points.rows()), [&](int i) {
    const Eigen::Index t = i / TrianglePoints::per_triangle;
    double bound = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) bound = std::min(bound, vertex_distance[mesh_.triangles(t, k)] + inside_.corner_distance(i, k));
    return std::pair{bound > input.largest ? distance_at(inside_.points.row(i)) : 0.0, 1.0};
  });
  const TriangleMesh& outer = surface.outer();
  const Eigen::VectorXd outer_area = vertex_areas(outer);
  const DistanceSummary boundary = summarise_distances(static_cast<int>(outer.vertices.rows()), [&](int i) {
    return std::pair{to_input_.closest(outer.vertices.row(i).transpose()).distance, outer_area[i]};
  });
  return Judgement{std::max({input.largest, fit.largest, inside.largest, boundary.largest}), input.mean, boundary.mean};
}

// Checks the fit's result once on everything, as the measure does, against the decimation's
// spheres: kept if no worse on any of the three figures, else the first phase's result if that
// is no worse, else the decimation's spheres. One measured surface at a time.
void LastFit::keep_no_worse_than_decimation(const SphereMesh& after_first_phase) {
  SphereMesh decimation = sphere_mesh_;
  decimation.spheres = original_;
  const Judgement result = kept_surface_ ? judge(*kept_surface_)  // else no peak rounds ran
                                         : judge(MeasuredSurface(sphere_mesh_, options_.surface_resolution));
  kept_surface_.reset();
  const Judgement reference = judge(MeasuredSurface(decimation, options_.surface_resolution));
  if (result.no_worse_than(reference)) return;
  peak_.on = false;
  if (options_.peak_weight > 0.0 && !kept_first_phase_ &&
      judge(MeasuredSurface(after_first_phase, options_.surface_resolution)).no_worse_than(reference))
    sphere_mesh_ = after_first_phase;
  else
    sphere_mesh_ = std::move(decimation);
  evaluate(sphere_mesh_, nullptr, current_);
}

}  // namespace

double refine_level_spheres(const TriangleMesh& mesh, const std::vector<int>& vertex_sphere,
                            SphereMesh& sphere_mesh, const LevelRefinementOptions& options) {
  return LastFit(mesh, vertex_sphere, sphere_mesh, options).run();
}

}  // namespace spheremesh
