"""Python binding of the geometry core (wasm/include/rignet_core.h) through ctypes.

The training pipeline calls exactly the C++ code the browser runs as WebAssembly, so features never
drift between training and inference. Each function takes numpy arrays (any dtype convertible to
float32 / int32), returns numpy arrays, and raises RignetCoreError on a non-OK status.

The shared library is built by: cmake -S wasm -B wasm/build/native && cmake --build wasm/build/native
(or scripts/build-native). RIGNET_CORE_LIB overrides its path.
"""
from __future__ import annotations

import ctypes
import os
from pathlib import Path

import numpy as np

_ROOT = Path(__file__).resolve().parents[2]
_DEFAULT_LIB = _ROOT / "wasm" / "build" / "native" / "librignet_core.so"

REPORT_FIELDS = (
    "vertices", "faces", "welded", "degenerate_faces", "duplicate_faces", "unreferenced",
    "components", "non_manifold_edges", "boundary_edges", "bad_element",
)

_f32p = np.ctypeslib.ndpointer(dtype=np.float32, flags="C_CONTIGUOUS")
_i32p = np.ctypeslib.ndpointer(dtype=np.int32, flags="C_CONTIGUOUS")
_u8p = np.ctypeslib.ndpointer(dtype=np.uint8, flags="C_CONTIGUOUS")
_int = ctypes.c_int
_float = ctypes.c_float
_i32ref = ctypes.POINTER(ctypes.c_int)

# name -> argument types, in the header's order.
_SIGNATURES = {
    "rn_repair_mesh": [_f32p, _int, _i32p, _int, _float, _f32p, _i32p, _i32p, _i32p],
    "rn_bounding_box": [_f32p, _int, _f32p],
    "rn_connected_components": [_i32p, _int, _int, _i32p, _i32ref],
    "rn_normalization": [_f32p, _int, _f32p],
    "rn_apply_normalization": [_f32p, _int, _f32p, _f32p],
    "rn_apply_denormalization": [_f32p, _int, _f32p, _f32p],
    "rn_mirror_symmetry_errors": [_f32p, _int, _i32p, _int, _f32p],
    "rn_ground_contact": [_f32p, _int, _i32p, _int, _float, _f32p],
    "rn_simplify": [_f32p, _int, _i32p, _int, _int, _f32p, _i32p, _i32ref, _i32ref],
    "rn_closest_points": [_f32p, _int, _i32p, _int, _f32p, _int, _i32p, _f32p, _f32p],
    "rn_interpolate_attributes": [_i32p, _int, _f32p, _int, _int, _i32p, _f32p, _int, _f32p],
    "rn_one_ring": [_i32p, _int, _int, _int, _i32p],
    "rn_geodesic_distances": [_f32p, _int, _i32p, _int, _i32p, _int, _f32p],
    "rn_geodesic_neighbors": [_f32p, _int, _i32p, _int, _float, _int, ctypes.c_uint32, _i32p],
    "rn_ray_cast": [_f32p, _int, _i32p, _int, _f32p, _f32p, _int, _f32p, _i32p],
    "rn_inside": [_f32p, _int, _i32p, _int, _f32p, _int, _u8p],
    "rn_segment_outside_fraction": [_f32p, _int, _i32p, _int, _f32p, _f32p, _int, _int, _f32p],
    "rn_bones_in_pieces": [_f32p, _int, _i32p, _int, _i32p, _int, _f32p, _i32p, _int, _int, _u8p, _u8p],
    "rn_volumetric_geodesic": [_f32p, _int, _i32p, _int, _f32p, _i32p, _int, _f32p],
    "rn_attention_mask": [_f32p, _int, _i32p, _int, _f32p, _i32p, _int, _int, _float, _u8p],
    "rn_local_shape_diameter": [_f32p, _int, _i32p, _int, _f32p, _i32p, _int, _int, _f32p],
    "rn_medial_offset": [_f32p, _int, _i32p, _int, _f32p, _i32p, _int, _int, _f32p, _f32p],
    "rn_vertex_thickness": [_f32p, _int, _i32p, _int, _float, _f32p, _f32p],
    "rn_mean_shift": [_f32p, _f32p, _int, _float, _float, _int, _float, _int, _f32p, _f32p, _i32ref],
    "rn_minimum_spanning_tree": [_f32p, _int, _int, _f32p, _int, _i32p],
    "rn_skin_features": [_f32p, _int, _f32p, _i32p, _int, _f32p, _int, _i32p, _f32p],
    "rn_skin_postprocess": [_i32p, _int, _int, _f32p, _int, _float, _int, _f32p],
    "rn_top_influences": [_f32p, _int, _int, _int, _i32p, _f32p],
    "rn_bone_heat": [_f32p, _int, _i32p, _int, _f32p, _i32p, _int, _f32p],
    "rn_leaf_tails": [_f32p, _int, _i32p, _int, _f32p, _i32p, _int, _float, _float, _f32p],
}


