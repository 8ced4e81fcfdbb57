// The joints RigNet's attention-weighted mean-shift reports (Xu et al. 2020, sec. 4; the
// reference's density threshold, nms_meanshift and flip, in that order; mean_shift.h): the modes
// picked from the converged seeds.
//
// Density share (the reference's normalisation, which its default threshold 1e-5 is set for):
// with s_1..s_N the converged seeds, density(s) = sum_t w_t K(s, s_t) and
// share(s) = density(s) / sum_t density(s_t). With unit weights this is exactly the reference's
// figure; the shares of all N seeds sum to 1, so one seed of a cluster of m seeds among clusters
// of sizes m_c has share about m / sum m_c^2: 1e-5 removes clusters of one or two stray seeds. A
// seed whose share is below the threshold is dropped; the rest go through non-maximum suppression
// (densest first, lowest seed first on ties; a kept mode removes every other seed closer than h)
// and each kept mode reports its seed's share.
#include <algorithm>
#include <cmath>
#include <vector>

#include "cell_grid.h"
#include "mean_shift.h"

namespace rn {
namespace mean_shift {

namespace {

double squared_distance(const double* a, const double* b) {
  double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}

}  // namespace

// h = 0: every point is its own joint, so density(s) is the seed's own weight (share = w / sum w).
std::vector<double> seed_shares(const std::vector<Seed>& seeds, const double* origin, double h) {
  const int n = static_cast<int>(seeds.size());
  std::vector<double> density(n, 0.0);
  if (h > 0.0) {
    std::vector<double> S(3 * static_cast<size_t>(n));
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) S[3 * i + c] = seeds[i].p[c];
    const CellGrid grid(S.data(), n, origin, h);
    const double h2 = h * h;
    // Per cell of the grid: the seeds of the 27 cells around it gathered once (x, y, z, weight),
    // then a branch-free sum for each seed of the cell.
    std::vector<double> near;
    for (int c = 0; c < grid.index.size(); ++c) {
      near.clear();
      grid.around(&S[3 * grid.items[grid.start[c]]], 1, [&](int t) {
        near.insert(near.end(), {S[3 * t], S[3 * t + 1], S[3 * t + 2], seeds[t].weight});
      });
      for (int q = grid.start[c]; q < grid.start[c + 1]; ++q) {
        const int i = grid.items[q];
        double d = 0.0;
        for (size_t r = 0; r < near.size(); r += 4) {
          const double k = h2 - squared_distance(&S[3 * i], &near[r]);
          d += near[r + 3] * (k > 0.0 ? k : 0.0);
        }
        density[i] = d / h2;
      }
    }
  } else {
    for (int i = 0; i < n; ++i) density[i] = seeds[i].weight;
  }
  double total = 0.0;
  for (int i = 0; i < n; ++i) total += seeds[i].count * density[i];
  for (int i = 0; i < n; ++i) density[i] = total > 0.0 ? density[i] / total : 0.0;
  return density;
}

std::vector<Mode> suppress_non_maxima(const std::vector<Seed>& seeds,
                                      const std::vector<double>& share, double threshold,
                                      const double* origin, double h) {
  std::vector<int> cand;
  for (int i = 0; i < static_cast<int>(seeds.size()); ++i)
    if (share[i] >= threshold) cand.push_back(i);
  std::stable_sort(cand.begin(), cand.end(), [&](int a, int b) { return share[a] > share[b]; });
  std::vector<Mode> modes;
  if (h <= 0.0) {  // nothing is closer than 0
    for (int i : cand) modes.push_back({{seeds[i].p[0], seeds[i].p[1], seeds[i].p[2]}, share[i]});
    return modes;
  }
  const int n = static_cast<int>(cand.size());
  std::vector<double> S(3 * static_cast<size_t>(n));
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) S[3 * i + c] = seeds[cand[i]].p[c];
  const CellGrid grid(S.data(), n, origin, h);
  std::vector<char> suppressed(n, 0);
  const double h2 = h * h;
  for (int i = 0; i < n; ++i) {
    if (suppressed[i]) continue;
    modes.push_back({{S[3 * i], S[3 * i + 1], S[3 * i + 2]}, share[cand[i]]});
    grid.around(&S[3 * i], 1, [&](int t) {
      if (squared_distance(&S[3 * i], &S[3 * t]) < h2) suppressed[t] = 1;
    });
  }
  return modes;
}

std::vector<Mode> symmetrize(const std::vector<Mode>& modes) {
  std::vector<Mode> out;
  for (Mode m : modes) {
    if (std::fabs(m.p[0]) <= kPlaneTolerance) {
      m.p[0] = 0.0;
      out.push_back(m);
    } else if (m.p[0] > 0.0) {
      out.push_back(m);
      m.p[0] = -m.p[0];
      out.push_back(m);
    }
  }
  return out;
}

}  // namespace mean_shift
}  // namespace rn
