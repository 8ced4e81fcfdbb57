"""The character's body as an implicit function: a smooth union of round cones and ellipsoids.

f(p) < 0 inside, > 0 outside, 0 on the surface. Primitive distances follow Inigo Quilez's
"distance functions" (round cone: exact; ellipsoid: the k0 (k0 - 1) / k1 bound, exact on the surface).
The union is the exponential smooth minimum f = -k log sum_i exp(-d_i / k): unlike the polynomial
smooth-min it is commutative and associative, so mirrored primitives give a mirrored field however
they are ordered.
"""
import numpy as np

from .character import Character, Ellipsoid, RoundCone

_FAR = 10.0  # distances are clamped here; keeps exp() far from underflow without changing the surface


def round_cone_distance(P: np.ndarray, c: RoundCone) -> np.ndarray:
    """#P signed distances to a round cone; P is #P x 3."""
    a = np.asarray(c.a, dtype=np.float64)
    ba = np.asarray(c.b, dtype=np.float64) - a
    l2 = float(ba @ ba)
    rr = c.ra - c.rb
    a2 = l2 - rr * rr
    il2 = 1.0 / l2
    pa = P - a
    y = pa @ ba
    z = y - l2
    q = pa * l2 - y[:, None] * ba
    x2 = np.einsum("ij,ij->i", q, q)
    y2 = y * y * l2
    z2 = z * z * l2
    k = np.sign(rr) * rr * rr * x2
    at_b = np.sign(z) * a2 * z2 > k     # closest to the sphere at b
    at_a = np.sign(y) * a2 * y2 < k     # closest to the sphere at a
    d_b = np.sqrt(x2 + z2) * il2 - c.rb
    d_a = np.sqrt(x2 + y2) * il2 - c.ra
    d_side = (np.sqrt(x2 * a2 * il2) + y * rr) * il2 - c.ra
    return np.where(at_b, d_b, np.where(at_a, d_a, d_side))


def ellipsoid_distance(P: np.ndarray, e: Ellipsoid) -> np.ndarray:
    """#P approximate signed distances to an axis-aligned ellipsoid (exact sign, exact zero set)."""
    r = np.asarray(e.radii, dtype=np.float64)
    p = P - np.asarray(e.centre, dtype=np.float64)
    k0 = np.linalg.norm(p / r, axis=1)
    k1 = np.maximum(np.linalg.norm(p / (r * r), axis=1), 1e-12)
    return k0 * (k0 - 1.0) / k1


def primitive_distances(P: np.ndarray, ch: Character) -> np.ndarray:
    """#P x #primitives signed distances, each clamped to _FAR."""
    cols = []
    for prim in ch.primitives:
        d = round_cone_distance(P, prim) if isinstance(prim, RoundCone) else ellipsoid_distance(P, prim)
        cols.append(np.minimum(d, _FAR))
    return np.stack(cols, axis=1)


def smooth_union(D: np.ndarray, k: float) -> np.ndarray:
    """Row-wise exponential smooth minimum of #P x #primitives distances, shifted by the row min for
    numerical stability."""
    m = D.min(axis=1)
    return m - k * np.log(np.exp(-(D - m[:, None]) / k).sum(axis=1))


def field(P: np.ndarray, ch: Character, chunk: int = 65536) -> np.ndarray:
    """#P values of the body's implicit function, evaluated in chunks to bound memory."""
    out = np.empty(len(P))
    for s in range(0, len(P), chunk):
        out[s:s + chunk] = smooth_union(primitive_distances(P[s:s + chunk], ch), ch.blend)
    return out


def gradient(P: np.ndarray, ch: Character, eps: float = 1e-5) -> np.ndarray:
    """#P x 3 central-difference gradient of field(); points outward."""
    G = np.empty_like(P)
    for axis in range(3):
        step = np.zeros(3)
        step[axis] = eps
        G[:, axis] = (field(P + step, ch) - field(P - step, ch)) / (2.0 * eps)
    return G


def bounds(ch: Character, pad: float) -> tuple[np.ndarray, np.ndarray]:
    """Axis-aligned box around every primitive, grown by pad."""
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for prim in ch.primitives:
        if isinstance(prim, RoundCone):
            for c, r in ((prim.a, prim.ra), (prim.b, prim.rb)):
                lo = np.minimum(lo, np.asarray(c) - r)
                hi = np.maximum(hi, np.asarray(c) + r)
        else:
            lo = np.minimum(lo, np.asarray(prim.centre) - prim.radii)
            hi = np.maximum(hi, np.asarray(prim.centre) + prim.radii)
    return lo - pad, hi + pad
