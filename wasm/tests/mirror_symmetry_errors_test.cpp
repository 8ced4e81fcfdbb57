#include <gtest/gtest.h>

#include <cmath>

#include "fixtures.h"
#include "rignet_core.h"

TEST(MirrorSymmetryErrors, CubeIsSymmetricAboutAllThree) {
  fx::Mesh c = fx::cube();
  float e[3];
  ASSERT_EQ(rn_mirror_symmetry_errors(c.V.data(), c.nV(), c.F.data(), c.nF(), e), RN_OK);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(e[i], 0, 1e-7);
}

TEST(MirrorSymmetryErrors, TetrahedronKnownValues) {
  // Box [0,1]^3, diagonal sqrt3, centre 0.5. Mirroring about x = 0.5 maps the vertices to
  // (1,0,0), (0,0,0), (1,1,0), (1,0,1): two land on vertices; (1,1,0) is nearest to the
  // midpoint (0.5,0.5,0) of an edge and (1,0,1) to (0.5,0,0.5), both at sqrt(1/2). Same for y
  // and z by symmetry.
  fx::Mesh t = fx::tetrahedron();
  float e[3];
  ASSERT_EQ(rn_mirror_symmetry_errors(t.V.data(), t.nV(), t.F.data(), t.nF(), e), RN_OK);
  const double expected = 2 * std::sqrt(0.5) / 4.0 / std::sqrt(3.0);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(e[i], expected, 1e-6);
}

TEST(MirrorSymmetryErrors, ShearedBoxIsNotSymmetricInX) {
  fx::Mesh c = fx::cube();
  for (int v = 0; v < c.nV(); ++v)  // shear x by y: the top slides to +x
    c.V[3 * v] += 0.5f * c.V[3 * v + 1];
  float e[3];
  ASSERT_EQ(rn_mirror_symmetry_errors(c.V.data(), c.nV(), c.F.data(), c.nF(), e), RN_OK);
  EXPECT_GT(e[0], 0.05);
  EXPECT_NEAR(e[2], 0, 1e-7);  // still symmetric about z
}
