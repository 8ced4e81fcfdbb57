#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "fixtures.h"
#include "rignet_core.h"

namespace {

std::vector<uint8_t> inside(const fx::Mesh& m, const std::vector<float>& P) {
  std::vector<uint8_t> out(P.size() / 3, 7);
  EXPECT_EQ(rn_inside(m.V.data(), m.nV(), m.F.data(), m.nF(), P.data(), int(P.size() / 3),
                      out.data()),
            RN_OK);
  return out;
}

}  // namespace

TEST(Inside, CubeCentreInFarPointsOut) {
  fx::Mesh c = fx::cube();
  const std::vector<float> P = {0, 0, 0, 0.9f, -0.9f, 0.9f, 3, 0, 0, 0, -1.5f, 0, 0.5f, 0.5f, 0.5f};
  const std::vector<uint8_t> expected = {1, 1, 0, 0, 1};
  EXPECT_EQ(inside(c, P), expected);
}

TEST(Inside, CubeWithOneSideMissingStillVotesTheCentreIn) {
  for (int side = 0; side < 6; ++side) {
    fx::Mesh c = fx::cube(1.0, side);
    const std::vector<float> P = {0, 0, 0, 4, 4, 4};
    const std::vector<uint8_t> expected = {1, 0};
    EXPECT_EQ(inside(c, P), expected) << "side " << side;
  }
}

TEST(Inside, PointsOnTheGridOfAUShape) {
  fx::Mesh u = fx::u_shape(2);
  // In the arms and base; in the slot and above the arms outside.
  const std::vector<float> P = {0.5f, 2.5f, 0.5f, 2.5f, 2.5f, 0.5f, 1.5f, 0.5f, 0.5f,
                                1.5f, 2.0f, 0.5f, 1.5f, 1.01f, 0.5f, 0.5f, 2.5f, 1.5f};
  const std::vector<uint8_t> expected = {1, 1, 1, 0, 0, 0};
  EXPECT_EQ(inside(u, P), expected);
}
