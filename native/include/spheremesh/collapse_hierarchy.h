#pragma once
// The record of a whole decimation (paper §5): a binary forest whose leaves are the input
// vertices and whose internal nodes are the spheres made by collapses, in collapse order.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "spheremesh/sphere_mesh.h"
#include "spheremesh/triangle_mesh.h"

namespace spheremesh {

/// Parameters of the decimation; stored with the hierarchy so that a refit uses the same ones.
struct DecimationOptions {
  double sigma = 1.0;        // importance of curvature (paper §3.2); 0 = plain area weights
  double enrichment = 0.0;   // neighbourhood enrichment distance, fraction of the bbox diagonal
  // Weight of a pull of each sphere's centre toward its region's vertices, relative to the plane
  // terms: keeps tube fits on the axis and chains on tubes (see docs/design.md, Point pull); 0 = plain SQEM.
  double point_pull = 1e-2;
  bool prevent_flips = true; // reject collapses that flip a surviving triangle
  int target_spheres = 0;    // stop at this many spheres; 0 = record the whole hierarchy
};

/// The similarity that maps the input into the unit-diagonal box the engine computes in:
/// normalised = (x - centre) / scale. Keeps every conditioning test scale-free.
struct Normalization {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double scale = 1.0;  // the input's bounding-box diagonal (1 for a degenerate box)
};

/// How far a vertex may lie from the frame a hierarchy was built in, in its diagonals, for a
/// refit or in stored data: farther is no deformation, and the frame's quadrics would overflow.
constexpr double kFrameReach = 1e6;

struct CollapseHierarchy {
  TriangleMesh mesh;               // the prepared mesh the hierarchy was built on (input units)
  DecimationOptions options;
  Normalization normalization;
  Eigen::VectorXd importance;      // K_sigma per vertex, kept fixed across refits
  int leaf_count = 0;              // #V; node i < leaf_count is vertex i
  // Collapse k merges children[k][0] and children[k][1] into node leaf_count + k.
  std::vector<std::array<int, 2>> children;
  std::vector<double> collapse_cost;  // per collapse, in normalised units (bbox diagonal 1)
  std::vector<int> parent;            // per node, -1 for a root
  Spheres node_spheres;               // per node (leaves: the vertex, radius 0), input units

  int collapse_count() const { return static_cast<int>(children.size()); }
  int node_count() const { return leaf_count + collapse_count(); }
  /// The fewest spheres any level has (one per part the decimation could not merge).
  int min_spheres() const { return leaf_count - collapse_count(); }
};

/// A level of the hierarchy: the sphere-mesh after leaf_count - k collapses.
struct SphereMeshLevel {
  SphereMesh sphere_mesh;
  std::vector<int> vertex_sphere;  // per mesh vertex: the sphere of the region it belongs to
  std::vector<int> sphere_node;    // per sphere: its node in the hierarchy
};

/// The level with `sphere_count` spheres, in O(#V + #F) without re-decimating. Throws
/// InputError unless min_spheres() <= sphere_count <= leaf_count.
SphereMeshLevel extract_level(const CollapseHierarchy& hierarchy, int sphere_count);

/// The complex induced on `sphere_count` regions: every mesh triangle mapped through
/// vertex_sphere (3 distinct spheres: triangle, 2: wire edge unless in a triangle, 1: nothing).
/// Triangles met twice (either orientation) are kept once.
void induce_complex(const Triangles& mesh_triangles, const std::vector<int>& vertex_sphere,
                    Edges& wire_edges, Triangles& triangles);

}  // namespace spheremesh
