#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fixtures.h"
#include "rignet_core.h"

namespace {

struct Surface {
  std::vector<float> normals, thickness, cone;
  int status;
};

Surface cone(const fx::Mesh& m, int n_rays, float half_angle, float cap = 1.0f) {
  Surface r{std::vector<float>(3 * m.nV()), std::vector<float>(m.nV()), std::vector<float>(4 * m.nV()), 0};
  r.status = rn_vertex_thickness(m.V.data(), m.nV(), m.F.data(), m.nF(), cap, r.normals.data(), r.thickness.data());
  if (r.status == RN_OK)
    r.status = rn_cone_thickness(m.V.data(), m.nV(), m.F.data(), m.nF(), r.normals.data(), cap, n_rays,
                                 half_angle, r.cone.data());
  return r;
}

}  // namespace

// On a sphere of radius R each ray at angle a to the diameter is a chord of length 2R cos a whose
// middle is the centre's foot on it: the axis gives offset R along -n, the ring cos^2(a) R.
TEST(ConeThickness, OnASphereTheMeanMiddleAndLengthAreTheChords) {
  const double R = 0.5, a = 30 * M_PI / 180;
  const int n = 9;
  fx::Mesh s = fx::uv_sphere(48, 96, R);
  Surface r = cone(s, n, 30.0f);
  ASSERT_EQ(r.status, RN_OK);
  const double along = (R + (n - 1) * R * std::cos(a) * std::cos(a)) / n;
  const double length = (2 * R + (n - 1) * 2 * R * std::cos(a)) / n;
  for (int v = 0; v < s.nV(); ++v) {
    const float* p = &s.V[3 * v];
    const float* o = &r.cone[4 * v];
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(o[c], -p[c] / R * along, 0.01) << v;
    EXPECT_NEAR(o[3], length, 0.01) << v;
  }
}

TEST(ConeThickness, OneRayIsTheThicknessAlongTheNormal) {
  fx::Mesh c = fx::cylinder(0.2, 0.0, 1.0, 24, 8);
  Surface r = cone(c, 1, 45.0f);
  ASSERT_EQ(r.status, RN_OK);
  for (int v = 0; v < c.nV(); ++v) {
    EXPECT_FLOAT_EQ(r.cone[4 * v + 3], r.thickness[v]) << v;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(r.cone[4 * v + k], -r.normals[3 * v + k] * r.thickness[v] / 2, 1e-5) << v;
  }
}

TEST(ConeThickness, TheCapHoldsAndAnOpenSheetGivesZeros) {
  Surface r = cone(fx::uv_sphere(16, 32, 0.5), 7, 20.0f, 0.25f);
  ASSERT_EQ(r.status, RN_OK);
  for (size_t v = 0; v < r.thickness.size(); ++v) EXPECT_FLOAT_EQ(r.cone[4 * v + 3], 0.25f);
  Surface g = cone(fx::grid(4, 4), 7, 20.0f);
  ASSERT_EQ(g.status, RN_OK);
  for (float x : g.cone) EXPECT_EQ(x, 0.0f);
}

TEST(ConeThickness, BadArgumentsAreRefused) {
  fx::Mesh s = fx::uv_sphere(8, 16, 0.5);
  std::vector<float> n(3 * s.nV(), 1.0f), out(4 * s.nV());
  auto call = [&](const float* normals, float cap, int rays, float angle) {
    return rn_cone_thickness(s.V.data(), s.nV(), s.F.data(), s.nF(), normals, cap, rays, angle, out.data());
  };
  EXPECT_EQ(call(n.data(), 1.0f, 0, 30.0f), RN_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(call(n.data(), 1.0f, 65, 30.0f), RN_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(call(n.data(), 1.0f, 9, 90.0f), RN_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(call(n.data(), 0.0f, 9, 30.0f), RN_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(call(n.data(), 1.0f, 9, NAN), RN_ERR_NON_FINITE);
  EXPECT_EQ(call(nullptr, 1.0f, 9, 30.0f), RN_ERR_INVALID_ARGUMENT);
  n[4] = NAN;
  EXPECT_EQ(call(n.data(), 1.0f, 9, 30.0f), RN_ERR_NON_FINITE);
}
