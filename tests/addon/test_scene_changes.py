"""What changes in the scene after Compute is caught, never written over: a mesh shared by two
objects is refused, and vertices or faces added or deleted since Compute stop build_rig and
set_level with a message to recompute, before any weight is written."""
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).parent))
import blender_scene  # noqa: E402
import bmesh  # noqa: E402
import bpy  # noqa: E402

blender_scene.require_addon()
blender_scene.empty_scene()
ops = bpy.ops.sphere_meshes


def refused(operator, message, **arguments):
    try:
        operator(**arguments)
    except RuntimeError as error:
        assert message in str(error), (message, str(error))
    else:
        raise AssertionError(f"{operator.idname()} was not refused")


def edit_mesh(obj, change):
    """Runs change(bm) on the object's mesh as an edit would."""
    bm = bmesh.new()
    bm.from_mesh(obj.data)
    bm.verts.ensure_lookup_table()
    bm.faces.ensure_lookup_table()
    change(bm)
    bm.to_mesh(obj.data)
    bm.free()
    obj.data.update()


# Two objects on one mesh: refused before anything is computed.
bpy.ops.mesh.primitive_ico_sphere_add(subdivisions=3)
ball = bpy.context.active_object
twin = bpy.data.objects.new("Twin", ball.data)
bpy.context.scene.collection.objects.link(twin)
shared = (f"Mesh '{ball.data.name}' is shared by 2 objects (Icosphere, Twin): its vertex groups and shape "
          f"would change in all of them; give 'Icosphere' its own copy first")
refused(ops.approximate, shared, spheres=10)
assert ball.sphere_meshes.display is None and "sphere_meshes_hierarchy" not in ball

# Shared after Compute (a linked duplicate): build_rig and set_level refuse too.
bpy.data.objects.remove(twin)
assert ops.approximate(spheres=10) == {"FINISHED"}
twin = bpy.data.objects.new("Twin", ball.data)
bpy.context.scene.collection.objects.link(twin)
refused(ops.build_rig, shared)
refused(ops.set_level, shared, spheres=12)
assert ball.sphere_meshes.rig is None and not ball.vertex_groups and ball.sphere_meshes.current_level == 10
bpy.data.objects.remove(twin)

# A vertex deleted since Compute.
count = len(ball.data.vertices)
edit_mesh(ball, lambda bm: bmesh.ops.delete(bm, geom=[bm.verts[0]], context="VERTS"))
changed = "'Icosphere' has changed since Compute: vertices or faces were added, deleted or reconnected"
refused(ops.build_rig, f"{changed} ({count} vertices then, {count - 1} now); press Compute again")
refused(ops.set_level, f"{changed} ({count} vertices then, {count - 1} now); press Compute again", spheres=12)
assert ball.sphere_meshes.rig is None and not ball.vertex_groups

# Recomputed, rigged, then a face deleted with its vertices kept: same count, other topology.
assert ops.approximate(spheres=10) == {"FINISHED"}
assert ops.build_rig() == {"FINISHED"}
rig = ball.sphere_meshes.rig
groups = [g.name for g in ball.vertex_groups]
edit_mesh(ball, lambda bm: bmesh.ops.delete(bm, geom=[bm.faces[0]], context="FACES_ONLY"))
refused(ops.set_level, f"{changed}; press Compute again", spheres=12)
refused(ops.build_rig, f"{changed}; press Compute again")
assert ball.sphere_meshes.rig == rig and [g.name for g in ball.vertex_groups] == groups

# A vertex added: the same.
assert ops.approximate(spheres=10) == {"FINISHED"}
edit_mesh(ball, lambda bm: bm.verts.new((5.0, 0.0, 0.0)))
refused(ops.build_rig, f"{changed} ({count - 1} vertices then, {count} now); press Compute again")

# Moving vertices is no change of topology.
assert ops.approximate(spheres=10) == {"FINISHED"}
ball.data.vertices[0].co.x += 0.1
assert ops.build_rig() == {"FINISHED"}
assert ops.set_level(spheres=12) == {"FINISHED"}
print("test_scene_changes: OK")
