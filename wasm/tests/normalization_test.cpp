#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "fixtures.h"
#include "rignet_core.h"

TEST(Normalization, RigNetFrame) {
  // Box x [1, 3], y [-1, 3], z [0, 1]: longest side 4.
  std::vector<float> V = {1, -1, 0, 3, 3, 1, 2, 0, 0.5f};
  float t[4];
  ASSERT_EQ(rn_normalization(V.data(), 3, t), RN_OK);
  EXPECT_FLOAT_EQ(t[0], 0.25f);
  EXPECT_FLOAT_EQ(t[1], 2.0f);
  EXPECT_FLOAT_EQ(t[2], -1.0f);
  EXPECT_FLOAT_EQ(t[3], 0.5f);
  std::vector<float> N(9);
  ASSERT_EQ(rn_apply_normalization(V.data(), 3, t, N.data()), RN_OK);
  const float expected[9] = {-0.25f, 0, -0.125f, 0.25f, 1, 0.125f, 0, 0.25f, 0};
  for (int i = 0; i < 9; ++i) EXPECT_FLOAT_EQ(N[i], expected[i]);
  // Round trip, in place (aliasing allowed).
  ASSERT_EQ(rn_apply_denormalization(N.data(), 3, t, N.data()), RN_OK);
  for (int i = 0; i < 9; ++i) EXPECT_FLOAT_EQ(N[i], V[i]);
}

TEST(Normalization, RejectsDegenerateAndBadTransforms) {
  std::vector<float> V = {1, 1, 1, 1, 1, 1};
  float t[4];
  EXPECT_EQ(rn_normalization(V.data(), 2, t), RN_ERR_DEGENERATE_MESH);
  EXPECT_EQ(rn_normalization(V.data(), 0, t), RN_ERR_EMPTY_MESH);
  float bad[4] = {0, 0, 0, 0};
  float out[6];
  EXPECT_EQ(rn_apply_normalization(V.data(), 2, bad, out), RN_ERR_INVALID_ARGUMENT);
  bad[0] = 1;
  bad[2] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(rn_apply_denormalization(V.data(), 2, bad, out), RN_ERR_NON_FINITE);
  V[0] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(rn_normalization(V.data(), 2, t), RN_ERR_NON_FINITE);
}
