"""Ground-truth skin weights for a sample, from distances to the bones.

For vertex v and bone b (segment parent -> child): w_b = 1 / max(d(v, b), eps)^4, a smooth
inverse-distance falloff, kept only for the candidate bones: those whose body primitives v belongs
to (primitive distance within `margin` of the nearest one, so ownership changes gradually across a
blend) and the bones touching them. This stops an arm vertex from taking weight from a thigh that
happens to be close in space. A bone's weight goes to its parent joint (RigNet's convention), each
vertex keeps its 4 largest joints (a tie across that cut drops both), tiny weights are dropped, and the rest are normalised to sum 1.
"""
import numpy as np

from . import implicit
from .character import Character

MAX_INFLUENCES = 4
_POWER = 4.0
_MIN_WEIGHT = 0.01


def segment_distances(V: np.ndarray, A: np.ndarray, B: np.ndarray) -> np.ndarray:
    """#V x #B distances from points V (#V x 3) to segments A[b] -> B[b] (#B x 3 each)."""
    AB = B - A                                              # B x 3
    AV = V[:, None, :] - A[None, :, :]                      # V x B x 3
    t = np.clip((AV * AB).sum(-1) / np.maximum((AB * AB).sum(-1), 1e-12), 0.0, 1.0)
    return np.linalg.norm(AV - t[..., None] * AB, axis=-1)


def bone_adjacency(bones: np.ndarray) -> np.ndarray:
    """#B x #B booleans: bones sharing a joint (each bone is adjacent to itself)."""
    return (bones[:, None, :, None] == bones[None, :, None, :]).any(axis=(2, 3))


def skin_weights(V: np.ndarray, ch: Character, margin: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(#V x 4 joint indices, #V x 4 weights), weights sorted descending, zero-padded with joint 0.

    V are the mesh vertices in the character's own frame (before normalisation).
    """
    margin = 3.0 * ch.blend if margin is None else margin
    P = ch.positions()
    bones = ch.bones()
    names = ch.joint_names()
    bone_of = {(names[p], names[c]): b for b, (p, c) in enumerate(bones)}
    prim_bone = np.array([bone_of[prim.bone] for prim in ch.primitives])

    # Which bones each vertex belongs to, through its nearest primitives.
    D = implicit.primitive_distances(V, ch)                               # V x prims
    near = D <= D.min(axis=1, keepdims=True) + margin
    owned = np.zeros((len(V), len(bones)), dtype=bool)
    for k, b in enumerate(prim_bone):
        owned[:, b] |= near[:, k]
    candidate = (owned.astype(np.int64) @ bone_adjacency(bones).astype(np.int64)) > 0

    d = segment_distances(V, P[bones[:, 0]], P[bones[:, 1]])
    w_bone = np.where(candidate, 1.0 / np.maximum(d, 1e-4) ** _POWER, 0.0)  # V x B

    # Bones starting at the same joint pool their weight into that joint.
    W = np.zeros((len(V), len(P)))
    np.add.at(W.T, bones[:, 0], w_bone.T)
    W /= W.sum(axis=1, keepdims=True)

    # Ranked on a rounded copy so that weights equal up to last-bit noise (libm and numpy's SIMD
    # paths differ by CPU) keep the joint order: the written sample is the same on every machine.
    ranked = np.argsort(-np.round(W, 9), axis=1, kind="stable")
    order = ranked[:, :MAX_INFLUENCES]
    top = np.take_along_axis(W, order, axis=1)
    first_cut = np.take_along_axis(W, ranked[:, MAX_INFLUENCES:MAX_INFLUENCES + 1], axis=1)
    # A joint tied with the first one cut (on x = 0, a left joint and its right twin) is cut too, so
    # the result does not depend on joint order and stays mirror-symmetric.
    tied = np.abs(top - first_cut) <= 1e-9 * first_cut
    top = np.where((top >= _MIN_WEIGHT) & ~tied, top, 0.0)
    top /= top.sum(axis=1, keepdims=True)
    order = np.where(top > 0, order, 0)
    return order.astype(np.int64), top
