"""Blender objects that show one level of a sphere-mesh, built in bulk from numpy arrays.

One collection per source object holds four objects, tagged with DISPLAY_PART: the spheres
(red, one merged mesh of icospheres), the wire edges (yellow tubes), the triangles (blue) and the
interpolated boundary surface (grey), the paper's colours. Their coordinates are the
hierarchy's, in world space; they are children of the source object, through the inverse of
its matrix at the last fit, so they sit on the mesh and follow it when it moves.
"""
import bpy
import numpy as np
from mathutils import Matrix

from . import mesh_arrays, session_state
from .core.display_geometry import spheres_geometry, tubes_geometry
from .core.names import DISPLAY_PART, SOURCE_PROPERTY

COLOURS = {
    "spheres": (0.80, 0.08, 0.06, 1.0),
    "edges": (0.95, 0.80, 0.10, 1.0),
    "triangles": (0.10, 0.30, 0.90, 1.0),
    "boundary": (0.75, 0.75, 0.75, 0.35),
}
VISIBILITY_SETTING = {part: "show_" + part for part in ("spheres", "edges", "triangles")}
VISIBILITY_SETTING["boundary"] = "show_boundary"


def material(part):
    """The shared material of a display part (viewport colour and Principled base colour)."""
    name = "Sphere Mesh " + part.capitalize()
    existing = bpy.data.materials.get(name)
    if existing is not None:
        return existing
    colour = COLOURS[part]
    created = bpy.data.materials.new(name)
    created.diffuse_color = colour
    if bpy.app.version < (5, 0, 0):  # materials always use nodes from 5.0 on
        created.use_nodes = True
    shader = created.node_tree.nodes.get("Principled BSDF")
    shader.inputs["Base Color"].default_value = colour
    if colour[3] < 1.0:
        shader.inputs["Alpha"].default_value = colour[3]
        if hasattr(created, "surface_render_method"):  # 4.2+: EEVEE Next's settings
            created.surface_render_method = "BLENDED"
            created.use_transparency_overlap = False
        else:
            created.blend_method = "BLEND"
            created.show_transparent_back = False
    return created


def _display_collection(source):
    settings = source.sphere_meshes
    collection = settings.display
    if collection is None:
        collection = bpy.data.collections.new(source.name + " Sphere Mesh")
        bpy.context.scene.collection.children.link(collection)
        settings.display = collection
    return collection


def _add_part(collection, source, part, mesh):
    mesh.materials.append(material(part))
    obj = bpy.data.objects.new(mesh.name, mesh)
    obj[DISPLAY_PART] = part
    obj[SOURCE_PROPERTY] = source
    obj.parent = source
    obj.matrix_parent_inverse = Matrix(np.linalg.inv(session_state.fit_matrix(source)).tolist())
    obj.hide_select = True  # the artist grabs the rig's handles, not the display
    collection.objects.link(obj)
    return obj


def remove_display(source):
    """Deletes the display collection of `source`, its objects and their meshes."""
    collection = source.sphere_meshes.display
    if collection is None:
        return
    _remove_parts(collection)
    bpy.data.collections.remove(collection)


def _remove_parts(collection, parts=None):
    """Deletes the display objects (of the given parts; all by default) and their meshes."""
    for obj in list(collection.objects):
        if parts is not None and obj[DISPLAY_PART] not in parts:
            continue
        mesh = obj.data
        bpy.data.objects.remove(obj)
        if mesh is not None and mesh.users == 0:
            bpy.data.meshes.remove(mesh)


def build_display(source, spheres, edges, triangles):
    """(Re)builds the display of `source` for one level, without its surface (set_boundary).

    spheres: (k, 4) float centres and radii; edges: (e, 2) and triangles: (t, 3) sphere indices.
    Parts with nothing to show (no edges, say) are left out."""
    collection = _display_collection(source)
    _remove_parts(collection)
    spheres = np.asarray(spheres, dtype=np.float64).reshape(-1, 4)
    edges = np.asarray(edges, dtype=np.int32).reshape(-1, 2)
    triangles = np.asarray(triangles, dtype=np.int32).reshape(-1, 3)
    name = source.name
    parts = [("spheres", mesh_arrays.new_mesh(name + " Spheres", *spheres_geometry(spheres), smooth=True))]
    if len(edges):
        parts.append(("edges", mesh_arrays.new_mesh(name + " Edges", *tubes_geometry(spheres, edges), smooth=True)))
    if len(triangles):
        parts.append(("triangles", mesh_arrays.new_mesh(name + " Triangles", spheres[:, :3], triangles)))
    for part, mesh in parts:
        _add_part(collection, source, part, mesh)
    apply_visibility(source.sphere_meshes)


def has_boundary(source):
    collection = source.sphere_meshes.display
    return collection is not None and any(obj[DISPLAY_PART] == "boundary" for obj in collection.objects)


def set_boundary(source, vertices, triangles):
    """Replaces the surface part of the display of `source` with the (n, 3) vertices and
    (m, 3) triangles of the interpolated surface."""
    collection = _display_collection(source)
    _remove_parts(collection, parts={"boundary"})
    _add_part(collection, source, "boundary",
              mesh_arrays.new_mesh(source.name + " Surface", vertices, triangles, smooth=True))
    apply_visibility(source.sphere_meshes)


def apply_visibility(settings):
    """Shows or hides each display part as the settings' toggles say."""
    collection = settings.display
    if collection is None:
        return
    for obj in collection.objects:
        hidden = not getattr(settings, VISIBILITY_SETTING[obj[DISPLAY_PART]])
        obj.hide_viewport = hidden
        obj.hide_render = hidden
