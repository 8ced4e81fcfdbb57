#include <gtest/gtest.h>

#include <vector>

#include "fixtures.h"
#include "rignet_core.h"

TEST(ConnectedComponents, TwoTrianglesAndALoneVertex) {
  fx::Mesh m = fx::two_triangles();
  // Reorder so that the second triangle's vertices come first: ids follow first vertex.
  std::vector<int> F = {3, 4, 5, 0, 1, 2};
  std::vector<int> comp(7, -1);
  int count = -1;
  ASSERT_EQ(rn_connected_components(F.data(), 2, 7, comp.data(), &count), RN_OK);
  EXPECT_EQ(count, 3);
  const int expected[7] = {0, 0, 0, 1, 1, 1, 2};
  for (int v = 0; v < 7; ++v) EXPECT_EQ(comp[v], expected[v]);
}

TEST(ConnectedComponents, ChainOfFacesIsOneComponent) {
  fx::Mesh g = fx::grid(5, 3);
  std::vector<int> comp(g.nV());
  int count = 0;
  ASSERT_EQ(rn_connected_components(g.F.data(), g.nF(), g.nV(), comp.data(), &count), RN_OK);
  EXPECT_EQ(count, 1);
  // No faces: every vertex alone.
  ASSERT_EQ(rn_connected_components(nullptr, 0, 4, comp.data(), &count), RN_OK);
  EXPECT_EQ(count, 4);
  EXPECT_EQ(comp[3], 3);
}

TEST(ConnectedComponents, RejectsBadIndices) {
  std::vector<int> F = {0, 1, 3};
  std::vector<int> comp(3);
  int count = 0;
  EXPECT_EQ(rn_connected_components(F.data(), 1, 3, comp.data(), &count),
            RN_ERR_INDEX_OUT_OF_RANGE);
  EXPECT_EQ(rn_connected_components(F.data(), 1, 0, comp.data(), &count), RN_ERR_EMPTY_MESH);
  EXPECT_EQ(rn_connected_components(F.data(), -1, 3, comp.data(), &count),
            RN_ERR_INVALID_ARGUMENT);
}
