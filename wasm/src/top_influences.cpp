// The k largest skinning influences per vertex, renormalised: what glTF's JOINTS_n / WEIGHTS_n
// attributes hold (4 per set).
#include <algorithm>
#include <cmath>
#include <vector>
#include "guard.h"
#include "rignet_core.h"

namespace {

// Writes row v: the k largest of w (#J, negatives read as 0), largest first, ties to the lower
// joint index; slots without positive weight are joint 0, weight 0; an all-zero row becomes
// (joint 0, weight 1) so that every vertex follows some joint.
void top_of_row(const float* w, int nJ, int k, std::vector<int>& order, int* joints,
                float* weights) {
  auto value = [&](int j) { return w[j] > 0.0f ? w[j] : 0.0f; };
  int m = std::min(k, nJ);
  order.resize(nJ);
  for (int j = 0; j < nJ; ++j) order[j] = j;
  std::partial_sort(order.begin(), order.begin() + m, order.end(), [&](int a, int b) {
    float va = value(a), vb = value(b);
    return va > vb || (va == vb && a < b);
  });
  double sum = 0.0;
  for (int i = 0; i < m; ++i) sum += value(order[i]);
  for (int i = 0; i < k; ++i) {
    joints[i] = 0;
    weights[i] = 0.0f;
  }
  if (sum <= 0.0) {
    weights[0] = 1.0f;  // joints[0] = 0: the first joint, as an all-zero row's largest
    return;
  }
  for (int i = 0; i < m; ++i) {
    float x = value(order[i]);
    if (x <= 0.0f) break;  // sorted: the rest are zero too
    joints[i] = order[i];
    weights[i] = static_cast<float>(x / sum);
  }
}

}  // namespace

extern "C" int rn_top_influences(const float* W, int nV, int nJ, int k, int* joints_out,
                                 float* weights_out) {
  return rn::guarded([&]() -> int {
    if (nV < 0 || nJ <= 0 || k < 1 || k > 64) return RN_ERR_INVALID_ARGUMENT;
    if (nV > RN_MAX_VERTICES) return RN_ERR_TOO_LARGE;
    if (nJ > RN_MAX_JOINTS) return RN_ERR_TOO_LARGE;
    if (nV > 0 && (!W || !joints_out || !weights_out)) return RN_ERR_INVALID_ARGUMENT;
    const long n = static_cast<long>(nV) * nJ;
    for (long i = 0; i < n; ++i)
      if (!std::isfinite(W[i])) return RN_ERR_NON_FINITE;
    std::vector<int> order;
    for (long v = 0; v < nV; ++v)
      top_of_row(W + v * nJ, nJ, k, order, joints_out + v * k, weights_out + v * k);
    return RN_OK;
  });
}
