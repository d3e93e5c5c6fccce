"""Blender meshes to and from flat numpy arrays, in bulk (foreach_get / foreach_set)."""
import bpy
import numpy as np

from .core import topology


def vertex_positions(mesh):
    """(#V, 3) float64 vertex positions in the object's local space."""
    positions = np.empty(len(mesh.vertices) * 3, dtype=np.float64)
    mesh.vertices.foreach_get("co", positions)
    return positions.reshape(-1, 3)


def set_vertex_positions(mesh, positions):
    mesh.vertices.foreach_set("co", np.ascontiguousarray(positions, dtype=np.float32).ravel())
    mesh.update()


def triangles(mesh):
    """(#T, 3) int32 vertex indices of Blender's triangulation of the faces."""
    mesh.calc_loop_triangles()
    corners = np.empty(len(mesh.loop_triangles) * 3, dtype=np.int32)
    mesh.loop_triangles.foreach_get("vertices", corners)
    return corners.reshape(-1, 3)


def deformed_positions(obj, depsgraph):
    """(#V, 3) positions of `obj` as evaluated in `depsgraph`; its modifiers must keep the
    vertex count (deforming ones only), so that positions still match vertices."""
    evaluated = obj.evaluated_get(depsgraph)
    mesh = evaluated.to_mesh()
    try:
        return vertex_positions(mesh)
    finally:
        evaluated.to_mesh_clear()


def face_topology(mesh):
    """The core.topology fingerprint of the mesh's faces."""
    sizes = np.empty(len(mesh.polygons), dtype=np.int32)
    mesh.polygons.foreach_get("loop_total", sizes)
    corners = np.empty(len(mesh.loops), dtype=np.int32)
    mesh.loops.foreach_get("vertex_index", corners)
    return topology.fingerprint(len(mesh.vertices), sizes, corners)


class WorldMesh:
    """An object's mesh as the viewport shows it (its modifiers evaluated), in world space:
    vertices (#V, 3) float64, triangles (#T, 3) int32 outward (a mirroring transform's winding
    turned back), the topology fingerprint, and the 4x4 object matrix they were taken under."""

    def __init__(self, obj, depsgraph):
        evaluated = obj.evaluated_get(depsgraph)
        mesh = evaluated.to_mesh()
        try:
            self.matrix_world = np.array(evaluated.matrix_world, dtype=np.float64)
            self.vertices = topology.world_positions(vertex_positions(mesh), self.matrix_world)
            self.triangles = topology.world_triangles(triangles(mesh), self.matrix_world)
            self.topology = face_topology(mesh)
        finally:
            evaluated.to_mesh_clear()


def new_mesh(name, vertices, triangles=None, edges=None, smooth=False):
    """A mesh datablock from (n, 3) vertices and optional (t, 3) triangles or (e, 2) edges."""
    mesh = bpy.data.meshes.new(name)
    mesh.vertices.add(len(vertices))
    mesh.vertices.foreach_set("co", np.ascontiguousarray(vertices, dtype=np.float32).ravel())
    if edges is not None and len(edges):
        mesh.edges.add(len(edges))
        mesh.edges.foreach_set("vertices", np.ascontiguousarray(edges, dtype=np.int32).ravel())
    if triangles is not None and len(triangles):
        count = len(triangles)
        mesh.loops.add(count * 3)
        mesh.loops.foreach_set("vertex_index", np.ascontiguousarray(triangles, dtype=np.int32).ravel())
        mesh.polygons.add(count)
        mesh.polygons.foreach_set("loop_start", np.arange(0, count * 3, 3, dtype=np.int32))
        if not bpy.types.MeshPolygon.bl_rna.properties["loop_total"].is_readonly:  # before 3.6
            mesh.polygons.foreach_set("loop_total", np.full(count, 3, dtype=np.int32))
        mesh.polygons.foreach_set("use_smooth", np.full(count, smooth, dtype=bool))
    mesh.update(calc_edges=True)
    return mesh
