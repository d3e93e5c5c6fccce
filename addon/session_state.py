"""The native hierarchy of each sphere-mesh session, cached in memory and saved in the .blend.

The object's settings hold a session key and a revision; the hierarchy's bytes sit in the
object's custom property HIERARCHY_PROPERTY, beside the fingerprint of the topology it was
computed from (TOPOLOGY_PROPERTY) and the world matrix its coordinates were taken under
(FIT_MATRIX_PROPERTY: the hierarchy is in world space). The in-memory cache is trusted only while its
revision matches the object's, so undo, redo and reopening a file all fall back to the saved
bytes. The skinning solver is factored once per session and survives revisions (its matrix
depends only on the mesh it was made from, never on the level).
"""
import uuid

import bpy
import numpy as np
from bpy.app.handlers import persistent

from .core.names import FIT_MATRIX_PROPERTY, HIERARCHY_PROPERTY, TOPOLOGY_PROPERTY
from .native import _spheremesh


class Session:
    def __init__(self, revision, hierarchy):
        self.revision = revision
        self.hierarchy = hierarchy
        self.skinning_solver = None
        self.last_level = None  # ((sphere count, fitted), Level): showing and rigging ask for the same one


_sessions = {}  # session key -> Session


def has_session(obj):
    return bool(obj.sphere_meshes.session_key) and HIERARCHY_PROPERTY in obj


def session_of(obj):
    """The object's Session, restored from the .blend if the cache is stale; None if it has none."""
    if not has_session(obj):
        return None
    settings = obj.sphere_meshes
    session = _sessions.get(settings.session_key)
    if session is None or session.revision != settings.revision:
        hierarchy = _spheremesh.Hierarchy.from_bytes(bytes(obj[HIERARCHY_PROPERTY]))
        kept_solver = session.skinning_solver if session else None
        session = Session(settings.revision, hierarchy)
        session.skinning_solver = kept_solver
        _sessions[settings.session_key] = session
    return session


def _save_hierarchy_bytes(obj, hierarchy):
    """Writes the hierarchy into the object's custom property, checked: Blender 4.x leaves a
    bytes property empty or short when it is assigned over an existing one, so it is removed
    first."""
    data = hierarchy.to_bytes()
    if HIERARCHY_PROPERTY in obj:
        del obj[HIERARCHY_PROPERTY]
    obj[HIERARCHY_PROPERTY] = data
    if len(obj[HIERARCHY_PROPERTY]) != len(data):
        raise RuntimeError(f"Blender kept {len(obj[HIERARCHY_PROPERTY])} of the hierarchy's {len(data)} bytes")


def _save_fit_matrix(obj, matrix_world):
    obj[FIT_MATRIX_PROPERTY] = [float(x) for row in matrix_world for x in row]


def fit_matrix(obj):
    """The 4x4 world matrix of `obj` when its hierarchy was last fitted (identity if unknown)."""
    stored = obj.get(FIT_MATRIX_PROPERTY)
    return np.identity(4) if stored is None else np.array(stored, dtype=np.float64).reshape(4, 4)


def placement(obj):
    """The 4x4 matrix taking the hierarchy's world coordinates to where the mesh is now: the
    object's transform since the last fit (identity if it did not move)."""
    return np.array(obj.matrix_world, dtype=np.float64) @ np.linalg.inv(fit_matrix(obj))


def topology_at_compute(obj):
    """The topology fingerprint stored at Compute (core.topology), None for none."""
    return obj.get(TOPOLOGY_PROPERTY)


def start_session(obj, hierarchy, topology, matrix_world):
    """Makes `hierarchy` the object's new session (a fresh key: nothing of an older one is
    kept), computed from a mesh of fingerprint `topology` under `matrix_world`."""
    settings = obj.sphere_meshes
    settings.session_key = uuid.uuid4().hex
    settings.revision = 1
    settings.min_spheres = hierarchy.min_spheres
    settings.max_spheres = hierarchy.max_spheres
    _save_hierarchy_bytes(obj, hierarchy)
    obj[TOPOLOGY_PROPERTY] = topology
    _save_fit_matrix(obj, matrix_world)
    _sessions[settings.session_key] = Session(settings.revision, hierarchy)


def store_hierarchy(obj, session, matrix_world):
    """Saves the session's hierarchy after it was refitted in place to the mesh under `matrix_world`."""
    settings = obj.sphere_meshes
    settings.revision += 1
    session.revision = settings.revision
    session.last_level = None
    _save_hierarchy_bytes(obj, session.hierarchy)
    _save_fit_matrix(obj, matrix_world)


def level(session, sphere_count, fitted):
    """The session's level with `sphere_count` spheres, `fitted` to the mesh by the engine's
    last fit or as the decimation left it; the last one asked for is kept (the fit costs about
    as much as a rig's weights)."""
    key = (sphere_count, fitted)
    if session.last_level is None or session.last_level[0] != key:
        steps = _spheremesh.LAST_FIT_STEPS if fitted else 0  # as `spheremesh approximate`
        # Without the peak rounds, which lower the Hausdorff distance for seconds more per level
        # on bunny00 (docs/performance.md): too slow for a level switch until they are cheaper.
        session.last_level = (key, session.hierarchy.level(sphere_count, refine=steps, peak_weight=0.0))
    return session.last_level[1]


def skinning_solver(session):
    """The session's solver, factored on first use on the hierarchy's prepared mesh."""
    if session.skinning_solver is None:
        hierarchy = session.hierarchy
        session.skinning_solver = _spheremesh.SkinningSolver(hierarchy.prepared_vertices,
                                                             hierarchy.prepared_triangles)
    return session.skinning_solver


@persistent
def _forget_sessions(_):
    # Another file: its objects may reuse names and keys, so only the saved bytes are trusted.
    _sessions.clear()


def register_handlers():
    bpy.app.handlers.load_post.append(_forget_sessions)


def unregister_handlers():
    bpy.app.handlers.load_post.remove(_forget_sessions)
    _sessions.clear()
