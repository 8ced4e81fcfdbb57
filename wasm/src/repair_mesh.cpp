// Mesh repair before rigging: weld coincident vertices, drop degenerate and duplicate faces and
// unreferenced vertices, and report what was found (rignet_core.h, rn_repair_mesh).
//
// Game and glTF meshes arrive split at UV and normal seams, so one surface point is often several
// vertices; RigNet's graph features (one-ring, geodesics) need them welded. Welding uses a
// spatial hash with cells of the tolerance, so it is linear in #V. The earliest vertex of a
// cluster is its representative and keeps its position; later ones within tolerance of a
// representative merge into it (no chaining through non-representatives).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "check.h"
#include "guard.h"
#include "rignet_core.h"
#include "spatial_hash.h"
#include "vec3.h"

namespace {

using rn::Vec3;

// Exact-duplicate key: the coordinates' bit patterns (-0 folded onto +0).
struct ExactKey {
  uint32_t b[3];
  bool operator==(const ExactKey& o) const {
    return b[0] == o.b[0] && b[1] == o.b[1] && b[2] == o.b[2];
  }
};
struct ExactKeyHash {
  size_t operator()(const ExactKey& k) const {
    uint64_t h = k.b[0] * 0x9E3779B97F4A7C15ull;
    h ^= (k.b[1] + 0x632BE59BD9B4E019ull) * 0xC2B2AE3D27D4EB4Full;
    h ^= (k.b[2] + 0x85EBCA77C2B2AE63ull) * 0x165667B19E3779F9ull;
    return static_cast<size_t>(h ^ (h >> 29));
  }
};

ExactKey exact_key(const float* p) {
  ExactKey k;
  for (int i = 0; i < 3; ++i) {
    float f = p[i] + 0.0f;  // -0 + 0 = +0
    std::memcpy(&k.b[i], &f, 4);
  }
  return k;
}

// rep[v]: the representative vertex v is welded into (itself when it is one).
std::vector<int> weld_vertices(const float* V, int nV, double tolerance) {
  std::vector<int> rep(nV);
  if (tolerance <= 0) {
    std::unordered_map<ExactKey, int, ExactKeyHash> first;
    first.reserve(static_cast<size_t>(nV));
    for (int v = 0; v < nV; ++v) rep[v] = first.emplace(exact_key(V + 3 * v), v).first->second;
    return rep;
  }
  rn::SpatialHash grid(tolerance, nV);
  const double tol2 = tolerance * tolerance;
  for (int v = 0; v < nV; ++v) {
    Vec3 p = rn::load_vec3(V + 3 * v);
    int found = -1;
    grid.for_each_near(p, [&](int u) {
      if (rn::squared_norm(rn::load_vec3(V + 3 * u) - p) <= tol2 && (found < 0 || u < found))
        found = u;
      return true;
    });
    if (found >= 0) {
      rep[v] = found;
    } else {
      rep[v] = v;
      grid.insert(v, p);
    }
  }
  return rep;
}

uint64_t edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b);
}

// Boundary (used by one face) and non-manifold (more than two) edges of F (#F x 3).
void count_edge_kinds(const int* F, int nF, int* boundary, int* non_manifold) {
  std::vector<uint64_t> edges;
  edges.reserve(3 * static_cast<size_t>(nF));
  for (int f = 0; f < nF; ++f)
    for (int i = 0; i < 3; ++i) edges.push_back(edge_key(F[3 * f + i], F[3 * f + (i + 1) % 3]));
  std::sort(edges.begin(), edges.end());
  *boundary = *non_manifold = 0;
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i == 1) ++*boundary;
    if (j - i > 2) ++*non_manifold;
    i = j;
  }
}

struct FaceKeyHash {
  size_t operator()(const std::array<int, 3>& k) const {
    uint64_t h = static_cast<uint32_t>(k[0]) * 0x9E3779B97F4A7C15ull;
    h ^= (static_cast<uint32_t>(k[1]) + 0x632BE59BD9B4E019ull) * 0xC2B2AE3D27D4EB4Full;
    h ^= (static_cast<uint32_t>(k[2]) + 0x85EBCA77C2B2AE63ull) * 0x165667B19E3779F9ull;
    return static_cast<size_t>(h ^ (h >> 29));
  }
};

}  // namespace

