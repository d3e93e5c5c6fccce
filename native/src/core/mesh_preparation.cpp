#include "spheremesh/mesh_preparation.h"

#include <algorithm>
#include <numeric>
#include <queue>
#include <sstream>

#include "spheremesh/errors.h"

namespace spheremesh {
namespace {

// Each vertex mapped to the first vertex at the same position (exact comparison: we undo the
// corner splitting of readers and STL's unindexed triangles, not near-coincidence).
std::vector<int> weld_map(const Vertices& v, int& welded) {
  const int n = static_cast<int>(v.rows());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  auto less = [&](int a, int b) {
    for (int k = 0; k < 3; ++k)
      if (v(a, k) != v(b, k)) return v(a, k) < v(b, k);
    return a < b;
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<int> target(n);
  welded = 0;
  for (int i = 0; i < n; ++i) {
    const bool same = i > 0 && v.row(order[i]) == v.row(order[i - 1]);
    target[order[i]] = same ? target[order[i - 1]] : order[i];
    welded += same;
  }
  return target;
}

struct HalfEdge {
  int low, high;  // the edge's vertices, sorted
  int triangle;
  bool forward;   // the triangle runs low -> high
  bool operator<(const HalfEdge& o) const {
    return low != o.low ? low < o.low : high != o.high ? high < o.high : triangle < o.triangle;
  }
};

struct Components {
  std::vector<int> of_triangle;
  int count = 0;
};

// Makes neighbouring triangles across manifold edges agree (breadth-first from each
// component's first triangle) and labels components.
Components orient_consistently(Triangles& f, const std::vector<HalfEdge>& halfedges,
                               MeshReport& report) {
  const int m = static_cast<int>(f.rows());
  std::vector<std::vector<std::pair<int, int>>> neighbours(m);  // (triangle, index of group)
  for (size_t i = 0; i < halfedges.size();) {
    size_t j = i;
    while (j < halfedges.size() && halfedges[j].low == halfedges[i].low &&
           halfedges[j].high == halfedges[i].high)
      ++j;
    if (j - i == 1) ++report.boundary_edges;
    if (j - i > 2) ++report.nonmanifold_edges;
    if (j - i == 2) {
      neighbours[halfedges[i].triangle].push_back({halfedges[i + 1].triangle, static_cast<int>(i)});
      neighbours[halfedges[i + 1].triangle].push_back({halfedges[i].triangle, static_cast<int>(i)});
    }
    i = j;
  }
  // Whether a triangle currently runs an edge low -> high, after the flips decided so far.
  std::vector<char> flipped(m, 0);
  auto runs_forward = [&](int group, int triangle) {
    const HalfEdge& h = halfedges[group].triangle == triangle ? halfedges[group] : halfedges[group + 1];
    return h.forward != static_cast<bool>(flipped[triangle]);
  };
  Components components;
  components.of_triangle.assign(m, -1);
  std::queue<int> queue;
  for (int seed = 0; seed < m; ++seed) {
    if (components.of_triangle[seed] >= 0) continue;
    components.of_triangle[seed] = components.count;
    queue.push(seed);
    while (!queue.empty()) {
      const int t = queue.front();
      queue.pop();
      for (const auto& [other, group] : neighbours[t]) {
        if (components.of_triangle[other] >= 0) continue;
        components.of_triangle[other] = components.count;
        // Agreeing neighbours run their shared edge in opposite directions.
        if (runs_forward(group, t) == runs_forward(group, other)) flipped[other] = 1;
        queue.push(other);
      }
    }
    ++components.count;
  }
  for (int t = 0; t < m; ++t) {
    if (flipped[t]) {
      std::swap(f(t, 1), f(t, 2));
      ++report.reoriented_triangles;
    }
  }
  return components;
}

// Closed components with negative signed volume are inside out: flip them.
void orient_outward(const Vertices& v, Triangles& f, const Components& components,
                    const std::vector<HalfEdge>& halfedges, MeshReport& report) {
  std::vector<char> closed(components.count, 1);
  for (size_t i = 0; i < halfedges.size();) {
    size_t j = i;
    while (j < halfedges.size() && halfedges[j].low == halfedges[i].low &&
           halfedges[j].high == halfedges[i].high)
      ++j;
    if (j - i != 2) closed[components.of_triangle[halfedges[i].triangle]] = 0;
    i = j;
  }
  std::vector<double> volume(components.count, 0.0);
  const Eigen::RowVector3d origin = v.colwise().mean();
  for (Eigen::Index t = 0; t < f.rows(); ++t) {
    const Eigen::Vector3d a = (v.row(f(t, 0)) - origin).transpose();
    const Eigen::Vector3d b = (v.row(f(t, 1)) - origin).transpose();
    const Eigen::Vector3d c = (v.row(f(t, 2)) - origin).transpose();
    volume[components.of_triangle[t]] += a.dot(b.cross(c)) / 6.0;
  }
  for (int c = 0; c < components.count; ++c) {
    if (closed[c] && volume[c] < 0.0) ++report.inverted_components;
  }
  for (Eigen::Index t = 0; t < f.rows(); ++t) {
    const int c = components.of_triangle[t];
    if (closed[c] && volume[c] < 0.0) std::swap(f(t, 1), f(t, 2));
  }
}

std::vector<HalfEdge> sorted_halfedges(const Triangles& f) {
  std::vector<HalfEdge> halfedges;
  halfedges.reserve(3 * f.rows());
  for (Eigen::Index t = 0; t < f.rows(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = f(t, k), b = f(t, (k + 1) % 3);
      halfedges.push_back({std::min(a, b), std::max(a, b), static_cast<int>(t), a < b});
    }
  }
  std::sort(halfedges.begin(), halfedges.end());
  return halfedges;
}

}  // namespace

std::string MeshReport::summary() const {
  std::ostringstream out;
  auto line = [&](int count, const char* what) {
    if (count > 0) out << count << ' ' << what << '\n';
  };
  line(welded_vertices, "duplicate vertices welded");
  line(unreferenced_vertices, "unreferenced vertices dropped");
  line(degenerate_triangles, "degenerate triangles (repeated corner) dropped");
  line(duplicate_triangles, "duplicate triangles dropped");
  line(zero_area_triangles, "zero-area triangles (no weight)");
  if (components > 1) line(components, "separate components");
  line(boundary_edges, "boundary edges (open surface)");
  line(nonmanifold_edges, "non-manifold edges");
  line(reoriented_triangles, "triangles reoriented to agree with their neighbours");
  line(inverted_components, "inside-out components flipped");
  return out.str();
}

PreparedMesh prepare_mesh(const TriangleMesh& input) {
  validate_mesh(input);
  if (input.triangles.rows() == 0) throw InputError("the mesh has no triangles");
  PreparedMesh prepared;
  MeshReport& report = prepared.report;
  const std::vector<int> weld = weld_map(input.vertices, report.welded_vertices);

  // Welded triangles without repeated corners or repeats of an earlier triangle.
  std::vector<std::array<int, 3>> kept;
  std::vector<std::array<int, 3>> seen;  // rotated so the smallest corner comes first
  kept.reserve(input.triangles.rows());
  for (Eigen::Index t = 0; t < input.triangles.rows(); ++t) {
    std::array<int, 3> c{weld[input.triangles(t, 0)], weld[input.triangles(t, 1)],
                         weld[input.triangles(t, 2)]};
    if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) {
      ++report.degenerate_triangles;
      continue;
    }
    kept.push_back(c);
    std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
    seen.push_back(c);
  }
  std::vector<int> order(kept.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return seen[a] < seen[b]; });
  std::vector<char> duplicate(kept.size(), 0);
  for (size_t i = 1; i < order.size(); ++i) {
    if (seen[order[i]] == seen[order[i - 1]]) duplicate[order[i]] = 1;
  }
  report.duplicate_triangles = static_cast<int>(std::count(duplicate.begin(), duplicate.end(), 1));
  if (kept.size() == static_cast<size_t>(report.duplicate_triangles)) {
    throw InputError("the mesh has no usable triangle (all are degenerate)");
  }

