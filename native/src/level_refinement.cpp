#include "spheremesh/level_refinement.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "spheremesh/directional_width.h"
#include "spheremesh/errors.h"
#include "spheremesh/sphere_mesh_distance.h"

namespace spheremesh {

namespace {

// Sums over residuals run in parallel over chunks of this many, each chunk summed in order and
// the chunks' sums added in chunk order: the same bits whatever the number of threads.
constexpr int kChunkSize = 1024;

// One residual ρ of the objective Σ weight · ρ², linearised: it depends on `count` spheres (0:
// on none, e.g. a vertex at a core point) through their interpolation weights λ_k, with
// ∂ρ/∂(centre_k, radius_k) = λ_k · jacobian.
struct Residual {
  std::array<int, 3> sphere{};
  std::array<double, 3> lambda{};
  int count = 0;
  Eigen::Vector4d jacobian = Eigen::Vector4d::Zero();
  double value = 0.0, weight = 0.0;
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

// Σ weight · value² over `residuals`, in fixed chunks (see kChunkSize).
double weighted_square_sum(const std::vector<Residual>& residuals) {
  const int count = static_cast<int>(residuals.size());
  const int chunks = (count + kChunkSize - 1) / kChunkSize;
  std::vector<double> chunk_sum(chunks, 0.0);
#pragma omp parallel for schedule(static)
  for (int chunk = 0; chunk < chunks; ++chunk) {
    double sum = 0.0;
    for (int i = chunk * kChunkSize; i < std::min(count, (chunk + 1) * kChunkSize); ++i)
      sum += residuals[i].weight * residuals[i].value * residuals[i].value;
    chunk_sum[chunk] = sum;
  }
  double sum = 0.0;
  for (double s : chunk_sum) sum += s;
  return sum;
}

// Input → union: per vertex i, ρ_i = its signed distance d_i to the union, weight a_i,
// linearised on its nearest primitive at the nearest interpolated sphere:
// d = |p − Σ λ_k c_k| − Σ λ_k r_k, so ∂d/∂c_k = −λ_k u, ∂d/∂r_k = −λ_k (u = (p − core) / |p − core|).
// Fills one residual per vertex (in parallel; each written by one thread). `previous` (the
// same vertices' residuals before the spheres moved, or empty) gives each search its start.
void vertex_residuals(const SphereMesh& sphere_mesh, const Vertices& points, const Eigen::VectorXd& area,
                      const std::vector<Residual>& previous, std::vector<Residual>& residuals) {
  const SphereMeshDistance to_union(sphere_mesh);
  const int n = static_cast<int>(points.rows());
  const bool hinted = static_cast<int>(previous.size()) == n;
  residuals.assign(n, Residual{});
#pragma omp parallel for schedule(dynamic, 256)
  for (int i = 0; i < n; ++i) {
    if (!(area[i] > 0.0)) continue;
    Residual& residual = residuals[i];
    const Eigen::Vector3d p = points.row(i).transpose();
    const SphereMeshClosest closest = to_union.closest(p, hinted ? previous[i].primitive : -1);
    residual.primitive = closest.primitive_number;
    residual.value = closest.signed_distance;
    residual.weight = area[i];
    Eigen::Vector3d direction = p - closest.core_point;
    const double length = direction.norm();
    if (!(length > 0.0)) continue;  // at a core point: no direction to linearise along
    direction /= length;
    residual.count = primitive_spheres(sphere_mesh, closest.primitive, residual.sphere);
    core_weights(sphere_mesh, residual.count, residual.sphere, closest.core_point, residual.lambda);
    residual.jacobian << -direction, -1.0;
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

}  // namespace

double refine_level_spheres(const TriangleMesh& mesh, const std::vector<int>& vertex_sphere,
                            SphereMesh& sphere_mesh, const LevelRefinementOptions& options) {
  validate_mesh(mesh);
  validate_sphere_mesh(sphere_mesh);
  const Eigen::Index n = mesh.vertices.rows();
  const int sphere_count = static_cast<int>(sphere_mesh.spheres.rows());
  if (static_cast<Eigen::Index>(vertex_sphere.size()) != n)
    throw InputError("refine_level_spheres: vertex_sphere must have one entry per mesh vertex");
  for (int s : vertex_sphere)
    if (s < 0 || s >= sphere_count) throw InputError("refine_level_spheres: vertex_sphere out of range");

  // Barycentric vertex areas, region areas and radius bounds (3/4 of the region's width over
  // its vertices, never below the radius the decimation gave).
  Eigen::VectorXd area = Eigen::VectorXd::Zero(n), region_area = Eigen::VectorXd::Zero(sphere_count);
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(t, 0)), b = mesh.vertices.row(mesh.triangles(t, 1)),
                          c = mesh.vertices.row(mesh.triangles(t, 2));
    const double third = (b - a).cross(c - a).norm() / 6.0;
    for (int k = 0; k < 3; ++k) area[mesh.triangles(t, k)] += third;
  }
  std::vector<WidthIntervals> widths(sphere_count, WidthIntervals::empty());
  for (Eigen::Index i = 0; i < n; ++i) {
    std::array<float, kWidthDirectionCount> projections;
    for (int j = 0; j < kWidthDirectionCount; ++j)
      projections[j] = static_cast<float>(mesh.vertices.row(i).dot(width_directions()[j].transpose()));
    widths[vertex_sphere[i]].include(projections);
    region_area[vertex_sphere[i]] += area[i];
  }
  Eigen::VectorXd radius_bound(sphere_count);
  for (int s = 0; s < sphere_count; ++s) {
    const double width = region_area[s] > 0.0 ? widths[s].width() : 0.0;
    radius_bound[s] = std::max(sphere_mesh.spheres(s, 3), kRadiusBoundFactor * width);
  }

