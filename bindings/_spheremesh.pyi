"""Sphere-meshes (Thiery, Guy, Boubekeur 2013): native engine.

Arrays are numpy: vertices (n, 3) float64, triangles (m, 3) int32 (0-based). Bad input raises
ValueError naming the problem. Long calls release the GIL.
"""
from typing import Callable, Optional, Union

import numpy as np

class Cancelled(RuntimeError):
    """Raised by a build whose progress callback returned False or whose Progress was cancelled."""

class Progress:
    """Progress of a build running in another thread: poll `fraction`, call `cancel()`."""
    def __init__(self) -> None: ...
    @property
    def fraction(self) -> float: ...
    @property
    def cancelled(self) -> bool: ...
    def cancel(self) -> None: ...

class Level:
    """The sphere-mesh after the collapses down to a sphere count."""
    @property
    def spheres(self) -> np.ndarray: """(k, 4) float64: x, y, z, radius."""
    @property
    def edges(self) -> np.ndarray: """(e, 2) int32 wire edges (in no triangle)."""
    @property
    def triangles(self) -> np.ndarray: """(t, 3) int32."""
    @property
    def vertex_sphere(self) -> np.ndarray: """(n,) int32 per caller vertex: its sphere, -1 if dropped."""
    @property
    def prepared_vertex_sphere(self) -> np.ndarray: """Per prepared vertex: its sphere."""
    @property
    def sphere_node(self) -> np.ndarray: """(k,) int32 per sphere: its node in the hierarchy."""

class Hierarchy:
    """Whole collapse hierarchy of a triangle mesh; any level is extracted without re-running.

    The mesh is prepared first (duplicate vertices welded, unreferenced ones and degenerate
    triangles dropped, orientation made consistent and outward); `report` says what was found.
    `progress` is None, a Progress, or a callable f(fraction) -> bool (False cancels).
    """
    def __init__(self, vertices: np.ndarray, triangles: np.ndarray, sigma: float = 1.0,
                 enrichment: float = 0.0, point_pull: float = 1e-3, prevent_flips: bool = True,
                 progress: Union[None, Progress, Callable[[float], bool]] = None) -> None: ...
    @property
    def min_spheres(self) -> int: ...
    @property
    def max_spheres(self) -> int: ...
    @property
    def report(self) -> str: ...
    @property
    def sigma(self) -> float: ...
    @property
    def enrichment(self) -> float: ...
    @property
    def prepared_vertices(self) -> np.ndarray: ...
    @property
    def prepared_triangles(self) -> np.ndarray: ...
    @property
    def prepared_vertex(self) -> np.ndarray: """(n,) int32 per caller vertex: prepared vertex or -1."""
    @property
    def collapse_cost(self) -> np.ndarray: ...
    def level(self, spheres: int) -> Level:
        """Raises ValueError unless min_spheres <= spheres <= max_spheres."""
    def to_bytes(self) -> bytes: ...
    @staticmethod
    def from_bytes(data: bytes) -> "Hierarchy": ...
