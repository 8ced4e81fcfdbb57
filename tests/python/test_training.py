"""The training pipeline on the two built-in sample characters: GLB reading, the feature cache (from
the geometry core), and each network's loss going down over a few steps of a tiny configuration."""
from __future__ import annotations

import json
import math
import os
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
SAMPLES = ROOT / "web" / "public" / "samples"
NAMES = ("humanoid", "quadruped")
CORE = Path(os.environ.get("RIGNET_CORE_LIB", ROOT / "wasm/build/native/librignet_core.so"))

torch = pytest.importorskip("torch")
from models.rignet import features, train  # noqa: E402
from models.rignet.glb import read_rig  # noqa: E402

needs_samples = pytest.mark.skipif(
    not all((SAMPLES / f"{n}.glb").exists() for n in NAMES),
    reason=f"sample characters absent from {SAMPLES} (made by scripts/samples)")
needs_core = pytest.mark.skipif(
    not CORE.exists(), reason=f"geometry core not built ({CORE}); run scripts/build-native")

TINY = dict(conv="(8,16,16)", glob="16", head="(16,8)", code="8", pair="(8,16)", skin_in="(8,8)",
            dropout="0")


def sample_cache(tmp_path_factory):
    """<tmp>/<name>.npz for both samples plus an id list naming them."""
    out = tmp_path_factory.mktemp("cache")
    for n in NAMES:
        np.savez_compressed(out / f"{n}.npz", **features.compute(SAMPLES / f"{n}.glb"))
    (out / "ids.txt").write_text("\n".join(NAMES) + "\n")
    return out


@pytest.fixture(scope="module")
def cache(tmp_path_factory):
    if not all((SAMPLES / f"{n}.glb").exists() for n in NAMES):
        pytest.skip(f"sample characters absent from {SAMPLES}")
    if not CORE.exists():
        pytest.skip(f"geometry core not built ({CORE})")
    return sample_cache(tmp_path_factory)


@needs_samples
def test_glb_reader_matches_the_sample_rig_file():
    rig = read_rig(SAMPLES / "humanoid.glb")
    lines = [l.split() for l in (SAMPLES / "humanoid_rig.txt").read_text().splitlines()]
    joints = {l[1]: np.array(l[2:5], float) for l in lines if l[0] == "joints"}
    root = next(l[1] for l in lines if l[0] == "root")
    hier = {l[2]: l[1] for l in lines if l[0] == "hier"}  # child -> parent
    assert sorted(rig.names) == sorted(joints)
    for k, name in enumerate(rig.names):
        assert np.allclose(rig.J[k], joints[name], atol=1e-4)
        p = rig.parents[k]
        assert (p < 0) == (name == root)
        if p >= 0:
            assert hier[name] == rig.names[p]
    assert rig.F.max() < len(rig.V) and rig.W.shape == (len(rig.V), len(rig.names))
    assert np.allclose(rig.W.sum(1), 1, atol=1e-5)


@needs_samples
@needs_core
def test_features_are_consistent():
    a = features.compute(SAMPLES / "quadruped.glb")
    nV, nJ = len(a["V"]), len(a["J"])
    assert nV <= features.FeatureConfig().vertex_budget
    for key in ("one_ring", "geo", "skin_bones"):
        assert a[key].min() >= 0 and a[key].max() < (nJ if key == "skin_bones" else nV)
    assert (a["geo"][:, 0] == np.arange(nV)).all()  # self first
    assert a["skin_x"].shape == (nV, 43)
    assert np.allclose(a["skin_w"].sum(1), 1, atol=1e-5)
    assert np.allclose(a["outside"], a["outside"].T) and 0 <= a["outside"].min() <= a["outside"].max() <= 1
    assert 0 < a["attn_mask"].mean() < 1
    assert (a["parents"] < 0).sum() == 1


def test_overrides_reject_unknown_keys():
    assert train.parse_overrides(["lr=1e-4", "conv=(4,8)"]) == ({"lr": 1e-4}, {"conv": (4, 8)})
    with pytest.raises(ValueError, match="unknown config key"):
        train.parse_overrides(["learning_rate=1"])


def tiny(cache, ckpt, net, steps, **extra):
    over = dict(TINY, cache=cache, ckpt=ckpt, train_list=cache / "ids.txt",
                val_list=cache / "ids.txt", batch="1", lr="3e-3", warmup_steps="1",
                max_steps=str(steps), epochs="1000", aug_rot_deg="0", aug_scale="0",
                joint_jitter="0", log_every="1000", ckpt_every="1000", **extra)
    return [f"{k}={v}" for k, v in over.items()]


@pytest.mark.parametrize("net,extra", [("joint", {}), ("bone", {}), ("root", {}), ("skin", {}),
                                       ("joint", dict(stage="meanshift"))])
