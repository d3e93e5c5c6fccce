"""Showing and rigging one level of a session: the steps the operators and the panel's
toggles share."""
from . import display_builder, rig_builder, session_state
from .core.validation import first_problem
from .core.vertex_weights import caller_vertex_influences
from .native import _spheremesh


def settings_problem(settings):
    """Why the object's settings cannot build a level's display and rig, or None."""
    return first_problem({"max_influences": settings.max_influences,
                          "boundary_resolution": settings.boundary_resolution})


def _check_settings(settings):
    problem = settings_problem(settings)
    if problem:
        raise ValueError(problem)


def show_level(source, session, sphere_count):
    """Displays the level with `sphere_count` spheres and makes it the current level."""
    settings = source.sphere_meshes
    _check_settings(settings)
    level = session_state.level(session, sphere_count, settings.fit_to_mesh)
    display_builder.build_display(source, level.spheres, level.edges, level.triangles)
    settings.current_level = sphere_count
    settings["level_target"] = sphere_count
    if settings.show_boundary:
        show_boundary(source, session)


def show_boundary(source, session):
    """Adds the interpolated surface of the current level to the display. It costs a few
    tenths of a second at the default resolution, so it is built only while shown."""
    settings = source.sphere_meshes
    _check_settings(settings)
    level = session_state.level(session, settings.current_level, settings.fit_to_mesh)
    vertices, triangles = _spheremesh.boundary_mesh(level.spheres, level.edges, level.triangles,
                                                    settings.boundary_resolution)
    display_builder.set_boundary(source, vertices, triangles)


def rig_level(source, session):
    """Builds the rig of the current level with weights from the session's (cached) solver.
    The mesh's vertices must be those the hierarchy was computed from (the operators check
    the topology first); ValueError otherwise."""
    settings = source.sphere_meshes
    _check_settings(settings)
    hierarchy = session.hierarchy
    if len(source.data.vertices) != len(hierarchy.prepared_vertex):
        raise ValueError(f"the mesh has {len(source.data.vertices)} vertices, its sphere-mesh was computed "
                         f"from {len(hierarchy.prepared_vertex)}: press Compute again")
    level = session_state.level(session, settings.current_level, settings.fit_to_mesh)
    solver = session_state.skinning_solver(session)
    primitives, weights = solver.weights(level.spheres, level.edges, level.triangles,
                                         level.prepared_vertex_sphere, hierarchy.prepared_vertices,
                                         max_influences=settings.max_influences)
    vertex_primitives, vertex_weights = caller_vertex_influences(hierarchy.prepared_vertex, primitives, weights)
    rig_builder.build_rig(source, level.spheres, level.edges, level.triangles,
                          vertex_primitives, vertex_weights, session_state.placement(source))
