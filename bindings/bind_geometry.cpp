// Binds the sphere-mesh's geometry: its boundary mesh (the interpolated surface the add-on
// shows) and the paper's error measures against an input mesh (what `spheremesh evaluate` prints).
#include <pybind11/eigen.h>

#include "bindings.h"
#include "spheremesh/approximation_error.h"
#include "spheremesh/boundary_mesh.h"
#include "spheremesh/mesh_preparation.h"

namespace py = pybind11;
using namespace spheremesh;

void bind_geometry(py::module_& m) {
  m.def("boundary_mesh",
        [](const DoubleArray& spheres, const IndexArray& edges, const IndexArray& triangles,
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
        "the bounding box, in [2, 512]; ValueError outside.");

  const ErrorSampling default_sampling;
  m.def("approximation_error",
        [](const DoubleArray& input_vertices, const IndexArray& input_triangles, const DoubleArray& spheres,
           const IndexArray& edges, const IndexArray& triangles, int samples, int resolution) {
          TriangleMesh raw_input{vertices_from_array(input_vertices, "input_vertices"), {}};
          raw_input.triangles = triangles_from_array(input_triangles, "input_triangles", raw_input.vertices.rows());
          const SphereMesh sphere_mesh = sphere_mesh_from_arrays(spheres, edges, triangles);
          ApproximationError error;
          {
            py::gil_scoped_release release;
            // As `spheremesh evaluate`: the input is prepared first, so unreferenced vertices
            // neither widen the diagonal nor count as surface points.
            error = measure_error(prepare_mesh(raw_input).mesh, sphere_mesh, ErrorSampling{samples, resolution});
          }
          const double percent = 100.0 / error.bounding_box_diagonal;
          py::dict result;
          result["hausdorff"] = error.hausdorff * percent;
          result["m12"] = error.mean_input_to_approximation * percent;
          result["m21"] = error.mean_approximation_to_input * percent;
          return result;
        },
        py::arg("input_vertices"), py::arg("input_triangles"), py::arg("spheres"), py::arg("edges"),
        py::arg("triangles"), py::arg("samples") = default_sampling.samples,
        py::arg("resolution") = default_sampling.boundary_resolution,
        "Hausdorff distance and mean distances input -> sphere-mesh (m12) and sphere-mesh -> "
        "input (m21), in percent of the input's bounding-box diagonal: a dict with keys "
        "'hausdorff', 'm12', 'm21', as `spheremesh evaluate --json`. ValueError on a wrong "
        "shape, an input without area, samples outside [1, 1e7] or a resolution outside [2, 512].");
}
