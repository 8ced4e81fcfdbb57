#include <gtest/gtest.h>

#include <vector>

#include "fixtures.h"
#include "rignet_core.h"

namespace {

// An arm up the y axis inside a cylinder of radius 0.3 from y = -0.5 to y = 3:
// shoulder 0 -> elbow 1 -> wrist 2 (a leaf at y = 2); a second leaf 3 outside, hanging from 0.
const std::vector<float> kJ = {0, 0, 0, 0, 1, 0, 0, 2, 0, 1, 0, 0};
const std::vector<int> kParents = {-1, 0, 1, 0};

std::vector<float> tails(const fx::Mesh& m, float surface_fraction, float max_length) {
  std::vector<float> out(kJ.size(), -99);
  EXPECT_EQ(rn_leaf_tails(m.V.data(), m.nV(), m.F.data(), m.nF(), kJ.data(), kParents.data(), 4,
                          surface_fraction, max_length, out.data()),
            RN_OK);
  return out;
}

}  // namespace

TEST(LeafTails, AnInsideLeafReachesTowardsTheSurfaceAlongItsParentBone) {
  const fx::Mesh arm = fx::cylinder(0.3, -0.5, 3.0, 16, 8);
  // The surface lies 1 past the wrist: 0.8 of it, under the cap of 1 x the forearm.
  std::vector<float> t = tails(arm, 0.8f, 1.0f);
  EXPECT_NEAR(t[6], 0, 1e-6);
  EXPECT_NEAR(t[7], 2.8, 1e-5);
  EXPECT_NEAR(t[8], 0, 1e-6);
  // Capped by the parent bone's length: 0.5 x 1.
  t = tails(arm, 0.8f, 0.5f);
  EXPECT_NEAR(t[7], 2.5, 1e-5);
}

TEST(LeafTails, OtherJointsKeepTheirPlace) {
  const std::vector<float> t = tails(fx::cylinder(0.3, -0.5, 3.0, 16, 8), 0.8f, 1.0f);
  // The root and the elbow have children; joint 3 lies outside the cylinder.
  for (int i : {0, 1, 2, 3, 4, 5, 9, 10, 11}) EXPECT_FLOAT_EQ(t[i], kJ[i]) << i;
}

TEST(LeafTails, RefusesBadArguments) {
  const fx::Mesh arm = fx::cylinder(0.3, -0.5, 3.0, 16, 8);
  std::vector<float> out(kJ.size());
  EXPECT_EQ(rn_leaf_tails(arm.V.data(), arm.nV(), arm.F.data(), arm.nF(), kJ.data(), kParents.data(), 4,
                          1.5f, 1.0f, out.data()),
            RN_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(rn_leaf_tails(arm.V.data(), arm.nV(), arm.F.data(), arm.nF(), kJ.data(), kParents.data(), 4,
                          0.8f, -1.0f, out.data()),
            RN_ERR_INVALID_ARGUMENT);
  const std::vector<int> cycle = {1, 0, 1, 0};
  EXPECT_EQ(rn_leaf_tails(arm.V.data(), arm.nV(), arm.F.data(), arm.nF(), kJ.data(), cycle.data(), 4,
                          0.8f, 1.0f, out.data()),
            RN_ERR_INVALID_SKELETON);
}
