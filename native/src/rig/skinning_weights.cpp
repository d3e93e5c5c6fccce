#include "spheremesh/skinning_weights.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include <Eigen/Geometry>

#include "core/parallel_exceptions.h"
#include "measure/sphere_mesh_distance.h"
#include "rig/supernodal_cholesky.h"
#include "spheremesh/errors.h"
#include "spheremesh/option_limits.h"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace spheremesh {

struct SkinningSolver::Factorization {
  explicit Factorization(const Eigen::SparseMatrix<double>& system) : cholesky(system) {
    const int* permutation = cholesky.permutation();
    permuted_row.resize(cholesky.size());
    for (Eigen::Index k = 0; k < cholesky.size(); ++k) permuted_row[permutation[k]] = static_cast<int>(k);
  }
  SupernodalCholesky cholesky;
  std::vector<int> permuted_row;  // per vertex, its row in the factor's ordering
};

namespace {

// Columns solved together, at most: wide enough for the supernodal solve's dense kernels to
// run near their peak, narrow enough to keep the #V x block buffers small and each block's
// regions close together (see solve_order).
constexpr int kMaxSolveBlock = 32;

int worker_count() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

// Primitives incident to each sphere, as offsets + data (CSR): wire edges and triangles only.
struct SphereIncidence {
  std::vector<int> offsets;     // #S + 1
  std::vector<int> primitives;  // control primitive ids
};

SphereIncidence sphere_incidence(const SphereMesh& sphere_mesh) {
  const int sphere_count = static_cast<int>(sphere_mesh.spheres.rows());
  const int edge_count = static_cast<int>(sphere_mesh.edges.rows());
  const int first_edge = sphere_count;
  const int first_triangle = sphere_count + edge_count;
  SphereIncidence incidence;
  incidence.offsets.assign(sphere_count + 1, 0);
  auto for_each_corner = [&](auto&& visit) {
    for (int e = 0; e < edge_count; ++e)
      for (int c = 0; c < 2; ++c) visit(sphere_mesh.edges(e, c), first_edge + e);
    for (int t = 0; t < sphere_mesh.triangles.rows(); ++t)
      for (int c = 0; c < 3; ++c) visit(sphere_mesh.triangles(t, c), first_triangle + t);
  };
  for_each_corner([&](int sphere, int) { ++incidence.offsets[sphere + 1]; });
  for (int s = 0; s < sphere_count; ++s) incidence.offsets[s + 1] += incidence.offsets[s];
  incidence.primitives.resize(incidence.offsets.back());
  std::vector<int> fill(incidence.offsets.begin(), incidence.offsets.end() - 1);
  for_each_corner([&](int sphere, int primitive) { incidence.primitives[fill[sphere]++] = primitive; });
  return incidence;
}

void check_level(const SphereMeshLevel& level, Eigen::Index vertex_count) {
  if (static_cast<Eigen::Index>(level.vertex_sphere.size()) != vertex_count) {
    throw InputError("skinning: the level assigns " + std::to_string(level.vertex_sphere.size()) +
                     " vertices but the mesh has " + std::to_string(vertex_count));
  }
  const int sphere_count = static_cast<int>(level.sphere_mesh.spheres.rows());
  for (int s : level.vertex_sphere) {
    if (s < 0 || s >= sphere_count)
      throw InputError("skinning: a vertex's sphere index " + std::to_string(s) +
                       " is outside the level's " + std::to_string(sphere_count) + " spheres");
  }
  validate_sphere_mesh(level.sphere_mesh);
}

// Signed distance from x to control primitive j's exact geometry (docs/design.md), negative inside.
double primitive_distance(const SphereMesh& sphere_mesh, int primitive, const Eigen::Vector3d& x) {
  const int sphere_count = static_cast<int>(sphere_mesh.spheres.rows());
  const int edge_count = static_cast<int>(sphere_mesh.edges.rows());
  const auto sphere = [&](int s) -> Eigen::Vector4d { return sphere_mesh.spheres.row(s).transpose(); };
  if (primitive < sphere_count) return distance_to_sphere(x, sphere(primitive)).signed_distance;
  if (primitive < sphere_count + edge_count) {
    const auto edge = sphere_mesh.edges.row(primitive - sphere_count);
    return distance_to_round_cone(x, sphere(edge[0]), sphere(edge[1])).signed_distance;
  }
  const auto triangle = sphere_mesh.triangles.row(primitive - sphere_count - edge_count);
  return distance_to_slab(x, sphere(triangle[0]), sphere(triangle[1]), sphere(triangle[2]))
      .signed_distance;
}

// lambda M of the solver's system, lambda = 1 / (spread * bbd)^2, once mesh and spread are checked.
Eigen::VectorXd screened_mass(const TriangleMesh& mesh, double spread) {
  validate_mesh(mesh);
  if (mesh.triangles.rows() == 0) throw InputError("skinning: the mesh has no triangles");
  check_option(kSpreadRange, spread);
  const double diagonal = bounding_box_diagonal(mesh.vertices);
  const double diffusion_length = spread * diagonal;
  const double lambda = 1.0 / (diffusion_length * diffusion_length);
  Eigen::VectorXd mass = lambda * lumped_mass(mesh);
  // A mesh of one point makes lambda infinite; squared lengths of a huge one overflow.
  if (!mass.allFinite()) {
    std::ostringstream message;
    message << "skinning: the mesh is too small or too large for double precision "
               "(bounding-box diagonal " << diagonal << ")";
    throw InputError(message.str());
  }
  return mass;
}

// Keeps each row's `k` largest weights, sorted, in row-major buffers (rows: vertices in the
// factor's ordering). Equal weights rank by primitive index, so the result does not depend
// on the order of the offers.
struct StrongestInfluences {
  int k;
  SkinningWeights kept;

