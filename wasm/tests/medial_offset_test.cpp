#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "fixtures.h"
#include "rignet_core.h"

namespace {

constexpr double kR = 0.3;
constexpr int kSegments = 256;
// The side of the 256-gon lies between R cos(pi / 256) and R from the axis, so every hit from a
// point inside is within R (1 - cos(pi / 256)) = 2.3e-5 of where the circle would give it.
const double kSlack = kR * (1 - std::cos(fx::kPi / kSegments));

}  // namespace

TEST(MedialOffset, TubeAxisCentreAndOffAxisJoints) {
  fx::Mesh c = fx::cylinder(kR, 0, 1, kSegments, 8);
  // 0-2: a chain up the axis. 3-4: a bone parallel to the axis, R / 2 off it along x (joint 4, a
  // leaf, takes the bone from its parent: also along y). 5: outside the tube.
  const std::vector<float> J = {0, 0.2f, 0, 0, 0.55f, 0, 0, 0.8f, 0,
                                0.15f, 0.4f, 0, 0.15f, 0.6f, 0, 5, 0.5f, 0};
  const std::vector<int> parents = {-1, 0, 1, 0, 3, 0};
  std::vector<float> offset(6), radius(6);
  ASSERT_EQ(rn_medial_offset(c.V.data(), c.nV(), c.F.data(), c.nF(), J.data(), parents.data(), 6,
                             16, offset.data(), radius.data()),
            RN_OK);
  // On the axis every chord is a diameter: |m| <= slack / 2 per pair, so |c| <= slack and the
  // offset is at most slack / (R - slack) = 7.5e-5; the radius within slack of R (floats: 1e-7).
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(offset[j], 0, 1e-4) << j;
    EXPECT_NEAR(radius[j], kR - kSlack / 2, kSlack / 2 + 1e-6) << j;
  }
  // R / 2 off: 0.5 and R (each chord's half-length and distance from the centre give R exactly);
  // the polygon moves each hit by at most slack, so 1e-3.
  for (int j = 3; j < 5; ++j) {
    EXPECT_NEAR(offset[j], 0.5, 1e-3) << j;
    EXPECT_NEAR(radius[j], kR, 1e-3) << j;
  }
  EXPECT_EQ(offset[5], std::numeric_limits<float>::infinity());
  EXPECT_TRUE(std::isnan(radius[5]));
}

TEST(MedialOffset, RefusesOddOrZeroRaysAndNullOutputs) {
  fx::Mesh c = fx::cylinder(kR, 0, 1, 32, 2);
  const float J[6] = {0, 0.3f, 0, 0, 0.7f, 0};
  const int parents[2] = {-1, 0};
  float offset[2], radius[2];
  auto call = [&](int n_rays, float* o, float* r) {
    return rn_medial_offset(c.V.data(), c.nV(), c.F.data(), c.nF(), J, parents, 2, n_rays, o, r);
  };
  EXPECT_EQ(call(2, offset, radius), RN_OK);  // the smallest fan: one pair
  EXPECT_EQ(call(4096, offset, radius), RN_OK);
  for (int n : {0, -2, 1, 15, 4098})
    EXPECT_EQ(call(n, offset, radius), RN_ERR_INVALID_ARGUMENT) << n;
  EXPECT_EQ(call(16, nullptr, radius), RN_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(call(16, offset, nullptr), RN_ERR_INVALID_ARGUMENT);
  const int two_roots[2] = {-1, -1};
  EXPECT_EQ(rn_medial_offset(c.V.data(), c.nV(), c.F.data(), c.nF(), J, two_roots, 2, 16, offset,
                             radius),
            RN_ERR_INVALID_SKELETON);
}
