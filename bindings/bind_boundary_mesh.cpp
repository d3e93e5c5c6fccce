// Binds the boundary mesh of a sphere-mesh's union: the interpolated surface the add-on shows.
#include <pybind11/eigen.h>

#include "bindings.h"
#include "spheremesh/boundary_mesh.h"

namespace py = pybind11;
using namespace spheremesh;

void bind_boundary_mesh(py::module_& m) {
  m.def("boundary_mesh",
        [](const DoubleArray& spheres, const IntArray& edges, const IntArray& triangles,
           int resolution) {
          const SphereMesh sphere_mesh = sphere_mesh_from_arrays(spheres, edges, triangles);
          BoundaryMesh boundary;
          {
            py::gil_scoped_release release;
            boundary = boundary_mesh(sphere_mesh, resolution);
          }
          return py::make_tuple(std::move(boundary.mesh.vertices), std::move(boundary.mesh.triangles));
        },
        py::arg("spheres"), py::arg("edges"), py::arg("triangles"), py::arg("resolution") = 64,
        "The closed surface of the union of spheres, round cones and slabs: (vertices (n, 3) "
        "float64, triangles (m, 3) int32). `resolution`: grid cells along the longest side of "
        "the bounding box, in [2, 2048]; ValueError outside.");
}
