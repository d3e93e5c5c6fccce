// The QEM baseline on spheres with holes: OpenMesh's collapses keep every hole open, so a mesh
// with many holes stalls above the target until its holes are closed, including holes that touch
// each other or themselves at a vertex (the non-manifold boundary vertices of
// elephant-with-holes).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <queue>
#include <utility>
#include <vector>

#include "mesh_fixtures.h"
#include "spheremesh/mesh_preparation.h"
#include "spheremesh/qem_simplification.h"

using namespace spheremesh;

namespace {

std::vector<int> star(const TriangleMesh& mesh, int v) {
  std::vector<int> triangles;
  for (int t = 0; t < mesh.triangles.rows(); ++t)
    if ((mesh.triangles.row(t).array() == v).any()) triangles.push_back(t);
  return triangles;
}

int nearest_vertex(const TriangleMesh& mesh, const Eigen::Vector3d& direction) {
  Eigen::Index best;
  (mesh.vertices.rowwise() - direction.normalized().transpose())
      .rowwise()
      .squaredNorm()
      .minCoeff(&best);
  return static_cast<int>(best);
}

// Two triangles of v's star with no common edge: removing them makes two fans at v.
std::pair<int, int> apart_at(const TriangleMesh& mesh, int v) {
  const std::vector<int> around = star(mesh, v);
  for (int t : around) {
    for (int u : around) {
      int shared = 0;
      for (int k = 0; k < 3; ++k)
        shared += (mesh.triangles.row(u).array() == mesh.triangles(t, k)).any();
      if (shared == 1) return {t, u};
    }
  }
  return {-1, -1};
}

// Triangles from `from` to `to` across edges (breadth first), none with corner `avoid` between.
std::vector<int> triangle_path(const TriangleMesh& mesh, int from, int to, int avoid) {
  std::map<std::pair<int, int>, std::vector<int>> on_edge;
  for (int t = 0; t < mesh.triangles.rows(); ++t)
    for (int k = 0; k < 3; ++k)
      on_edge[std::minmax(mesh.triangles(t, k), mesh.triangles(t, (k + 1) % 3))].push_back(t);
  std::vector<int> previous(mesh.triangles.rows(), -1);
  std::queue<int> queue;
  queue.push(from);
  previous[from] = from;
  while (!queue.empty() && previous[to] < 0) {
    const int t = queue.front();
    queue.pop();
    for (int k = 0; k < 3; ++k) {
      for (int u : on_edge[std::minmax(mesh.triangles(t, k), mesh.triangles(t, (k + 1) % 3))]) {
        const bool allowed = u == to || !(mesh.triangles.row(u).array() == avoid).any();
        if (previous[u] < 0 && allowed) previous[u] = t, queue.push(u);
      }
    }
  }
  std::vector<int> path;
  for (int t = to; t != from; t = previous[t]) path.push_back(t);
  path.push_back(from);
  return path;
}

// A sphere (642 vertices) with 15 holes: the 12 stars of the icosahedron's corners (five sides
// each); two triangles apart at a vertex v, so two holes share v; two triangles apart at a vertex
// w joined by a path of triangles around w, so one hole passes w twice. Prepared as the command
// line does (the stars' centres are dropped).
TriangleMesh holed_sphere() {
  const TriangleMesh sphere = fixtures::icosphere(3);
  std::vector<bool> removed(sphere.triangles.rows(), false);
  for (int corner = 0; corner < 12; ++corner)
    for (int t : star(sphere, corner)) removed[t] = true;
  const auto [a, b] = apart_at(sphere, nearest_vertex(sphere, {1, 1, 1}));
  removed[a] = removed[b] = true;
  const int w = nearest_vertex(sphere, {-1, -1, -1});
  const auto [c, d] = apart_at(sphere, w);
  for (int t : triangle_path(sphere, c, d, w)) removed[t] = true;
  TriangleMesh holed;
  holed.vertices = sphere.vertices;
  holed.triangles.resize(std::count(removed.begin(), removed.end(), false), 3);
  for (int t = 0, kept = 0; t < sphere.triangles.rows(); ++t)
    if (!removed[t]) holed.triangles.row(kept++) = sphere.triangles.row(t);
  return prepare_mesh(holed).mesh;
}

// Sides of each triangle as (from, to): each once, with its reverse, iff the surface is closed,
// edge-manifold and consistently oriented.
std::map<std::pair<int, int>, int> side_counts(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> sides;
  for (int t = 0; t < mesh.triangles.rows(); ++t)
    for (int k = 0; k < 3; ++k) ++sides[{mesh.triangles(t, k), mesh.triangles(t, (k + 1) % 3)}];
  return sides;
}

// Closed, manifold, oriented, every vertex used, and a sphere again (V - E + F = 2): each hole
// was closed by a disk, none pinched a vertex (OpenMesh would have cut off triangles there).
void expect_closed_sphere(const TriangleMesh& mesh) {
  validate_mesh(mesh);
  const auto sides = side_counts(mesh);
  for (const auto& [side, count] : sides) {
    EXPECT_EQ(count, 1) << "side " << side.first << "-" << side.second;
    EXPECT_EQ(sides.count({side.second, side.first}), 1u)
        << "side " << side.first << "-" << side.second;
  }
  std::vector<bool> used(mesh.vertices.rows(), false);
  for (int t = 0; t < mesh.triangles.rows(); ++t)
    for (int k = 0; k < 3; ++k) used[mesh.triangles(t, k)] = true;
  EXPECT_EQ(std::count(used.begin(), used.end(), false), 0);
  EXPECT_EQ(
      mesh.vertices.rows() - static_cast<Eigen::Index>(sides.size()) / 2 + mesh.triangles.rows(),
      2);
}

}  // namespace

