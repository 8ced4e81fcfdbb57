"""Every input feature and training target of the four networks, computed once per character by the
geometry core (wasm/, through its ctypes binding): the browser calls the same C++ code as WebAssembly,
so a network sees the same features in training and in the app.

    python -m models.rignet.features [--ids train.txt val.txt] [--jobs N] [--out DIR] [--pack FILE]

(scripts/build-cache wraps this) writes DIR/<id>.npz, one compressed file per character, outside the
repository (${RIGNET_CACHE:-/work/cache/rignet-v1}). It is resumable: a finished file is skipped, a
file is written under a temporary name and renamed, and a model the core refuses is listed in
DIR/failed.tsv and retried on the next run. DIR/timings.tsv has the seconds each model took.

Contents of one <id>.npz (normalised space; #V after repair and, above the budget, simplification):
    V #V x 3 f32, F #F x 3 i32             the mesh the networks see
    one_ring #V x ring_k i32, geo #V x geo_k i32   neighbour lists, padded with the vertex itself
    J #J x 3 f32, parents #J i32           the reference skeleton (-1 at the root)
    attn_mask #V u8                        JointNet attention target (rays perpendicular to bones)
    skin_bones #V x k i32, skin_x #V x (3 + 8k) f32, skin_w #V x k f32   SkinNet input and target
    outside #J x #J f32                    fraction of the straight segment i-j outside the mesh
    transform 4 f32                        (s, cx, ymin, cz) of rn_normalization
    n_source_vertices, simplified          the file's vertex count; whether it was simplified
    config                                 FeatureConfig as JSON
"""
from __future__ import annotations

import argparse
import json
import os
import sys
import time
import traceback
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
from .glb import read_rig

# RIGNET_DATA: the data root (rignet-v1/, quaternius-cc0/, bvh/), as for every test and script.
DATA = Path(os.environ.get("RIGNET_DATA", ROOT.parent / "shared" / "data")) / "rignet-v1"
CACHE = Path(os.environ.get("RIGNET_CACHE", "/work/cache/rignet-v1"))


def load_core():
    """The ctypes binding of the geometry core (imported on first use: export needs no core)."""
    sys.path.insert(0, str(ROOT / "wasm" / "python"))
    import rignet_core

    return rignet_core


@dataclass
class FeatureConfig:
    weld: float = 1e-6            # x bounding-box diagonal
    vertex_budget: int = 3000     # meshes above it are simplified (the app does the same)
    ring_k: int = 10
    geo_radius: float = 0.06
    geo_k: int = 11               # self + 10, as the paper
    seed: int = 0
    attn_rays: int = 14
    attn_radius: float = 0.02
    skin_k: int = 5
    outside_samples: int = 10
    surface_max_thickness: float = 1.0  # JointNet "surface" input: thickness cap (longest side 1)
    # SkinNet: a leaf bone reaches this share of the way to the surface along its parent's
    # direction, at most leaf_tail_length x its parent bone (rn_leaf_tails); 0: leaves are points.
    # The app computes them when the skin network's feature_config has them.
    leaf_tail_surface: float = 0.8
    leaf_tail_length: float = 1.0


def carry_weights(W, vertex_map, n_out):
    """Weights of the input vertices -> weights of the repaired ones (welded ones averaged)."""
    keep = vertex_map >= 0
    out = np.zeros((n_out, W.shape[1]), np.float64)
    np.add.at(out, vertex_map[keep], W[keep])
    s = out.sum(1, keepdims=True)
    return np.where(s > 0, out / np.maximum(s, 1e-12), 0.0).astype(np.float32)


def _padded(W, bones):
    """W with zero columns for the virtual tail joints skin_inputs may add."""
    extra = int(bones.max(initial=-1)) + 1 - W.shape[1]
    return np.pad(W, ((0, 0), (0, extra))) if extra > 0 else W


def skin_target(W, bones):
    """Reference weights gathered on each vertex's k nearest bones, renormalised: #V x k.
    A bone repeated in a row (fewer than k joints) counts once. A vertex whose k bones carry none of
    its weight gets all on the nearest."""
    w = np.take_along_axis(W, bones, axis=1).astype(np.float64)
    for a in range(1, bones.shape[1]):
        dup = (bones[:, a:a + 1] == bones[:, :a]).any(1)
        w[dup, a] = 0.0
    s = w.sum(1, keepdims=True)
    w = np.where(s > 1e-8, w / np.maximum(s, 1e-12), 0.0)
    w[s[:, 0] <= 1e-8, 0] = 1.0
    return w.astype(np.float32)