  StrongestInfluences(Eigen::Index row_count, int k_) : k(k_) {
    kept.primitives.setConstant(row_count, k, -1);
    kept.weights.setZero(row_count, k);
  }
  void offer(Eigen::Index row, int primitive, double weight) {
    int* primitives = kept.primitives.row(row).data();
    double* weights = kept.weights.row(row).data();
    const auto ranks_before = [&](int slot) {
      return weight > weights[slot] || (weight == weights[slot] && primitive < primitives[slot]);
    };
    // Most offers lose to the weakest kept one: test that first. Zero and negative weights
    // never enter (an empty slot holds weight 0, index -1).
    if (weight < weights[k - 1] || !(weight > 0.0) || !ranks_before(k - 1)) return;
    int slot = k - 1;
    for (; slot > 0 && ranks_before(slot - 1); --slot) {
      weights[slot] = weights[slot - 1];
      primitives[slot] = primitives[slot - 1];
    }
    weights[slot] = weight;
    primitives[slot] = primitive;
  }
  // Rows back in vertex order, each renormalised (sum > 0: a vertex's full weights sum to 1).
  SkinningWeights renormalised_by_vertex(const std::vector<int>& permuted_row) const {
    SkinningWeights by_vertex;
    by_vertex.primitives.resize(kept.primitives.rows(), k);
    by_vertex.weights.resize(kept.weights.rows(), k);
    for (Eigen::Index i = 0; i < by_vertex.weights.rows(); ++i) {
      const int row = permuted_row[i];
      by_vertex.primitives.row(i) = kept.primitives.row(row);
      by_vertex.weights.row(i) = kept.weights.row(row) / kept.weights.row(row).sum();
    }
    return by_vertex;
  }
};

// The primitives worth a solve, in an order whose consecutive runs (the solve's blocks) have
// regions close together. A primitive closest to no vertex has an all-zero right side, hence weight 0
// everywhere, and is left out. The others are sorted by the mean factor-ordering row of their
// region: nested dissection numbers compact patches contiguously, so a block's regions share
// few supernodes and the forward solve skips most of the rest.
std::vector<int> solve_order(const std::vector<int>& closest, const std::vector<int>& permuted_row,
                             int primitive_count) {
  std::vector<double> row_sum(primitive_count, 0.0);
  std::vector<int> region_size(primitive_count, 0);
  for (size_t i = 0; i < closest.size(); ++i) {
    row_sum[closest[i]] += permuted_row[i];
    ++region_size[closest[i]];
  }
  std::vector<int> order;
  for (int j = 0; j < primitive_count; ++j)
    if (region_size[j] > 0) order.push_back(j);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return row_sum[a] / region_size[a] < row_sum[b] / region_size[b];
  });
  return order;
}

}  // namespace

int control_primitive_count(const SphereMesh& sphere_mesh) {
  return static_cast<int>(sphere_mesh.spheres.rows() + sphere_mesh.edges.rows() +
                          sphere_mesh.triangles.rows());
}

