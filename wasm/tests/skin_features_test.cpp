#include <gtest/gtest.h>
#include <cmath>
#include <vector>
#include "rignet_core.h"

namespace {
// A chain 0 -> 1 -> 2 up the y axis; joint 2 is the leaf.
const std::vector<float> kJ = {0, 0, 0, 0, 1, 0, 0, 2, 0};
const std::vector<int> kParents = {-1, 0, 1};
}  // namespace

TEST(SkinFeatures, ChainLayoutWithRepetitionWhenFewerJointsThanK) {
  const std::vector<float> V = {0.5f, 1.2f, 0.0f};
  const std::vector<float> D = {1.0f, 0.25f, 0.5f};  // nearest: 1, then 2, then 0
  const int k = 5;
  std::vector<int> bones(k);
  std::vector<float> feat(3 + 8 * k);
  ASSERT_EQ(rn_skin_features(V.data(), 1, kJ.data(), kParents.data(), 3, D.data(), k,
                             bones.data(), feat.data()),
            RN_OK);
  EXPECT_EQ(bones, (std::vector<int>{1, 2, 0, 0, 0}));
  const std::vector<float> bone1 = {0, 1, 0, 0, 2, 0, 4.0f, 0};    // 1 -> 2, 1/0.25
  const std::vector<float> bone2 = {0, 2, 0, 0, 2, 0, 2.0f, 1};    // leaf: ends at itself
  const std::vector<float> bone0 = {0, 0, 0, 0, 1, 0, 1.0f, 0};    // 0 -> 1
  std::vector<float> expected = {0.5f, 1.2f, 0.0f};
  for (const auto* b : {&bone1, &bone2, &bone0, &bone0, &bone0})
    expected.insert(expected.end(), b->begin(), b->end());
  EXPECT_EQ(feat, expected);
}

TEST(SkinFeatures, TiesTakeTheLowerJointAndTinyDistancesAreClamped) {
  const std::vector<float> V = {0, 0, 0, 1, 1, 1};
  const std::vector<float> D = {0.5f, 0.5f, 0.0f,   // vertex 0: 2, then 0 before 1
                                0.3f, 0.2f, 0.1f};  // vertex 1: 2, 1, 0
  const int k = 2;
  std::vector<int> bones(2 * k);
  std::vector<float> feat(2 * (3 + 8 * k));
  ASSERT_EQ(rn_skin_features(V.data(), 2, kJ.data(), kParents.data(), 3, D.data(), k,
                             bones.data(), feat.data()),
            RN_OK);
  EXPECT_EQ(bones, (std::vector<int>{2, 0, 2, 1}));
  EXPECT_FLOAT_EQ(feat[3 + 6], 1e6f);        // 1 / max(0, 1e-6)
  EXPECT_FLOAT_EQ(feat[3 + 8 + 6], 2.0f);    // joint 0 at 0.5
  EXPECT_EQ(feat[3 + 7], 1.0f);              // joint 2 is a leaf
  EXPECT_EQ(feat[3 + 8 + 7], 0.0f);
  const float* row1 = feat.data() + 3 + 8 * k;
  EXPECT_EQ(row1[0], 1.0f);
  EXPECT_FLOAT_EQ(row1[3 + 8 + 6], 5.0f);    // joint 1 at 0.2
}

TEST(SkinFeatures, TheFirstChildIsTheLowestIndex) {
  // Root 0 with children 2 and 1 (listed out of order): its bone ends at joint 1.
  const std::vector<float> J = {0, 0, 0, 5, 0, 0, 7, 0, 0};
  const std::vector<int> parents = {-1, 0, 0};
  const std::vector<float> V = {0, 0, 0};
  const std::vector<float> D = {0.1f, 0.2f, 0.3f};
  std::vector<int> bones(1);
  std::vector<float> feat(3 + 8);
  ASSERT_EQ(rn_skin_features(V.data(), 1, J.data(), parents.data(), 3, D.data(), 1, bones.data(),
                             feat.data()),
            RN_OK);
  EXPECT_EQ(bones[0], 0);
  EXPECT_EQ(feat[3 + 3], 5.0f);
}

TEST(SkinFeatures, RefusesBadInput) {
  const std::vector<float> V = {0, 0, 0};
  std::vector<float> D = {0.1f, 0.2f, 0.3f};
  std::vector<int> bones(5);
  std::vector<float> feat(43);
  const std::vector<int> two_roots = {-1, -1, 1};
  EXPECT_EQ(rn_skin_features(V.data(), 1, kJ.data(), two_roots.data(), 3, D.data(), 5,
                             bones.data(), feat.data()),
            RN_ERR_INVALID_SKELETON);
  EXPECT_EQ(rn_skin_features(V.data(), 1, kJ.data(), kParents.data(), 3, D.data(), 0,
                             bones.data(), feat.data()),
            RN_ERR_INVALID_ARGUMENT);
  D[1] = NAN;
  EXPECT_EQ(rn_skin_features(V.data(), 1, kJ.data(), kParents.data(), 3, D.data(), 5,
                             bones.data(), feat.data()),
            RN_ERR_NON_FINITE);
}
