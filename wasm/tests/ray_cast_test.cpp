#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "fixtures.h"
#include "rignet_core.h"

TEST(RayCast, KnownHitsOnACube) {
  fx::Mesh c = fx::cube();
  const std::vector<float> O = {0, 0, 0, 0, 0, 0, -5, 0.2f, 0.3f, 0, 0, 0, 0, 5, 0};
  const std::vector<float> D = {3, 0, 0, 1, 1, 1, 1, 0, 0, 1, 1, 0.3f, 0, 1, 0};
  std::vector<float> t(5);
  std::vector<int> face(5);
  ASSERT_EQ(rn_ray_cast(c.V.data(), c.nV(), c.F.data(), c.nF(), O.data(), D.data(), 5, t.data(),
                        face.data()),
            RN_OK);
  EXPECT_FLOAT_EQ(t[0], 1);                       // +x side, direction not unit
  EXPECT_TRUE(face[0] == 2 || face[0] == 3);
  EXPECT_FLOAT_EQ(t[1], float(std::sqrt(3.0)));   // the corner
  EXPECT_FLOAT_EQ(t[2], 4);                       // from outside into the -x side
  EXPECT_TRUE(face[2] == 0 || face[2] == 1);
  EXPECT_NEAR(t[3], std::sqrt(2.09), 1e-6);       // the edge x = y = 1
  EXPECT_EQ(t[4], std::numeric_limits<float>::infinity());  // pointing away
  EXPECT_EQ(face[4], -1);
}

TEST(RayCast, RejectsZeroDirectionsAndNaN) {
  fx::Mesh c = fx::cube();
  const float O[3] = {0, 0, 0}, zero[3] = {0, 0, 0};
  float nan_dir[3] = {std::numeric_limits<float>::quiet_NaN(), 0, 1};
  float t;
  int f;
  EXPECT_EQ(rn_ray_cast(c.V.data(), c.nV(), c.F.data(), c.nF(), O, zero, 1, &t, &f),
            RN_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(rn_ray_cast(c.V.data(), c.nV(), c.F.data(), c.nF(), O, nan_dir, 1, &t, &f),
            RN_ERR_NON_FINITE);
}
