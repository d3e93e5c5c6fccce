"""Shared set-up for the headless add-on tests, the demo and the benchmark (run in `blender -b`).

Not a test itself (CTest runs tests/addon/test_*.py); scripts import it after putting this
folder on sys.path.
"""
import importlib
import os
import pathlib
import sys

import bpy
import numpy as np

REPOSITORY = pathlib.Path(__file__).resolve().parents[2]
BUNDLED_ELEPHANT = REPOSITORY / "data" / "elephant.off"
MESH_CACHE = pathlib.Path(os.environ.get("SPHEREMESH_MESH_DIR", pathlib.Path.home() / ".cache/spheremesh/meshes"))


def require_addon():
    """Fails loudly if the add-on is not enabled (`--addons` only warns), and says which Blender,
    Python, NumPy and add-on package run: tools/run_tests.sh lists these lines."""
    assert hasattr(bpy.types.Object, "sphere_meshes"), "the sphere_meshes add-on is not enabled"
    package = addon_module("native").__package__
    print(f"blender_scene: Blender {bpy.app.version_string}, Python {sys.version.split()[0]}, "
          f"NumPy {np.__version__}, add-on {package}", flush=True)


def addon_module(name):
    """The add-on's submodule `name`, whichever way it was installed: `sphere_meshes` as a legacy
    add-on, `bl_ext.<repository>.sphere_meshes` as an extension."""
    packages = [package for package in sys.modules
                if package == "sphere_meshes" or (package.startswith("bl_ext.") and package.endswith(".sphere_meshes"))]
    assert len(packages) == 1, f"expected one sphere_meshes package, found {packages}"
    return importlib.import_module(f"{packages[0]}.{name}")


def read_off(path):
    """(vertices (n, 3) float64, faces: list of index lists) of an ASCII OFF file."""
    words = pathlib.Path(path).read_text().split()
    header = 1 if words[0] == "OFF" else 0
    vertex_count, face_count = int(words[header]), int(words[header + 1])
    position = header + 3
    vertices = np.array(words[position:position + 3 * vertex_count], dtype=np.float64).reshape(-1, 3)
    position += 3 * vertex_count
    faces = []
    for _ in range(face_count):
        corners = int(words[position])
        faces.append([int(w) for w in words[position + 1:position + 1 + corners]])
        position += 1 + corners
    return vertices, faces


def add_mesh_object(name, vertices, faces):
    """A new mesh object in the scene, selected and active."""
    mesh = bpy.data.meshes.new(name)
    mesh.from_pydata(np.asarray(vertices).tolist(), [], faces)
    mesh.update()
    obj = bpy.data.objects.new(name, mesh)
    bpy.context.scene.collection.objects.link(obj)
    make_active(obj)
    return obj


def make_active(obj):
    for other in bpy.context.view_layer.objects:
        other.select_set(False)
    obj.select_set(True)
    bpy.context.view_layer.objects.active = obj


def load_mesh(path, name=None):
    vertices, faces = read_off(path)
    return add_mesh_object(name or pathlib.Path(path).stem, vertices, faces)


def empty_scene():
    """Removes the start-up objects (read_factory_settings would also drop the add-on)."""
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    bpy.context.view_layer.update()


def evaluated_positions(obj):
    """(n, 3) vertex positions of `obj` with its modifiers (the rig) applied."""
    depsgraph = bpy.context.evaluated_depsgraph_get()
    evaluated = obj.evaluated_get(depsgraph)
    mesh = evaluated.to_mesh()
    positions = np.empty(len(mesh.vertices) * 3)
    mesh.vertices.foreach_get("co", positions)
    evaluated.to_mesh_clear()
    return positions.reshape(-1, 3)


def world_positions(obj):
    """(n, 3) float64 evaluated vertex positions of `obj` in world space."""
    matrix = np.array(obj.matrix_world, dtype=np.float64)
    return evaluated_positions(obj) @ matrix[:3, :3].T + matrix[:3, 3]


def vertex_group_weights(obj):
    """(n, #groups) dense weight matrix of the object's vertex groups."""
    weights = np.zeros((len(obj.data.vertices), len(obj.vertex_groups)))
    for vertex in obj.data.vertices:
        for element in vertex.groups:
            weights[vertex.index, element.group] = element.weight
    return weights


def sphere_handles(obj):
    """The rig's sphere controls of `obj`, ordered by their `sphere_meshes_sphere` index."""
    rig = obj.sphere_meshes.rig
    handles = [child for child in rig.children if "sphere_meshes_sphere" in child]
    return sorted(handles, key=lambda handle: handle["sphere_meshes_sphere"])


def handle_spheres(obj):
    """(k, 4) world-space centres and radii of the rig's sphere handles of `obj`, in sphere
    order: what the artist sees of the rig (an Empty drawn as a sphere, scaled by its world
    matrix)."""
    spheres = []
    for handle in sphere_handles(obj):
        matrix = handle.matrix_world
        scale = np.abs(np.linalg.det(np.array(matrix)[:3, :3])) ** (1.0 / 3.0)
        spheres.append((*matrix.translation, handle.empty_display_size * scale))
    return np.array(spheres)


def bounding_box_diagonal(positions):
    return float(np.linalg.norm(positions.max(axis=0) - positions.min(axis=0)))
