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

LAST_FIT_STEPS: int
"""Steps of the level's last fit that `spheremesh approximate` takes by default (`--refine`)."""

class Hierarchy:
    """Whole collapse hierarchy of a triangle mesh; any level is extracted without re-running.

    The mesh is prepared first (duplicate vertices welded, unreferenced ones and degenerate
    triangles dropped, orientation made consistent and outward); `report` says what was found.
    `progress` is None, a Progress, or a callable f(fraction) -> bool (False cancels).
    """
    def __init__(self, vertices: np.ndarray, triangles: np.ndarray, sigma: float = 1.0,
                 enrichment: float = 0.0, point_pull: float = 1e-2, prevent_flips: bool = True,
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
    def level(self, spheres: int, refine: int = 0, peak_weight: float = 1000.0) -> Level:
        """Raises ValueError unless min_spheres <= spheres <= max_spheres (or peak_weight is
        negative or not finite). refine > 0: that many steps of the level's last fit against the
        prepared mesh (`spheremesh approximate --refine`, whose default is 8), then two rounds of
        as many on the peak term of weight `peak_weight` (`--peak-weight`; 0: none, several
        times cheaper); refine 0: the decimation's spheres."""
    def to_bytes(self) -> bytes: ...
    @staticmethod
    def from_bytes(data: bytes) -> "Hierarchy": ...

# --- Rig: refit, skinning weights, deformation (native/include/spheremesh/skinning_weights.h) ---
# Control primitives of a level are numbered spheres first, then wire edges, then triangles:
# primitive j < k is sphere j, k <= j < k + e is edge j - k, the rest are triangles.

def refit(hierarchy: Hierarchy, vertices: np.ndarray) -> None:
    """Refits every node sphere to new positions (n, 3) of the vertices the Hierarchy was built
    from (same order and connectivity). Linear time; levels extracted afterwards follow the new
    shape. Raises ValueError on a wrong shape or non-finite coordinates."""

def control_primitive_count(spheres: np.ndarray, edges: np.ndarray, triangles: np.ndarray) -> int: ...

class SkinningSolver:
    """Factors (L + lambda M) of one mesh once (cotangent Laplacian, lumped mass,
    lambda = 1 / (spread * bbox diagonal)^2); every level's weights then cost only solves.

    Build it on `hierarchy.prepared_vertices`, `hierarchy.prepared_triangles`. `spread` is how far
    weights spread beyond a primitive's region, as a fraction of the bounding-box diagonal (they
    decay like exp(-d / (spread * bbd))); scale- and translation-free."""
    def __init__(self, vertices: np.ndarray, triangles: np.ndarray, spread: float = 0.02) -> None: ...
    @property
    def vertex_count(self) -> int: ...
    @property
    def spread(self) -> float: ...
    def weights(self, spheres: np.ndarray, edges: np.ndarray, triangles: np.ndarray,
                vertex_sphere: np.ndarray, vertices: np.ndarray,
                max_influences: int = 4) -> tuple[np.ndarray, np.ndarray]:
        """Weights of a level (pass `level.spheres, level.edges, level.triangles,
        level.prepared_vertex_sphere` and the prepared vertices in the pose the level was fitted
        to). Returns (primitives (n, K) int32, weights (n, K) float64): per vertex its K strongest
        primitives, strongest first, weights >= 0 summing to 1; unused slots are (-1, 0).
        K = min(max_influences, #primitives); max_influences = 0 keeps all."""

def primitive_transforms(spheres: np.ndarray, edges: np.ndarray, triangles: np.ndarray,
                         translations: np.ndarray, rotations: np.ndarray,
                         scales: np.ndarray) -> np.ndarray:
    """Per sphere x' = q + t + s R (x - q) about its centre q: translations (k, 3), rotations
    (k, 4) quaternions (w, x, y, z), scales (k,) > 0. Returns (P, 3, 4) affine [A | b] per
    control primitive: spheres as given, wire edges as bones stretched between their spheres,
    triangles by the best similarity of their three centres."""

def blend_skin(rest_vertices: np.ndarray, primitives: np.ndarray, weights: np.ndarray,
               transforms: np.ndarray) -> np.ndarray:
    """Linear blend skinning: (n, 3) deformed vertices from rest (n, 3), the (n, K) output of
    SkinningSolver.weights and the (P, 3, 4) primitive transforms."""

# --- Geometry: boundary mesh and error measures (boundary_mesh.h, approximation_error.h) ---

def boundary_mesh(spheres: np.ndarray, edges: np.ndarray, triangles: np.ndarray,
                  resolution: int = 64) -> tuple[np.ndarray, np.ndarray]:
    """The closed surface of the union of spheres, round cones and slabs: (vertices (n, 3)
    float64, triangles (m, 3) int32), outward. `resolution`: grid cells along the longest side
    of the bounding box, in [2, 512]; ValueError outside or on a bad sphere-mesh."""

def approximation_error(input_vertices: np.ndarray, input_triangles: np.ndarray,
                        spheres: np.ndarray, edges: np.ndarray, triangles: np.ndarray,
                        samples: int = 200000, resolution: int = 128) -> dict[str, float]:
    """The paper's measures between an input mesh (vertices (n, 3), triangles (m, 3)) and a
    sphere-mesh, as `spheremesh evaluate --json`: {"hausdorff", "m12" (input -> sphere-mesh),
    "m21" (sphere-mesh -> input)}, in percent of the input's bounding-box diagonal. `samples`
    area samples per surface; the sphere-mesh is sampled through its boundary mesh at
    `resolution`, outer boundary only (enclosed voids, e.g. inside a hollow shell of slabs, are
    filled; see docs/measurement.md). The input is prepared first (welded, cleaned). ValueError on a wrong shape,
    an input without area, samples outside [1, 1e7] or a resolution outside [2, 512]."""
