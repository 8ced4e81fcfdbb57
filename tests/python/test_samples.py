"""The built-in sample characters (scripts/make_samples.py): regenerated here and checked for the
properties the pipeline relies on, then compared byte for byte with the committed files."""
import sys
from pathlib import Path

import numpy as np
import pygltflib
import pytest
import scipy.sparse as sp
import trimesh
from scipy.spatial import cKDTree

ROOT = Path(__file__).resolve().parents[2]
COMMITTED = ROOT / "web" / "public" / "samples"
sys.path.insert(0, str(ROOT / "scripts"))

import make_samples  # noqa: E402

NAMES = [ch.name for ch in make_samples.CHARACTERS]
_SIZES = {5126: 4, 5123: 2, 5125: 4}
_WIDTH = {"SCALAR": 1, "VEC3": 3, "VEC4": 4, "MAT4": 16}
_DTYPES = {5126: "<f4", 5123: "<u2", 5125: "<u4"}


@pytest.fixture(scope="module")
def generated(tmp_path_factory):
    out = tmp_path_factory.mktemp("samples")
    make_samples.main(["--out", str(out)])
    return out


def read_accessor(g: pygltflib.GLTF2, index: int) -> np.ndarray:
    acc = g.accessors[index]
    view = g.bufferViews[acc.bufferView]
    start = (view.byteOffset or 0) + (acc.byteOffset or 0)
    n = acc.count * _WIDTH[acc.type]
    data = np.frombuffer(g.binary_blob(), dtype=_DTYPES[acc.componentType], count=n, offset=start)
    return data.reshape(acc.count, -1)


class Loaded:
    """A sample read back from its GLB with pygltflib, independently of the writer."""

    def __init__(self, path: Path):
        g = pygltflib.GLTF2().load(str(path))
        self.gltf = g
        (prim,) = g.meshes[0].primitives
        a = prim.attributes
        self.V = read_accessor(g, a.POSITION).astype(np.float64)
        self.N = read_accessor(g, a.NORMAL).astype(np.float64)
        self.J = read_accessor(g, a.JOINTS_0)
        self.W = read_accessor(g, a.WEIGHTS_0).astype(np.float64)
        self.F = read_accessor(g, prim.indices).reshape(-1, 3).astype(np.int64)
        skin = g.skins[0]
        self.joint_nodes = skin.joints
        self.names = [g.nodes[j].name for j in skin.joints]
        self.ibm = read_accessor(g, skin.inverseBindMatrices).reshape(-1, 4, 4)
        # World rest positions by walking the node tree (translations only, as the data set's).
        parent = {c: i for i, n in enumerate(g.nodes) for c in (n.children or [])}
        world = []
        for j in skin.joints:
            p, node = np.zeros(3), j
            while node is not None:
                assert g.nodes[node].rotation is None and g.nodes[node].scale is None
                p += np.asarray(g.nodes[node].translation or [0.0, 0.0, 0.0])
                node = parent.get(node)
            world.append(p)
        self.joints = np.array(world)
        self.parent_of = {self.names[i]: (g.nodes[parent[j]].name if parent.get(j) in skin.joints else None)
                          for i, j in enumerate(skin.joints)}


@pytest.fixture(scope="module")
def loaded(generated):
    return {n: Loaded(generated / f"{n}.glb") for n in NAMES}


