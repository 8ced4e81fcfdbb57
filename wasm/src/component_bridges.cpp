// Internal: RigNet's nearest-neighbour links between separate pieces (component_bridges.h).
#include "component_bridges.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "spatial_hash.h"
#include "vec3.h"

namespace rn {

namespace {

int find_root(std::vector<int>& parent, int v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

std::vector<int> component_of(int nV, const int* F, int nF) {
  std::vector<int> parent(nV);
  std::iota(parent.begin(), parent.end(), 0);
  for (int f = 0; f < nF; ++f)
    for (int i = 1; i < 3; ++i) {
      int a = find_root(parent, F[3 * f]), b = find_root(parent, F[3 * f + i]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  for (int v = 0; v < nV; ++v) parent[v] = find_root(parent, v);
  return parent;
}

// Area-weighted vertex normals (unnormalised: only their directions are compared).
std::vector<Vec3> vertex_normals(const float* V, int nV, const int* F, int nF) {
  std::vector<Vec3> n(nV, Vec3{0, 0, 0});
  for (int f = 0; f < nF; ++f) {
    const Vec3 a = load_vec3(V + 3 * size_t(F[3 * f])), b = load_vec3(V + 3 * size_t(F[3 * f + 1])),
               c = load_vec3(V + 3 * size_t(F[3 * f + 2]));
    const Vec3 fn = cross(b - a, c - a);
    for (int i = 0; i < 3; ++i) n[F[3 * f + i]] = n[F[3 * f + i]] + fn;
  }
  return n;
}

}  // namespace

void append_component_bridges(const float* V, int nV, const int* F, int nF, int k,
                              std::vector<uint64_t>& half) {
  const std::vector<int> comp = component_of(nV, F, nF);
  bool several = false;
  for (int v = 0; v < nV && !several; ++v) several = comp[v] != comp[0];
  if (!several || k <= 0) return;

  // Cell side: twice the mean edge length, so the 27 cells around a vertex hold its k nearest
  // neighbours on any reasonably even mesh (RigNet's samples are evenly spaced by construction).
  double total = 0;
  for (int f = 0; f < nF; ++f)
    for (int i = 0; i < 3; ++i)
      total += norm(load_vec3(V + 3 * size_t(F[3 * f + i])) - load_vec3(V + 3 * size_t(F[3 * f + (i + 1) % 3])));
  const double h = nF > 0 && total > 0 ? 2.0 * total / (3.0 * nF) : 1.0;
  SpatialHash grid(h, nV);
  for (int v = 0; v < nV; ++v) grid.insert(v, load_vec3(V + 3 * size_t(v)));
  const std::vector<Vec3> normal = vertex_normals(V, nV, F, nF);

  std::vector<std::pair<double, int>> near;
  for (int v = 0; v < nV; ++v) {
    const Vec3 p = load_vec3(V + 3 * size_t(v));
    near.clear();
    grid.for_each_near(p, [&](int u) {
      if (u != v) near.emplace_back(squared_norm(load_vec3(V + 3 * size_t(u)) - p), u);
      return true;
    });
    const size_t take = std::min(near.size(), size_t(k));
    std::partial_sort(near.begin(), near.begin() + take, near.end());  // ties: lower index first
    for (size_t i = 0; i < take; ++i) {
      const int u = near[i].second;
      if (comp[u] == comp[v]) continue;
      const Vec3 &a = normal[v], &b = normal[u];
      const double na = norm(a), nb = norm(b);
      if (na > 0 && nb > 0 && dot(a, b) < -0.5 * na * nb) continue;
      half.push_back((uint64_t(uint32_t(v)) << 32) | uint32_t(u));
      half.push_back((uint64_t(uint32_t(u)) << 32) | uint32_t(v));
    }
  }
}

}  // namespace rn
