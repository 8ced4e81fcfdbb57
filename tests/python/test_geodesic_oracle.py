"""rn_geodesic_distances (shortest paths along mesh edges) against an independent exact geodesic
(libigl's exact_geodesic, the MMP algorithm): on a sphere, and on a character of the RigNet data.

An edge path is a path on the surface, so it is never shorter than the exact geodesic; it is
longer by about 5 per cent on average (paths zig-zag along edges instead of crossing faces), and
by up to 30-45 per cent for short paths that run across elongated triangles (near a UV sphere's
poles). The tolerances below bound that excess with some margin over what was measured
(sphere: mean 0.059, p99 0.32; character 3697: mean 0.054, p99 0.24); the figures are printed
with pytest -s.
"""
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "wasm" / "python"))

igl = pytest.importorskip("igl")
rc = pytest.importorskip("rignet_core", reason="the native core is not built (scripts/build-native)")
DATA = ROOT.parent / "shared" / "data" / "rignet-v1"


def uv_sphere(rings: int, segments: int, r: float = 0.5):
    theta = np.pi * np.arange(1, rings) / rings
    phi = 2 * np.pi * np.arange(segments) / segments
    t, p = np.meshgrid(theta, phi, indexing="ij")
    ring = np.stack([np.sin(t) * np.cos(p), np.cos(t), np.sin(t) * np.sin(p)], -1).reshape(-1, 3)
    V = np.concatenate([[[0, 1, 0]], ring, [[0, -1, 0]]]) * r
    at = lambda i, j: 1 + (i - 1) * segments + (j % segments)  # noqa: E731
    F = [[0, at(1, j + 1), at(1, j)] for j in range(segments)]
    for i in range(1, rings - 1):
        for j in range(segments):
            F += [[at(i, j), at(i, j + 1), at(i + 1, j + 1)], [at(i, j), at(i + 1, j + 1), at(i + 1, j)]]
    bottom = len(V) - 1
    F += [[bottom, at(rings - 1, j), at(rings - 1, j + 1)] for j in range(segments)]
    return V.astype(np.float32), np.asarray(F, dtype=np.int32)


def compare(V, F, sources):
    """Relative excess of the edge path over the exact geodesic over reachable targets: mean,
    99th percentile, max; and the largest absolute excess over the bounding-box diagonal."""
    D = rc.geodesic_distances(V, F, np.asarray(sources, dtype=np.int32))
    excess, absolute = [], 0.0
    diagonal = float(np.linalg.norm(V.max(0) - V.min(0)))
    for row, s in zip(D, sources):
        exact = igl.exact_geodesic(V.astype(np.float64), F.astype(np.int64),
                                   np.array([s], dtype=np.int64), np.array([], dtype=np.int64),
                                   np.arange(len(V), dtype=np.int64), np.array([], dtype=np.int64))
        reach = (row < 8) & np.isfinite(exact) & (exact > 1e-3)
        # Never shorter than the exact geodesic (float rounding aside).
        assert np.all(row[reach] >= exact[reach] * (1 - 1e-4) - 1e-6)
        excess.append(row[reach] / exact[reach] - 1)
        absolute = max(absolute, float((row[reach] - exact[reach]).max()) / diagonal)
    excess = np.concatenate(excess)
    return float(excess.mean()), float(np.percentile(excess, 99)), float(excess.max()), absolute


def test_sphere_edge_paths_close_to_exact():
    V, F = uv_sphere(24, 48)
    mean, p99, worst, absolute = compare(V, F, [0, 100, 500, 777])
    print(f"\nsphere 1106 vertices: edge-path excess over exact geodesic: mean {mean:.4f}, "
          f"p99 {p99:.4f}, max {worst:.4f}; largest absolute excess {absolute:.4f} x diagonal")
    assert mean < 0.08
    assert p99 < 0.40


def test_unreachable_pairs_are_eight_plus_euclidean():
    V, F = uv_sphere(8, 16)
    V2 = np.concatenate([V, V + np.float32([3, 0, 0])])
    F2 = np.concatenate([F, F + len(V)]).astype(np.int32)
    D = rc.geodesic_distances(V2, F2, np.array([0], dtype=np.int32))[0]
    far = np.linalg.norm(V2[len(V):] - V2[0], axis=1)
    np.testing.assert_allclose(D[len(V):], 8 + far, rtol=1e-6)


def _character():
    if not DATA.exists():
        pytest.skip(f"{DATA} absent (a fresh clone has no ../shared)")
    trimesh = pytest.importorskip("trimesh")
    ids = (DATA / "val.txt").read_text().split()[:40]
    for i in ids:  # the first validation character of a moderate size
        mesh = trimesh.load(DATA / "glb" / f"{i}.glb", force="mesh", process=False)
        V = np.asarray(mesh.vertices, dtype=np.float32)
        F = np.asarray(mesh.faces, dtype=np.int32)
        if 800 <= len(V) <= 2500:
            V, F, _, _ = rc.repair_mesh(V, F, 1e-6)
            return i, V, F
    pytest.skip("no validation character of 800-2500 vertices among the first 40")


def _largest_piece(V, F):
    """The largest connected component as a mesh of its own: the exact geodesic stays on one
    piece, while the core links separate pieces as RigNet does, which may shortcut between them."""
    comp, _ = rc.connected_components(F, len(V))
    big = np.bincount(comp).argmax()
    keep = np.flatnonzero(comp == big)
    remap = np.full(len(V), -1, np.int64)
    remap[keep] = np.arange(len(keep))
    F2 = remap[F[np.all(comp[F] == big, axis=1)]]
    return V[keep], F2.astype(np.int32)


def test_character_edge_paths_close_to_exact():
    name, V, F = _character()
    V, F = _largest_piece(V, F)
    sources = [0, len(V) // 3, (2 * len(V)) // 3]
    mean, p99, worst, absolute = compare(V, F, sources)
    print(f"\ncharacter {name} ({len(V)} vertices): edge-path excess over exact geodesic: "
          f"mean {mean:.4f}, p99 {p99:.4f}, max {worst:.4f}; largest absolute excess "
          f"{absolute:.4f} x diagonal")
    assert mean < 0.08
    assert p99 < 0.35