// The holes keep at least three vertices each (more than the target in all), so the collapses
// stall; closed, the sphere goes down to the target.
TEST(QemSimplification, ClosesHolesThatStallTheCollapses) {
  const TriangleMesh holed = holed_sphere();
  const QemSimplification result = simplify_qem(holed, 30);
  EXPECT_GT(result.open_stop, 30);
  EXPECT_EQ(result.closed_holes, 15);
  EXPECT_EQ(result.unclosed_holes, 0);
  EXPECT_GT(result.fill_triangles, 0);
  EXPECT_EQ(result.mesh.vertices.rows(), 30);
  expect_closed_sphere(result.mesh);
}

// Holes that do not stall the collapses stay open: the baseline changes only where it must.
TEST(QemSimplification, LeavesHolesOpenWhenTheTargetIsReached) {
  const TriangleMesh sphere = fixtures::icosphere(3);
  const QemSimplification closed = simplify_qem(sphere, 30);
  EXPECT_EQ(closed.mesh.vertices.rows(), 30);
  EXPECT_EQ(closed.open_stop, 0);
  EXPECT_EQ(closed.closed_holes, 0);
  expect_closed_sphere(closed.mesh);

  const std::vector<int> hole = star(sphere, 0);
  TriangleMesh open = sphere;
  open.triangles.resize(sphere.triangles.rows() - static_cast<Eigen::Index>(hole.size()), 3);
  for (int t = 0, kept = 0; t < sphere.triangles.rows(); ++t)
    if (std::find(hole.begin(), hole.end(), t) == hole.end())
      open.triangles.row(kept++) = sphere.triangles.row(t);
  const QemSimplification result = simplify_qem(prepare_mesh(open).mesh, 30);
  EXPECT_EQ(result.mesh.vertices.rows(), 30);
  EXPECT_EQ(result.open_stop, 0);
  EXPECT_EQ(result.closed_holes, 0);
  const auto sides = side_counts(result.mesh);
  int open_sides = 0;
  for (const auto& [side, count] : sides) open_sides += sides.count({side.second, side.first}) == 0;
  EXPECT_GE(open_sides, 3);
}
