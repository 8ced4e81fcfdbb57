"""Train one of RigNet's four networks on the feature cache (models/rignet/features.py).

    python -m models.rignet.train --net joint|bone|root|skin [--config key=value ...]

Keys are the fields of TrainConfig and of model.ModelConfig (widths); an unknown key is an error.
Resumes from <ckpt>/<net>/latest.pt automatically (the config stored there wins; --config may
override it, e.g. to lengthen the run), keeps best.pt (lowest validation loss), logs to
<ckpt>/<net>/train.log. One mesh per forward pass; `batch` meshes are accumulated per Adam step.

Losses (the paper's):
- joint: Chamfer distance between the displaced vertices q = v + d and the reference joints, plus
  BCE of the attention logits against the ray-fan mask; stage=meanshift adds the Chamfer distance
  of the points after a differentiable weighted mean-shift (learns the bandwidth h).
- bone: BCE over joint pairs against the reference adjacency, averaged over the hardest 30%.
- root: softmax cross-entropy over the joints.
- skin: cross-entropy between the predicted distribution over each vertex's 5 nearest bones and the
  reference weights on those bones.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import random
import time
from dataclasses import asdict, dataclass, fields
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as Fn

from .features import surface
from .model import ModelConfig, build, model_config
from .pose import random_pose

ROOT = Path(__file__).resolve().parents[2]
DATA = Path(os.environ.get("RIGNET_DATA", ROOT.parent / "shared" / "data" / "rignet-v1"))


@dataclass
class TrainConfig:
    net: str = "joint"
    stage: str = "pretrain"          # joint only: pretrain | meanshift
    cache: str = os.environ.get("RIGNET_CACHE", "/work/cache/rignet-v1")
    ckpt: str = os.environ.get("RIGNET_CKPT", "/work/cache/checkpoints")
    train_list: str = str(DATA / "train.txt")
    val_list: str = str(DATA / "val.txt")
    epochs: int = 40
    max_steps: int = 0               # 0: epochs decide; else stop after this many Adam steps
    batch: int = 4                   # meshes accumulated per Adam step
    lr: float = 1e-3
    min_lr_frac: float = 0.05        # cosine schedule ends at lr x this
    warmup_steps: int = 100
    weight_decay: float = 1e-4
    clip: float = 5.0                # gradient-norm clip (a rare huge mesh must not blow up Adam)
    aug_rot_deg: float = 5.0         # random rotation about y, uniform in +-this
    aug_scale: float = 0.05          # random scale, uniform in 1 +- this
    aug_mirror: float = 0.0          # probability of mirroring x -> -x (the frame's symmetry plane)
    aug_pose: float = 0.0            # joint: probability of a random pose by the reference skinning (pose.py)
    aug_pose_deg: float = 20.0       # ... each joint turned by up to this
    joint_jitter: float = 0.005      # bone/root: Gaussian noise on the joints (predicted ones are noisy)
    attn_weight: float = 1.0         # joint: weight of the attention BCE
    ms_weight: float = 2.0           # joint stage=meanshift: weight of the mean-shift Chamfer
    ms_iters: int = 15
    ms_step: float = 0.3
    ms_max_vertices: int = 2000      # the V x V kernel: larger meshes are subsampled for this loss
    ms_cover_weight: float = 0.0     # joint stage=meanshift: weight of the coverage term (joint_coverage)
    ms_cover_mass: float = 4.0       # the attention mass each reference joint should gather ...
    ms_cover_radius: float = 2.0     # ... within this x h (the shipped net: 1.0, docs/TRAINING.md session 8)
    h_lr_scale: float = 10.0         # joint stage=meanshift: the bandwidth's lr = lr x this (a
                                     # fine-tune lr alone would move log h by ~0.01 in a run)
    hard_fraction: float = 0.3       # bone: hard-example mining
    ckpt_every: int = 200            # Adam steps between latest.pt saves
    log_every: int = 25
    val_limit: int = 0               # 0: the whole validation list
    threads: int = 1
    device: str = "cpu"              # "cuda" on a GPU machine: the model and each sample move there
    seed: int = 0
    init: str = ""                   # a checkpoint to start from (e.g. joint pretrain -> meanshift)
    variants: str = ""               # comma-separated caches of coarser copies of the same ids
                                     # (features --vertex-fraction): each step draws one of an id's copies
    run: str = ""                    # checkpoint folder name under ckpt (default: the net's name)


def parse_overrides(pairs):
    """['lr=1e-4', 'conv=(16,32,64)'] -> (train overrides, model overrides); unknown keys fail."""
    tkeys = {f.name for f in fields(TrainConfig)} - {"net"}
    mkeys = {f.name for f in fields(ModelConfig)} - {"net"}
    train, model = {}, {}
    for pair in pairs:
        if "=" not in pair:
            raise ValueError(f"--config expects key=value, got {pair!r}")
        k, v = pair.split("=", 1)
        if k in tkeys:
            kind = type(getattr(TrainConfig(), k))
            train[k] = v if kind is str else (json.loads(v.lower()) if kind is bool else kind(v))
        elif k in mkeys:
            val = json.loads(v.replace("(", "[").replace(")", "]"))
            model[k] = tuple(val) if isinstance(val, list) else val
        else:
            raise ValueError(f"unknown config key {k!r}; train keys: {sorted(tkeys)}; "
                             f"model keys: {sorted(mkeys)}")
    return train, model


# ---- data -------------------------------------------------------------------------------------

def read_ids(path):
    return Path(path).read_text().split()


def load_sample(path: Path, net: str, surface_input: bool = True, cone: bool = False,
                pose_input: bool = False) -> dict:
    """One cached <id>.npz -> the tensors `net` needs; the joint and skin nets' "surface" (S) only
    with surface_input (a net trained with thickness=true), as it is computed here, not cached;
    with cone (model.cone) its 8 columns. pose_input (aug_pose): also the joint net's skinning,
    tree and faces, to pose the mesh and recompute S."""
    z = np.load(path)
    t = lambda a, dt=torch.float32: torch.from_numpy(np.ascontiguousarray(z[a])).to(dt)  # noqa: E731
    s = dict(one_ring=t("one_ring", torch.int32), geo=t("geo", torch.int32))
    if net == "skin":
        s.update(X=t("skin_x"), W=t("skin_w"))
        if surface_input:
            s["S"] = torch.from_numpy(surface(z["V"], z["F"], cone=cone))
        return s
    s.update(V=t("V"), J=t("J"))
    parents = z["parents"].astype(np.int64)
    if net == "joint":
        s["mask"] = t("attn_mask")
        if surface_input:
            s["S"] = torch.from_numpy(surface(z["V"], z["F"], cone=cone))
        if pose_input:
            s.update(skin_bones=z["skin_bones"].astype(np.int32), skin_w=t("skin_w"), parents=parents,
                     F=np.ascontiguousarray(z["F"]))
    elif net == "bone":
        A = torch.zeros(len(parents), len(parents))
        child = np.nonzero(parents >= 0)[0]
        A[child, parents[child]] = A[parents[child], child] = 1.0
        s.update(outside=t("outside"), A=A)
    elif net == "root":
        s["root"] = int(np.nonzero(parents < 0)[0][0])
    return s


class Split:
    """The cached samples of one id list; refresh() picks up files the cache build added since."""

    def __init__(self, cache, ids, net, limit=0, surface_input=True, cone=False, pose_input=False):
        self.cache, self.ids, self.net, self.limit, self.samples = Path(cache), ids, net, limit, {}
        self.surface_input, self.cone, self.pose_input = surface_input, cone, pose_input
        self.refresh()

    def refresh(self):
        for i in self.ids:
            if self.limit and len(self.samples) >= self.limit:
                break
            p = self.cache / f"{i}.npz"
            if i not in self.samples and p.exists():
                try:
                    self.samples[i] = load_sample(p, self.net, self.surface_input, self.cone, self.pose_input)
                except (OSError, ValueError, KeyError):  # a file being written: next epoch
                    pass
        return self


def rotation_y(deg):
    a = math.radians(deg)
    c, s = math.cos(a), math.sin(a)
    return torch.tensor([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def augment(s: dict, cfg: TrainConfig, rng: random.Random) -> dict:
    """A small random rotation about y and a scale jitter, applied to every coordinate alike; with
    aug_mirror, also a mirror x -> -x (a left-right swap: the rig of the mirrored character is the
    mirrored rig, and the normals mirror with it); with aug_pose, first a random pose (pose.py),
    the surface input recomputed on the posed mesh (the neighbour lists and the attention mask are
    kept: the pose bends the mesh, it barely stretches it)."""
    if cfg.aug_pose > 0 and "skin_bones" in s and rng.random() < cfg.aug_pose:
        s = dict(s)
        s["V"], s["J"] = random_pose(s["V"], s["J"], s["parents"], s["skin_bones"], s["skin_w"],
                                     cfg.aug_pose_deg, rng)
        if "S" in s:
            S = surface(s["V"].cpu().numpy(), s["F"], cone=s["S"].shape[1] > 4)
            s["S"] = torch.from_numpy(S).to(s["V"].device)
    R = rotation_y(rng.uniform(-cfg.aug_rot_deg, cfg.aug_rot_deg)).t()
    # Drawn only when asked for, so runs without it keep their random stream.
    if cfg.aug_mirror > 0 and rng.random() < cfg.aug_mirror:
        R = torch.diag(torch.tensor([-1.0, 1.0, 1.0])) @ R
    R = R.to(s["one_ring"].device)
    k = rng.uniform(1 - cfg.aug_scale, 1 + cfg.aug_scale)
    s = dict(s)
    if "X" in s:  # skin features: xyz, then per bone start xyz, end xyz, 1/D, is-leaf
        X = s["X"].clone()
        nb = (X.shape[1] - 3) // 8
        cols = [slice(0, 3)] + [slice(3 + 8 * b + o, 6 + 8 * b + o) for b in range(nb) for o in (0, 3)]
        for c in cols:
            X[:, c] = (X[:, c] @ R) * k
        X[:, 3 + 6::8] = X[:, 3 + 6::8] / k
        s["X"] = X
    else:
        s["V"] = (s["V"] @ R) * k
        s["J"] = (s["J"] @ R) * k
        if cfg.net in ("bone", "root") and cfg.joint_jitter > 0:
            s["J"] = s["J"] + cfg.joint_jitter * torch.randn_like(s["J"])
    if "S" in s:  # normals turn with the mesh, thickness scales; the cone's offset does both
        S = s["S"]
        cols = [S[:, :3] @ R, S[:, 3:4] * k]
        if S.shape[1] > 4:
            cols += [(S[:, 4:7] @ R) * k, S[:, 7:] * k]
        s["S"] = torch.cat(cols, dim=1)
    return s


# ---- losses -----------------------------------------------------------------------------------

def chamfer(P, Q):
    """Symmetric Chamfer distance (mean nearest distance both ways, summed)."""
    d = torch.cdist(P, Q)
    return d.min(1).values.mean() + d.min(0).values.mean()


def soft_mean_shift(q, w, h, iters, step):
    """Differentiable weighted mean-shift with RigNet's kernel max(1 - |x - q|^2 / h^2, 0):
    q #P x 3 points, w #P weights -> #P shifted points. A seed with no weighted point within h stays."""
    x = q
    for _ in range(iters):
        K = Fn.relu(1 - torch.cdist(x, q).square() / (h * h)) * w.unsqueeze(0)   # P x P
        s = K.sum(1, keepdim=True)
        m = torch.where(s > 1e-8, (K @ q) / s.clamp_min(1e-8), x)
        x = x + step * (m - x)
    return x


