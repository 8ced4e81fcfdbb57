// The kernel lists of RigNet's mean-shift (Xu et al. 2020, sec. 4; mean_shift_kernel.h): per cell
// of h/2 that a seed enters, the data bins within reach of the cell, gathered once.
#include "mean_shift_kernel.h"

#include <algorithm>
#include <vector>

namespace rn {
namespace mean_shift {

namespace {

constexpr size_t kListBudget = size_t(1) << 21;  // kernel-list vectors kept (32 MiB)

}  // namespace

KernelLists::KernelLists(const std::vector<double>& C, const std::vector<double>& CW,
                         const std::vector<int>& twin, const double* origin, double h, double size)
    : h_(h), size_(size), inv_size_(1.0 / size),
      coarse_(C.data(), static_cast<int>(CW.size()), origin, h), index_(CW.size()),
      twin_(twin) {
  for (int c = 0; c < 3; ++c) origin_[c] = origin[c];
  double wmax = 0;
  for (double x : CW) wmax = std::max(wmax, x);
  B_.resize(4 * CW.size());
  for (size_t b = 0; b < CW.size(); ++b) {
    for (int c = 0; c < 3; ++c) B_[4 * b + c] = C[3 * b + c];
    B_[4 * b + 3] = CW[b] / wmax;  // the kernel mean does not change with the weights' scale
  }
}

void KernelLists::build(int id, const CellKey& k) {
  const double* c = centre(id);
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = origin_[a] + key_coordinate(k, a) * size_;
    hi[a] = lo[a] + size_;
  }
  // The cell (size h/2) lies within one cell of coarse_ (size h) up to rounding, so everything
  // within h of it is in the 27 coarse cells around its centre's.
  picked_.clear();
  const double h2 = h_ * h_;
  coarse_.around(c, 1, [&](int t) {
    const double* b = &B_[4 * t];
    double g2 = 0;
    for (int a = 0; a < 3; ++a) {  // distance to the box; at most one of the two is positive
      const double below = lo[a] - b[a], above = b[a] - hi[a];
      const double g = (below > 0.0 ? below : 0.0) + (above > 0.0 ? above : 0.0);
      g2 += g * g;
    }
    if (g2 < h2) picked_.push_back(t);
  });
  const int n = static_cast<int>((picked_.size() + 3) / 4);
  if (arena_.size() + 4 * size_t(n) > kListBudget && !arena_.empty()) {
    arena_.clear();  // keep the memory bounded: every list is rebuilt when next needed
    std::fill(start_.begin(), start_.end(), -1);
  }
  start_[id] = static_cast<int>(arena_.size());
  if (count_.size() < start_.size()) {
    count_.resize(start_.size(), 0);
    mirrored_.resize(start_.size(), 0);
  }
  count_[id] = n;
  mirrored_[id] = !twin_.empty();
  for (int t : picked_) mirrored_[id] = mirrored_[id] && twin_[t] >= 0;
  arena_.resize(arena_.size() + 4 * size_t(n), f32x4{0, 0, 0, 0});
  float* L = reinterpret_cast<float*>(&arena_[start_[id]]);
  const double inv_h = 1.0 / h_;
  for (size_t i = 0; i < picked_.size(); ++i) {
    const double* b = &B_[4 * picked_[i]];
    for (int a = 0; a < 3; ++a) L[a * 4 * n + i] = static_cast<float>((b[a] - c[a]) * inv_h);
    L[3 * 4 * n + i] = static_cast<float>(b[3]);
  }
}

}  // namespace mean_shift
}  // namespace rn
