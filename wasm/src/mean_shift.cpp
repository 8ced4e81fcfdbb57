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
// bin start as one seed at its centroid. Seeds are independent of each other (the data do not
// move), so each cell of h/2 a seed enters gets, once, a list of the bins that can lie within h of
// any point of the cell, copied out as float32 offsets from the cell centre in bandwidths, four to
// a SIMD vector (lists kept within kListBudget); a seed's kernel sums are one branch-free pass over
// its cell's list (about 2.5x the bins within h, against 3.7x for the 5^3 cells of h/2 around it).
// The sums are float32: a shift differs from the double-precision one by about 1e-6 h. Symmetric
// runs shift one seed of each mirror-image pair and mirror it (shift_seeds). Seeds that have met
// (same cell of h/100; those cells tile the cells of h/2) are merged and carry their
// multiplicity, so a collapsing cluster soon costs one seed. A merged seed near a basin boundary
// may pick the other mode than some of its points would have: this moves shares between
// neighbouring modes, never the modes themselves (fixed points of the data's mean-shift).
// Measured (rignet bench core, wasm in Node, 40 iterations on ~5K raw vertices, mirrored; shared
// 2-core machine): sphere 84 -> 38 ms, limbs 648 -> 111 ms against the loop over the 5^3 cells.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>
#include "cell_grid.h"
#include "check.h"
#include "guard.h"
#include "rignet_core.h"

namespace {

constexpr double kPlaneTolerance = 0.02;     // RigNet's flip(): |x| <= 0.02 is on the plane
constexpr double kConvergedShift = 1e-3;     // RigNet: stop when the total shift is below this
constexpr double kBinFraction = 1.0 / 8.0;   // data bin size, in bandwidths
constexpr int kMergeCellsPerList = 50;       // seeds in one cell of h/100 (kernel cell / 50) merge
constexpr size_t kListBudget = size_t(1) << 21;  // kernel-list vectors kept (32 MiB)
constexpr double kTinyBandwidth = 1e-9;      // h below this x extent acts as h = 0

// A seed standing for `count` original seeds with summed weight `weight`.
struct Seed {
  double p[3];
  double count;
  double weight;
  int twin = -1;        // symmetric runs: its mirror image's index (see shift_seeds), or -1
  int cell = -1;        // its kernel cell (KernelLists), set by locate()
  int sub = 0;          // its merge cell within the kernel cell
  rn::CellKey key{};    // the kernel cell's grid key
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

// The data binned into cells of size `cell`: centroids (#B x 3), summed weights (#B) and point
// counts (#B). twin (symmetric data, x from 0): per bin, the bin holding its mirror image across
// x = 0 when that one is its exact image (same count and weight, mirrored centroid; not so where
// points lie on a cell boundary, as on the plane itself), else -1.
void bin_data(const std::vector<double>& X, const std::vector<double>& W, const double* origin,
              double cell, std::vector<double>& C, std::vector<double>& CW,
              std::vector<double>& count, std::vector<int>* twin) {
  const int n = static_cast<int>(W.size());
  rn::CellIndex index(n);
  std::vector<double> sum;
  std::vector<rn::CellKey> keys;
  for (int i = 0; i < n; ++i) {
    const rn::CellKey k = rn::cell_of(&X[3 * i], origin, cell);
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

typedef float f32x4 __attribute__((vector_size(16)));
typedef int32_t i32x4 __attribute__((vector_size(16)));

double key_coordinate(const rn::CellKey& k, int axis) {
  return static_cast<double>(axis == 0 ? k.x : (axis == 1 ? k.y : k.z));
}

// Kernel lists (see Speed above): for every cell of size `size` (h/2) a seed has entered, the
// bins within h of the cell's box as offsets (x - centre) / h in float32, laid out as #n vectors
// of x, then of y, z and weight (weights / the largest, padded with weight 0), and whether all of
// them have twins (bin_data). Cells keep their id; their lists are dropped all at once when they
// outgrow kListBudget and rebuilt on demand.
class KernelLists {
 public:
  KernelLists(const std::vector<double>& C, const std::vector<double>& CW,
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
  double inverse_size() const { return inv_size_; }
  int cells() const { return index_.size(); }
  // The id of the cell with grid key k (from the origin, in steps of 1 / inverse_size()).
  int cell(const rn::CellKey& k) {
    const int id = index_.insert(k);
    if (id == static_cast<int>(centre_.size() / 3))
      for (int a = 0; a < 3; ++a)
        centre_.push_back(origin_[a] + (key_coordinate(k, a) + 0.5) * size_);
    return id;
  }
  const double* centre(int id) const { return &centre_[3 * id]; }
  // Cell id's list: *n vectors each of x, y, z and weight; *mirrored: every bin of it has a twin.
  const f32x4* list(int id, const rn::CellKey& k, int* n, bool* mirrored) {
    if (static_cast<size_t>(id) >= start_.size()) start_.resize(index_.size(), -1);
    if (start_[id] < 0) build(id, k);
    *n = count_[id];
    *mirrored = mirrored_[id];
    return &arena_[start_[id]];
  }

 private:
  void build(int id, const rn::CellKey& k) {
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

  double origin_[3], h_, size_, inv_size_;
  rn::CellGrid coarse_;
  std::vector<double> B_;  // the bins: x, y, z, weight / the largest
  rn::CellIndex index_;    // kernel cell key -> id
  std::vector<double> centre_;
  const std::vector<int>& twin_;  // per bin (bin_data); empty: not a symmetric run
  std::vector<int> start_, count_, picked_;
  std::vector<char> mirrored_;
  std::vector<f32x4> arena_;
};

// Over a kernel list (n vectors each of x, y, z, weight): returns sum k with
// k = w max(1 - |u - x|^2, 0), and adds sum k (u - x) to acc; u is the seed's offset from the
// list's cell centre in bandwidths.
double kernel_sums(const f32x4* L, int n, const float u[3], double acc[3]) {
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
  const rn::CellKey k = {key[0], key[1], key[2]};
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

// Mean-shift iterations on the seeds (merged as they meet) over the binned data. Symmetric runs:
// the data are their own mirror image, so the seeds of twin bins move as mirror images. Of each
// pair of twin seeds the first is shifted and the second placed at its mirror image, as long as
// every bin within reach of the first has its twin (else, and once either is merged away, both
// go their own way): same positions up to rounding, half the work.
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

namespace {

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
