"""What a sample character is: joints in a tree, and body primitives attached to its bones.

Frame: world units before normalisation, Y up, facing +z, the character's left side at +x.
A bone is the segment parent -> child; following RigNet, its skin weight belongs to the parent joint
(the joint the bone starts at), so leaf joints carry no weight.
"""
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Joint:
    name: str
    parent: str | None  # None for the root
    position: tuple[float, float, float]


@dataclass(frozen=True)
class RoundCone:
    """A capsule whose radius goes linearly from ra at a to rb at b (a tapered limb)."""
    a: tuple[float, float, float]
    b: tuple[float, float, float]
    ra: float
    rb: float
    bone: tuple[str, str]  # (parent joint, child joint) of the bone that this piece of body follows


@dataclass(frozen=True)
class Ellipsoid:
    """An axis-aligned ellipsoid (pelvis, chest, head, hands, paws)."""
    centre: tuple[float, float, float]
    radii: tuple[float, float, float]
    bone: tuple[str, str]


@dataclass(frozen=True)
class Character:
    name: str
    joints: tuple[Joint, ...]       # parents listed before their children; joints[0] is the root
    primitives: tuple[RoundCone | Ellipsoid, ...]
    blend: float                    # smooth-union radius k (world units)
    cell: float                     # marching-cubes grid spacing; sets the vertex count
    colour: tuple[float, float, float, float]  # glTF baseColorFactor, linear RGBA

    def joint_names(self) -> list[str]:
        return [j.name for j in self.joints]

    def positions(self) -> np.ndarray:
        """#J x 3 joint positions."""
        return np.array([j.position for j in self.joints], dtype=np.float64)

    def parents(self) -> np.ndarray:
        """#J parent indices, -1 for the root."""
        index = {j.name: i for i, j in enumerate(self.joints)}
        return np.array([-1 if j.parent is None else index[j.parent] for j in self.joints])

    def bones(self) -> np.ndarray:
        """#B x 2 (parent index, child index): one bone per non-root joint."""
        parents = self.parents()
        return np.array([(p, c) for c, p in enumerate(parents) if p >= 0], dtype=np.int64)


def mirrored(name: str) -> str:
    """The name of the twin on the other side (suffix _L <-> _R); centre names map to themselves."""
    if name.endswith("_L"):
        return name[:-2] + "_R"
    if name.endswith("_R"):
        return name[:-2] + "_L"
    return name


def flip(p: tuple[float, float, float]) -> tuple[float, float, float]:
    return (-p[0], p[1], p[2])


def with_right_side(joints: list[Joint], primitives: list) -> tuple[tuple, tuple]:
    """Adds the mirror image (x -> -x, _L -> _R) of every left-side joint and every primitive off x = 0.

    Defining only the left side and mirroring it makes the character symmetric about x = 0 by
    construction, bit for bit, which the symmetry assumption of RigNet's joint step relies on.
    """
    right_joints = [Joint(mirrored(j.name), None if j.parent is None else mirrored(j.parent),
                          flip(j.position))
                    for j in joints if j.name.endswith("_L")]
    right_prims = []
    for p in primitives:
        xs = (p.a[0], p.b[0]) if isinstance(p, RoundCone) else (p.centre[0],)
        if max(xs) <= 0.0:
            continue  # a centre piece (x = 0) is its own mirror image
        bone = (mirrored(p.bone[0]), mirrored(p.bone[1]))
        if isinstance(p, RoundCone):
            right_prims.append(RoundCone(flip(p.a), flip(p.b), p.ra, p.rb, bone))
        else:
            right_prims.append(Ellipsoid(flip(p.centre), p.radii, bone))
    return tuple(joints + right_joints), tuple(primitives + right_prims)
