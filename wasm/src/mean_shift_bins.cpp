// The data of RigNet's attention-weighted mean-shift (Xu et al. 2020, sec. 4; mean_shift.h):
// the weighted points, mirrored for symmetric clustering, binned into cells of h/8. The kernel
// sees each bin's weighted centroid (an error below h/8 x sqrt 3 in distance), and the points of
// a bin start as one seed, so the cost follows the number of occupied bins, not of points.
// Symmetric runs also pair each bin with its exact mirror image, which lets the iteration shift
// only one seed of each mirror-image pair (mean_shift_seeds.cpp).
#include <cmath>
#include <vector>

#include "cell_grid.h"
#include "mean_shift.h"

namespace rn {
namespace mean_shift {

void gather_data(const float* P, const float* w, int nP, bool mirror, bool skip_plane_mirrors,
                 std::vector<double>& X, std::vector<double>& W) {
  for (int pass = 0; pass < (mirror ? 2 : 1); ++pass)
    for (int i = 0; i < nP; ++i) {
      if (!(w[i] > 0.0f)) continue;
      double x = P[3 * i];
      if (pass == 1 && skip_plane_mirrors && std::fabs(x) <= kPlaneTolerance) continue;
      X.push_back(pass == 1 ? -x : x);
      X.push_back(P[3 * i + 1]);
      X.push_back(P[3 * i + 2]);
      W.push_back(w[i]);
    }
}

void bin_data(const std::vector<double>& X, const std::vector<double>& W, const double* origin,
              double cell, std::vector<double>& C, std::vector<double>& CW,
              std::vector<double>& count, std::vector<int>* twin) {
  const int n = static_cast<int>(W.size());
  CellIndex index(n);
  std::vector<double> sum;
  std::vector<CellKey> keys;
  for (int i = 0; i < n; ++i) {
    const CellKey k = cell_of(&X[3 * i], origin, cell);
    const int id = index.insert(k);
    if (id == static_cast<int>(CW.size())) {
      CW.push_back(0.0);
      count.push_back(0.0);
      sum.insert(sum.end(), {0.0, 0.0, 0.0});
      keys.push_back(k);
    }
    CW[id] += W[i];
    count[id] += 1.0;
    for (int c = 0; c < 3; ++c) sum[3 * id + c] += W[i] * X[3 * i + c];
  }
  C.resize(sum.size());
  for (size_t b = 0; b < CW.size(); ++b)
    for (int c = 0; c < 3; ++c) C[3 * b + c] = sum[3 * b + c] / CW[b];
  if (!twin) return;
  twin->assign(CW.size(), -1);
  const double tol = 1e-6 * cell;  // rounding of the sums is ~1e-16; cells differ by `cell`
  for (size_t b = 0; b < CW.size(); ++b) {
    const int m = index.find({-keys[b].x - 1, keys[b].y, keys[b].z});
    if (m < 0 || count[m] != count[b] || std::fabs(CW[m] - CW[b]) > 1e-12 * CW[b]) continue;
    if (std::fabs(C[3 * m] + C[3 * b]) <= tol && std::fabs(C[3 * m + 1] - C[3 * b + 1]) <= tol &&
        std::fabs(C[3 * m + 2] - C[3 * b + 2]) <= tol)
      (*twin)[b] = m;
  }
}

}  // namespace mean_shift
}  // namespace rn
