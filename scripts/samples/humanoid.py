"""The humanoid sample: a stylised figure in T-pose, about 1 tall, feet at y = 0, facing +z.

Joint names follow the common game-rig vocabulary (hips, spine, chest, neck, head, shoulder_L,
upper_arm_L, forearm_L, hand_L, upper_leg_L, lower_leg_L, foot_L, toe_L), with *_end leaves that
give the head and hands a bone of their own to carry weight. Only the left side (+x) is written
here; the right side is its mirror image.
"""
from .character import Character, Ellipsoid, Joint, RoundCone, with_right_side

_J = {  # name: (parent, position)
    "hips":        (None,          (0.0, 0.50, 0.0)),
    "spine":       ("hips",        (0.0, 0.60, -0.005)),
    "chest":       ("spine",       (0.0, 0.71, -0.005)),
    "neck":        ("chest",       (0.0, 0.815, -0.005)),
    "head":        ("neck",        (0.0, 0.87, 0.0)),
    "head_end":    ("head",        (0.0, 0.99, 0.0)),
    "shoulder_L":  ("chest",       (0.035, 0.78, -0.005)),
    "upper_arm_L": ("shoulder_L",  (0.12, 0.785, -0.01)),
    "forearm_L":   ("upper_arm_L", (0.27, 0.785, -0.015)),
    "hand_L":      ("forearm_L",   (0.41, 0.785, -0.01)),
    "hand_end_L":  ("hand_L",      (0.48, 0.785, -0.005)),
    "upper_leg_L": ("hips",        (0.075, 0.47, 0.0)),
    "lower_leg_L": ("upper_leg_L", (0.085, 0.265, 0.01)),
    "foot_L":      ("lower_leg_L", (0.09, 0.06, -0.01)),
    "toe_L":       ("foot_L",      (0.09, 0.025, 0.075)),
}


def _p(name):
    return _J[name][1]


_PRIMS = [
    # torso: pelvis, belly, rib cage, shoulders
    Ellipsoid((0.0, 0.50, 0.0), (0.115, 0.075, 0.075), ("hips", "spine")),
    RoundCone(_p("hips"), _p("chest"), 0.075, 0.09, ("spine", "chest")),
    Ellipsoid((0.0, 0.725, -0.005), (0.13, 0.095, 0.075), ("chest", "neck")),
    RoundCone(_p("neck"), _p("head"), 0.032, 0.032, ("neck", "head")),
    Ellipsoid((0.0, 0.925, 0.005), (0.068, 0.082, 0.075), ("head", "head_end")),
    Ellipsoid((0.0, 0.915, 0.075), (0.014, 0.02, 0.016), ("head", "head_end")),  # nose: shows +z
    RoundCone(_p("shoulder_L"), _p("upper_arm_L"), 0.045, 0.045, ("shoulder_L", "upper_arm_L")),
    RoundCone(_p("upper_arm_L"), _p("forearm_L"), 0.042, 0.033, ("upper_arm_L", "forearm_L")),
    RoundCone(_p("forearm_L"), _p("hand_L"), 0.033, 0.025, ("forearm_L", "hand_L")),
    Ellipsoid((0.45, 0.785, -0.008), (0.05, 0.02, 0.035), ("hand_L", "hand_end_L")),
    RoundCone((0.435, 0.785, 0.02), (0.455, 0.785, 0.045), 0.014, 0.012, ("hand_L", "hand_end_L")),  # thumb
    RoundCone(_p("upper_leg_L"), _p("lower_leg_L"), 0.062, 0.043, ("upper_leg_L", "lower_leg_L")),
    RoundCone(_p("lower_leg_L"), _p("foot_L"), 0.043, 0.032, ("lower_leg_L", "foot_L")),
    RoundCone((0.09, 0.035, -0.025), (0.09, 0.03, 0.08), 0.035, 0.03, ("foot_L", "toe_L")),
]

_JOINTS, _PRIMITIVES = with_right_side(
    [Joint(n, parent, pos) for n, (parent, pos) in _J.items()], _PRIMS)

HUMANOID = Character(
    name="humanoid",
    joints=_JOINTS,
    primitives=_PRIMITIVES,
    blend=0.012,
    cell=0.015,
    colour=(0.42, 0.58, 0.85, 1.0),  # soft blue
)
