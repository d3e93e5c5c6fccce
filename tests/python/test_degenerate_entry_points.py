"""Every entry point of the module on degenerate meshes: each call ends in a ValueError with the
expected message or in a result checked for sanity, never in undefined behaviour (this suite
also runs under the sanitizer build).

The meshes: four collinear points, a flat grid, all points equal, triangles repeating a corner,
unreferenced vertices, a single triangle, and a sliver. The entry points: Hierarchy, level with
the last fit, refit and a level after it, SkinningSolver.weights, primitive_transforms,
blend_skin, boundary_mesh and approximation_error.

Run as `python3.11 test_degenerate_entry_points.py MODULE_DIR`."""
import sys

import numpy as np

sys.path.insert(0, sys.argv[1])
import _spheremesh  # noqa: E402
from expected_errors import value_error  # noqa: E402


def grid(n):
    """An n x n flat grid of unit squares, two triangles each."""
    xs, ys = np.meshgrid(np.arange(n, dtype=np.float64), np.arange(n, dtype=np.float64))
    vertices = np.column_stack([xs.ravel(), ys.ravel(), np.zeros(n * n)])
    triangles = []
    for y in range(n - 1):
        for x in range(n - 1):
            a = y * n + x
            triangles += [[a, a + 1, a + n + 1], [a, a + n + 1, a + n]]
    return vertices, np.array(triangles, dtype=np.int32)


TETRAHEDRON = (np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=np.float64),
               np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]], dtype=np.int32))

MESHES = {
    "collinear": (np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]], dtype=np.float64),
                  np.array([[0, 1, 2], [1, 2, 3]], dtype=np.int32)),
    "coplanar": grid(6),
    "zero_area": (np.full((4, 3), 0.5), np.array([[0, 1, 2], [1, 2, 3]], dtype=np.int32)),
    "repeated_corner": (TETRAHEDRON[0], np.vstack([TETRAHEDRON[1], [[0, 0, 1], [2, 3, 3]]]).astype(np.int32)),
    "unreferenced": (np.vstack([TETRAHEDRON[0], [[5, 5, 5], [-3, 2, 1]]]), TETRAHEDRON[1]),
    "single_triangle": (np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], dtype=np.float64),
                        np.array([[0, 1, 2]], dtype=np.int32)),
    "sliver": (np.array([[0, 0, 0], [1, 0, 0], [0.5, 1e-9, 0], [0.5, 0.5, 0.8]], dtype=np.float64),
               np.array([[0, 1, 2], [0, 2, 3], [1, 3, 2], [0, 3, 1]], dtype=np.int32)),
}

# All points equal: no entry point has anything to work on, and each says so.
ZERO_AREA_MESSAGES = {
    "Hierarchy": "the mesh has no usable triangle (all are degenerate)",
    "SkinningSolver": "skinning: the mesh is too small or too large for double precision (bounding-box diagonal 0)",
    "approximation_error": "the mesh has no usable triangle (all are degenerate)",
}

IDENTITY = lambda count: (np.zeros((count, 3)), np.tile([1.0, 0, 0, 0], (count, 1)), np.ones(count))


