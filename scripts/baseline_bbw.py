#!/usr/bin/env python3
"""Bounded biharmonic weights (Jacobson et al. 2011) as a skinning baseline, the BBW row of
`rignet eval` (RigNet's Table 2 compares against BBW too).

Input: the meshes `rignet eval --dump DIR` wrote (<id>.mesh.json, <id>.vertices.f32,
<id>.faces.i32: the very vertices and reference skeleton `rignet eval` scores, in its metric
frame). Output, beside them or in --out: <id>.bbw.f32 (#V x #J float32 weights, rows summing to 1)
and <id>.bbw.json ({"status": "ok" | "error" | "skipped", "reason", "seconds", ...}).
`rignet eval --bbw DIR` then scores the weights with the same TypeScript metric code as every
other method.

What it computes, exactly:
- Domain: the surface triangle mesh itself (no tetrahedralisation is available here: the PyPI
  libigl has no TetGen), i.e. igl.bbw on (V, F) with F triangles, the "surface-only" variant.
  Faces with a repeated vertex or an area below 1e-14 are dropped first (their cotangent weights
  are infinite); vertices then used by no face are solved as below.
- Weights: one per joint, for its bone as RigNet defines bones (rn_volumetric_geodesic too): the
  segments from the joint to its children, or for a leaf a zero-length bone at the joint (the data
  weight some leaves, e.g. heads).
- Handles (the boundary conditions): the bones lie inside the surface, so igl.boundary_conditions
  (which wants mesh vertices on the bones) finds nothing. Instead, each bone segment is sampled
  every 0.01 over t in [0.1, 0.9] (at least 3 samples; a leaf's one point) and each sample's nearest surface vertex
  becomes a handle of that bone if that bone is also the vertex's nearest bone (point-to-segment
  distance; this keeps a knee sample from pinning a thigh vertex to the shin). A bone left without a
  handle takes its nearest vertex. Every connected component without a handle gets one: its vertex
  nearest to any bone, for that bone (else its biharmonic system would be singular). A handle is 1
  for its bone and 0 for every other.
- Solve: igl.bbw (active-set QP, bounds 0 <= w <= 1, partition_unity off, libigl's defaults), then
  rows normalised to sum 1 (libigl's normalize_row_sums convention). A vertex left out of the solve
  (no face, or a row summing to 0) takes weight 1 on its nearest bone.

Slow on big meshes (measured: about 10 s at 3.5K vertices and 131 s at 14K with 30 bones), so
models above --max-vertices are written as "skipped" and the report counts them as invalid.

Usage: baseline_bbw.py --meshes DIR [--out DIR] [--limit N] [--max-vertices N] [--force]
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
import scipy.sparse
import scipy.sparse.csgraph
from scipy.spatial import cKDTree

SAMPLE_SPACING = 0.01
SAMPLE_RANGE = (0.1, 0.9)
MIN_SAMPLES = 3
MIN_FACE_AREA = 1e-14


def segment_distances(points: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """#P distances from points (#P x 3) to the segment a-b."""
    e = b - a
    length2 = float(e @ e)
    t = np.zeros(len(points)) if length2 == 0 else np.clip((points - a) @ e / length2, 0.0, 1.0)
    return np.linalg.norm(points - (a + t[:, None] * e), axis=1)


def bone_segments(parents: list[int]) -> list[list[tuple[int, int]]]:
    """Per joint, its bone as segments: (joint, child) for each child, or (joint, joint) for a leaf
    (RigNet's zero-length leaf bone: the data do weight some leaves, e.g. heads)."""
    children: dict[int, list[int]] = {}
    for j, p in enumerate(parents):
        if p >= 0:
            children.setdefault(p, []).append(j)
    return [[(j, c) for c in children[j]] if j in children else [(j, j)] for j in range(len(parents))]


def nearest_bone(points: np.ndarray, joints: np.ndarray, segments: list[list[tuple[int, int]]]) -> tuple[np.ndarray, np.ndarray]:
    """Per point: index of the nearest bone group and the distance to it."""
    d = np.full((len(points), len(segments)), np.inf)
    for g, segs in enumerate(segments):
        for a, b in segs:
            d[:, g] = np.minimum(d[:, g], segment_distances(points, joints[a], joints[b]))
    return d.argmin(axis=1), d.min(axis=1)


def handles(V: np.ndarray, F: np.ndarray, joints: np.ndarray, segments: list[list[tuple[int, int]]]) -> np.ndarray:
    """#V handle group per vertex, -1 for a free vertex (see the module doc)."""
    owner, distance = nearest_bone(V, joints, segments)
    tree = cKDTree(V)
    handle = np.full(len(V), -1, dtype=np.int64)
    for g, segs in enumerate(segments):
        for a, b in segs:
            length = float(np.linalg.norm(joints[b] - joints[a]))
            n = max(MIN_SAMPLES, int(np.ceil(length * (SAMPLE_RANGE[1] - SAMPLE_RANGE[0]) / SAMPLE_SPACING)))
            t = np.linspace(*SAMPLE_RANGE, n)
            samples = joints[a] + t[:, None] * (joints[b] - joints[a])
            _, nearest = tree.query(samples)
            for v in np.unique(nearest):
                if owner[v] == g:
                    handle[v] = g
        if not np.any(handle == g):
            d = np.min([segment_distances(V, joints[a], joints[b]) for a, b in segs], axis=0)
            d[handle >= 0] = np.inf
            handle[int(np.argmin(d))] = g
    # A component without any handle would leave its biharmonic system singular.
    adjacency = scipy.sparse.coo_matrix((np.ones(3 * len(F)), (F.ravel(), np.roll(F, 1, axis=1).ravel())), shape=(len(V), len(V)))
    count, component = scipy.sparse.csgraph.connected_components(adjacency, directed=False)
    for c in range(count):
        members = np.flatnonzero(component == c)
        if not np.any(handle[members] >= 0):
            v = members[int(np.argmin(distance[members]))]
            handle[v] = owner[v]
    return handle