class RignetCoreError(RuntimeError):
    """A non-OK status from the core; .status is the rn_status value, .name its enum name."""

    def __init__(self, function: str, status: int, detail: str = ""):
        self.function, self.status = function, status
        self.name = _lib.rn_status_name(status).decode()
        message = _lib.rn_status_message(status).decode()
        super().__init__(f"{function}: {message} ({self.name}){detail}")


def _load():
    path = os.environ.get("RIGNET_CORE_LIB", str(_DEFAULT_LIB))
    if not Path(path).exists():
        raise ImportError(f"rignet_core: {path} not found; build it with scripts/build-native")
    lib = ctypes.CDLL(path)
    lib.rn_status_name.restype = lib.rn_status_message.restype = ctypes.c_char_p
    lib.rn_status_name.argtypes = lib.rn_status_message.argtypes = [_int]
    for name, argtypes in _SIGNATURES.items():
        fn = getattr(lib, name, None)
        if fn is not None:  # a function not built yet fails only when called
            fn.argtypes, fn.restype = argtypes, _int
    return lib


_lib = _load()


def _call(name: str, *args, detail=lambda: ""):
    fn = getattr(_lib, name, None)
    if fn is None:
        raise RignetCoreError(name, 9, " (not in this build of the core)")
    status = fn(*args)
    if status != 0:
        raise RignetCoreError(name, status, detail())


def _points(a) -> np.ndarray:
    a = np.ascontiguousarray(a, dtype=np.float32)
    if a.size == 0:
        return a.reshape(0, 3)
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f"expected an N x 3 array, got shape {a.shape}")
    return a


def _faces(a) -> np.ndarray:
    a = np.ascontiguousarray(a, dtype=np.int32)
    if a.size == 0:
        return a.reshape(0, 3)
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f"expected an F x 3 index array, got shape {a.shape}")
    return a


def _ints(a) -> np.ndarray:
    return np.ascontiguousarray(a, dtype=np.int32).reshape(-1)


def _floats(a) -> np.ndarray:
    return np.ascontiguousarray(a, dtype=np.float32).reshape(-1)


# ---- 1. ingest and repair -----------------------------------------------------------------------

def repair_mesh(V, F, weld_tolerance: float = 0.0):
    """-> (V #V' x 3, F #F' x 3, vertex_map #V, report dict). Raises RignetCoreError with the
    offending element in .report when the mesh is refused."""
    V, F = _points(V), _faces(F)
    V_out = np.zeros((max(len(V), 1), 3), np.float32)
    F_out = np.zeros((max(len(F), 1), 3), np.int32)
    vmap = np.zeros(max(len(V), 1), np.int32)
    report = np.zeros(len(REPORT_FIELDS), np.int32)
    status = _lib.rn_repair_mesh(V, len(V), F, len(F), weld_tolerance, V_out, F_out, vmap, report)
    info = dict(zip(REPORT_FIELDS, report.tolist()))
    if status != 0:
        err = RignetCoreError("rn_repair_mesh", status, f" at element {info['bad_element']}")
        err.report = info
        raise err
    return V_out[: info["vertices"]], F_out[: info["faces"]], vmap[: len(V)], info


def bounding_box(V) -> np.ndarray:
    V = _points(V)
    box = np.zeros(6, np.float32)
    _call("rn_bounding_box", V, len(V), box)
    return box


def connected_components(F, n_vertices: int):
    """-> (component id #V, count)."""
    F = _faces(F)
    comp = np.zeros(max(n_vertices, 1), np.int32)
    count = ctypes.c_int(0)
    _call("rn_connected_components", F, len(F), n_vertices, comp, ctypes.byref(count))
    return comp[:n_vertices], count.value


