"""The add-on's rig steps on degenerate meshes: each ends in a sane rig or a ValueError, never
a crash (Blender's process would go with it).

Run as `python3.11 test_degenerate_rig.py MODULE_DIR` (ctest passes the staged add-on's
directory, where _spheremesh is built)."""
import sys

import numpy as np

sys.path.insert(0, sys.argv[1])
import _spheremesh  # noqa: E402
from expected_errors import value_error  # noqa: E402


def rig(vertices, triangles):
    """What session_state and levels.rig_level do for every level, then a rest pose deformed
    and a refit; returns the (primitives, weights) of each level."""
    hierarchy = _spheremesh.Hierarchy(vertices, triangles)
    solver = _spheremesh.SkinningSolver(hierarchy.prepared_vertices, hierarchy.prepared_triangles)
    rigs = []
    for count in range(hierarchy.min_spheres, hierarchy.max_spheres + 1):
        level = hierarchy.level(count, refine=_spheremesh.LAST_FIT_STEPS, peak_weight=0.0)
        primitives, weights = solver.weights(level.spheres, level.edges, level.triangles,
                                             level.prepared_vertex_sphere, hierarchy.prepared_vertices)
        transforms = _spheremesh.primitive_transforms(level.spheres, level.edges, level.triangles,
                                                      np.zeros((count, 3)), np.tile([1.0, 0, 0, 0], (count, 1)),
                                                      np.ones(count))
        rest = _spheremesh.blend_skin(hierarchy.prepared_vertices, primitives, weights, transforms.reshape(-1, 3, 4))
        assert np.allclose(rest, hierarchy.prepared_vertices, atol=1e-12), (count, rest)
        rigs.append((primitives, weights))
    _spheremesh.refit(hierarchy, vertices)
    return rigs


# Four points on a line under two zero-area triangles: approximate worked, then the solver's
# factorisation wrote through an empty matrix (the segfault of build_rig). Without area there is
# nothing to diffuse over: each vertex follows one primitive rigidly.
line = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]], dtype=np.float64)
for primitives, weights in rig(line, np.array([[0, 1, 2], [1, 2, 3]], dtype=np.int32)):
    assert (primitives[:, 0] >= 0).all() and (weights[:, 0] == 1.0).all(), (primitives, weights)

# A triangle plus a sliver hanging off it: the sliver's own vertices have no Laplacian row (the
# same overflow) and get weight 1 on one primitive; every vertex's weights sum to 1.
with_sliver = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [2, 0, 0], [3, 0, 0]], dtype=np.float64)
for primitives, weights in rig(with_sliver, np.array([[0, 1, 2], [1, 3, 4]], dtype=np.int32)):
    assert np.allclose(weights.sum(axis=1), 1.0) and (weights[3:, 0] == 1.0).all(), weights

# A solver made straight from arrays with an unreferenced vertex (the add-on passes prepared
# meshes, which have none; other callers may not).
triangle = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0.2, 0.2, 0]], dtype=np.float64)
solver = _spheremesh.SkinningSolver(triangle, np.array([[0, 1, 2]], dtype=np.int32))
primitives, weights = solver.weights(np.array([[0.3, 0.3, 0, 0.1]]), np.zeros((0, 2), np.int32),
                                     np.zeros((0, 3), np.int32), np.zeros(4, np.int32), triangle)
assert (primitives[:, 0] == 0).all() and (weights[:, 0] == 1.0).all(), (primitives, weights)


# Every index primitive_transforms receives is checked before it is read.
spheres = np.array([[0, 0, 0, 1], [1, 0, 0, 1]], dtype=np.float64)
identity = (np.zeros((2, 3)), np.tile([1.0, 0, 0, 0], (2, 1)), np.ones(2))
no_edges, no_triangles = np.zeros((0, 2), np.int32), np.zeros((0, 3), np.int32)
message = value_error(lambda: _spheremesh.primitive_transforms(spheres, np.array([[0, 7]]), no_triangles, *identity))
assert message == "edges[0, 1] = 7 is not in [0, 2)", message
message = value_error(lambda: _spheremesh.primitive_transforms(spheres, no_edges, np.array([[0, 1, 100000000]]),
                                                               *identity))
assert message == "triangles[0, 2] = 100000000 is not in [0, 2)", message
message = value_error(lambda: _spheremesh.primitive_transforms(spheres, np.array([[-5, 1]]), no_triangles, *identity))
assert message == "edges[0, 0] = -5 is not in [0, 2)", message

# A mesh of one point has no scale to spread weights over.
point = np.ones((3, 3))
message = value_error(lambda: _spheremesh.SkinningSolver(point, np.array([[0, 1, 2]], dtype=np.int32)))
assert "too small or too large for double precision (bounding-box diagonal 0)" in message, message
print("ok")
