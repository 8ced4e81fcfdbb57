// Times the core's steps 3, 7 and 8 natively on synthetic inputs: simplification of a ~100K-vertex
// sphere, mean-shift of clustered point sets (5K, 50K points), the spanning tree and the skinning
// helpers. Prints one JSON line per measurement, the median of 3 runs:
//   {"step":"simplify","n":99602,"ms":123.4}
// Usage: bench_steps_b
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <vector>
#include "rignet_core.h"

namespace {

// Deterministic uniform numbers in [0, 1) (an LCG is plenty for synthetic data).
struct Lcg {
  uint64_t s;
  double next() {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return (s >> 11) * (1.0 / 9007199254740992.0);
  }
  double normal() {  // Box-Muller
    double u = std::max(next(), 1e-300), v = next();
    return std::sqrt(-2 * std::log(u)) * std::cos(6.283185307179586 * v);
  }
};

double median_ms(const std::function<void()>& run) {
  std::vector<double> t;
  for (int i = 0; i < 3; ++i) {
    auto t0 = std::chrono::steady_clock::now();
    run();
    auto dt = std::chrono::steady_clock::now() - t0;
    t.push_back(std::chrono::duration<double, std::milli>(dt).count());
  }
  std::sort(t.begin(), t.end());
  return t[1];
}

void report(const char* step, long n, double ms, const char* extra = "") {
  std::printf("{\"step\":\"%s\",\"n\":%ld,\"ms\":%.2f%s}\n", step, n, ms, extra);
  std::fflush(stdout);
}

void check(int status, const char* what) {
  if (status != RN_OK) {
    std::fprintf(stderr, "%s failed: %s\n", what, rn_status_name(status));
    std::exit(1);
  }
}

// A latitude-longitude unit sphere: (stacks - 1) x slices + 2 vertices.
void uv_sphere(int stacks, int slices, std::vector<float>& V, std::vector<int>& F) {
  V = {0, 1, 0};
  for (int i = 1; i < stacks; ++i) {
    double th = M_PI * i / stacks;
    for (int j = 0; j < slices; ++j) {
      double ph = 2 * M_PI * j / slices;
      V.insert(V.end(), {float(std::sin(th) * std::cos(ph)), float(std::cos(th)),
                         float(std::sin(th) * std::sin(ph))});
    }
  }
  V.insert(V.end(), {0, -1, 0});
  const int south = static_cast<int>(V.size() / 3) - 1;
  auto ring = [&](int i, int j) { return 1 + (i - 1) * slices + (j % slices); };
  for (int j = 0; j < slices; ++j) F.insert(F.end(), {0, ring(1, j + 1), ring(1, j)});
  for (int i = 1; i + 1 < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      int a = ring(i, j), b = ring(i, j + 1), c = ring(i + 1, j), d = ring(i + 1, j + 1);
      F.insert(F.end(), {a, b, d, a, d, c});
    }
  for (int j = 0; j < slices; ++j)
    F.insert(F.end(), {south, ring(stacks - 1, j), ring(stacks - 1, j + 1)});
}

// n displaced-vertex-like points: 30 clusters (15 mirrored pairs) with spread sigma, 10% of the
// points scattered uniformly; attention weights in (0, 1].
void clustered_points(int n, double sigma, std::vector<float>& P, std::vector<float>& w) {
  Lcg r{12345};
  std::vector<double> centres;
  for (int c = 0; c < 15; ++c) {
    double x = 0.05 + 0.3 * r.next(), y = r.next(), z = 0.2 * (r.next() - 0.5);
    centres.insert(centres.end(), {x, y, z, -x, y, z});
  }
  for (int i = 0; i < n; ++i) {
    if (r.next() < 0.1) {
      P.insert(P.end(), {float(r.next() - 0.5), float(r.next()), float(0.3 * (r.next() - 0.5))});
    } else {
      const int c = static_cast<int>(r.next() * 30) % 30;
      for (int k = 0; k < 3; ++k) P.push_back(float(centres[3 * c + k] + sigma * r.normal()));
    }
    w.push_back(float(0.01 + 0.99 * r.next()));
  }
}

}  // namespace

