// Per-vertex input of RigNet's skinning network (Xu et al. 2020, sec. 5): the k bones nearest to
// the vertex by volumetric geodesic distance, each described by its two ends, the inverse distance
// and whether it is a leaf. Layout of one features row (3 + 8k floats):
//   [vx vy vz | sx sy sz ex ey ez 1/d leaf] x k
// where bone b starts at joint b and ends at b's first child (lowest index), or at b for a leaf.
#include <algorithm>
#include <cmath>
#include <vector>
#include "check.h"
#include "guard.h"
#include "rignet_core.h"

namespace {

// first_child[j]: the lowest-index child of joint j, or -1 for a leaf.
std::vector<int> first_children(const int* parents, int nJ) {
  std::vector<int> first(nJ, -1);
  for (int j = 0; j < nJ; ++j) {
    int p = parents[j];
    if (p >= 0 && first[p] == -1) first[p] = j;  // j increases, so the first seen is the lowest
  }
  return first;
}

}  // namespace

extern "C" int rn_skin_features(const float* V, int nV, const float* J, const int* parents, int nJ,
                                const float* D, int k, int* bones_out, float* features_out) {
  return rn::guarded([&]() -> int {
    if (nV <= 0 || !D || !bones_out || !features_out || k < 1 || k > 64)
      return RN_ERR_INVALID_ARGUMENT;
    int s = rn::check_points(V, nV);
    if (s != RN_OK) return s;
    s = rn::check_skeleton(J, parents, nJ);
    if (s != RN_OK) return s;
    const long nD = static_cast<long>(nV) * nJ;
    for (long i = 0; i < nD; ++i)
      if (!std::isfinite(D[i])) return RN_ERR_NON_FINITE;

    const std::vector<int> first = first_children(parents, nJ);
    const int m = std::min(k, nJ);
    const int row_size = 3 + 8 * k;
    std::vector<int> order(nJ);
    for (long v = 0; v < nV; ++v) {
      const float* d = D + v * nJ;
      for (int j = 0; j < nJ; ++j) order[j] = j;
      // Nearest first; equal distances go to the lower joint index so the order is reproducible.
      std::partial_sort(order.begin(), order.begin() + m, order.end(),
                        [d](int a, int b) { return d[a] < d[b] || (d[a] == d[b] && a < b); });
      int* bones = bones_out + v * k;
      float* row = features_out + v * row_size;
      row[0] = V[3 * v];
      row[1] = V[3 * v + 1];
      row[2] = V[3 * v + 2];
      for (int i = 0; i < k; ++i) {
        const int b = order[std::min(i, m - 1)];  // fewer joints than k: repeat the farthest
        const int e = first[b] >= 0 ? first[b] : b;
        bones[i] = b;
        float* f = row + 3 + 8 * i;
        for (int c = 0; c < 3; ++c) {
          f[c] = J[3 * b + c];
          f[3 + c] = J[3 * e + c];
        }
        f[6] = 1.0f / std::max(d[b], 1e-6f);
        f[7] = first[b] < 0 ? 1.0f : 0.0f;
      }
    }
    return RN_OK;
  });
}
