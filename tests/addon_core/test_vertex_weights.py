import numpy as np
import pytest

from core.vertex_weights import caller_vertex_influences, entries_by_group


def test_each_vertex_takes_its_prepared_vertex_and_dropped_ones_get_none():
    primitives = np.array([[0, 1], [2, -1]], dtype=np.int32)
    weights = np.array([[0.75, 0.25], [1.0, 0.0]])
    # Vertices 0 and 2 were welded into prepared vertex 0; vertex 3 was unreferenced.
    indices, vertex_weights = caller_vertex_influences(np.array([0, 1, 0, -1]), primitives, weights)
    assert indices.tolist() == [[0, 1], [2, -1], [0, 1], [-1, -1]]
    assert vertex_weights.tolist() == [[0.75, 0.25], [1.0, 0.0], [0.75, 0.25], [0.0, 0.0]]


def test_entries_come_grouped_with_empty_and_negative_ones_left_out():
    indices = np.array([[2, 0], [0, -1], [2, 1]])
    weights = np.array([[0.5, 0.5], [1.0, 0.3], [0.9, 0.0]])
    bounds, vertices, values = entries_by_group(indices, weights, 3)
    assert bounds == [0, 2, 2, 4]  # group 1's only entry has weight 0
    assert vertices == [0, 1, 0, 2] and values == [0.5, 1.0, 0.5, 0.9]


def test_an_index_past_the_groups_is_refused():
    with pytest.raises(ValueError, match="influence index 3 is not one of the 3 groups"):
        entries_by_group(np.array([[3]]), np.array([[1.0]]), 3)
    with pytest.raises(ValueError, match="must be the same"):
        entries_by_group(np.zeros((2, 2)), np.zeros((2, 3)), 3)
