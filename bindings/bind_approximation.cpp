// Binds mesh preparation, the decimation and its hierarchy: `Hierarchy`, `Level`, `Progress`.
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <atomic>
#include <cmath>
#include <sstream>
#include <type_traits>

#include "bindings.h"
#include "spheremesh/decimation.h"
#include "spheremesh/errors.h"
#include "spheremesh/hierarchy_file.h"
#include "spheremesh/level_refinement.h"
#include "spheremesh/mesh_preparation.h"

namespace py = pybind11;
using namespace spheremesh;

namespace {

std::string shape_of(const py::array& array) {
  std::ostringstream out;
  out << "(";
  for (py::ssize_t d = 0; d < array.ndim(); ++d) out << (d ? ", " : "") << array.shape(d);
  out << (array.ndim() == 1 ? ",)" : ")");
  return out.str();
}

void require_shape(const py::array& array, const char* what, int columns) {
  if (columns == 0 ? array.ndim() != 1 : array.ndim() != 2 || array.shape(1) != columns) {
    throw py::value_error(std::string(what) + " must be an (n" +
                          (columns ? ", " + std::to_string(columns) : std::string(",")) + ") array, got shape " +
                          shape_of(array));
  }
}

// Copies the entries of `array` (dtype T) into `out`, each checked to lie in [minimum, limit).
template <typename T>
void copy_indices(const py::array& array, const char* what, int columns, long long minimum, long long limit, int* out) {
  const auto typed = py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(array);  // same dtype: layout only
  const T* values = typed.data();
  for (py::ssize_t i = 0; i < typed.size(); ++i) {
    const T value = values[i];
    const bool in_range = std::is_signed_v<T> ? static_cast<long long>(value) >= minimum && static_cast<long long>(value) < limit
                                              : (minimum <= 0 || static_cast<unsigned long long>(value) >= static_cast<unsigned long long>(minimum)) &&
                                                    static_cast<unsigned long long>(value) < static_cast<unsigned long long>(limit);
    if (!in_range) {
      const std::string where = columns ? "[" + std::to_string(i / columns) + ", " + std::to_string(i % columns) + "]"
                                        : "[" + std::to_string(i) + "]";
      throw py::value_error(std::string(what) + where + " = " + std::to_string(value) + " is not in [" +
                            std::to_string(minimum) + ", " + std::to_string(limit) + ")");
    }
    out[i] = static_cast<int>(value);
  }
}

/// Progress shared with another Python thread: the worker writes, the UI polls and cancels.
struct Progress {
  std::atomic<double> fraction{0.0};
  std::atomic<bool> cancelled{false};
};

struct PythonLevel {
  SphereMeshLevel level;
  Eigen::VectorXi vertex_sphere;  // per caller vertex, -1 for vertices the engine dropped
};

ProgressCallback progress_callback(const py::object& progress) {
  if (progress.is_none()) return {};
  if (py::isinstance<Progress>(progress)) {
    Progress* shared = progress.cast<Progress*>();
    return [shared](double fraction) {
      shared->fraction = fraction;
      return !shared->cancelled.load();
    };
  }
  if (!PyCallable_Check(progress.ptr())) {
    throw py::type_error("progress must be None, a Progress or a callable f(fraction) -> bool");
  }
  return [progress](double fraction) {
    py::gil_scoped_acquire gil;
    const py::object answer = progress(fraction);
    return answer.is_none() || answer.cast<bool>();
  };
}

PythonHierarchy build(const DoubleArray& vertices, const IndexArray& triangles, double sigma,
                      double enrichment, double point_pull, bool prevent_flips,
                      const py::object& progress) {
  TriangleMesh mesh{vertices_from_array(vertices, "vertices"), {}};
  mesh.triangles = triangles_from_array(triangles, "triangles", mesh.vertices.rows());
  DecimationOptions options;
  options.sigma = sigma;
  options.enrichment = enrichment;
  options.point_pull = point_pull;
  options.prevent_flips = prevent_flips;
  const ProgressCallback callback = progress_callback(progress);
  PythonHierarchy result;
  py::gil_scoped_release release;
  PreparedMesh prepared = prepare_mesh(mesh);
  result.hierarchy = build_hierarchy(prepared.mesh, options, callback);
  result.prepared_vertex = std::move(prepared.prepared_vertex);
  result.report = prepared.report.summary();
  return result;
}

PythonLevel level_of(const PythonHierarchy& h, int sphere_count, int refine, double peak_weight) {
  if (refine < 0) throw py::value_error("refine must be at least 0");
  if (!(peak_weight >= 0.0 && std::isfinite(peak_weight))) throw py::value_error("peak_weight must be finite and at least 0");
  PythonLevel result;
  {
    py::gil_scoped_release release;
    result.level = extract_level(h.hierarchy, sphere_count);
    LevelRefinementOptions refinement;
    refinement.iterations = refine;
    refinement.peak_weight = peak_weight;
    if (refine > 0)
      refine_level_spheres(h.hierarchy.mesh, result.level.vertex_sphere, result.level.sphere_mesh, refinement);
  }
  result.vertex_sphere.resize(static_cast<Eigen::Index>(h.prepared_vertex.size()));
  for (size_t i = 0; i < h.prepared_vertex.size(); ++i) {
    const int p = h.prepared_vertex[i];
    result.vertex_sphere[i] = p < 0 ? -1 : result.level.vertex_sphere[p];
  }
  return result;
}

}  // namespace

spheremesh::Vertices vertices_from_array(const DoubleArray& array, const char* what) {
  require_shape(array, what, 3);
  return Eigen::Map<const Vertices>(array.data(), array.shape(0), 3);
}

