// Internal: the kernel sums of RigNet's mean-shift (Xu et al. 2020, sec. 4; mean_shift.h),
// m(s) = sum_i w_i K(s, p_i) p_i / sum_i w_i K(s, p_i) with K(q, p) = max(1 - |q - p|^2 / h^2, 0),
// over the binned data (mean_shift_bins.cpp).
//
// The reference's dense version costs #P^2 per iteration (measured: 19-27 s for 2,780 points
// and 40 iterations). Seeds are independent of each other (the data do not move), so each cell of h/2
// a seed enters gets, once, a list of the bins that can lie within h of any point of the cell,
// copied out as float32 offsets from the cell centre in bandwidths, four to a SIMD vector (lists
// kept within kListBudget); a seed's kernel sums are one branch-free pass over its cell's list
// (about 2.5x the bins within h, against 3.7x for the 5^3 cells of h/2 around it). The sums are
// float32: a shift differs from the double-precision one by about 1e-6 h. Measured (rignet bench
// core, wasm in Node, 40 iterations on ~5K raw vertices, mirrored; shared 2-core machine): sphere
// 84 -> 38 ms, limbs 648 -> 111 ms against the loop over the 5^3 cells.
#pragma once
#include <cstdint>
#include <vector>

#include "cell_grid.h"

namespace rn {
namespace mean_shift {

typedef float f32x4 __attribute__((vector_size(16)));
typedef int32_t i32x4 __attribute__((vector_size(16)));

inline double key_coordinate(const CellKey& k, int axis) {
  return static_cast<double>(axis == 0 ? k.x : (axis == 1 ? k.y : k.z));
}

// Kernel lists: for every cell of size `size` (h/2) a seed has entered, the bins within h of the
// cell's box as offsets (x - centre) / h in float32, laid out as #n vectors of x, then of y, z and
// weight (weights / the largest, padded with weight 0), and whether all of them have twins
// (bin_data). Cells keep their id; their lists are dropped all at once when they outgrow
// kListBudget and rebuilt on demand.
class KernelLists {
 public:
  KernelLists(const std::vector<double>& C, const std::vector<double>& CW,
              const std::vector<int>& twin, const double* origin, double h, double size);
  double inverse_size() const { return inv_size_; }
  int cells() const { return index_.size(); }
  // The id of the cell with grid key k (from the origin, in steps of 1 / inverse_size()).
  int cell(const CellKey& k) {
    const int id = index_.insert(k);
    if (id == static_cast<int>(centre_.size() / 3))
      for (int a = 0; a < 3; ++a)
        centre_.push_back(origin_[a] + (key_coordinate(k, a) + 0.5) * size_);
    return id;
  }
  const double* centre(int id) const { return &centre_[3 * id]; }
  // Cell id's list: *n vectors each of x, y, z and weight; *mirrored: every bin of it has a twin.
  const f32x4* list(int id, const CellKey& k, int* n, bool* mirrored) {
    if (static_cast<size_t>(id) >= start_.size()) start_.resize(index_.size(), -1);
    if (start_[id] < 0) build(id, k);
    *n = count_[id];
    *mirrored = mirrored_[id];
    return &arena_[start_[id]];
  }

 private:
  void build(int id, const CellKey& k);

  double origin_[3], h_, size_, inv_size_;
  CellGrid coarse_;
  std::vector<double> B_;  // the bins: x, y, z, weight / the largest
  CellIndex index_;        // kernel cell key -> id
  std::vector<double> centre_;
  const std::vector<int>& twin_;  // per bin (bin_data); empty: not a symmetric run
  std::vector<int> start_, count_, picked_;
  std::vector<char> mirrored_;
  std::vector<f32x4> arena_;
};

// Over a kernel list (n vectors each of x, y, z, weight): returns sum k with
// k = w max(1 - |u - x|^2, 0), and adds sum k (u - x) to acc; u is the seed's offset from the
// list's cell centre in bandwidths. Inline: the iteration's inner loop.
inline double kernel_sums(const f32x4* L, int n, const float u[3], double acc[3]) {
  const f32x4* X = L;
  const f32x4* Y = L + n;
  const f32x4* Z = L + 2 * n;
  const f32x4* Wt = L + 3 * n;
  const f32x4 ux = {u[0], u[0], u[0], u[0]}, uy = {u[1], u[1], u[1], u[1]};
  const f32x4 uz = {u[2], u[2], u[2], u[2]}, one = {1, 1, 1, 1};
  f32x4 den = {0, 0, 0, 0}, sx = den, sy = den, sz = den;
  for (int t = 0; t < n; ++t) {
    const f32x4 dx = ux - X[t], dy = uy - Y[t], dz = uz - Z[t];
    const f32x4 r = one - (dx * dx + dy * dy + dz * dz);
    const f32x4 k = Wt[t] * (f32x4)((i32x4)r & (r > 0));  // r where r > 0, else +0
    den += k;
    sx += k * dx;
    sy += k * dy;
    sz += k * dz;
  }
  double d = 0;
  for (int l = 0; l < 4; ++l) {
    d += den[l];
    acc[0] += sx[l];
    acc[1] += sy[l];
    acc[2] += sz[l];
  }
  return d;
}

}  // namespace mean_shift
}  // namespace rn
