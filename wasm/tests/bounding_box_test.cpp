#include <gtest/gtest.h>

#include <limits>

#include "fixtures.h"
#include "rignet_core.h"

TEST(BoundingBox, OfATetrahedronAndAShiftedCube) {
  fx::Mesh t = fx::tetrahedron();
  float box[6];
  ASSERT_EQ(rn_bounding_box(t.V.data(), t.nV(), box), RN_OK);
  const float expected[6] = {0, 0, 0, 1, 1, 1};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(box[i], expected[i]);
  fx::Mesh c = fx::cube(2);
  for (int v = 0; v < c.nV(); ++v) c.V[3 * v + 1] += 3;
  ASSERT_EQ(rn_bounding_box(c.V.data(), c.nV(), box), RN_OK);
  const float shifted[6] = {-2, 1, -2, 2, 5, 2};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(box[i], shifted[i]);
}

TEST(BoundingBox, RejectsEmptyAndNonFinite) {
  fx::Mesh t = fx::tetrahedron();
  float box[6];
  EXPECT_EQ(rn_bounding_box(t.V.data(), 0, box), RN_ERR_EMPTY_MESH);
  t.V[4] = -std::numeric_limits<float>::infinity();
  EXPECT_EQ(rn_bounding_box(t.V.data(), t.nV(), box), RN_ERR_NON_FINITE);
}
