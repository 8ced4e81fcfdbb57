#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ray_fan.h"

TEST(RayFan, PerpendicularUnitAndEvenlySpaced) {
  // Root at the origin, child along (1, 2, 2) / 3, a leaf below the child.
  const float J[9] = {0, 0, 0, 1, 2, 2, 1, 2, -1};
  const int parents[3] = {-1, 0, 1};
  rn::RayFan fan(J, parents, 3);
  const rn::Vec3 b0 = fan.bone_direction(0), b2 = fan.bone_direction(2);
  EXPECT_NEAR(b0.x, 1.0 / 3, 1e-12);
  EXPECT_NEAR(b0.y, 2.0 / 3, 1e-12);
  EXPECT_NEAR(b2.z, -1.0, 1e-12);  // leaf: the bone from its parent
  std::vector<rn::Vec3> dirs;
  const int n = 14;
  fan.directions(0, n, &dirs);
  ASSERT_EQ(dirs.size(), size_t(n));
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(rn::norm(dirs[i]), 1.0, 1e-14);
    EXPECT_NEAR(rn::dot(dirs[i], b0), 0.0, 1e-14);
    const double angle = std::acos(std::min(1.0, rn::dot(dirs[i], dirs[(i + 1) % n])));
    EXPECT_NEAR(angle, 2 * 3.14159265358979323846 / n, 1e-7);
    // Own sin/cos agree with libm.
    const rn::Vec3 rel = dirs[i];
    EXPECT_NEAR(rn::dot(rel, dirs[0]), std::cos(2 * 3.14159265358979323846 * i / n), 1e-14);
  }
}

TEST(RayFan, LoneJointAndZeroLengthBoneUseY) {
  const float J[6] = {1, 1, 1, 1, 1, 1};
  const int lone[1] = {-1};
  EXPECT_DOUBLE_EQ(rn::RayFan(J, lone, 1).bone_direction(0).y, 1.0);
  const int pair[2] = {-1, 0};
  rn::RayFan fan(J, pair, 2);
  EXPECT_DOUBLE_EQ(fan.bone_direction(0).y, 1.0);
  std::vector<rn::Vec3> dirs;
  fan.directions(1, 4, &dirs);
  for (const rn::Vec3& d : dirs) EXPECT_NEAR(d.y, 0.0, 1e-15);
}