def test_a_few_steps_lower_the_loss(net, extra, cache, tmp_path):
    # The validation list is the training list: before vs after on the same two meshes.
    model, cfg, _, done = train.train(net, tiny(cache, tmp_path, net, 1, **extra), log=lambda s: None)
    assert done
    split = train.Split(cache, train.read_ids(cache / "ids.txt"), net)
    before, parts = train.evaluate(model, split, cfg)
    assert ("cover" in parts) == ("stage" in extra)
    model, cfg, _, _ = train.train(net, tiny(cache, tmp_path, net, 25, **extra), log=lambda s: None)
    after = train.evaluate(model, split, cfg)[0]
    assert after < 0.9 * before, (before, after)


@pytest.mark.skipif(not torch.cuda.is_available(), reason="no CUDA device (the GPU machine runs this)")
@pytest.mark.parametrize("net,extra", [("joint", dict(stage="meanshift")), ("bone", {}), ("root", {}), ("skin", {})])
def test_training_on_cuda_matches_the_cpu(net, extra, cache, tmp_path):
    # One step from the same seed: the same loss on either device, and a checkpoint the CPU loads.
    lines = {}
    for device in ("cpu", "cuda"):
        over = tiny(cache, tmp_path / device, net, 1, device=device, **extra)
        model, cfg, _, _ = train.train(net, over, log=lambda s: None)
        split = train.Split(cache, train.read_ids(cache / "ids.txt"), net)
        lines[device] = train.evaluate(model, split, cfg)[0]
        torch.load(tmp_path / device / net / "latest.pt", map_location="cpu", weights_only=False)
    assert abs(lines["cpu"] - lines["cuda"]) < 1e-3 * max(1.0, abs(lines["cpu"])), lines


def test_training_resumes_from_latest(cache, tmp_path):
    train.train("root", tiny(cache, tmp_path, "root", 3), log=lambda s: None)
    state = torch.load(tmp_path / "root" / "latest.pt", weights_only=False)
    assert state["step"] == 3 and tuple(state["config"]["model"]["conv"]) == (8, 16, 16)
    lines = []
    train.train("root", tiny(cache, tmp_path, "root", 5), log=lines.append)
    assert any("resumed" in l and "step 3" in l for l in lines)
    assert torch.load(tmp_path / "root" / "latest.pt", weights_only=False)["step"] == 5


def test_a_run_in_slices_pauses_at_a_checkpoint_and_continues(cache, tmp_path):
    # max_minutes tiny: every call pauses after its first Adam step; calls continue until the end.
    over = tiny(cache, tmp_path, "bone", 4, max_minutes="1e-6")
    steps = []
    for _ in range(10):
        _, _, _, done = train.train("bone", over, log=lambda s: None)
        steps.append(torch.load(tmp_path / "bone" / "latest.pt", weights_only=False)["step"])
        if done:
            break
    assert done and steps == [1, 2, 3, 4]
    lines = []
    assert train.train("bone", over, log=lines.append)[3]
    assert any("already finished" in l for l in lines)


def test_a_slice_length_is_not_kept_for_the_next_call(cache, tmp_path):
    # Sliced once; the next call without max_minutes runs to the end instead of pausing again.
    over = tiny(cache, tmp_path, "bone", 3)
    assert not train.train("bone", over + ["max_minutes=1e-6"], log=lambda s: None)[3]
    assert train.train("bone", over, log=lambda s: None)[3]
    assert torch.load(tmp_path / "bone" / "latest.pt", weights_only=False)["step"] == 3


def test_a_recipe_runs_its_stages_in_order(cache, tmp_path):
    # Stage 1 starts from stage 0's best.pt; the recipe is recorded in each stage's config.
    recipe = tmp_path / "tiny_joint.py"
    recipe.write_text('net = "joint"\nstages = [dict(max_steps=2), '
                      'dict(stage="meanshift", init="joint-stage0", max_steps=2)]\n')
    common = [o for o in tiny(cache, tmp_path / "ckpt", "joint", 2) if not o.startswith("max_steps=")]
    lines = []
    assert train.train_recipe(recipe, common, log=lines.append)
    assert any(l.endswith("initialised from joint-stage0") for l in lines)
    for run, stage in (("joint-stage0", "pretrain"), ("joint", "meanshift")):
        state = torch.load(tmp_path / "ckpt" / run / "latest.pt", weights_only=False)
        assert state["config"]["stage"] == stage and state["config"]["recipe"] == str(recipe)


def test_every_recipe_names_its_net_and_known_keys():
    for path in sorted((ROOT / "models" / "recipes").glob("*.py")):
        net, stages = train.read_recipe(path)
        assert net in ("joint", "bone", "root", "skin") and stages, path
        for st in stages:
            t, m = train.parse_overrides({k: v for k, v in st.items()})  # raises on an unknown key
            assert t["recipe"] == f"models/recipes/{path.name}"
        if path.stem == net:  # a shipped network's recipe: its last run is what export reads
            assert stages[-1]["run"] == net


