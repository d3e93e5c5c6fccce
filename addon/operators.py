"""The operators scripts rely on (docs/interfaces.md: approximate, build_rig, set_level) and the
panel's others.

Each checks its inputs first and reports an error with {'CANCELLED'} before changing anything;
native errors (ValueError from bad input) become reports. All are undoable: the data they
change is Blender data, and the hierarchy's bytes follow undo (session_state.py).

They work on the mesh as the viewport shows it: its modifiers evaluated (the rig's own
excepted), in world space (docs/addon.md, "The object as the artist sees it").
"""
import contextlib
import threading

import bpy
from bpy.props import BoolProperty, EnumProperty, FloatProperty, IntProperty, StringProperty
from bpy_extras.io_utils import ExportHelper

from . import display_builder, export, levels, mesh_arrays, rig_builder, session_state
from .core import modifier_stack, output_files, topology
from .core.names import MODIFIER_NAME, SOURCE_PROPERTY
from .core.validation import first_problem
from .native import _spheremesh


def source_object(context):
    """The mesh a session belongs to: the active object, or the mesh of the active handle,
    rig or display part."""
    obj = context.active_object
    if obj is not None and obj.get(SOURCE_PROPERTY) is not None:
        return obj[SOURCE_PROPERTY]
    return obj


def owned_source(context):
    """source_object(), first forgetting a rig or display that belongs to another object (a
    duplicated mesh copies the pointers of its original, whose objects it must not touch)."""
    source = source_object(context)
    if source is not None and source.type == "MESH":
        settings = source.sphere_meshes
        if settings.rig is not None and settings.rig.get(SOURCE_PROPERTY) != source:
            settings.rig = None
        display = settings.display
        if display is not None and any(obj.get(SOURCE_PROPERTY) != source for obj in display.objects):
            settings.display = None
    return source


def mesh_problem(obj):
    """Why `obj` cannot be approximated, or None if it can."""
    if obj is None:
        return "No active object: select a mesh object"
    if obj.type != "MESH":
        return f"'{obj.name}' is {obj.type.lower()}, not a mesh: select a mesh object"
    if len(obj.data.polygons) == 0:
        return f"Mesh '{obj.name}' has no faces to approximate"
    return None


def shared_mesh_problem(obj):
    """Why the mesh data of `obj` cannot take a session (vertex groups and rest shape live on
    the mesh, so a mesh shared with other objects would be overwritten for all), or None."""
    users = sorted(other.name for other in bpy.data.objects if other.data == obj.data)
    if len(users) < 2:
        return None
    return (f"Mesh '{obj.data.name}' is shared by {len(users)} objects ({', '.join(users)}): its vertex "
            f"groups and shape would change in all of them; give '{obj.name}' its own copy first "
            f"(Object > Relations > Make Single User > Object & Data)")


@contextlib.contextmanager
def rig_modifier_off(source):
    """The rig's own Armature modifier hidden from the viewport for the block: what the
    sphere-mesh approximates is the mesh at rest."""
    modifiers = [m for m in source.modifiers if m.name == MODIFIER_NAME and m.show_viewport]
    for modifier in modifiers:
        modifier.show_viewport = False
    try:
        yield
    finally:
        for modifier in modifiers:
            modifier.show_viewport = True


def world_mesh_at_rest(context, source):
    """The mesh as the viewport shows it, the rig left out (mesh_arrays.WorldMesh)."""
    with rig_modifier_off(source):
        return mesh_arrays.WorldMesh(source, context.evaluated_depsgraph_get())


def topology_problem(source, session, world_mesh):
    """Why the session's per-vertex maps do not fit the mesh any more (vertices or faces added,
    deleted or reconnected since Compute), or None. `world_mesh` may be posed: the rig's
    Armature modifier keeps the topology."""
    if session_state.topology_at_compute(source) == world_mesh.topology:
        return None
    then, now = len(session.hierarchy.prepared_vertex), len(world_mesh.vertices)
    counts = f" ({then} vertices then, {now} now)" if then != now else ""
    return (f"'{source.name}' has changed since Compute: vertices or faces were added, deleted or "
            f"reconnected{counts}; press Compute again")


def modifiers_to_apply(source):
    """The enabled modifiers the rig needs applied to the mesh (core.modifier_stack), top first."""
    enabled = [m for m in source.modifiers if m.show_viewport and m.name != MODIFIER_NAME]
    return enabled[:modifier_stack.leading_count_to_apply([m.type for m in enabled])]


def apply_modifiers(context, source, modifiers):
    """Applies `modifiers` (the top of the stack, in order) to the mesh of `source`."""
    with context.temp_override(object=source, active_object=source):
        for modifier in modifiers:
            bpy.ops.object.modifier_apply(modifier=modifier.name)