def winding_number(V: np.ndarray, F: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Generalised winding number (Van Oosterom & Strackee solid angles); ~1 inside, ~0 outside.
    Used instead of trimesh's contains(), which needs rtree/embree."""
    out = []
    for q in points:
        a, b, c = V[F[:, 0]] - q, V[F[:, 1]] - q, V[F[:, 2]] - q
        la, lb, lc = (np.linalg.norm(x, axis=1) for x in (a, b, c))
        num = np.einsum("ij,ij->i", a, np.cross(b, c))
        den = la * lb * lc + np.einsum("ij,ij->i", a, b) * lc + np.einsum("ij,ij->i", b, c) * la \
            + np.einsum("ij,ij->i", c, a) * lb
        out.append(np.arctan2(num, den).sum() / (2.0 * np.pi))
    return np.array(out)


@pytest.mark.parametrize("name", NAMES)
def test_mesh_is_closed_single_manifold(loaded, name):
    s = loaded[name]
    assert 3000 <= len(s.V) <= 8000
    assert s.F.min() == 0 and s.F.max() == len(s.V) - 1
    # Every directed edge once and its reverse once: closed, 2-manifold, consistently oriented.
    directed = np.concatenate([s.F[:, [0, 1]], s.F[:, [1, 2]], s.F[:, [2, 0]]])
    keys = directed[:, 0] * len(s.V) + directed[:, 1]
    assert len(np.unique(keys)) == len(keys)
    assert np.isin(directed[:, 1] * len(s.V) + directed[:, 0], keys).all()
    # One connected component.
    A = sp.coo_matrix((np.ones(len(directed)), (directed[:, 0], directed[:, 1])), shape=(len(s.V),) * 2)
    assert sp.csgraph.connected_components(A, directed=False)[0] == 1
    # Closed genus-0 surface: V - E + F = 2.
    assert len(s.V) - len(keys) // 2 + len(s.F) == 2
    # No degenerate faces: every angle well away from 0.
    m = trimesh.Trimesh(s.V, s.F, process=False)
    assert np.degrees(m.face_angles.min()) > 10.0
    assert m.volume > 0  # outward orientation
    # Stored normals agree with the faces around each vertex.
    assert (np.einsum("ij,ij->i", s.N, m.vertex_normals) > 0.7).all()  # no flipped normals
    assert np.allclose(np.linalg.norm(s.N, axis=1), 1.0, atol=1e-5)


@pytest.mark.parametrize("name", NAMES)
def test_frame_and_symmetry(loaded, name):
    s = loaded[name]
    lo, hi = s.V.min(axis=0), s.V.max(axis=0)
    assert abs(lo[1]) < 1e-6 and abs(hi[1] - 1.0) < 1e-5      # feet at 0, height 1
    assert abs(lo[0] + hi[0]) < 1e-3 and abs(lo[2] + hi[2]) < 1e-5  # centred on x and z
    assert max(hi - lo) < 1.1                                   # height is (about) the longest side
    # The mesh is its own mirror image: every mirrored vertex is a vertex, with mirrored weights.
    d, twin = cKDTree(s.V).query(s.V * np.array([-1.0, 1.0, 1.0]))
    assert d.max() < 1e-6
    assert np.allclose(s.N[twin] * [-1, 1, 1], s.N, atol=1e-5)
    flip = np.array([s.names.index(n[:-2] + {"_L": "_R", "_R": "_L"}[n[-2:]] if n[-2:] in ("_L", "_R") else n)
                     for n in s.names])
    W = np.zeros((len(s.V), len(s.names)))
    np.add.at(W, (np.repeat(np.arange(len(s.V)), 4), s.J.ravel()), s.W.ravel())
    assert np.abs(W[twin][:, flip] - W).max() < 1e-5
    # The skeleton is symmetric too: every _L joint has its _R twin at the mirrored place.
    pos = dict(zip(s.names, s.joints))
    for n, p in pos.items():
        if n.endswith("_L"):
            assert np.allclose(pos[n[:-2] + "_R"], p * [-1, 1, 1], atol=1e-6)
        elif not n.endswith("_R"):
            assert abs(p[0]) < 1e-9


@pytest.mark.parametrize("name", NAMES)
def test_facing_plus_z_left_at_plus_x(loaded, name):
    s = loaded[name]
    pos = dict(zip(s.names, s.joints))
    assert pos["head"][2] > pos["hips"][2] - 1e-6           # head forward of (or above) the hips
    toes = [n for n in s.names if "toe" in n and n.endswith("_L")]
    paws = [n.replace("toe", "paw") if "front" in n or "hind" in n else n.replace("toe", "foot") for n in toes]
    for t, f in zip(toes, paws):
        assert pos[t][2] > pos[f][2] and pos[t][0] > 0       # toes point +z; left side is +x


@pytest.mark.parametrize("name", NAMES)
def test_skin(loaded, name):
    s = loaded[name]
    g = s.gltf
    assert g.accessors[g.meshes[0].primitives[0].attributes.JOINTS_0].componentType == 5123
    assert (s.J < len(s.names)).all() and (s.W >= 0).all()
    assert np.allclose(s.W.sum(axis=1), 1.0, atol=1e-5)
    assert (s.W.max(axis=1) > 0.25).all()
    # Inverse bind matrices undo each joint's rest position (column-major translation).
    assert np.allclose(s.ibm[:, 3, :3], -s.joints, atol=1e-5)
    assert np.allclose(s.ibm[:, :3, :3], np.eye(3))
    # Leaf joints carry no weight (RigNet: a joint's weight is that of the bone it starts).
    leaves = {n for n in s.names if n not in s.parent_of.values()}
    used = {s.names[j] for j in np.unique(s.J[s.W > 0])}
    assert not (used & leaves)
    assert used == set(s.names) - leaves
    assert g.skins[0].skeleton == s.joint_nodes[s.names.index(next(n for n, p in s.parent_of.items() if p is None))]
    # Weights follow the limbs: vertices near a limb's middle belong to that limb's joint.
    for limb in ("forearm_L", "lower_leg_L", "front_elbow_L", "hind_knee_L"):
        if limb in s.names:
            i = s.names.index(limb)
            child = next(n for n, p in s.parent_of.items() if p == limb)
            mid = (s.joints[i] + s.joints[s.names.index(child)]) / 2
            near = np.linalg.norm(s.V - mid, axis=1) < 0.06
            assert near.any() and (s.J[near, 0] == i).all()


@pytest.mark.parametrize("name", NAMES)
def test_joints_inside_mesh(loaded, name):
    s = loaded[name]
    assert (winding_number(s.V, s.F, s.joints) > 0.5).all()


@pytest.mark.parametrize("name", NAMES)
def test_rig_info_matches_glb(generated, loaded, name):
    s = loaded[name]
    lines = (generated / f"{name}_rig.txt").read_text().splitlines()
    joints = {l.split()[1]: np.array(l.split()[2:], dtype=float) for l in lines if l.startswith("joints ")}
    assert list(joints) == s.names
    assert np.allclose(np.array(list(joints.values())), s.joints, atol=2e-6)
    (root,) = [l.split()[1] for l in lines if l.startswith("root ")]
    assert s.parent_of[root] is None
    hier = {tuple(l.split()[1:]) for l in lines if l.startswith("hier ")}
    assert hier == {(p, c) for c, p in s.parent_of.items() if p is not None}
    skin = [l.split() for l in lines if l.startswith("skin ")]
    assert [int(t[1]) for t in skin] == list(range(len(s.V)))
    for t in skin[::97]:
        v = int(t[1])
        pairs = {t[k]: float(t[k + 1]) for k in range(2, len(t), 2)}
        expected = {s.names[j]: w for j, w in zip(s.J[v], s.W[v]) if w > 0}
        assert pairs.keys() == expected.keys()
        assert np.allclose([pairs[k] for k in expected], list(expected.values()), atol=1e-6)


def test_trimesh_loads_the_glb(generated):
    for name in NAMES:
        scene = trimesh.load(generated / f"{name}.glb")
        (mesh,) = scene.geometry.values()
        assert mesh.is_watertight and 3000 <= len(mesh.vertices) <= 8000


@pytest.mark.parametrize("name", NAMES)
def test_committed_files_are_regenerated_exactly(generated, name):
    for fname in (f"{name}.glb", f"{name}_rig.txt"):
        committed = COMMITTED / fname
        assert committed.exists(), f"{committed} missing: run python scripts/make_samples.py"
        assert committed.read_bytes() == (generated / fname).read_bytes(), \
            f"{fname} differs from a fresh run of scripts/make_samples.py"