@needs_core
def test_fine_tuning_can_start_from_a_shipped_onnx(cache, tmp_path):
    onnx_file = ROOT / "models" / "onnx" / "root.onnx"
    if not onnx_file.exists():
        pytest.skip("models/onnx/root.onnx absent")
    pytest.importorskip("onnx")
    from models.rignet import export
    import json as _json
    import onnx as _onnx
    meta = {p.key: p.value for p in _onnx.load(str(onnx_file)).metadata_props}
    widths = _json.loads(meta["config"])["model"]
    over = [o for o in tiny(cache, tmp_path, "root", 1) if o.split("=")[0] not in TINY]
    over += [f"{k}={tuple(widths[k])}" for k in ("conv", "pair", "head")] + [f"code={widths['code']}"]
    over += [f"init={onnx_file}", "lr=0", "dropout=0"]
    model, cfg, _, _ = train.train("root", over, log=lambda s: None)
    shipped, _ = export.model_from_config(_json.loads(meta["config"]))
    shipped.load_state_dict(train.onnx_state_dict(onnx_file))
    for (k, a), (_, b) in zip(sorted(model.state_dict().items()), sorted(shipped.state_dict().items())):
        assert torch.equal(a, b), k


def test_bone_pair_features_find_the_chain_through_a_joint():
    # Bones (start, end): 0 = (0,0,0)->(0,1,0); 1 = (0,1,0)->(0,2,0), the child of 0; 2 = 1 repeated.
    from models.rignet.model import bone_pair_features
    bones = [((0, 0, 0), (0, 1, 0)), ((0, 1, 0), (0, 2, 0)), ((0, 1, 0), (0, 2, 0))]
    row = [0.5, 0.5, 0.0] + [c for s, e in bones for c in (*s, *e, 1.0, 0.0)]
    f = bone_pair_features(torch.tensor([row]), 3).reshape(3, 2, 2)   # a, b != a, (start-end, start-start)
    near = math.log(1e-3)
    assert f[1, 0, 0] == pytest.approx(near)            # 1 starts where 0 ends: 0 is its parent
    assert f[0, 0, 0] > near + 5                         # 0 does not start where 1 ends
    assert f[1, 1, 1] == pytest.approx(near) and f[2, 1, 1] == pytest.approx(near)  # 1 and 2: one joint
    assert f[0, 0, 1] == pytest.approx(math.log(1 + 1e-3), abs=1e-6)


def test_joint_coverage_asks_each_joint_for_a_cluster():
    J = torch.tensor([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]])
    x = torch.tensor([[0.0, 0.0, 0.0]] * 8 + [[1.0, 0.0, 0.0]])      # 8 points at joint 0, 1 at joint 1
    w = torch.full((9,), 0.5, requires_grad=True)
    c = train.joint_coverage(x, w, J, torch.tensor(0.04), mass=4.0)
    assert c.item() == pytest.approx((0.0 + (1 - 0.5 / 4)) / 2)       # joint 0 covered, joint 1 short
    c.backward()
    assert w.grad[8] < 0 and (w.grad[:8] == 0).all()                  # only the lone point's attention is pushed up
    assert train.joint_coverage(x, w, J, torch.tensor(0.04), 4.0, scale=8.0).item() == 0.0


def test_differentiable_mean_shift_collapses_clusters():
    g = torch.Generator().manual_seed(0)
    centres = torch.tensor([[0.0, 0.5, 0.0], [0.3, 0.5, 0.0]])
    q = (centres.repeat_interleave(50, 0) + 0.01 * torch.randn(100, 3, generator=g)).requires_grad_()
    x = train.soft_mean_shift(q, torch.ones(100), torch.tensor(0.04), 15, 0.3)
    spread = lambda p: (p.view(2, 50, 3) - p.view(2, 50, 3).mean(1, keepdim=True)).norm(dim=2).mean()
    assert spread(x) < 0.2 * spread(q.detach())
    x.sum().backward()
    assert torch.isfinite(q.grad).all()


def test_a_run_records_its_cache_feature_settings_and_export_writes_them(tmp_path_factory, tmp_path):
    # A cache built with leaf tails: the checkpoint and the exported network say so, so the app
    # computes the same input (web/src/nets/netSession.ts reads the skin network's feature_config).
    if not all((SAMPLES / f"{n}.glb").exists() for n in NAMES) or not CORE.exists():
        pytest.skip("samples or geometry core absent")
    import onnx
    from models.rignet import export

    cfg = features.FeatureConfig(leaf_tail_surface=0.8, leaf_tail_length=1.0)
    out = tmp_path_factory.mktemp("tails")
    for n in NAMES:
        np.savez_compressed(out / f"{n}.npz", **features.compute(SAMPLES / f"{n}.glb", cfg))
    (out / "ids.txt").write_text("\n".join(NAMES) + "\n")
    train.train("skin", tiny(out, tmp_path, "skin", 1), log=lambda s: None)
    state = torch.load(tmp_path / "skin" / "latest.pt", weights_only=False)
    assert state["features"]["leaf_tail_length"] == 1.0
    path = export.export("skin", tmp_path / "skin" / "latest.pt", tmp_path / "onnx")
    meta = {p.key: p.value for p in onnx.load(str(path)).metadata_props}
    assert json.loads(meta["feature_config"])["leaf_tail_surface"] == pytest.approx(0.8)
