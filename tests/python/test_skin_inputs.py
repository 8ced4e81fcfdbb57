"""SkinNet's input with leaf tails (features.skin_inputs, the core's rn_leaf_tails) on the bundled
humanoid: leaves become segments, the virtual tail joints are never candidates ahead of real bones
and get no target weight; without the setting the input is the plain one."""
from __future__ import annotations

import os
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
SAMPLE = ROOT / "web" / "public" / "samples" / "humanoid.glb"
CORE = Path(os.environ.get("RIGNET_CORE_LIB", ROOT / "wasm/build/native/librignet_core.so"))

from models.rignet import features  # noqa: E402

pytestmark = pytest.mark.skipif(not CORE.exists(), reason=f"geometry core not built ({CORE})")
TAILS = features.FeatureConfig(leaf_tail_surface=0.8, leaf_tail_length=1.0)


@pytest.fixture(scope="module")
def prep():
    if not SAMPLE.exists():
        pytest.skip(f"sample character absent: {SAMPLE}")
    return features.prepare(SAMPLE)


def test_leaves_get_tails_that_are_never_candidates(prep):
    V, F, J, parents = prep["V"], prep["F"], prep["J"], prep["parents"]
    nJ, k = len(J), TAILS.skin_k
    leaves = np.setdiff1d(np.arange(nJ), parents)
    bones, x = features.skin_inputs(V, F, J, parents, k, TAILS)
    assert bones.max() < nJ  # FAR keeps every virtual joint out of a 24-joint rig's 5 nearest
    # Rows that name a leaf: its end is no longer its own point, and it is still marked a leaf.
    row = x[:, 3:].reshape(len(V), k, 8)
    at_leaf = np.isin(bones, leaves)
    assert at_leaf.any()
    moved = np.linalg.norm(row[..., 3:6] - row[..., 0:3], axis=-1)[at_leaf]
    assert (moved > 0).mean() > 0.5 and np.all(row[..., 7][at_leaf] == 1)
    assert np.all(row[..., 7][~at_leaf] == 0)
    plain_bones, plain_x = features.skin_inputs(V, F, J, parents, k, features.FeatureConfig())
    plain_row = plain_x[:, 3:].reshape(len(V), k, 8)
    assert np.all(plain_row[..., 7][np.isin(plain_bones, leaves)] == 1)


def test_targets_stay_on_the_real_bones(prep):
    cfg = features.FeatureConfig(leaf_tail_surface=0.8, leaf_tail_length=1.0, skin_k=30)
    V, F, J, parents = prep["V"], prep["F"], prep["J"], prep["parents"]
    bones, _ = features.skin_inputs(V, F, J, parents, cfg.skin_k, cfg)
    assert bones.max() >= len(J)  # with 30 slots the virtual joints come last
    w = features.skin_target(features._padded(prep["W"], bones), bones)
    np.testing.assert_allclose(w.sum(1), 1, atol=1e-5)
    assert np.all(w[bones >= len(J)] == 0)