  // The complex never changes, so neither does the normal matrix's pattern: one symbolic
  // analysis (fill-reducing ordering) for every factorisation.
  const int unknowns = 4 * sphere_count;
  const BlockPattern pattern = block_pattern(sphere_mesh);
  std::vector<Eigen::Matrix4d> blocks(pattern.column.size());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> solver;
  bool analysed = false;

  std::vector<Residual> residuals, trial_residuals;
  vertex_residuals(sphere_mesh, mesh.vertices, area, {}, residuals);
  double value = weighted_square_sum(residuals), damping = 1e-3;
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    std::fill(blocks.begin(), blocks.end(), Eigen::Matrix4d::Zero());
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(unknowns);
    accumulate_normal_equations(pattern, residuals, blocks, gradient);
    Eigen::VectorXd normal_diagonal(unknowns);
    for (int s = 0; s < sphere_count; ++s) normal_diagonal.segment<4>(4 * s) = blocks[pattern.row_start[s]].diagonal();
    const double mean_diagonal = normal_diagonal.sum() / unknowns;

    bool accepted = false;
    for (int attempt = 0; attempt < 8 && !accepted; ++attempt) {
      Eigen::VectorXd diagonal_extra(unknowns);
      for (int k = 0; k < unknowns; ++k)
        diagonal_extra[k] =
            damping * (normal_diagonal[k] + 1e-6 * mean_diagonal) + options.proximity * region_area[k / 4];
      const Eigen::SparseMatrix<double> system = lower_normal_matrix(pattern, blocks, diagonal_extra);
      if (!analysed) {
        solver.analyzePattern(system);
        analysed = true;
      }
      solver.factorize(system);
      Eigen::VectorXd step;
      if (solver.info() == Eigen::Success) step = solver.solve(-gradient);
      SphereMesh trial = sphere_mesh;
      if (step.size() == unknowns) {
        for (int s = 0; s < sphere_count; ++s) {
          for (int c = 0; c < 4; ++c) trial.spheres(s, c) += step[4 * s + c];
          trial.spheres(s, 3) = std::clamp(trial.spheres(s, 3), 0.0, radius_bound[s]);
        }
      }
      if (step.size() != unknowns || !trial.spheres.allFinite()) {
        damping *= 10.0;
        continue;
      }
      vertex_residuals(trial, mesh.vertices, area, residuals, trial_residuals);
      const double trial_value = weighted_square_sum(trial_residuals);
      if (trial_value < value) {
        sphere_mesh = std::move(trial);
        residuals.swap(trial_residuals);
        value = trial_value;
        damping = std::max(1e-6, damping * 0.3);
        accepted = true;
      } else {
        damping *= 10.0;
      }
    }
    if (!accepted) break;
  }
  return value;
}

}  // namespace spheremesh