# Distance given to the tails' own columns so they are never among a vertex's k nearest bones (a
# skeleton of fewer than k bones aside): a tail only lengthens its leaf's bone.
FAR = 1e6


def skin_inputs(V, F, J, parents, k: int, cfg: FeatureConfig = FeatureConfig()):
    """SkinNet's input on a skeleton: (bones #V x k, features #V x (3 + 8k)). With leaf tails
    (cfg.leaf_tail_length > 0) each inside leaf gets a virtual child at its tail, so its bone is
    the segment to it; bone indices >= #J are those virtual joints (weight 0 in the targets)."""
    core = load_core()
    nJ = len(J)
    if cfg.leaf_tail_length > 0:
        tails = core.leaf_tails(V, F, J, parents, cfg.leaf_tail_surface, cfg.leaf_tail_length)
        tailed = np.flatnonzero((tails != J).any(1))
        J = np.concatenate([J, tails[tailed]]).astype(np.float32)
        parents = np.concatenate([parents, tailed]).astype(np.int32)
    D = core.volumetric_geodesic(V, F, J, parents)
    D[:, nJ:] = FAR
    bones, x = core.skin_features(V, J, parents, D, k)
    # A tailed leaf is still a leaf: its flag stays, only its bone's end moved.
    x[:, 3 + 7::8][np.isin(bones, parents[nJ:])] = 1
    return bones, x


def surface(V, F, cfg: FeatureConfig = FeatureConfig()) -> np.ndarray:
    """JointNet's "surface" input: #V x 4, the outward normal and the inward thickness of each
    vertex (rn_vertex_thickness). Not cached: it takes milliseconds, and training computes it from
    the cached mesh as the app does from the user's."""
    normals, thickness = load_core().vertex_thickness(V, F, cfg.surface_max_thickness)
    return np.concatenate([normals, thickness[:, None]], axis=1)


def prepare(path, cfg: FeatureConfig = FeatureConfig()) -> dict:
    """One rigged GLB -> the mesh the networks see and its reference rig: repaired, normalised and,
    above the vertex budget, simplified with the weights carried along. V #V x 3, F #F x 3, J #J x 3,
    parents #J, W #V x #J (rows sum to 1), transform, n_source_vertices, simplified."""
    core = load_core()
    rig = read_rig(path)
    V, F, vmap, _ = core.repair_mesh(rig.V, rig.F, cfg.weld)
    W = carry_weights(rig.W, vmap, len(V))
    transform = core.normalization(V)
    V = core.apply_normalization(V, transform)
    J = core.apply_normalization(rig.J, transform)
    simplified = len(V) > cfg.vertex_budget
    if simplified:
        Vs, Fs = core.simplify(V, F, cfg.vertex_budget)
        face, bary, _ = core.closest_points(V, F, Vs)
        W = carry_weights(core.interpolate_attributes(F, W, face, bary), np.arange(len(Vs)), len(Vs))
        V, F = Vs, Fs
    return dict(V=V, F=F, J=J, parents=rig.parents, W=W, transform=transform,
                n_source_vertices=np.int32(len(rig.V)), simplified=np.bool_(simplified))


def derive(prep: dict, cfg: FeatureConfig = FeatureConfig()) -> dict:
    """A prepared character (prepare, or one read back from a pack) -> the arrays of the module doc."""
    core = load_core()
    V, F, J, parents = prep["V"], prep["F"], prep["J"], prep["parents"]
    nV, nJ = len(V), len(J)
    one_ring = core.one_ring(F, nV, cfg.ring_k)
    geo = core.geodesic_neighbors(V, F, cfg.geo_radius, cfg.geo_k, cfg.seed)
    mask = core.attention_mask(V, F, J, parents, cfg.attn_rays, cfg.attn_radius)
    bones, skin_x = skin_inputs(V, F, J, parents, cfg.skin_k, cfg)
    ii, jj = np.triu_indices(nJ, 1)
    frac = core.segment_outside_fraction(V, F, J[ii], J[jj], cfg.outside_samples)
    outside = np.zeros((nJ, nJ), np.float32)
    outside[ii, jj] = outside[jj, ii] = frac
    return dict(V=V, F=F, one_ring=one_ring, geo=geo, J=J, parents=parents,
                attn_mask=mask.astype(np.uint8), skin_bones=bones, skin_x=skin_x,
                skin_w=skin_target(_padded(prep["W"], bones), bones), outside=outside, transform=prep["transform"],
                n_source_vertices=prep["n_source_vertices"], simplified=prep["simplified"],
                config=np.array(json.dumps(asdict(cfg))))


