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

// Two grids side by side with a gap of one cell, as separately modelled pieces: RigNet's
// nearest-neighbour links make the second reachable across the gap (not 8 + Euclidean).
static fx::Mesh two_grids_with_gap(int n, double h, double gap, bool flip_second) {
  fx::Mesh m = fx::grid(n, n, h);
  const int base = m.nV();
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.add_vertex(n * h + gap + i * h, j * h, 0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      int a = base + j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      if (flip_second) { m.add_face(a, c, b); m.add_face(a, d, c); }
      else { m.add_face(a, b, c); m.add_face(a, c, d); }
    }
  return m;
}

TEST(GeodesicDistances, SeparatePiecesAreBridgedLikeRigNet) {
  const int n = 4;
  const double h = 0.1;
  fx::Mesh m = two_grids_with_gap(n, h, h, false);
  const int src = n;  // (n, 0): the first grid's corner facing the gap
  std::vector<float> D(m.nV());
  ASSERT_EQ(rn_geodesic_distances(m.V.data(), m.nV(), m.F.data(), m.nF(), &src, 1, D.data()), RN_OK);
  const int across = (n + 1) * (n + 1);  // (0, 0) of the second grid, h away from the source
  EXPECT_NEAR(D[across], h, 1e-6);
  for (float d : D) EXPECT_LT(d, 2.0f);  // every vertex reached through the bridge
}

TEST(GeodesicDistances, PiecesFacingAwayAreNotBridged) {
  // Opposite normals (cosine -1 < -0.5): RigNet drops the link, so the pieces stay apart.
  const int n = 4;
  const double h = 0.1;
  fx::Mesh m = two_grids_with_gap(n, h, h, true);
  const int src = n;
  std::vector<float> D(m.nV());
  ASSERT_EQ(rn_geodesic_distances(m.V.data(), m.nV(), m.F.data(), m.nF(), &src, 1, D.data()), RN_OK);
  EXPECT_NEAR(D[(n + 1) * (n + 1)], 8 + h, 1e-5);
}
