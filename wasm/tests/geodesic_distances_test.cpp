#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <vector>

#include "fixtures.h"
#include "rignet_core.h"

// Edge-path distance on fx::grid from (si, sj) to (i, j): diagonals run (+1, +1) only.
static double grid_path(int si, int sj, int i, int j, double h) {
  const int dx = i - si, dy = j - sj;
  if ((dx >= 0) == (dy >= 0) || dx == 0 || dy == 0) {
    const int a = std::abs(dx), b = std::abs(dy);
    return h * (std::sqrt(2.0) * std::min(a, b) + std::abs(a - b));
  }
  return h * (std::abs(dx) + std::abs(dy));
}

TEST(GeodesicDistances, FlatGridEqualsEdgePathDistance) {
  const int nx = 6, ny = 4;
  const double h = 0.25;
  fx::Mesh g = fx::grid(nx, ny, h);
  const int sources[2] = {0, 2 * (nx + 1) + 3};  // (0, 0) and (3, 2)
  std::vector<float> D(2 * g.nV());
  ASSERT_EQ(rn_geodesic_distances(g.V.data(), g.nV(), g.F.data(), g.nF(), sources, 2, D.data()),
            RN_OK);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const int v = j * (nx + 1) + i;
      EXPECT_NEAR(D[v], grid_path(0, 0, i, j, h), 1e-6) << i << "," << j;
      EXPECT_NEAR(D[g.nV() + v], grid_path(3, 2, i, j, h), 1e-6) << i << "," << j;
    }
}

TEST(GeodesicDistances, UnreachableIsEightPlusEuclidean) {
  fx::Mesh m = fx::two_triangles();
  const int src = 0;
  std::vector<float> D(6);
  ASSERT_EQ(rn_geodesic_distances(m.V.data(), 6, m.F.data(), 2, &src, 1, D.data()), RN_OK);
  EXPECT_FLOAT_EQ(D[0], 0);
  EXPECT_FLOAT_EQ(D[1], 1);
  EXPECT_FLOAT_EQ(D[2], 1);
  EXPECT_FLOAT_EQ(D[3], 13);
  EXPECT_FLOAT_EQ(D[4], 14);
  EXPECT_FLOAT_EQ(D[5], float(8 + std::sqrt(26.0)));
}

TEST(GeodesicDistances, RejectsBadSources) {
  fx::Mesh m = fx::two_triangles();
  std::vector<float> D(6);
  const int bad = 6;
  EXPECT_EQ(rn_geodesic_distances(m.V.data(), 6, m.F.data(), 2, &bad, 1, D.data()),
            RN_ERR_INDEX_OUT_OF_RANGE);
  m.V[0] = std::numeric_limits<float>::quiet_NaN();
  const int ok = 1;
  EXPECT_EQ(rn_geodesic_distances(m.V.data(), 6, m.F.data(), 2, &ok, 1, D.data()),
            RN_ERR_NON_FINITE);
}
