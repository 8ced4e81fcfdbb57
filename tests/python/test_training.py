"""The training pipeline on the two built-in sample characters: GLB reading, the feature cache (from
the geometry core), and each network's loss going down over a few steps of a tiny configuration."""
from __future__ import annotations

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


@needs_samples
@needs_core
def test_a_coarser_copy_is_simplified_to_its_share():
    full = features.compute(SAMPLES / "quadruped.glb")
    coarse = features.compute(SAMPLES / "quadruped.glb", vertex_fraction=0.4)
    assert len(coarse["V"]) <= 0.4 * len(full["V"]) + 1 and bool(coarse["simplified"])
    assert np.array_equal(coarse["J"], full["J"]) and np.allclose(coarse["skin_w"].sum(1), 1, atol=1e-5)


def test_steps_draw_from_the_coarser_copies(cache, tmp_path, monkeypatch):
    coarse = tmp_path / "coarse"
    coarse.mkdir()
    for n in NAMES:
        np.savez_compressed(coarse / f"{n}.npz", **features.compute(SAMPLES / f"{n}.glb", vertex_fraction=0.4))
    seen, loss_fn = [], train.loss_fn
    monkeypatch.setattr(train, "loss_fn", lambda model, s, cfg: (seen.append(len(s["V"])), loss_fn(model, s, cfg))[1])
    train.train("joint", tiny(cache, tmp_path / "ckpt", "joint", 12, variants=coarse), log=lambda s: None)
    full = {len(train.load_sample(cache / f"{n}.npz", "joint")["V"]) for n in NAMES}
    assert full & set(seen) and set(seen) - full  # both resolutions were trained on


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
                                       ("joint", dict(stage="meanshift", ms_cover_weight="0.5")),
                                       ("joint", dict(aug_pose="1", thickness="true")),
                                       ("skin", dict(skin_derived="true", skin_per_bone="true"))])
def test_a_few_steps_lower_the_loss(net, extra, cache, tmp_path):
    # The validation list is the training list: before vs after on the same two meshes.
    model, cfg, _ = train.train(net, tiny(cache, tmp_path, net, 1, **extra), log=lambda s: None)
    split = train.Split(cache, train.read_ids(cache / "ids.txt"), net)
    before, parts = train.evaluate(model, split, cfg)
    assert ("cover" in parts) == ("stage" in extra)
    model, cfg, _ = train.train(net, tiny(cache, tmp_path, net, 25, **extra), log=lambda s: None)
    after = train.evaluate(model, split, cfg)[0]
    assert after < 0.9 * before, (before, after)


@pytest.mark.skipif(not torch.cuda.is_available(), reason="no CUDA device (the GPU machine runs this)")
@pytest.mark.parametrize("net,extra", [("joint", dict(stage="meanshift", ms_cover_weight="0.5", thickness="true")),
                                       ("bone", {}), ("root", {}),
                                       ("skin", dict(skin_derived="true", skin_per_bone="true", thickness="true"))])
def test_training_on_cuda_matches_the_cpu(net, extra, cache, tmp_path):
    # One step from the same seed: the same loss on either device, and a checkpoint the CPU loads.
    lines = {}
    for device in ("cpu", "cuda"):
        over = tiny(cache, tmp_path / device, net, 1, device=device, **extra)
        model, cfg, _ = train.train(net, over, log=lambda s: None)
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


@pytest.mark.parametrize("net,extra", [("joint", "thickness=true"), ("joint", "thickness=true cone=true"),
                                       ("skin", "skin_derived=true"),
                                       ("skin", "skin_pairs=true"), ("skin", "thickness=true")])
def test_a_checkpoint_starts_a_wider_input_as_the_same_function(net, extra, cache, tmp_path):
    # init= from a run without the extra inputs: their weights start at zero, so before any step
    # the widened network computes what the checkpoint does, and then it trains.
    model, cfg, _ = train.train(net, tiny(cache, tmp_path, net, 3), log=lambda s: None)
    run = f"run={net}-wide"
    init = f"init={tmp_path / net / 'latest.pt'}"
    lines = []
    over = tiny(cache, tmp_path, net, 1, **dict(e.split("=") for e in extra.split())) + [run, init, "lr=0"]
    wide, wcfg, _ = train.train(net, over, log=lines.append)
    assert any("inputs widened: [" in l and "weight" in l for l in lines)
    split = train.Split(cache, train.read_ids(cache / "ids.txt"), net)
    wsplit = train.Split(cache, train.read_ids(cache / "ids.txt"), net, cone="cone=true" in extra)
    a, b = train.evaluate(model, split, cfg)[0], train.evaluate(wide, wsplit, wcfg)[0]
    assert abs(a - b) < 1e-5 * max(1.0, abs(a)), (a, b)


