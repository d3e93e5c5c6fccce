#pragma once
// Shared by the binding files: each adds one area of the library to the module; module.cpp
// calls them in order. Conversions only: nothing numerical lives here.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>

#include <string>
#include <vector>

#include "spheremesh/collapse_hierarchy.h"
#include "spheremesh/hierarchy_refit.h"
#include "spheremesh/sphere_mesh.h"
#include "spheremesh/triangle_mesh.h"

/// What Python holds as `Hierarchy`: the record plus the map from the caller's vertices to the
/// prepared ones (the engine welds duplicates and drops unreferenced vertices).
struct PythonHierarchy {
  spheremesh::CollapseHierarchy hierarchy;
  std::vector<int> prepared_vertex;  // per caller vertex: prepared vertex or -1
  std::string report;                // what mesh preparation found
  spheremesh::HierarchyRefitter refitter;  // its workspace, kept for the session's refits
};

using DoubleArray = pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>;
/// Indices: any integer dtype, read as it is by index_rows_from_array (no cast that could wrap).
using IndexArray = pybind11::array;
using IndexRows = Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Views a numpy array as #rows x 3 without copying (after at most one dtype conversion);
/// raises ValueError naming `what` and the shape found otherwise.
spheremesh::Vertices vertices_from_array(const DoubleArray& array, const char* what);

/// An (n, columns) array of indices (columns = 0: an (n,) array, read as n x 1) as ints, each
/// in [minimum, limit). Raises ValueError naming `what` on a wrong shape, a dtype that is not
/// an integer one (an empty array of any dtype is fine), or an entry out of range, e.g.
/// "triangles[3, 1] = 4294967297 is not in [0, 4)": an int64 index is never wrapped to int32.
IndexRows index_rows_from_array(const IndexArray& array, const char* what, int columns, long long limit,
                                long long minimum = 0);

/// Triangles of a mesh with `vertex_count` vertices, as index_rows_from_array.
spheremesh::Triangles triangles_from_array(const IndexArray& array, const char* what, long long vertex_count);

/// A sphere-mesh from (k, 4) spheres, (e, 2) wire edges and (t, 3) triangles; ValueError on a
/// wrong shape or an index that is not a sphere's.
spheremesh::SphereMesh sphere_mesh_from_arrays(const DoubleArray& spheres, const IndexArray& edges,
                                               const IndexArray& triangles);

void bind_approximation(pybind11::module_& module);
void bind_skinning(pybind11::module_& module);
void bind_geometry(pybind11::module_& module);
