#pragma once
// Shared by the binding files: each adds one area of the library to the module; module.cpp
// calls them in order. Conversions only: nothing numerical lives here.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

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
using IntArray = pybind11::array_t<int, pybind11::array::c_style | pybind11::array::forcecast>;

/// Views a numpy array as #rows x `columns` without copying (after at most one dtype
/// conversion); raises ValueError naming `what` and the shape found otherwise.
spheremesh::Vertices vertices_from_array(const DoubleArray& array, const char* what);
spheremesh::Triangles triangles_from_array(const IntArray& array, const char* what);

/// A sphere-mesh from (k, 4) spheres, (e, 2) wire edges and (t, 3) triangles; ValueError on a
/// wrong shape.
spheremesh::SphereMesh sphere_mesh_from_arrays(const DoubleArray& spheres, const IntArray& edges,
                                               const IntArray& triangles);

void bind_approximation(pybind11::module_& module);
void bind_skinning(pybind11::module_& module);
void bind_geometry(pybind11::module_& module);
