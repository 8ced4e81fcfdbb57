#include <gtest/gtest.h>

#include <vector>

#include "fixtures.h"
#include "rignet_core.h"

TEST(OneRing, TetrahedronRowsSortedAndPadded) {
  fx::Mesh t = fx::tetrahedron();
  std::vector<int> nbr(4 * 5, -1);
  ASSERT_EQ(rn_one_ring(t.F.data(), t.nF(), 4, 5, nbr.data()), RN_OK);
  const int expected[4][5] = {{1, 2, 3, 0, 0}, {0, 2, 3, 1, 1}, {0, 1, 3, 2, 2}, {0, 1, 2, 3, 3}};
  for (int v = 0; v < 4; ++v)
    for (int i = 0; i < 5; ++i) EXPECT_EQ(nbr[5 * v + i], expected[v][i]);
  ASSERT_EQ(rn_one_ring(t.F.data(), t.nF(), 4, 2, nbr.data()), RN_OK);
  EXPECT_EQ(nbr[0], 1);
  EXPECT_EQ(nbr[1], 2);
  EXPECT_EQ(nbr[6], 0);
  EXPECT_EQ(nbr[7], 1);
}

TEST(OneRing, LoneVertexIsItsOwnNeighbour) {
  fx::Mesh t = fx::tetrahedron();
  std::vector<int> nbr(5 * 3);
  ASSERT_EQ(rn_one_ring(t.F.data(), t.nF(), 5, 3, nbr.data()), RN_OK);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(nbr[12 + i], 4);
}

TEST(OneRing, RejectsBadArguments) {
  fx::Mesh t = fx::tetrahedron();
  std::vector<int> nbr(4 * 65);
  EXPECT_EQ(rn_one_ring(t.F.data(), t.nF(), 4, 0, nbr.data()), RN_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(rn_one_ring(t.F.data(), t.nF(), 4, 65, nbr.data()), RN_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(rn_one_ring(t.F.data(), t.nF(), 3, 3, nbr.data()), RN_ERR_INDEX_OUT_OF_RANGE);
}
