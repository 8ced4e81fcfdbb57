"""Export trained networks to ONNX for onnxruntime-web (models/onnx/<net>.onnx + tensors.json).

    python -m models.rignet.export [--nets joint bone root skin] [--ckpt DIR] [--out models/onnx] [--run NET=RUN]

Takes the last stage of each net's recipe (models/recipes/<net>.py): <ckpt>/<run>/best.pt (else
latest.pt); --run NET=RUN exports <ckpt>/RUN instead (an ad hoc run, to compare before shipping).
Vertex and joint counts are dynamic; neighbour lists are int32 (what the geometry core writes), so
the app passes the core's arrays straight through. The ONNX metadata_props carry: config (the
checkpoint's JSON config, which rebuilds the PyTorch model), recipe, git_commit, steps, epochs,
val_loss, feature_config. The input/output names, dtypes and shapes are in TENSORS below, written
to tensors.json for the TypeScript side (models/onnx/README.md).
"""
from __future__ import annotations

import argparse
import json
import warnings
from dataclasses import asdict
from pathlib import Path

import torch
import torch.nn as nn

from .features import FeatureConfig
from .model import SURFACE_WIDTH, ModelConfig, build, model_config
from .train import git_commit, read_recipe

ROOT = Path(__file__).resolve().parents[2]
OUT = ROOT / "models" / "onnx"
RECIPES = ROOT / "models" / "recipes"
OPSET = 17

_IDX = [("one_ring", "int32", ["V", "ring_k"]), ("geo_neighbors", "int32", ["V", "geo_k"])]
# net -> (inputs, outputs), each (name, dtype, shape); symbolic dims: V vertices, J joints.
TENSORS = {
    "joint": ([("vertices", "float32", ["V", 3])] + _IDX + [("surface", "float32", ["V", SURFACE_WIDTH])],
              [("displaced", "float32", ["V", 3]), ("attention", "float32", ["V"]),
               ("bandwidth", "float32", [1])]),
    "bone": ([("vertices", "float32", ["V", 3])] + _IDX
             + [("joints", "float32", ["J", 3]), ("outside", "float32", ["J", "J"])],
             [("bone_prob", "float32", ["J", "J"])]),
    "root": ([("vertices", "float32", ["V", 3])] + _IDX + [("joints", "float32", ["J", 3])],
             [("root_prob", "float32", ["J"])]),
    "skin": ([("skin_features", "float32", ["V", "3+8*skin_k"])] + _IDX,
             [("skin_weights", "float32", ["V", "skin_k"])]),
}


DESCRIPTION = {
    "joint": "displaced: v + d per vertex (normalised space); attention: sigmoid per vertex; "
             "bandwidth: the learnt mean-shift h",
    "bone": "bone_prob[i, j]: probability that joints i and j are connected (symmetric)",
    "root": "root_prob[j]: softmax over joints of being the root",
    "skin": "skin_weights[v, b]: softmax over the vertex's skin_k nearest bones (rn_skin_features order)",
}


class Exported(nn.Module):
    """The network with its output activation, as the app consumes it."""

    def __init__(self, net: str, model: nn.Module):
        super().__init__()
        self.kind, self.net = net, model

    def forward(self, *x):
        if self.kind == "joint":
            q, logits, h = self.net(*x)
            return q, torch.sigmoid(logits), h.reshape(1)
        if self.kind == "bone":
            return torch.sigmoid(self.net(*x))
        if self.kind == "root":
            return torch.softmax(self.net(*x), dim=0)
        return torch.softmax(self.net(*x), dim=1)


def feature_config(state: dict | None = None) -> dict:
    """The feature settings the app reads from a net's metadata: those of the cache the checkpoint
    was trained on (recorded by train.py), else the defaults."""
    return {**asdict(FeatureConfig()), **((state or {}).get("features") or {})}


def example_inputs(net: str, mcfg: ModelConfig, nV=64, nJ=6, fcfg=FeatureConfig()):
    g = torch.Generator().manual_seed(0)
    ring = torch.randint(0, nV, (nV, fcfg.ring_k), generator=g, dtype=torch.int32)
    geo = torch.randint(0, nV, (nV, fcfg.geo_k), generator=g, dtype=torch.int32)
    V = torch.rand(nV, 3, generator=g)
    J = torch.rand(nJ, 3, generator=g)
    if net == "joint":
        n = torch.nn.functional.normalize(torch.randn(nV, 3, generator=g), dim=1)
        return (V, ring, geo, torch.cat([n, torch.rand(nV, 1, generator=g)], dim=1))
    if net == "bone":
        return (V, ring, geo, J, torch.rand(nJ, nJ, generator=g))
    if net == "root":
        return (V, ring, geo, J)
    return (torch.rand(nV, 3 + 8 * mcfg.skin_k, generator=g), ring, geo)


