// The iteration of RigNet's attention-weighted mean-shift (Xu et al. 2020, sec. 4; mean_shift.h):
// seeds start at the data bins and move, s <- s + step (m(s) - s) with m(s) the kernel mean
// (mean_shift_kernel.h), until max_iters or until the sum of the shifts of all seeds falls below
// 1e-3 (the reference's test).
//
// Seeds that have met (same cell of h/100; those cells tile the kernel cells of h/2) are merged
// and carry their multiplicity, so a collapsing cluster soon costs one seed. A merged seed near a
// basin boundary may pick the other mode than some of its points would have: this moves shares
// between neighbouring modes, never the modes themselves (fixed points of the data's mean-shift).
// Symmetric runs shift one seed of each mirror-image pair and mirror it (shift_seeds).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "cell_grid.h"
#include "mean_shift.h"
#include "mean_shift_kernel.h"

namespace rn {
namespace mean_shift {

namespace {

constexpr double kConvergedShift = 1e-3;  // RigNet: stop when the total shift is below this
constexpr int kMergeCellsPerList = 50;    // seeds in one cell of h/100 (kernel cell / 50) merge

// The kernel cell of a seed and its merge cell: the kernel cell cut into kMergeCellsPerList^3
// cells of h/100 (so a merge cell never straddles two kernel cells).
void locate(Seed& s, KernelLists& lists, const double* origin) {
  int64_t key[3];
  int sub = 0;
  for (int a = 2; a >= 0; --a) {
    const double t = (s.p[a] - origin[a]) * lists.inverse_size();
    double f = std::floor(t);
    f = std::min(std::max(f, -4503599627370496.0), 4503599627370496.0);  // 2^52: exact in int64
    key[a] = static_cast<int64_t>(f);
    const double m = std::floor((t - f) * kMergeCellsPerList);
    const double clamped = std::min(std::max(m, 0.0), kMergeCellsPerList - 1.0);
    sub = sub * kMergeCellsPerList + static_cast<int>(clamped);
  }
  const CellKey k = {key[0], key[1], key[2]};
  if (s.cell < 0 || !(k == s.key)) {
    s.key = k;
    s.cell = lists.cell(k);
  }
  s.sub = sub;
}

// Merges located seeds in the same merge cell: the first keeps its position and takes the
// others' count and weight; the survivors keep their order (and their twins, when both survive).
// The seeds of a kernel cell are chained, so each is compared only with the few others of its
// cell.
void merge_coincident(std::vector<Seed>& seeds, const KernelLists& lists, std::vector<int>& head,
                      std::vector<int>& next) {
  head.assign(lists.cells(), -1);
  next.resize(seeds.size());
  bool merged = false;
  for (int i = 0; i < static_cast<int>(seeds.size()); ++i) {
    Seed& s = seeds[i];
    int j = head[s.cell];
    while (j >= 0 && seeds[j].sub != s.sub) j = next[j];
    if (j >= 0) {  // the first seed of this merge cell
      seeds[j].count += s.count;
      seeds[j].weight += s.weight;
      s.count = 0;
      merged = true;
      continue;
    }
    next[i] = head[s.cell];
    head[s.cell] = i;
  }
  if (!merged) return;
  int kept = 0;
  for (size_t i = 0; i < seeds.size(); ++i)  // next: now the new index, -1 for a merged seed
    next[i] = seeds[i].count > 0 ? kept++ : -1;
  for (size_t i = 0; i < seeds.size(); ++i) {
    if (next[i] < 0) continue;
    Seed s = seeds[i];
    s.twin = s.twin >= 0 ? next[s.twin] : -1;
    seeds[next[i]] = s;
  }
  seeds.resize(kept);
}

}  // namespace

// Symmetric runs: the data are their own mirror image, so the seeds of twin bins move as mirror
// images. Of each pair of twin seeds the first is shifted and the second placed at its mirror
// image, as long as every bin within reach of the first has its twin (else, and once either is
// merged away, both go their own way): same positions up to rounding, half the work.
void shift_seeds(std::vector<Seed>& seeds, const std::vector<double>& C,
                 const std::vector<double>& CW, const std::vector<int>& twin,
                 const double* origin, double h, double step, int max_iters) {
  KernelLists lists(C, CW, twin, origin, h, h / 2);  // h/2 exactly: nested in the cells of h
  const double inv_h = 1.0 / h;
  std::vector<int> head, next;
  for (Seed& s : seeds) locate(s, lists, origin);
  merge_coincident(seeds, lists, head, next);
  for (int it = 0; it < max_iters; ++it) {
    double total_shift = 0.0;
    for (int i = 0; i < static_cast<int>(seeds.size()); ++i) {
      Seed& s = seeds[i];
      if (s.twin >= 0 && s.twin < i) {  // the second of a pair: its twin has moved already
        const Seed& t = seeds[s.twin];
        const double q[3] = {-t.p[0], t.p[1], t.p[2]};
        double len2 = 0.0;
        for (int a = 0; a < 3; ++a) {
          len2 += (q[a] - s.p[a]) * (q[a] - s.p[a]);
          s.p[a] = q[a];
        }
        total_shift += s.count * std::sqrt(len2);
        locate(s, lists, origin);
        continue;
      }
      const double* c = lists.centre(s.cell);
      const float u[3] = {static_cast<float>((s.p[0] - c[0]) * inv_h),
                          static_cast<float>((s.p[1] - c[1]) * inv_h),
                          static_cast<float>((s.p[2] - c[2]) * inv_h)};
      int n = 0;
      bool mirrored = false;
      const f32x4* L = lists.list(s.cell, s.key, &n, &mirrored);
      if (s.twin >= 0 && !mirrored) {  // a bin within reach has no twin: both on their own now
        seeds[s.twin].twin = -1;
        s.twin = -1;
      }
      double acc[3] = {0, 0, 0};
      const double den = kernel_sums(L, n, u, acc);
      if (!(den > 0.0)) continue;  // no data left within h: the seed stays
      double len2 = 0.0;
      for (int a = 0; a < 3; ++a) {
        const double d = -step * h * (acc[a] / den);  // step x (kernel mean - seed)
        s.p[a] += d;
        len2 += d * d;
      }
      total_shift += s.count * std::sqrt(len2);
      locate(s, lists, origin);
    }
    merge_coincident(seeds, lists, head, next);
    if (total_shift < kConvergedShift) break;
  }
}

}  // namespace mean_shift
}  // namespace rn
