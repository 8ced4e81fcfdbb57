// CrossingColumns (crossing_columns.h) against the BVH's count of the same rays: equal for every
// origin, in directions that shear each way, along the axes (grid-aligned meshes put origins
// on shared edges and vertices), on open, degenerate and off-origin meshes, and for origins
// beyond the reach the columns were built for.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "bvh.h"
#include "crossing_columns.h"
#include "fixtures.h"

namespace {

const float kDirections[][3] = {
    {0.9128709f, 0.3162278f, 0.2581989f}, {-0.2672612f, 0.9258201f, 0.2672612f},
    {0.3015113f, -0.2156655f, 0.9287093f}, {0, 0, 1}, {0, -1, 0}, {-1, 0, 0}, {1, 1, 1}};

// Origins: random in a box 0.3 larger than the mesh's on each side, on vertices, and on the
// midpoints of edges (the ray passes exactly through shared edges of axis-aligned meshes).
// reach: what the columns are built for (0: the vertices' own).
void compare(const fx::Mesh& m, uint64_t seed, float reach = 0) {
  const rn::Bvh bvh(m.V.data(), m.nV(), m.F.data(), m.nF());
  float lo[3], hi[3];
  m.bounds(lo, hi);
  std::vector<float> origins;
  fx::Lcg r{seed};
  for (int i = 0; i < 3000; ++i)
    for (int a = 0; a < 3; ++a) {
      const float pad = 0.3f * (hi[a] - lo[a]) + 1e-3f;
      origins.push_back(float(lo[a] - pad + (hi[a] - lo[a] + 2 * pad) * r.next()));
    }
  origins.insert(origins.end(), m.V.begin(), m.V.end());
  for (size_t f = 0; f < m.F.size(); f += 3)
    for (int a = 0; a < 3; ++a) origins.push_back(0.5f * (m.V[3 * m.F[f] + a] + m.V[3 * m.F[f + 1] + a]));
  int mismatches = 0, crossed = 0;
  for (const float* d : kDirections) {
    const rn::CrossingColumns columns(m.V.data(), m.nV(), m.F.data(), m.nF(), d, reach);
    for (size_t i = 0; i < origins.size(); i += 3) {
      const int expected = bvh.count_crossings(&origins[i], d), got = columns.count(&origins[i]);
      crossed += expected > 0;
      if (got != expected && ++mismatches <= 5)
        ADD_FAILURE() << "origin " << origins[i] << " " << origins[i + 1] << " " << origins[i + 2]
                      << " dir " << d[0] << " " << d[1] << " " << d[2] << ": " << got << " != " << expected;
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(crossed, 0);  // the rays do hit something
}

TEST(CrossingColumns, SameCountsAsTheBvh) {
  compare(fx::uv_sphere(30, 60), 1);
  compare(fx::cylinder(0.05, 0.0, 0.45, 24, 15), 2);
  compare(fx::cube(), 3);
  compare(fx::u_shape(3), 4);
  compare(fx::grid(10, 10), 5);  // open, flat, axis-aligned
  compare(fx::cube(1.0, 2), 6);  // open box
  compare(fx::uv_sphere(16, 32, 1e-3, 1e3, -2e3, 5e2), 7);  // small and far from the origin
}

TEST(CrossingColumns, OriginsBeyondTheReachTestEveryFace) {
  // Built for the vertices only: the random origins around the mesh lie beyond it.
  compare(fx::uv_sphere(12, 24, 1.0, 0.5, 0.5, 0.5), 8);
  // Built for a reach far larger than the mesh: wide padding, same counts.
  compare(fx::uv_sphere(12, 24), 9, 1e4f);
}

TEST(CrossingColumns, DegenerateFaces) {
  fx::Mesh m = fx::cube();
  m.add_face(0, 0, 1);  // a repeated vertex
  m.add_vertex(0.25, 0.25, 0.25);
  m.add_vertex(0.25, 0.25, 0.25);
  m.add_vertex(0.25, 0.25, 0.25);
  m.add_face(8, 9, 10);  // three coincident vertices
  compare(m, 10);
}

}  // namespace
