"""Names the add-on gives to what it makes, and custom properties it reads back."""
import re

SOURCE_PROPERTY = "sphere_meshes_source"  # on every object we make: the mesh it belongs to
DISPLAY_PART = "sphere_meshes_display"  # on each display object: which part it shows
SPHERE_PROPERTY = "sphere_meshes_sphere"  # on each handle: its sphere's index in the level
HIERARCHY_PROPERTY = "sphere_meshes_hierarchy"  # on the mesh object: the hierarchy's bytes
TOPOLOGY_PROPERTY = "sphere_meshes_topology"  # on the mesh object: fingerprint at Compute
FIT_MATRIX_PROPERTY = "sphere_meshes_fit_matrix"  # on the mesh object: its world matrix at the last fit

MODIFIER_NAME = "Sphere Meshes Rig"
ROOT_BONE = "root"
PRIMITIVE_GROUP = re.compile(r"^(sphere|edge|triangle)\.\d+$")


def primitive_names(sphere_count, edge_count, triangle_count):
    """Bone and vertex-group names of the control primitives, in the skinning solver's order
    (spheres, wire edges, triangles): `sphere.000`, `edge.000`, `triangle.000`, ..."""
    return ([f"sphere.{i:03d}" for i in range(sphere_count)]
            + [f"edge.{i:03d}" for i in range(edge_count)]
            + [f"triangle.{i:03d}" for i in range(triangle_count)])