# ---- 2. normalisation ---------------------------------------------------------------------------

def normalization(V) -> np.ndarray:
    """-> transform float[4] = (s, cx, ymin, cz)."""
    V = _points(V)
    t = np.zeros(4, np.float32)
    _call("rn_normalization", V, len(V), t)
    return t


def apply_normalization(P, transform) -> np.ndarray:
    P = _points(P)
    out = np.zeros_like(P)
    _call("rn_apply_normalization", P, len(P), _floats(transform), out)
    return out


def apply_denormalization(P, transform) -> np.ndarray:
    P = _points(P)
    out = np.zeros_like(P)
    _call("rn_apply_denormalization", P, len(P), _floats(transform), out)
    return out


def mirror_symmetry_errors(V, F) -> np.ndarray:
    V, F = _points(V), _faces(F)
    out = np.zeros(3, np.float32)
    _call("rn_mirror_symmetry_errors", V, len(V), F, len(F), out)
    return out


def ground_contact(V, F, slab: float) -> np.ndarray:
    """-> 6 x 4: per down direction (-x, +x, -y, +y, -z, +z) contact, footprint, height, centroid."""
    V, F = _points(V), _faces(F)
    out = np.zeros((6, 4), np.float32)
    _call("rn_ground_contact", V, len(V), F, len(F), slab, out)
    return out


# ---- 3. simplification and transfer -------------------------------------------------------------

def simplify(V, F, target_vertices: int):
    """-> (V #V' x 3, F #F' x 3) with #V' <= target_vertices."""
    V, F = _points(V), _faces(F)
    V_out = np.zeros((max(len(V), 1), 3), np.float32)
    F_out = np.zeros((max(len(F), 1), 3), np.int32)
    nv, nf = ctypes.c_int(0), ctypes.c_int(0)
    _call("rn_simplify", V, len(V), F, len(F), target_vertices, V_out, F_out,
          ctypes.byref(nv), ctypes.byref(nf))
    return V_out[: nv.value], F_out[: nf.value]


def closest_points(V, F, P):
    """-> (face #P, bary #P x 3, dist #P)."""
    V, F, P = _points(V), _faces(F), _points(P)
    face = np.zeros(max(len(P), 1), np.int32)
    bary = np.zeros((max(len(P), 1), 3), np.float32)
    dist = np.zeros(max(len(P), 1), np.float32)
    _call("rn_closest_points", V, len(V), F, len(F), P, len(P), face, bary, dist)
    return face[: len(P)], bary[: len(P)], dist[: len(P)]


def interpolate_attributes(F, A, face, bary) -> np.ndarray:
    """A: #V x C per-vertex attributes -> #P x C at the given surface points."""
    F = _faces(F)
    A = np.ascontiguousarray(A, dtype=np.float32)
    A2 = A.reshape(len(A), -1)
    face = _ints(face)
    bary = _points(bary)
    out = np.zeros((max(len(face), 1), A2.shape[1]), np.float32)
    _call("rn_interpolate_attributes", F, len(F), np.ascontiguousarray(A2), len(A2), A2.shape[1],
          face, bary, len(face), out)
    return out[: len(face)]


# ---- 4. neighbourhoods and geodesics ------------------------------------------------------------

def one_ring(F, n_vertices: int, k: int) -> np.ndarray:
    """-> #V x k neighbour indices, padded with the vertex itself."""
    F = _faces(F)
    out = np.zeros((max(n_vertices, 1), k), np.int32)
    _call("rn_one_ring", F, len(F), n_vertices, k, out)
    return out[:n_vertices]


def geodesic_distances(V, F, sources) -> np.ndarray:
    """-> #S x #V edge-path distances (unreachable: 8 + Euclidean)."""
    V, F, sources = _points(V), _faces(F), _ints(sources)
    out = np.zeros((max(len(sources), 1), len(V)), np.float32)
    _call("rn_geodesic_distances", V, len(V), F, len(F), sources, len(sources), out)
    return out[: len(sources)]


def geodesic_neighbors(V, F, radius: float = 0.06, k: int = 11, seed: int = 0) -> np.ndarray:
    """-> #V x k: self first, then up to k-1 vertices within the geodesic radius, padded with self."""
    V, F = _points(V), _faces(F)
    out = np.zeros((max(len(V), 1), k), np.int32)
    _call("rn_geodesic_neighbors", V, len(V), F, len(F), radius, k, seed, out)
    return out[: len(V)]


