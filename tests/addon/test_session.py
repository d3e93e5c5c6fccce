"""Nothing lost: a saved .blend resumes the session when reopened, and undo restores the state
before an operator (levels, rig, hierarchy) while the session goes on working."""
import pathlib
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).parent))
import blender_scene  # noqa: E402
import bpy  # noqa: E402
import numpy as np  # noqa: E402

blender_scene.require_addon()
blender_scene.empty_scene()
elephant = blender_scene.load_mesh(blender_scene.BUNDLED_ELEPHANT)
diagonal = blender_scene.bounding_box_diagonal(blender_scene.evaluated_positions(elephant))

assert bpy.ops.sphere_meshes.approximate(spheres=25, sigma=0.5) == {"FINISHED"}
assert bpy.ops.sphere_meshes.build_rig() == {"FINISHED"}
blender_scene.sphere_handles(elephant)[3].location.y += 0.1 * diagonal
posed = blender_scene.evaluated_positions(elephant)

with tempfile.TemporaryDirectory() as folder:
    path = str(pathlib.Path(folder) / "session.blend")
    bpy.ops.wm.save_as_mainfile(filepath=path)
    bpy.ops.wm.open_mainfile(filepath=path)

elephant = bpy.data.objects["elephant"]
blender_scene.make_active(elephant)
settings = elephant.sphere_meshes
assert (settings.current_level, settings.spheres, settings.sigma) == (25, 25, 0.5)
assert settings.rig is not None and settings.display is not None
assert np.abs(blender_scene.evaluated_positions(elephant) - posed).max() < 1e-5 * diagonal
assert bpy.ops.sphere_meshes.set_level(spheres=15) == {"FINISHED"}, "the reopened session did not resume"
assert np.abs(blender_scene.evaluated_positions(elephant) - posed).max() < 1e-4 * diagonal

# Undo: push a step, switch level through the undo system, undo, and find level 15 again.
revision = settings.revision
bpy.ops.ed.undo_push(message="before the switch")
assert bpy.ops.sphere_meshes.set_level("EXEC_DEFAULT", True, spheres=40) == {"FINISHED"}
assert bpy.data.objects["elephant"].sphere_meshes.current_level == 40
bpy.ops.ed.undo()
elephant = bpy.data.objects["elephant"]  # undo reloads the data: old references are stale
settings = elephant.sphere_meshes
assert settings.current_level == 15 and settings.revision == revision
assert sum(b.name.startswith("sphere.") for b in settings.rig.data.bones) == 15
assert np.abs(blender_scene.evaluated_positions(elephant) - posed).max() < 1e-4 * diagonal
# The session continues from the restored hierarchy.
blender_scene.make_active(elephant)
assert bpy.ops.sphere_meshes.set_level(spheres=20) == {"FINISHED"}
assert settings.current_level == 20
print("test_session: OK")