def joint_coverage(x, w, J, radius, mass, scale=1.0):
    """Mean over the reference joints J of relu(1 - m_j / mass), m_j = scale x sum_i w_i K(x_i, J_j),
    the attention mass of the shifted points x near the joint (the mean-shift kernel, this radius).

    Why: the Chamfer after mean-shift is satisfied by one stray point near a joint, but the
    clustering keeps only modes with enough density, so thin tips (leaves: 30% recall on val)
    vanish. This asks each joint for a cluster. scale: #points / #subsampled points."""
    K = Fn.relu(1 - torch.cdist(J, x).square() / (radius * radius))  # J x P
    m = scale * (K * w.unsqueeze(0)).sum(1)
    return Fn.relu(1 - m / mass).mean()


def loss_fn(model, s: dict, cfg: TrainConfig):
    """-> (loss, {name: float}) for one mesh."""
    if cfg.net == "joint":
        q, logits, h = model(s["V"], s["one_ring"], s["geo"], s.get("S"))
        l_disp = chamfer(q, s["J"])
        l_attn = Fn.binary_cross_entropy_with_logits(logits, s["mask"].float())
        loss = l_disp + cfg.attn_weight * l_attn
        out = {"disp": l_disp.item(), "attn": l_attn.item()}
        if cfg.stage == "meanshift":
            keep = torch.arange(len(q))
            if len(q) > cfg.ms_max_vertices:
                keep = torch.randperm(len(q))[: cfg.ms_max_vertices]
            w = torch.sigmoid(logits[keep])
            x = soft_mean_shift(q[keep], w, h, cfg.ms_iters, cfg.ms_step)
            l_ms = chamfer(x, s["J"])
            # h detached: a wider kernel always gathers more mass, so this term would only grow h.
            l_cover = joint_coverage(x, w, s["J"], cfg.ms_cover_radius * h.detach(), cfg.ms_cover_mass,
                                     len(q) / len(keep))
            loss = loss + cfg.ms_weight * l_ms + cfg.ms_cover_weight * l_cover
            out.update(ms=l_ms.item(), cover=l_cover.item(), h=h.item())
        return loss, out
    if cfg.net == "bone":
        logits = model(s["V"], s["one_ring"], s["geo"], s["J"], s["outside"])
        iu = torch.triu_indices(len(logits), len(logits), 1)
        l = Fn.binary_cross_entropy_with_logits(logits[iu[0], iu[1]], s["A"][iu[0], iu[1]],
                                                reduction="none")
        k = max(1, int(math.ceil(cfg.hard_fraction * len(l))))
        loss = l.topk(k).values.mean()
        return loss, {"bce": l.mean().item()}
    if cfg.net == "root":
        logits = model(s["V"], s["one_ring"], s["geo"], s["J"])
        target = torch.tensor([s["root"]], device=logits.device)
        loss = Fn.cross_entropy(logits.unsqueeze(0), target)
        return loss, {"acc": float(logits.argmax().item() == s["root"])}
    logits = model(s["X"], s["one_ring"], s["geo"], s.get("S"))
    loss = -(s["W"] * Fn.log_softmax(logits, dim=1)).sum(1).mean()
    return loss, {"top1": (logits.argmax(1) == s["W"].argmax(1)).float().mean().item()}