def compute(path, cfg: FeatureConfig = FeatureConfig()) -> dict:
    """One rigged GLB -> the arrays listed in the module doc."""
    return derive(prepare(path, cfg), cfg)


def _build_one(args):
    model_id, out_dir, cfg, prep = args
    target = out_dir / f"{model_id}.npz"
    t0 = time.perf_counter()
    try:
        arrays = derive(prep, cfg) if prep is not None else compute(DATA / "glb" / f"{model_id}.glb", cfg)
        tmp = out_dir / f".{model_id}.{os.getpid()}.tmp.npz"
        np.savez_compressed(tmp, **arrays)
        os.replace(tmp, target)
        return model_id, time.perf_counter() - t0, int(arrays["n_source_vertices"]), len(arrays["V"]), None
    except Exception as e:  # noqa: BLE001  (a refused model is listed, the build goes on)
        detail = f"{type(e).__name__}: {e}"
        if not isinstance(e, load_core().RignetCoreError):
            detail += " | " + traceback.format_exc().replace("\n", " ")[-400:]
        return model_id, time.perf_counter() - t0, 0, 0, detail


def build_cache(ids, out_dir: Path, jobs: int = os.cpu_count() or 1, cfg: FeatureConfig = FeatureConfig(),
                prepared: dict | None = None):
    """Compute the missing <id>.npz files with `jobs` processes, from the GLBs or from prepared
    characters ({id: prepare(...)}, e.g. read from a pack); returns (built, failed) counts."""
    import multiprocessing as mp

    out_dir.mkdir(parents=True, exist_ok=True)
    todo = [i for i in ids if not (out_dir / f"{i}.npz").exists()]
    print(f"build-cache: {len(ids) - len(todo)} done, {len(todo)} to build -> {out_dir}", flush=True)
    built = failed = 0
    t_start = time.perf_counter()
    with open(out_dir / "timings.tsv", "a") as tlog, open(out_dir / "failed.tsv", "a") as flog, \
            mp.get_context("fork").Pool(jobs, maxtasksperchild=50) as pool:
        for n, (mid, dt, nsrc, nv, err) in enumerate(
                pool.imap_unordered(_build_one, [(i, out_dir, cfg, prepared and prepared[i]) for i in todo]), 1):
            if err:
                failed += 1
                flog.write(f"{mid}\t{err}\n")
                flog.flush()
            else:
                built += 1
                tlog.write(f"{mid}\t{dt:.3f}\t{nsrc}\t{nv}\n")
                tlog.flush()
            if n % 25 == 0 or n == len(todo):
                el = time.perf_counter() - t_start
                print(f"build-cache: {n}/{len(todo)} ({failed} failed) {el / 60:.1f} min, "
                      f"eta {el / n * (len(todo) - n) / 60:.0f} min", flush=True)
    return built, failed


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--ids", nargs="*", default=[str(DATA / "train.txt"), str(DATA / "val.txt")],
                    help="id lists (files) or ids")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="processes (default: one per core)")
    ap.add_argument("--out", default=str(CACHE))
    ap.add_argument("--limit", type=int, default=0, help="build at most this many (0: all)")
    ap.add_argument("--pack", help="build from this pack (models/rignet/pack.py) instead of the GLBs")
    a = ap.parse_args(argv)
    prepared = None
    if a.pack:
        from .pack import decode
        prepared = decode(np.load(a.pack))
        a.ids = a.ids if a.ids != ap.get_default("ids") else sorted(prepared)
    ids = []
    for item in a.ids:
        ids += Path(item).read_text().split() if Path(item).is_file() else [item]
    # A fixed shuffle so a partial cache is a fair sample of train and val (training can start early).
    ids = list(np.random.default_rng(0).permutation(ids))
    if a.limit:
        ids = ids[: a.limit]
    built, failed = build_cache(ids, Path(a.out), a.jobs, prepared=prepared)
    print(f"build-cache: built {built}, failed {failed}", flush=True)


if __name__ == "__main__":
    main()
