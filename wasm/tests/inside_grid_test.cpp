// InsideTest (inside.h) against the exact test it accelerates, point_inside: the same answer for
// every point, on closed meshes (where the grid answers) and open ones (where it must not).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "bvh.h"
#include "fixtures.h"
#include "inside.h"

namespace {

// Random points in the box around the mesh, points near its vertices and samples of random
// segments between vertices (as rn_segment_outside_fraction asks); returns the number answered
// by the grid, failing on any answer that differs from point_inside.
int compare(const fx::Mesh& m, bool expect_grid, uint64_t seed) {
  const rn::Bvh bvh(m.V.data(), m.nV(), m.F.data(), m.nF());
  // Reach: the random points go up to 0.2 of the box beyond it; some far ones test every face.
  rn::InsideTest inside(m.V.data(), m.nV(), m.F.data(), m.nF(), rn::largest_coordinate(m.V.data(), m.V.size() / 3));
  EXPECT_EQ(inside.has_grid(), expect_grid);
  float lo[3], hi[3];
  m.bounds(lo, hi);
  fx::Lcg r{seed};
  int asked = 0, mismatches = 0;
  auto check = [&](const float p[3]) {
    ++asked;
    const bool expected = rn::point_inside(bvh, p);
    if (inside(p) != expected && ++mismatches <= 5)
      ADD_FAILURE() << "point " << p[0] << " " << p[1] << " " << p[2] << " expected " << expected;
  };
  for (int i = 0; i < 20000; ++i) {
    float p[3];
    for (int a = 0; a < 3; ++a) {
      const float pad = 0.2f * (hi[a] - lo[a]) + 1e-3f;
      p[a] = float(lo[a] - pad + (hi[a] - lo[a] + 2 * pad) * r.next());
    }
    check(p);
  }
  for (int i = 0; i < 20000; ++i) {
    const int v = int(r.next() * m.nV());
    const double scale = std::pow(10.0, -1 - 5 * r.next());  // 1e-1 .. 1e-6 of the box
    float p[3];
    for (int a = 0; a < 3; ++a)
      p[a] = float(m.V[3 * v + a] + scale * (hi[a] - lo[a] + 1e-3) * (2 * r.next() - 1));
    check(p);
  }
  for (int i = 0; i < 2000; ++i) {
    const int v = int(r.next() * m.nV()), w = int(r.next() * m.nV());
    for (int k = 0; k < 10; ++k) {
      float p[3];
      for (int a = 0; a < 3; ++a) p[a] = float(m.V[3 * v + a] + (m.V[3 * w + a] - m.V[3 * v + a]) * (k / 9.0));
      check(p);
    }
  }
  EXPECT_EQ(mismatches, 0);
  return asked - inside.exact_tests();
}

// Copies of b appended to a, moved by (dx, dy, dz): overlapping closed pieces.
void append(fx::Mesh& a, const fx::Mesh& b, double dx, double dy, double dz) {
  const int offset = a.nV();
  for (int v = 0; v < b.nV(); ++v) a.add_vertex(b.V[3 * v] + dx, b.V[3 * v + 1] + dy, b.V[3 * v + 2] + dz);
  for (int i : b.F) a.F.push_back(i + offset);
}

TEST(InsideGrid, SameAnswersOnClosedMeshes) {
  EXPECT_GT(compare(fx::uv_sphere(30, 60), true, 1), 15000);
  EXPECT_GT(compare(fx::cylinder(0.05, 0.0, 0.45, 24, 15), true, 2), 10000);
  compare(fx::cube(), true, 3);  // 12 faces: a coarse grid, most cells crossed
  EXPECT_GT(compare(fx::u_shape(3), true, 4), 10000);
  fx::Mesh many = fx::uv_sphere(20, 40, 0.5);
  append(many, fx::cylinder(0.1, -1.0, 1.0, 16, 20), 0.3, 0, 0);  // intersecting pieces
  append(many, fx::cube(0.2), 0, 0.6, 0.1);
  EXPECT_GT(compare(many, true, 5), 10000);
  EXPECT_GT(compare(fx::uv_sphere(16, 32, 1.0, 10, -20, 5), true, 6), 10000);  // off the origin
  // Small and far from the origin: the margin (relative to the coordinates) exceeds the cells.
  EXPECT_EQ(compare(fx::uv_sphere(16, 32, 1e-3, 1e3, -2e3, 5e2), false, 11), 0);
}

TEST(InsideGrid, OpenMeshesTakeTheExactTest) {
  EXPECT_EQ(compare(fx::cube(1.0, 2), false, 7), 0);
  EXPECT_EQ(compare(fx::grid(10, 10), false, 8), 0);
  fx::Mesh fin = fx::cube();  // a face repeated three times: an edge in 3 faces
  for (int i = 0; i < 3; ++i) fin.F.push_back(fin.F[i]);
  EXPECT_EQ(compare(fin, false, 9), 0);
  fx::Mesh degenerate = fx::cube();
  degenerate.add_face(0, 0, 1);
  degenerate.add_face(0, 0, 1);
  EXPECT_EQ(compare(degenerate, false, 10), 0);
}

}  // namespace
