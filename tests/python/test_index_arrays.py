"""Index arrays (triangles, edges, vertex_sphere, primitives) at the module's boundary: any
integer dtype is read as it is, and a value that is not an index of the array it points into
(negative, past the end, or an int64 past 2**31 that an int32 cast would wrap) is a ValueError
naming the array and the entry; a float array is refused, not truncated.

Run as `python3.11 test_index_arrays.py MODULE_DIR` (ctest passes the staged add-on's
directory, where _spheremesh is built)."""
import sys

import numpy as np

sys.path.insert(0, sys.argv[1])
import _spheremesh  # noqa: E402

TETRAHEDRON = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
FACES = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]
TWO_SPHERES = np.array([[0.0, 0, 0, 0.5], [1, 0, 0, 0.5]])
NO_EDGES = np.zeros((0, 2), dtype=np.int64)
NO_TRIANGLES = np.zeros((0, 3), dtype=np.int64)


def expect_value_error(call, message):
    try:
        call()
    except ValueError as error:
        assert str(error) == message, f"{str(error)!r} != {message!r}"
    else:
        raise AssertionError(f"no ValueError ({message})")


def faces_with(row, column, value, dtype=np.int64):
    faces = np.array(FACES, dtype=dtype)
    faces[row, column] = value
    return faces


# Every integer dtype reads the same mesh (uint8 and int64 included); the wrapped value of
# 2**32 + 1 as int32 would be 1, a valid corner: it must be refused, not read as 1.
for dtype in (np.int8, np.uint8, np.int16, np.uint16, np.int32, np.uint32, np.int64, np.uint64):
    assert _spheremesh.Hierarchy(TETRAHEDRON, np.array(FACES, dtype=dtype)).max_spheres == 4, dtype
expect_value_error(lambda: _spheremesh.Hierarchy(TETRAHEDRON, faces_with(3, 1, 2**32 + 1)),
                   "triangles[3, 1] = 4294967297 is not in [0, 4)")
expect_value_error(lambda: _spheremesh.Hierarchy(TETRAHEDRON, faces_with(0, 0, 2**31)),
                   "triangles[0, 0] = 2147483648 is not in [0, 4)")
expect_value_error(lambda: _spheremesh.Hierarchy(TETRAHEDRON, faces_with(1, 2, -1)),
                   "triangles[1, 2] = -1 is not in [0, 4)")
expect_value_error(lambda: _spheremesh.Hierarchy(TETRAHEDRON, faces_with(2, 0, 4, np.int32)),
                   "triangles[2, 0] = 4 is not in [0, 4)")
expect_value_error(lambda: _spheremesh.Hierarchy(TETRAHEDRON, faces_with(0, 0, 2**64 - 1, np.uint64)),
                   "triangles[0, 0] = 18446744073709551615 is not in [0, 4)")
expect_value_error(lambda: _spheremesh.Hierarchy(TETRAHEDRON, np.array(FACES, dtype=np.float64) + 0.7),
                   "triangles must hold integers, got dtype float64")
expect_value_error(lambda: _spheremesh.Hierarchy(TETRAHEDRON, np.array(FACES)[:, :2]),
                   "triangles must be an (n, 3) array, got shape (4, 2)")
expect_value_error(lambda: _spheremesh.SkinningSolver(TETRAHEDRON, faces_with(3, 2, 2**33)),
                   "triangles[3, 2] = 8589934592 is not in [0, 4)")
expect_value_error(lambda: _spheremesh.approximation_error(TETRAHEDRON, faces_with(0, 1, -5), TWO_SPHERES,
                                                          NO_EDGES, NO_TRIANGLES),
                   "input_triangles[0, 1] = -5 is not in [0, 4)")

# Sphere indices: edges and triangles of a sphere-mesh point into its spheres. An empty array
# of any dtype is fine (it holds no index to misread).
assert _spheremesh.control_primitive_count(TWO_SPHERES, np.array([[0, 1]], dtype=np.int64), NO_TRIANGLES) == 3
assert _spheremesh.control_primitive_count(TWO_SPHERES, np.zeros((0, 2)), np.zeros((0, 3))) == 2
expect_value_error(lambda: _spheremesh.control_primitive_count(TWO_SPHERES, np.array([[0, 2**32 + 1]]), NO_TRIANGLES),
                   "edges[0, 1] = 4294967297 is not in [0, 2)")
expect_value_error(lambda: _spheremesh.boundary_mesh(TWO_SPHERES, np.array([[0, 1]], dtype=np.float32), NO_TRIANGLES),
                   "edges must hold integers, got dtype float32")
expect_value_error(lambda: _spheremesh.primitive_transforms(TWO_SPHERES, NO_EDGES, np.array([[0, 1, 2]]),
                                                            np.zeros((2, 3)), np.tile([1.0, 0, 0, 0], (2, 1)),
                                                            np.ones(2)),
                   "triangles[0, 2] = 2 is not in [0, 2)")

# The rig's arrays: vertex_sphere points into the spheres, primitives into the transforms
# (-1 marks an unused slot).
solver = _spheremesh.SkinningSolver(TETRAHEDRON, np.array(FACES))
expect_value_error(lambda: solver.weights(TWO_SPHERES, NO_EDGES, NO_TRIANGLES, np.array([0, 1, 1, 2**31]), TETRAHEDRON),
                   "vertex_sphere[3] = 2147483648 is not in [0, 2)")
primitives, weights = solver.weights(TWO_SPHERES, NO_EDGES, NO_TRIANGLES, np.array([0, 0, 1, 1]), TETRAHEDRON)
identity = np.tile(np.hstack([np.eye(3), np.zeros((3, 1))]), (2, 1, 1))
moved = _spheremesh.blend_skin(TETRAHEDRON, primitives.astype(np.int64), weights, identity)
assert np.allclose(moved, TETRAHEDRON)
bad = primitives.astype(np.int64)
bad[1, 0] = 2**32
expect_value_error(lambda: _spheremesh.blend_skin(TETRAHEDRON, bad, weights, identity),
                   "primitives[1, 0] = 4294967296 is not in [-1, 2)")
print("index arrays: every bad index refused, naming its array")
