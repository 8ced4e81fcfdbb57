// rn_mean_shift against a brute-force reference of the algorithm its header documents: the same
// binning (cells of h/8, seeds at the bins' centroids), then every kernel sum over every bin in
// double precision, merges in cells of h/100, shares over all seeds, non-maximum suppression and
// the symmetric flip. Tolerance of the accelerated version (kernel lists, float32 sums, mirrored
// twin seeds): the same modes, in the same order, within 1e-5 (2.5e-4 h; measured 1e-7), shares
// within 1e-4 relative, wherever the result does not hang on rounding: collapsed clusters, and
// spread points over a few iterations. Two cases do hang on it. Over 40 iterations spread points
// are chaotic: a seed near a basin boundary goes either way on a 1e-16 difference (the dense
// reference, summing in another order, already differs from the previous grid implementation by
// 2 modes in 500). And symmetric runs tie: a seed and its mirror twin have the same share (in
// the core exactly, in the reference up to rounding), and where the two are closer than h, which
// of them the suppression keeps decides which neighbours survive the flip. There 97% of the
// modes must match. Inputs are random (no other ties).
// Also: spread input (raw vertices, the worst case: no seed merges) stays fast.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <ctime>
#include <vector>

#include "cell_grid.h"
#include "fixtures.h"
#include "rignet_core.h"

namespace {

struct Modes {
  std::vector<float> p, share;
  int n = 0;
};

Modes run_core(const std::vector<float>& P, const std::vector<float>& w, float h, int symmetric,
               int iterations = 40) {
  const int n = static_cast<int>(w.size());
  Modes m;
  m.p.resize(6 * static_cast<size_t>(n));
  m.share.resize(2 * static_cast<size_t>(n));
  EXPECT_EQ(rn_mean_shift(P.data(), w.data(), n, h, 0.3f, iterations, 1e-5f, symmetric, m.p.data(),
                          m.share.data(), &m.n),
            RN_OK);
  return m;
}

struct Seed {
  double p[3], count, weight;
};

double kernel(const double* a, const double* b, double h) {
  const double d2 = (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                    (a[2] - b[2]) * (a[2] - b[2]);
  return d2 < h * h ? 1.0 - d2 / (h * h) : 0.0;
}

void merge(std::vector<Seed>& seeds, const double* origin, double cell) {
  rn::CellIndex index(seeds.size());
  std::vector<Seed> out;
  std::vector<int> owner;
  for (const Seed& s : seeds) {
    const int id = index.insert(rn::cell_of(s.p, origin, cell));
    if (id == static_cast<int>(owner.size())) {
      owner.push_back(static_cast<int>(out.size()));
      out.push_back(s);
    } else {
      out[owner[id]].count += s.count;
      out[owner[id]].weight += s.weight;
    }
  }
  seeds.swap(out);
}

// The documented algorithm, densely (h > 0, every weight > 0; step 0.3, threshold 1e-5).
Modes run_reference(const std::vector<float>& P, const std::vector<float>& w, double h,
                    bool symmetric, int iterations = 40) {
  std::vector<double> X, W;
  for (int pass = 0; pass < (symmetric ? 2 : 1); ++pass)
    for (size_t i = 0; i < w.size(); ++i) {
      X.insert(X.end(), {pass ? -double(P[3 * i]) : double(P[3 * i]), double(P[3 * i + 1]),
                         double(P[3 * i + 2])});
      W.push_back(w[i]);
    }
  double lo[3], hi[3];
  for (int c = 0; c < 3; ++c) {
    lo[c] = hi[c] = X[c];
    for (size_t i = 0; i < W.size(); ++i) {
      lo[c] = std::min(lo[c], X[3 * i + c]);
      hi[c] = std::max(hi[c], X[3 * i + c]);
    }
  }
  const double origin[3] = {symmetric ? 0.0 : lo[0], lo[1], lo[2]};
  // Bins of h/8 in order of first point: centroid, weight, count.
  rn::CellIndex index(W.size());
  std::vector<double> sum, BW, count;
  for (size_t i = 0; i < W.size(); ++i) {
    const int id = index.insert(rn::cell_of(&X[3 * i], origin, h / 8));
    if (id == static_cast<int>(BW.size())) {
      sum.insert(sum.end(), {0, 0, 0});
      BW.push_back(0);
      count.push_back(0);
    }
    for (int c = 0; c < 3; ++c) sum[3 * id + c] += W[i] * X[3 * i + c];
    BW[id] += W[i];
    count[id] += 1;
  }
  std::vector<double> C(sum.size());
  for (size_t b = 0; b < BW.size(); ++b)
    for (int c = 0; c < 3; ++c) C[3 * b + c] = sum[3 * b + c] / BW[b];
  std::vector<Seed> seeds;
  for (size_t b = 0; b < BW.size(); ++b)
    seeds.push_back({{C[3 * b], C[3 * b + 1], C[3 * b + 2]}, count[b], BW[b]});
  merge(seeds, origin, h / 100);
  for (int it = 0; it < iterations; ++it) {
    double total = 0;
    for (Seed& s : seeds) {
      double num[3] = {0, 0, 0}, den = 0;
      for (size_t b = 0; b < BW.size(); ++b) {
        const double k = BW[b] * kernel(s.p, &C[3 * b], h);
        den += k;
        for (int c = 0; c < 3; ++c) num[c] += k * C[3 * b + c];
      }
      if (!(den > 0)) continue;
      double len2 = 0;
      for (int c = 0; c < 3; ++c) {
        const double d = 0.3 * (num[c] / den - s.p[c]);
        s.p[c] += d;
        len2 += d * d;
      }
      total += s.count * std::sqrt(len2);
    }
    merge(seeds, origin, h / 100);
    if (total < 1e-3) break;
  }
  // Shares, then non-maximum suppression (densest first, stable) and the flip.
  const size_t n = seeds.size();
  std::vector<double> density(n, 0.0);
  double total = 0;
  for (size_t i = 0; i < n; ++i) {
    for (size_t t = 0; t < n; ++t) density[i] += seeds[t].weight * kernel(seeds[i].p, seeds[t].p, h);
    total += seeds[i].count * density[i];
  }
  std::vector<int> order;
  for (size_t i = 0; i < n; ++i)
    if (density[i] / total >= double(1e-5f)) order.push_back(static_cast<int>(i));
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return density[a] > density[b]; });
  std::vector<char> gone(n, 0);
  Modes m;
  auto emit = [&](double x, const Seed& s, double share) {
    m.p.insert(m.p.end(), {float(x), float(s.p[1]), float(s.p[2])});
    m.share.push_back(float(share));
    ++m.n;
  };
  for (int i : order) {
    if (gone[i]) continue;
    for (int t : order)
      if (kernel(seeds[i].p, seeds[t].p, h) > 0) gone[t] = 1;
    const Seed& s = seeds[i];
    const double share = density[i] / total;
    if (!symmetric) {
      emit(s.p[0], s, share);
    } else if (std::fabs(s.p[0]) <= 0.02) {
      emit(0.0, s, share);
    } else if (s.p[0] > 0) {
      emit(s.p[0], s, share);
      emit(-s.p[0], s, share);
    }
  }
  return m;
}

