#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "fixtures.h"
#include "rignet_core.h"

namespace {

struct Result {
  std::vector<float> normals, thickness;
  int status;
};

Result thickness(const fx::Mesh& m, float cap = 1.0f) {
  Result r{std::vector<float>(3 * m.nV()), std::vector<float>(m.nV()), 0};
  r.status = rn_vertex_thickness(m.V.data(), m.nV(), m.F.data(), m.nF(), cap, r.normals.data(),
                                 r.thickness.data());
  return r;
}

}  // namespace

TEST(VertexThickness, SphereNormalsPointOutAndThicknessIsTheDiameter) {
  fx::Mesh s = fx::uv_sphere(32, 64, 0.5);
  Result r = thickness(s);
  ASSERT_EQ(r.status, RN_OK);
  for (int v = 0; v < s.nV(); ++v) {
    const float* p = &s.V[3 * v];
    const float* n = &r.normals[3 * v];
    EXPECT_NEAR(n[0] * p[0] + n[1] * p[1] + n[2] * p[2], 0.5, 0.01) << v;  // n = p / |p|
    EXPECT_NEAR(r.thickness[v], 1.0, 0.01) << v;
  }
}

TEST(VertexThickness, InsideOutWindingIsTurnedAndTheCapHolds) {
  fx::Mesh s = fx::uv_sphere(16, 32, 0.5);
  for (int f = 0; f < s.nF(); ++f) std::swap(s.F[3 * f + 1], s.F[3 * f + 2]);
  Result r = thickness(s, 0.25f);
  ASSERT_EQ(r.status, RN_OK);
  for (int v = 0; v < s.nV(); ++v) {
    const float* p = &s.V[3 * v];
    EXPECT_GT(r.normals[3 * v] * p[0] + r.normals[3 * v + 1] * p[1] + r.normals[3 * v + 2] * p[2], 0.4f);
    EXPECT_FLOAT_EQ(r.thickness[v], 0.25f);
  }
}

TEST(VertexThickness, AnOpenSheetHasNoThickness) {
  fx::Mesh g = fx::grid(4, 4);
  Result r = thickness(g);
  ASSERT_EQ(r.status, RN_OK);
  for (float t : r.thickness) EXPECT_EQ(t, 0.0f);
  for (int v = 0; v < g.nV(); ++v) EXPECT_NEAR(std::fabs(r.normals[3 * v + 2]), 1.0f, 1e-6f);
}

TEST(VertexThickness, BadArgumentsAreRefused) {
  fx::Mesh s = fx::uv_sphere(8, 16, 0.5);
  std::vector<float> n(3 * s.nV()), t(s.nV());
  EXPECT_EQ(rn_vertex_thickness(s.V.data(), s.nV(), s.F.data(), s.nF(), 0.0f, n.data(), t.data()),
            RN_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(rn_vertex_thickness(s.V.data(), s.nV(), s.F.data(), s.nF(), NAN, n.data(), t.data()),
            RN_ERR_NON_FINITE);
  EXPECT_EQ(rn_vertex_thickness(s.V.data(), s.nV(), s.F.data(), 0, 1.0f, n.data(), t.data()),
            RN_ERR_EMPTY_MESH);
}
