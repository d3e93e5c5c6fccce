"""build_rig: one vertex group per deform bone, weights summing to 1, the rest pose leaves the
mesh alone, and moving one sphere handle moves the mesh near it and not far away."""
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

assert bpy.ops.sphere_meshes.approximate(spheres=30) == {"FINISHED"}
assert bpy.ops.sphere_meshes.build_rig() == {"FINISHED"}
rig = elephant.sphere_meshes.rig
assert rig is not None and rig.type == "ARMATURE"
modifiers = [m for m in elephant.modifiers if m.type == "ARMATURE"]
assert len(modifiers) == 1 and modifiers[0].object == rig

deform_bones = [bone.name for bone in rig.data.bones if bone.use_deform and bone.name != "root"]
roots = [bone.name for bone in rig.data.bones if bone.parent is None]
assert roots == ["root"], roots
group_names = [group.name for group in elephant.vertex_groups]
assert sorted(group_names) == sorted(deform_bones), (group_names, deform_bones)
assert sum(name.startswith("sphere.") for name in deform_bones) == 30

weights = blender_scene.vertex_group_weights(elephant)
assert np.allclose(weights.sum(axis=1), 1.0, atol=1e-4), weights.sum(axis=1).min()
assert ((weights > 0).sum(axis=1) <= elephant.sphere_meshes.max_influences).all()

handles = blender_scene.sphere_handles(elephant)
assert [h["sphere_meshes_sphere"] for h in handles] == list(range(30))
assert all(h.empty_display_type == "SPHERE" for h in handles)

# At rest the rig must not move anything: every constrained bone sits in its rest frame.
bpy.context.view_layer.update()
for pose_bone in rig.pose.bones:
    rest_frame = np.array(pose_bone.bone.matrix_local)
    assert np.abs(np.array(pose_bone.matrix) - rest_frame).max() < 1e-4 * diagonal, pose_bone.name
assert np.abs(blender_scene.evaluated_positions(elephant) - rest).max() < 1e-5 * diagonal

# Move the sphere handle whose bone weighs most, up by a fifth of the diagonal.
sphere_groups = [elephant.vertex_groups[f"sphere.{i:03d}"].index for i in range(30)]
heaviest = int(np.argmax(weights[:, sphere_groups].sum(axis=0)))
moved = handles[heaviest]
own_weight = weights[:, sphere_groups[heaviest]]
centre = np.array(moved.matrix_world.translation)
offset = 0.2 * diagonal
moved.location.z += offset
posed = blender_scene.evaluated_positions(elephant)
displacement = np.linalg.norm(posed - rest, axis=1)
# Near: the vertices the sphere mostly owns move with it, typically as much as its weight says
# (the edges and triangles that follow it add to or turn that motion).
owned = own_weight > 0.5
assert owned.sum() >= 10 and displacement[owned].mean() > 0.4 * offset
assert np.median(displacement[owned] / (own_weight[owned] * offset)) > 0.9
# Far: half a diagonal away nothing moves.
far = np.linalg.norm(rest - centre, axis=1) > 0.5 * diagonal
assert far.any() and displacement[far].max() < 0.02 * offset, displacement[far].max() / offset

# Scaling a handle swells its region (its bone copies the whole transform).
moved.location.z -= offset
moved.scale = (1.5, 1.5, 1.5)
swollen = np.linalg.norm(blender_scene.evaluated_positions(elephant) - centre, axis=1)
assert (swollen[owned] > np.linalg.norm(rest - centre, axis=1)[owned]).mean() > 0.9
print("test_rig: OK")
