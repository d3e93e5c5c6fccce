"""Vertices and triangles of the display's parts, from a level's arrays, in bulk."""
import functools

import numpy as np

ICOSPHERE_SUBDIVISIONS = 2  # 162 vertices per sphere: round enough, light for 500 spheres
TUBE_SIDES = 8
TUBE_RADIUS = 0.25  # of the sphere radius at each end: thin enough to see the spheres through


@functools.lru_cache(maxsize=None)
def unit_icosphere(subdivisions=ICOSPHERE_SUBDIVISIONS):
    """(vertices (n, 3) float64 on the unit sphere, triangles (m, 3) int32, outward): an
    icosahedron whose triangles are split in four `subdivisions` times (12, 42, 162, ... vertices)."""
    golden = (1.0 + 5.0 ** 0.5) / 2.0
    vertices = [(-1, golden, 0), (1, golden, 0), (-1, -golden, 0), (1, -golden, 0),
                (0, -1, golden), (0, 1, golden), (0, -1, -golden), (0, 1, -golden),
                (golden, 0, -1), (golden, 0, 1), (-golden, 0, -1), (-golden, 0, 1)]
    triangles = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
                 (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
                 (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    vertices = [np.array(v, dtype=np.float64) for v in vertices]
    for _ in range(subdivisions):
        midpoints = {}

        def midpoint(a, b):
            key = (min(a, b), max(a, b))
            if key not in midpoints:
                midpoints[key] = len(vertices)
                vertices.append(0.5 * (vertices[a] + vertices[b]))
            return midpoints[key]

        split = []
        for a, b, c in triangles:
            ab, bc, ca = midpoint(a, b), midpoint(b, c), midpoint(c, a)
            split += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        triangles = split
    points = np.array(vertices)
    points /= np.linalg.norm(points, axis=1, keepdims=True)
    return points, np.array(triangles, dtype=np.int32)


def spheres_geometry(spheres):
    """Vertices and triangles of one icosphere per row (x, y, z, r) of the (k, 4) `spheres`."""
    unit_vertices, unit_triangles = unit_icosphere()
    vertices = spheres[:, None, :3] + spheres[:, None, 3:4] * unit_vertices[None]
    offsets = len(unit_vertices) * np.arange(len(spheres), dtype=np.int32)
    triangles = unit_triangles[None] + offsets[:, None, None]
    return vertices.reshape(-1, 3), triangles.reshape(-1, 3)


def tubes_geometry(spheres, edges):
    """Vertices and triangles of a tapered tube along each (i, j) row of `edges` (indices into
    the (k, 4) `spheres`), TUBE_RADIUS of each end's sphere radius thick."""
    start, end = spheres[edges[:, 0], :3], spheres[edges[:, 1], :3]
    axis = end - start
    axis /= np.maximum(np.linalg.norm(axis, axis=1, keepdims=True), 1e-30)
    # Any vector not parallel to the axis gives a frame around it.
    helper = np.where(np.abs(axis[:, :1]) < 0.9, [[1.0, 0.0, 0.0]], [[0.0, 1.0, 0.0]])
    side_u = np.cross(axis, helper)
    side_u /= np.linalg.norm(side_u, axis=1, keepdims=True)
    side_v = np.cross(axis, side_u)
    angles = np.linspace(0.0, 2.0 * np.pi, TUBE_SIDES, endpoint=False)
    ring = np.cos(angles)[None, :, None] * side_u[:, None] + np.sin(angles)[None, :, None] * side_v[:, None]
    radii = TUBE_RADIUS * spheres[edges, 3]  # (e, 2)
    start_ring = start[:, None] + radii[:, 0, None, None] * ring
    end_ring = end[:, None] + radii[:, 1, None, None] * ring
    vertices = np.concatenate([start_ring, end_ring], axis=1)  # (e, 2 * sides, 3)
    side = np.arange(TUBE_SIDES, dtype=np.int32)
    following = (side + 1) % TUBE_SIDES
    quads_as_triangles = np.concatenate([
        np.stack([side, following, following + TUBE_SIDES], axis=1),
        np.stack([side, following + TUBE_SIDES, side + TUBE_SIDES], axis=1)])
    offsets = 2 * TUBE_SIDES * np.arange(len(edges), dtype=np.int32)
    triangles = quads_as_triangles[None] + offsets[:, None, None]
    return vertices.reshape(-1, 3), triangles.reshape(-1, 3)