# ---- 5. rays and inside -------------------------------------------------------------------------

def ray_cast(V, F, origins, dirs):
    """-> (t #R, +inf when no hit; face #R, -1 when no hit)."""
    V, F, O, D = _points(V), _faces(F), _points(origins), _points(dirs)
    t = np.zeros(max(len(O), 1), np.float32)
    face = np.zeros(max(len(O), 1), np.int32)
    _call("rn_ray_cast", V, len(V), F, len(F), O, D, len(O), t, face)
    return t[: len(O)], face[: len(O)]


def inside(V, F, P) -> np.ndarray:
    """-> #P bool."""
    V, F, P = _points(V), _faces(F), _points(P)
    out = np.zeros(max(len(P), 1), np.uint8)
    _call("rn_inside", V, len(V), F, len(F), P, len(P), out)
    return out[: len(P)].astype(bool)


def segment_outside_fraction(V, F, A, B, samples: int = 10) -> np.ndarray:
    V, F, A, B = _points(V), _faces(F), _points(A), _points(B)
    out = np.zeros(max(len(A), 1), np.float32)
    _call("rn_segment_outside_fraction", V, len(V), F, len(F), A, B, len(A), samples, out)
    return out[: len(A)]


def bones_in_pieces(V, F, component, n_pieces: int, J, parents, samples: int = 16) -> np.ndarray:
    """-> (bones, joints), #pieces x #J bool each: the segment parents[j] -> j passes inside piece c
    (False for the root); joint j lies inside piece c."""
    V, F, J, parents = _points(V), _faces(F), _points(J), _ints(parents)
    component, n = _ints(component), n_pieces * len(J)
    bones, joints = np.zeros(max(n, 1), np.uint8), np.zeros(max(n, 1), np.uint8)
    _call("rn_bones_in_pieces", V, len(V), F, len(F), component, n_pieces, J, parents, len(J), samples, bones, joints)
    return (bones[:n].reshape(n_pieces, len(J)).astype(bool), joints[:n].reshape(n_pieces, len(J)).astype(bool))


# ---- 6. volumetric geodesic, attention, shape diameter ------------------------------------------

def volumetric_geodesic(V, F, J, parents) -> np.ndarray:
    """-> #V x #J distances from every vertex to every joint's bone."""
    V, F, J, parents = _points(V), _faces(F), _points(J), _ints(parents)
    out = np.zeros((max(len(V), 1), max(len(J), 1)), np.float32)
    _call("rn_volumetric_geodesic", V, len(V), F, len(F), J, parents, len(J), out)
    return out[: len(V), : len(J)]


def attention_mask(V, F, J, parents, n_rays: int = 14, radius: float = 0.02) -> np.ndarray:
    """-> #V bool: near the hits of the joints' ray fans."""
    V, F, J, parents = _points(V), _faces(F), _points(J), _ints(parents)
    out = np.zeros(max(len(V), 1), np.uint8)
    _call("rn_attention_mask", V, len(V), F, len(F), J, parents, len(J), n_rays, radius, out)
    return out[: len(V)].astype(bool)


def local_shape_diameter(V, F, J, parents, n_rays: int = 14) -> np.ndarray:
    """-> #J, NaN for a joint none of whose rays hit."""
    V, F, J, parents = _points(V), _faces(F), _points(J), _ints(parents)
    out = np.zeros(max(len(J), 1), np.float32)
    _call("rn_local_shape_diameter", V, len(V), F, len(F), J, parents, len(J), n_rays, out)
    return out[: len(J)]


def medial_offset(V, F, J, parents, n_rays: int = 16):
    """-> (offset #J, from the cross-section's centre over its half-width: 0 on the centre line, +inf
    outside the surface; radius #J, the mean half-chord, NaN outside). NaN, NaN where no pair hit."""
    V, F, J, parents = _points(V), _faces(F), _points(J), _ints(parents)
    offset = np.zeros(max(len(J), 1), np.float32)
    radius = np.zeros(max(len(J), 1), np.float32)
    _call("rn_medial_offset", V, len(V), F, len(F), J, parents, len(J), n_rays, offset, radius)
    return offset[: len(J)], radius[: len(J)]


