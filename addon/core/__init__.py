"""The add-on's Blender-free parts: names, display geometry, vertex weights, the topology
fingerprint, property ranges, the modifier stack's rule and checked output files.

Nothing here imports `bpy` (or the native module): plain Python and NumPy, tested with pytest
(tests/addon_core/), as glTF-Blender-IO keeps `io/` apart from `blender/`.
"""
