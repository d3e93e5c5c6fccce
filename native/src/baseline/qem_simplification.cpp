// OpenMesh's DecimaterT with ModQuadricT (priority, unbounded error) and ModNormalFlippingT
// (veto of collapses that turn a face over); holes closed only when they stall it.
#include "spheremesh/qem_simplification.h"

#include <algorithm>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>

#include "spheremesh/errors.h"
#include "spheremesh/mesh_adjacency.h"

namespace spheremesh {

namespace {

using OpenMeshTriangles = OpenMesh::TriMesh_ArrayKernelT<>;

// Sides are numbered 3 t + k: triangle t's side from its corner k to corner k + 1.
int side_start(const TriangleMesh& mesh, int side) { return mesh.triangles(side / 3, side % 3); }

int triangles_on_edge(const MeshAdjacency& adjacency, int a, int b) {
  const auto begin = adjacency.neighbours.begin() + adjacency.neighbour_offsets[a];
  const auto end = adjacency.neighbours.begin() + adjacency.neighbour_offsets[a + 1];
  const auto it = std::lower_bound(begin, end, b);
  if (it == end || *it != b) return 0;
  return adjacency.edge_triangle_count[it - adjacency.neighbours.begin()];
}

// A hole side is a side no other triangle shares; one starts each fan of triangles about its
// start vertex a (turning the way they run). Returns the side c -> a that ends that fan, or -1
// when the turn meets a non-manifold or inconsistently oriented edge.
int fan_end(const TriangleMesh& mesh, const MeshAdjacency& adjacency, int side) {
  const int a = side_start(mesh, side);
  const int fan_size = adjacency.triangle_offsets[a + 1] - adjacency.triangle_offsets[a];
  for (int turn = 0; turn < fan_size; ++turn) {
    const int t = side / 3, into_a = 3 * t + (side % 3 + 2) % 3, c = side_start(mesh, into_a);
    const int count = triangles_on_edge(adjacency, a, c);
    if (count == 1) return into_a;
    if (count != 2) return -1;
    side = -1;  // the side a -> c of the other triangle on edge (a, c)
    for (int q = adjacency.triangle_offsets[a]; q < adjacency.triangle_offsets[a + 1]; ++q) {
      const int corner = adjacency.vertex_corners[q];
      if (corner / 3 != t && mesh.triangles(corner / 3, (corner % 3 + 1) % 3) == c) side = corner;
    }
    if (side < 0) return -1;
  }
  return -1;
}

// The holes as loops of vertices, in the order a closing triangle runs along them (the reverse of
// their triangles' sides). Each hole side starts a fan about its start vertex a; the hole comes
// into a along it and leaves along the end of the fan before, across the gap between the two.
// Where holes touch, a has several fans and the mesh does not say in which order they turn: they
// are taken in the order of their triangles (in any order each gap lies between two fans, so
// once every hole is closed a is manifold). A hole that passes a vertex twice is one loop through
// it twice. Loops through a side whose fan_end is -1 are left out and counted in `unfollowed`.
std::vector<std::vector<int>> hole_loops(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                                         int& unfollowed) {
  const int sides = 3 * static_cast<int>(mesh.triangles.rows());
  std::vector<char> on_hole(sides, 0);
  for (int side = 0; side < sides; ++side) {
    const int b = mesh.triangles(side / 3, (side % 3 + 1) % 3);
    on_hole[side] = triangles_on_edge(adjacency, side_start(mesh, side), b) == 1;
  }
  std::vector<int> next(sides, -1), fan_starts;  // hole side -> the one after it along its hole
  for (int a = 0; a < mesh.vertices.rows(); ++a) {
    fan_starts.clear();
    for (int q = adjacency.triangle_offsets[a]; q < adjacency.triangle_offsets[a + 1]; ++q)
      if (on_hole[adjacency.vertex_corners[q]]) fan_starts.push_back(adjacency.vertex_corners[q]);
    const size_t fans = fan_starts.size();
    for (size_t i = 0; i < fans; ++i)
      next[fan_starts[i]] = fan_end(mesh, adjacency, fan_starts[(i + fans - 1) % fans]);
  }
  std::vector<char> visited(sides, 0);
  std::vector<std::vector<int>> loops;
  for (int first = 0; first < sides; ++first) {
    if (!on_hole[first] || visited[first]) continue;
    std::vector<int> loop;
    int side = first;
    do {
      visited[side] = 1;
      loop.push_back(side_start(mesh, side));
      side = next[side];
    } while (side >= 0 && side != first && !visited[side]);
    if (side == first) {
      loops.push_back(std::move(loop));
    } else {
      ++unfollowed;
    }
  }
  return loops;
}

// Ear clipping, shortest new edge first, never along an edge that exists already (a third
// triangle on it would make it non-manifold) nor from a vertex to itself (a loop may pass it
// twice). Returns false when no ear is left to clip, the rest of the loop open.
bool close_loop(const Vertices& vertices, const MeshAdjacency& adjacency, std::vector<int> loop,
                std::set<std::pair<int, int>>& new_edges, std::vector<Eigen::Vector3i>& triangles) {
  while (loop.size() > 3) {
    const int n = static_cast<int>(loop.size());
    int ear = -1;
    double shortest = 0.0;
    for (int i = 0; i < n; ++i) {
      const int p = loop[(i + n - 1) % n], q = loop[(i + 1) % n];
      if (p == q || triangles_on_edge(adjacency, p, q) > 0 || new_edges.count(std::minmax(p, q))) {
        continue;
      }
      const double length = (vertices.row(p) - vertices.row(q)).squaredNorm();
      if (ear < 0 || length < shortest) ear = i, shortest = length;
    }
    if (ear < 0) return false;
    const int p = loop[(ear + n - 1) % n], q = loop[(ear + 1) % n];
    triangles.emplace_back(p, loop[ear], q);
    new_edges.insert(std::minmax(p, q));
    loop.erase(loop.begin() + ear);
  }
  triangles.emplace_back(loop[0], loop[1], loop[2]);
  return true;
}

// `mesh` with its holes closed; `result`'s counts say how many.
TriangleMesh close_holes(const TriangleMesh& mesh, QemSimplification& result) {
  const MeshAdjacency adjacency = mesh_adjacency(mesh);
  std::set<std::pair<int, int>> new_edges;
  std::vector<Eigen::Vector3i> added;
  for (const auto& loop : hole_loops(mesh, adjacency, result.unclosed_holes)) {
    const bool closed = close_loop(mesh.vertices, adjacency, loop, new_edges, added);
    ++(closed ? result.closed_holes : result.unclosed_holes);
  }
  result.fill_triangles = static_cast<int>(added.size());
  TriangleMesh closed = mesh;
  closed.triangles.conservativeResize(mesh.triangles.rows() + result.fill_triangles, 3);
  for (int i = 0; i < result.fill_triangles; ++i)
    closed.triangles.row(mesh.triangles.rows() + i) = added[i].transpose();
  return closed;
}

OpenMeshTriangles to_openmesh(const TriangleMesh& mesh) {
  OpenMeshTriangles result;
  std::vector<OpenMeshTriangles::VertexHandle> handles(mesh.vertices.rows());
  auto add_vertex = [&](int v) {
    return result.add_vertex({mesh.vertices(v, 0), mesh.vertices(v, 1), mesh.vertices(v, 2)});
  };
  for (int v = 0; v < mesh.vertices.rows(); ++v) handles[v] = add_vertex(v);
  for (int t = 0; t < mesh.triangles.rows(); ++t) {
    std::vector<OpenMeshTriangles::VertexHandle> corners = {
        handles[mesh.triangles(t, 0)], handles[mesh.triangles(t, 1)], handles[mesh.triangles(t, 2)]};
    if (result.add_face(corners).is_valid()) continue;
    // A non-manifold face: give it its own corners, as OpenMesh's readers do.
    for (int k = 0; k < 3; ++k) corners[k] = add_vertex(mesh.triangles(t, k));
    result.add_face(corners);
  }
  return result;
}

TriangleMesh from_openmesh(OpenMeshTriangles& mesh) {
  mesh.garbage_collection();
  TriangleMesh result;
  result.vertices.resize(static_cast<Eigen::Index>(mesh.n_vertices()), 3);
  for (const auto vertex : mesh.vertices()) {
    const auto& p = mesh.point(vertex);
    result.vertices.row(vertex.idx()) << p[0], p[1], p[2];
  }
  result.triangles.resize(static_cast<Eigen::Index>(mesh.n_faces()), 3);
  for (const auto face : mesh.faces()) {
    int k = 0;
    for (const auto vertex : mesh.fv_range(face)) result.triangles(face.idx(), k++) = vertex.idx();
  }
  return result;
}

TriangleMesh decimate(const TriangleMesh& mesh, int vertex_count) {
  OpenMeshTriangles openmesh = to_openmesh(mesh);
  OpenMesh::Decimater::DecimaterT<OpenMeshTriangles> decimater(openmesh);
  OpenMesh::Decimater::ModQuadricT<OpenMeshTriangles>::Handle quadric;
  OpenMesh::Decimater::ModNormalFlippingT<OpenMeshTriangles>::Handle normal_flipping;
  decimater.add(quadric);
  decimater.add(normal_flipping);
  decimater.module(quadric).unset_max_err();  // priority only: never refuse for error size
  decimater.initialize();
  decimater.decimate_to(static_cast<size_t>(vertex_count));
  return from_openmesh(openmesh);
}

}  // namespace

QemSimplification simplify_qem(const TriangleMesh& mesh, int vertex_count) {
  validate_mesh(mesh);
  if (vertex_count < 4) {
    throw InputError("the QEM target of " + std::to_string(vertex_count) + " vertices is below 4");
  }
  QemSimplification result;
  if (mesh.vertices.rows() <= vertex_count) {
    result.mesh = mesh;
    return result;
  }
  result.mesh = decimate(mesh, vertex_count);
  if (result.mesh.vertices.rows() <= vertex_count) return result;
  const TriangleMesh closed = close_holes(mesh, result);
  if (result.fill_triangles == 0) return result;
  result.open_stop = static_cast<int>(result.mesh.vertices.rows());
  result.mesh = decimate(closed, vertex_count);
  return result;
}

}  // namespace spheremesh
