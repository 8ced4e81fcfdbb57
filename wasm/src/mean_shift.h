// Internal: the steps of RigNet's attention-weighted mean-shift (Xu et al. 2020, sec. 4), which
// rn_mean_shift_thresholds (mean_shift.cpp) runs in this order: the data points gathered and
// binned (mean_shift_bins.cpp), the seeds shifted until they converge (mean_shift_seeds.cpp, over
// the kernel lists of mean_shift_kernel.h), then the modes picked from the converged seeds
// (mean_shift_modes.cpp).
#pragma once
#include <vector>

#include "cell_grid.h"

namespace rn {
namespace mean_shift {

constexpr double kPlaneTolerance = 0.02;  // RigNet's flip(): |x| <= 0.02 is on the plane

// A seed standing for `count` original seeds with summed weight `weight`.
struct Seed {
  double p[3];
  double count;
  double weight;
  int twin = -1;        // symmetric runs: its mirror image's index (see shift_seeds), or -1
  int cell = -1;        // its kernel cell (KernelLists), set by locate()
  int sub = 0;          // its merge cell within the kernel cell
  CellKey key{};        // the kernel cell's grid key
};

struct Mode {
  double p[3];
  double share;
};

// Data points (#n x 3) and weights, mirrored copies appended when `mirror`. A point on the plane
// (|x| <= 0.02) gets no mirror copy when `skip_plane_mirrors` (h = 0: it is its own twin).
void gather_data(const float* P, const float* w, int nP, bool mirror, bool skip_plane_mirrors,
                 std::vector<double>& X, std::vector<double>& W);

// The data binned into cells of size `cell`: centroids (#B x 3), summed weights (#B) and point
// counts (#B). twin (symmetric data, x from 0): per bin, the bin holding its mirror image across
// x = 0 when that one is its exact image (same count and weight, mirrored centroid; not so where
// points lie on a cell boundary, as on the plane itself), else -1.
void bin_data(const std::vector<double>& X, const std::vector<double>& W, const double* origin,
              double cell, std::vector<double>& C, std::vector<double>& CW,
              std::vector<double>& count, std::vector<int>* twin);

// Mean-shift iterations of step `step` and bandwidth h on the seeds (merged as they meet) over
// the binned data (C, CW, twin: bin_data), up to max_iters or until converged.
void shift_seeds(std::vector<Seed>& seeds, const std::vector<double>& C,
                 const std::vector<double>& CW, const std::vector<int>& twin,
                 const double* origin, double h, double step, int max_iters);

// The density share of every converged seed (mean_shift_modes.cpp).
std::vector<double> seed_shares(const std::vector<Seed>& seeds, const double* origin, double h);

// Seeds with share >= threshold, thinned by non-maximum suppression at radius h, densest first.
std::vector<Mode> suppress_non_maxima(const std::vector<Seed>& seeds,
                                      const std::vector<double>& share, double threshold,
                                      const double* origin, double h);

// RigNet's flip(): modes on the plane are snapped onto it, the left side (x > 0) is kept and
// mirrored, the right side is dropped. Order: each mode where it stood, its mirror right after.
std::vector<Mode> symmetrize(const std::vector<Mode>& modes);

}  // namespace mean_shift
}  // namespace rn
