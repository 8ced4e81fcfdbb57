#include <gtest/gtest.h>

#include <vector>

#include "fixtures.h"
#include "rignet_core.h"

TEST(SegmentOutsideFraction, AcrossTheSlotOfAU) {
  fx::Mesh u = fx::u_shape(2);
  // Left arm to right arm straight across the slot (x from 0.55 to 2.45 at y = 2.5): 11 samples
  // at x = 0.55 + 0.19 i; those with 1 < x < 2 (i = 3..7) are outside.
  // Second: along the base, entirely inside. Third: entirely above the shape.
  const std::vector<float> A = {0.55f, 2.5f, 0.5f, 0.2f, 0.5f, 0.5f, 0, 0, 2};
  const std::vector<float> B = {2.45f, 2.5f, 0.5f, 2.8f, 0.5f, 0.5f, 3, 3, 2};
  std::vector<float> frac(3);
  ASSERT_EQ(rn_segment_outside_fraction(u.V.data(), u.nV(), u.F.data(), u.nF(), A.data(),
                                        B.data(), 3, 11, frac.data()),
            RN_OK);
  EXPECT_FLOAT_EQ(frac[0], 5.0f / 11);
  EXPECT_FLOAT_EQ(frac[1], 0);
  EXPECT_FLOAT_EQ(frac[2], 1);
  EXPECT_EQ(rn_segment_outside_fraction(u.V.data(), u.nV(), u.F.data(), u.nF(), A.data(),
                                        B.data(), 3, 1, frac.data()),
            RN_ERR_INVALID_ARGUMENT);
}
