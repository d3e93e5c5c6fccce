// Top-down median-split BVH (flat arrays) and the box distance its queries prune with.
#include "measure/aabb_tree.h"

#include <algorithm>
#include <numeric>

namespace spheremesh {

namespace {

constexpr int kLeafSize = 4;

struct TreeBuilder {
  const BoxCorners& box_min;
  const BoxCorners& box_max;
  AabbTree& tree;

  double centre(int primitive, int axis) const {
    return box_min(primitive, axis) + box_max(primitive, axis);
  }

  // Fills node `node` with primitive_order[first, first + count), then its children.
  void build(int node, int first, int count) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    Eigen::Vector3d centre_lo = lo, centre_hi = hi;
    for (int k = first; k < first + count; ++k) {
      const int p = tree.primitive_order[k];
      for (int axis = 0; axis < 3; ++axis) {
        lo[axis] = std::min(lo[axis], box_min(p, axis));
        hi[axis] = std::max(hi[axis], box_max(p, axis));
        centre_lo[axis] = std::min(centre_lo[axis], centre(p, axis));
        centre_hi[axis] = std::max(centre_hi[axis], centre(p, axis));
      }
    }
    tree.node_min[node] = lo;
    tree.node_max[node] = hi;
    if (count <= kLeafSize) {
      tree.node_first[node] = first;
      tree.node_count[node] = count;
      return;
    }
    int axis = 0;
    (centre_hi - centre_lo).maxCoeff(&axis);
    const int half = count / 2;
    int* begin = tree.primitive_order.data() + first;
    std::nth_element(begin, begin + half, begin + count,
                     [&](int a, int b) { return centre(a, axis) < centre(b, axis); });
    const int left = static_cast<int>(tree.node_first.size());
    for (int child = 0; child < 2; ++child) {
      tree.node_min.emplace_back();
      tree.node_max.emplace_back();
      tree.node_first.push_back(0);
      tree.node_count.push_back(0);
    }
    tree.node_first[node] = left;
    tree.node_count[node] = 0;
    build(left, first, half);
    build(left + 1, first + half, count - half);
  }
};

}  // namespace

AabbTree build_aabb_tree(const BoxCorners& box_min, const BoxCorners& box_max) {
  AabbTree tree;
  const int primitive_count = static_cast<int>(box_min.rows());
  if (primitive_count == 0) return tree;
  tree.primitive_order.resize(primitive_count);
  std::iota(tree.primitive_order.begin(), tree.primitive_order.end(), 0);
  const int node_capacity = 2 * (primitive_count / kLeafSize + 1);
  tree.node_min.reserve(node_capacity);
  tree.node_max.reserve(node_capacity);
  tree.node_first.reserve(node_capacity);
  tree.node_count.reserve(node_capacity);
  tree.node_min.emplace_back();
  tree.node_max.emplace_back();
  tree.node_first.push_back(0);
  tree.node_count.push_back(0);
  TreeBuilder{box_min, box_max, tree}.build(0, 0, primitive_count);
  return tree;
}

void primitives_near_box(const AabbTree& tree, const BoxCorners& box_min, const BoxCorners& box_max,
                         const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double reach, std::vector<int>& near) {
  if (tree.empty()) return;
  const auto within_reach = [&](const Eigen::Vector3d& other_lo, const Eigen::Vector3d& other_hi) {
    return (other_lo - hi).cwiseMax(lo - other_hi).cwiseMax(0.0).squaredNorm() <= reach * reach;
  };
  int stack[128];  // as closest_primitive's: the median splits keep the depth near log2 #P
  int size = 0;
  stack[size++] = 0;
  while (size > 0) {
    const int node = stack[--size];
    if (!within_reach(tree.node_min[node], tree.node_max[node])) continue;
    if (tree.node_count[node] == 0) {
      stack[size++] = tree.node_first[node] + 1;
      stack[size++] = tree.node_first[node];
      continue;
    }
    for (int k = tree.node_first[node]; k < tree.node_first[node] + tree.node_count[node]; ++k) {
      const int primitive = tree.primitive_order[k];
      if (within_reach(box_min.row(primitive).transpose(), box_max.row(primitive).transpose())) near.push_back(primitive);
    }
  }
}

double signed_distance_to_box(const Eigen::Vector3d& point, const Eigen::Vector3d& box_min,
                              const Eigen::Vector3d& box_max) {
  // Per axis: positive beyond a face, negative inside (minus the distance to the nearer face).
  const Eigen::Vector3d excess = (box_min - point).cwiseMax(point - box_max);
  const double outside = excess.cwiseMax(0.0).norm();
  return outside > 0.0 ? outside : excess.maxCoeff();
}

}  // namespace spheremesh
