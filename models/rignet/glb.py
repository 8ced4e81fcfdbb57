"""Read one rigged character from a GLB file into numpy arrays (bind pose, world units).

The data sets (shared/data/README.md) hold one skinned mesh per file with its skeleton as glTF joint
nodes in rest pose. For a skinned mesh glTF ignores the mesh node's own transform: in bind pose the
skinned position is the POSITION attribute itself (joint world matrix x inverse bind matrix = I), so
vertices are read as stored. Joint positions are the translations of the joint nodes' world matrices.

    rig = read_rig("10000.glb")
    rig.V        #V x 3 float32   bind-pose vertex positions
    rig.F        #F x 3 int32     triangles
    rig.names    #J str           joint names, in the skin's joint order (JOINTS_n indices refer to it)
    rig.J        #J x 3 float32   joint world positions
    rig.parents  #J int32         parent joint index, -1 for the root
    rig.W        #V x #J float32  dense skinning weights (rows sum to 1 where a vertex has any)
"""
from __future__ import annotations

import json
import struct
from dataclasses import dataclass
from pathlib import Path

import numpy as np

_COMPONENT = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16, 5125: np.uint32,
              5126: np.float32}
_WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}


@dataclass
class Rig:
    V: np.ndarray
    F: np.ndarray
    names: list
    J: np.ndarray
    parents: np.ndarray
    W: np.ndarray


def _chunks(data: bytes):
    magic, version, length = struct.unpack_from("<III", data, 0)
    if magic != 0x46546C67 or version != 2:
        raise ValueError("glb: not a binary glTF 2.0 file")
    doc, binary, offset = None, b"", 12
    while offset < min(length, len(data)):
        size, kind = struct.unpack_from("<II", data, offset)
        body = data[offset + 8: offset + 8 + size]
        if kind == 0x4E4F534A:  # JSON
            doc = json.loads(body.decode("utf-8"))
        elif kind == 0x004E4942:  # BIN
            binary = body
        offset += 8 + size
    if doc is None:
        raise ValueError("glb: no JSON chunk")
    return doc, binary


def _accessor(doc, binary, index: int) -> np.ndarray:
    acc = doc["accessors"][index]
    dtype = np.dtype(_COMPONENT[acc["componentType"]])
    width, count = _WIDTH[acc["type"]], acc["count"]
    if "bufferView" not in acc:  # all zeros by the spec (sparse accessors are not used by the data)
        return np.zeros((count, width), dtype)
    view = doc["bufferViews"][acc["bufferView"]]
    start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
    stride = view.get("byteStride", 0) or dtype.itemsize * width
    rows = np.ndarray((count, width), dtype, buffer=binary, offset=start,
                      strides=(stride, dtype.itemsize))
    out = rows.astype(dtype, copy=True)
    if acc.get("normalized") and dtype.kind in "ui":
        out = out.astype(np.float32) / np.iinfo(dtype).max
    return out


def _local_matrix(node) -> np.ndarray:
    if "matrix" in node:
        return np.asarray(node["matrix"], np.float64).reshape(4, 4).T  # column-major in glTF
    x, y, z, w = node.get("rotation", [0.0, 0.0, 0.0, 1.0])
    R = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                  [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                  [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
    M = np.eye(4)
    M[:3, :3] = R * np.asarray(node.get("scale", [1.0, 1.0, 1.0]))[None, :]
    M[:3, 3] = node.get("translation", [0.0, 0.0, 0.0])
    return M


def read_rig(path) -> Rig:
    doc, binary = _chunks(Path(path).read_bytes())
    nodes = doc["nodes"]
    skinned = [n for n in nodes if "mesh" in n and "skin" in n]
    if not skinned:
        raise ValueError(f"glb: {path} has no skinned mesh")
    mesh_node = skinned[0]
    skin = doc["skins"][mesh_node["skin"]]
    joints = skin["joints"]

    # World matrices of every node, parents first.
    parent_of = {c: i for i, n in enumerate(nodes) for c in n.get("children", [])}
    world = {}

    def world_of(i):
        if i not in world:
            local = _local_matrix(nodes[i])
            world[i] = world_of(parent_of[i]) @ local if i in parent_of else local
        return world[i]

    J = np.array([world_of(j)[:3, 3] for j in joints], np.float32).reshape(-1, 3)
    slot = {node: k for k, node in enumerate(joints)}
    parents = np.full(len(joints), -1, np.int32)
    for k, node in enumerate(joints):
        p = parent_of.get(node)
        while p is not None and p not in slot:  # a non-joint node between two joints
            p = parent_of.get(p)
        parents[k] = slot[p] if p is not None else -1

    V, F, W = [], [], []
    base = 0
    for prim in doc["meshes"][mesh_node["mesh"]]["primitives"]:
        if prim.get("mode", 4) != 4:
            continue
        attrs = prim["attributes"]
        P = _accessor(doc, binary, attrs["POSITION"]).astype(np.float32)
        idx = (_accessor(doc, binary, prim["indices"]).reshape(-1) if "indices" in prim
               else np.arange(len(P)))
        Wp = np.zeros((len(P), len(joints)), np.float32)
        for n in range(2):
            if f"JOINTS_{n}" not in attrs:
                continue
            ji = _accessor(doc, binary, attrs[f"JOINTS_{n}"]).astype(np.int64)
            wi = _accessor(doc, binary, attrs[f"WEIGHTS_{n}"]).astype(np.float32)
            rows = np.repeat(np.arange(len(P)), ji.shape[1])
            np.add.at(Wp, (rows, ji.reshape(-1)), wi.reshape(-1))
        V.append(P)
        F.append(idx.reshape(-1, 3).astype(np.int64) + base)
        W.append(Wp)
        base += len(P)
    V = np.concatenate(V).astype(np.float32)
    F = np.concatenate(F).astype(np.int32)
    W = np.concatenate(W)
    s = W.sum(1, keepdims=True)
    W = np.where(s > 0, W / np.maximum(s, 1e-12), 0.0).astype(np.float32)
    names = [nodes[j].get("name", f"joint{k}") for k, j in enumerate(joints)]
    return Rig(V=V, F=F, names=names, J=J, parents=parents, W=W)