std::vector<int> closest_control_primitives(const Vertices& vertices,
                                            const SphereMeshLevel& level) {
  check_level(level, vertices.rows());
  const SphereMesh& sphere_mesh = level.sphere_mesh;
  const SphereIncidence incidence = sphere_incidence(sphere_mesh);
  const double tie = 1e-9 * bounding_box_diagonal(vertices);
  std::vector<int> closest(vertices.rows());
#pragma omp parallel for schedule(static)
  for (Eigen::Index i = 0; i < vertices.rows(); ++i) {
    const Eigen::Vector3d x = vertices.row(i).transpose();
    const int sphere = level.vertex_sphere[i];
    int best = sphere;
    double best_distance = primitive_distance(sphere_mesh, sphere, x);
    // Incident primitives come edges first, then triangles; a rival must be closer by more
    // than round-off, so that near-ties resolve the same way at every scale.
    for (int a = incidence.offsets[sphere]; a < incidence.offsets[sphere + 1]; ++a) {
      const int primitive = incidence.primitives[a];
      const double distance = primitive_distance(sphere_mesh, primitive, x);
      if (distance < best_distance - tie) {
        best = primitive;
        best_distance = distance;
      }
    }
    closest[i] = best;
  }
  return closest;
}

Eigen::SparseMatrix<double> cotangent_laplacian(const TriangleMesh& mesh) {
  const Eigen::Index n = mesh.vertices.rows();
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(12 * mesh.triangles.rows());
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    const auto corners = mesh.triangles.row(t);
    for (int c = 0; c < 3; ++c) {
      // The angle at corner c weighs the opposite edge (i, j).
      const int o = corners[c], i = corners[(c + 1) % 3], j = corners[(c + 2) % 3];
      const Eigen::Vector3d a = mesh.vertices.row(i) - mesh.vertices.row(o);
      const Eigen::Vector3d b = mesh.vertices.row(j) - mesh.vertices.row(o);
      const double sine = a.cross(b).norm();
      // A sliver's cotangent is unbounded and carries no area: leave the triangle out.
      if (!(sine > 1e-12 * a.norm() * b.norm())) continue;
      const double half_cot = 0.5 * a.dot(b) / sine;
      entries.emplace_back(i, j, -half_cot);
      entries.emplace_back(j, i, -half_cot);
      entries.emplace_back(i, i, half_cot);
      entries.emplace_back(j, j, half_cot);
    }
  }
  Eigen::SparseMatrix<double> laplacian(n, n);
  laplacian.setFromTriplets(entries.begin(), entries.end());
  return laplacian;
}

Eigen::VectorXd lumped_mass(const TriangleMesh& mesh) {
  const Eigen::VectorXd mass = vertex_areas(mesh);
  // Floor relative to the mean so that isolated or zero-area vertices keep the system definite;
  // a mesh with no area at all (a line) takes the square of its extent instead.
  const double mean = mass.mean(), extent = bounding_box_diagonal(mesh.vertices);
  const double reference = mean > 0 ? mean : extent * extent;
  const double floor = 1e-8 * std::max(reference, std::numeric_limits<double>::min());
  return mass.cwiseMax(floor);
}

SkinningSolver::SkinningSolver(const TriangleMesh& mesh, double spread)
    : spread_(spread) {
  mass_ = screened_mass(mesh, spread);
  Eigen::SparseMatrix<double> system = cotangent_laplacian(mesh);
  // Added as a diagonal matrix, which inserts the diagonal entries L lacks (vertices of no
  // triangle, or of slivers only); writing through system.diagonal() would write outside L.
  system += mass_.asDiagonal();
  factorization_ = std::make_unique<Factorization>(system);
}

SkinningSolver::~SkinningSolver() = default;
SkinningSolver::SkinningSolver(SkinningSolver&&) noexcept = default;
SkinningSolver& SkinningSolver::operator=(SkinningSolver&&) noexcept = default;

