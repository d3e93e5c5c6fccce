import numpy as np

from core.display_geometry import TUBE_SIDES, spheres_geometry, tubes_geometry, unit_icosphere


def edge_counts(triangles):
    edges = np.sort(np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]), axis=1)
    _, counts = np.unique(edges, axis=0, return_counts=True)
    return counts


def test_icosphere_is_closed_unit_and_outward():
    vertices, triangles = unit_icosphere()
    assert vertices.shape == (162, 3) and triangles.shape == (320, 3)
    assert np.allclose(np.linalg.norm(vertices, axis=1), 1.0)
    assert (edge_counts(triangles) == 2).all()  # closed: every edge in two triangles
    corners = vertices[triangles]
    normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    assert (np.einsum("ij,ij->i", normals, corners.mean(axis=1)) > 0).all()


def test_icosphere_levels():
    assert len(unit_icosphere(0)[0]) == 12 and len(unit_icosphere(1)[0]) == 42


def test_spheres_are_placed_and_indexed_per_sphere():
    spheres = np.array([[0.0, 0.0, 0.0, 1.0], [10.0, 0.0, 0.0, 2.0]])
    vertices, triangles = spheres_geometry(spheres)
    assert vertices.shape == (2 * 162, 3) and triangles.shape == (2 * 320, 3)
    assert np.allclose(np.linalg.norm(vertices[162:] - [10, 0, 0], axis=1), 2.0)
    assert triangles[:320].max() == 161 and triangles[320:].min() == 162


def test_tubes_taper_between_their_spheres():
    spheres = np.array([[0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 4.0, 2.0]])
    vertices, triangles = tubes_geometry(spheres, np.array([[0, 1]]))
    assert vertices.shape == (2 * TUBE_SIDES, 3) and triangles.shape == (2 * TUBE_SIDES, 3)
    start, end = vertices[:TUBE_SIDES], vertices[TUBE_SIDES:]
    assert np.allclose(start[:, 2], 0.0) and np.allclose(end[:, 2], 4.0)
    assert np.allclose(np.linalg.norm(start[:, :2], axis=1), 0.25) and np.allclose(np.linalg.norm(end[:, :2], axis=1), 0.5)


def test_no_edges_no_tubes():
    vertices, triangles = tubes_geometry(np.array([[0.0, 0.0, 0.0, 1.0]]), np.zeros((0, 2), dtype=np.int32))
    assert vertices.shape == (0, 3) and triangles.shape == (0, 3)
