"""A random pose of a rigged training mesh by linear blend skinning: the joint network's pose
augmentation. The data set's characters all stand in their bind pose, so the network never sees a
bent elbow; users' characters often come posed.

Every non-root joint turns about its own position by a random axis and an angle uniform in
+-max_deg (the protocol METRICS.md uses for the skinning distances); the turns compose down the
tree; each vertex moves by its reference weights on its k nearest bones (the cache's skin_bones and
skin_w, which hold 99.4% of the weight). The posed joints are the rest joints carried by their
parents' transforms. The root does not turn: train.augment turns the whole mesh.
"""
from __future__ import annotations

import math
import random

import numpy as np
import torch


def topological_order(parents: np.ndarray) -> list[int]:
    """Joint indices, each after its parent."""
    children = [[] for _ in parents]
    roots = []
    for j, p in enumerate(parents):
        (children[p] if p >= 0 else roots).append(j)
    order, stack = [], roots[::-1]
    while stack:
        j = stack.pop()
        order.append(j)
        stack.extend(children[j][::-1])
    return order


def random_rotation(max_deg: float, rng: random.Random) -> torch.Tensor:
    """Rodrigues: a uniform random axis, an angle uniform in +-max_deg."""
    z, phi = rng.uniform(-1.0, 1.0), rng.uniform(0.0, 2 * math.pi)
    r = math.sqrt(1 - z * z)
    x, y = r * math.cos(phi), r * math.sin(phi)
    a = math.radians(rng.uniform(-max_deg, max_deg))
    K = torch.tensor([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    return torch.eye(3) + math.sin(a) * K + (1 - math.cos(a)) * (K @ K)


def random_pose(V, J, parents, bones, weights, max_deg: float, rng: random.Random):
    """V #V x 3, J #J x 3 (tensors), parents #J (numpy, -1: root), bones #V x k joint indices,
    weights #V x k (rows sum to 1) -> (posed V, posed J)."""
    nJ = len(parents)
    A = torch.zeros(nJ, 3, 3, dtype=V.dtype)
    t = torch.zeros(nJ, 3, dtype=V.dtype)
    posed = J.clone()
    for j in topological_order(parents):
        p = parents[j]
        if p < 0:
            A[j] = torch.eye(3, dtype=V.dtype)
            continue
        R = random_rotation(max_deg, rng).to(V.dtype)
        posed[j] = A[p] @ J[j] + t[p]
        A[j] = A[p] @ R
        t[j] = A[p] @ (J[j] - R @ J[j]) + t[p]
    b = torch.as_tensor(bones, dtype=torch.long)
    moved = torch.einsum("vkij,vj->vki", A[b], V) + t[b]          # V x k x 3
    return (weights.unsqueeze(2) * moved).sum(1), posed
