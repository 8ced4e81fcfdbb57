// Connected components of the vertex-face graph (rignet_core.h, rn_connected_components), by
// union-find with path halving and union by size: near-linear in #V + #F. RigNet gives pairs in
// different components the geodesic 8 + Euclidean, and repair reports the count.
#include <numeric>
#include <vector>

#include "face_check.h"
#include "guard.h"
#include "rignet_core.h"

namespace {

int find_root(std::vector<int>& parent, int v) {
  while (parent[v] != v) {
    parent[v] = parent[parent[v]];
    v = parent[v];
  }
  return v;
}

void unite(std::vector<int>& parent, std::vector<int>& size, int a, int b) {
  a = find_root(parent, a);
  b = find_root(parent, b);
  if (a == b) return;
  if (size[a] < size[b]) std::swap(a, b);
  parent[b] = a;
  size[a] += size[b];
}

}  // namespace

int rn_connected_components(const int* F, int nF, int nV, int* component_out, int* count_out) {
  return rn::guarded([&]() -> int {
    int s = rn::check_faces(F, nF, nV);
    if (s != RN_OK) return s;
    if (!component_out || !count_out) return RN_ERR_INVALID_ARGUMENT;
    std::vector<int> parent(nV), size(nV, 1);
    std::iota(parent.begin(), parent.end(), 0);
    for (int f = 0; f < nF; ++f) {
      unite(parent, size, F[3 * f], F[3 * f + 1]);
      unite(parent, size, F[3 * f], F[3 * f + 2]);
    }
    // Number components in order of their first vertex.
    std::vector<int> id_of_root(nV, -1);
    int count = 0;
    for (int v = 0; v < nV; ++v) {
      int r = find_root(parent, v);
      if (id_of_root[r] < 0) id_of_root[r] = count++;
      component_out[v] = id_of_root[r];
    }
    *count_out = count;
    return RN_OK;
  });
}
