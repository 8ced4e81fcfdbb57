#include <gtest/gtest.h>
#include <chrono>
#include <cmath>
#include <vector>
#include "rignet_core.h"

namespace {

struct Cloud {
  std::vector<float> P, w;
  int n() const { return static_cast<int>(w.size()); }
  void add(float x, float y, float z, float weight) {
    P.insert(P.end(), {x, y, z});
    w.push_back(weight);
  }
  // Seven points: the centre and +-r along each axis, with weights centre_w and side_w.
  void blob(float x, float y, float z, float r, float centre_w, float side_w) {
    add(x, y, z, centre_w);
    add(x + r, y, z, side_w);
    add(x - r, y, z, side_w);
    add(x, y + r, z, side_w * 2);
    add(x, y - r, z, side_w);
    add(x, y, z + r, side_w);
    add(x, y, z - r, side_w * 3);
  }
};

struct Result {
  int status;
  std::vector<float> modes, share;
  int n = 0;
};

Result cluster(const Cloud& c, float h, int symmetric, float threshold = 1e-5f,
               int max_iters = 40) {
  Result r;
  r.modes.assign(6 * c.n() + 3, NAN);
  r.share.assign(2 * c.n() + 1, NAN);
  r.status = rn_mean_shift(c.P.data(), c.w.data(), c.n(), h, 0.3f, max_iters, threshold,
                           symmetric, r.modes.data(), r.share.data(), &r.n);
  return r;
}

// Mode i at (x, y, z) (rounded to float) within tol.
void expect_mode(const Result& r, int i, double x, double y, double z, double tol) {
  ASSERT_LT(i, r.n);
  x = static_cast<float>(x);
  y = static_cast<float>(y);
  z = static_cast<float>(z);
  EXPECT_NEAR(r.modes[3 * i], x, tol) << "mode " << i;
  EXPECT_NEAR(r.modes[3 * i + 1], y, tol) << "mode " << i;
  EXPECT_NEAR(r.modes[3 * i + 2], z, tol) << "mode " << i;
}

}  // namespace

TEST(MeanShift, ThreeTightWeightedBlobsGiveTheirWeightedCentres) {
  Cloud c;
  const float r = 0.004f;
  c.blob(0.1f, 0.2f, 0.0f, r, 4.0f, 1.0f);   // weights: centre 4, sides 1,1,2,1,1,3 (sum 13)
  c.blob(0.5f, 0.2f, 0.0f, r, 2.0f, 0.5f);   // half of that, sum 6.5: densest last
  c.blob(0.3f, 0.6f, 0.1f, r, 8.0f, 2.0f);   // twice, sum 26: densest
  const Result res = cluster(c, 0.04f, 0);
  ASSERT_EQ(res.status, RN_OK);
  ASSERT_EQ(res.n, 3);
  // Weighted centres: offset r (2 - 1) side / total on y, r (1 - 3) side / total on z, and
  // side / total = 1 / 13 for all three blobs. The kernel's own weighting and the h/8 bins move
  // the fixed point by O(r^3 / h^2), about 4e-5 here.
  const double dy = r * (2.0 - 1.0) / 13.0, dz = r * (1.0 - 3.0) / 13.0;
  expect_mode(res, 0, 0.3, 0.6 + dy, 0.1 + dz, 1e-4);  // densest first
  expect_mode(res, 1, 0.1, 0.2 + dy, 0.0 + dz, 1e-4);
  expect_mode(res, 2, 0.5, 0.2 + dy, 0.0 + dz, 1e-4);
  EXPECT_GT(res.share[0], res.share[1]);
  EXPECT_GT(res.share[1], res.share[2]);
  EXPECT_LE(res.share[0] + res.share[1] + res.share[2], 1.0f);
}

