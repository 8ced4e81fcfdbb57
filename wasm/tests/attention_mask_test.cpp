#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "fixtures.h"
#include "rignet_core.h"

TEST(AttentionMask, MarksTheRingsAroundEachJointOfACylinder) {
  // Radius 0.3 around y, rings every 0.1; joints on the axis at rings 3, 5 and 7. The 14 hits
  // of a joint lie on its ring, at most 0.068 from any vertex of that ring; the next ring is
  // 0.1 away. So with radius 0.08 exactly those three rings are marked.
  fx::Mesh c = fx::cylinder(0.3, 0, 1, 64, 10);
  const std::vector<float> J = {0, 0.3f, 0, 0, 0.5f, 0, 0, 0.7f, 0};
  const std::vector<int> parents = {-1, 0, 1};
  std::vector<uint8_t> mask(c.nV(), 7);
  ASSERT_EQ(rn_attention_mask(c.V.data(), c.nV(), c.F.data(), c.nF(), J.data(), parents.data(),
                              3, 14, 0.08f, mask.data()),
            RN_OK);
  for (int v = 0; v < c.nV(); ++v) {
    const int ring = v < 11 * 64 ? v / 64 : -1;  // the two cap centres come last
    const uint8_t expected = (ring == 3 || ring == 5 || ring == 7) ? 1 : 0;
    EXPECT_EQ(mask[v], expected) << "vertex " << v;
  }
}

TEST(AttentionMask, SmallRadiusMarksOnlyVerticesNearHits) {
  fx::Mesh c = fx::cylinder(0.3, 0, 1, 64, 10);
  const std::vector<float> J = {0, 0.5f, 0, 0, 0.9f, 0};
  const std::vector<int> parents = {-1, 0};
  std::vector<uint8_t> mask(c.nV());
  ASSERT_EQ(rn_attention_mask(c.V.data(), c.nV(), c.F.data(), c.nF(), J.data(), parents.data(),
                              2, 14, 0.02f, mask.data()),
            RN_OK);
  int marked = 0;
  for (int v = 0; v < c.nV(); ++v) {
    marked += mask[v];
    if (mask[v]) {
      const int ring = v / 64;
      EXPECT_TRUE(ring == 5 || ring == 9) << v;
    }
  }
  // 14 hits per ring, spaced 0.135, vertices every 0.029: each hit has 1 or 2 vertices within 0.02.
  EXPECT_GE(marked, 2 * 14);
  EXPECT_LE(marked, 2 * 28);
}