IndexRows index_rows_from_array(const IndexArray& array, const char* what, int columns, long long limit,
                                long long minimum) {
  require_shape(array, what, columns);
  IndexRows rows(array.shape(0), std::max(columns, 1));
  if (array.size() == 0) return rows;
  const py::dtype dtype = array.dtype();
  const char kind = dtype.kind();
  const auto size = dtype.itemsize();
  int* out = rows.data();
  if (kind == 'i' && size == 1) copy_indices<int8_t>(array, what, columns, minimum, limit, out);
  else if (kind == 'i' && size == 2) copy_indices<int16_t>(array, what, columns, minimum, limit, out);
  else if (kind == 'i' && size == 4) copy_indices<int32_t>(array, what, columns, minimum, limit, out);
  else if (kind == 'i' && size == 8) copy_indices<int64_t>(array, what, columns, minimum, limit, out);
  else if (kind == 'u' && size == 1) copy_indices<uint8_t>(array, what, columns, minimum, limit, out);
  else if (kind == 'u' && size == 2) copy_indices<uint16_t>(array, what, columns, minimum, limit, out);
  else if (kind == 'u' && size == 4) copy_indices<uint32_t>(array, what, columns, minimum, limit, out);
  else if (kind == 'u' && size == 8) copy_indices<uint64_t>(array, what, columns, minimum, limit, out);
  else throw py::value_error(std::string(what) + " must hold integers, got dtype " + std::string(py::str(py::handle(dtype))));
  return rows;
}

spheremesh::Triangles triangles_from_array(const IndexArray& array, const char* what, long long vertex_count) {
  return index_rows_from_array(array, what, 3, vertex_count);
}

void bind_approximation(py::module_& m) {
  m.attr("LAST_FIT_STEPS") = LevelRefinementOptions().iterations;  // approximate's --refine default
  static py::exception<Cancelled> cancelled(m, "Cancelled", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const Cancelled& e) {
      PyErr_SetString(cancelled.ptr(), e.what());
    }
  });

  py::class_<Progress>(m, "Progress", "Progress of a build, shared with another thread.")
      .def(py::init<>())
      .def_property_readonly("fraction", [](const Progress& p) { return p.fraction.load(); })
      .def_property_readonly("cancelled", [](const Progress& p) { return p.cancelled.load(); })
      .def("cancel", [](Progress& p) { p.cancelled = true; }, "Ask the build to stop (it raises Cancelled).");

  py::class_<PythonLevel>(m, "Level", "A sphere-mesh level of a hierarchy.")
      .def_property_readonly("spheres", [](const PythonLevel& l) { return l.level.sphere_mesh.spheres; })
      .def_property_readonly("edges", [](const PythonLevel& l) { return l.level.sphere_mesh.edges; })
      .def_property_readonly("triangles", [](const PythonLevel& l) { return l.level.sphere_mesh.triangles; })
      .def_property_readonly("vertex_sphere", [](const PythonLevel& l) { return l.vertex_sphere; })
      .def_property_readonly("prepared_vertex_sphere", [](const PythonLevel& l) {
        return Eigen::Map<const Eigen::VectorXi>(l.level.vertex_sphere.data(), l.level.vertex_sphere.size()).eval();
      })
      .def_property_readonly("sphere_node", [](const PythonLevel& l) {
        return Eigen::Map<const Eigen::VectorXi>(l.level.sphere_node.data(), l.level.sphere_node.size()).eval();
      });

  py::class_<PythonHierarchy>(m, "Hierarchy", "The whole collapse hierarchy of a mesh.")
      .def(py::init(&build), py::arg("vertices"), py::arg("triangles"), py::arg("sigma") = 1.0,
           py::arg("enrichment") = 0.0, py::arg("point_pull") = DecimationOptions().point_pull,
           py::arg("prevent_flips") = true, py::arg("progress") = py::none())
      .def_property_readonly("min_spheres", [](const PythonHierarchy& h) { return h.hierarchy.min_spheres(); })
      .def_property_readonly("max_spheres", [](const PythonHierarchy& h) { return h.hierarchy.leaf_count; })
      .def_property_readonly("report", [](const PythonHierarchy& h) { return h.report; })
      .def_property_readonly("sigma", [](const PythonHierarchy& h) { return h.hierarchy.options.sigma; })
      .def_property_readonly("enrichment", [](const PythonHierarchy& h) { return h.hierarchy.options.enrichment; })
      .def_property_readonly("prepared_vertices", [](const PythonHierarchy& h) { return h.hierarchy.mesh.vertices; })
      .def_property_readonly("prepared_triangles", [](const PythonHierarchy& h) { return h.hierarchy.mesh.triangles; })
      .def_property_readonly("prepared_vertex", [](const PythonHierarchy& h) {
        return Eigen::Map<const Eigen::VectorXi>(h.prepared_vertex.data(), h.prepared_vertex.size()).eval();
      })
      .def_property_readonly("collapse_cost", [](const PythonHierarchy& h) {
        return Eigen::Map<const Eigen::VectorXd>(h.hierarchy.collapse_cost.data(), h.hierarchy.collapse_cost.size()).eval();
      })
      .def("level", &level_of, py::arg("spheres"), py::arg("refine") = 0,
           py::arg("peak_weight") = LevelRefinementOptions().peak_weight)
      .def("to_bytes", [](const PythonHierarchy& h) {
        return py::bytes(serialize_hierarchy(h.hierarchy, h.prepared_vertex));
      })
      .def_static("from_bytes", [](const py::bytes& data) {
        PythonHierarchy h;
        h.hierarchy = deserialize_hierarchy(std::string(data), h.prepared_vertex);
        return h;
      }, py::arg("data"));
}
