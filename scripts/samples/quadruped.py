"""The quadruped sample: a dog-like animal, about 1 tall (head top), paws at y = 0, facing +z.

Body along z (head at +z, tail at -z), four legs with elbows / knees, wrists / hocks and paws, a
three-bone tail, a neck, a head with a muzzle and ears. Joint names are descriptive
(front_elbow_L, hind_hock_L, tail_mid, ...). Only the left side (+x) is written here; the right
side is its mirror image.
"""
from .character import Character, Ellipsoid, Joint, RoundCone, with_right_side

_J = {  # name: (parent, position)
    "hips":             (None,              (0.0, 0.60, -0.22)),
    "spine":            ("hips",            (0.0, 0.62, -0.02)),
    "chest":            ("spine",           (0.0, 0.62, 0.17)),
    "neck":             ("chest",           (0.0, 0.70, 0.27)),
    "head":             ("neck",            (0.0, 0.86, 0.33)),
    "nose":             ("head",            (0.0, 0.84, 0.48)),
    "tail_base":        ("hips",            (0.0, 0.63, -0.31)),
    "tail_mid":         ("tail_base",       (0.0, 0.665, -0.405)),
    "tail_tip":         ("tail_mid",        (0.0, 0.745, -0.465)),
    "front_shoulder_L": ("chest",           (0.075, 0.60, 0.21)),
    "front_elbow_L":    ("front_shoulder_L", (0.085, 0.38, 0.18)),
    "front_wrist_L":    ("front_elbow_L",   (0.085, 0.12, 0.20)),
    "front_paw_L":      ("front_wrist_L",   (0.085, 0.035, 0.215)),
    "front_toe_L":      ("front_paw_L",     (0.085, 0.025, 0.28)),
    "hind_hip_L":       ("hips",            (0.075, 0.57, -0.24)),
    "hind_knee_L":      ("hind_hip_L",      (0.085, 0.38, -0.17)),
    "hind_hock_L":      ("hind_knee_L",     (0.085, 0.17, -0.27)),
    "hind_paw_L":       ("hind_hock_L",     (0.085, 0.035, -0.245)),
    "hind_toe_L":       ("hind_paw_L",      (0.085, 0.025, -0.18)),
}


def _p(name):
    return _J[name][1]


_PRIMS = [
    # trunk: rump, belly, chest
    Ellipsoid((0.0, 0.60, -0.21), (0.105, 0.11, 0.12), ("hips", "spine")),
    RoundCone(_p("hips"), _p("chest"), 0.10, 0.11, ("spine", "chest")),
    Ellipsoid((0.0, 0.59, 0.17), (0.11, 0.13, 0.12), ("chest", "neck")),
    RoundCone((0.0, 0.65, 0.22), _p("head"), 0.08, 0.055, ("neck", "head")),  # starts inside the chest: no crease
    Ellipsoid((0.0, 0.87, 0.34), (0.07, 0.07, 0.08), ("head", "nose")),
    RoundCone((0.0, 0.855, 0.38), _p("nose"), 0.05, 0.033, ("head", "nose")),  # muzzle
    RoundCone((0.04, 0.91, 0.32), (0.055, 0.975, 0.31), 0.025, 0.014, ("head", "nose")),  # ear
    RoundCone(_p("tail_base"), _p("tail_mid"), 0.035, 0.028, ("tail_base", "tail_mid")),
    RoundCone(_p("tail_mid"), _p("tail_tip"), 0.028, 0.02, ("tail_mid", "tail_tip")),
    RoundCone(_p("front_shoulder_L"), _p("front_elbow_L"), 0.055, 0.04, ("front_shoulder_L", "front_elbow_L")),
    RoundCone(_p("front_elbow_L"), _p("front_wrist_L"), 0.035, 0.028, ("front_elbow_L", "front_wrist_L")),
    RoundCone(_p("front_wrist_L"), _p("front_paw_L"), 0.028, 0.03, ("front_wrist_L", "front_paw_L")),
    Ellipsoid((0.085, 0.03, 0.24), (0.038, 0.03, 0.055), ("front_paw_L", "front_toe_L")),
    RoundCone(_p("hind_hip_L"), _p("hind_knee_L"), 0.07, 0.045, ("hind_hip_L", "hind_knee_L")),
    RoundCone(_p("hind_knee_L"), _p("hind_hock_L"), 0.04, 0.03, ("hind_knee_L", "hind_hock_L")),
    RoundCone(_p("hind_hock_L"), _p("hind_paw_L"), 0.028, 0.03, ("hind_hock_L", "hind_paw_L")),
    Ellipsoid((0.085, 0.03, -0.215), (0.038, 0.03, 0.055), ("hind_paw_L", "hind_toe_L")),
]

_JOINTS, _PRIMITIVES = with_right_side(
    [Joint(n, parent, pos) for n, (parent, pos) in _J.items()], _PRIMS)

QUADRUPED = Character(
    name="quadruped",
    joints=_JOINTS,
    primitives=_PRIMITIVES,
    blend=0.012,
    cell=0.018,
    colour=(0.80, 0.52, 0.28, 1.0),  # warm tan
)
