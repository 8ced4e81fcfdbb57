"""ONNX export: PyTorch and onnxruntime agree on real inputs (the sample characters' features), and
every committed models/onnx/*.onnx is exactly the network definition in models/rignet/model.py."""
from __future__ import annotations

import json
import os
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
SAMPLES = ROOT / "web" / "public" / "samples"
CORE = Path(os.environ.get("RIGNET_CORE_LIB", ROOT / "wasm/build/native/librignet_core.so"))
ONNX_DIR = ROOT / "models" / "onnx"
COMMITTED = sorted(ONNX_DIR.glob("*.onnx"))

torch = pytest.importorskip("torch")
onnx = pytest.importorskip("onnx")
ort = pytest.importorskip("onnxruntime")
from onnx import numpy_helper  # noqa: E402

from models.rignet import export, features  # noqa: E402
from models.rignet.model import build, model_config  # noqa: E402

TINY = dict(conv=(8, 16, 16), glob=16, head=(16, 8), code=8, pair=(8, 16), skin_in=(8, 8))


@pytest.fixture(scope="module")
def sample():
    path = SAMPLES / "quadruped.glb"
    if not path.exists():
        pytest.skip(f"sample character absent: {path}")
    if not CORE.exists():
        pytest.skip(f"geometry core not built ({CORE})")
    return features.compute(path)


def real_inputs(net, a, mcfg):
    """The inputs the app passes, from the cached features of one character."""
    V, ring, geo, J = a["V"], a["one_ring"], a["geo"], a["J"]
    if net == "joint":
        return (V, ring, geo, features.surface(V, a["F"]))
    if net == "bone":
        return (V, ring, geo, J, a["outside"])
    if net == "root":
        return (V, ring, geo, J)
    return (a["skin_x"], ring, geo)


def run_both(net, model, mcfg, inputs, path):
    wrapped = export.Exported(net, model).eval()
    with torch.no_grad():
        ref = wrapped(*(torch.from_numpy(np.ascontiguousarray(x)) for x in inputs))
    ref = ref if isinstance(ref, tuple) else (ref,)
    names = [n for n, _, _ in export.TENSORS[net][0]]
    sess = ort.InferenceSession(str(path), providers=["CPUExecutionProvider"])
    out = sess.run(None, {n: np.ascontiguousarray(x) for n, x in zip(names, inputs)})
    return [r.numpy() for r in ref], out


@pytest.mark.parametrize("net", ["joint", "bone", "root", "skin"])
def test_onnx_round_trip_matches_pytorch(net, sample, tmp_path):
    torch.manual_seed(1)
    cfg = model_config(net, **TINY)
    model = build(cfg)
    ckpt = tmp_path / "tiny.pt"
    torch.save(dict(model=model.state_dict(), config=dict(model=cfg.__dict__, recipe="models/recipes/x.py"),
                    step=7, epoch=1, val_loss=0.5), ckpt)
    path = export.export(net, ckpt, tmp_path)
    ref, out = run_both(net, model, cfg, real_inputs(net, sample, cfg), path)
    # Skin: a vertex near a leaf's tail has 1 / distance in the hundreds, so float32 sums in
    # another order differ by ~2e-4 in a probability.
    atol = 5e-4 if net == "skin" else 1e-4
    for r, o in zip(ref, out):
        assert r.shape == o.shape
        np.testing.assert_allclose(o, r, atol=atol, rtol=1e-4)
    meta = {p.key: p.value for p in onnx.load(str(path)).metadata_props}
    assert meta["steps"] == "7" and json.loads(meta["config"])["model"]["net"] == net
    assert meta["git_commit"] and meta["recipe"] == "models/recipes/x.py"


def test_tensors_json_is_current():
    path = ONNX_DIR / "tensors.json"
    if not path.exists():
        pytest.skip("models/onnx/tensors.json not exported yet")
    assert json.loads(path.read_text()) == export.tensors_json()


@pytest.mark.skipif(not COMMITTED, reason="no committed models/onnx/*.onnx yet")
@pytest.mark.parametrize("path", COMMITTED, ids=[p.stem for p in COMMITTED])
def test_committed_model_is_the_definition_in_the_repo(path, sample):
    m = onnx.load(str(path))
    meta = {p.key: p.value for p in m.metadata_props}
    model, mcfg = export.model_from_config(json.loads(meta["config"]))
    init = {i.name: numpy_helper.to_array(i) for i in m.graph.initializer if i.name.startswith("net.")}
    params = {"net." + k: v for k, v in model.state_dict().items()}
    assert {k: v.shape for k, v in init.items()} == {k: tuple(v.shape) for k, v in params.items()}
    net = path.stem
    ins, outs = export.TENSORS[net]
    assert [i.name for i in m.graph.input] == [n for n, _, _ in ins]
    assert [o.name for o in m.graph.output] == [n for n, _, _ in outs]
    # The rebuilt network with the ONNX weights computes what onnxruntime computes.
    model.load_state_dict({k[4:]: torch.from_numpy(v.copy()) for k, v in init.items()})
    ref, out = run_both(net, model, mcfg, real_inputs(net, sample, mcfg), path)
    for r, o in zip(ref, out):
        np.testing.assert_allclose(o, r, atol=1e-4, rtol=1e-4)


@pytest.mark.skipif(not COMMITTED, reason="no committed models/onnx/*.onnx yet")
@pytest.mark.parametrize("path", COMMITTED, ids=[p.stem for p in COMMITTED])
def test_a_shipped_network_names_a_recipe_that_exists(path):
    # Networks exported before the recipes existed name none; models/onnx/README.md lists them.
    meta = {p.key: p.value for p in onnx.load(str(path), load_external_data=False).metadata_props}
    recipe = meta.get("recipe", "")
    if recipe:
        assert (ROOT / recipe).is_file(), f"{path.name} names the missing recipe {recipe}"
        assert json.loads(meta["config"])["recipe"] == recipe


def test_a_config_of_another_architecture_is_refused():
    config = {"model": {**model_config("skin", **TINY).__dict__, "skin_per_bone": False}}
    with pytest.raises(ValueError, match="no longer builds"):
        export.model_from_config(config)
    config["model"]["skin_per_bone"] = True
    export.model_from_config(config)
