#include "spheremesh/skinning_weights.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Geometry>

#include "spheremesh/errors.h"
#include "spheremesh/sphere_mesh_distance.h"
#include "supernodal_cholesky.h"

namespace spheremesh {

struct SkinningSolver::Factorization {
  explicit Factorization(const Eigen::SparseMatrix<double>& system) : cholesky(system) {}
  SupernodalCholesky cholesky;
};

namespace {

// Columns solved together: wide enough for the supernodal solve's dense kernels to run near
// their peak, narrow enough to keep the #V x block buffers small.
constexpr int kSolveBlock = 32;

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
  const auto check_indices = [&](const auto& simplices, const char* what) {
    if (simplices.size() > 0 && (simplices.minCoeff() < 0 || simplices.maxCoeff() >= sphere_count))
      throw InputError(std::string("skinning: a level ") + what + " indexes a missing sphere");
  };
  check_indices(level.sphere_mesh.edges, "edge");
  check_indices(level.sphere_mesh.triangles, "triangle");
}

// Signed distance from x to control primitive j's exact geometry (SPEC §1), negative inside.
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

void check_solver_mesh(const TriangleMesh& mesh, double spread) {
  validate_mesh(mesh);
  if (mesh.triangles.rows() == 0) throw InputError("skinning: the mesh has no triangles");
  if (!(std::isfinite(spread) && spread > 0))
    throw InputError("skinning: spread must be finite and positive, got " + std::to_string(spread));
}

// Keeps each vertex's `k` largest weights, sorted, in row-major #V x k buffers.
struct StrongestInfluences {
  int k;
  SkinningWeights kept;

  StrongestInfluences(Eigen::Index vertex_count, int k_) : k(k_) {
    kept.primitives.setConstant(vertex_count, k, -1);
    kept.weights.setZero(vertex_count, k);
  }
  void offer(Eigen::Index vertex, int primitive, double weight) {
    int* primitives = kept.primitives.row(vertex).data();
    double* weights = kept.weights.row(vertex).data();
    if (!(weight > weights[k - 1])) return;
    int slot = k - 1;
    for (; slot > 0 && weights[slot - 1] < weight; --slot) {
      weights[slot] = weights[slot - 1];
      primitives[slot] = primitives[slot - 1];
    }
    weights[slot] = weight;
    primitives[slot] = primitive;
  }
  void renormalise() {
    for (Eigen::Index i = 0; i < kept.weights.rows(); ++i) {
      const double sum = kept.weights.row(i).sum();
      kept.weights.row(i) /= sum;  // sum > 0: a vertex's full weights sum to 1
    }
  }
};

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
  Eigen::VectorXd mass = Eigen::VectorXd::Zero(mesh.vertices.rows());
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    const auto c = mesh.triangles.row(t);
    const Eigen::Vector3d a = mesh.vertices.row(c[1]) - mesh.vertices.row(c[0]);
    const Eigen::Vector3d b = mesh.vertices.row(c[2]) - mesh.vertices.row(c[0]);
    const double third_area = a.cross(b).norm() / 6.0;
    for (int k = 0; k < 3; ++k) mass[c[k]] += third_area;
  }
  // Floor relative to the mean so that isolated or zero-area vertices keep the system definite.
  const double floor = 1e-8 * std::max(mass.mean(), std::numeric_limits<double>::min());
  return mass.cwiseMax(floor);
}

SkinningSolver::SkinningSolver(const TriangleMesh& mesh, double spread)
    : spread_(spread) {
  check_solver_mesh(mesh, spread);
  const double diffusion_length = spread * std::max(bounding_box_diagonal(mesh.vertices),
                                                    std::numeric_limits<double>::min());
  const double lambda = 1.0 / (diffusion_length * diffusion_length);
  mass_ = lambda * lumped_mass(mesh);
  Eigen::SparseMatrix<double> system = cotangent_laplacian(mesh);
  system.diagonal() += mass_;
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

  // Blocks of right-hand sides; each column offers its (clamped) weights to the top-k.
  StrongestInfluences strongest(n, k);
  RowMajorBlock right_side(n, kSolveBlock), work;
  for (int first = 0; first < primitive_count; first += kSolveBlock) {
    const int count = std::min(kSolveBlock, primitive_count - first);
    right_side.setZero(n, count);
    for (Eigen::Index i = 0; i < n; ++i) {
      const int column = closest[i] - first;
      if (column >= 0 && column < count) right_side(i, column) = mass_[i];
    }
    factorization_->cholesky.solve_in_place(right_side, work);
    for (Eigen::Index i = 0; i < n; ++i)
      for (int c = 0; c < count; ++c) strongest.offer(i, first + c, right_side(i, c));
  }
  strongest.renormalise();
  return std::move(strongest.kept);
}

SkinningWeights skinning_weights(const TriangleMesh& mesh, const SphereMeshLevel& level,
                                 int max_influences, double spread) {
  return SkinningSolver(mesh, spread).weights(level, mesh.vertices, max_influences);
}

}  // namespace spheremesh
