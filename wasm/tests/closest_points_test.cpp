#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fixtures.h"
#include "rignet_core.h"

TEST(ClosestPoints, OnTheCubeAndOnAVertex) {
  fx::Mesh c = fx::cube();
  const std::vector<float> P = {0.2f, 0.3f, 3, 2, 2, 2, 0, 0, 0.9f};
  std::vector<int> face(3);
  std::vector<float> bary(9), dist(3);
  ASSERT_EQ(rn_closest_points(c.V.data(), c.nV(), c.F.data(), c.nF(), P.data(), 3, face.data(),
                              bary.data(), dist.data()),
            RN_OK);
  EXPECT_FLOAT_EQ(dist[0], 2);
  EXPECT_TRUE(face[0] == 10 || face[0] == 11);
  EXPECT_FLOAT_EQ(dist[1], float(std::sqrt(3.0)));
  EXPECT_NEAR(dist[2], 0.1, 1e-6);
  // The barycentric point reproduces the closest point.
  for (int p = 0; p < 3; ++p) {
    double q[3] = {0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i) q[i] += bary[3 * p + k] * c.V[3 * c.F[3 * face[p] + k] + i];
    double d = std::sqrt((q[0] - P[3 * p]) * (q[0] - P[3 * p]) +
                         (q[1] - P[3 * p + 1]) * (q[1] - P[3 * p + 1]) +
                         (q[2] - P[3 * p + 2]) * (q[2] - P[3 * p + 2]));
    EXPECT_NEAR(d, dist[p], 1e-6);
  }
  // (2,2,2) is nearest to the corner (1,1,1): all weight on vertex 7.
  for (int k = 0; k < 3; ++k)
    if (c.F[3 * face[1] + k] == 7) EXPECT_FLOAT_EQ(bary[3 + k], 1);
}
