#include <gtest/gtest.h>

#include <cmath>

#include "fixtures.h"
#include "mesh_graph.h"

TEST(MeshGraph, TetrahedronIsComplete) {
  fx::Mesh t = fx::tetrahedron();
  rn::MeshGraph g = rn::build_mesh_graph(t.V.data(), t.nV(), t.F.data(), t.nF());
  ASSERT_EQ(g.offset.size(), 5u);
  EXPECT_EQ(g.nbr.size(), 12u);
  for (int v = 0; v < 4; ++v) {
    EXPECT_EQ(g.offset[v + 1] - g.offset[v], 3);
    int expected = 0;
    for (int e = g.offset[v]; e < g.offset[v + 1]; ++e, ++expected) {
      if (expected == v) ++expected;
      EXPECT_EQ(g.nbr[e], expected);
    }
  }
  // Lengths: 0-1 is 1, 1-2 is sqrt2.
  EXPECT_FLOAT_EQ(g.length[g.offset[0]], 1.0f);
  EXPECT_FLOAT_EQ(g.length[g.offset[1] + 1], float(std::sqrt(2.0)));
}

TEST(Dijkstra, BoundedMultiSourceRunsResetCleanly) {
  fx::Mesh line = fx::grid(6, 1);  // 2 rows of 7 vertices, h = 1
  rn::MeshGraph g = rn::build_mesh_graph(line.V.data(), line.nV(), line.F.data(), line.nF());
  rn::Dijkstra d(g);
  d.run_from(0, 2.5);  // settles (0,0),(1,0),(2,0),(0,1),(1,1) and (2,1) at 1 + sqrt2
  EXPECT_EQ(d.settled().size(), 6u);
  EXPECT_EQ(d.settled()[0], 0);
  EXPECT_FLOAT_EQ(d.distance(2), 2.0f);
  EXPECT_FLOAT_EQ(d.distance(9), float(1.0 + std::sqrt(2.0)));
  EXPECT_EQ(d.distance(3), rn::Dijkstra::kInfinity);
  // Two seeds at the ends; the second starts 0.5 behind.
  const int seeds[2] = {0, 6};
  const float start[2] = {0.0f, 0.5f};
  d.run(seeds, start, 2, rn::Dijkstra::kInfinity);
  EXPECT_EQ(d.settled().size(), 14u);
  EXPECT_FLOAT_EQ(d.distance(3), 3.0f);
  EXPECT_EQ(d.source(3), 0);
  EXPECT_FLOAT_EQ(d.distance(4), 2.5f);
  EXPECT_EQ(d.source(4), 1);
  EXPECT_FLOAT_EQ(d.distance(2), 2.0f);  // not left over from the first run
}
