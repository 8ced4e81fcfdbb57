#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "fixtures.h"
#include "rignet_core.h"

TEST(InterpolateAttributes, BarycentricBlendOfTwoChannels) {
  fx::Mesh t = fx::tetrahedron();
  // Channel 0: the vertex index; channel 1: 10 at vertex 3 only.
  const std::vector<float> A = {0, 0, 1, 0, 2, 0, 3, 10};
  const std::vector<int> face = {3, 0};  // face 3 = (1, 2, 3), face 0 = (0, 2, 1)
  const std::vector<float> bary = {0.25f, 0.25f, 0.5f, 1, 0, 0};
  std::vector<float> out(4);
  ASSERT_EQ(rn_interpolate_attributes(t.F.data(), t.nF(), A.data(), 4, 2, face.data(),
                                      bary.data(), 2, out.data()),
            RN_OK);
  EXPECT_FLOAT_EQ(out[0], 0.25f * 1 + 0.25f * 2 + 0.5f * 3);
  EXPECT_FLOAT_EQ(out[1], 5);
  EXPECT_FLOAT_EQ(out[2], 0);
  EXPECT_FLOAT_EQ(out[3], 0);
}

TEST(InterpolateAttributes, ClosestPointsRoundTripReproducesVertexAttributes) {
  fx::Mesh s = fx::uv_sphere(8, 12);
  std::vector<float> A(s.nV());
  for (int v = 0; v < s.nV(); ++v) A[v] = s.V[3 * v + 1] * 2 + s.V[3 * v];
  std::vector<int> face(s.nV());
  std::vector<float> bary(3 * s.nV()), dist(s.nV()), out(s.nV());
  ASSERT_EQ(rn_closest_points(s.V.data(), s.nV(), s.F.data(), s.nF(), s.V.data(), s.nV(),
                              face.data(), bary.data(), dist.data()),
            RN_OK);
  ASSERT_EQ(rn_interpolate_attributes(s.F.data(), s.nF(), A.data(), s.nV(), 1, face.data(),
                                      bary.data(), s.nV(), out.data()),
            RN_OK);
  for (int v = 0; v < s.nV(); ++v) {
    EXPECT_NEAR(dist[v], 0, 1e-6);
    EXPECT_NEAR(out[v], A[v], 1e-5);
  }
}

TEST(InterpolateAttributes, RejectsBadFacesAndNaN) {
  fx::Mesh t = fx::tetrahedron();
  std::vector<float> A = {0, 1, 2, 3};
  const int face = 4;
  const float bary[3] = {1, 0, 0};
  float out;
  EXPECT_EQ(rn_interpolate_attributes(t.F.data(), 4, A.data(), 4, 1, &face, bary, 1, &out),
            RN_ERR_INDEX_OUT_OF_RANGE);
  const int ok = 0;
  A[2] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(rn_interpolate_attributes(t.F.data(), 4, A.data(), 4, 1, &ok, bary, 1, &out),
            RN_ERR_NON_FINITE);
}
