// Skin post-processing as in RigNet (Xu et al. 2020, sec. 5 and the reference's post_filter):
// average each vertex's weights over its one-ring, drop weights below a fraction of the vertex's
// largest, renormalise. Smoothing removes the speckle a per-vertex network leaves; the relative
// cut keeps the number of influences small (glTF carries 4 or 8).
#include <algorithm>
#include <cmath>
#include <vector>
#include "guard.h"
#include "rignet_core.h"
#include "vertex_adjacency.h"

namespace {

// One smoothing pass: row v of out (#V x #J) is the mean of the rows of v's one-ring neighbours,
// v itself excluded (as the reference does); a vertex without neighbours keeps its row.
void average_over_one_ring(const rn::VertexAdjacency& adj, const std::vector<float>& in, int nJ,
                           std::vector<float>& out) {
  const int nV = static_cast<int>(adj.start.size()) - 1;
  std::vector<double> acc(nJ);
  for (int v = 0; v < nV; ++v) {
    float* dst = out.data() + static_cast<long>(v) * nJ;
    const int n = adj.count(v);
    if (n == 0) {
      std::copy_n(in.data() + static_cast<long>(v) * nJ, nJ, dst);
      continue;
    }
    std::fill(acc.begin(), acc.end(), 0.0);
    const int* nbr = adj.of(v);
    for (int i = 0; i < n; ++i) {
      const float* row = in.data() + static_cast<long>(nbr[i]) * nJ;
      for (int j = 0; j < nJ; ++j) acc[j] += row[j];
    }
    for (int j = 0; j < nJ; ++j) dst[j] = static_cast<float>(acc[j] / n);
  }
}

// Drops weights below relative_threshold x the row's largest (strictly below, as the reference)
// and renormalises; a row left without weight becomes one-hot at its largest entry (lowest index
// on ties), so no vertex is left unskinned.
void threshold_and_normalise(float* row, int nJ, float relative_threshold) {
  int best = 0;
  for (int j = 1; j < nJ; ++j)
    if (row[j] > row[best]) best = j;
  const float cut = relative_threshold * row[best];
  double sum = 0.0;
  for (int j = 0; j < nJ; ++j) {
    if (row[j] < cut || row[j] <= 0.0f) row[j] = 0.0f;
    sum += row[j];
  }
  if (sum <= 0.0) {
    std::fill(row, row + nJ, 0.0f);
    row[best] = 1.0f;
    return;
  }
  for (int j = 0; j < nJ; ++j) row[j] = static_cast<float>(row[j] / sum);
}

}  // namespace

extern "C" int rn_skin_postprocess(const int* F, int nF, int nV, const float* W, int nJ,
                                   float relative_threshold, int smooth_iterations,
                                   float* W_out) {
  return rn::guarded([&]() -> int {
    if (nV <= 0 || nF < 0 || nJ <= 0 || !W || !W_out || (nF > 0 && !F))
      return RN_ERR_INVALID_ARGUMENT;
    if (nV > RN_MAX_VERTICES || nF > RN_MAX_FACES || nJ > RN_MAX_JOINTS) return RN_ERR_TOO_LARGE;
    if (!std::isfinite(relative_threshold)) return RN_ERR_NON_FINITE;
    if (relative_threshold < 0.0f || relative_threshold > 1.0f) return RN_ERR_INVALID_ARGUMENT;
    if (smooth_iterations < 0 || smooth_iterations > 1000) return RN_ERR_INVALID_ARGUMENT;
    for (long i = 0; i < 3L * nF; ++i)
      if (F[i] < 0 || F[i] >= nV) return RN_ERR_INDEX_OUT_OF_RANGE;
    const long n = static_cast<long>(nV) * nJ;
    std::vector<float> cur(static_cast<size_t>(n));
    for (long i = 0; i < n; ++i) {
      if (!std::isfinite(W[i])) return RN_ERR_NON_FINITE;
      cur[i] = W[i] > 0.0f ? W[i] : 0.0f;  // a negative weight means nothing: read as 0
    }
    if (smooth_iterations > 0) {
      const rn::VertexAdjacency adj = rn::vertex_adjacency(F, nF, nV);
      std::vector<float> next(static_cast<size_t>(n));
      for (int it = 0; it < smooth_iterations; ++it) {
        average_over_one_ring(adj, cur, nJ, next);
        cur.swap(next);
      }
    }
    for (long v = 0; v < nV; ++v)
      threshold_and_normalise(cur.data() + v * nJ, nJ, relative_threshold);
    std::copy(cur.begin(), cur.end(), W_out);  // W_out may alias W: written only now
    return RN_OK;
  });
}