def bbw_weights(V: np.ndarray, F: np.ndarray, joints: np.ndarray, parents: list[int]) -> tuple[np.ndarray, dict]:
    import igl  # imported here so --help works without libigl

    nV, nJ = len(V), len(parents)
    segments = bone_segments(parents)
    groups = list(range(nJ))
    # Clean faces: no repeated index, no zero area.
    F = F[(F[:, 0] != F[:, 1]) & (F[:, 1] != F[:, 2]) & (F[:, 0] != F[:, 2])]
    area = 0.5 * np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1)
    F = F[area > MIN_FACE_AREA]
    used = np.unique(F.ravel())
    local = np.full(nV, -1, dtype=np.int64)
    local[used] = np.arange(len(used))
    Vs, Fs = V[used], local[F]

    W = np.zeros((nV, nJ))
    info = {"groups": len(groups), "solved_vertices": int(len(used))}
    if len(groups) == 1 or len(used) == 0:
        W[:, groups[0]] = 1.0
        info["handles"] = 0
        return W, info
    handle = handles(Vs, Fs, joints, segments)
    b = np.flatnonzero(handle >= 0).astype(np.int64)
    bc = np.zeros((len(b), len(groups)))
    bc[np.arange(len(b)), handle[b]] = 1.0
    info["handles"] = int(len(b))
    Ws = igl.bbw(Vs, Fs, b, bc, partition_unity=False)
    Ws = np.clip(np.nan_to_num(Ws, nan=0.0), 0.0, None)
    for g, j in enumerate(groups):
        W[used, j] = Ws[:, g]
    # Vertices outside the solve, and rows that came out empty: their nearest bone.
    sums = W.sum(axis=1)
    empty = np.flatnonzero(sums <= 1e-12)
    if len(empty):
        owner, _ = nearest_bone(V[empty], joints, segments)
        W[empty] = 0.0
        W[empty, np.asarray(groups)[owner]] = 1.0
        sums = W.sum(axis=1)
    info["nearest_bone_vertices"] = int(len(empty))
    return W / sums[:, None], info


def run_one(meshes: Path, out: Path, name: str, max_vertices: int) -> dict:
    header = json.loads((meshes / f"{name}.mesh.json").read_text())
    nV, nF, nJ = header["vertices"], header["faces"], header["joints"]
    if nV > max_vertices:
        return {"status": "skipped", "reason": f"{nV} vertices > --max-vertices {max_vertices}", "vertices": nV}
    V = np.fromfile(meshes / f"{name}.vertices.f32", dtype="<f4").reshape(nV, 3).astype(np.float64)
    F = np.fromfile(meshes / f"{name}.faces.i32", dtype="<i4").reshape(nF, 3).astype(np.int64)
    joints = np.asarray(header["jointPositions"], dtype=np.float64).reshape(nJ, 3)
    t0 = time.perf_counter()
    W, info = bbw_weights(V, F, joints, header["parents"])
    seconds = time.perf_counter() - t0
    if not np.all(np.isfinite(W)):
        return {"status": "error", "reason": "non-finite weights", "seconds": seconds}
    W.astype("<f4").tofile(out / f"{name}.bbw.f32")
    return {"status": "ok", "seconds": seconds, "vertices": nV, "joints": nJ, **info}


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--meshes", required=True, type=Path, help="the folder `rignet eval --dump` wrote")
    ap.add_argument("--out", type=Path, help="where to write the weights (default: --meshes)")
    ap.add_argument("--limit", type=int, help="only the first N models (sorted by name)")
    ap.add_argument("--max-vertices", type=int, default=10000, help="skip larger meshes (default 10000)")
    ap.add_argument("--force", action="store_true", help="recompute models that already have weights")
    a = ap.parse_args(argv)
    out = a.out or a.meshes
    out.mkdir(parents=True, exist_ok=True)
    names = sorted(p.name[: -len(".mesh.json")] for p in a.meshes.glob("*.mesh.json"))
    if a.limit is not None:
        names = names[: a.limit]
    if not names:
        print(f"baseline_bbw: no *.mesh.json in {a.meshes} (run rignet eval --dump {a.meshes} first)", file=sys.stderr)
        return 2
    for i, name in enumerate(names):
        meta = out / f"{name}.bbw.json"
        if meta.exists() and not a.force:
            continue
        try:
            result = run_one(a.meshes, out, name, a.max_vertices)
        except Exception as e:  # one bad model never stops the run
            result = {"status": "error", "reason": f"{type(e).__name__}: {e}"}
        meta.write_text(json.dumps(result) + "\n")
        print(f"[{i + 1}/{len(names)}] {name}: {result['status']} {result.get('seconds', 0):.2f} s {result.get('reason', '')}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