TEST(MeanShift, SymmetricLeftBlobGivesAMirroredPair) {
  Cloud c;
  c.blob(0.3f, 0.5f, 0.1f, 0.003f, 1.0f, 1.0f);  // total weight 1 + 9 x 1
  const Result res = cluster(c, 0.04f, 1);
  ASSERT_EQ(res.status, RN_OK);
  ASSERT_EQ(res.n, 2);
  const double dy = 0.003 * (2.0 - 1.0) / 10.0, dz = 0.003 * (1.0 - 3.0) / 10.0;
  expect_mode(res, 0, 0.3, 0.5 + dy, 0.1 + dz, 1e-4);
  expect_mode(res, 1, -0.3, 0.5 + dy, 0.1 + dz, 1e-4);
  EXPECT_EQ(res.modes[3], -res.modes[0]);  // exact mirror images
  EXPECT_EQ(res.modes[4], res.modes[1]);
  EXPECT_EQ(res.share[0], res.share[1]);
}

TEST(MeanShift, SymmetricSnapsJointsNearThePlaneOntoIt) {
  Cloud c;
  c.blob(0.01f, 0.5f, 0.0f, 0.002f, 1.0f, 1.0f);  // mirrored copy 0.02 away: one cluster at x=0
  c.blob(0.2f, 0.3f, 0.0f, 0.002f, 1.0f, 1.0f);
  const Result res = cluster(c, 0.04f, 1);
  ASSERT_EQ(res.status, RN_OK);
  ASSERT_EQ(res.n, 3);
  int on_plane = 0;
  for (int i = 0; i < res.n; ++i) on_plane += res.modes[3 * i] == 0.0f;
  EXPECT_EQ(on_plane, 1);
}

TEST(MeanShift, CollapsedInputIsFastAndGivesOneMode) {
  Cloud c;
  for (int i = 0; i < 10000; ++i) c.add(0.1f, 0.2f, 0.3f, 0.5f);
  const auto t0 = std::chrono::steady_clock::now();
  const Result res = cluster(c, 0.04f, 0);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(res.status, RN_OK);
  ASSERT_EQ(res.n, 1);
  EXPECT_EQ(res.modes[0], 0.1f);
  EXPECT_EQ(res.modes[1], 0.2f);
  EXPECT_EQ(res.modes[2], 0.3f);
  // One seed of 10,000 coincident ones: share 1 / 10,000 (the reference's per-seed share).
  EXPECT_NEAR(res.share[0], 1e-4, 1e-9);
  EXPECT_LT(ms, 200.0);  // a dense implementation needs 10^8 kernel evaluations per iteration
}

TEST(MeanShift, ThresholdDropsAFaintBlob) {
  Cloud c;
  for (int b = 0; b < 3; ++b)
    for (int i = 0; i < 100; ++i) c.add(0.2f * b, 0.1f + 0.0001f * (i % 10), 0.0f, 1.0f);
  for (int i = 0; i < 5; ++i) c.add(0.8f, 0.8f, 0.0f, 1e-3f);  // faint: share about 2e-7
  const Result kept = cluster(c, 0.04f, 0, 0.0f);
  ASSERT_EQ(kept.status, RN_OK);
  EXPECT_EQ(kept.n, 4);
  const Result dropped = cluster(c, 0.04f, 0, 1e-5f);
  ASSERT_EQ(dropped.status, RN_OK);
  ASSERT_EQ(dropped.n, 3);
  for (int i = 0; i < 3; ++i) EXPECT_LT(dropped.modes[3 * i], 0.5f);
}

TEST(MeanShift, NonMaximumSuppressionKeepsTheDensest) {
  // No iterations: seeds stay on the points. A (w 2) and B (w 1) are 0.02 apart (K = 0.75),
  // C (w 1) far away. Densities: A 2 + 0.75 = 2.75, B 1 + 1.5 = 2.5, C 1; total 6.25.
  Cloud c;
  c.add(0.1f, 0.1f, 0.1f, 2.0f);
  c.add(0.12f, 0.1f, 0.1f, 1.0f);
  c.add(0.6f, 0.1f, 0.1f, 1.0f);
  const Result res = cluster(c, 0.04f, 0, 1e-5f, 0);
  ASSERT_EQ(res.status, RN_OK);
  ASSERT_EQ(res.n, 2);
  expect_mode(res, 0, 0.1, 0.1, 0.1, 0);
  expect_mode(res, 1, 0.6, 0.1, 0.1, 0);
  EXPECT_NEAR(res.share[0], 2.75 / 6.25, 1e-6);
  EXPECT_NEAR(res.share[1], 1.0 / 6.25, 1e-6);
}

