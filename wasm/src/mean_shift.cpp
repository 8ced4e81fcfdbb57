// Joints from RigNet's attention-weighted mean-shift (Xu et al. 2020, sec. 4; the reference's
// meanshift_cluster, density threshold, nms_meanshift and flip, in that order).
//
// Data points p_i (weights w_i > 0; points with w_i <= 0 take no part) and, for symmetric
// clustering, their mirror images (x -> -x) with the same weights. Seeds start at the data points
// (see Speed) and move: s <- s + step (m(s) - s), m(s) = sum_i w_i K(s, p_i) p_i / sum_i w_i K(s, p_i),
// K(q, p) = max(1 - |q - p|^2 / h^2, 0), until max_iters or until the sum of the shifts of all
// seeds falls below 1e-3.
//
// Density share (the reference's normalisation, which its default threshold 1e-5 is set for):
// with s_1..s_N the converged seeds, density(s) = sum_t w_t K(s, s_t) and
// share(s) = density(s) / sum_t density(s_t). With unit weights this is exactly the reference's
// figure; the shares of all N seeds sum to 1, so one seed of a cluster of m seeds among clusters
// of sizes m_c has share about m / sum m_c^2: 1e-5 removes clusters of one or two stray seeds. A
// seed whose share is below the threshold is dropped; the rest go through non-maximum suppression
// (densest first, lowest seed first on ties; a kept mode removes every other seed closer than h)
// and each kept mode reports its seed's share.
//
// Speed: RigNet's dense version costs #P^2 per iteration (19-27 s for 2,780 points, TOOLCHAIN.md).
// Here the data are binned into cells of h/8 (summed weight and weighted position; the kernel is
// evaluated at each bin's centroid, an error below h/8 x sqrt 3 in distance) and the points of a
// bin start as one seed at its centroid; kernel neighbourhoods come from a hashed grid of cell
// h/2; seeds that have met (same cell of h/100) are merged and carry their multiplicity, so a
// collapsing cluster soon costs one seed. A merged seed near a basin boundary may pick the other
// mode than some of its points would have: this moves shares between neighbouring modes, never
// the modes themselves (fixed points of the data's mean-shift).
#include <algorithm>
#include <cmath>
#include <vector>
#include "cell_grid.h"
#include "check.h"
#include "guard.h"
#include "rignet_core.h"