def vertex_thickness(V, F, max_thickness: float = 1.0):
    """-> (normals #V x 3, outward; thickness #V, along -normal to the far side, 0 when open)."""
    V, F = _points(V), _faces(F)
    normals = np.zeros((max(len(V), 1), 3), np.float32)
    thickness = np.zeros(max(len(V), 1), np.float32)
    _call("rn_vertex_thickness", V, len(V), F, len(F), max_thickness, normals, thickness)
    return normals[: len(V)], thickness[: len(V)]


# ---- 7. mean shift ------------------------------------------------------------------------------

def mean_shift(P, w, bandwidth: float = 0.04, step: float = 0.3, max_iters: int = 40,
               density_threshold: float = 1e-5, symmetric: bool = True):
    """-> (modes #M x 3, density share #M)."""
    P, w = _points(P), _floats(w)
    cap = max(2 * len(P), 1)
    modes = np.zeros((cap, 3), np.float32)
    dens = np.zeros(cap, np.float32)
    n = ctypes.c_int(0)
    _call("rn_mean_shift", P, w, len(P), bandwidth, step, max_iters, density_threshold,
          int(symmetric), modes, dens, ctypes.byref(n))
    return modes[: n.value], dens[: n.value]


# ---- 8. connectivity and skinning ---------------------------------------------------------------

def minimum_spanning_tree(cost, root: int, J=None, symmetric: bool = False) -> np.ndarray:
    """cost: #J x #J -> parents #J (-1 at the root)."""
    cost = np.ascontiguousarray(cost, dtype=np.float32)
    n = cost.shape[0]
    J = _points(J if J is not None else np.zeros((n, 3)))
    out = np.zeros(max(n, 1), np.int32)
    _call("rn_minimum_spanning_tree", cost.reshape(-1), n, root, J, int(symmetric), out)
    return out[:n]


def skin_features(V, J, parents, D, k: int = 5):
    """-> (bones #V x k, features #V x (3 + 8k))."""
    V, J, parents = _points(V), _points(J), _ints(parents)
    D = np.ascontiguousarray(D, dtype=np.float32)
    bones = np.zeros((max(len(V), 1), k), np.int32)
    feats = np.zeros((max(len(V), 1), 3 + 8 * k), np.float32)
    _call("rn_skin_features", V, len(V), J, parents, len(J), D.reshape(-1), k, bones, feats)
    return bones[: len(V)], feats[: len(V)]


def skin_postprocess(F, W, relative_threshold: float = 0.35, smooth_iterations: int = 1):
    F = _faces(F)
    W = np.ascontiguousarray(W, dtype=np.float32)
    out = np.zeros_like(W)
    _call("rn_skin_postprocess", F, len(F), W.shape[0], W.reshape(-1), W.shape[1],
          relative_threshold, smooth_iterations, out.reshape(-1))
    return out


def bone_heat(V, F, J, parents) -> np.ndarray:
    """-> #V x #J bone heat weights (Baran and Popovic), rows summing to 1."""
    V, F, J, parents = _points(V), _faces(F), _points(J), _ints(parents)
    out = np.zeros((max(len(V), 1), max(len(J), 1)), np.float32)
    _call("rn_bone_heat", V, len(V), F, len(F), J, parents, len(J), out)
    return out[: len(V), : len(J)]


def leaf_tails(V, F, J, parents, surface_fraction: float, max_length: float) -> np.ndarray:
    """-> #J x 3: each inside leaf's bone tail (rn_leaf_tails), every other joint's own position."""
    V, F, J, parents = _points(V), _faces(F), _points(J), _ints(parents)
    out = np.zeros((max(len(J), 1), 3), np.float32)
    _call("rn_leaf_tails", V, len(V), F, len(F), J, parents, len(J), surface_fraction, max_length, out)
    return out[: len(J)]


def top_influences(W, k: int = 4):
    """-> (joints #V x k, weights #V x k) renormalised."""
    W = np.ascontiguousarray(W, dtype=np.float32)
    j = np.zeros((max(W.shape[0], 1), k), np.int32)
    w = np.zeros((max(W.shape[0], 1), k), np.float32)
    _call("rn_top_influences", W.reshape(-1), W.shape[0], W.shape[1], k, j, w)
    return j[: W.shape[0]], w[: W.shape[0]]
