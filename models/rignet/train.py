"""Train one of RigNet's four networks on the feature cache (models/rignet/features.py).

    python -m models.rignet.train models/recipes/joint.py [--config key=value ...]   # a shipped recipe
    python -m models.rignet.train --net joint|bone|root|skin [--config key=value ...] # one ad hoc run

A recipe (models/recipes/<net>.py) names its network and its stages, each a dict of overrides on
TrainConfig's defaults; the stages run in order, each from where the last left it (`init` names an
earlier stage's run). --config keys go on top of every stage (e.g. device=cuda). Keys are the fields
of TrainConfig and of model.ModelConfig (widths); an unknown key is an error.

Each run resumes from <ckpt>/<run>/latest.pt automatically (the config stored there wins; --config
may override it), keeps best.pt (lowest validation loss) and logs to <ckpt>/<run>/train.log; a
finished run returns at once. `max_minutes` ends a run early at a checkpoint (a slice of a long run
on a lent machine): the same command continues it. One mesh per forward pass; `batch` meshes are
accumulated per Adam step.

Losses (the paper's):
- joint: Chamfer distance between the displaced vertices q = v + d and the reference joints, plus
  BCE of the attention logits against the ray-fan mask; stage=meanshift adds the Chamfer distance
  of the points after a differentiable weighted mean-shift (learns the bandwidth h) and asks each
  reference joint for a cluster (joint_coverage).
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

from .features import DATA, surface
from .model import ModelConfig, build, model_config

ROOT = Path(__file__).resolve().parents[2]


@dataclass
class TrainConfig:
    """The defaults are what the shipped networks were trained with; a recipe states the rest."""
    net: str = "joint"
    stage: str = "pretrain"          # joint only: pretrain | meanshift
    cache: str = os.environ.get("RIGNET_CACHE", "/work/cache/rignet-v1")
    ckpt: str = os.environ.get("RIGNET_CKPT", "/work/cache/checkpoints")
    train_list: str = str(DATA / "train.txt")
    val_list: str = str(DATA / "val.txt")
    epochs: int = 40
    max_steps: int = 0               # 0: epochs decide; else stop after this many Adam steps
    max_minutes: float = 0.0         # 0: no limit; else checkpoint and return after about this long
    batch: int = 4                   # meshes accumulated per Adam step
    lr: float = 1e-3
    min_lr_frac: float = 0.05        # cosine schedule ends at lr x this
    warmup_steps: int = 100
    weight_decay: float = 1e-4
    clip: float = 5.0                # gradient-norm clip (a rare huge mesh must not blow up Adam)
    aug_rot_deg: float = 5.0         # random rotation about y, uniform in +-this
    aug_scale: float = 0.05          # random scale, uniform in 1 +- this
    joint_jitter: float = 0.005      # bone/root: Gaussian noise on the joints (predicted ones are noisy)
    attn_weight: float = 1.0         # joint: weight of the attention BCE
    ms_weight: float = 2.0           # joint stage=meanshift: weight of the mean-shift Chamfer
    ms_iters: int = 10
    ms_step: float = 0.3
    ms_max_vertices: int = 1000      # the V x V kernel: larger meshes are subsampled for this loss
    ms_cover_weight: float = 0.2     # joint stage=meanshift: weight of the coverage term (joint_coverage)
    ms_cover_mass: float = 4.0       # the attention mass each reference joint should gather ...
    ms_cover_radius: float = 1.0     # ... within this x h
    h_lr_scale: float = 10.0         # joint stage=meanshift: the bandwidth's lr = lr x this (a
                                     # fine-tune lr alone would move log h by ~0.01 in a run)
    hard_fraction: float = 0.3       # bone: hard-example mining
    ckpt_every: int = 200            # Adam steps between latest.pt saves
    log_every: int = 25
    val_limit: int = 0               # 0: the whole validation list
    threads: int = 1
    device: str = "cpu"              # "cuda" on a GPU machine: the model and each sample move there
    seed: int = 0
    init: str = ""                   # start from: a checkpoint (.pt), a shipped network (.onnx), or
                                     # the name of an earlier run under ckpt (its best.pt)
    run: str = ""                    # checkpoint folder name under ckpt (default: the net's name)
    recipe: str = ""                 # the recipe file this run belongs to (set by the recipe runner)


def parse_overrides(pairs):
    """['lr=1e-4', 'conv=(16,32,64)'] -> (train overrides, model overrides); unknown keys fail.
    Values may also be given already typed (a recipe's dict)."""
    tkeys = {f.name for f in fields(TrainConfig)} - {"net"}
    mkeys = {f.name for f in fields(ModelConfig)} - {"net"}
    train, model = {}, {}
    items = pairs.items() if isinstance(pairs, dict) else (_split_pair(p) for p in pairs)
    for k, v in items:
        if k in tkeys:
            kind = type(getattr(TrainConfig(), k))
            if isinstance(v, str):
                v = v if kind is str else (json.loads(v.lower()) if kind is bool else kind(v))
            train[k] = kind(v)
        elif k in mkeys:
            if isinstance(v, str):
                v = json.loads(v.replace("(", "[").replace(")", "]"))
            model[k] = tuple(v) if isinstance(v, (list, tuple)) else v
        else:
            raise ValueError(f"unknown config key {k!r}; train keys: {sorted(tkeys)}; "
                             f"model keys: {sorted(mkeys)}")
    return train, model


def _split_pair(pair):
    if "=" not in pair:
        raise ValueError(f"--config expects key=value, got {pair!r}")
    return pair.split("=", 1)


# ---- data -------------------------------------------------------------------------------------

def read_ids(path):
    return Path(path).read_text().split()


def load_sample(path: Path, net: str) -> dict:
    """One cached <id>.npz -> the tensors `net` needs. The joint net's "surface" input (S) is
    computed here from the cached mesh, as the app computes it from the user's (milliseconds)."""
    z = np.load(path)
    t = lambda a, dt=torch.float32: torch.from_numpy(np.ascontiguousarray(z[a])).to(dt)  # noqa: E731
    s = dict(one_ring=t("one_ring", torch.int32), geo=t("geo", torch.int32))
    if net == "skin":
        s.update(X=t("skin_x"), W=t("skin_w"))
        return s
    s.update(V=t("V"), J=t("J"))
    parents = z["parents"].astype(np.int64)
    if net == "joint":
        s["mask"] = t("attn_mask")
        s["S"] = torch.from_numpy(surface(z["V"], z["F"]))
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

    def __init__(self, cache, ids, net, limit=0):
        self.cache, self.ids, self.net, self.limit, self.samples = Path(cache), ids, net, limit, {}
        self.refresh()

    def refresh(self):
        for i in self.ids:
            if self.limit and len(self.samples) >= self.limit:
                break
            p = self.cache / f"{i}.npz"
            if i not in self.samples and p.exists():
                try:
                    self.samples[i] = load_sample(p, self.net)
                except (OSError, ValueError, KeyError):  # a file being written: next epoch
                    pass
        return self


def rotation_y(deg):
    a = math.radians(deg)
    c, s = math.cos(a), math.sin(a)
    return torch.tensor([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def augment(s: dict, cfg: TrainConfig, rng: random.Random) -> dict:
    """A small random rotation about y and a scale jitter, applied to every coordinate alike."""
    R = rotation_y(rng.uniform(-cfg.aug_rot_deg, cfg.aug_rot_deg)).t().to(s["one_ring"].device)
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
        return s
    s["V"] = (s["V"] @ R) * k
    s["J"] = (s["J"] @ R) * k
    if cfg.net in ("bone", "root") and cfg.joint_jitter > 0:
        s["J"] = s["J"] + cfg.joint_jitter * torch.randn_like(s["J"])
    if "S" in s:  # normals turn with the mesh, thickness scales
        s["S"] = torch.cat([s["S"][:, :3] @ R, s["S"][:, 3:4] * k], dim=1)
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
        q, logits, h = model(s["V"], s["one_ring"], s["geo"], s["S"])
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
    logits = model(s["X"], s["one_ring"], s["geo"])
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


def onnx_state_dict(path: Path) -> dict:
    """A shipped network's weights read back from its .onnx: export keeps every initializer under
    its PyTorch parameter name (no constant folding), so they load into the same model."""
    import onnx
    from onnx import numpy_helper

    m = onnx.load(str(path))
    return {t.name.removeprefix("net."): torch.from_numpy(numpy_helper.to_array(t).copy())
            for t in m.graph.initializer}


def initial_weights(init: str, ckpt: str) -> dict:
    """TrainConfig.init -> a state dict: a .pt checkpoint, an .onnx network, or a run's best.pt."""
    p = Path(init)
    if p.suffix == ".onnx":
        return onnx_state_dict(p)
    if p.suffix != ".pt":
        p = Path(ckpt) / init / "best.pt"
    return torch.load(p, weights_only=False, map_location="cpu")["model"]


def git_commit() -> str:
    """HEAD of the repository, with "+changes" when the working tree differs from it."""
    import subprocess

    try:
        head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=ROOT, capture_output=True, text=True,
                              check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--", "models"], cwd=ROOT,
                               capture_output=True, text=True, check=True).stdout.strip()
        return head + ("+changes" if dirty else "")
    except (subprocess.CalledProcessError, FileNotFoundError):
        return "unknown"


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

class Run:
    """One training run's state: config, model, optimiser, position in the schedule, its log."""

    def __init__(self, net: str, overrides=(), log=print):
        t_over, m_over = parse_overrides(overrides)
        cfg = TrainConfig(net=net, **t_over)
        self.dir = Path(cfg.ckpt) / (cfg.run or net)
        self.dir.mkdir(parents=True, exist_ok=True)
        self.latest = self.dir / "latest.pt"
        state = torch.load(self.latest, weights_only=False, map_location="cpu") if self.latest.exists() else None
        if state is not None:  # resume: the stored config, with this call's overrides on top
            stored = dict(state["config"])
            mstored = stored.pop("model")
            mstored.pop("net", None)
            stored.pop("max_minutes", None)  # a slice's length belongs to the call that asked for it
            cfg = TrainConfig(**{**stored, **t_over})
            mcfg = model_config(net, **{**mstored, **m_over})
        else:
            mcfg = model_config(net, **m_over)
        self.cfg, self.mcfg, self._log = cfg, mcfg, log
        torch.set_num_threads(cfg.threads)
        # Trained weights drive gradients into subnormal floats, which x86 handles in microcode:
        # measured 679 -> 102 ms per joint-net step with flush-to-zero.
        torch.set_flush_denormal(True)
        torch.manual_seed(cfg.seed)
        self.logf = open(self.dir / "train.log", "a")
        self.model = build(mcfg).to(cfg.device)
        self.opt = self._optimiser()
        self.step, self.epoch, self.pos, self.order, self.best = 0, 0, 0, None, float("inf")
        # The code that trains the run: the commit it started at (a resumed run keeps its own).
        self.commit = (state or {}).get("commit") or git_commit()
        # The feature settings of the cache it trains on: export writes them for the app.
        self.features = (state or {}).get("features")
        if state is not None:
            self.model.load_state_dict(state["model"])
            self.opt.load_state_dict(state["opt"])
            self.step, self.epoch, self.pos, self.order, self.best = (
                state["step"], state["epoch"], state["pos"], state["order"], state["best"])
            self.say(f"resumed {self.latest} at step {self.step}, epoch {self.epoch}, position {self.pos}")
        elif cfg.init:
            self.model.load_state_dict(initial_weights(cfg.init, cfg.ckpt))
            self.say(f"initialised from {cfg.init}")
        self.say(f"config {json.dumps(config_dict(cfg, mcfg))}")
        self.say(f"parameters {sum(p.numel() for p in self.model.parameters())}")

    def say(self, msg):
        line = f"{time.strftime('%Y-%m-%d %H:%M:%S')} {msg}"
        self.logf.write(line + "\n")
        self.logf.flush()
        self._log(line)

    def _optimiser(self):
        groups = [{"params": list(self.model.parameters())}]
        if self.cfg.net == "joint" and self.cfg.stage == "meanshift":
            h = self.model.log_bandwidth
            groups = [{"params": [p for p in self.model.parameters() if p is not h]},
                      {"params": [h], "lr_scale": self.cfg.h_lr_scale, "weight_decay": 0.0}]
        return torch.optim.Adam(groups, lr=self.cfg.lr, weight_decay=self.cfg.weight_decay)

    def checkpoint(self, path, val=None):
        save(path, model=self.model.state_dict(), opt=self.opt.state_dict(), step=self.step,
             epoch=self.epoch, pos=self.pos, order=self.order, best=self.best,
             config=config_dict(self.cfg, self.mcfg), val_loss=val, commit=self.commit,
             features=self.features)

    def adam_step(self, batch, samples, rng, total, acc):
        """One Adam step over the meshes `batch` (ids into samples); adds the losses to acc."""
        for g in self.opt.param_groups:
            g["lr"] = lr_at(self.step, total, self.cfg) * g.get("lr_scale", 1.0)
        self.opt.zero_grad(set_to_none=True)
        for mid in batch:
            loss, parts = loss_fn(self.model, augment(on(samples[mid], self.cfg.device), self.cfg, rng), self.cfg)
            (loss / len(batch)).backward()
            for k, v in {"loss": loss.item(), **parts}.items():
                acc[k] = acc.get(k, 0.0) + v
            acc["_n"] = acc.get("_n", 0) + 1
        torch.nn.utils.clip_grad_norm_(self.model.parameters(), self.cfg.clip)
        self.opt.step()
        self.step += 1
        self.pos += len(batch)

    def end_epoch(self, val_split):
        val, parts = evaluate(self.model, val_split, self.cfg)
        self.say(f"val epoch {self.epoch} step {self.step} loss {val:.4f} "
                 + " ".join(f"{k} {v:.4f}" for k, v in parts.items()))
        if val < self.best:
            self.best = val
            self.checkpoint(self.dir / "best.pt", val)
        return val

    def finished(self):
        cfg = self.cfg
        return self.epoch >= cfg.epochs or bool(cfg.max_steps and self.step >= cfg.max_steps)

    def train(self):
        """Train to the end of the schedule, or until max_minutes; -> whether the run is finished."""
        cfg, t0 = self.cfg, time.perf_counter()
        if self.finished():
            self.say(f"already finished at step {self.step}, epoch {self.epoch}")
            return True
        train_split = Split(cfg.cache, read_ids(cfg.train_list), cfg.net)
        val_split = Split(cfg.cache, read_ids(cfg.val_list), cfg.net, cfg.val_limit)
        if not train_split.samples:
            raise SystemExit(f"train: no cached samples of {cfg.train_list} in {cfg.cache}")
        first = Path(cfg.cache) / f"{min(train_split.samples)}.npz"
        self.features = self.features or json.loads(str(np.load(first)["config"]))
        rng = random.Random(cfg.seed * 1000003 + self.step)
        total = cfg.max_steps or cfg.epochs * math.ceil(len(train_split.ids) / cfg.batch)
        self.model.train()
        t_log, acc = time.perf_counter(), {}
        while not self.finished():
            if self.order is None:
                for split in (train_split, val_split):
                    split.refresh()
                self.order = sorted(train_split.samples)
                random.Random(cfg.seed * 7919 + self.epoch).shuffle(self.order)
                self.pos = 0
                self.say(f"epoch {self.epoch}: {len(self.order)} train / {len(val_split.samples)} val samples")
            while self.pos < len(self.order) and not self.finished():
                self.adam_step(self.order[self.pos: self.pos + cfg.batch], train_split.samples, rng, total, acc)
                if self.step % cfg.log_every == 0:
                    n = acc.pop("_n")
                    dt = (time.perf_counter() - t_log) / n * 1000
                    self.say(f"step {self.step} epoch {self.epoch} lr {self.opt.param_groups[0]['lr']:.2e} "
                             + " ".join(f"{k} {v / n:.4f}" for k, v in acc.items()) + f" | {dt:.0f} ms/mesh")
                    t_log, acc = time.perf_counter(), {}
                if self.step % cfg.ckpt_every == 0:
                    self.checkpoint(self.latest)
                if cfg.max_minutes and not self.finished() and time.perf_counter() - t0 > 60 * cfg.max_minutes:
                    self.checkpoint(self.latest)
                    self.say(f"paused after {cfg.max_minutes:g} minutes at step {self.step}, epoch "
                             f"{self.epoch}, position {self.pos}: run the same command to continue")
                    return False
            val = self.end_epoch(val_split)
            if self.pos >= len(self.order):
                self.epoch, self.order = self.epoch + 1, None
            self.checkpoint(self.latest, val)
        self.say(f"finished at step {self.step}, epoch {self.epoch}, best val {self.best:.4f}")
        return True


def train(net: str, overrides=(), log=print):
    """One run (see Run): -> (model, TrainConfig, ModelConfig, finished)."""
    run = Run(net, overrides, log)
    try:
        done = run.train()
    finally:
        run.logf.close()
    return run.model, run.cfg, run.mcfg, done


# ---- recipes ----------------------------------------------------------------------------------

def read_recipe(path) -> tuple[str, list[dict]]:
    """A recipe file -> (net, stages). The file is Python that assigns `net` and `stages`, a list
    of override dicts; each stage's run defaults to the net's name with its index appended
    (the last stage: the net's name, the run export reads)."""
    scope: dict = {}
    exec(compile(Path(path).read_text(), str(path), "exec"), scope)
    net, stages = scope["net"], [dict(s) for s in scope["stages"]]
    full = Path(path).resolve()
    recipe = str(full.relative_to(ROOT)) if full.is_relative_to(ROOT) else str(path)
    for i, st in enumerate(stages):
        st.setdefault("run", net if i == len(stages) - 1 else f"{net}-stage{i}")
        st["recipe"] = recipe
    return net, stages


def train_recipe(path, overrides=(), log=print) -> bool:
    """Run a recipe's stages in order (each resumable; a finished stage returns at once);
    -> whether every stage is finished (False: paused by max_minutes)."""
    net, stages = read_recipe(path)
    extra = dict(_split_pair(p) for p in overrides)
    budget, t0 = float(extra.get("max_minutes", 0)), time.perf_counter()
    for st in stages:
        if budget:  # one budget for the whole call, not one per stage
            left = budget - (time.perf_counter() - t0) / 60
            if left <= 0:
                return False
            extra["max_minutes"] = str(left)
        _, _, _, done = train(net, {**st, **extra}, log)
        if not done:
            return False
    return True


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("recipe", nargs="?", help="a recipe file (models/recipes/<net>.py)")
    ap.add_argument("--net", choices=["joint", "bone", "root", "skin"], help="an ad hoc run of one net")
    ap.add_argument("--config", nargs="*", default=[], metavar="KEY=VALUE")
    a = ap.parse_args(argv)
    if bool(a.recipe) == bool(a.net):
        ap.error("give a recipe file or --net, not both")
    if a.recipe:
        raise SystemExit(0 if train_recipe(a.recipe, a.config) else 3)
    _, _, _, done = train(a.net, a.config)
    raise SystemExit(0 if done else 3)


if __name__ == "__main__":
    main()
