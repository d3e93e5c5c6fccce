#pragma once
// A bounding-volume hierarchy over axis-aligned boxes, and a branch-and-bound closest-primitive
// query over it. The same tree serves the sphere-mesh's primitives (spheres, round cones, slabs)
// and a triangle mesh's triangles: the caller supplies the per-primitive distance.
#include <limits>
#include <vector>

#include <Eigen/Core>

namespace spheremesh {

using BoxCorners = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;  // #P x 3

/// Nodes in flat arrays, children stored after their parent. A leaf holds primitives
/// primitive_order[first .. first + count); an inner node (count == 0) has children
/// `first` and `first + 1`.
struct AabbTree {
  std::vector<Eigen::Vector3d> node_min, node_max;
  std::vector<int> node_first, node_count;
  std::vector<int> primitive_order;  // primitive indices, grouped by leaf

  bool empty() const { return node_first.empty(); }
};

/// Builds the tree over boxes [box_min.row(i), box_max.row(i)] (#P x 3 each, any units) by
/// median splits along the widest axis of the box centres, up to 4 primitives per leaf.
/// #P may be 0 (empty tree: every query finds nothing). O(#P log #P).
AabbTree build_aabb_tree(const BoxCorners& box_min, const BoxCorners& box_max);

/// Signed distance from `point` to the box: negative inside (minus the distance to the nearest
/// face). A lower bound of the signed distance to any closed set inside the box.
double signed_distance_to_box(const Eigen::Vector3d& point, const Eigen::Vector3d& box_min,
                              const Eigen::Vector3d& box_max);

/// Appends to `near` the primitives whose box (box_min/box_max as given to build_aabb_tree) lies
/// within `reach` of the box [lo, hi], in the tree's order.
void primitives_near_box(const AabbTree& tree, const BoxCorners& box_min, const BoxCorners& box_max,
                         const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double reach, std::vector<int>& near);

/// The primitive i minimising `distance(i)` (a callable double(int)), visiting only nodes whose
/// box could hold something closer than the best so far. `distance` must never be below the
/// signed distance from `point` to the primitive's box (true of any exact distance, signed or
/// not, to a set inside the box). Returns -1 and leaves `best` at `upper_bound` when the tree is
/// empty or nothing beats `upper_bound`.
template <class PrimitiveDistance>
int closest_primitive(const AabbTree& tree, const Eigen::Vector3d& point,
                      PrimitiveDistance&& distance, double& best,
                      double upper_bound = std::numeric_limits<double>::infinity()) {
  best = upper_bound;
  int best_primitive = -1;
  if (tree.empty()) return best_primitive;
  // Depth-first with the nearer child first; the stack holds (node, its box's lower bound).
  struct Pending { int node; double bound; };
  Pending stack[128];
  int size = 0;
  stack[size++] = {0, signed_distance_to_box(point, tree.node_min[0], tree.node_max[0])};
  while (size > 0) {
    const Pending pending = stack[--size];
    if (pending.bound >= best) continue;
    const int node = pending.node;
    if (tree.node_count[node] > 0) {
      const int first = tree.node_first[node];
      for (int k = first; k < first + tree.node_count[node]; ++k) {
        const int primitive = tree.primitive_order[k];
        const double value = distance(primitive);
        if (value < best) {
          best = value;
          best_primitive = primitive;
        }
      }
      continue;
    }
    const int left = tree.node_first[node], right = left + 1;
    const double left_bound = signed_distance_to_box(point, tree.node_min[left], tree.node_max[left]);
    const double right_bound = signed_distance_to_box(point, tree.node_min[right], tree.node_max[right]);
    // Push the farther child first so that the nearer one is explored first.
    if (left_bound < right_bound) {
      if (right_bound < best) stack[size++] = {right, right_bound};
      if (left_bound < best) stack[size++] = {left, left_bound};
    } else {
      if (left_bound < best) stack[size++] = {left, left_bound};
      if (right_bound < best) stack[size++] = {right, right_bound};
    }
  }
  return best_primitive;
}

}  // namespace spheremesh
