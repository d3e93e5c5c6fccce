"""Per-object settings of a sphere-mesh session, saved with the .blend.

The hierarchy itself is stored next to these as a bytes custom property (session_state.py);
this group holds what the artist chose and which level is shown. Numeric settings have soft
limits only (the UI's range): Blender's hard limits would clamp a script's value silently, so
the operators check them against core.validation's ranges and refuse a value outside.
"""
import bpy
from bpy.props import BoolProperty, FloatProperty, IntProperty, PointerProperty, StringProperty

from . import display_builder, levels, session_state


def _clamp_level(settings, value):
    if settings.max_spheres == 0:
        return value
    return max(settings.min_spheres, min(settings.max_spheres, value))


def _get_level_target(settings):
    return _clamp_level(settings, settings.get("level_target", settings.current_level))


def _set_level_target(settings, value):
    settings["level_target"] = _clamp_level(settings, value)


def _update_visibility(settings, context):
    display_builder.apply_visibility(settings)


def _can_rebuild(settings):
    # An update callback cannot report: a bad value is shown by the panel and refused by the operators.
    return settings.current_level and levels.settings_problem(settings) is None


def _build_boundary(settings):
    source = settings.id_data
    session = session_state.session_of(source)
    if session is not None and _can_rebuild(settings):
        levels.show_boundary(source, session)


def _update_show_boundary(settings, context):
    # The surface is built when first shown, not with every level.
    if settings.show_boundary and not display_builder.has_boundary(settings.id_data):
        _build_boundary(settings)
    display_builder.apply_visibility(settings)


def _update_boundary_resolution(settings, context):
    if settings.show_boundary:
        _build_boundary(settings)


def _update_fit_to_mesh(settings, context):
    # The shown level (and its rig) become the fitted or the plain one at once.
    source = settings.id_data
    session = session_state.session_of(source)
    if session is None or not _can_rebuild(settings):
        return
    levels.show_level(source, session, settings.current_level)
    if settings.rig is not None:
        levels.rig_level(source, session)


class SphereMeshSettings(bpy.types.PropertyGroup):
    # What to compute.
    spheres: IntProperty(name="Spheres", description="Number of spheres of the approximation",
                         default=50, soft_min=1, soft_max=500)
    sigma: FloatProperty(name="σ", description="Importance of curvature (paper §3.2); 0 = area only",
                         default=1.0, soft_min=0.0, soft_max=10.0)
    enrichment: FloatProperty(name="Enrichment",
                              description="Neighbourhood enrichment distance, as a fraction of the "
                                          "bounding-box diagonal (0 = off)",
                              default=0.0, soft_min=0.0, soft_max=1.0, precision=3)
    fit_to_mesh: BoolProperty(name="Fit to Mesh",
                              description="Move each level's spheres to fit the mesh more closely, as "
                                          "the command line does by default but without its peak "
                                          "rounds (about half a second more per level on a "
                                          "40,000-vertex mesh)",
                              default=False, update=_update_fit_to_mesh)
    max_influences: IntProperty(name="Max Influences",
                                description="Control primitives per vertex in the rig's weights",
                                default=4, soft_min=1, soft_max=16)
    boundary_resolution: IntProperty(name="Surface Resolution",
                                     description="Grid cells along the longest side for the "
                                                 "interpolated surface display",
                                     default=32, soft_min=8, soft_max=256,
                                     update=_update_boundary_resolution)

    # The session's state: written by the operators, shown read-only.
    session_key: StringProperty(name="Session", description="Identifies the stored hierarchy")
    revision: IntProperty(name="Revision", description="Bumped whenever the stored hierarchy changes")
    min_spheres: IntProperty(name="Fewest Spheres")
    max_spheres: IntProperty(name="Most Spheres")
    current_level: IntProperty(name="Current Level", description="Spheres of the level shown (0 = none)")
    level_target: IntProperty(name="Level", description="Spheres of the level to switch to",
                              get=_get_level_target, set=_set_level_target)
    display: PointerProperty(name="Display", type=bpy.types.Collection)
    rig: PointerProperty(name="Rig", type=bpy.types.Object)

    # What the display shows.
    show_spheres: BoolProperty(name="Spheres", default=True, update=_update_visibility)
    show_edges: BoolProperty(name="Edges", default=True, update=_update_visibility)
    show_triangles: BoolProperty(name="Triangles", default=True, update=_update_visibility)
    show_boundary: BoolProperty(name="Surface", description="The interpolated surface "
                                "(built when shown: a few tenths of a second)",
                                default=False, update=_update_show_boundary)


def register_object_settings():
    bpy.types.Object.sphere_meshes = PointerProperty(type=SphereMeshSettings)


def unregister_object_settings():
    del bpy.types.Object.sphere_meshes
