#include "spheremesh/hierarchy_refit.h"

#include <omp.h>

#include <algorithm>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "rig/refit_plan.h"
#include "simd/leaf_kernels.h"
#include "simplify/sphere_fit.h"
#include "spheremesh/errors.h"

namespace spheremesh {
namespace {

// A subtree of at most this fraction of all nodes (and at least kMinSubtreeNodes) is one unit
// of parallel work: enough units for both cores to stay busy, few enough nodes above them.
constexpr int kSubtreesPerForest = 64;
constexpr int kMinSubtreeNodes = 256;

// a[0, n) == b[0, n), on both cores (a refit compares its hierarchy's connectivity each time).
template <typename T>
bool same_values(const T* a, const T* b, std::ptrdiff_t n) {
  constexpr std::ptrdiff_t kChunk = 1 << 14;
  bool same = true;
#pragma omp parallel for schedule(static) reduction(&& : same)
  for (std::ptrdiff_t begin = 0; begin < n; begin += kChunk) {
    same = same && std::equal(a + begin, a + std::min(n, begin + kChunk), b + begin);
  }
  return same;
}

void check_refit_input(const CollapseHierarchy& hierarchy, const Vertices& vertices) {
  if (vertices.rows() != hierarchy.leaf_count) {
    throw InputError("refit: expected " + std::to_string(hierarchy.leaf_count) +
                     " vertices (the hierarchy's mesh), got " + std::to_string(vertices.rows()));
  }
  // x * 0 is 0 for a finite x and NaN otherwise: vectorised sums (on both cores) instead of a
  // test per value.
  constexpr Eigen::Index kChunk = 1 << 14;
  const Eigen::Index count = vertices.size();
  bool finite = true;
  double largest = 0.0;
#pragma omp parallel for schedule(static) reduction(&& : finite) reduction(max : largest)
  for (Eigen::Index begin = 0; begin < count; begin += kChunk) {
    const auto part = Eigen::Map<const Eigen::ArrayXd>(vertices.data() + begin, std::min(kChunk, count - begin));
    finite = finite && (part * 0.0).sum() == 0.0;
    largest = std::max(largest, part.abs().maxCoeff());
  }
  if (!finite) throw InputError("refit: a vertex coordinate is not finite");
  const Normalization& frame = hierarchy.normalization;
  if (largest > frame.centre.cwiseAbs().maxCoeff() + kFrameReach * frame.scale) {
    throw InputError("refit: a vertex lies more than " + std::to_string(static_cast<long long>(kFrameReach)) +
                     " bounding-box diagonals from the mesh the hierarchy was built on");
  }
}

}  // namespace

void refit_hierarchy(CollapseHierarchy& hierarchy, const Vertices& vertices) {
  HierarchyRefitter().refit(hierarchy, vertices);
}

namespace refit {

SubtreeMesh mesh_piece(const CollapseHierarchy& hierarchy, const MeshAdjacency& adjacency,
                       const std::vector<int>& leaves, std::vector<int>& local_vertex,
                       std::vector<int>& local_triangle) {
  const Triangles& triangles = hierarchy.mesh.triangles;
  SubtreeMesh piece;
  piece.vertices = leaves;
  piece.leaf_count = static_cast<int>(leaves.size());
  for (int i = 0; i < piece.leaf_count; ++i) local_vertex[leaves[i]] = i;
  piece.neighbour_offsets.push_back(0);
  piece.triangle_offsets.push_back(0);
  for (const int vertex : leaves) {
    for (int k = adjacency.neighbour_offsets[vertex]; k < adjacency.neighbour_offsets[vertex + 1]; ++k) {
      const int neighbour = adjacency.neighbours[k];
      if (local_vertex[neighbour] < 0) {
        local_vertex[neighbour] = static_cast<int>(piece.vertices.size());
        piece.vertices.push_back(neighbour);
      }
      piece.neighbours.push_back(local_vertex[neighbour]);
    }
    for (int k = adjacency.triangle_offsets[vertex]; k < adjacency.triangle_offsets[vertex + 1]; ++k) {
      const int t = adjacency.vertex_corners[k] / 3;
      if (local_triangle[t] < 0) {
        // Its corners are the leaf and two of its neighbours: all local already.
        local_triangle[t] = static_cast<int>(piece.triangles.size() / 3);
        for (int c = 0; c < 3; ++c) {
          piece.triangles.push_back(local_vertex[triangles(t, c)]);
          piece.corner_importance.push_back(corner_importance_of(
              hierarchy.importance[triangles(t, c)], hierarchy.importance[triangles(t, (c + 1) % 3)],
              hierarchy.importance[triangles(t, (c + 2) % 3)]));
        }
      }
      piece.vertex_corners.push_back(3 * local_triangle[t] + adjacency.vertex_corners[k] % 3);
    }
    piece.neighbour_offsets.push_back(static_cast<int>(piece.neighbours.size()));
    piece.triangle_offsets.push_back(static_cast<int>(piece.vertex_corners.size()));
  }
  // The scratch marks back to unset, for the next piece.
  for (const int vertex : piece.vertices) local_vertex[vertex] = -1;
  for (const int vertex : leaves)
    for (int k = adjacency.triangle_offsets[vertex]; k < adjacency.triangle_offsets[vertex + 1]; ++k)
      local_triangle[adjacency.vertex_corners[k] / 3] = -1;
  return piece;
}

namespace {

int child_of(const CollapseHierarchy& hierarchy, int node, int which) {
  return hierarchy.children[node - hierarchy.leaf_count][which];
}

// Cuts the forest below the nodes of more than `max_subtree` nodes (`size` per node): those
// go to plan.upper_nodes, by id (ids grow with collapse order, so children come first), and
// the roots of the subtrees under them are returned, largest first (the threads then run out
// of work at nearly the same time).
std::vector<int> cut_forest(const CollapseHierarchy& hierarchy, const std::vector<int>& size, int max_subtree,
                            Plan& plan) {
  std::vector<int> subtree_roots;
  std::vector<int> open;  // nodes still to classify, from the roots down
  for (int node = 0; node < hierarchy.node_count(); ++node)
    if (hierarchy.parent[node] < 0) open.push_back(node);
  while (!open.empty()) {
    const int node = open.back();
    open.pop_back();
    if (size[node] <= max_subtree) {
      subtree_roots.push_back(node);
    } else {
      plan.upper_nodes.push_back(node);
      open.push_back(child_of(hierarchy, node, 0));
      open.push_back(child_of(hierarchy, node, 1));
    }
  }
  std::sort(plan.upper_nodes.begin(), plan.upper_nodes.end());
  std::stable_sort(subtree_roots.begin(), subtree_roots.end(),
                   [&](int a, int b) { return size[a] > size[b]; });
  return subtree_roots;
}

// Appends the subtree under `root` to plan.post_order, larger child first: while the smaller
// one is evaluated, only the larger's result waits, so the evaluation stack grows by one only
// where a subtree at least halves.
void list_subtree(const CollapseHierarchy& hierarchy, const std::vector<int>& size, int root, Plan& plan) {
  const int leaf_count = hierarchy.leaf_count;
  plan.slot[root] = plan.slot_count++;
  std::vector<std::pair<int, bool>> to_visit = {{root, false}};  // node, children already listed
  int depth = 0;
  while (!to_visit.empty()) {
    const auto [node, expanded] = to_visit.back();
    to_visit.pop_back();
    if (node < leaf_count || expanded) {
      plan.post_order.push_back(node);
      depth += node < leaf_count ? 1 : -1;  // a merge takes two pending states, leaves one
      plan.max_stack_depth = std::max(plan.max_stack_depth, depth);
      continue;
    }
    int larger = child_of(hierarchy, node, 0), smaller = child_of(hierarchy, node, 1);
    if (size[smaller] > size[larger]) std::swap(larger, smaller);
    to_visit.push_back({node, true});
    to_visit.push_back({smaller, false});
    to_visit.push_back({larger, false});
  }
  plan.subtree_offsets.push_back(static_cast<int>(plan.post_order.size()));
}

// Subtree s's fit slots (by height, `height` per node), its staging rows and its piece of the
// mesh. centre_ref (per node), local_vertex and local_triangle are scratch.
void lay_out_subtree(const CollapseHierarchy& hierarchy, const MeshAdjacency& adjacency,
                     const std::vector<int>& height, int s, std::vector<int>& centre_ref,
                     std::vector<int>& local_vertex, std::vector<int>& local_triangle, Plan& plan) {
  const int leaf_count = hierarchy.leaf_count;
  std::vector<int> leaves, merges;
  for (int k = plan.subtree_offsets[s]; k < plan.subtree_offsets[s + 1]; ++k) {
    const int node = plan.post_order[k];
    if (node < leaf_count) {
      centre_ref[node] = static_cast<int>(leaves.size());  // a leaf's local vertex
      leaves.push_back(node);
    } else {
      merges.push_back(node);
    }
  }
  std::vector<int> height_first_slot;  // per height: its first slot, then one past its last
  for (const int node : merges) {
    if (static_cast<int>(height_first_slot.size()) <= height[node]) height_first_slot.resize(height[node] + 1, 0);
    ++height_first_slot[height[node]];  // counts first
  }
  int slots = 0;
  for (int& first : height_first_slot) {
    const int count = first;
    first = slots;
    slots += (count + 3) / 4 * 4;
  }
  SubtreeFits& fits = plan.subtree_fits.emplace_back();
  fits.slot_children.assign(slots, {kPadding, kPadding});
  for (const int node : merges) {
    const int slot = height_first_slot[height[node]]++;
    fits.merge_slots.push_back(slot);
    centre_ref[node] = ~slot;  // a merge's slot
    fits.slot_children[slot] = {centre_ref[child_of(hierarchy, node, 0)], centre_ref[child_of(hierarchy, node, 1)]};
    plan.staged_at[node - leaf_count] = plan.staged_count + slot;
  }
  plan.subtree_first_stage.push_back(plan.staged_count);
  plan.staged_count += slots;
  plan.max_subtree_slots = std::max(plan.max_subtree_slots, slots);

  const SubtreeMesh& piece =
      plan.subtree_meshes.emplace_back(mesh_piece(hierarchy, adjacency, leaves, local_vertex, local_triangle));
  plan.max_subtree_vertices = std::max(plan.max_subtree_vertices, static_cast<int>(piece.vertices.size()));
  plan.max_subtree_triangles = std::max(plan.max_subtree_triangles, static_cast<int>(piece.triangles.size() / 3));
}

}  // namespace

Plan make_plan(const CollapseHierarchy& hierarchy) {
  const int leaf_count = hierarchy.leaf_count;
  const int node_count = hierarchy.node_count();
  std::vector<int> size(node_count, 1), height(node_count, 0);  // nodes in the subtree, levels below
  for (int w = leaf_count; w < node_count; ++w) {
    const int u = child_of(hierarchy, w, 0), v = child_of(hierarchy, w, 1);
    size[w] = 1 + size[u] + size[v];
    height[w] = 1 + std::max(height[u], height[v]);
  }
  const int max_subtree = std::max(kMinSubtreeNodes, node_count / kSubtreesPerForest);

  Plan plan;
  plan.slot.assign(node_count, -1);
  plan.subtree_offsets.push_back(0);
  plan.post_order.reserve(node_count);
  for (const int root : cut_forest(hierarchy, size, max_subtree, plan)) list_subtree(hierarchy, size, root, plan);
  for (const int node : plan.upper_nodes) plan.slot[node] = plan.slot_count++;

  plan.staged_at.assign(hierarchy.collapse_count(), -1);
  const MeshAdjacency adjacency = mesh_adjacency(hierarchy.mesh);
  std::vector<int> local_vertex(leaf_count, -1), local_triangle(hierarchy.mesh.triangles.rows(), -1);
  std::vector<int> centre_ref(node_count);
  for (int s = 0; s < plan.subtree_count(); ++s)
    lay_out_subtree(hierarchy, adjacency, height, s, centre_ref, local_vertex, local_triangle, plan);
  for (const int node : plan.upper_nodes) plan.staged_at[node - leaf_count] = plan.staged_count++;
  return plan;
}

}  // namespace refit

HierarchyRefitter::HierarchyRefitter() : cache_(std::make_unique<refit::Cache>()) {}
HierarchyRefitter::~HierarchyRefitter() = default;
HierarchyRefitter::HierarchyRefitter(const HierarchyRefitter& other)
    : cache_(std::make_unique<refit::Cache>(other.cache_ ? *other.cache_ : refit::Cache())) {}
HierarchyRefitter::HierarchyRefitter(HierarchyRefitter&& other) noexcept = default;
HierarchyRefitter& HierarchyRefitter::operator=(const HierarchyRefitter& other) {
  if (this != &other) cache_ = std::make_unique<refit::Cache>(other.cache_ ? *other.cache_ : refit::Cache());
  return *this;
}
HierarchyRefitter& HierarchyRefitter::operator=(HierarchyRefitter&& other) noexcept = default;

namespace {

using refit::NodeState;
using refit::Plan;
using refit::SubtreeBuffers;
using refit::SubtreeFits;
using refit::SubtreeMesh;

// Whether `cache` holds the plan of `hierarchy`'s connectivity, collapses and importance.
bool plan_fits(const refit::Cache& cache, const CollapseHierarchy& hierarchy) {
  const Triangles& triangles = hierarchy.mesh.triangles;
  static_assert(sizeof(hierarchy.children[0]) == 2 * sizeof(int));
  return cache.triangles.rows() == triangles.rows() && cache.children.size() == hierarchy.children.size() &&
         cache.importance.size() == hierarchy.importance.size() &&
         same_values(triangles.data(), cache.triangles.data(), triangles.size()) &&
         same_values(reinterpret_cast<const int*>(hierarchy.children.data()),
                     reinterpret_cast<const int*>(cache.children.data()), 2 * std::ptrdiff_t(cache.children.size())) &&
         same_values(hierarchy.importance.data(), cache.importance.data(), cache.importance.size());
}

// Step 1: the plan, made again only when the hierarchy's connectivity, collapses or importance
// differ from the last call's; then every buffer sized, before the parallel region, which then
// cannot throw (std::bad_alloc escaping it would terminate the process).
void plan_refit(refit::Cache& cache, const CollapseHierarchy& hierarchy) {
  if (!plan_fits(cache, hierarchy)) {
    cache.plan = refit::make_plan(hierarchy);
    cache.triangles = hierarchy.mesh.triangles;
    cache.children = hierarchy.children;
    cache.importance = hierarchy.importance;
    cache.pending_states.resize(cache.plan.slot_count);
  }
  const Plan& plan = cache.plan;
  cache.staged.resize(plan.staged_count, 4);
  cache.buffers.resize(omp_get_max_threads());
  for (SubtreeBuffers& buffers : cache.buffers) {
    buffers.positions.resize(3 * size_t(plan.max_subtree_vertices));
    buffers.projections.resize(kWidthDirectionCount * size_t(plan.max_subtree_vertices));
    buffers.planes.resize(kPlaneDoubles * size_t(plan.max_subtree_triangles));
    buffers.centroids.resize(kWidthDirectionCount * size_t(plan.max_subtree_triangles));
    buffers.stack.resize(plan.max_stack_depth);
    buffers.fits.resize(plan.max_subtree_slots / 4);
    buffers.slot_centres.resize(3 * size_t(plan.max_subtree_slots));
  }
}

// Writes a sphere (centre in normalised units) to its staging row in input units, by the
// decimation's arithmetic.
struct SphereStage {
  const Normalization& normalization;
  Spheres& staged;
  void operator()(int at, const double* centre, double radius) const {
    const Eigen::Vector3d c = Eigen::Map<const Eigen::Vector3d>(centre) * normalization.scale + normalization.centre;
    double* row = staged.row(at).data();
    row[0] = c.x();
    row[1] = c.y();
    row[2] = c.z();
    row[3] = radius * normalization.scale;
  }
};

// A subtree's piece of the mesh in the units the hierarchy was built in (the stored
// similarity, not a new one, so that quadrics and radius bounds are comparable with the
// recorded ones; the stored importance, not a new one): positions, planes, width projections
// of its vertices and of its triangles' centroids, into `buffers`.
LeafMeshView load_subtree_mesh(const LeafKernels& kernels, const SubtreeMesh& piece, const Vertices& vertices,
                               const Normalization& normalization, SubtreeBuffers& buffers) {
  const int local_count = static_cast<int>(piece.vertices.size());
  for (int i = 0; i < local_count; ++i) {
    const int vertex = piece.vertices[i];
    Eigen::Map<Eigen::RowVector3d>(&buffers.positions[3 * i]) =
        (vertices.row(vertex) - normalization.centre.transpose()) / normalization.scale;
  }
  kernels.planes(buffers.positions.data(), piece.triangles.data(), piece.corner_importance.data(), 0,
                 static_cast<int>(piece.triangles.size() / 3), buffers.planes.data());
  kernels.projections(buffers.positions.data(), 0, local_count, buffers.projections.data());
  kernels.centroid_projections(buffers.projections.data(), piece.triangles.data(), 0,
                               static_cast<int>(piece.triangles.size() / 3), buffers.centroids.data());
  return {buffers.positions.data(),       piece.triangles.data(),         piece.neighbour_offsets.data(),
          piece.neighbours.data(),        piece.triangle_offsets.data(),  piece.vertex_corners.data()};
}

// Quadrics and widths of subtree s in post-order (leaves in local order), from the
// decimation's own kernels: a leaf's from its cell, a merge's as the decimation's Q_u + Q_v and
// merged intervals. Each merge leaves its quadric and radius bound in its slot's lane; the
// subtree's root state ends in buffers.stack[0].
void accumulate_subtree(const LeafKernels& kernels, const Plan& plan, int s, int leaf_count, double point_pull,
                        const LeafMeshView& mesh, SubtreeBuffers& buffers) {
  const SubtreeFits& fits = plan.subtree_fits[s];
  std::vector<NodeState>& stack = buffers.stack;
  int depth = 0, leaf = 0, merge = 0;
  for (int k = plan.subtree_offsets[s]; k < plan.subtree_offsets[s + 1]; ++k) {
    if (plan.post_order[k] < leaf_count) {
      NodeState& state = stack[depth++];
      kernels.cell_quadric(mesh, buffers.planes.data(), point_pull, leaf, state.quadric.a);
      kernels.cell_intervals_from_centroids(mesh, buffers.projections.data(), buffers.centroids.data(), leaf,
                                            state.widths.low.data(), state.widths.high.data());
      ++leaf;
      continue;
    }
    --depth;
    NodeState& first = stack[depth - 1];
    const NodeState& second = stack[depth];
    first.quadric += second.quadric;  // a sum of two: the same bits in either order
    const double width = kernels.merge_intervals(first.widths.low.data(), first.widths.high.data(),
                                                 second.widths.low.data(), second.widths.high.data());
    const int slot = fits.merge_slots[merge++];
    FitLanes& lanes = buffers.fits[slot / 4];
    const int lane = slot % 4;
    for (int m = 0; m < 10; ++m) lanes.a[m][lane] = first.quadric.a[m];
    for (int m = 0; m < 4; ++m) lanes.b[m][lane] = first.quadric.b[m];
    lanes.c[lane] = first.quadric.c;
    lanes.max_radius[lane] = kRadiusBoundFactor * width;
  }
}

// A node's centre as SubtreeFits refers to it: a leaf's local vertex, a merge's ~slot.
const double* subtree_centre(const SubtreeBuffers& buffers, int ref) {
  return ref >= 0 ? &buffers.positions[3 * ref] : &buffers.slot_centres[3 * size_t(~ref)];
}

// The fits of subtree s's merges, four slots at a time, lower heights first (the decimation's
// fit, lane by lane where the four-lane kernel leaves one), each staged as it is made.
void fit_subtree(const LeafKernels& kernels, const Plan& plan, int s, SubtreeBuffers& buffers,
                 const SphereStage& stage) {
  const SubtreeFits& fits = plan.subtree_fits[s];
  const int slot_count = static_cast<int>(fits.slot_children.size());
  const int first_stage = plan.subtree_first_stage[s];
  for (int group = 0; group < slot_count / 4; ++group) {
    FitLanes& lanes = buffers.fits[group];
    for (int lane = 0; lane < 4; ++lane) {
      const std::array<int, 2>& children = fits.slot_children[4 * group + lane];
      if (children[0] == refit::kPadding) {  // never lane 0: each height starts a group
        copy_lane(lanes, 0, lane);
        continue;
      }
      const double* u = subtree_centre(buffers, children[0]);
      const double* v = subtree_centre(buffers, children[1]);
      for (int e = 0; e < 3; ++e) {
        lanes.u[e][lane] = u[e];
        lanes.v[e][lane] = v[e];
      }
    }
    double spheres[16];
    const int settled = kernels.fit_spheres(lanes, spheres);
    for (int lane = 0; lane < 4; ++lane) {
      const int slot = 4 * group + lane;
      if (fits.slot_children[slot][0] == refit::kPadding) continue;
      double* sphere = spheres + 4 * lane;
      if (!(settled >> lane & 1)) {
        SphereQuadric quadric;
        for (int m = 0; m < 10; ++m) quadric.a[m] = lanes.a[m][lane];
        for (int m = 0; m < 4; ++m) quadric.b[m] = lanes.b[m][lane];
        quadric.c = lanes.c[lane];
        const Eigen::Vector3d u(lanes.u[0][lane], lanes.u[1][lane], lanes.u[2][lane]);
        const Eigen::Vector3d v(lanes.v[0][lane], lanes.v[1][lane], lanes.v[2][lane]);
        Eigen::Map<Eigen::Vector4d> fitted(sphere);
        fitted = fit_sphere(quadric, lanes.max_radius[lane], u, v).sphere;
      }
      std::copy(sphere, sphere + 3, &buffers.slot_centres[3 * size_t(slot)]);
      stage(first_stage + slot, sphere, sphere[3]);
    }
  }
}

// Step 2: every node of subtree s from its children, its spheres staged; the root's state
// (with its centre) handed to the nodes above.
void evaluate_subtree(const LeafKernels& kernels, const refit::Cache& cache, int s,
                      const CollapseHierarchy& hierarchy, const Vertices& vertices, SubtreeBuffers& buffers,
                      const SphereStage& stage, NodeState& root_state) {
  const Plan& plan = cache.plan;
  const int leaf_count = hierarchy.leaf_count;
  const LeafMeshView mesh =
      load_subtree_mesh(kernels, plan.subtree_meshes[s], vertices, hierarchy.normalization, buffers);
  accumulate_subtree(kernels, plan, s, leaf_count, hierarchy.options.point_pull, mesh, buffers);
  fit_subtree(kernels, plan, s, buffers, stage);
  const int root = plan.post_order[plan.subtree_offsets[s + 1] - 1];
  root_state = buffers.stack[0];
  root_state.centre = Eigen::Map<const Eigen::Vector3d>(
      subtree_centre(buffers, root < leaf_count ? 0 : ~plan.subtree_fits[s].merge_slots.back()));
}

// Step 3: the nodes above the subtrees, children before parents, one by one.
void fit_upper_nodes(const LeafKernels& kernels, refit::Cache& cache,
                     const CollapseHierarchy& hierarchy, const SphereStage& stage) {
  const Plan& plan = cache.plan;
  const int leaf_count = hierarchy.leaf_count;
  for (const int w : plan.upper_nodes) {
    const std::array<int, 2>& pair = hierarchy.children[w - leaf_count];
    NodeState& state = cache.pending_states[plan.slot[w]];
    const NodeState& u = cache.pending_states[plan.slot[pair[0]]];
    const NodeState& v = cache.pending_states[plan.slot[pair[1]]];
    state.quadric = u.quadric;
    state.quadric += v.quadric;
    state.widths = u.widths;
    const double width = kernels.merge_intervals(state.widths.low.data(), state.widths.high.data(),
                                                 v.widths.low.data(), v.widths.high.data());
    const SphereFit fit = fit_sphere(state.quadric, kRadiusBoundFactor * width, u.centre, v.centre);
    state.centre = fit.sphere.head<3>();
    stage(plan.staged_at[w - leaf_count], state.centre.data(), fit.sphere[3]);
  }
}

// Step 4: into node order, sequential stores and independent loads. A leaf is its vertex,
// mapped to the normalised units and back as the decimation does; the mesh takes the new
// positions in the same pass (which is a no-op when `vertices` is the mesh's own).
void gather_spheres(const refit::Cache& cache, CollapseHierarchy& hierarchy, const Vertices& vertices) {
  const Normalization& normalization = hierarchy.normalization;
  const int leaf_count = hierarchy.leaf_count;
  Spheres& spheres = hierarchy.node_spheres;
  spheres.resize(hierarchy.node_count(), 4);
  Vertices& mesh_vertices = hierarchy.mesh.vertices;
  mesh_vertices.resize(leaf_count, 3);
#pragma omp parallel
  {
#pragma omp for schedule(static) nowait
    for (int node = 0; node < leaf_count; ++node) {
      const Eigen::RowVector3d position = vertices.row(node);
      const Eigen::RowVector3d unit = (position - normalization.centre.transpose()) / normalization.scale;
      spheres.row(node).head<3>() = unit * normalization.scale + normalization.centre.transpose();
      spheres(node, 3) = 0.0;
      mesh_vertices.row(node) = position;
    }
#pragma omp for schedule(static)
    for (int k = 0; k < hierarchy.collapse_count(); ++k) {
      spheres.row(leaf_count + k) = cache.staged.row(cache.plan.staged_at[k]);
    }
  }
}

}  // namespace

// Every node from its children: the subtrees in parallel, then the nodes above them, then
// all spheres into node order. A leaf's state comes from the decimation's own kernels and a
// merge is the decimation's Q_u + Q_v, merged intervals and fit, so the undeformed mesh gives
// its spheres bit for bit.
void HierarchyRefitter::refit(CollapseHierarchy& hierarchy, const Vertices& vertices) {
  check_refit_input(hierarchy, vertices);
  if (!cache_) cache_ = std::make_unique<refit::Cache>();  // moved from
  refit::Cache& cache = *cache_;
  plan_refit(cache, hierarchy);
  const LeafKernels& kernels = leaf_kernels();
  const SphereStage stage{hierarchy.normalization, cache.staged};
  const int subtree_count = cache.plan.subtree_count();
#pragma omp parallel
  {
    SubtreeBuffers& buffers = cache.buffers[omp_get_thread_num()];
#pragma omp for schedule(dynamic, 1)
    for (int s = 0; s < subtree_count; ++s) {
      const int root = cache.plan.post_order[cache.plan.subtree_offsets[s + 1] - 1];
      evaluate_subtree(kernels, cache, s, hierarchy, vertices, buffers, stage,
                       cache.pending_states[cache.plan.slot[root]]);
    }
  }
  fit_upper_nodes(kernels, cache, hierarchy, stage);
  gather_spheres(cache, hierarchy, vertices);
}

}  // namespace spheremesh
