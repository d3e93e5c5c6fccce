"""Hierarchy.level with and without the last fit, on the bundled elephant.

Run as `python3.11 test_level_bindings.py MODULE_DIR` (ctest passes the staged add-on's
directory, where _spheremesh is built)."""
import pathlib
import sys

import numpy as np

sys.path.insert(0, sys.argv[1])
import _spheremesh  # noqa: E402


def read_off(path):
    words = path.read_text().split()
    assert words[0] == "OFF"
    v, f = int(words[1]), int(words[2])
    numbers = words[4:]
    vertices = np.array(numbers[:3 * v], dtype=np.float64).reshape(v, 3)
    faces = np.array(numbers[3 * v:3 * v + 4 * f], dtype=np.int32).reshape(f, 4)
    assert (faces[:, 0] == 3).all()
    return vertices, faces[:, 1:]


vertices, triangles = read_off(pathlib.Path(__file__).resolve().parents[2] / "data" / "elephant.off")
hierarchy = _spheremesh.Hierarchy(vertices, triangles)
plain = hierarchy.level(45)
assert _spheremesh.LAST_FIT_STEPS == 8  # approximate's --refine default (docs/design.md, "Last fit of a level")
refined = hierarchy.level(45, refine=_spheremesh.LAST_FIT_STEPS)

# The last fit moves spheres, not the complex: same counts, edges, triangles and regions.
assert refined.spheres.shape == plain.spheres.shape == (45, 4)
assert np.array_equal(refined.edges, plain.edges) and np.array_equal(refined.triangles, plain.triangles)
assert np.array_equal(refined.vertex_sphere, plain.vertex_sphere)
assert not np.array_equal(refined.spheres, plain.spheres), "refine moved no sphere"
assert np.isfinite(refined.spheres).all() and (refined.spheres[:, 3] >= 0).all()
# It fits the mesh better: the mean input -> union distance drops.
def m12(level):
    return _spheremesh.approximation_error(vertices, triangles, level.spheres, level.edges,
                                           level.triangles, samples=20000)["m12"]
assert m12(refined) < m12(plain), (m12(refined), m12(plain))
# Deterministic, and refine=0 is the decimation's level.
assert np.array_equal(hierarchy.level(45, refine=8).spheres, refined.spheres)
assert np.array_equal(hierarchy.level(45, refine=0).spheres, plain.spheres)
# peak_weight=0 skips the peak rounds: another fit, still better than the plain level.
squared_only = hierarchy.level(45, refine=8, peak_weight=0.0)
assert not np.array_equal(squared_only.spheres, refined.spheres)
assert m12(squared_only) < m12(plain), (m12(squared_only), m12(plain))
for arguments in ({"refine": -1}, {"refine": 8, "peak_weight": -1.0}, {"refine": 8, "peak_weight": float("nan")}):
    try:
        hierarchy.level(45, **arguments)
    except ValueError as error:
        assert next(iter(arguments.keys() - {"refine"}), "refine") in str(error), error
    else:
        raise AssertionError(f"{arguments} accepted")
print("ok")
