"""From the implicit body to a clean triangle mesh.

Stages: sample f on a grid whose plane x = 0 is the symmetry plane -> marching cubes (Lewiner et al. 2003, via
scikit-image: topologically consistent, so a closed 2-manifold when the surface stays inside the
grid) -> tangential relaxation with projection back onto f = 0, which evens out marching cubes'
slivers without shrinking the body the way plain Laplacian smoothing would.
The vertex count is set by the grid spacing (Character.cell), so no decimation is needed.
"""
import numpy as np
import scipy.sparse as sp
from skimage.measure import marching_cubes

from . import implicit
from .character import Character


def grid_axes(ch: Character) -> list[np.ndarray]:
    """Sample coordinates per axis for the right half (x >= 0); x = h * (0..n) puts a grid plane on
    x = 0 exactly, so no marching-cubes cell straddles the symmetry plane."""
    h = ch.cell
    lo, hi = implicit.bounds(ch, pad=3.0 * h)
    axes = [h * np.arange(int(np.ceil(max(-lo[0], hi[0]) / h)) + 1, dtype=np.float64)]
    for a in (1, 2):
        n = int(np.ceil((hi[a] - lo[a]) / h))
        axes.append(lo[a] + h * np.arange(n + 1, dtype=np.float64))
    return axes


def surface_from_grid(ch: Character) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Marching cubes of f = 0, made exactly symmetric about x = 0.

    Returns (#V x 3 vertices, #F x 3 faces counter-clockwise seen from outside, #V twin indices:
    twin[i] is the vertex at V[i] mirrored). Cube triangulation tables are not mirror-symmetric
    (a mirrored quad is split along the other diagonal), so meshing the whole grid gives a skewed
    mesh; instead the right half is meshed, its open edge lies on the plane x = 0 (vertices there
    have x == 0 exactly), and the left half is its mirror image, welded along that edge.
    """
    ax, ay, az = grid_axes(ch)
    X, Y, Z = np.meshgrid(ax, ay, az, indexing="ij")
    values = implicit.field(np.stack([X.ravel(), Y.ravel(), Z.ravel()], axis=1), ch)
    volume = values.reshape(X.shape)
    # The box must be outside the body on every face but x = 0, else the surface would be cut open.
    assert volume[-1].min() > 0
    for a in (1, 2):
        assert volume.take(0, axis=a).min() > 0 and volume.take(-1, axis=a).min() > 0
    V, F, _, _ = marching_cubes(volume, level=0.0, spacing=(ch.cell,) * 3, method="lewiner")
    V = V.astype(np.float64) + np.array([0.0, ay[0], az[0]])
    F = F.astype(np.int64)

    seam = V[:, 0] == 0.0
    n = len(V)
    mirror_of = np.arange(n)                      # index of each right vertex's mirror image
    mirror_of[~seam] = n + np.arange((~seam).sum())
    V = np.concatenate([V, V[~seam] * np.array([-1.0, 1.0, 1.0])])
    F = np.concatenate([F, mirror_of[F][:, ::-1]])  # mirroring flips orientation: reverse the winding
    twin = np.concatenate([mirror_of, np.flatnonzero(~seam)])
    if signed_volume(V, F) < 0:
        F = F[:, ::-1].copy()
    return V, F, twin


def signed_volume(V: np.ndarray, F: np.ndarray) -> float:
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


def umbrella(F: np.ndarray, n: int) -> sp.csr_matrix:
    """#V x #V row-normalised vertex adjacency (uniform one-ring average)."""
    i = np.concatenate([F[:, 0], F[:, 1], F[:, 2], F[:, 1], F[:, 2], F[:, 0]])
    j = np.concatenate([F[:, 1], F[:, 2], F[:, 0], F[:, 0], F[:, 1], F[:, 2]])
    A = sp.csr_matrix((np.ones(len(i)), (i, j)), shape=(n, n))
    A.data[:] = 1.0  # each undirected edge appears twice (once per adjacent face); count it once
    return sp.diags(1.0 / np.asarray(A.sum(axis=1)).ravel()) @ A


def project(V: np.ndarray, ch: Character, steps: int = 3) -> np.ndarray:
    """Newton steps p <- p - f(p) grad f / |grad f|^2 onto the surface f = 0."""
    for _ in range(steps):
        G = implicit.gradient(V, ch)
        V = V - (implicit.field(V, ch) / np.maximum((G * G).sum(axis=1), 1e-12))[:, None] * G
    return V


def relax(V: np.ndarray, F: np.ndarray, ch: Character, iterations: int = 6, step: float = 0.5) -> np.ndarray:
    """Moves each vertex toward its one-ring centroid within the tangent plane, then back onto f = 0."""
    L = umbrella(F, len(V))
    for _ in range(iterations):
        N = implicit.gradient(V, ch)
        N /= np.linalg.norm(N, axis=1, keepdims=True)
        delta = L @ V - V
        delta -= np.einsum("ij,ij->i", delta, N)[:, None] * N
        V = project(V + step * delta, ch, steps=2)
    return V


def vertex_normals(V: np.ndarray, ch: Character) -> np.ndarray:
    """#V x 3 unit outward normals from the implicit gradient (smoother than face averages)."""
    N = implicit.gradient(V, ch)
    return N / np.linalg.norm(N, axis=1, keepdims=True)


def symmetrise(X: np.ndarray, twin: np.ndarray) -> np.ndarray:
    """Averages each vertex's vector with its twin's mirror image, removing the last-bit asymmetry
    that floating-point summation order leaves after relaxation (seam vertices land on x = 0)."""
    return 0.5 * (X + X[twin] * np.array([-1.0, 1.0, 1.0]))


def mesh_character(ch: Character) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(#V x 3 vertices, #F x 3 faces, #V x 3 normals) of the character's body, symmetric about x = 0."""
    V, F, twin = surface_from_grid(ch)
    V = symmetrise(relax(V, F, ch), twin)
    N = symmetrise(vertex_normals(V, ch), twin)
    return V, F, N / np.linalg.norm(N, axis=1, keepdims=True)
