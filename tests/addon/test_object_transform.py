"""The rig fits the mesh as the artist sees it, in world space, whatever the object's transform:
non-uniform scale, rotation, a mirror (-1) scale, and x1000 far from the origin. Right after
build_rig its handles make the same sphere-mesh as for the mesh baked into world space at
identity; moving a handle up moves the mesh near it up; x1000 plus a translation gives the same
level and the same weights."""
import math
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).parent))
import blender_scene  # noqa: E402
import bpy  # noqa: E402
import numpy as np  # noqa: E402
from mathutils import Euler, Matrix  # noqa: E402

blender_scene.require_addon()
blender_scene.empty_scene()
_spheremesh = blender_scene.addon_module("native")._spheremesh
session_state = blender_scene.addon_module("session_state")
SPHERES = 30
vertices, faces = blender_scene.read_off(blender_scene.BUNDLED_ELEPHANT)
diagonal = blender_scene.bounding_box_diagonal(vertices)


def rigged(name, matrix, local_vertices=vertices):
    obj = blender_scene.add_mesh_object(name, local_vertices, faces)
    obj.matrix_world = matrix
    bpy.context.view_layer.update()
    assert bpy.ops.sphere_meshes.approximate(spheres=SPHERES) == {"FINISHED"}
    assert bpy.ops.sphere_meshes.build_rig() == {"FINISHED"}
    bpy.context.view_layer.update()
    return obj


def rig_error(obj):
    """H, M12 and M21 (% of the diagonal) between the mesh as shown and the rig's handles (the
    level's connectivity)."""
    world = blender_scene.world_positions(obj)
    level = session_state.level(session_state.session_of(obj), SPHERES, False)
    triangles = blender_scene.addon_module("mesh_arrays").triangles(obj.data)
    error = _spheremesh.approximation_error(world, triangles, blender_scene.handle_spheres(obj), level.edges,
                                            level.triangles, samples=50000, resolution=96)
    return np.array([error["hausdorff"], error["m12"], error["m21"]])


def check_posing(obj):
    """Moving the heaviest sphere's handle up by a fifth of the diagonal moves the vertices it
    owns up, as much as their weight says, and nothing half the mesh away."""
    rest = blender_scene.world_positions(obj)
    size = blender_scene.bounding_box_diagonal(rest)
    weights = blender_scene.vertex_group_weights(obj)
    groups = [obj.vertex_groups[f"sphere.{i:03d}"].index for i in range(SPHERES)]
    heaviest = int(np.argmax(weights[:, groups].sum(axis=0)))
    handle = blender_scene.sphere_handles(obj)[heaviest]
    centre = np.array(handle.matrix_world.translation)
    offset = 0.2 * size
    handle.matrix_world = Matrix.Translation((0.0, 0.0, offset)) @ handle.matrix_world
    moved = blender_scene.world_positions(obj) - rest
    handle.matrix_world = Matrix.Translation((0.0, 0.0, -offset)) @ handle.matrix_world
    owned = weights[:, groups[heaviest]] > 0.5
    assert owned.sum() >= 10, (obj.name, owned.sum())
    assert np.median(moved[owned, 2] / (weights[owned, groups[heaviest]] * offset)) > 0.9, obj.name
    mean_motion = moved[owned].mean(axis=0)
    assert mean_motion[2] > 0.9 * np.linalg.norm(mean_motion), (obj.name, mean_motion)  # up, not sideways or down
    far = np.linalg.norm(rest - centre, axis=1) > 0.5 * size
    assert far.any() and np.linalg.norm(moved[far], axis=1).max() < 0.02 * offset, obj.name


identity = rigged("identity", Matrix.Identity(4))
identity_error = rig_error(identity)
print(f"test_object_transform: identity H, M12, M21 = {identity_error.round(3)} %")
assert identity_error[0] < 10.0, identity_error
check_posing(identity)

transforms = {
    "non-uniform scale": Matrix.Diagonal((3.0, 0.5, 1.0, 1.0)),
    "rotation": Euler((0.3, 0.5, 0.7)).to_matrix().to_4x4() @ Matrix.Translation((1.0, 2.0, 3.0)),
    "mirror scale": Matrix.Diagonal((-1.0, 1.0, 1.0, 1.0)),
}
for label, matrix in transforms.items():
    transformed = rigged(label, matrix)
    np_matrix = np.array(matrix)
    baked_vertices = vertices @ np_matrix[:3, :3].T + np_matrix[:3, 3]
    if np.linalg.det(np_matrix[:3, :3]) < 0:  # the same surface, outward
        faces_baked = [face[::-1] for face in faces]
    else:
        faces_baked = faces
    baked = blender_scene.add_mesh_object(label + " baked", baked_vertices, faces_baked)
    assert bpy.ops.sphere_meshes.approximate(spheres=SPHERES) == {"FINISHED"}
    assert bpy.ops.sphere_meshes.build_rig() == {"FINISHED"}
    bpy.context.view_layer.update()
    error, baked_error = rig_error(transformed), rig_error(baked)
    print(f"test_object_transform: {label}: H, M12, M21 = {error.round(3)} %, baked {baked_error.round(3)} %")
    # The engine sees the same world-space mesh (up to float32 rounding of the baked copy), and
    # the rig fits it as well. (The spheres themselves may differ more than that rounding: the
    # last fit's rounds are discrete choices.)
    seen = [session_state.session_of(obj).hierarchy.prepared_vertices for obj in (transformed, baked)]
    assert np.abs(seen[0] - seen[1]).max() < 1e-6 * blender_scene.bounding_box_diagonal(baked_vertices), label
    assert np.abs(error - baked_error).max() < 0.05 + 0.02 * baked_error.max(), (label, error, baked_error)
    check_posing(transformed)

# x1000 and far away: the same level (sphere count, connectivity) and the same weights.
far_matrix = Matrix.Translation((3e5 * diagonal, -2e5 * diagonal, 1e5 * diagonal)) @ Matrix.Diagonal((1e3, 1e3, 1e3, 1.0))
far = rigged("far", far_matrix)
levels = [session_state.level(session_state.session_of(obj), SPHERES, False) for obj in (identity, far)]
assert len(levels[1].spheres) == SPHERES
assert np.array_equal(levels[0].edges, levels[1].edges) and np.array_equal(levels[0].triangles, levels[1].triangles)
assert [g.name for g in far.vertex_groups] == [g.name for g in identity.vertex_groups]
difference = np.abs(blender_scene.vertex_group_weights(far) - blender_scene.vertex_group_weights(identity)).max()
print(f"test_object_transform: x1000 at 3e5 diagonals: largest weight difference {difference:.2e}")
assert difference < 1e-3, difference
far_centres = (blender_scene.handle_spheres(far)[:, :3] - np.array(far_matrix.translation)) / 1e3
assert np.abs(far_centres - blender_scene.handle_spheres(identity)[:, :3]).max() < 1e-3 * diagonal
check_posing(far)
print("test_object_transform: OK")
