#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <vector>

#include "fixtures.h"
#include "rignet_core.h"

namespace {

std::vector<int> neighbors(const fx::Mesh& m, float radius, int k, uint32_t seed) {
  std::vector<int> nbr(size_t(m.nV()) * k, -1);
  EXPECT_EQ(rn_geodesic_neighbors(m.V.data(), m.nV(), m.F.data(), m.nF(), radius, k, seed,
                                  nbr.data()),
            RN_OK);
  return nbr;
}

}  // namespace

TEST(GeodesicNeighbors, BallOfAGridVertexInDistanceOrder) {
  fx::Mesh g = fx::grid(4, 4);  // vertex (i, j) = 5 j + i, h = 1
  std::vector<int> nbr = neighbors(g, 1.5f, 8, 1);
  // (2, 2) = 12: four axis neighbours at 1, then the two diagonal ones at sqrt2.
  const int expected[8] = {12, 7, 11, 13, 17, 6, 18, 12};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(nbr[8 * 12 + i], expected[i]);
  // Radius is exclusive: at exactly 1 only the vertex itself remains.
  nbr = neighbors(g, 1.0f, 3, 1);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(nbr[3 * 12 + i], 12);
}

TEST(GeodesicNeighbors, RandomSubsetIsDistinctInsideTheBallAndSeeded) {
  fx::Mesh g = fx::grid(8, 8, 0.1);
  const int k = 5;
  std::vector<int> a = neighbors(g, 0.35f, k, 7), b = neighbors(g, 0.35f, k, 7);
  std::vector<int> c = neighbors(g, 0.35f, k, 8);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  std::vector<float> D(size_t(g.nV()) * g.nV());
  std::vector<int> all(g.nV());
  for (int v = 0; v < g.nV(); ++v) all[v] = v;
  ASSERT_EQ(rn_geodesic_distances(g.V.data(), g.nV(), g.F.data(), g.nF(), all.data(), g.nV(),
                                  D.data()),
            RN_OK);
  for (int v = 0; v < g.nV(); ++v) {
    int ball = 0;
    for (int u = 0; u < g.nV(); ++u) ball += u != v && D[size_t(v) * g.nV() + u] < 0.35f;
    std::vector<int> others;  // row after the vertex itself, padding left out
    for (int i = 1; i < k; ++i)
      if (a[k * v + i] != v) others.push_back(a[k * v + i]);
    EXPECT_EQ(a[k * v], v);
    EXPECT_EQ(int(others.size()), std::min(ball, k - 1));
    EXPECT_EQ(std::set<int>(others.begin(), others.end()).size(), others.size());
    for (int u : others) EXPECT_LT(D[size_t(v) * g.nV() + u], 0.35f);
  }
}

TEST(GeodesicNeighbors, OtherComponentsAreNeverNeighbours) {
  fx::Mesh m = fx::two_triangles();
  std::vector<int> nbr = neighbors(m, 100.0f, 6, 3);
  for (int v = 0; v < 6; ++v)
    for (int i = 0; i < 6; ++i) EXPECT_EQ(nbr[6 * v + i] / 3, v / 3);
}

TEST(GeodesicNeighbors, RejectsBadArguments) {
  fx::Mesh g = fx::grid(2, 2);
  std::vector<int> nbr(9 * 65);
  EXPECT_EQ(rn_geodesic_neighbors(g.V.data(), 9, g.F.data(), 8, 0.1f, 0, 1, nbr.data()),
            RN_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(rn_geodesic_neighbors(g.V.data(), 9, g.F.data(), 8, -1.0f, 4, 1, nbr.data()),
            RN_ERR_INVALID_ARGUMENT);
}