# Switches of an earlier model.py: each network now has the one architecture it ships with. A
# config that has them (a network exported before its recipe was run) is read when its switches
# describe that architecture, and refused otherwise.
ARCHITECTURE_SWITCHES = {
    "joint": {"thickness": True, "cone": False},
    "skin": {"thickness": False, "skin_derived": True, "skin_pairs": True, "skin_per_bone": True},
}
SWITCH_KEYS = {"thickness", "cone", "skin_derived", "skin_pairs", "skin_per_bone"}


def model_from_config(config: dict) -> tuple[nn.Module, ModelConfig]:
    """The checkpoint's / ONNX metadata's config JSON -> an (untrained) PyTorch model."""
    m = dict(config["model"])
    switches = {k: m.pop(k) for k in SWITCH_KEYS & set(m)}
    fixed = ARCHITECTURE_SWITCHES.get(m["net"], {})
    wrong = {k: v for k, v in switches.items() if k in fixed and v != fixed[k]}
    if wrong:
        raise ValueError(f"{m['net']}: a config with {wrong} describes a network model.py no longer builds")
    mcfg = ModelConfig(**m)
    return build(mcfg), mcfg


def export(net: str, ckpt: Path, out_dir: Path = OUT) -> Path:
    import onnx

    state = torch.load(ckpt, weights_only=False, map_location="cpu")
    model, mcfg = model_from_config(state["config"])
    model.load_state_dict(state["model"])
    wrapped = Exported(net, model).eval()
    inputs, outputs = TENSORS[net]
    dims = {}
    for name, _, shape in inputs:
        dims[name] = {i: d for i, d in enumerate(shape) if d in ("V", "J")}
    for name, _, shape in outputs:
        dims[name] = {i: d for i, d in enumerate(shape) if d in ("V", "J")}
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / f"{net}.onnx"
    # No constant folding: it would fold each weight's transpose into a renamed copy, and the
    # initializers must keep the PyTorch parameter names (tests/python/test_export.py checks them).
    with warnings.catch_warnings():  # the TorchScript exporter's deprecation notice
        warnings.simplefilter("ignore", DeprecationWarning)
        torch.onnx.export(wrapped, example_inputs(net, mcfg), str(path), dynamo=False,
                          opset_version=OPSET, input_names=[n for n, _, _ in inputs],
                          output_names=[n for n, _, _ in outputs], dynamic_axes=dims,
                          do_constant_folding=False)
    m = onnx.load(str(path))
    meta = {
        "config": json.dumps(state["config"]),
        "recipe": state["config"].get("recipe", ""),
        "git_commit": state.get("commit") or git_commit(),
        "steps": str(state.get("step", 0)),
        "epochs": str(state.get("epoch", 0)),
        "val_loss": str(state.get("val_loss")),
        "feature_config": json.dumps(feature_config(state)),
        "description": DESCRIPTION[net],
    }
    del m.metadata_props[:]
    for k, v in meta.items():
        m.metadata_props.add(key=k, value=v)
    m.doc_string = f"RigNet {net} network (rignet-web). {DESCRIPTION[net]}"
    onnx.save(m, str(path))
    return path


def tensors_json() -> dict:
    """The networks' tensors, for the TypeScript side."""
    nets = {net: {"file": f"{net}.onnx", "description": DESCRIPTION[net],
                  "inputs": [dict(name=n, dtype=d, shape=s) for n, d, s in ins],
                  "outputs": [dict(name=n, dtype=d, shape=s) for n, d, s in outs]}
            for net, (ins, outs) in TENSORS.items()}
    return {"opset": OPSET, "feature_config": feature_config(), "nets": nets}


def main(argv=None):
    import os

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--nets", nargs="*", default=list(TENSORS))
    ap.add_argument("--ckpt", default=os.environ.get("RIGNET_CKPT", "/work/cache/checkpoints"))
    ap.add_argument("--out", default=str(OUT))
    ap.add_argument("--run", action="append", default=[], metavar="NET=RUN",
                    help="export NET from the run RUN instead of its recipe's last stage")
    a = ap.parse_args(argv)
    chosen = dict(r.split("=", 1) for r in a.run)
    out = Path(a.out)
    total = 0
    for net in a.nets:
        run = chosen.get(net) or read_recipe(RECIPES / f"{net}.py")[1][-1]["run"]
        d = Path(a.ckpt) / run
        ckpt = d / "best.pt" if (d / "best.pt").exists() else d / "latest.pt"
        if not ckpt.exists():
            print(f"export: no checkpoint for {net} in {d}, skipped")
            continue
        p = export(net, ckpt, out)
        total += p.stat().st_size
        print(f"export: {ckpt} -> {p} ({p.stat().st_size / 1e6:.2f} MB)")
    out.mkdir(parents=True, exist_ok=True)
    (out / "tensors.json").write_text(json.dumps(tensors_json(), indent=2) + "\n")
    print(f"export: total {total / 1e6:.2f} MB")
    if total > 20e6:
        raise SystemExit("export: the models exceed the 20 MB budget")


if __name__ == "__main__":
    main()
