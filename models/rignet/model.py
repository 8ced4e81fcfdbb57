"""RigNet's four networks (Xu et al., SIGGRAPH 2020), sized for training on two CPU cores.

One mesh per forward pass: V is #V x 3 (normalised: longest side 1, feet at y=0, centred on x, z),
one_ring is #V x K1 and geo is #V x K2 int32 neighbour indices padded with the vertex itself (from the
geometry core's rn_one_ring and rn_geodesic_neighbors), so message passing is a gather followed by a
max over the fixed-width neighbour axis. That exports to plain ONNX (Gather, ReduceMax) and runs in
onnxruntime-web with dynamic vertex and joint counts.

What differs from the paper, and why (docs/TRAINING.md has the measurements):
- Widths are scaled down from the paper's (64/256/512 ...) to what trains in hours on 2 cores.
- LayerNorm instead of BatchNorm: a batch here is one mesh, so BatchNorm would normalise with
  per-mesh statistics in training but running averages at inference, and the global branch (one
  pooled vector per mesh) cannot be batch-normalised at all. LayerNorm acts per vertex, identically
  in training and in the browser.
- The first edge layer W [x_v, x_u - x_v] is computed as A x_v + B x_u (the same function family,
  A = W1 - W2, B = W2) on vertices before the gather: K times fewer multiply-adds.
- JointNet shares one trunk between the displacement and attention heads (the paper trains two).
- JointNet also takes each vertex's outward normal and inward thickness (the "surface" input): its
  neighbourhoods are local, and the skeleton lies halfway through the shape.
- SkinNet adds bone-relative features and how its k bones meet each other, computed in the network
  from its 43 inputs, and scores each candidate bone with one shared head (the paper: one head,
  5 logits).
"""
from __future__ import annotations

from dataclasses import dataclass, field, fields

import torch
import torch.nn as nn
import torch.nn.functional as Fn


@dataclass
class ModelConfig:
    net: str = "joint"              # joint | bone | root | skin
    conv: tuple = (32, 64, 128)     # GMEdgeConv widths: trunk / shape encoder; SkinNet: (conv1, conv2)
    glob: int = 256                 # global feature width (max-pooled)
    head: tuple = (256, 64)         # per-vertex (or per-pair / per-joint) head MLP
    code: int = 64                  # BoneNet / RootNet: width of the skeleton code g_s and shape code g_t
    pair: tuple = (32, 64, 128)     # BoneNet: pair-feature MLP widths
    skin_in: tuple = (64, 64)       # SkinNet: per-vertex MLP on the 43 input features
    skin_k: int = 5                 # SkinNet: bones per vertex
    dropout: float = 0.1
    bandwidth: float = 0.04         # JointNet: initial mean-shift bandwidth h (learnable)

    def __post_init__(self):
        for f in ("conv", "head", "pair", "skin_in"):
            setattr(self, f, tuple(int(x) for x in getattr(self, f)))


def mlp(widths, last_act=True):
    """Linear -> ReLU -> LayerNorm for each consecutive pair of widths."""
    layers = []
    for i, (a, b) in enumerate(zip(widths[:-1], widths[1:])):
        layers.append(nn.Linear(a, b))
        if last_act or i < len(widths) - 2:
            layers += [nn.ReLU(), nn.LayerNorm(b)]
    return nn.Sequential(*layers)


def gather(x, idx):
    """x: #V x C, idx: #V x K (int32 or int64) -> #V x K x C."""
    V, K = idx.shape
    return x.index_select(0, idx.reshape(-1)).reshape(V, K, x.shape[1])


class EdgeMax(nn.Module):
    """max over neighbours u of MLP([x_v, x_u - x_v]) with the MLP [2*in, h, h]."""

    def __init__(self, cin, h):
        super().__init__()
        self.self_lin = nn.Linear(cin, h)              # (W1 - W2) x_v + bias
        self.nbr_lin = nn.Linear(cin, h, bias=False)   # W2 x_u
        self.norm1 = nn.LayerNorm(h)
        self.lin2 = nn.Linear(h, h)

    def forward(self, x, idx):
        a = self.self_lin(x)                               # V x h
        b = gather(self.nbr_lin(x), idx)                   # V x K x h
        e = self.norm1(Fn.relu(a.unsqueeze(1) + b))        # V x K x h
        e = Fn.relu(self.lin2(e))                          # V x K x h
        return e.amax(dim=1)                               # V x h


