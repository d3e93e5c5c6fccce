"""approximate on a real mesh shows spheres, edges, triangles in one collection, toggles hide them."""
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).parent))
import blender_scene  # noqa: E402
import bpy  # noqa: E402
import numpy as np  # noqa: E402

blender_scene.require_addon()
blender_scene.empty_scene()
elephant = blender_scene.load_mesh(blender_scene.BUNDLED_ELEPHANT)
vertex_count = len(elephant.data.vertices)

assert bpy.ops.sphere_meshes.approximate(spheres=40, sigma=1.0) == {"FINISHED"}
settings = elephant.sphere_meshes
assert settings.current_level == 40 and settings.spheres == 40
assert settings.min_spheres <= 40 <= settings.max_spheres <= vertex_count
collection = settings.display
assert collection is not None and collection.name in bpy.context.scene.collection.children
parts = {obj["sphere_meshes_display"]: obj for obj in collection.objects}
assert {"spheres", "triangles"} <= set(parts), parts.keys()
assert all(obj.parent == elephant for obj in parts.values())

# 40 icospheres (162 vertices each), inside the mesh's bounding box give or take a radius.
sphere_vertices = np.array([v.co for v in parts["spheres"].data.vertices])
assert len(sphere_vertices) == 40 * 162
mesh_positions = blender_scene.evaluated_positions(elephant)
slack = blender_scene.bounding_box_diagonal(mesh_positions) * 0.25
assert (sphere_vertices.min(axis=0) > mesh_positions.min(axis=0) - slack).all()
assert (sphere_vertices.max(axis=0) < mesh_positions.max(axis=0) + slack).all()
assert parts["spheres"].active_material.name == "Sphere Mesh Spheres"
assert tuple(parts["triangles"].active_material.diffuse_color)[:3] == (0.10, 0.30, 0.90) or \
    np.allclose(parts["triangles"].active_material.diffuse_color[:3], (0.10, 0.30, 0.90))

# The interpolated surface is built when first shown: a closed mesh around the spheres.
assert "boundary" not in parts
settings.show_boundary = True
surface = next(obj for obj in collection.objects if obj["sphere_meshes_display"] == "boundary")
assert len(surface.data.polygons) > 100 and not surface.hide_viewport
surface_vertices = np.array([v.co for v in surface.data.vertices])
assert (surface_vertices.min(axis=0) >= sphere_vertices.min(axis=0) - 0.02 * slack).all()
assert (surface_vertices.max(axis=0) <= sphere_vertices.max(axis=0) + 0.02 * slack).all()
settings.show_boundary = False
assert surface.hide_viewport

settings.show_spheres = False
assert parts["spheres"].hide_viewport and parts["spheres"].hide_render
settings.show_spheres = True
assert not parts["spheres"].hide_viewport

# Fit to Mesh shows the same level with its spheres moved (the engine's last fit), and
# switching it off brings back the decimation's spheres exactly.
def shown_sphere_vertices():
    part = next(obj for obj in collection.objects if obj["sphere_meshes_display"] == "spheres")
    return np.array([v.co for v in part.data.vertices])


assert not settings.fit_to_mesh, "Fit to Mesh is off by default"
plain = shown_sphere_vertices()
settings.fit_to_mesh = True
fitted = shown_sphere_vertices()
assert settings.current_level == 40 and fitted.shape == plain.shape
assert np.abs(fitted - plain).max() > 1e-4 * slack
settings.fit_to_mesh = False
assert np.array_equal(shown_sphere_vertices(), plain)

# A level switch rebuilds the display in the same collection.
assert bpy.ops.sphere_meshes.set_level(spheres=20) == {"FINISHED"}
spheres_part = next(obj for obj in collection.objects if obj["sphere_meshes_display"] == "spheres")
assert len(spheres_part.data.vertices) == 20 * 162 and settings.current_level == 20
settings.show_boundary = True  # and the surface follows the level
assert any(obj["sphere_meshes_display"] == "boundary" for obj in collection.objects)

assert bpy.ops.sphere_meshes.remove_display() == {"FINISHED"}
assert settings.display is None and not any(o.get("sphere_meshes_display") for o in bpy.data.objects)
print("test_display: OK")