  // Compact: referenced welded vertices in input order.
  const int n = static_cast<int>(input.vertices.rows());
  std::vector<int> compact(n, -1);
  int vertex_count = 0;
  for (size_t t = 0; t < kept.size(); ++t)
    if (!duplicate[t])
      for (int c : kept[t]) compact[c] = 0;
  for (int i = 0; i < n; ++i)
    if (compact[i] == 0) compact[i] = vertex_count++;
  prepared.prepared_vertex.resize(n);
  for (int i = 0; i < n; ++i) prepared.prepared_vertex[i] = compact[weld[i]];
  for (int i = 0; i < n; ++i) report.unreferenced_vertices += (weld[i] == i && compact[i] < 0);

  TriangleMesh& mesh = prepared.mesh;
  mesh.vertices.resize(vertex_count, 3);
  for (int i = 0; i < n; ++i)
    if (weld[i] == i && compact[i] >= 0) mesh.vertices.row(compact[i]) = input.vertices.row(i);
  mesh.triangles.resize(static_cast<Eigen::Index>(kept.size()) - report.duplicate_triangles, 3);
  Eigen::Index row = 0;
  for (size_t t = 0; t < kept.size(); ++t) {
    if (duplicate[t]) continue;
    mesh.triangles.row(row++) << compact[kept[t][0]], compact[kept[t][1]], compact[kept[t][2]];
  }
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(t, 0)).transpose();
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(t, 1)).transpose();
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(t, 2)).transpose();
    report.zero_area_triangles += !((b - a).cross(c - a).squaredNorm() > 0.0);
  }

  const std::vector<HalfEdge> halfedges = sorted_halfedges(mesh.triangles);
  const Components components = orient_consistently(mesh.triangles, halfedges, report);
  report.components = components.count;
  orient_outward(mesh.vertices, mesh.triangles, components, sorted_halfedges(mesh.triangles), report);
  return prepared;
}

}  // namespace spheremesh