def check_level(name, hierarchy, level, vertices, triangles):
    """A level's arrays are consistent, and every step after it (weights, transforms, skinning,
    boundary mesh, measure) gives a sane result."""
    input_triangles = triangles
    spheres, edges, triangles = level.spheres, level.edges, level.triangles
    count = len(spheres)
    assert np.isfinite(spheres).all() and (spheres[:, 3] >= 0).all(), (name, spheres)
    for elements in (edges, triangles):
        assert elements.size == 0 or (0 <= elements.min() and elements.max() < count), (name, elements)
    assert len(level.vertex_sphere) == len(vertices), name
    referenced = hierarchy.prepared_vertex >= 0
    assert (level.vertex_sphere[~referenced] == -1).all(), (name, level.vertex_sphere)
    assert (0 <= level.vertex_sphere[referenced]).all() and (level.vertex_sphere < count).all(), name

    prepared = hierarchy.prepared_vertices
    solver = _spheremesh.SkinningSolver(prepared, hierarchy.prepared_triangles)
    primitives, weights = solver.weights(spheres, edges, triangles, level.prepared_vertex_sphere, prepared)
    assert primitives.shape == weights.shape and len(primitives) == len(prepared), name
    assert np.isfinite(weights).all() and (weights >= 0).all(), (name, weights)
    assert np.allclose(weights.sum(axis=1), 1.0), (name, weights)
    used = primitives >= 0
    total = _spheremesh.control_primitive_count(spheres, edges, triangles)
    assert (primitives[used] < total).all() and (weights[~used] == 0).all(), (name, primitives)

    transforms = _spheremesh.primitive_transforms(spheres, edges, triangles, *IDENTITY(count))
    assert transforms.shape == (total, 3, 4) and np.isfinite(transforms).all(), (name, transforms)
    rest = _spheremesh.blend_skin(prepared, primitives, weights, transforms)
    assert np.allclose(rest, prepared, atol=1e-9), (name, rest - prepared)
    shift = np.tile([0.0, 0.0, 2.0], (count, 1))
    moved = _spheremesh.blend_skin(prepared, primitives, weights,
                                   _spheremesh.primitive_transforms(spheres, edges, triangles, shift,
                                                                    *IDENTITY(count)[1:]))
    assert np.allclose(moved, prepared + [0, 0, 2], atol=1e-9), (name, moved - prepared)

    boundary_vertices, boundary_triangles = _spheremesh.boundary_mesh(spheres, edges, triangles, 16)
    assert np.isfinite(boundary_vertices).all(), name
    assert boundary_triangles.size == 0 or boundary_triangles.max() < len(boundary_vertices), name

    measure = lambda: _spheremesh.approximation_error(vertices, input_triangles, spheres, edges, triangles,
                                                      samples=2000, resolution=16)
    corners = vertices[input_triangles]
    if np.linalg.norm(np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]), axis=1).sum() == 0:
        message = value_error(measure)
        assert message == "the input has no surface area", (name, message)
        return
    try:
        error = measure()
    except ValueError as refusal:
        # A flat sheet gives slabs of no thickness, a sliver spheres of 1e-10: the measure's
        # grid may see no surface in such a union, and then says so.
        diagonal = np.linalg.norm(vertices.max(axis=0) - vertices.min(axis=0))
        assert spheres[:, 3].max() < 1e-6 * diagonal, (name, spheres, refusal)
        assert str(refusal) == "the sphere-mesh (all radii 0?) has no surface area", (name, refusal)
        return
    assert set(error) == {"hausdorff", "m12", "m21"}, (name, error)
    assert all(np.isfinite(value) and value >= 0 for value in error.values()), (name, error)
    assert error["m12"] <= error["hausdorff"] + 1e-9 and error["m21"] <= error["hausdorff"] + 1e-9, (name, error)


for name, (vertices, triangles) in MESHES.items():
    if name == "zero_area":
        one_sphere = (np.array([[0.5, 0.5, 0.5, 1.0]]), np.zeros((0, 2), np.int32), np.zeros((0, 3), np.int32))
        for entry_point, call in (
                ("Hierarchy", lambda: _spheremesh.Hierarchy(vertices, triangles)),
                ("SkinningSolver", lambda: _spheremesh.SkinningSolver(vertices, triangles)),
                ("approximation_error", lambda: _spheremesh.approximation_error(vertices, triangles, *one_sphere))):
            message = value_error(call)
            assert message == ZERO_AREA_MESSAGES[entry_point], (entry_point, message)
        continue
    hierarchy = _spheremesh.Hierarchy(vertices, triangles)
    assert 1 <= hierarchy.min_spheres <= hierarchy.max_spheres <= len(vertices), (name, hierarchy.report)
    message = value_error(lambda: hierarchy.level(hierarchy.max_spheres + 1))
    assert str(hierarchy.max_spheres + 1) in message, (name, message)
    for count in range(hierarchy.min_spheres, hierarchy.max_spheres + 1):
        for refine in (0, _spheremesh.LAST_FIT_STEPS):
            level = hierarchy.level(count, refine=refine)
            assert len(level.spheres) == count, (name, count, level.spheres)
            check_level(name, hierarchy, level, vertices, triangles)

    # A refit to the mesh moved and scaled follows it: every sphere moves with the mesh.
    before = hierarchy.level(hierarchy.min_spheres).spheres
    _spheremesh.refit(hierarchy, vertices * 2.0 + [10.0, -4.0, 3.0])
    after = hierarchy.level(hierarchy.min_spheres).spheres
    assert np.allclose(after[:, :3], before[:, :3] * 2.0 + [10.0, -4.0, 3.0], atol=1e-6), (name, before, after)
    assert np.allclose(after[:, 3], before[:, 3] * 2.0, atol=1e-6), (name, before, after)
    check_level(name, hierarchy, hierarchy.level(hierarchy.max_spheres, refine=_spheremesh.LAST_FIT_STEPS),
                vertices * 2.0 + [10.0, -4.0, 3.0], triangles)

    message = value_error(lambda: _spheremesh.refit(hierarchy, vertices[:-1]))
    assert "vertices" in message, (name, message)
    nan = vertices.copy()
    nan[0, 1] = np.nan
    message = value_error(lambda: _spheremesh.refit(hierarchy, nan))
    assert "finite" in message, (name, message)

print("ok")
