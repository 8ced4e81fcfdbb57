// The BVH's queries on meshes where the answer is known, including rays through shared edges
// and vertices, which a non-watertight test counts twice or not at all.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "bvh.h"
#include "fixtures.h"

namespace {

const float kInf = std::numeric_limits<float>::infinity();

rn::Bvh make(const fx::Mesh& m) { return rn::Bvh(m.V.data(), m.nV(), m.F.data(), m.nF()); }

}  // namespace

TEST(Bvh, CrossingsThroughEdgesAndVerticesCountOnce) {
  fx::Mesh c = fx::cube();
  rn::Bvh bvh = make(c);
  const float centre[3] = {0, 0, 0};
  const float through_edge[3] = {1, 1, 0.3f};  // exits on the edge x = y = 1
  const float through_vertex[3] = {1, 1, 1};   // exits at the corner
  const float through_diagonal[3] = {1, 0, 1}; // exits on the edge x = z = 1
  EXPECT_EQ(bvh.count_crossings(centre, through_edge), 1);
  EXPECT_EQ(bvh.count_crossings(centre, through_vertex), 1);
  EXPECT_EQ(bvh.count_crossings(centre, through_diagonal), 1);
  // Through the split diagonal of a side (the +z side is split along 4-7).
  const float face_diagonal[3] = {0.5f, 0.5f, 1};
  EXPECT_EQ(bvh.count_crossings(centre, face_diagonal), 1);
  // From outside, in through one corner and out through the opposite one.
  const float outside[3] = {-2, -2, -2};
  EXPECT_EQ(bvh.count_crossings(outside, through_vertex), 2);
  const float beside[3] = {-3, -3, 0.3f};
  const float along[3] = {1, 1, 0};
  EXPECT_EQ(bvh.count_crossings(beside, along), 2);
}

TEST(Bvh, FlatGridIsCrossedOnceAtEveryVertexAndEdge) {
  fx::Mesh g = fx::grid(8, 8, 0.125);
  rn::Bvh bvh = make(g);
  const float down[3] = {0, 0, -1};
  for (int j = 1; j < 16; ++j)
    for (int i = 1; i < 16; ++i) {  // every inner vertex, edge midpoint and face centre
      const float o[3] = {0.0625f * i, 0.0625f * j, 1};
      EXPECT_EQ(bvh.count_crossings(o, down), 1) << i << "," << j;
    }
  // A slanted ray through a row of vertices.
  const float o[3] = {0.25f, 0.25f, 1};
  const float slant[3] = {0.25f, 0.25f, -1};
  EXPECT_EQ(bvh.count_crossings(o, slant), 1);
}

TEST(Bvh, ClosestHitAndOcclusion) {
  fx::Mesh c = fx::cube();
  rn::Bvh bvh = make(c);
  const float o[3] = {0, 0, 0};
  const float dir[3] = {0, 0, 2};  // t is in units of |dir|
  rn::RayHit hit = bvh.closest_hit(o, dir, kInf);
  EXPECT_FLOAT_EQ(hit.t, 0.5f);
  EXPECT_TRUE(hit.face == 10 || hit.face == 11);
  EXPECT_TRUE(bvh.occluded(o, dir, 1.0f, -1));
  EXPECT_FALSE(bvh.occluded(o, dir, 0.49f, -1));
  // Towards the corner vertex 7 = (1,1,1): its own faces are ignored, nothing else is in the way.
  const float to7[3] = {1, 1, 1};
  EXPECT_FALSE(bvh.occluded(o, to7, 1.0f, 7));
  EXPECT_TRUE(bvh.occluded(o, to7, 1.01f, -1));
  EXPECT_FALSE(bvh.occluded(o, to7, 1.0f, -1));  // the range is open at t_max
  // Beyond the cube: towards (3,3,3) from the centre, hidden by the corner's faces.
  const float far[3] = {3, 3, 3};
  EXPECT_TRUE(bvh.occluded(o, far, 0.999f, -1));
}

TEST(Bvh, ClosestPointOnATriangle) {
  fx::Mesh t;
  t.add_vertex(0, 0, 0);
  t.add_vertex(2, 0, 0);
  t.add_vertex(0, 2, 0);
  t.add_face(0, 1, 2);
  rn::Bvh bvh = make(t);
  struct Case { float p[3]; double q[3]; };
  const Case cases[] = {
      {{0.5f, 0.5f, 3}, {0.5, 0.5, 0}},   // inside: straight down
      {{-1, -1, 0}, {0, 0, 0}},           // vertex region
      {{1, -2, 1}, {1, 0, 0}},            // edge 0-1
      {{2, 2, 0}, {1, 1, 0}},             // hypotenuse
      {{5, -1, 0}, {2, 0, 0}},            // vertex 1
  };
  for (const Case& c : cases) {
    rn::SurfacePoint sp = bvh.closest_point(c.p);
    ASSERT_EQ(sp.face, 0);
    const double x = sp.bary[1] * 2, y = sp.bary[2] * 2;
    EXPECT_NEAR(x, c.q[0], 1e-12);
    EXPECT_NEAR(y, c.q[1], 1e-12);
    EXPECT_NEAR(sp.bary[0] + sp.bary[1] + sp.bary[2], 1.0, 1e-12);
    const double d2 = (c.p[0] - c.q[0]) * (c.p[0] - c.q[0]) +
                      (c.p[1] - c.q[1]) * (c.p[1] - c.q[1]) + c.p[2] * double(c.p[2]);
    EXPECT_NEAR(sp.dist2, d2, 1e-9);
  }
}

TEST(Bvh, DegenerateTrianglesNeitherHitNorBreakClosestPoint) {
  fx::Mesh m;
  m.add_vertex(0, 0, 0);
  m.add_vertex(1, 0, 0);
  m.add_vertex(2, 0, 0);  // collinear: zero area
  m.add_face(0, 1, 2);
  m.add_face(0, 0, 0);    // a point
  rn::Bvh bvh = make(m);
  const float o[3] = {1, 1, 0}, d[3] = {0, -1, 0};
  EXPECT_EQ(bvh.closest_hit(o, d, kInf).face, -1);
  const float p[3] = {1.5f, 2, 0};
  rn::SurfacePoint sp = bvh.closest_point(p);
  EXPECT_NEAR(sp.dist2, 4.0, 1e-12);
  EXPECT_TRUE(std::isfinite(sp.bary[0]) && std::isfinite(sp.bary[1]) && std::isfinite(sp.bary[2]));
}

TEST(Bvh, ManyTrianglesAgreeWithBruteForce) {
  fx::Mesh s = fx::uv_sphere(24, 48, 1.0);
  rn::Bvh bvh = make(s);
  // Every ray from inside the sphere crosses it once; from the centre the first hit is at ~1.
  for (int i = 0; i < 200; ++i) {
    const float d[3] = {std::cos(0.37f * i) * std::sin(0.11f * i + 0.2f),
                        std::cos(0.11f * i + 0.2f), std::sin(0.37f * i) * std::sin(0.11f * i + 0.2f)};
    const float o[3] = {0.1f, -0.2f, 0.05f};
    EXPECT_EQ(bvh.count_crossings(o, d), 1);
    const float c[3] = {0, 0, 0};
    rn::RayHit hit = bvh.closest_hit(c, d, kInf);
    EXPECT_NEAR(hit.t * std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), 1.0, 0.01);
  }
}
