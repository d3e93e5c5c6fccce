// Binds the rig half of the library: hierarchy refit, skinning weights, deformation.
// Arrays in and out are numpy; everything numerical is in the core library.
#include <pybind11/eigen.h>

#include <string>

#include "bindings.h"
#include "spheremesh/deformation.h"
#include "spheremesh/errors.h"
#include "spheremesh/hierarchy_refit.h"
#include "spheremesh/skinning_weights.h"

namespace py = pybind11;
using namespace spheremesh;

namespace {

using WeightRows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Caller vertices (the array the Hierarchy was built from) -> prepared vertices.
Vertices prepared_positions(const PythonHierarchy& h, const Vertices& caller) {
  if (caller.rows() != static_cast<Eigen::Index>(h.prepared_vertex.size()))
    throw py::value_error("vertices must be (" + std::to_string(h.prepared_vertex.size()) +
                          ", 3) like the array the Hierarchy was built from, got (" +
                          std::to_string(caller.rows()) + ", 3)");
  Vertices prepared = h.hierarchy.mesh.vertices;
  for (size_t i = 0; i < h.prepared_vertex.size(); ++i)
    if (h.prepared_vertex[i] >= 0) prepared.row(h.prepared_vertex[i]) = caller.row(i);
  return prepared;
}

py::tuple weights_of(const SkinningSolver& solver, const DoubleArray& spheres,
                     const IndexArray& edges, const IndexArray& triangles,
                     const IndexArray& vertex_sphere, const DoubleArray& vertices, int max_influences) {
  SphereMeshLevel level;
  level.sphere_mesh = sphere_mesh_from_arrays(spheres, edges, triangles);
  const IndexRows sphere_of = index_rows_from_array(vertex_sphere, "vertex_sphere", 0, level.sphere_mesh.spheres.rows());
  level.vertex_sphere.assign(sphere_of.data(), sphere_of.data() + sphere_of.size());
  const Vertices positions = vertices_from_array(vertices, "vertices");
  SkinningWeights w;
  {
    py::gil_scoped_release release;
    w = solver.weights(level, positions, max_influences);
  }
  return py::make_tuple(IndexRows(std::move(w.primitives)), WeightRows(std::move(w.weights)));
}

}  // namespace

SphereMesh sphere_mesh_from_arrays(const DoubleArray& spheres, const IndexArray& edges,
                                   const IndexArray& triangles) {
  if (spheres.ndim() != 2 || spheres.shape(1) != 4)
    throw py::value_error("spheres must be a (k, 4) array");
  SphereMesh sphere_mesh;
  sphere_mesh.spheres = Eigen::Map<const Spheres>(spheres.data(), spheres.shape(0), 4);
  sphere_mesh.edges = index_rows_from_array(edges, "edges", 2, spheres.shape(0));
  sphere_mesh.triangles = index_rows_from_array(triangles, "triangles", 3, spheres.shape(0));
  return sphere_mesh;
}

void bind_skinning(py::module_& m) {
  m.def("refit",
        [](PythonHierarchy& h, const DoubleArray& vertices) {
          const Vertices prepared = prepared_positions(h, vertices_from_array(vertices, "vertices"));
          py::gil_scoped_release release;
          h.refitter.refit(h.hierarchy, prepared);
        },
        py::arg("hierarchy"), py::arg("vertices"),
        "Refits every sphere of `hierarchy` to new positions of its input vertices.");

  m.def("control_primitive_count",
        [](const DoubleArray& spheres, const IndexArray& edges, const IndexArray& triangles) {
          return control_primitive_count(sphere_mesh_from_arrays(spheres, edges, triangles));
        },
        py::arg("spheres"), py::arg("edges"), py::arg("triangles"));

  py::class_<SkinningSolver>(m, "SkinningSolver",
                             "Screened-Laplacian skinning weights; factors the mesh once.")
      .def(py::init([](const DoubleArray& vertices, const IndexArray& triangles, double spread) {
             TriangleMesh mesh{vertices_from_array(vertices, "vertices"), {}};
             mesh.triangles = triangles_from_array(triangles, "triangles", mesh.vertices.rows());
             py::gil_scoped_release release;
             return SkinningSolver(mesh, spread);
           }),
           py::arg("vertices"), py::arg("triangles"), py::arg("spread") = kDefaultSpread)
      .def_property_readonly("vertex_count", &SkinningSolver::vertex_count)
      .def_property_readonly("spread", &SkinningSolver::spread)
      .def("weights", &weights_of, py::arg("spheres"), py::arg("edges"), py::arg("triangles"),
           py::arg("vertex_sphere"), py::arg("vertices"), py::arg("max_influences") = 4);

  m.def("primitive_transforms",
        [](const DoubleArray& spheres, const IndexArray& edges, const IndexArray& triangles,
           const DoubleArray& translations, const DoubleArray& rotations, const DoubleArray& scales) {
          const SphereMesh sphere_mesh = sphere_mesh_from_arrays(spheres, edges, triangles);
          if (rotations.ndim() != 2 || rotations.shape(1) != 4)
            throw py::value_error("rotations must be a (k, 4) array of quaternions (w, x, y, z)");
          if (scales.ndim() != 1) throw py::value_error("scales must be a (k,) array");
          SphereTransforms transforms;
          transforms.translations = vertices_from_array(translations, "translations");
          transforms.rotations = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor>>(
              rotations.data(), rotations.shape(0), 4);
          transforms.scales = Eigen::Map<const Eigen::VectorXd>(scales.data(), scales.shape(0));
          const PrimitiveTransforms result = primitive_transforms(sphere_mesh, transforms);
          // (P, 12) row-major is (P, 3, 4) [A | b] per primitive.
          py::array_t<double> out({static_cast<py::ssize_t>(result.rows()), py::ssize_t{3}, py::ssize_t{4}});
          std::copy(result.data(), result.data() + result.size(), out.mutable_data());
          return out;
        },
        py::arg("spheres"), py::arg("edges"), py::arg("triangles"), py::arg("translations"),
        py::arg("rotations"), py::arg("scales"));

  m.def("blend_skin",
        [](const DoubleArray& rest, const IndexArray& primitives, const DoubleArray& weights,
           const DoubleArray& transforms) {
          if (primitives.ndim() != 2 || weights.ndim() != 2)
            throw py::value_error("primitives and weights must be (n, K) arrays");
          if (transforms.ndim() != 3 || transforms.shape(1) != 3 || transforms.shape(2) != 4)
            throw py::value_error("transforms must be a (P, 3, 4) array");
          const Vertices rest_vertices = vertices_from_array(rest, "rest_vertices");
          SkinningWeights w;
          // -1: an unused slot (weight 0).
          w.primitives = index_rows_from_array(primitives, "primitives", primitives.shape(1), transforms.shape(0), -1);
          w.weights = Eigen::Map<const WeightRows>(weights.data(), weights.shape(0), weights.shape(1));
          const PrimitiveTransforms affine =
              Eigen::Map<const PrimitiveTransforms>(transforms.data(), transforms.shape(0), 12);
          py::gil_scoped_release release;
          return blend_skin(rest_vertices, w, affine);
        },
        py::arg("rest_vertices"), py::arg("primitives"), py::arg("weights"), py::arg("transforms"));
}
