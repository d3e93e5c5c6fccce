"""Modifiers before the rig: the sphere-mesh approximates the mesh with its modifiers, and
build_rig applies those that make vertices (Mirror, Subdivision), undoably, so that a mirrored
character gets spheres on both halves and a handle on one side moves only that side, the way
it goes. Deformers after them stay live; shape keys that forbid applying are reported."""
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).parent))
import blender_scene  # noqa: E402
import bpy  # noqa: E402
import numpy as np  # noqa: E402

blender_scene.require_addon()
blender_scene.empty_scene()
RIG_MODIFIER = "Sphere Meshes Rig"


def half_body(name, segments=48, rings=12):
    """The x >= 0 half of an ellipsoid 6 long (semi-axes 3, 1, 1), open on the plane x = 0, with
    a Mirror modifier that closes it: what an artist models of a symmetric character. Rings of
    `segments` vertices around the x axis, the last one on x = 0; a triangle fan at the pole."""
    vertices = [(3.0, 0.0, 0.0)]
    for ring in range(1, rings + 1):
        polar = 0.5 * np.pi * ring / rings
        x = 0.0 if ring == rings else 3.0 * np.cos(polar)
        for step in range(segments):
            around = 2.0 * np.pi * step / segments
            vertices.append((x, np.sin(polar) * np.cos(around), np.sin(polar) * np.sin(around)))
    faces = [(0, 1 + step, 1 + (step + 1) % segments) for step in range(segments)]  # outward
    for ring in range(rings - 1):
        first, following = 1 + ring * segments, 1 + (ring + 1) * segments
        faces += [(first + step, following + step, following + (step + 1) % segments,
                   first + (step + 1) % segments) for step in range(segments)]
    obj = blender_scene.add_mesh_object(name, vertices, faces)
    normal = np.array(obj.data.polygons[0].normal)
    assert normal @ (np.array(obj.data.polygons[0].center) - (1.5, 0, 0)) > 0, "the faces must face outward"
    mirror = obj.modifiers.new("Mirror", "MIRROR")
    mirror.use_mirror_merge = True
    return obj


def shown_sphere_centres(obj):
    part = next(o for o in obj.sphere_meshes.display.objects if o["sphere_meshes_display"] == "spheres")
    centres = np.array([v.co for v in part.data.vertices]).reshape(-1, 162, 3).mean(axis=1)
    return centres @ np.array(part.matrix_world)[:3, :3].T + np.array(part.matrix_world)[:3, 3]