void expect_same_modes(const Modes& core, const Modes& ref) {
  ASSERT_EQ(core.n, ref.n);
  double worst = 0;
  for (int i = 0; i < core.n; ++i) {
    for (int c = 0; c < 3; ++c) worst = std::max(worst, double(std::fabs(core.p[3 * i + c] - ref.p[3 * i + c])));
    EXPECT_NEAR(core.share[i], ref.share[i], 1e-4 * ref.share[i]) << "mode " << i;
  }
  EXPECT_LT(worst, 1e-5);
}

// The fraction of a's modes with one of b's within 1e-5.
double matched(const Modes& a, const Modes& b) {
  int found = 0;
  for (int i = 0; i < a.n; ++i)
    for (int j = 0; j < b.n; ++j)
      if (std::fabs(a.p[3 * i] - b.p[3 * j]) < 1e-5 && std::fabs(a.p[3 * i + 1] - b.p[3 * j + 1]) < 1e-5 &&
          std::fabs(a.p[3 * i + 2] - b.p[3 * j + 2]) < 1e-5) {
        ++found;
        break;
      }
  return a.n ? double(found) / a.n : 1.0;
}

// Deterministic uniform numbers in [0, 1) (splitmix64: no lattice structure that could make two
// modes tie).
struct Random {
  uint64_t s;
  double next() {
    uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return ((z ^ (z >> 31)) >> 11) * (1.0 / 9007199254740992.0);
  }
};

// n random points in a 0.5 x 1 x 0.3 box (h = 0.04: hundreds of shallow modes).
std::vector<float> spread_points(uint64_t seed, int n, std::vector<float>& w) {
  Random r{seed};
  std::vector<float> P;
  w.clear();
  for (int i = 0; i < n; ++i) {
    P.insert(P.end(), {float(0.5 * r.next() - 0.25), float(r.next()), float(0.3 * r.next())});
    w.push_back(float(0.01 + r.next()));
  }
  return P;
}

}  // namespace

