"""set_level after posing: refit to the posed shape, rebuild the rig at a coarser and then a
finer level, and keep the shape the artist made; the cached solver is reused, not refactored."""
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).parent))
import blender_scene  # noqa: E402
import bpy  # noqa: E402
import numpy as np  # noqa: E402

blender_scene.require_addon()
blender_scene.empty_scene()
elephant = blender_scene.load_mesh(blender_scene.BUNDLED_ELEPHANT)
rest = blender_scene.evaluated_positions(elephant)
diagonal = blender_scene.bounding_box_diagonal(rest)
tolerance = 1e-4 * diagonal

assert bpy.ops.sphere_meshes.approximate(spheres=30) == {"FINISHED"}
assert bpy.ops.sphere_meshes.build_rig() == {"FINISHED"}
session_state = blender_scene.addon_module("session_state")  # the add-on's own, to see its cache
solver = session_state.session_of(elephant).skinning_solver
assert solver is not None


def pose_one_handle(fraction):
    handle = blender_scene.sphere_handles(elephant)[0]
    handle.location.x += fraction * diagonal
    handle.rotation_euler.z += 0.3
    return blender_scene.evaluated_positions(elephant)


def sphere_bone_count():
    return sum(bone.name.startswith("sphere.") for bone in elephant.sphere_meshes.rig.data.bones)


for level in (12, 60):
    posed = pose_one_handle(0.1)
    assert np.abs(posed - rest).max() > 0.02 * diagonal
    assert bpy.ops.sphere_meshes.set_level(spheres=level) == {"FINISHED"}
    assert elephant.sphere_meshes.current_level == level and sphere_bone_count() == level
    kept = blender_scene.evaluated_positions(elephant)
    assert np.abs(kept - posed).max() < tolerance, np.abs(kept - posed).max() / diagonal
    # The posed shape is the new rest shape; the new level's spheres were refitted to it.
    assert np.abs(blender_scene.vertex_group_weights(elephant).sum(axis=1) - 1.0).max() < 1e-4
    rest = kept

assert session_state.session_of(elephant).skinning_solver is solver, "the solver was refactored"

# A duplicate (Shift+D copies the settings and their pointers) gets its own rig and display and
# leaves the original's alone.
original_shape = blender_scene.evaluated_positions(elephant)
original_rig, original_display = elephant.sphere_meshes.rig, elephant.sphere_meshes.display
twin = elephant.copy()
twin.data = elephant.data.copy()
bpy.context.scene.collection.objects.link(twin)
blender_scene.make_active(twin)
assert bpy.ops.sphere_meshes.set_level(spheres=20) == {"FINISHED"}
assert bpy.ops.sphere_meshes.build_rig() == {"FINISHED"}
assert twin.sphere_meshes.rig not in (None, original_rig)
assert twin.sphere_meshes.display not in (None, original_display)
assert elephant.sphere_meshes.rig == original_rig and len(original_display.objects) > 0
assert np.abs(blender_scene.evaluated_positions(elephant) - original_shape).max() < tolerance
print("test_levels: OK")