TEST(MeanShift, ZeroBandwidthMakesEveryPointAJoint) {
  Cloud c;
  c.add(0.1f, 0.0f, 0.0f, 1.0f);
  c.add(0.1f, 0.001f, 0.0f, 3.0f);
  c.add(0.0f, 0.5f, 0.0f, 0.0f);  // no weight: takes no part
  const Result res = cluster(c, 0.0f, 0, 0.0f);
  ASSERT_EQ(res.status, RN_OK);
  ASSERT_EQ(res.n, 2);
  expect_mode(res, 0, 0.1, 0.001, 0.0, 0);  // heavier first
  expect_mode(res, 1, 0.1, 0.0, 0.0, 0);
  EXPECT_FLOAT_EQ(res.share[0], 0.75f);
  EXPECT_FLOAT_EQ(res.share[1], 0.25f);
  // Symmetric: each point becomes a mirrored pair, a point on the plane a single joint.
  Cloud s;
  s.add(0.1f, 0.0f, 0.0f, 1.0f);
  s.add(0.01f, 0.3f, 0.0f, 1.0f);
  const Result sym = cluster(s, 0.0f, 1, 0.0f);
  ASSERT_EQ(sym.status, RN_OK);
  ASSERT_EQ(sym.n, 3);
}

TEST(MeanShift, IsDeterministic) {
  Cloud c;
  for (int i = 0; i < 2000; ++i) {
    float t = 0.001f * i;
    c.add(std::sin(7 * t) * 0.3f, t * 0.4f, std::cos(5 * t) * 0.1f, 0.5f + 0.5f * std::sin(t));
  }
  const Result a = cluster(c, 0.04f, 1), b = cluster(c, 0.04f, 1);
  ASSERT_EQ(a.status, RN_OK);
  ASSERT_GT(a.n, 2);
  ASSERT_EQ(a.n, b.n);
  for (int i = 0; i < 3 * a.n; ++i) EXPECT_EQ(a.modes[i], b.modes[i]);
  // Symmetric output: a joint on the plane alone, any other followed by its exact mirror.
  int pairs = 0;
  for (int i = 0; i < a.n;) {
    if (a.modes[3 * i] == 0.0f) {
      ++i;
      continue;
    }
    ASSERT_LT(i + 1, a.n);
    EXPECT_GT(a.modes[3 * i], 0.02f);
    EXPECT_EQ(a.modes[3 * i + 3], -a.modes[3 * i]);
    EXPECT_EQ(a.modes[3 * i + 4], a.modes[3 * i + 1]);
    EXPECT_EQ(a.modes[3 * i + 5], a.modes[3 * i + 2]);
    ++pairs;
    i += 2;
  }
  EXPECT_GT(pairs, 0);
}