TEST(MeanShiftReference, SpreadRandomPointsGiveTheReferenceModes) {
  for (int symmetric = 0; symmetric <= 1; ++symmetric) {
    SCOPED_TRACE(symmetric ? "symmetric" : "plain");
    std::vector<float> w;
    const std::vector<float> P = spread_points(17 + symmetric, 700, w);
    // A few iterations: every seed still near where it started, nothing chaotic yet.
    const Modes core5 = run_core(P, w, 0.04f, symmetric, 5);
    const Modes ref5 = run_reference(P, w, 0.04, symmetric, 5);
    EXPECT_GT(ref5.n, 100);
    if (!symmetric) {
      expect_same_modes(core5, ref5);
    } else {
      EXPECT_NEAR(core5.n, ref5.n, 0.02 * ref5.n);
      EXPECT_GE(matched(core5, ref5), 0.98);
      EXPECT_GE(matched(ref5, core5), 0.98);
    }
    // 40 iterations.
    const Modes core = run_core(P, w, 0.04f, symmetric), ref = run_reference(P, w, 0.04, symmetric);
    EXPECT_GT(ref.n, 100);
    EXPECT_NEAR(core.n, ref.n, 0.03 * ref.n);
    EXPECT_GE(matched(core, ref), 0.97);
    EXPECT_GE(matched(ref, core), 0.97);
  }
}

TEST(MeanShiftReference, CollapsedClustersGiveTheReferenceModes) {
  // 12 clusters of spread h/20 (trained displacements) plus 5% scattered points.
  Random r{99};
  std::vector<double> centres;
  for (int c = 0; c < 12; ++c) centres.insert(centres.end(), {0.05 + 0.3 * r.next(), r.next(), 0.2 * r.next()});
  std::vector<float> P, w;
  for (int i = 0; i < 3000; ++i) {
    if (r.next() < 0.05) {
      P.insert(P.end(), {float(r.next() - 0.5), float(r.next()), float(0.3 * r.next())});
    } else {
      const int c = static_cast<int>(r.next() * 12) % 12;
      for (int k = 0; k < 3; ++k) P.push_back(float(centres[3 * c + k] + 0.002 * (r.next() + r.next() + r.next() - 1.5)));
    }
    w.push_back(float(0.01 + r.next()));
  }
  for (int symmetric = 0; symmetric <= 1; ++symmetric) {
    SCOPED_TRACE(symmetric ? "symmetric" : "plain");
    const Modes core = run_core(P, w, 0.04f, symmetric), ref = run_reference(P, w, 0.04, symmetric);
    EXPECT_GE(ref.n, 12);
    expect_same_modes(core, ref);
  }
}

TEST(MeanShiftReference, SpreadVerticesStayFast) {
  // The raw vertices (5,018) of 13 thin cylinders radiating from (0, 0.5, 0), mirrored (the
  // "limbs" scene of rignet_core_bench): 40 full iterations of ~9,600 seeds that hardly merge.
  // Thread CPU time, g++ -O3 on a shared 2-core machine: the loop over the bins of the 5^3 cells
  // of h/2 took 440-520 ms, the kernel lists with twin seeds take 90-120 ms.
  std::vector<float> P;
  for (int l = 0; l < 13; ++l) {
    const double y = 1 - 2 * (l + 0.5) / 13, r = std::sqrt(1 - y * y), phi = l * 2.399963229728653;
    const double d[3] = {r * std::cos(phi), y, r * std::sin(phi)};
    const double n = std::hypot(d[0], d[2]);
    const double a[3] = {-d[2] / n, 0, d[0] / n};
    const double b[3] = {d[1] * a[2] - d[2] * a[1], d[2] * a[0] - d[0] * a[2], d[0] * a[1] - d[1] * a[0]};
    const fx::Mesh c = fx::cylinder(0.05, 0.0, 0.45, 24, 15);
    for (int v = 0; v < c.nV(); ++v) {
      const double x = c.V[3 * v], t = c.V[3 * v + 1], z = c.V[3 * v + 2];
      P.insert(P.end(), {float(x * a[0] + t * d[0] + z * b[0]), float(0.5 + x * a[1] + t * d[1] + z * b[1]),
                         float(x * a[2] + t * d[2] + z * b[2])});
    }
  }
  const std::vector<float> w(P.size() / 3, 1.0f);
  timespec t0, t1;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t0);
  const Modes res = run_core(P, w, 0.04f, 1);
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t1);
  const double ms = (t1.tv_sec - t0.tv_sec) * 1e3 + (t1.tv_nsec - t0.tv_nsec) * 1e-6;
  EXPECT_GT(res.n, 100);
  EXPECT_LT(ms, 250.0);
}
