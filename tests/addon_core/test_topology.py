import numpy as np

from core.topology import fingerprint, is_invertible, world_positions, world_triangles

QUAD_AND_TRIANGLE = (5, [4, 3], [0, 1, 2, 3, 2, 1, 4])


def test_fingerprint_ignores_positions_and_sees_every_change_of_structure():
    base = fingerprint(*QUAD_AND_TRIANGLE)
    assert fingerprint(*QUAD_AND_TRIANGLE) == base
    assert fingerprint(6, [4, 3], [0, 1, 2, 3, 2, 1, 4]) != base  # a vertex added
    assert fingerprint(5, [4, 3], [0, 1, 2, 3, 2, 1, 0]) != base  # reconnected
    assert fingerprint(5, [3, 4], [0, 1, 2, 3, 2, 1, 4]) != base  # same corners, other faces
    assert fingerprint(5, [4], [0, 1, 2, 3]) != base  # a face deleted


def test_world_positions_apply_the_whole_affine_matrix():
    matrix = np.diag([3.0, 0.5, -1.0, 1.0])
    matrix[:3, 3] = [10.0, 20.0, 30.0]
    assert world_positions([[1.0, 2.0, 3.0]], matrix).tolist() == [[13.0, 21.0, 27.0]]


def test_a_mirroring_matrix_turns_the_winding_back():
    triangles = np.array([[0, 1, 2]])
    assert world_triangles(triangles, np.diag([1.0, 2.0, 3.0, 1.0])).tolist() == [[0, 1, 2]]
    assert world_triangles(triangles, np.diag([-1.0, 2.0, 3.0, 1.0])).tolist() == [[2, 1, 0]]
    # The normal of the flipped triangle points where the mirrored surface's outside is.
    corners = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    mirror = np.diag([1.0, 1.0, -1.0, 1.0])
    world = world_positions(corners, mirror)[world_triangles(triangles, mirror)[0]]
    assert np.cross(world[1] - world[0], world[2] - world[0])[2] < 0


def test_a_flat_matrix_is_not_invertible():
    assert is_invertible(np.diag([1e-6, 1e-6, 1e-6, 1.0]))
    assert not is_invertible(np.diag([1.0, 0.0, 1.0, 1.0]))
    assert not is_invertible(np.zeros((4, 4)))
