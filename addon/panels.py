"""The "Sphere Meshes" tab of the 3D View's sidebar (N-panel)."""
import bpy

from . import levels, operators, session_state


class SPHERE_MESHES_PT_main(bpy.types.Panel):
    bl_label = "Sphere Meshes"
    bl_idname = "SPHERE_MESHES_PT_main"
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "Sphere Meshes"

    def draw(self, context):
        layout = self.layout
        source = operators.source_object(context)
        problem = operators.mesh_problem(source)
        if problem:
            layout.label(text=problem, icon="ERROR")
            return
        settings = source.sphere_meshes
        layout.label(text=f"{source.name}: {len(source.data.vertices):,} vertices", icon="MESH_DATA")

        column = layout.column(align=True)
        column.prop(settings, "spheres")
        column.prop(settings, "sigma")
        column.prop(settings, "enrichment")
        column.prop(settings, "fit_to_mesh")
        compute = layout.operator(operators.SPHERE_MESHES_OT_approximate.bl_idname, text="Compute", icon="PLAY")
        compute.spheres, compute.sigma, compute.enrichment = settings.spheres, settings.sigma, settings.enrichment

        if not session_state.has_session(source):
            layout.label(text="No sphere-mesh yet", icon="INFO")
            return

        box = layout.box()
        box.label(text=f"Showing {settings.current_level} spheres", icon="MESH_UVSPHERE")
        box.label(text=f"Levels: {settings.min_spheres}–{settings.max_spheres:,} spheres")
        row = box.row(align=True)
        row.prop(settings, "level_target", slider=True)
        switch = row.operator(operators.SPHERE_MESHES_OT_set_level.bl_idname, text="", icon="FILE_REFRESH")
        switch.spheres = settings.level_target

        rig = layout.column(align=True)
        rig.prop(settings, "max_influences")
        problem = levels.settings_problem(settings)
        if problem:
            rig.label(text=problem, icon="ERROR")
        rig.operator(operators.SPHERE_MESHES_OT_build_rig.bl_idname, icon="ARMATURE_DATA")
        if settings.rig is not None:
            rig.operator(operators.SPHERE_MESHES_OT_remove_rig.bl_idname, icon="X")

        display = layout.box()
        display.label(text="Display")
        toggles = display.grid_flow(columns=2, even_columns=True, align=True)
        for name in ("show_spheres", "show_edges", "show_triangles", "show_boundary"):
            toggles.prop(settings, name, toggle=True)
        if settings.show_boundary:
            display.prop(settings, "boundary_resolution")
        if settings.display is not None:
            display.operator(operators.SPHERE_MESHES_OT_remove_display.bl_idname, icon="TRASH")

        if settings.rig is not None:
            exports = layout.row(align=True)
            for file_format, label in (("GLTF", "Export glTF"), ("FBX", "Export FBX")):
                exporter = exports.operator(operators.SPHERE_MESHES_OT_export.bl_idname, text=label, icon="EXPORT")
                exporter.file_format = file_format


classes = (SPHERE_MESHES_PT_main,)
