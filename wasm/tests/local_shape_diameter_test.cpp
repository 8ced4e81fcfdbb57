#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fixtures.h"
#include "rignet_core.h"

TEST(LocalShapeDiameter, CylinderOfRadiusRGivesR) {
  // 256 segments: the polygon is within r (1 - cos(pi / 256)) = 2.3e-5 of the circle.
  fx::Mesh c = fx::cylinder(0.3, 0, 1, 256, 8);
  const std::vector<float> J = {0, 0.2f, 0, 0, 0.55f, 0, 0, 0.8f, 0, 5, 0.5f, 0};
  const std::vector<int> parents = {-1, 0, 1, 0};  // the last joint lies outside
  std::vector<float> diam(4);
  ASSERT_EQ(rn_local_shape_diameter(c.V.data(), c.nV(), c.F.data(), c.nF(), J.data(),
                                    parents.data(), 4, 14, diam.data()),
            RN_OK);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(diam[j], 0.3, 3e-5) << j;
  EXPECT_TRUE(std::isnan(diam[3]));
}

TEST(LocalShapeDiameter, SphereCentreGivesTheRadius) {
  fx::Mesh s = fx::uv_sphere(64, 128, 0.5);
  const float J[3] = {0, 0, 0};
  const int parents[1] = {-1};
  float diam;
  ASSERT_EQ(rn_local_shape_diameter(s.V.data(), s.nV(), s.F.data(), s.nF(), J, parents, 1, 14,
                                    &diam),
            RN_OK);
  EXPECT_NEAR(diam, 0.5, 2e-4);
  EXPECT_EQ(rn_local_shape_diameter(s.V.data(), s.nV(), s.F.data(), s.nF(), J, parents, 1, 0,
                                    &diam),
            RN_ERR_INVALID_ARGUMENT);
}
