// Joints from RigNet's attention-weighted mean-shift (Xu et al. 2020, sec. 4; the reference's
// meanshift_cluster, density threshold, nms_meanshift and flip, in that order).
//
// Data points p_i (weights w_i > 0; points with w_i <= 0 take no part) and, for symmetric
// clustering, their mirror images (x -> -x) with the same weights. Seeds start at the data points
// and move: s <- s + step (m(s) - s), m(s) = sum_i w_i K(s, p_i) p_i / sum_i w_i K(s, p_i),
// K(q, p) = max(1 - |q - p|^2 / h^2, 0), until max_iters or until the sum of the shifts of all
// seeds falls below 1e-3. The converged seeds are weighed by their density share, thresholded and
// thinned by non-maximum suppression into modes; symmetric runs then snap and mirror them.
//
// The steps, one file each (mean_shift.h): the data binned into cells of h/8, the points of a bin
// starting as one seed (mean_shift_bins.cpp); the iteration, merging seeds as they meet
// (mean_shift_seeds.cpp) over per-cell kernel lists (mean_shift_kernel.h); the shares, the
// suppression and the mirroring (mean_shift_modes.cpp). This file checks the arguments, chooses
// the grid and runs them.
#include <algorithm>
#include <cmath>
#include <vector>

#include "check.h"
#include "guard.h"
#include "mean_shift.h"
#include "rignet_core.h"

namespace {

using namespace rn::mean_shift;  // the steps (mean_shift.h)

constexpr double kBinFraction = 1.0 / 8.0;  // data bin size, in bandwidths
constexpr double kTinyBandwidth = 1e-9;     // h below this x extent acts as h = 0

// rn_mean_shift_thresholds with its arguments checked: the seeds converge once, then each
// threshold keeps its own modes.
int mean_shift_at_thresholds(const float* P, const float* w, int nP, float bandwidth, float step,
                             int max_iters, const float* thresholds, int nT, int symmetric,
                             float* modes_out, float* density_out, int* nModes_out) {
  // Bounding box of the data (mirrored included) decides the grid origin and a tiny h.
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  bool any = false;
  for (int i = 0; i < nP; ++i) {
    if (!(w[i] > 0.0f)) continue;
    for (int c = 0; c < 3; ++c) {
      double x = P[3 * i + c];
      if (!any || x < lo[c]) lo[c] = x;
      if (!any || x > hi[c]) hi[c] = x;
    }
    any = true;
  }
  if (!any) return RN_OK;  // no point with weight: no joint
  if (symmetric) {
    const double m = std::max(std::fabs(lo[0]), std::fabs(hi[0]));
    lo[0] = -m;
    hi[0] = m;
  }
  const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  double h = bandwidth;
  if (h <= kTinyBandwidth * extent) h = 0.0;
  // x measured from 0 when symmetric, so the bins are mirror images of each other.
  const double origin[3] = {symmetric ? 0.0 : lo[0], lo[1], lo[2]};

  std::vector<double> X, W;
  gather_data(P, w, nP, symmetric != 0, h == 0.0, X, W);
  std::vector<Seed> seeds;
  if (h > 0.0) {
    // The points of one bin start as one seed at its centroid (they would move as one).
    std::vector<double> C, CW, count;
    std::vector<int> twin;
    bin_data(X, W, origin, h * kBinFraction, C, CW, count, symmetric ? &twin : nullptr);
    for (size_t b = 0; b < CW.size(); ++b) {
      seeds.push_back({{C[3 * b], C[3 * b + 1], C[3 * b + 2]}, count[b], CW[b]});
      if (symmetric) seeds.back().twin = twin[b];
    }
    shift_seeds(seeds, C, CW, twin, origin, h, step, max_iters);
  } else {
    for (size_t i = 0; i < W.size(); ++i)
      seeds.push_back({{X[3 * i], X[3 * i + 1], X[3 * i + 2]}, 1.0, W[i]});
  }
  const std::vector<double> share = seed_shares(seeds, origin, h);
  const size_t capacity = 2 * static_cast<size_t>(nP);  // the header's promise; never reached
  for (int t = 0; t < nT; ++t) {
    std::vector<Mode> modes = suppress_non_maxima(seeds, share, thresholds[t], origin, h);
    if (symmetric) modes = symmetrize(modes);
    const size_t n = std::min(modes.size(), capacity);  // in practice, kept as a guard
    float* out = modes_out + 3 * capacity * t;
    for (size_t i = 0; i < n; ++i) {
      for (int c = 0; c < 3; ++c) out[3 * i + c] = static_cast<float>(modes[i].p[c]);
      density_out[capacity * t + i] = static_cast<float>(modes[i].share);
    }
    nModes_out[t] = static_cast<int>(n);
  }
  return RN_OK;
}

}  // namespace

extern "C" int rn_mean_shift_thresholds(const float* P, const float* w, int nP, float bandwidth,
                                        float step, int max_iters, const float* thresholds, int nT,
                                        int symmetric, float* modes_out, float* density_out,
                                        int* nModes_out) {
  return rn::guarded([&]() -> int {
    if (!nModes_out || nT < 1 || nT > RN_MAX_THRESHOLDS || !thresholds) return RN_ERR_INVALID_ARGUMENT;
    std::fill(nModes_out, nModes_out + nT, 0);
    int s = rn::check_points(P, nP);
    if (s != RN_OK) return s;
    if (nP > 0 && (!w || !modes_out || !density_out)) return RN_ERR_INVALID_ARGUMENT;
    for (int i = 0; i < nP; ++i)
      if (!std::isfinite(w[i])) return RN_ERR_NON_FINITE;
    if (!std::isfinite(bandwidth) || !std::isfinite(step)) return RN_ERR_NON_FINITE;
    for (int t = 0; t < nT; ++t) {
      if (!std::isfinite(thresholds[t])) return RN_ERR_NON_FINITE;
      if (thresholds[t] < 0.0f || thresholds[t] > 1.0f) return RN_ERR_INVALID_ARGUMENT;
    }
    if (bandwidth < 0.0f || !(step > 0.0f) || step > 1.0f || max_iters < 0 || max_iters > 100000)
      return RN_ERR_INVALID_ARGUMENT;
    return mean_shift_at_thresholds(P, w, nP, bandwidth, step, max_iters, thresholds, nT, symmetric,
                                    modes_out, density_out, nModes_out);
  });
}

extern "C" int rn_mean_shift(const float* P, const float* w, int nP, float bandwidth, float step,
                             int max_iters, float density_threshold, int symmetric,
                             float* modes_out, float* density_out, int* nModes_out) {
  return rn_mean_shift_thresholds(P, w, nP, bandwidth, step, max_iters, &density_threshold, 1,
                                  symmetric, modes_out, density_out, nModes_out);
}
