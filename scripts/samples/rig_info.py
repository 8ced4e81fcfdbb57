"""RigNet's rig_info text format, the reference implementation's ground-truth file per character.

    joints <name> <x> <y> <z>          one line per joint
    root <name>
    skin <vertex> <joint> <weight> [<joint> <weight> ...]   one line per vertex, nonzero weights only
    hier <parent> <child>              one line per bone
Vertex indices are those of the GLB written beside it; coordinates in the same (normalised) frame.
"""
import numpy as np


def rig_info_text(joint_names: list[str], joint_positions: np.ndarray, parents: np.ndarray,
                  J: np.ndarray, W: np.ndarray) -> str:
    """J, W: #V x 4 joint indices and weights (zero weights are left out)."""
    lines = [f"joints {n} {p[0]:.6f} {p[1]:.6f} {p[2]:.6f}" for n, p in zip(joint_names, joint_positions)]
    lines.append(f"root {joint_names[int(np.flatnonzero(parents < 0)[0])]}")
    for v, (js, ws) in enumerate(zip(J, W)):
        parts = [f"{joint_names[j]} {w:.6f}" for j, w in zip(js, ws) if w > 0]
        lines.append(f"skin {v} " + " ".join(parts))
    lines += [f"hier {joint_names[p]} {joint_names[c]}" for c, p in enumerate(parents) if p >= 0]
    return "\n".join(lines) + "\n"