Eigen::MatrixXd SkinningSolver::solve_indicators(const std::vector<int>& closest_primitive,
                                                 int primitive_count) const {
  const Eigen::Index n = vertex_count();
  if (static_cast<Eigen::Index>(closest_primitive.size()) != n)
    throw InputError("skinning: expected one primitive per vertex (" + std::to_string(n) +
                     "), got " + std::to_string(closest_primitive.size()));
  if (primitive_count < 0)
    throw InputError("skinning: primitive_count must be >= 0, got " +
                     std::to_string(primitive_count));
  RowMajorBlock right_side = RowMajorBlock::Zero(n, primitive_count);
  for (Eigen::Index i = 0; i < n; ++i) {
    const int j = closest_primitive[i];
    if (j < 0 || j >= primitive_count)
      throw InputError("skinning: primitive index " + std::to_string(j) + " out of range");
    right_side(i, j) = mass_[i];
  }
  RowMajorBlock work;
  factorization_->cholesky.solve_in_place(right_side, work);
  return right_side;
}

SkinningWeights SkinningSolver::weights(const SphereMeshLevel& level, const Vertices& vertices,
                                        int max_influences) const {
  const Eigen::Index n = vertex_count();
  if (vertices.rows() != n)
    throw InputError("skinning: expected " + std::to_string(n) + " vertices, got " +
                     std::to_string(vertices.rows()));
  if (max_influences < 0) throw InputError("skinning: max_influences must be >= 0");
  const std::vector<int> closest = closest_control_primitives(vertices, level);
  const int primitive_count = control_primitive_count(level.sphere_mesh);
  const int k = max_influences == 0 ? primitive_count : std::min(max_influences, primitive_count);

  const std::vector<int>& permuted_row = factorization_->permuted_row;
  const std::vector<int> order = solve_order(closest, permuted_row, primitive_count);
  const int solved = static_cast<int>(order.size());
  // Rounds of one block per worker: each solves its block, then all offer the round's
  // columns to the top-k, split by rows. Offers rank independently of their order, so the
  // result is the same for any number of workers. Blocks are sized so that every round is
  // full (145 primitives on 2 workers: 6 blocks of 25, not 5 of 32 with one worker idle).
  const int workers = std::max(1, std::min(worker_count(), solved));
  const int rounds = (solved + workers * kMaxSolveBlock - 1) / (workers * kMaxSolveBlock);
  const int block_width = std::max(1, (solved + rounds * workers - 1) / std::max(1, rounds * workers));
  const int block_count = (solved + block_width - 1) / block_width;
  std::vector<int> block_of(primitive_count, -1);
  std::vector<int> column_of(primitive_count, -1);
  for (int a = 0; a < solved; ++a) {
    block_of[order[a]] = a / block_width;
    column_of[order[a]] = a % block_width;
  }
  std::vector<RowMajorBlock> blocks(workers);
  std::vector<SupernodalCholesky::Scratch> scratch(workers);
  StrongestInfluences strongest(n, k);
  // A block's right side and the solve's scratch are allocated in the region: a failure is
  // kept and rethrown after it, and the work left is skipped.
  ParallelExceptions errors;
#pragma omp parallel num_threads(workers)
  for (int round_first = 0; round_first < block_count; round_first += workers) {
    const int round_size = std::min(workers, block_count - round_first);
#pragma omp for schedule(static, 1)
    for (int b = 0; b < round_size; ++b) {
      errors.run([&] {
        const int block = round_first + b;
        const int columns = std::min(block_width, solved - block * block_width);
        RowMajorBlock& right_side = blocks[b];
        right_side.setZero(n, columns);
        for (Eigen::Index i = 0; i < n; ++i)
          if (block_of[closest[i]] == block) right_side(permuted_row[i], column_of[closest[i]]) = mass_[i];
        factorization_->cholesky.solve_permuted_in_place(right_side, scratch[b]);
      });
    }
#pragma omp for schedule(static)
    for (Eigen::Index row = 0; row < n; ++row) {
      errors.run([&] {
        for (int b = 0; b < round_size; ++b) {
          const int* primitives = order.data() + (round_first + b) * block_width;
          const double* solution = blocks[b].row(row).data();
          const int columns = static_cast<int>(blocks[b].cols());
          for (int c = 0; c < columns; ++c) strongest.offer(row, primitives[c], solution[c]);
        }
      });
    }
  }
  errors.rethrow();
  return strongest.renormalised_by_vertex(permuted_row);
}

SkinningWeights skinning_weights(const TriangleMesh& mesh, const SphereMeshLevel& level,
                                 int max_influences, double spread) {
  return SkinningSolver(mesh, spread).weights(level, mesh.vertices, max_influences);
}

}  // namespace spheremesh
