// Crossing columns (crossing_columns.h). Why the padding is enough: the test computes each
// sheared vertex coordinate as (v_kx - o_kx) - sx (v_kz - o_kz) in float, three roundings of
// terms no larger than 2 max(|v|, |o|) (|sx|, |sy| <= 1 as kz is the dominant axis), so within
// 8e-7 max(|v|, |o|) of the exact (P(v) - P(o)) with P(v) = v_kx - sx v_kz. A hit needs the
// origin inside the computed 2D triangle, hence P(o) within that error of the exact projected
// box. The boxes are padded by 1e-5 of the reach (the largest coordinate of any vertex or
// origin), so the error is below a tenth of the padding. An origin beyond the reach tests
// every triangle.
#include "crossing_columns.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ray_triangle.h"

namespace rn {
namespace {

constexpr float kPad = 1e-5f;  // of the reach (the largest coordinate of a vertex or an origin)
constexpr int kMaxCellsPerAxis = 1024;

}  // namespace

CrossingColumns::CrossingColumns(const float* V, int nV, const int* F, int nF, const float dir[3],
                                 float reach)
    : V_(V), F_(F), nF_(nF) {
  for (int a = 0; a < 3; ++a) dir_[a] = dir[a];
  const float origin[3] = {0, 0, 0};
  const ShearedRay r = make_ray(origin, dir);
  kx_ = r.kx, ky_ = r.ky, kz_ = r.kz;
  sx_ = r.sx, sy_ = r.sy;
  reach_ = std::fabs(reach);
  for (int i = 0; i < 3 * nV; ++i) reach_ = std::max(reach_, std::fabs(V[i]));
  const double pad = double(kPad) * reach_;
  // Padded projected boxes, and the grid over their union.
  std::vector<double> box(4 * size_t(nF));
  double lo[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  double hi[2] = {-lo[0], -lo[1]};
  for (int f = 0; f < nF; ++f) {
    double* b = &box[4 * size_t(f)];
    b[0] = b[1] = std::numeric_limits<double>::infinity();
    b[2] = b[3] = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
      double p[2];
      project(V + 3 * size_t(F[3 * size_t(f) + k]), p);
      for (int a = 0; a < 2; ++a) {
        b[a] = std::min(b[a], p[a] - pad);
        b[2 + a] = std::max(b[2 + a], p[a] + pad);
      }
    }
    for (int a = 0; a < 2; ++a) {
      lo[a] = std::min(lo[a], b[a]);
      hi[a] = std::max(hi[a], b[2 + a]);
    }
  }
  // Columns twice the side of one per face (one per four faces): of 1, 2, 3 and 4 times, the
  // fastest on the bench's 5K limbs scene (at 1 each face lands in 11 columns on average).
  const double ex = hi[0] - lo[0], ey = hi[1] - lo[1];
  double h = 2 * std::sqrt(ex * ey / std::max(nF, 1));
  h = std::max({h, std::max(ex, ey) / kMaxCellsPerAxis, 1e-30});
  lo_[0] = lo[0], lo_[1] = lo[1], hi_[0] = hi[0], hi_[1] = hi[1];
  inv_h_ = 1.0 / h;
  for (int a = 0; a < 2; ++a) n_[a] = std::min(kMaxCellsPerAxis, int((hi[a] - lo[a]) * inv_h_) + 1);
  // Two passes: count each column's faces, then place them (CSR, faces in input order).
  start_.assign(size_t(n_[0]) * n_[1] + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<int> fill;
    if (pass == 1) {
      for (size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
      fill.assign(start_.begin(), start_.end() - 1);
      tri_.resize(9 * size_t(start_.back()));
    }
    for (int f = 0; f < nF; ++f) {
      const double* b = &box[4 * size_t(f)];
      const int i0 = column_index(b[0], 0), i1 = column_index(b[2], 0);
      const int j0 = column_index(b[1], 1), j1 = column_index(b[3], 1);
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          const size_t c = size_t(j) * n_[0] + i;
          if (pass == 0) {
            ++start_[c + 1];
            continue;
          }
          float* t = &tri_[9 * size_t(fill[c]++)];
          for (int k = 0; k < 3; ++k)
            for (int a = 0; a < 3; ++a) t[3 * k + a] = V[3 * size_t(F[3 * size_t(f) + k]) + a];
        }
    }
  }
}

// P(v) of the file comment: v sheared along the direction, exactly enough in double.
void CrossingColumns::project(const float v[3], double p[2]) const {
  p[0] = double(v[kx_]) - sx_ * double(v[kz_]);
  p[1] = double(v[ky_]) - sy_ * double(v[kz_]);
}

// Monotone in x and clamped into the grid, the same for the boxes' corners and the origins, so
// an origin inside a box lands in one of the box's columns.
int CrossingColumns::column_index(double x, int a) const {
  const double t = (x - lo_[a]) * inv_h_;
  return t < 0 ? 0 : (t >= n_[a] ? n_[a] - 1 : int(t));
}

int CrossingColumns::count(const float origin[3]) const {
  const ShearedRay r = make_ray(origin, dir_);
  const float inf = std::numeric_limits<float>::infinity();
  int crossings = 0;
  float t;
  for (int a = 0; a < 3; ++a)
    if (!(std::fabs(origin[a]) <= reach_)) {  // the padding does not cover it: every triangle
      for (int f = 0; f < nF_; ++f) {
        float tri[9];
        for (int k = 0; k < 3; ++k)
          for (int b = 0; b < 3; ++b) tri[3 * k + b] = V_[3 * size_t(F_[3 * size_t(f) + k]) + b];
        crossings += intersect(r, tri, inf, &t);
      }
      return crossings;
    }
  double p[2];
  project(origin, p);
  for (int a = 0; a < 2; ++a)
    if (!(p[a] >= lo_[a] && p[a] <= hi_[a])) return 0;  // beyond every padded box
  const size_t c = size_t(column_index(p[1], 1)) * n_[0] + column_index(p[0], 0);
  for (int e = start_[c]; e < start_[c + 1]; ++e) crossings += intersect(r, &tri_[9 * size_t(e)], inf, &t);
  return crossings;
}

}  // namespace rn