class _SessionOperator:
    """Poll shared by the operators that work on an object's sphere-mesh session."""

    @classmethod
    def poll(cls, context):
        if context.mode != "OBJECT":
            cls.poll_message_set("Switch to Object mode")
            return False
        source = source_object(context)
        if source is None or source.type != "MESH":
            cls.poll_message_set("Select a mesh object")
            return False
        return True

    def session(self, context):
        """(source, session) or (source, None) after reporting that there is no session."""
        source = owned_source(context)
        session = session_state.session_of(source)
        if session is None:
            self.report({"ERROR"}, f"'{source.name}' has no sphere-mesh yet: press Compute first")
        return source, session


class SPHERE_MESHES_OT_approximate(_SessionOperator, bpy.types.Operator):
    """Compute the sphere-mesh of the active mesh and its whole hierarchy of levels"""
    bl_idname = "sphere_meshes.approximate"
    bl_label = "Compute Sphere-Mesh"
    bl_options = {"REGISTER", "UNDO"}

    # Soft limits only: a value out of range is refused with a report, never clamped.
    spheres: IntProperty(name="Spheres", default=50, soft_min=1, soft_max=500)
    sigma: FloatProperty(name="σ", default=1.0, soft_min=0.0, soft_max=10.0)
    enrichment: FloatProperty(name="Enrichment", default=0.0, soft_min=0.0, soft_max=1.0)

    @classmethod
    def poll(cls, context):
        # Any object may be active: execute then says why it is not usable.
        if context.mode != "OBJECT":
            cls.poll_message_set("Switch to Object mode")
            return False
        return True

    def _inputs(self, context):
        """(source, its WorldMesh) or None after reporting what is wrong."""
        source = owned_source(context)
        problem = (mesh_problem(source) or shared_mesh_problem(source)
                   or first_problem({"spheres": self.spheres, "sigma": self.sigma, "enrichment": self.enrichment}))
        world_mesh = None if problem else world_mesh_at_rest(context, source)
        problem = problem or self._world_mesh_problem(source, world_mesh)
        if problem:
            self.report({"ERROR"}, problem)
            return None
        return source, world_mesh

    def _world_mesh_problem(self, source, world_mesh):
        if not topology.is_invertible(world_mesh.matrix_world):
            return f"'{source.name}' is scaled to zero along an axis: it has no volume to approximate"
        if len(world_mesh.triangles) == 0:
            return f"Mesh '{source.name}' has no faces to approximate (after its modifiers)"
        if self.spheres > len(world_mesh.vertices):
            return f"{self.spheres} spheres asked but '{source.name}' has only {len(world_mesh.vertices)} vertices"
        return None

    def _hierarchy_options(self):
        """The engine's options, copied out of the operator's properties."""
        return {"sigma": self.sigma, "enrichment": self.enrichment}

    def _finish(self, source, hierarchy, world_mesh):
        if not hierarchy.min_spheres <= self.spheres <= hierarchy.max_spheres:
            self.report({"ERROR"}, f"'{source.name}' can be approximated with {hierarchy.min_spheres} "
                                   f"to {hierarchy.max_spheres} spheres, not {self.spheres}")
            return {"CANCELLED"}
        settings = source.sphere_meshes
        settings.spheres, settings.sigma, settings.enrichment = self.spheres, self.sigma, self.enrichment
        rig_builder.remove_rig(source)  # its weights belong to the old hierarchy
        session_state.start_session(source, hierarchy, world_mesh.topology, world_mesh.matrix_world)
        levels.show_level(source, session_state.session_of(source), self.spheres)
        if hierarchy.report:
            self.report({"INFO"}, hierarchy.report)
        return {"FINISHED"}

    def execute(self, context):
        inputs = self._inputs(context)
        if inputs is None:
            return {"CANCELLED"}
        source, world_mesh = inputs
        try:
            hierarchy = _spheremesh.Hierarchy(world_mesh.vertices, world_mesh.triangles, **self._hierarchy_options())
        except ValueError as error:
            self.report({"ERROR"}, f"'{source.name}': {error}")
            return {"CANCELLED"}
        return self._finish(source, hierarchy, world_mesh)

    # In the UI the build runs in a thread (the engine releases the GIL) while a timer polls
    # its progress; Esc cancels it. Scripts in `blender -b` take the synchronous execute().
    def invoke(self, context, event):
        if bpy.app.background:
            return self.execute(context)
        inputs = self._inputs(context)
        if inputs is None:
            return {"CANCELLED"}
        self._source_name, self._world_mesh = inputs[0].name, inputs[1]
        self._area = context.area  # modal() runs from timer events, which carry no area
        self._progress = _spheremesh.Progress()
        self._outcome = {}
        # The thread gets copies: an operator's properties are Blender data, not to be read
        # off the main thread.
        self._thread = threading.Thread(target=self._build, daemon=True,
                                        args=(self._world_mesh.vertices, self._world_mesh.triangles,
                                              self._hierarchy_options()))
        self._thread.start()
        window_manager = context.window_manager
        self._timer = window_manager.event_timer_add(0.1, window=context.window)
        window_manager.progress_begin(0.0, 1.0)
        window_manager.modal_handler_add(self)
        return {"RUNNING_MODAL"}

    def _build(self, vertices, triangles, options):
        try:
            self._outcome["hierarchy"] = _spheremesh.Hierarchy(vertices, triangles, progress=self._progress, **options)
        except (ValueError, _spheremesh.Cancelled) as error:
            self._outcome["error"] = error

    def modal(self, context, event):
        if event.type == "ESC":
            self._progress.cancel()
        if event.type != "TIMER":
            return {"RUNNING_MODAL"}
        fraction = self._progress.fraction
        context.window_manager.progress_update(fraction)
        message = f"Computing the sphere-mesh of '{self._source_name}': {fraction:.0%}  (Esc to cancel)"
        context.workspace.status_text_set(message)
        if self._area:
            self._area.header_text_set(message)
        if self._thread.is_alive():
            return {"RUNNING_MODAL"}
        self._end_modal(context)
        source = bpy.data.objects.get(self._source_name)
        error = self._outcome.get("error")
        if isinstance(error, _spheremesh.Cancelled):
            self.report({"INFO"}, "Sphere-mesh computation cancelled")
            return {"CANCELLED"}
        if error is not None or source is None:
            self.report({"ERROR"}, f"'{self._source_name}': {error or 'the object was deleted'}")
            return {"CANCELLED"}
        return self._finish(source, self._outcome["hierarchy"], self._world_mesh)

    def _end_modal(self, context):
        context.window_manager.event_timer_remove(self._timer)
        context.window_manager.progress_end()
        context.workspace.status_text_set(None)
        if self._area:
            self._area.header_text_set(None)


