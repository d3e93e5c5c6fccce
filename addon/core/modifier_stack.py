"""Which modifiers the rig needs applied.

Vertex groups and an Armature modifier give weights to the mesh's own vertices. A modifier
that makes new vertices (Mirror, Subdivision, Solidify, Array, ...) before the Armature would
hand it vertices without weights of their own (Mirror's copies share their originals' and move
the same way). So the stack is applied up to its last such modifier; pure deformers after it
keep each vertex and stay live.
"""

# Blender's modifier types that only move vertices (eModifierTypeType_OnlyDeform).
DEFORM_ONLY = frozenset({
    "ARMATURE", "CAST", "CURVE", "DISPLACE", "HOOK", "LAPLACIANDEFORM", "LATTICE", "MESH_DEFORM",
    "SHRINKWRAP", "SIMPLE_DEFORM", "SMOOTH", "CORRECTIVE_SMOOTH", "LAPLACIANSMOOTH",
    "SURFACE_DEFORM", "WARP", "WAVE", "MESH_CACHE",
})


def leading_count_to_apply(modifier_types):
    """How many modifiers, from the top of a stack of (enabled) modifier types, must be applied
    so that none of the rest adds or removes vertices: up to the last one not DEFORM_ONLY."""
    return max((i + 1 for i, kind in enumerate(modifier_types) if kind not in DEFORM_ONLY), default=0)
