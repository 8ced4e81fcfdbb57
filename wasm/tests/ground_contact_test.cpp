#include <gtest/gtest.h>

#include <cmath>

#include "fixtures.h"
#include "rignet_core.h"

namespace {

enum { kMinusX, kPlusX, kMinusY, kPlusY, kMinusZ, kPlusZ };

// The cube [-1,1]^3 stretched to [0,2] x [0,1] x [0,4] (L = 4).
fx::Mesh cuboid() {
  fx::Mesh m = fx::cube(0.5);
  for (int v = 0; v < m.nV(); ++v) {
    m.V[3 * v] = 2 * (m.V[3 * v] + 0.5f);
    m.V[3 * v + 1] = m.V[3 * v + 1] + 0.5f;
    m.V[3 * v + 2] = 4 * (m.V[3 * v + 2] + 0.5f);
  }
  return m;
}

}  // namespace

TEST(GroundContact, CuboidKnownValues) {
  fx::Mesh c = cuboid();
  float g[24];
  ASSERT_EQ(rn_ground_contact(c.V.data(), c.nV(), c.F.data(), c.nF(), 0.01f, g), RN_OK);
  // Per axis: the side's area (both triangles), the same rectangle as footprint, the extent.
  const double side[3] = {1 * 4 / 16.0, 2 * 4 / 16.0, 2 * 1 / 16.0};
  const double extent[3] = {2 / 4.0, 1 / 4.0, 4 / 4.0};
  for (int d = 0; d < 6; ++d) {
    EXPECT_NEAR(g[4 * d], side[d / 2], 1e-6) << d;
    EXPECT_NEAR(g[4 * d + 1], side[d / 2], 1e-6) << d;
    EXPECT_NEAR(g[4 * d + 2], extent[d / 2], 1e-6) << d;
    EXPECT_NEAR(g[4 * d + 3], 0.5, 1e-6) << d;  // a box's area sits at its middle
  }
}

TEST(GroundContact, FlatFootUnderARoundHead) {
  // A "character": a flat-bottomed box (a foot) under a sphere (a head), y up. Standing on -y it
  // has flat contact; upside down (+y as down) only the sphere's pole touches.
  fx::Mesh m = fx::cube(0.25);
  for (int v = 0; v < m.nV(); ++v) m.V[3 * v + 1] += 0.25f;  // y in [0, 0.5]
  fx::Mesh head = fx::uv_sphere(24, 32, 0.25, 0, 1.25, 0);   // y in [1, 1.5]
  const int offset = m.nV();
  m.V.insert(m.V.end(), head.V.begin(), head.V.end());
  for (int i : head.F) m.F.push_back(i + offset);
  float g[24];
  ASSERT_EQ(rn_ground_contact(m.V.data(), m.nV(), m.F.data(), m.nF(), 0.005f, g), RN_OK);
  EXPECT_NEAR(g[4 * kMinusY], 0.5 * 0.5 / (1.5 * 1.5), 1e-6);  // the foot's whole sole
  EXPECT_LT(g[4 * kPlusY], 0.05 * g[4 * kMinusY]);             // the sphere's pole fan
  EXPECT_GT(g[4 * kMinusY + 1], 10 * g[4 * kPlusY + 1]);        // footprint
  EXPECT_NEAR(g[4 * kMinusY + 2], 1.0, 1e-6);                   // y is the longest side
  EXPECT_NEAR(g[4 * kMinusY + 3] + g[4 * kPlusY + 3], 1.0, 1e-6);  // the same centroid, seen from both ends
  EXPECT_NEAR(g[4 * kMinusX + 2], 0.5 / 1.5, 1e-6);
}

TEST(GroundContact, ContactNeedsANearlyLevelFace) {
  // One triangle tilted by t about x: contact along y when cos t >= 0.9 (t <= 25.8 degrees).
  for (double deg : {20.0, 30.0}) {
    const double t = deg * fx::kPi / 180;
    fx::Mesh m;
    m.add_vertex(0, 0, 0);
    m.add_vertex(1, 0, 0);
    m.add_vertex(0, std::sin(t), std::cos(t));
    m.add_face(0, 1, 2);
    float g[24];
    ASSERT_EQ(rn_ground_contact(m.V.data(), m.nV(), m.F.data(), m.nF(), 1.0f, g), RN_OK);
    EXPECT_NEAR(g[4 * kMinusY], deg < 25 ? 0.5 : 0.0, 1e-6) << deg;
    EXPECT_NEAR(g[4 * kPlusY], g[4 * kMinusY], 1e-7) << deg;  // either side of the face
  }
}

TEST(GroundContact, SlabLimitsWhatTouches) {
  // A unit square grid in z = 0 (L = 1): as "down" along -y only the bottom row of vertices and
  // no whole face is within slab 0; with slab 1 all the vertices are, but no face is level.
  fx::Mesh m = fx::grid(4, 4, 0.25);
  float g[24];
  ASSERT_EQ(rn_ground_contact(m.V.data(), m.nV(), m.F.data(), m.nF(), 0.0f, g), RN_OK);
  EXPECT_NEAR(g[4 * kMinusY + 1], 0.0, 1e-7);  // a line: x extent 1, z extent 0
  EXPECT_NEAR(g[4 * kMinusZ], 1.0, 1e-6);      // the grid lies flat across z
  EXPECT_NEAR(g[4 * kMinusZ + 2], 0.0, 1e-7);
  EXPECT_NEAR(g[4 * kMinusZ + 3], 0.0, 1e-7);  // no extent: 0 by definition
  ASSERT_EQ(rn_ground_contact(m.V.data(), m.nV(), m.F.data(), m.nF(), 1.0f, g), RN_OK);
  EXPECT_NEAR(g[4 * kMinusY], 0.0, 1e-7);
  EXPECT_NEAR(g[4 * kMinusY + 3], 0.5, 1e-6);
}

TEST(GroundContact, RefusesBadInput) {
  fx::Mesh c = fx::cube();
  float g[24];
  EXPECT_EQ(rn_ground_contact(c.V.data(), c.nV(), c.F.data(), c.nF(), NAN, g), RN_ERR_NON_FINITE);
  EXPECT_EQ(rn_ground_contact(c.V.data(), c.nV(), c.F.data(), c.nF(), -0.1f, g), RN_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(rn_ground_contact(c.V.data(), c.nV(), c.F.data(), c.nF(), 1.5f, g), RN_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(rn_ground_contact(c.V.data(), c.nV(), c.F.data(), c.nF(), 0.01f, nullptr), RN_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(rn_ground_contact(c.V.data(), 0, c.F.data(), c.nF(), 0.01f, g), RN_ERR_EMPTY_MESH);
  std::vector<int> bad = c.F;
  bad[4] = 99;
  EXPECT_EQ(rn_ground_contact(c.V.data(), c.nV(), bad.data(), c.nF(), 0.01f, g), RN_ERR_INDEX_OUT_OF_RANGE);
  // Collinear points: a box with size but no face with area.
  const float line[9] = {0, 0, 0, 1, 0, 0, 2, 0, 0};
  const int tri[3] = {0, 1, 2};
  EXPECT_EQ(rn_ground_contact(line, 3, tri, 1, 0.01f, g), RN_ERR_DEGENERATE_MESH);
  const float point[9] = {1, 1, 1, 1, 1, 1, 1, 1, 1};
  EXPECT_EQ(rn_ground_contact(point, 3, tri, 1, 0.01f, g), RN_ERR_DEGENERATE_MESH);
}
