"""Export the rig to glTF and FBX, re-import each, and find the skin intact: one root, the
deform bones as joints, their vertex groups, at most 4 normalised influences per vertex."""
import os
import pathlib
import re
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).parent))
import blender_scene  # noqa: E402
import bpy  # noqa: E402
import numpy as np  # noqa: E402

PRIMITIVE = re.compile(r"^(sphere|edge|triangle)\.\d+$")

blender_scene.require_addon()
# Debian's Blender 3.4 glTF importer still uses np.bool, which NumPy 1.24 to 1.26 lack (2.0 has
# it again, as its own type: leave that one alone).
if not hasattr(np, "bool"):
    np.bool = bool


def rigged_elephant():
    blender_scene.empty_scene()
    elephant = blender_scene.load_mesh(blender_scene.BUNDLED_ELEPHANT)
    elephant.sphere_meshes.max_influences = 6  # more than 4: the export must limit them
    assert bpy.ops.sphere_meshes.approximate(spheres=20) == {"FINISHED"}
    assert bpy.ops.sphere_meshes.build_rig() == {"FINISHED"}
    rig = elephant.sphere_meshes.rig
    primitives = sorted(bone.name for bone in rig.data.bones if PRIMITIVE.match(bone.name))
    return elephant, primitives, blender_scene.evaluated_positions(elephant)


def groups_weighing_after_limit(obj, limit=4):
    """Names of the vertex groups that keep a weight in some vertex's `limit` strongest."""
    weights = blender_scene.vertex_group_weights(obj)
    strongest = np.argsort(-weights, axis=1)[:, :limit]
    kept = np.take_along_axis(weights, strongest, axis=1) > 0
    return {obj.vertex_groups[int(g)].name for g in np.unique(strongest[kept])}


def check_imported_skin(primitives, weighing, rest, label):
    armatures = [obj for obj in bpy.data.objects if obj.type == "ARMATURE"]
    # The glTF importer of 4.2+ adds an icosphere as the bones' display shape.
    bone_shapes = {bone.custom_shape for armature in armatures for bone in armature.pose.bones}
    meshes = [obj for obj in bpy.data.objects if obj.type == "MESH" and obj not in bone_shapes]
    assert len(meshes) == 1 and len(armatures) == 1, (label, [o.name for o in bpy.data.objects])
    mesh, armature = meshes[0], armatures[0]
    roots = [bone.name for bone in armature.data.bones if bone.parent is None]
    assert len(roots) == 1, (label, roots)
    joints = sorted(bone.name for bone in armature.data.bones if PRIMITIVE.match(bone.name))
    assert joints == primitives, (label, len(joints), len(primitives))
    assert any(m.type == "ARMATURE" and m.object == armature for m in mesh.modifiers), label
    weights = blender_scene.vertex_group_weights(mesh)
    # The groups that weigh something are those of the 4 strongest influences before export.
    skinned = {mesh.vertex_groups[int(g)].name for g in np.flatnonzero(weights.max(axis=0) > 0)}
    assert skinned == weighing, (label, sorted(weighing ^ skinned))
    assert np.allclose(weights.sum(axis=1), 1.0, atol=2e-3), (label, weights.sum(axis=1).min())
    assert ((weights > 0).sum(axis=1) <= 4).all(), label
    # The skinned mesh at rest covers the same box (importers may change axes and vertex order).
    imported = blender_scene.evaluated_positions(mesh)
    extent = np.sort(np.ptp(imported, axis=0))
    assert np.allclose(extent, np.sort(np.ptp(rest, axis=0)), rtol=1e-3), (label, extent)


with tempfile.TemporaryDirectory() as folder:
    for file_format, name in (("GLTF", "elephant.glb"), ("FBX", "elephant.fbx")):
        elephant, primitives, rest = rigged_elephant()
        path = str(pathlib.Path(folder) / name)
        assert bpy.ops.sphere_meshes.export(filepath=path, file_format=file_format) == {"FINISHED"}
        assert pathlib.Path(path).stat().st_size > 0
        assert not [name for name in os.listdir(folder) if name.startswith(".")], "a staging folder was left"
        # Limiting happened on a stand-in: the scene's mesh keeps its 6 influences and its name.
        assert bpy.data.objects["elephant"] == elephant and "elephant.exporting" not in bpy.data.objects
        assert (blender_scene.vertex_group_weights(elephant) > 0).sum(axis=1).max() > 4
        weighing = groups_weighing_after_limit(elephant)
        blender_scene.empty_scene()
        if file_format == "GLTF":
            bpy.ops.import_scene.gltf(filepath=path)
        else:
            bpy.ops.import_scene.fbx(filepath=path)
        check_imported_skin(primitives, weighing, rest, file_format)
print("test_export: OK")
