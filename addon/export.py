"""Exporting a rigged mesh to glTF or FBX through Blender's own exporters.

Only the mesh and its armature go out, deform bones only (every primitive bone hangs from the
one deform root, so the skeleton has a single root); the handles stay behind. The exporters
write into a staging folder beside the target, and the checked file is renamed into place
(core/output_files.py).
"""
import contextlib

import bpy

from .core import output_files

INFLUENCE_LIMIT = 4  # what glTF's JOINTS_0/WEIGHTS_0 hold and game engines expect


@contextlib.contextmanager
def _selected_only(context, objects):
    view_layer = context.view_layer
    was_selected = [obj for obj in view_layer.objects if obj.select_get()]
    was_active = view_layer.objects.active
    for obj in was_selected:
        obj.select_set(False)
    for obj in objects:
        obj.select_set(True)
    view_layer.objects.active = objects[0]
    try:
        yield
    finally:
        for obj in objects:
            obj.select_set(False)
        for obj in was_selected:
            obj.select_set(True)
        view_layer.objects.active = was_active


@contextlib.contextmanager
def _influences_limited(context, source, limit):
    """Yields a stand-in for `source` whose vertex groups keep at most `limit` influences per
    vertex, normalised: a temporary copy under the same name, so the file names the original."""
    original_name = source.name
    stand_in = source.copy()
    stand_in.data = source.data.copy()
    for collection in source.users_collection:
        collection.objects.link(stand_in)
    source.name = original_name + ".exporting"
    stand_in.name = original_name
    try:
        with _selected_only(context, [stand_in]):  # the vertex-group operators act on the active object
            bpy.ops.object.vertex_group_limit_total(group_select_mode="ALL", limit=limit)
            bpy.ops.object.vertex_group_normalize_all(group_select_mode="ALL", lock_active=False)
        yield stand_in
    finally:
        mesh = stand_in.data
        bpy.data.objects.remove(stand_in)
        bpy.data.meshes.remove(mesh)
        source.name = original_name


def export_rig(context, source, filepath, file_format, limit_influences):
    """Writes `source` and its rig to `filepath` (file_format "GLTF" or "FBX"); with
    limit_influences, at most four normalised influences per vertex. Raises OSError (an
    unwritable folder, the rename) or RuntimeError (the exporter's report, an incomplete file),
    leaving no file behind."""
    with output_files.staged(filepath) as staged_path:
        _export(context, source, staged_path, file_format, limit_influences)


def _export(context, source, filepath, file_format, limit_influences):
    rig = source.sphere_meshes.rig
    with contextlib.ExitStack() as stack:
        if file_format == "GLTF":
            stack.enter_context(_selected_only(context, [source, rig]))
            result = bpy.ops.export_scene.gltf(
                filepath=filepath, export_format="GLB" if filepath.lower().endswith(".glb") else "GLTF_SEPARATE",
                use_selection=True, export_skins=True, export_def_bones=True,
                export_all_influences=not limit_influences, export_animations=False, export_apply=False)
        else:
            mesh_object = stack.enter_context(_influences_limited(context, source, INFLUENCE_LIMIT)) if limit_influences else source
            stack.enter_context(_selected_only(context, [mesh_object, rig]))
            result = bpy.ops.export_scene.fbx(
                filepath=filepath, use_selection=True, object_types={"ARMATURE", "MESH"},
                use_armature_deform_only=True, add_leaf_bones=False, bake_anim=False,
                primary_bone_axis="Y", secondary_bone_axis="X")
    if result != {"FINISHED"}:
        raise output_files.OutputError(f"Blender's {file_format} exporter stopped ({', '.join(sorted(result))})")