class SPHERE_MESHES_OT_build_rig(_SessionOperator, bpy.types.Operator):
    """Build sphere handles, an armature and skinning weights for the current level"""
    bl_idname = "sphere_meshes.build_rig"
    bl_label = "Build Rig"
    bl_options = {"REGISTER", "UNDO"}

    def execute(self, context):
        source, session = self.session(context)
        if session is None:
            return {"CANCELLED"}
        to_apply = modifiers_to_apply(source)
        names = ", ".join(m.name for m in to_apply)
        problem = (levels.settings_problem(source.sphere_meshes) or shared_mesh_problem(source)
                   or topology_problem(source, session, mesh_arrays.WorldMesh(source, context.evaluated_depsgraph_get())))
        if problem is None and to_apply and source.data.shape_keys is not None:
            problem = (f"'{source.name}' has shape keys, so Blender cannot apply its modifiers {names}, "
                       f"which the rig needs applied: apply or remove the shape keys first")
        if problem:
            self.report({"ERROR"}, problem)
            return {"CANCELLED"}
        if to_apply:
            # The vertices these modifiers make need weights of their own (core/modifier_stack.py).
            rig_builder.remove_rig(source)
            apply_modifiers(context, source, to_apply)
            self.report({"WARNING"}, f"Applied the modifiers {names} of '{source.name}' to its mesh, so that "
                                     f"every vertex it shows gets its own weights (Undo brings them back)")
        try:
            levels.rig_level(source, session)
        except ValueError as error:
            self.report({"ERROR"}, f"'{source.name}': {error}")
            return {"CANCELLED"}
        return {"FINISHED"}


class SPHERE_MESHES_OT_set_level(_SessionOperator, bpy.types.Operator):
    """Refit the hierarchy to the mesh's current shape and switch to another level of detail"""
    bl_idname = "sphere_meshes.set_level"
    bl_label = "Switch Level"
    bl_options = {"REGISTER", "UNDO"}

    spheres: IntProperty(name="Spheres", default=50, soft_min=1)

    def execute(self, context):
        source, session = self.session(context)
        if session is None:
            return {"CANCELLED"}
        hierarchy = session.hierarchy
        problem = levels.settings_problem(source.sphere_meshes) or shared_mesh_problem(source)
        shown = None if problem else mesh_arrays.WorldMesh(source, context.evaluated_depsgraph_get())  # posed, if rigged
        problem = problem or topology_problem(source, session, shown)
        if problem is None and not hierarchy.min_spheres <= self.spheres <= hierarchy.max_spheres:
            problem = (f"Levels of '{source.name}' have {hierarchy.min_spheres} to "
                       f"{hierarchy.max_spheres} spheres, not {self.spheres}")
        if problem:
            self.report({"ERROR"}, problem)
            return {"CANCELLED"}
        rigged = source.sphere_meshes.rig is not None
        try:
            _spheremesh.refit(hierarchy, shown.vertices)
        except ValueError as error:
            self.report({"ERROR"}, f"'{source.name}': {error}")
            return {"CANCELLED"}
        session_state.store_hierarchy(source, session, shown.matrix_world)
        if rigged:
            # The posed shape becomes the rest shape of the new level's rig: nothing moves.
            rest = rig_deformed_positions(context, source)
            rig_builder.remove_rig(source)
            mesh_arrays.set_vertex_positions(source.data, rest)
        levels.show_level(source, session, self.spheres)
        if rigged:
            levels.rig_level(source, session)
        return {"FINISHED"}