int rn_repair_mesh(const float* V, int nV, const int* F, int nF, float weld_tolerance,
                   float* V_out, int* F_out, int* vertex_map, int* report) {
  return rn::guarded([&]() -> int {
    if (!report) return RN_ERR_INVALID_ARGUMENT;
    std::fill(report, report + RN_REPORT_SIZE, 0);
    report[RN_REPORT_BAD_ELEMENT] = -1;
    if (nV <= 0 || nF <= 0 || !V || !F) return RN_ERR_EMPTY_MESH;
    if (nV > RN_MAX_VERTICES || nF > RN_MAX_FACES) return RN_ERR_TOO_LARGE;
    if (!V_out || !F_out || !vertex_map) return RN_ERR_INVALID_ARGUMENT;
    for (int v = 0; v < nV; ++v)
      for (int i = 0; i < 3; ++i)
        if (!std::isfinite(V[3 * v + i])) {
          report[RN_REPORT_BAD_ELEMENT] = v;
          return RN_ERR_NON_FINITE;
        }
    for (int f = 0; f < nF; ++f)
      for (int i = 0; i < 3; ++i)
        if (F[3 * f + i] < 0 || F[3 * f + i] >= nV) {
          report[RN_REPORT_BAD_ELEMENT] = f;
          return RN_ERR_INDEX_OUT_OF_RANGE;
        }
    if (!std::isfinite(weld_tolerance)) return RN_ERR_NON_FINITE;
    if (weld_tolerance < 0) return RN_ERR_INVALID_ARGUMENT;

    // Bounding-box diagonal: the scale of the weld tolerance and of "zero area".
    Vec3 lo = rn::load_vec3(V), hi = lo;
    for (int v = 1; v < nV; ++v) {
      Vec3 p = rn::load_vec3(V + 3 * v);
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    const double diag = rn::norm(hi - lo);
    if (!(diag > 0) || !std::isfinite(diag)) return RN_ERR_DEGENERATE_MESH;

    // 1. Weld.
    std::vector<int> rep = weld_vertices(V, nV, weld_tolerance * diag);
    int welded = 0;
    for (int v = 0; v < nV; ++v) welded += rep[v] != v;

    // 2. Faces on representatives; drop degenerate, then duplicate (same vertex set) faces.
    const double min_area = 1e-12 * diag * diag;
    std::vector<int> kept;  // input face indices, in order
    kept.reserve(static_cast<size_t>(nF));
    std::unordered_set<std::array<int, 3>, FaceKeyHash> seen;
    seen.reserve(static_cast<size_t>(nF));
    int degenerate = 0, duplicate = 0;
    for (int f = 0; f < nF; ++f) {
      int a = rep[F[3 * f]], b = rep[F[3 * f + 1]], c = rep[F[3 * f + 2]];
      if (a == b || b == c || a == c) {
        ++degenerate;
        continue;
      }
      Vec3 pa = rn::load_vec3(V + 3 * a);
      double area = 0.5 * rn::norm(rn::cross(rn::load_vec3(V + 3 * b) - pa,
                                             rn::load_vec3(V + 3 * c) - pa));
      if (!(area >= min_area)) {
        ++degenerate;
        continue;
      }
      std::array<int, 3> key{a, b, c};
      std::sort(key.begin(), key.end());
      if (!seen.insert(key).second) {
        ++duplicate;
        continue;
      }
      kept.push_back(f);
    }
    report[RN_REPORT_WELDED] = welded;
    report[RN_REPORT_DEGENERATE_FACES] = degenerate;
    report[RN_REPORT_DUPLICATE_FACES] = duplicate;
    if (kept.empty()) return RN_ERR_DEGENERATE_MESH;

    // 3. Keep referenced representatives, in input order.
    std::vector<int> new_index(nV, -1);
    for (int f : kept)
      for (int i = 0; i < 3; ++i) new_index[rep[F[3 * f + i]]] = 0;  // mark
    int nV_out = 0;
    for (int v = 0; v < nV; ++v)
      if (new_index[v] == 0) {
        new_index[v] = nV_out;
        for (int i = 0; i < 3; ++i) V_out[3 * nV_out + i] = V[3 * v + i];
        ++nV_out;
      }
    int unreferenced = 0;
    for (int v = 0; v < nV; ++v) {
      vertex_map[v] = new_index[rep[v]];
      unreferenced += rep[v] == v && new_index[v] < 0;
    }
    const int nF_out = static_cast<int>(kept.size());
    for (int i = 0; i < nF_out; ++i)
      for (int k = 0; k < 3; ++k) F_out[3 * i + k] = new_index[rep[F[3 * kept[i] + k]]];

    // 4. Describe the result.
    std::vector<int> component(nV_out);
    int components = 0;
    int s = rn_connected_components(F_out, nF_out, nV_out, component.data(), &components);
    if (s != RN_OK) return s;
    count_edge_kinds(F_out, nF_out, &report[RN_REPORT_BOUNDARY_EDGES],
                     &report[RN_REPORT_NON_MANIFOLD_EDGES]);
    report[RN_REPORT_VERTICES] = nV_out;
    report[RN_REPORT_FACES] = nF_out;
    report[RN_REPORT_UNREFERENCED] = unreferenced;
    report[RN_REPORT_COMPONENTS] = components;
    return RN_OK;
  });
}
