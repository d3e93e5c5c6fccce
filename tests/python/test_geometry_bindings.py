"""The geometry bindings against answers known in closed form, and their input checks.

Run as `python3.11 test_geometry_bindings.py MODULE_DIR` (ctest passes the staged add-on's
directory, where _spheremesh is built)."""
import math
import sys

import numpy as np

sys.path.insert(0, sys.argv[1])
import _spheremesh  # noqa: E402

NO_EDGES = np.zeros((0, 2), dtype=np.int32)
NO_TRIANGLES = np.zeros((0, 3), dtype=np.int32)
UNIT_SPHERE = np.array([[0.0, 0.0, 0.0, 1.0]])


def expect_value_error(call, fragment):
    try:
        call()
    except ValueError as error:
        assert fragment in str(error), f"{fragment!r} not in {error}"
    else:
        raise AssertionError(f"no ValueError ({fragment})")


# A unit sphere's boundary mesh: numpy arrays of the stated dtypes, vertices on the sphere.
vertices, triangles = _spheremesh.boundary_mesh(UNIT_SPHERE, NO_EDGES, NO_TRIANGLES, 32)
assert vertices.dtype == np.float64 and vertices.shape[1] == 3 and len(vertices) > 1000
assert triangles.dtype == np.int32 and triangles.shape[1] == 3 and triangles.max() < len(vertices)
assert np.abs(np.linalg.norm(vertices, axis=1) - 1.0).max() < 1e-4

# That mesh against a sphere of radius 0.9 at the same centre: every distance is 0.1 (up to the
# chord sag of the mesh, below 0.0005 at this resolution), i.e. 0.1 / (2 sqrt 3) of the diagonal.
expected = 100.0 * 0.1 / (2.0 * math.sqrt(3.0))
error = _spheremesh.approximation_error(vertices, triangles, np.array([[0.0, 0.0, 0.0, 0.9]]),
                                        NO_EDGES, NO_TRIANGLES, samples=20000)
assert set(error) == {"hausdorff", "m12", "m21"}, error
for key in ("hausdorff", "m12", "m21"):
    assert abs(error[key] - expected) < 0.02, (key, error[key], expected)

# Bad input: ValueError naming what was wrong.
expect_value_error(lambda: _spheremesh.boundary_mesh(np.zeros((2, 3)), NO_EDGES, NO_TRIANGLES), "spheres")
expect_value_error(lambda: _spheremesh.boundary_mesh(UNIT_SPHERE, NO_EDGES, NO_TRIANGLES, 1), "resolution")
expect_value_error(lambda: _spheremesh.approximation_error(vertices[:, :2], triangles, UNIT_SPHERE, NO_EDGES,
                                                          NO_TRIANGLES), "input_vertices")
expect_value_error(lambda: _spheremesh.approximation_error(vertices, triangles, UNIT_SPHERE, NO_EDGES,
                                                          NO_TRIANGLES, samples=0), "sample")
print("test_geometry_bindings: OK")