def rig_deformed_positions(context, source):
    """The mesh's vertices as the rig poses them, other modifiers left out (their effect must
    not be baked into the rest shape)."""
    others = [m for m in source.modifiers if m.name != MODIFIER_NAME and m.show_viewport]
    for modifier in others:
        modifier.show_viewport = False
    try:
        return mesh_arrays.deformed_positions(source, context.evaluated_depsgraph_get())
    finally:
        for modifier in others:
            modifier.show_viewport = True


class SPHERE_MESHES_OT_remove_display(_SessionOperator, bpy.types.Operator):
    """Delete the objects that show the sphere-mesh (the session and the rig stay)"""
    bl_idname = "sphere_meshes.remove_display"
    bl_label = "Remove Display"
    bl_options = {"REGISTER", "UNDO"}

    def execute(self, context):
        source = owned_source(context)
        if source.sphere_meshes.display is None:
            self.report({"ERROR"}, f"'{source.name}' has no sphere-mesh display")
            return {"CANCELLED"}
        display_builder.remove_display(source)
        return {"FINISHED"}


class SPHERE_MESHES_OT_remove_rig(_SessionOperator, bpy.types.Operator):
    """Delete the rig, its handles, vertex groups and modifier (the mesh returns to rest)"""
    bl_idname = "sphere_meshes.remove_rig"
    bl_label = "Remove Rig"
    bl_options = {"REGISTER", "UNDO"}

    def execute(self, context):
        source = owned_source(context)
        if source.sphere_meshes.rig is None:
            self.report({"ERROR"}, f"'{source.name}' has no rig")
            return {"CANCELLED"}
        rig_builder.remove_rig(source)
        return {"FINISHED"}


class SPHERE_MESHES_OT_export(_SessionOperator, bpy.types.Operator, ExportHelper):
    """Export the mesh and its rig (deform bones only, one root) to glTF or FBX"""
    bl_idname = "sphere_meshes.export"
    bl_label = "Export Rig"
    bl_options = {"REGISTER"}

    filename_ext = ""
    filter_glob: StringProperty(default="*.glb;*.gltf;*.fbx", options={"HIDDEN"})
    file_format: EnumProperty(name="Format", items=(("GLTF", "glTF", "glTF 2.0 (.glb/.gltf)"),
                                                     ("FBX", "FBX", "Autodesk FBX (.fbx)")))
    limit_influences: BoolProperty(name="Limit to 4 Influences",
                                   description="At most four influences per vertex, normalised",
                                   default=True)

    def invoke(self, context, event):
        self.filepath = output_files.with_extension(bpy.path.clean_name(source_object(context).name), self.file_format)
        context.window_manager.fileselect_add(self)
        return {"RUNNING_MODAL"}

    def execute(self, context):
        source = owned_source(context)
        if source.sphere_meshes.rig is None:
            self.report({"ERROR"}, f"'{source.name}' has no rig to export: press Build Rig first")
            return {"CANCELLED"}
        chosen = bpy.path.abspath(self.filepath)
        problem = output_files.target_problem(chosen)
        if problem:
            self.report({"ERROR"}, f"Could not export '{source.name}': {problem}")
            return {"CANCELLED"}
        filepath = output_files.with_extension(chosen, self.file_format)
        try:
            export.export_rig(context, source, filepath, self.file_format, self.limit_influences)
        except OSError as error:  # an unwritable folder, or the rename into place
            self.report({"ERROR"}, f"Could not export '{source.name}' to {filepath}: {error.strerror or error}")
            return {"CANCELLED"}
        except RuntimeError as error:  # the exporter's report, or an incomplete file (OutputError)
            self.report({"ERROR"}, f"Could not export '{source.name}' to {filepath}: {error}")
            return {"CANCELLED"}
        self.report({"INFO"}, f"Exported '{source.name}' to {filepath}")
        return {"FINISHED"}


classes = (
    SPHERE_MESHES_OT_approximate,
    SPHERE_MESHES_OT_build_rig,
    SPHERE_MESHES_OT_set_level,
    SPHERE_MESHES_OT_remove_display,
    SPHERE_MESHES_OT_remove_rig,
    SPHERE_MESHES_OT_export,
)