class GMEdgeConv(nn.Module):
    """x'_v = MLP(concat(max over one-ring, max over geodesic ball)), each with its own edge MLP."""

    def __init__(self, cin, cout):
        super().__init__()
        self.ring = EdgeMax(cin, cout // 2)
        self.geo = EdgeMax(cin, cout // 2)
        self.fuse = mlp([2 * (cout // 2), cout])

    def forward(self, x, one_ring, geo):
        return self.fuse(torch.cat([self.ring(x, one_ring), self.geo(x, geo)], dim=1))  # V x cout


class GMEdgeNet(nn.Module):
    """GMEdgeConv stack; per-vertex features concatenated with one max-pooled global feature.
    forward -> (per-vertex #V x out_dim, global glob)."""

    def __init__(self, cin, conv, glob):
        super().__init__()
        widths = (cin,) + tuple(conv)
        self.convs = nn.ModuleList(GMEdgeConv(a, b) for a, b in zip(widths[:-1], widths[1:]))
        self.glob = mlp([sum(conv), glob])
        self.out_dim = cin + sum(conv) + glob

    def forward(self, x, one_ring, geo):
        feats, h = [], x
        for conv in self.convs:
            h = conv(h, one_ring, geo)
            feats.append(h)
        local = torch.cat(feats, dim=1)                     # V x sum(conv)
        g = self.glob(local).amax(dim=0)                    # glob
        per_vertex = torch.cat([x, local, g.expand(x.shape[0], -1)], dim=1)
        return per_vertex, g


SURFACE_WIDTH = 4  # JointNet's "surface" input per vertex: outward normal xyz, inward thickness


class JointNet(nn.Module):
    """Vertices and their surface input -> displaced points q = v + d (tanh-bounded) and attention
    logits, one trunk."""

    def __init__(self, cfg: ModelConfig):
        super().__init__()
        self.trunk = GMEdgeNet(3 + SURFACE_WIDTH, cfg.conv, cfg.glob)
        self.disp = nn.Sequential(mlp((self.trunk.out_dim,) + cfg.head), nn.Dropout(cfg.dropout),
                                  nn.Linear(cfg.head[-1], 3))
        self.attn = nn.Sequential(mlp((self.trunk.out_dim,) + cfg.head), nn.Dropout(cfg.dropout),
                                  nn.Linear(cfg.head[-1], 1))
        # Mean-shift bandwidth, stored as its log so it stays positive when learnt in the fine-tune.
        self.log_bandwidth = nn.Parameter(torch.tensor(float(cfg.bandwidth)).log())

    def forward(self, V, one_ring, geo, surface):
        z, _ = self.trunk(torch.cat([V, surface], dim=1), one_ring, geo)                 # V x D
        q = V + torch.tanh(self.disp(z))                    # V x 3, displaced points
        logits = self.attn(z).squeeze(1)                    # V
        return q, logits, self.log_bandwidth.exp()


class ShapeCode(nn.Module):
    """Shape code g_t of the mesh: GMEdgeConv layers -> MLP -> max-pool."""

    def __init__(self, conv, code):
        super().__init__()
        widths = (3,) + tuple(conv)
        self.convs = nn.ModuleList(GMEdgeConv(a, b) for a, b in zip(widths[:-1], widths[1:]))
        self.out = mlp([sum(conv), code])

    def forward(self, V, one_ring, geo):
        feats, h = [], V
        for conv in self.convs:
            h = conv(h, one_ring, geo)
            feats.append(h)
        return self.out(torch.cat(feats, dim=1)).amax(dim=0)  # code


class PointNet(nn.Module):
    """Skeleton code g_s: per-joint MLP -> max-pool."""

    def __init__(self, cin, code):
        super().__init__()
        self.mlp = mlp([cin, code // 2, code])

    def forward(self, x):
        return self.mlp(x).amax(dim=0)                      # code


def joint_features(J):
    """J: #J x 3 -> #J x 4: xyz and the distance to the symmetry plane x = 0."""
    return torch.cat([J, J[:, :1].abs()], dim=1)


class BoneNet(nn.Module):
    """Joints -> #J x #J logits that joints i and j are connected by a bone (symmetric)."""

    def __init__(self, cfg: ModelConfig):
        super().__init__()
        self.shape = ShapeCode(cfg.conv, cfg.code)
        self.skeleton = PointNet(4, cfg.code)
        self.pair = mlp((8,) + cfg.pair)
        self.head = nn.Sequential(mlp((cfg.pair[-1] + 2 * cfg.code,) + cfg.head),
                                  nn.Dropout(cfg.dropout), nn.Linear(cfg.head[-1], 1))

    def forward(self, V, one_ring, geo, J, outside):
        nJ = J.shape[0]
        g = torch.cat([self.shape(V, one_ring, geo), self.skeleton(joint_features(J))])  # 2 code
        ti = J.unsqueeze(1).expand(nJ, nJ, 3)
        tj = J.unsqueeze(0).expand(nJ, nJ, 3)
        dist = (ti - tj).norm(dim=2, keepdim=True)
        f = torch.cat([ti, tj, dist, outside.unsqueeze(2)], dim=2)          # J x J x 8
        f = self.pair(f)                                                    # J x J x pair
        f = torch.cat([f, g.expand(nJ, nJ, -1)], dim=2)
        logits = self.head(f).squeeze(2)                                    # J x J
        return 0.5 * (logits + logits.t())                                  # symmetric


class RootNet(nn.Module):
    """Joints -> #J logits of being the root (softmax over joints)."""

    def __init__(self, cfg: ModelConfig):
        super().__init__()
        self.shape = ShapeCode(cfg.conv, cfg.code)
        self.skeleton = PointNet(4, cfg.code)
        self.joint = mlp([4, cfg.pair[0], cfg.pair[-1]])
        self.head = nn.Sequential(mlp((cfg.pair[-1] + 2 * cfg.code,) + cfg.head),
                                  nn.Dropout(cfg.dropout), nn.Linear(cfg.head[-1], 1))

    def forward(self, V, one_ring, geo, J):
        nJ = J.shape[0]
        fj = joint_features(J)
        g = torch.cat([self.shape(V, one_ring, geo), self.skeleton(fj)])    # 2 code
        f = torch.cat([self.joint(fj), g.expand(nJ, -1)], dim=1)            # J x (pair + 2 code)
        return self.head(f).squeeze(1)                                      # J


DERIVED_PER_BONE = 11


def bone_relative_features(X, k):
    """#V x (3 + 8k) skin features -> #V x 11k, per bone: its ends relative to the vertex (6), the
    vertex's parameter along the bone and Euclidean distance to it, log of the volumetric distance
    D, log of D over the nearest bone's D, and log of Euclidean over volumetric distance.

    Why: the raw row gives absolute coordinates and 1/D, which is unbounded (1e6 at D = 1e-6) and
    leaves the network to learn products and ratios; these are the quantities skinning depends on,
    in a range a Linear layer can use. Computed inside the network, so the ONNX input is unchanged;
    all bones at once (V x k x 8), so the exported graph stays small.
    """
    v = X[:, 0:3].unsqueeze(1)                                        # V x 1 x 3
    f = X[:, 3:3 + 8 * k].reshape(X.shape[0], k, 8)                   # V x k x 8
    s, e = f[:, :, 0:3], f[:, :, 3:6]
    seg = e - s
    t = (((v - s) * seg).sum(2, keepdim=True) / (seg * seg).sum(2, keepdim=True).clamp_min(1e-8)).clamp(0.0, 1.0)
    r = (v - (s + t * seg)).norm(dim=2, keepdim=True)
    log_d = torch.log(1.0 / f[:, :, 6:7].clamp_min(1e-6)).clamp(-9.0, 3.0)
    ratio = (torch.log(r.clamp_min(1e-4)) - log_d).clamp(-5.0, 1.0)
    out = torch.cat([s - v, e - v, t, r, log_d, log_d - log_d[:, 0:1], ratio], dim=2)  # V x k x 11
    return out.reshape(X.shape[0], k * DERIVED_PER_BONE)


PAIR_FEATURES = 2  # per ordered pair of a vertex's bones


def bone_pair_features(X, k):
    """#V x (3 + 8k) skin features -> #V x 2k(k - 1): for each ordered pair (a, b) of a vertex's k
    bones, the log distance from a's start to b's end (near 0: b is a's parent, a its first child)
    and from a's start to b's start (near 0: the same joint, repeated when #J < k).

    Why: which candidates form a chain through a joint decides where a weight boundary falls, and the
    row lists the bones without their hierarchy; an MLP on absolute coordinates approximates these
    equalities poorly. In-network, so the ONNX input is unchanged.
    """
    f = X[:, 3:3 + 8 * k].reshape(X.shape[0], k, 8)
    s, e = f[:, :, 0:3], f[:, :, 3:6]
    a = [i for i in range(k) for j in range(k) if i != j]            # ordered pairs, a-major
    b = [j for i in range(k) for j in range(k) if i != j]
    d = torch.stack([(s[:, a] - e[:, b]).norm(dim=2),                # V x k(k-1): |s_a - e_b|
                     (s[:, a] - s[:, b]).norm(dim=2)], dim=2)        # |s_a - s_b|
    return torch.log(d + 1e-3).reshape(X.shape[0], PAIR_FEATURES * k * (k - 1))


class SkinNet(nn.Module):
    """43 features per vertex (xyz + 5 nearest bones x 8) -> logits over those 5 bones.

    The input row is widened in the network by the bone-relative features and the pair features
    above; the head scores each bone from the vertex's context and that bone's own features
    (bone-relative, is-leaf, its pair features, its rank), with weights shared by the k bones. Why:
    the same question (does this bone move this vertex?) is asked k times, so each step teaches the
    shared head k times over; a head mapping the context to k logits must learn each rank's answer
    apart and underfits (training cross-entropy 0.79 against a target entropy of 0.16).
    """

    def __init__(self, cfg: ModelConfig):
        super().__init__()
        k = self.k = cfg.skin_k
        cin = 3 + 8 * k + DERIVED_PER_BONE * k + PAIR_FEATURES * k * (k - 1)
        self.inp = mlp((cin,) + cfg.skin_in)
        c_a, c_b = cfg.conv[0], cfg.conv[-1]               # paper: 512, 256
        self.conv1 = GMEdgeConv(cfg.skin_in[-1], c_a)
        self.glob = mlp([c_a, c_a, cfg.glob])
        self.conv2 = GMEdgeConv(c_a, c_b)
        per = DERIVED_PER_BONE + 1 + PAIR_FEATURES * (k - 1) + k  # bone-relative, is-leaf, pairs, rank
        self.head = nn.Sequential(mlp((c_b + cfg.glob + per,) + cfg.head), nn.Dropout(cfg.dropout),
                                  nn.Linear(cfg.head[-1], 1))

    def forward(self, X, one_ring, geo):
        nV, k = X.shape[0], self.k
        derived = bone_relative_features(X, k)              # V x 11k
        pairs = bone_pair_features(X, k)                    # V x 2k(k-1)
        h = self.conv1(self.inp(torch.cat([X, derived, pairs], dim=1)), one_ring, geo)  # V x c_a
        g = self.glob(h).amax(dim=0)                        # glob
        local = self.conv2(h, one_ring, geo)                # V x c_b
        context = torch.cat([local, g.expand(nV, -1)], dim=1)
        leaf = X[:, 3 + 7:3 + 8 * k:8].unsqueeze(2)         # V x k x 1
        rank = torch.eye(k, dtype=X.dtype, device=X.device).expand(nV, k, k)
        bone = torch.cat([derived.reshape(nV, k, DERIVED_PER_BONE), leaf,
                          pairs.reshape(nV, k, PAIR_FEATURES * (k - 1)), rank], dim=2)  # V x k x per
        return self.head(torch.cat([context.unsqueeze(1).expand(nV, k, -1), bone], dim=2)).squeeze(2)


NETS = {"joint": JointNet, "bone": BoneNet, "root": RootNet, "skin": SkinNet}

# Default widths per network (docs/TRAINING.md: measured ms per step at 1,329 vertices).
DEFAULTS = {
    "joint": dict(conv=(32, 64, 128), glob=256, head=(256, 64)),
    "bone": dict(conv=(16, 32, 64), code=64, pair=(32, 64, 128), head=(128, 64)),
    "root": dict(conv=(16, 32, 64), code=64, pair=(32, 64, 128), head=(128, 64)),
    "skin": dict(conv=(128, 64), glob=256, skin_in=(64, 64), head=(256, 128), dropout=0.0),
}


def model_config(net: str, **overrides) -> ModelConfig:
    known = {f.name for f in fields(ModelConfig)}
    bad = set(overrides) - known
    if bad:
        raise ValueError(f"unknown model config keys: {sorted(bad)}")
    return ModelConfig(net=net, **{**DEFAULTS[net], **overrides})


def build(cfg: ModelConfig) -> nn.Module:
    return NETS[cfg.net](cfg)
