"""A mesh's topology as one string, and its geometry in world space.

The hierarchy's per-vertex maps are only valid for the topology it was computed from: the
fingerprint, stored at Compute, is compared before weights are written or a level refitted.
"""
import hashlib

import numpy as np


def fingerprint(vertex_count, face_sizes, corner_vertices):
    """A hex digest of the face structure: the vertex count, each face's corner count ((f,) int)
    and the corners' vertex indices ((sum of face_sizes,) int). Positions do not enter it, so
    moving vertices or posing keeps it; adding, deleting or reconnecting vertices changes it."""
    digest = hashlib.sha256()
    digest.update(np.int64(vertex_count).tobytes())
    for array in (face_sizes, corner_vertices):
        array = np.ascontiguousarray(array, dtype="<i8")
        digest.update(np.int64(len(array)).tobytes())
        digest.update(array.tobytes())
    return digest.hexdigest()


def world_positions(local_positions, matrix_world):
    """(n, 3) float64: the (n, 3) local positions under the 4x4 object matrix (affine)."""
    matrix = np.asarray(matrix_world, dtype=np.float64).reshape(4, 4)
    return np.asarray(local_positions, dtype=np.float64) @ matrix[:3, :3].T + matrix[:3, 3]


def world_triangles(triangles, matrix_world):
    """The (t, 3) triangles, outward in world space: a mirroring matrix (negative determinant)
    turns each triangle's winding, so it is reversed back."""
    matrix = np.asarray(matrix_world, dtype=np.float64).reshape(4, 4)
    triangles = np.asarray(triangles)
    return triangles[:, ::-1].copy() if np.linalg.det(matrix[:3, :3]) < 0.0 else triangles


def is_invertible(matrix_world):
    """Whether the 4x4 matrix keeps three dimensions (no axis scaled to zero)."""
    linear = np.asarray(matrix_world, dtype=np.float64).reshape(4, 4)[:3, :3]
    scale = np.abs(linear).max()
    return scale > 0.0 and abs(np.linalg.det(linear / scale)) > 1e-12