namespace {

constexpr double kPlaneTolerance = 0.02;     // RigNet's flip(): |x| <= 0.02 is on the plane
constexpr double kConvergedShift = 1e-3;     // RigNet: stop when the total shift is below this
constexpr double kBinFraction = 1.0 / 8.0;   // data bin size, in bandwidths
constexpr double kMergeFraction = 1e-2;      // seeds closer than this x h are one seed
constexpr int kKernelReach = 2;              // kernel grid: cells of h / 2, 5^3 around a seed
constexpr double kTinyBandwidth = 1e-9;      // h below this x extent acts as h = 0

// A seed standing for `count` original seeds with summed weight `weight`.
struct Seed {
  double p[3];
  double count;
  double weight;
};

struct Mode {
  double p[3];
  double share;
};

double squared_distance(const double* a, const double* b) {
  double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}

// Data points (#n x 3) and weights, mirrored copies appended when `mirror`. A point on the plane
// (|x| <= 0.02) gets no mirror copy when `skip_plane_mirrors` (h = 0: it is its own twin).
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

// Merges seeds lying in the same cell of size `cell`: the first keeps its position and takes the
// others' count and weight. Order of the survivors is preserved.
void merge_coincident(std::vector<Seed>& seeds, const double* origin, double cell) {
  rn::CellIndex index(seeds.size());
  std::vector<int> owner;  // cell id -> index in the merged list
  std::vector<Seed> merged;
  merged.reserve(seeds.size());
  for (const Seed& s : seeds) {
    const int id = index.insert(rn::cell_of(s.p, origin, cell));
    if (id == static_cast<int>(owner.size())) {
      owner.push_back(static_cast<int>(merged.size()));
      merged.push_back(s);
    } else {
      Seed& m = merged[owner[id]];
      m.count += s.count;
      m.weight += s.weight;
    }
  }
  seeds.swap(merged);
}

// The data binned into cells of size `cell`: centroids (#B x 3), summed weights (#B) and point
// counts (#B).
void bin_data(const std::vector<double>& X, const std::vector<double>& W, const double* origin,
              double cell, std::vector<double>& C, std::vector<double>& CW,
              std::vector<double>& count) {
  const int n = static_cast<int>(W.size());
  rn::CellIndex index(n);
  std::vector<double> sum;
  for (int i = 0; i < n; ++i) {
    const int id = index.insert(rn::cell_of(&X[3 * i], origin, cell));
    if (id == static_cast<int>(CW.size())) {
      CW.push_back(0.0);
      count.push_back(0.0);
      sum.insert(sum.end(), {0.0, 0.0, 0.0});
    }
    CW[id] += W[i];
    count[id] += 1.0;
    for (int c = 0; c < 3; ++c) sum[3 * id + c] += W[i] * X[3 * i + c];
  }
  C.resize(sum.size());
  for (size_t b = 0; b < CW.size(); ++b)
    for (int c = 0; c < 3; ++c) C[3 * b + c] = sum[3 * b + c] / CW[b];
}

// Mean-shift iterations on the seeds (merged as they meet) over the binned data.
void shift_seeds(std::vector<Seed>& seeds, const std::vector<double>& C,
                 const std::vector<double>& CW, const double* origin, double h, double step,
                 int max_iters) {
  const double h2 = h * h;
  // Cells of h/2 searched 2 deep: 2.5 h wide instead of 3 h with cells of h, 42% fewer bins.
  const double cell = h / kKernelReach;
  const rn::CellGrid grid(C.data(), static_cast<int>(CW.size()), origin, cell);
  // The bins stored cell by cell (x, y, z, weight), so a cell's bins are one contiguous run.
  std::vector<double> B(4 * CW.size());
  for (size_t t = 0; t < grid.items.size(); ++t) {
    const int b = grid.items[t];
    for (int c = 0; c < 3; ++c) B[4 * t + c] = C[3 * b + c];
    B[4 * t + 3] = CW[b];
  }
  // For each cell a seed has visited, the runs of bins in the 5^3 cells around it, gathered
  // once: one hash lookup per seed and iteration instead of 125.
  rn::CellIndex visited(CW.size());
  std::vector<int> runs_start = {0}, runs;  // runs: (first, end) pairs into B's rows
  auto runs_around = [&](const double* p) {
    const int id = visited.insert(rn::cell_of(p, origin, cell));
    if (id + 1 == static_cast<int>(runs_start.size())) {
      const rn::CellKey k = rn::cell_of(p, origin, cell);
      for (int64_t dz = -kKernelReach; dz <= kKernelReach; ++dz)
        for (int64_t dy = -kKernelReach; dy <= kKernelReach; ++dy)
          for (int64_t dx = -kKernelReach; dx <= kKernelReach; ++dx) {
            const int c = grid.index.find({k.x + dx, k.y + dy, k.z + dz});
            if (c < 0) continue;
            runs.push_back(grid.start[c]);
            runs.push_back(grid.start[c + 1]);
          }
      runs_start.push_back(static_cast<int>(runs.size()));
    }
    return id;
  };
  merge_coincident(seeds, origin, h * kMergeFraction);
  for (int it = 0; it < max_iters; ++it) {
    double total_shift = 0.0;
    for (Seed& s : seeds) {
      double num[3] = {0, 0, 0}, den = 0.0;
      const int near = runs_around(s.p);
      for (int r = runs_start[near]; r < runs_start[near + 1]; r += 2)
        for (int t = runs[r]; t < runs[r + 1]; ++t) {
          const double* b = &B[4 * t];
          const double d2 = squared_distance(s.p, b);
          if (d2 >= h2) continue;
          const double k = b[3] * (1.0 - d2 / h2);
          den += k;
          for (int c = 0; c < 3; ++c) num[c] += k * b[c];
        }
      if (!(den > 0.0)) continue;  // no data left within h: the seed stays
      double len2 = 0.0;
      for (int c = 0; c < 3; ++c) {
        const double d = step * (num[c] / den - s.p[c]);
        s.p[c] += d;
        len2 += d * d;
      }
      total_shift += s.count * std::sqrt(len2);
    }
    merge_coincident(seeds, origin, h * kMergeFraction);
    if (total_shift < kConvergedShift) break;
  }
}

// share(s) of every seed (see the file comment). h = 0: every point is its own joint, so
// density(s) is the seed's own weight (share = w / sum w).
std::vector<double> seed_shares(const std::vector<Seed>& seeds, const double* origin, double h) {
  const int n = static_cast<int>(seeds.size());
  std::vector<double> density(n, 0.0);
  if (h > 0.0) {
    std::vector<double> S(3 * static_cast<size_t>(n));
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) S[3 * i + c] = seeds[i].p[c];
    const rn::CellGrid grid(S.data(), n, origin, h);
    const double h2 = h * h;
    for (int i = 0; i < n; ++i)
      grid.around(&S[3 * i], 1, [&](int t) {
        const double d2 = squared_distance(&S[3 * i], &S[3 * t]);
        if (d2 < h2) density[i] += seeds[t].weight * (1.0 - d2 / h2);
      });
  } else {
    for (int i = 0; i < n; ++i) density[i] = seeds[i].weight;
  }
  double total = 0.0;
  for (int i = 0; i < n; ++i) total += seeds[i].count * density[i];
  for (int i = 0; i < n; ++i) density[i] = total > 0.0 ? density[i] / total : 0.0;
  return density;
}