int main() {
  // Step 3: simplification, ~100K -> 3K vertices.
  {
    std::vector<float> V;
    std::vector<int> F;
    uv_sphere(250, 400, V, F);
    const int nV = static_cast<int>(V.size() / 3), nF = static_cast<int>(F.size() / 3);
    std::vector<float> Vo(V.size());
    std::vector<int> Fo(F.size());
    int nv = 0, nf = 0;
    double ms = median_ms([&] {
      check(rn_simplify(V.data(), nV, F.data(), nF, 3000, Vo.data(), Fo.data(), &nv, &nf),
            "rn_simplify");
    });
    char extra[64];
    std::snprintf(extra, sizeof extra, ",\"out\":%d", nv);
    report("simplify", nV, ms, extra);
  }
  // Step 7: mean-shift, RigNet's settings (h 0.04, step 0.3, 40 iterations, symmetric), on
  // clusters of spread h/4 (as raw displaced vertices) and h/20 (collapsed, as trained ones).
  for (double sigma : {0.01, 0.002})
  for (int n : {5000, 50000}) {
    std::vector<float> P, w;
    clustered_points(n, sigma, P, w);
    std::vector<float> modes(6 * n), share(2 * n);
    int m = 0;
    double ms = median_ms([&] {
      check(rn_mean_shift(P.data(), w.data(), n, 0.04f, 0.3f, 40, 1e-5f, 1, modes.data(),
                          share.data(), &m),
            "rn_mean_shift");
    });
    char extra[64];
    std::snprintf(extra, sizeof extra, ",\"sigma\":%g,\"modes\":%d", sigma, m);
    report("mean_shift", n, ms, extra);
  }
  // Step 8: spanning tree over a dense cost matrix.
  for (int nJ : {100, 1000}) {
    Lcg r{7};
    std::vector<float> J;
    for (int j = 0; j < nJ; ++j)
      J.insert(J.end(), {float(r.next() - 0.5), float(r.next()), float(r.next())});
    std::vector<float> cost(static_cast<size_t>(nJ) * nJ);
    for (int i = 0; i < nJ; ++i)
      for (int j = 0; j < nJ; ++j) {
        double dx = J[3 * i] - J[3 * j], dy = J[3 * i + 1] - J[3 * j + 1],
               dz = J[3 * i + 2] - J[3 * j + 2];
        cost[static_cast<size_t>(i) * nJ + j] = float(std::sqrt(dx * dx + dy * dy + dz * dz));
      }
    std::vector<int> parents(nJ);
    double ms = median_ms([&] {
      check(rn_minimum_spanning_tree(cost.data(), nJ, 0, J.data(), 1, parents.data()), "rn_mst");
    });
    report("minimum_spanning_tree", nJ, ms);
  }
  // Step 8: skinning helpers on the 100K sphere with a 50-joint chain.
  {
    std::vector<float> V;
    std::vector<int> F;
    uv_sphere(250, 400, V, F);
    const int nV = static_cast<int>(V.size() / 3), nF = static_cast<int>(F.size() / 3), nJ = 50;
    std::vector<float> J;
    std::vector<int> parents;
    for (int j = 0; j < nJ; ++j) {
      J.insert(J.end(), {0.0f, -1.0f + 2.0f * j / nJ, 0.0f});
      parents.push_back(j - 1);
    }
    std::vector<float> D(static_cast<size_t>(nV) * nJ), W(D.size());
    // D: distance to each joint; W: a smooth falloff along y, rows normalised.
    for (int v = 0; v < nV; ++v) {
      float* d = &D[static_cast<size_t>(v) * nJ];
      float* wv = &W[static_cast<size_t>(v) * nJ];
      const double r2 = V[3 * v] * V[3 * v] + V[3 * v + 2] * V[3 * v + 2];
      double sum = 0;
      for (int j = 0; j < nJ; ++j) {
        double dy = V[3 * v + 1] - J[3 * j + 1];
        d[j] = float(std::sqrt(dy * dy + r2));
        wv[j] = float(std::exp(-20 * dy * dy));
        sum += wv[j];
      }
      for (int j = 0; j < nJ; ++j) wv[j] = float(wv[j] / sum);
    }
    const int k = 5;
    std::vector<int> bones(static_cast<size_t>(nV) * k);
    std::vector<float> feat(static_cast<size_t>(nV) * (3 + 8 * k));
    report("skin_features", nV, median_ms([&] {
             check(rn_skin_features(V.data(), nV, J.data(), parents.data(), nJ, D.data(), k,
                                    bones.data(), feat.data()),
                   "rn_skin_features");
           }));
    std::vector<float> Wo(W.size());
    report("skin_postprocess", nV, median_ms([&] {
             check(rn_skin_postprocess(F.data(), nF, nV, W.data(), nJ, 0.35f, 1, Wo.data()),
                   "rn_skin_postprocess");
           }));
    std::vector<int> joints(static_cast<size_t>(nV) * 4);
    std::vector<float> weights(joints.size());
    report("top_influences", nV, median_ms([&] {
             check(rn_top_influences(Wo.data(), nV, nJ, 4, joints.data(), weights.data()),
                   "rn_top_influences");
           }));
  }
  return 0;
}
