#include <gtest/gtest.h>
#include <cmath>
#include <vector>
#include "rignet_core.h"

TEST(TopInfluences, KeepsTheLargestAndRenormalises) {
  const std::vector<float> W = {0.1f, 0.4f, 0.2f, 0.3f, 0.0f};
  std::vector<int> joints(2);
  std::vector<float> weights(2);
  ASSERT_EQ(rn_top_influences(W.data(), 1, 5, 2, joints.data(), weights.data()), RN_OK);
  EXPECT_EQ(joints, (std::vector<int>{1, 3}));
  EXPECT_NEAR(weights[0], 0.4 / 0.7, 1e-6);
  EXPECT_NEAR(weights[1], 0.3 / 0.7, 1e-6);
}

TEST(TopInfluences, PadsWithJointZeroWeightZero) {
  // Two joints for four slots; and a row with a single non-zero weight.
  const std::vector<float> W = {0.25f, 0.75f, 0.0f, 2.0f};
  std::vector<int> joints(8);
  std::vector<float> weights(8);
  ASSERT_EQ(rn_top_influences(W.data(), 2, 2, 4, joints.data(), weights.data()), RN_OK);
  EXPECT_EQ(joints, (std::vector<int>{1, 0, 0, 0, 1, 0, 0, 0}));
  EXPECT_EQ(weights, (std::vector<float>{0.75f, 0.25f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f}));
}

TEST(TopInfluences, TiesGoToTheLowerJointAndZeroRowsFollowJointZero) {
  const std::vector<float> W = {0.2f, 0.4f, 0.4f, 0.0f, 0.0f, 0.0f};
  std::vector<int> joints(2 * 2);
  std::vector<float> weights(2 * 2);
  ASSERT_EQ(rn_top_influences(W.data(), 2, 3, 2, joints.data(), weights.data()), RN_OK);
  EXPECT_EQ(joints, (std::vector<int>{1, 2, 0, 0}));
  EXPECT_FLOAT_EQ(weights[0], 0.5f);
  EXPECT_FLOAT_EQ(weights[1], 0.5f);
  EXPECT_EQ(weights[2], 1.0f);  // nothing to renormalise: the vertex follows joint 0 fully
  EXPECT_EQ(weights[3], 0.0f);
}

TEST(TopInfluences, NegativeWeightsCountAsZero) {
  const std::vector<float> W = {-1.0f, 0.5f, 0.5f};
  std::vector<int> joints(3);
  std::vector<float> weights(3);
  ASSERT_EQ(rn_top_influences(W.data(), 1, 3, 3, joints.data(), weights.data()), RN_OK);
  EXPECT_EQ(joints, (std::vector<int>{1, 2, 0}));
  EXPECT_EQ(weights, (std::vector<float>{0.5f, 0.5f, 0.0f}));
}

TEST(TopInfluences, RefusesBadArguments) {
  const std::vector<float> W = {NAN, 1.0f};
  int j[2];
  float w[2];
  EXPECT_EQ(rn_top_influences(W.data(), 1, 2, 2, j, w), RN_ERR_NON_FINITE);
  EXPECT_EQ(rn_top_influences(W.data(), 1, 2, 0, j, w), RN_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(rn_top_influences(W.data(), 1, 0, 2, j, w), RN_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(rn_top_influences(W.data(), -1, 2, 2, j, w), RN_ERR_INVALID_ARGUMENT);
}
