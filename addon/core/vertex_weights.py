"""The skinning solver's influences, taken to the mesh's vertices and sorted for writing."""
import numpy as np


def caller_vertex_influences(prepared_vertex, primitives, weights):
    """Per mesh vertex, its prepared vertex's influences: the engine works on the prepared
    (welded, cleaned) mesh, and `prepared_vertex` ((n,) int) maps each mesh vertex to it, -1 for
    a vertex the engine dropped (unreferenced), which gets none.
    primitives, weights: (#prepared, m). Returns ((n, m) int32 with -1 for none, (n, m) float64)."""
    prepared_vertex = np.asarray(prepared_vertex)
    primitives, weights = np.asarray(primitives), np.asarray(weights)
    kept = prepared_vertex >= 0
    vertex_primitives = np.full((len(prepared_vertex), primitives.shape[1]), -1, dtype=np.int32)
    vertex_weights = np.zeros((len(prepared_vertex), primitives.shape[1]))
    vertex_primitives[kept] = primitives[prepared_vertex[kept]]
    vertex_weights[kept] = weights[prepared_vertex[kept]]
    return vertex_primitives, vertex_weights


def entries_by_group(influence_indices, influence_weights, group_count):
    """The (#V, m) influences (group indices, weights) as one run of entries per group, for a
    writer that adds a group's entries together: (bounds, vertices, weights) where group g's
    entries are vertices[bounds[g]:bounds[g + 1]] with their weights (Python lists; vertices
    ascending within a group). Entries with index < 0 or weight <= 0 are left out; ValueError
    if an index is >= group_count or the shapes differ."""
    indices = np.asarray(influence_indices, dtype=np.int64)
    weights = np.asarray(influence_weights, dtype=np.float64)
    if indices.shape != weights.shape or indices.ndim != 2:
        raise ValueError(f"influence indices {indices.shape} and weights {weights.shape} must be the same (#V, m)")
    if indices.size and indices.max() >= group_count:
        raise ValueError(f"influence index {indices.max()} is not one of the {group_count} groups")
    vertices = np.broadcast_to(np.arange(len(indices))[:, None], indices.shape)
    used = (indices >= 0) & (weights > 0.0)
    indices, vertices, weights = indices[used], vertices[used], weights[used]
    order = np.argsort(indices, kind="stable")
    bounds = np.searchsorted(indices[order], np.arange(group_count + 1)).tolist()
    return bounds, vertices[order].tolist(), weights[order].tolist()
