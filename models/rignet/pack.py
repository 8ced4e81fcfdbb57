"""The training set as one compact file, to carry to a machine that has no copy of the data (a lent
GPU machine takes the working tree plus at most 64 MiB).

    python -m models.rignet.pack --out .carry/pack.npz [--train train.txt --val val.txt] [--jobs N]
    scripts/train-slice models/recipes/joint.py    # there: the cache from the pack, then a slice

It holds each character as `features.prepare` leaves it (repaired, normalised, simplified to the
vertex budget: the mesh the networks see, with its reference rig), not the derived features: those
are ten times larger and the geometry core recomputes them on every core in a minute or two. To fit:
positions quantised to 16 bits over each character's bounding box (a step of 1/65535 of its
extent, below the 1e-6-of-the-diagonal weld only on meshes smaller than that), faces as uint16
(the budget is 3,000 vertices), and each vertex's weights as its `top` largest, quantised to 1/65535
and renormalised. A character's features from the pack therefore differ from the GLB's by that
quantisation, which is far below what the networks resolve.

One .npz of flat arrays: ids, split (the list each id came from: train or val); nv, nf, nj (per character); lo, hi (#C x 3 bounding boxes); V (#V x 3
uint16), F (#F x 3 uint16), J (#J x 3 f32), parents (#J int16), W_idx (#V x top uint8 joint
indices), W (#V x top uint16 weights); transform (#C x 4), n_source_vertices (#C), simplified (#C).
"""
from __future__ import annotations

import argparse
import os
from pathlib import Path

import numpy as np

from .features import DATA, FeatureConfig, prepare

TOP = 4  # influences kept per vertex (the data set's characters have at most 8; 4 hold >99% of the weight)
Q = 65535


def _prepare_one(args):
    model_id, cfg = args
    try:
        return model_id, prepare(DATA / "glb" / f"{model_id}.glb", cfg)
    except Exception as e:  # noqa: BLE001  (the cache build refuses the same models)
        return model_id, f"{type(e).__name__}: {e}"


def encode(prepared: dict[str, dict], split: dict[str, str] | None = None, top: int = TOP) -> dict:
    """{id: features.prepare(...)}, {id: "train" | "val"} -> the flat arrays of the module doc."""
    ids = sorted(prepared)
    out = {k: [] for k in ("V", "F", "J", "parents", "W_idx", "W", "lo", "hi", "transform",
                           "n_source_vertices", "simplified", "nv", "nf", "nj")}
    for i in ids:
        p = prepared[i]
        V, W = p["V"].astype(np.float64), p["W"]
        if len(p["J"]) > 255 or len(V) > 65535:
            raise ValueError(f"pack: {i} has {len(p['J'])} joints and {len(V)} vertices (at most 255 and 65535)")
        lo, hi = V.min(0), V.max(0)
        out["V"].append(np.round((V - lo) / np.maximum(hi - lo, 1e-12) * Q).astype(np.uint16))
        k = min(top, W.shape[1])
        idx = np.argsort(-W, axis=1, kind="stable")[:, :k]
        w = np.take_along_axis(W, idx, axis=1)
        w = w / np.maximum(w.sum(1, keepdims=True), 1e-12)
        pad = top - k
        out["W_idx"].append(np.pad(idx, ((0, 0), (0, pad))).astype(np.uint8))
        out["W"].append(np.pad(np.round(w * Q), ((0, 0), (0, pad))).astype(np.uint16))
        out["F"].append(p["F"].astype(np.uint16))
        out["J"].append(p["J"].astype(np.float32))
        out["parents"].append(p["parents"].astype(np.int16))
        for key, val in (("lo", lo), ("hi", hi), ("transform", p["transform"]),
                         ("n_source_vertices", p["n_source_vertices"]), ("simplified", p["simplified"]),
                         ("nv", len(V)), ("nf", len(p["F"])), ("nj", len(p["J"]))):
            out[key].append(val)
    flat = {k: (np.concatenate(v) if k in ("V", "F", "J", "parents", "W_idx", "W") else np.asarray(v))
            for k, v in out.items()}
    flat["lo"], flat["hi"] = flat["lo"].astype(np.float32), flat["hi"].astype(np.float32)
    flat["ids"] = np.array(ids)
    flat["split"] = np.array([(split or {}).get(i, "train") for i in ids])
    return flat


def decode(pack) -> dict[str, dict]:
    """The arrays of encode (or an opened .npz) -> {id: a prepared character, as features.derive takes}."""
    nv, nf, nj = (np.asarray(pack[k]).astype(np.int64) for k in ("nv", "nf", "nj"))
    ov, of, oj = (np.concatenate([[0], np.cumsum(n)]) for n in (nv, nf, nj))
    V, F, J, P, WI, W = (np.asarray(pack[k]) for k in ("V", "F", "J", "parents", "W_idx", "W"))
    lo, hi = np.asarray(pack["lo"], np.float64), np.asarray(pack["hi"], np.float64)
    out = {}
    for c, model_id in enumerate(np.asarray(pack["ids"]).tolist()):
        v, f, j = slice(ov[c], ov[c + 1]), slice(of[c], of[c + 1]), slice(oj[c], oj[c + 1])
        Wd = np.zeros((nv[c], nj[c]), np.float32)
        np.add.at(Wd, (np.arange(nv[c])[:, None], WI[v].astype(np.int64)), W[v].astype(np.float32) / Q)
        Wd /= np.maximum(Wd.sum(1, keepdims=True), 1e-12)
        out[model_id] = dict(
            V=(lo[c] + V[v].astype(np.float64) / Q * (hi[c] - lo[c])).astype(np.float32),
            F=F[f].astype(np.int32), J=J[j], parents=P[j].astype(np.int32), W=Wd,
            transform=np.asarray(pack["transform"][c], np.float32),
            n_source_vertices=np.int32(pack["n_source_vertices"][c]),
            simplified=np.bool_(pack["simplified"][c]))
    return out


def build_pack(split: dict[str, str], out: Path, jobs: int = os.cpu_count() or 1,
               cfg: FeatureConfig = FeatureConfig()):
    """Prepare every id of {id: "train" | "val"} with `jobs` processes and write the pack;
    -> (#packed, refused ids)."""
    import multiprocessing as mp

    with mp.get_context("fork").Pool(jobs) as pool:
        results = pool.map(_prepare_one, [(i, cfg) for i in split], chunksize=8)
    prepared = {i: p for i, p in results if isinstance(p, dict)}
    refused = [f"{i}\t{p}" for i, p in results if not isinstance(p, dict)]
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(out.name + ".tmp.npz")
    np.savez_compressed(tmp, **encode(prepared, split))
    os.replace(tmp, out)
    return len(prepared), refused


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--train", default=str(DATA / "train.txt"), help="the training id list")
    ap.add_argument("--val", default=str(DATA / "val.txt"), help="the validation id list")
    ap.add_argument("--out", required=True)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    a = ap.parse_args(argv)
    split = {i: "val" for i in Path(a.val).read_text().split()}
    split.update({i: "train" for i in Path(a.train).read_text().split()})
    n, refused = build_pack(split, Path(a.out), a.jobs)
    size = Path(a.out).stat().st_size
    print(f"pack: {n} characters -> {a.out} ({size / 2**20:.1f} MiB); refused {len(refused)}")
    for line in refused:
        print(f"pack: refused {line}")


if __name__ == "__main__":
    main()