// Seeds with share >= threshold, thinned by non-maximum suppression at radius h, densest first.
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
  const rn::CellGrid grid(S.data(), n, origin, h);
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

// RigNet's flip(): modes on the plane are snapped onto it, the left side (x > 0) is kept and
// mirrored, the right side is dropped. Order: each mode where it stood, its mirror right after.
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

}  // namespace

extern "C" int rn_mean_shift(const float* P, const float* w, int nP, float bandwidth, float step,
                             int max_iters, float density_threshold, int symmetric,
                             float* modes_out, float* density_out, int* nModes_out) {
  return rn::guarded([&]() -> int {
    if (!nModes_out) return RN_ERR_INVALID_ARGUMENT;
    *nModes_out = 0;
    int s = rn::check_points(P, nP);
    if (s != RN_OK) return s;
    if (nP > 0 && (!w || !modes_out || !density_out)) return RN_ERR_INVALID_ARGUMENT;
    for (int i = 0; i < nP; ++i)
      if (!std::isfinite(w[i])) return RN_ERR_NON_FINITE;
    if (!std::isfinite(bandwidth) || !std::isfinite(step) || !std::isfinite(density_threshold))
      return RN_ERR_NON_FINITE;
    if (bandwidth < 0.0f || !(step > 0.0f) || step > 1.0f || max_iters < 0 ||
        max_iters > 100000 || density_threshold < 0.0f || density_threshold > 1.0f)
      return RN_ERR_INVALID_ARGUMENT;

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
      bin_data(X, W, origin, h * kBinFraction, C, CW, count);
      for (size_t b = 0; b < CW.size(); ++b)
        seeds.push_back({{C[3 * b], C[3 * b + 1], C[3 * b + 2]}, count[b], CW[b]});
      shift_seeds(seeds, C, CW, origin, h, step, max_iters);
    } else {
      for (size_t i = 0; i < W.size(); ++i)
        seeds.push_back({{X[3 * i], X[3 * i + 1], X[3 * i + 2]}, 1.0, W[i]});
    }
    const std::vector<double> share = seed_shares(seeds, origin, h);
    std::vector<Mode> modes = suppress_non_maxima(seeds, share, density_threshold, origin, h);
    if (symmetric) modes = symmetrize(modes);

    const size_t capacity = 2 * static_cast<size_t>(nP);  // the header's promise; never reached
    const size_t n = std::min(modes.size(), capacity);   // in practice, kept as a guard
    for (size_t i = 0; i < n; ++i) {
      for (int c = 0; c < 3; ++c) modes_out[3 * i + c] = static_cast<float>(modes[i].p[c]);
      density_out[i] = static_cast<float>(modes[i].share);
    }
    *nModes_out = static_cast<int>(n);
    return RN_OK;
  });
}