TEST(MeanShift, RefusesBadArguments) {
  Cloud c;
  c.add(0, 0, 0, 1);
  float modes[6], share[2];
  int n = -1;
  EXPECT_EQ(rn_mean_shift(c.P.data(), c.w.data(), 1, -0.1f, 0.3f, 40, 1e-5f, 0, modes, share, &n),
            RN_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(n, 0);
  EXPECT_EQ(rn_mean_shift(c.P.data(), c.w.data(), 1, 0.04f, 0.0f, 40, 1e-5f, 0, modes, share, &n),
            RN_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(rn_mean_shift(c.P.data(), c.w.data(), 1, NAN, 0.3f, 40, 1e-5f, 0, modes, share, &n),
            RN_ERR_NON_FINITE);
  c.w[0] = INFINITY;
  EXPECT_EQ(rn_mean_shift(c.P.data(), c.w.data(), 1, 0.04f, 0.3f, 40, 1e-5f, 0, modes, share, &n),
            RN_ERR_NON_FINITE);
  EXPECT_EQ(rn_mean_shift(nullptr, nullptr, 0, 0.04f, 0.3f, 40, 1e-5f, 0, nullptr, nullptr, &n),
            RN_OK);
  EXPECT_EQ(n, 0);
}

// One convergence for several thresholds: each threshold's modes are exactly rn_mean_shift's.
TEST(MeanShift, SeveralThresholdsMatchOneCallEach) {
  Cloud c;
  unsigned s = 12345;
  auto next = [&] { return (s = s * 1103515245u + 12345u) / 4294967296.0f; };
  for (int b = 0; b < 12; ++b) {  // blobs of different weights, some near the plane
    const float x = 0.4f * next() - 0.1f, y = next(), z = 0.3f * next(), weight = 0.05f + next();
    for (int k = 0; k < 20 + b * 10; ++k) c.add(x + 0.03f * next(), y + 0.03f * next(), z + 0.03f * next(), weight * next());
  }
  for (int k = 0; k < 30; ++k) c.add(next(), next(), next(), 0.01f * next());  // stray points
  const std::vector<float> thresholds = {0.0f, 1e-6f, 1e-5f, 3e-5f, 1e-4f, 1e-3f, 1e-2f, 0.1f, 1.0f};
  const int nT = int(thresholds.size()), cap = 2 * c.n();
  for (int symmetric = 0; symmetric <= 1; ++symmetric)
    for (float h : {0.0f, 0.02f, 0.05f}) {
      std::vector<float> modes(size_t(nT) * cap * 3, NAN), share(size_t(nT) * cap, NAN);
      std::vector<int> n(nT, -1);
      ASSERT_EQ(rn_mean_shift_thresholds(c.P.data(), c.w.data(), c.n(), h, 0.3f, 40, thresholds.data(), nT,
                                         symmetric, modes.data(), share.data(), n.data()), RN_OK);
      int distinct = 0;
      for (int t = 0; t < nT; ++t) {
        const Result one = cluster(c, h, symmetric, thresholds[t]);
        ASSERT_EQ(one.status, RN_OK);
        ASSERT_EQ(n[t], one.n) << "threshold " << thresholds[t] << " h " << h << " symmetric " << symmetric;
        distinct += t > 0 && n[t] != n[t - 1];
        for (int i = 0; i < 3 * one.n; ++i) ASSERT_EQ(modes[size_t(3) * cap * t + i], one.modes[i]);
        for (int i = 0; i < one.n; ++i) ASSERT_EQ(share[size_t(cap) * t + i], one.share[i]);
      }
      EXPECT_GE(distinct, 2) << "the thresholds should keep different numbers of modes (h " << h << ")";
    }
}

TEST(MeanShift, SeveralThresholdsRefuseBadArguments) {
  Cloud c;
  c.blob(0.1f, 0.2f, 0.0f, 0.004f, 4.0f, 1.0f);
  std::vector<float> modes(64 * 6 * c.n() * 3), share(64 * 2 * c.n());
  std::vector<int> n(65);
  const float good[2] = {1e-5f, 1e-3f}, negative[2] = {1e-5f, -1.0f}, nan[2] = {NAN, 1e-3f};
  auto call = [&](const float* t, int nT) {
    return rn_mean_shift_thresholds(c.P.data(), c.w.data(), c.n(), 0.04f, 0.3f, 40, t, nT, 1, modes.data(), share.data(), n.data());
  };
  EXPECT_EQ(call(good, 2), RN_OK);
  EXPECT_EQ(call(good, 0), RN_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(call(nullptr, 2), RN_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(call(negative, 2), RN_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(call(nan, 2), RN_ERR_NON_FINITE);
  std::vector<float> many(RN_MAX_THRESHOLDS + 1, 1e-5f);
  EXPECT_EQ(call(many.data(), RN_MAX_THRESHOLDS + 1), RN_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(call(many.data(), RN_MAX_THRESHOLDS), RN_OK);
}