def check_mirrored_rig(obj, spheres):
    rest = blender_scene.world_positions(obj)
    assert bpy.ops.sphere_meshes.approximate(spheres=spheres) == {"FINISHED"}
    centres = shown_sphere_centres(obj)
    assert (centres[:, 0] < -1.0).sum() >= 3 and (centres[:, 0] > 1.0).sum() >= 3, centres[:, 0]

    # build_rig applies the stack through its last vertex-making modifier, through the undo system.
    name, stack = obj.name, [m.name for m in obj.modifiers]
    vertex_count = len(obj.data.vertices)
    bpy.ops.ed.undo_push(message="before the rig")
    assert bpy.ops.sphere_meshes.build_rig("EXEC_DEFAULT", True) == {"FINISHED"}
    obj = bpy.data.objects[name]  # undo reloads the data: old references are stale
    assert [m.name for m in obj.modifiers] == [RIG_MODIFIER]
    assert len(obj.data.vertices) == len(rest) > vertex_count
    assert np.abs(blender_scene.world_positions(obj) - rest).max() < 1e-5
    bpy.ops.ed.undo()
    obj = bpy.data.objects[name]  # undo reloads the data: old references are stale
    assert [m.name for m in obj.modifiers] == stack and len(obj.data.vertices) == vertex_count
    assert obj.sphere_meshes.rig is None

    blender_scene.make_active(obj)
    assert bpy.ops.sphere_meshes.build_rig() == {"FINISHED"}
    assert [m.name for m in obj.modifiers] == [RIG_MODIFIER]
    handles = blender_scene.sphere_handles(obj)
    weights = blender_scene.vertex_group_weights(obj)
    # On each side, the heaviest handle away from the middle moves the vertices it owns up, and
    # leaves the other half where it was.
    sphere_weights = weights[:, [obj.vertex_groups[f"sphere.{i:03d}"].index for i in range(len(handles))]]
    for side in (1.0, -1.0):
        index = int(np.argmax(sphere_weights.sum(axis=0) * [side * h.location.x > 1.0 for h in handles]))
        handle, own_weight = handles[index], sphere_weights[:, index]
        own, other = own_weight > 0.5, side * rest[:, 0] < 0.0
        assert own.sum() >= 10 and (side * rest[own, 0] > 1.0).all(), (own.sum(), (side * rest[own, 0]).min())
        handle.location.z += 1.0
        moved = blender_scene.world_positions(obj) - rest
        handle.location.z -= 1.0
        print(f"test_modifiers: {obj.name}, the handle at x = {handle.location.x:.2f} moved up 1: its vertices "
              f"{moved[own, 2].mean():.3f} up on average, the other half {np.abs(moved[other]).max():.4f} at most")
        assert np.median(moved[own, 2] / own_weight[own]) > 0.9, (side, moved[own, 2].mean())
        # Half a body away, as test_rig: the smooth weights leave a trace, not a mirrored copy.
        assert np.abs(moved[other]).max() < 0.02, (side, np.abs(moved[other]).max())
    assert np.allclose(weights.sum(axis=1), 1.0, atol=1e-4)
    return obj


# Mirror alone: the common case.
mirrored = half_body("Mirrored")
check_mirrored_rig(mirrored, 12)

# Mirror and Subdivision: both applied; a Displace after them is approximated and stays live.
subdivided = half_body("Subdivided")
subdivided.modifiers.new("Subdivision", "SUBSURF").levels = 1
subdivided = check_mirrored_rig(subdivided, 16)

displaced = half_body("Displaced")
displaced.modifiers.new("Subdivision", "SUBSURF").levels = 1
displace = displaced.modifiers.new("Displace", "DISPLACE")
displace.strength = 0.4  # no texture: every vertex moves 0.2 along its normal
assert bpy.ops.sphere_meshes.approximate(spheres=16) == {"FINISHED"}
rest = blender_scene.world_positions(displaced)
# What was approximated is the displaced surface: its spheres reach 0.2 further out.
def sphere_reach(obj):
    part = next(o for o in obj.sphere_meshes.display.objects if o["sphere_meshes_display"] == "spheres")
    return np.abs(np.array([v.co for v in part.data.vertices])[:, 1:]).max()


reach, plain_reach = sphere_reach(displaced), sphere_reach(subdivided)
print(f"test_modifiers: the spheres reach {reach:.3f} with the Displace, {plain_reach:.3f} without")
assert 0.15 < reach - plain_reach < 0.25, (reach, plain_reach)
assert bpy.ops.sphere_meshes.build_rig() == {"FINISHED"}
assert [m.name for m in displaced.modifiers] == ["Displace", RIG_MODIFIER]
assert np.abs(blender_scene.world_positions(displaced) - rest).max() < 1e-5

# Shape keys forbid applying modifiers: build_rig says so and changes nothing.
keyed = half_body("Keyed")
keyed.shape_key_add(name="Basis")
assert bpy.ops.sphere_meshes.approximate(spheres=10) == {"FINISHED"}
try:
    bpy.ops.sphere_meshes.build_rig()
except RuntimeError as error:
    assert "'Keyed' has shape keys, so Blender cannot apply its modifiers Mirror, which the rig needs applied: " \
           "apply or remove the shape keys first" in str(error), error
else:
    raise AssertionError("build_rig applied modifiers over shape keys")
assert [m.name for m in keyed.modifiers] == ["Mirror"] and keyed.sphere_meshes.rig is None
print("test_modifiers: OK")
