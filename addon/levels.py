"""Showing and rigging one level of a session: the steps the operators and the panel's
toggles share."""
import numpy as np

from . import display_builder, rig_builder, session_state
from .native import _spheremesh


def show_level(source, session, sphere_count):
    """Displays the level with `sphere_count` spheres and makes it the current level."""
    settings = source.sphere_meshes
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
    level = session_state.level(session, settings.current_level, settings.fit_to_mesh)
    vertices, triangles = _spheremesh.boundary_mesh(level.spheres, level.edges, level.triangles,
                                                    settings.boundary_resolution)
    display_builder.set_boundary(source, vertices, triangles)


def rig_level(source, session):
    """Builds the rig of the current level with weights from the session's (cached) solver."""
    settings = source.sphere_meshes
    hierarchy = session.hierarchy
    level = session_state.level(session, settings.current_level, settings.fit_to_mesh)
    solver = session_state.skinning_solver(session)
    primitives, weights = solver.weights(level.spheres, level.edges, level.triangles,
                                         level.prepared_vertex_sphere, hierarchy.prepared_vertices,
                                         max_influences=settings.max_influences)
    # The engine works on the prepared (welded, cleaned) mesh: each Blender vertex takes its
    # prepared vertex's weights; vertices the engine dropped (unreferenced) get none.
    prepared_vertex = hierarchy.prepared_vertex
    kept = prepared_vertex >= 0
    vertex_primitives = np.full((len(prepared_vertex), primitives.shape[1]), -1, dtype=np.int32)
    vertex_weights = np.zeros((len(prepared_vertex), primitives.shape[1]))
    vertex_primitives[kept] = primitives[prepared_vertex[kept]]
    vertex_weights[kept] = weights[prepared_vertex[kept]]
    rig_builder.build_rig(source, level.spheres, level.edges, level.triangles,
                          vertex_primitives, vertex_weights)