def on(s: dict, device: str) -> dict:
    """A sample's tensors on device (the splits stay in host memory)."""
    return s if device == "cpu" else {k: v.to(device) if torch.is_tensor(v) else v for k, v in s.items()}


@torch.no_grad()
def evaluate(model, split: Split, cfg: TrainConfig):
    model.eval()
    tot, parts, n = 0.0, {}, 0
    for s in split.samples.values():
        loss, out = loss_fn(model, on(s, cfg.device), cfg)
        tot += loss.item()
        for k, v in out.items():
            parts[k] = parts.get(k, 0.0) + v
        n += 1
    model.train()
    return tot / max(n, 1), {k: v / max(n, 1) for k, v in parts.items()}


# ---- checkpoints ------------------------------------------------------------------------------

def save(path: Path, **state):
    tmp = path.with_suffix(".tmp")
    torch.save(state, tmp)
    os.replace(tmp, path)


def widen_inputs(init: dict, target: dict) -> list:
    """Let a checkpoint start a network with more input columns (skin_derived=true, thickness=true):
    a 2-d weight whose input axis grew gets zero columns, so the network starts as the same function
    and learns to use the new inputs. The new columns go right after the old network input, whose
    width is the smallest grown input axis (a first layer sees only it; a later layer that also
    takes the raw input, like JointNet's heads, sees it first). Edits init in place; -> the keys."""
    grown = [k for k, w in init.items() if k in target and w.dim() == 2 and target[k].dim() == 2
             and w.shape[0] == target[k].shape[0] and w.shape[1] < target[k].shape[1]]
    if grown:
        at = min(init[k].shape[1] for k in grown)
        for k in grown:
            w = init[k]
            zeros = w.new_zeros(w.shape[0], target[k].shape[1] - w.shape[1])
            init[k] = torch.cat([w[:, :at], zeros, w[:, at:]], dim=1)
    return grown


