#include <gtest/gtest.h>
#include <cmath>
#include <vector>
#include "rignet_core.h"

namespace {
// A quad split along 0-2, plus vertex 4 used by no face.
// One-rings: 0: {1, 2, 3}, 1: {0, 2}, 2: {0, 1, 3}, 3: {0, 2}, 4: {}.
const std::vector<int> kQuad = {0, 1, 2, 0, 2, 3};
}  // namespace

TEST(SkinPostprocess, DropsWeightsBelowTheRelativeThresholdAndRenormalises) {
  const std::vector<float> W = {0.6f, 0.15f, 0.25f,   // 0.15 < 0.35 x 0.6 = 0.21: dropped
                                0.5f, 0.3f, 0.2f,     // all kept (cut 0.175)
                                0.0f, 0.0f, 1.0f,
                                0.35f, 1.0f, 0.0f};   // exactly at the cut: kept
  std::vector<float> out(W.size());
  ASSERT_EQ(rn_skin_postprocess(kQuad.data(), 2, 4, W.data(), 3, 0.35f, 0, out.data()), RN_OK);
  EXPECT_NEAR(out[0], 0.6 / 0.85, 1e-6);
  EXPECT_EQ(out[1], 0.0f);
  EXPECT_NEAR(out[2], 0.25 / 0.85, 1e-6);
  EXPECT_NEAR(out[3], 0.5, 1e-6);
  EXPECT_NEAR(out[4], 0.3, 1e-6);
  EXPECT_NEAR(out[5], 0.2, 1e-6);
  EXPECT_EQ(out[8], 1.0f);
  EXPECT_NEAR(out[9], 0.35 / 1.35, 1e-6);
  EXPECT_NEAR(out[10], 1.0 / 1.35, 1e-6);
}

TEST(SkinPostprocess, AveragesOverTheOneRingWithoutTheVertexItself) {
  // One-hot rows: vertex v follows joint v (4 joints); vertex 4 has no neighbours.
  const int nV = 5, nJ = 5;
  std::vector<float> W(nV * nJ, 0.0f);
  for (int v = 0; v < nV; ++v) W[v * nJ + v] = 1.0f;
  std::vector<float> out(W.size());
  ASSERT_EQ(rn_skin_postprocess(kQuad.data(), 2, nV, W.data(), nJ, 0.0f, 1, out.data()), RN_OK);
  const float third = 1.0f / 3.0f;
  const std::vector<float> expected = {
      0, third, third, third, 0,  // mean of vertices 1, 2, 3
      0.5f, 0, 0.5f, 0, 0,        // mean of 0, 2
      third, third, 0, third, 0,  // mean of 0, 1, 3
      0.5f, 0, 0.5f, 0, 0,        // mean of 0, 2
      0, 0, 0, 0, 1};             // no neighbours: kept
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(out[i], expected[i], 1e-6) << i;
}

TEST(SkinPostprocess, NeverLeavesAVertexUnweightedAndMayAlias) {
  std::vector<float> W = {0.0f, 0.0f, 0.0f,  // no weight at all: follows joint 0
                          0.3f, 0.6f, 0.1f, 0.1f, 0.1f, 0.8f, 0.3f, 0.3f, 0.4f};
  ASSERT_EQ(rn_skin_postprocess(kQuad.data(), 2, 4, W.data(), 3, 0.35f, 0, W.data()), RN_OK);
  EXPECT_EQ(W[0], 1.0f);
  EXPECT_EQ(W[1], 0.0f);
  EXPECT_EQ(W[2], 0.0f);
  for (int v = 0; v < 4; ++v) {
    double sum = W[3 * v] + W[3 * v + 1] + W[3 * v + 2];
    EXPECT_NEAR(sum, 1.0, 1e-6) << v;
  }
  EXPECT_NEAR(W[3], 1.0 / 3.0, 1e-6);  // cut 0.21: 0.3 kept, 0.1 dropped
  EXPECT_NEAR(W[4], 2.0 / 3.0, 1e-6);
  EXPECT_EQ(W[5], 0.0f);
}

TEST(SkinPostprocess, SmoothingThenThresholdOnARealRow) {
  // Vertex 1 sees 0 and 2 only: (0.9, 0.1, 0) and (0.1, 0.1, 0.8) average to (0.5, 0.1, 0.4);
  // 0.1 < 0.35 x 0.5 is dropped: (5/9, 0, 4/9).
  const std::vector<float> W = {0.9f, 0.1f, 0.0f, 0.0f, 0.0f, 1.0f,
                                0.1f, 0.1f, 0.8f, 0.3f, 0.3f, 0.4f};
  std::vector<float> out(W.size());
  ASSERT_EQ(rn_skin_postprocess(kQuad.data(), 2, 4, W.data(), 3, 0.35f, 1, out.data()), RN_OK);
  EXPECT_NEAR(out[3], 5.0 / 9.0, 1e-6);
  EXPECT_EQ(out[4], 0.0f);
  EXPECT_NEAR(out[5], 4.0 / 9.0, 1e-6);
}

TEST(SkinPostprocess, RefusesBadArguments) {
  const std::vector<float> W = {1.0f, 0.0f, 0.0f, 1.0f, 0.5f, 0.5f, 1.0f, 0.0f};
  std::vector<float> out(W.size());
  const std::vector<int> bad = {0, 1, 7};
  EXPECT_EQ(rn_skin_postprocess(bad.data(), 1, 4, W.data(), 2, 0.35f, 1, out.data()),
            RN_ERR_INDEX_OUT_OF_RANGE);
  EXPECT_EQ(rn_skin_postprocess(kQuad.data(), 2, 4, W.data(), 2, 1.5f, 1, out.data()),
            RN_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(rn_skin_postprocess(kQuad.data(), 2, 4, W.data(), 2, 0.35f, -1, out.data()),
            RN_ERR_INVALID_ARGUMENT);
  std::vector<float> nan = W;
  nan[3] = NAN;
  EXPECT_EQ(rn_skin_postprocess(kQuad.data(), 2, 4, nan.data(), 2, 0.35f, 1, out.data()),
            RN_ERR_NON_FINITE);
}
