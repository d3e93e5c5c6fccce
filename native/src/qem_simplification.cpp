// OpenMesh's DecimaterT with ModQuadricT (priority, unbounded error) and ModNormalFlippingT
// (veto of collapses that turn a face over).
#include "spheremesh/qem_simplification.h"

#include <string>
#include <vector>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>

#include "spheremesh/errors.h"

namespace spheremesh {

namespace {

using OpenMeshTriangles = OpenMesh::TriMesh_ArrayKernelT<>;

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

}  // namespace

TriangleMesh simplify_qem(const TriangleMesh& mesh, int vertex_count) {
  validate_mesh(mesh);
  if (vertex_count < 4) {
    throw InputError("the QEM target of " + std::to_string(vertex_count) + " vertices is below 4");
  }
  if (mesh.vertices.rows() <= vertex_count) return mesh;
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

}  // namespace spheremesh
