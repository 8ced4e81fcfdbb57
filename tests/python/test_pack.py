"""The compact training pack: what it holds comes back within its quantisation, the features built
from it match those built from the GLBs, and a cache builds from it."""
from __future__ import annotations

import os
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
SAMPLES = ROOT / "web" / "public" / "samples"
CORE = Path(os.environ.get("RIGNET_CORE_LIB", ROOT / "wasm/build/native/librignet_core.so"))

from models.rignet import features, pack  # noqa: E402

pytestmark = pytest.mark.skipif(not CORE.exists(), reason=f"geometry core not built ({CORE})")


@pytest.fixture(scope="module")
def prepared():
    names = ("humanoid", "quadruped")
    if not all((SAMPLES / f"{n}.glb").exists() for n in names):
        pytest.skip(f"sample characters absent from {SAMPLES}")
    return {n: features.prepare(SAMPLES / f"{n}.glb") for n in names}


def test_a_pack_round_trips_within_its_quantisation(prepared, tmp_path):
    np.savez_compressed(tmp_path / "p.npz", **pack.encode(prepared))
    back = pack.decode(np.load(tmp_path / "p.npz"))
    assert sorted(back) == sorted(prepared)
    for name, p in prepared.items():
        b = back[name]
        extent = p["V"].max(0) - p["V"].min(0)
        assert np.all(np.abs(b["V"] - p["V"]) <= extent / pack.Q + 1e-6)
        assert np.array_equal(b["F"], p["F"]) and np.array_equal(b["J"], p["J"])
        assert np.array_equal(b["parents"], p["parents"])
        assert np.allclose(b["W"].sum(1), 1, atol=1e-5)
        # The weights beyond the TOP largest are dropped: the rest keep their share.
        kept = np.sort(p["W"], axis=1)[:, ::-1][:, :pack.TOP].sum(1)
        assert np.abs(b["W"] - p["W"]).sum(1).max() <= 2 * (1 - kept.min()) + 1e-3


def test_features_from_a_pack_match_those_from_the_glb(prepared):
    back = pack.decode(pack.encode(prepared))
    for name, p in prepared.items():
        a, b = features.derive(p), features.derive(back[name])
        assert np.array_equal(a["one_ring"], b["one_ring"])
        # The geodesic ball's members, in any order (near-ties may swap places or one member).
        same = np.mean([len(set(r) & set(q)) / len(set(r)) for r, q in zip(a["geo"], b["geo"])])
        assert same > 0.99, same
        assert (a["skin_bones"] == b["skin_bones"]).mean() > 0.99
        assert np.abs(a["skin_w"] - b["skin_w"]).mean() < 1e-3
        assert (a["attn_mask"] == b["attn_mask"]).mean() > 0.99
        assert np.abs(a["outside"] - b["outside"]).max() < 0.11  # one of its 10 samples at most


def test_a_cache_builds_from_a_pack(prepared, tmp_path):
    built, failed = features.build_cache(sorted(prepared), tmp_path / "cache", jobs=2,
                                         prepared=pack.decode(pack.encode(prepared)))
    assert (built, failed) == (2, 0)
    z = np.load(tmp_path / "cache" / "quadruped.npz")
    assert z["skin_x"].shape == (len(z["V"]), 43)


def test_a_recipe_trains_in_slices_from_a_pack(prepared, tmp_path):
    # scripts/train-slice as on a lent machine: cache from the pack, then slices until finished.
    import subprocess
    carry = tmp_path / "carry"
    carry.mkdir()
    np.savez_compressed(carry / "pack.npz", **pack.encode(prepared, {"humanoid": "train", "quadruped": "val"}))
    recipe = tmp_path / "tiny_root.py"
    recipe.write_text('net = "root"\nstages = [dict(max_steps=2, batch=1, warmup_steps=1, conv=(8, 16, 16),'
                      ' code=8, pair=(8, 16), head=(16, 8), log_every=1000)]\n')
    env = dict(os.environ, RIGNET_CARRY=str(carry), RIGNET_CORE_LIB=str(CORE), PYTHON=sys.executable)
    statuses = []
    for _ in range(5):
        r = subprocess.run(["bash", str(ROOT / "scripts/train-slice"), str(recipe), "1e-6"], cwd=ROOT, env=env,
                           capture_output=True, text=True)
        statuses.append(r.returncode)
        if r.returncode != 3:
            break
    assert statuses == [3, 0], (statuses, r.stdout[-800:], r.stderr[-800:])
    assert (carry / "cache" / "humanoid.npz").exists() and (carry / "cache" / "val.txt").read_text() == "quadruped\n"
    import torch
    assert torch.load(carry / "checkpoints" / "root" / "latest.pt", weights_only=False)["step"] == 2
