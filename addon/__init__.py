"""Sphere-meshes (Thiery, Guy, Boubekeur, SIGGRAPH Asia 2013) in Blender.

Approximates the active mesh by a sphere-mesh and its collapse hierarchy, shows it, builds a
skinning rig from it and switches levels of detail in a multi-resolution editing session.
All numerics live in the native module `_spheremesh`; this package holds UI and object building.
Works as a legacy add-on (bl_info, Blender 3.4) and as a 4.2+ extension (blender_manifest.toml):
imports are relative and the package name comes from `__package__`.
"""
bl_info = {
    "name": "Sphere Meshes",
    "author": "Sphere Meshes developers",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "View3D > Sidebar > Sphere Meshes",
    "description": "Extreme shape approximation and automatic multi-resolution rigs",
    "category": "Rigging",
}

import bpy

from . import operators, panels, properties, session_state

classes = (
    properties.SphereMeshSettings,
    *operators.classes,
    *panels.classes,
)


def register():
    for cls in classes:
        bpy.utils.register_class(cls)
    properties.register_object_settings()
    session_state.register_handlers()


def unregister():
    session_state.unregister_handlers()
    properties.unregister_object_settings()
    for cls in reversed(classes):
        bpy.utils.unregister_class(cls)