def test_a_per_bone_head_starts_from_a_checkpoint_of_the_k_logit_head(cache, tmp_path):
    train.train("skin", tiny(cache, tmp_path, "skin", 2, skin_derived="true"), log=lambda s: None)
    lines = []
    over = tiny(cache, tmp_path, "skin", 2, skin_derived="true", skin_per_bone="true",
                run="skin-per-bone", init=tmp_path / "skin" / "latest.pt")
    train.train("skin", over, log=lines.append)
    start = next(l for l in lines if "initialised from" in l)
    assert "'head.0.0.weight'" in start.split("fresh:")[0]          # widened: context first, bone after
    assert "'head.2.weight'" in start.split("fresh:")[1]            # k logits -> 1 score: afresh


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


def test_the_mirror_augmentation_swaps_left_and_right():
    import random
    g = torch.Generator().manual_seed(0)
    n = torch.nn.functional.normalize(torch.randn(5, 3, generator=g), dim=1)
    s = dict(V=torch.rand(5, 3, generator=g), J=torch.rand(2, 3, generator=g), one_ring=torch.zeros(5, 1),
             S=torch.cat([n, torch.rand(5, 1, generator=g)], dim=1))
    flip = torch.tensor([-1.0, 1.0, 1.0])
    for p, mirrored in ((1.0, True), (0.0, False)):
        cfg = train.TrainConfig(net="joint", aug_rot_deg=0.0, aug_scale=0.0, aug_mirror=p)
        out = train.augment(s, cfg, random.Random(0))
        want = flip if mirrored else torch.ones(3)
        assert torch.allclose(out["V"], s["V"] * want) and torch.allclose(out["J"], s["J"] * want)
        assert torch.allclose(out["S"][:, :3], s["S"][:, :3] * want) and torch.equal(out["S"][:, 3], s["S"][:, 3])


def test_the_cone_offset_turns_and_scales_with_the_mesh():
    import random
    g = torch.Generator().manual_seed(0)
    n = torch.nn.functional.normalize(torch.randn(5, 3, generator=g), dim=1)
    S = torch.cat([n, torch.rand(5, 1, generator=g), -0.1 * n, torch.rand(5, 1, generator=g)], dim=1)
    s = dict(V=torch.rand(5, 3, generator=g), J=torch.rand(2, 3, generator=g), one_ring=torch.zeros(5, 1), S=S)
    cfg = train.TrainConfig(net="joint", aug_rot_deg=30.0, aug_scale=0.2)
    out = train.augment(s, cfg, random.Random(3))
    # M: the turn times the scale k that moved the vertices; normals only turn, the offset does both.
    M, k = torch.linalg.lstsq(s["V"], out["V"]).solution, out["S"][0, 3] / S[0, 3]
    assert torch.allclose(out["S"][:, :3], S[:, :3] @ (M / k), atol=1e-4)
    assert torch.allclose(out["S"][:, 4:7], S[:, 4:7] @ M, atol=1e-4)
    assert torch.allclose(out["S"][:, 7], S[:, 7] * k, atol=1e-5) and abs(k - 1) > 1e-3


def test_a_random_pose_turns_bones_rigidly_and_carries_the_skin():
    import random
    from models.rignet.pose import random_pose
    # A chain root -> a -> b along y; vertex 0 follows a alone, vertex 1 b alone, vertex 2 half each.
    J = torch.tensor([[0.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 2.0, 0.0]])
    parents = np.array([-1, 0, 1])
    V = torch.tensor([[0.1, 1.5, 0.0], [0.1, 2.5, 0.0], [0.1, 2.0, 0.0]])
    bones = np.array([[1, 2], [2, 1], [1, 2]], np.int32)
    w = torch.tensor([[1.0, 0.0], [1.0, 0.0], [0.5, 0.5]])
    same_V, same_J = random_pose(V, J, parents, bones, w, 0.0, random.Random(0))
    assert torch.allclose(same_V, V) and torch.equal(same_J, J)
    P, Q = random_pose(V, J, parents, bones, w, 40.0, random.Random(5))
    assert torch.equal(Q[:2], J[:2])  # the root does not turn, so a stays; b moves with a's turn
    assert not torch.allclose(Q[2], J[2])
    for j, p in ((1, 0), (2, 1)):
        assert torch.isclose((Q[j] - Q[p]).norm(), (J[j] - J[p]).norm(), atol=1e-6)
    # Vertex 0 turns with a about a's position (its distance to a is kept), vertex 1 with b.
    assert torch.isclose((P[0] - Q[1]).norm(), (V[0] - J[1]).norm(), atol=1e-6)
    assert torch.isclose((P[1] - Q[2]).norm(), (V[1] - J[2]).norm(), atol=1e-6)
    assert not torch.allclose(P[0], V[0])