def config_dict(cfg: TrainConfig, mcfg: ModelConfig):
    d = asdict(cfg)
    d["model"] = asdict(mcfg)
    return d


def lr_at(step, total, cfg: TrainConfig):
    if step < cfg.warmup_steps:
        return cfg.lr * (step + 1) / cfg.warmup_steps
    p = min(1.0, (step - cfg.warmup_steps) / max(1, total - cfg.warmup_steps))
    return cfg.lr * (cfg.min_lr_frac + (1 - cfg.min_lr_frac) * 0.5 * (1 + math.cos(math.pi * p)))


# ---- the loop ---------------------------------------------------------------------------------

def train(net: str, overrides=(), log=print):
    t_over, m_over = parse_overrides(overrides)
    cfg = TrainConfig(net=net, **t_over)
    out_dir = Path(cfg.ckpt) / (cfg.run or net)
    out_dir.mkdir(parents=True, exist_ok=True)
    latest = out_dir / "latest.pt"
    state = torch.load(latest, weights_only=False, map_location="cpu") if latest.exists() else None
    if state is not None:  # resume: the stored config, with this call's overrides on top
        stored = dict(state["config"])
        mstored = stored.pop("model")
        mstored.pop("net", None)
        cfg = TrainConfig(**{**stored, **t_over})
        mcfg = model_config(net, **{**mstored, **m_over})
    else:
        mcfg = model_config(net, **m_over)
    torch.set_num_threads(cfg.threads)
    # Trained weights drive activations and gradients into subnormal floats, which x86 handles
    # in microcode: measured 679 -> 102 ms per joint-net step with flush-to-zero (/tmp bench, 12 meshes).
    torch.set_flush_denormal(True)
    torch.manual_seed(cfg.seed)
    logf = open(out_dir / "train.log", "a")

    def say(msg):
        line = f"{time.strftime('%Y-%m-%d %H:%M:%S')} {msg}"
        logf.write(line + "\n")
        logf.flush()
        log(line)

    model = build(mcfg).to(cfg.device)
    groups = [{"params": list(model.parameters())}]
    if net == "joint" and cfg.stage == "meanshift":  # only here: pretrain checkpoints keep one group
        h = model.log_bandwidth
        groups = [{"params": [p for p in model.parameters() if p is not h]},
                  {"params": [h], "lr_scale": cfg.h_lr_scale, "weight_decay": 0.0}]
    opt = torch.optim.Adam(groups, lr=cfg.lr, weight_decay=cfg.weight_decay)
    step, epoch, pos, order, best = 0, 0, 0, None, float("inf")
    if state is not None:
        model.load_state_dict(state["model"])
        opt.load_state_dict(state["opt"])
        step, epoch, pos, order, best = (state["step"], state["epoch"], state["pos"], state["order"],
                                         state["best"])
        say(f"resumed {latest} at step {step}, epoch {epoch}, position {pos}")
    elif cfg.init:
        init = torch.load(cfg.init, weights_only=False, map_location="cpu")
        target = model.state_dict()
        grown = widen_inputs(init["model"], target)
        # Layers the new config reshapes otherwise (skin_per_bone's head) start afresh.
        fresh = [k for k, w in init["model"].items() if k in target and w.shape != target[k].shape]
        for k in fresh:
            del init["model"][k]
        missing = model.load_state_dict(init["model"], strict=False)
        say(f"initialised from {cfg.init} ({missing}; inputs widened: {grown}; fresh: {fresh})")
    say(f"config {json.dumps(config_dict(cfg, mcfg))}")
    say(f"parameters {sum(p.numel() for p in model.parameters())}")

    surf = dict(surface_input=mcfg.thickness, cone=mcfg.cone)
    posed = dict(surf, pose_input=cfg.aug_pose > 0 and net == "joint")
    train_split = Split(cfg.cache, read_ids(cfg.train_list), net, **posed)
    variant_splits = [Split(d, train_split.ids, net, **posed) for d in cfg.variants.split(",") if d]
    val_split = Split(cfg.cache, read_ids(cfg.val_list), net, cfg.val_limit, **surf)
    if not train_split.samples:
        raise SystemExit(f"train: no cached samples of {cfg.train_list} in {cfg.cache}")
    rng = random.Random(cfg.seed * 1000003 + step)
    full_size = len(train_split.ids)
    total = cfg.max_steps or cfg.epochs * math.ceil(full_size / cfg.batch)
    model.train()

    def checkpoint(path, val=None):
        save(path, model=model.state_dict(), opt=opt.state_dict(), step=step, epoch=epoch, pos=pos,
             order=order, best=best, config=config_dict(cfg, mcfg), val_loss=val)

    t_log, acc, n_acc, done = time.perf_counter(), {}, 0, False
    while epoch < cfg.epochs and not done:
        if order is None:
            for split in (train_split, val_split, *variant_splits):
                split.refresh()
            order = sorted(train_split.samples)
            random.Random(cfg.seed * 7919 + epoch).shuffle(order)
            pos = 0
            say(f"epoch {epoch}: {len(order)} train / {len(val_split.samples)} val samples")
        while pos < len(order):
            batch = order[pos: pos + cfg.batch]
            for g in opt.param_groups:
                g["lr"] = lr_at(step, total, cfg) * g.get("lr_scale", 1.0)
            opt.zero_grad(set_to_none=True)
            for mid in batch:
                copies = [train_split.samples[mid]] + [v.samples[mid] for v in variant_splits if mid in v.samples]
                # One copy: no draw, so a run without variants keeps its random stream.
                sample = copies[rng.randrange(len(copies))] if len(copies) > 1 else copies[0]
                loss, parts = loss_fn(model, augment(on(sample, cfg.device), cfg, rng), cfg)
                (loss / len(batch)).backward()
                for k, v in {"loss": loss.item(), **parts}.items():
                    acc[k] = acc.get(k, 0.0) + v
                n_acc += 1
            torch.nn.utils.clip_grad_norm_(model.parameters(), cfg.clip)
            opt.step()
            step += 1
            pos += len(batch)
            if step % cfg.log_every == 0:
                dt = (time.perf_counter() - t_log) / n_acc * 1000
                say(f"step {step} epoch {epoch} lr {opt.param_groups[0]['lr']:.2e} "
                    + " ".join(f"{k} {v / n_acc:.4f}" for k, v in acc.items())
                    + f" | {dt:.0f} ms/mesh")
                t_log, acc, n_acc = time.perf_counter(), {}, 0
            if step % cfg.ckpt_every == 0:
                checkpoint(latest)
            if cfg.max_steps and step >= cfg.max_steps:
                done = True
                break
        val, parts = evaluate(model, val_split, cfg)
        say(f"val epoch {epoch} step {step} loss {val:.4f} "
            + " ".join(f"{k} {v:.4f}" for k, v in parts.items()))
        if val < best:
            best = val
            checkpoint(out_dir / "best.pt", val)
        if done and pos < len(order):  # stopped mid-epoch by max_steps: scored, but not a whole epoch
            break
        epoch, order = epoch + 1, None
        checkpoint(latest, val)
    checkpoint(latest)
    say(f"finished at step {step}, epoch {epoch}, best val {best:.4f}")
    logf.close()
    return model, cfg, mcfg


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--net", required=True, choices=["joint", "bone", "root", "skin"])
    ap.add_argument("--config", nargs="*", default=[], metavar="KEY=VALUE")
    a = ap.parse_args(argv)
    train(a.net, a.config)


if __name__ == "__main__":
    main()
