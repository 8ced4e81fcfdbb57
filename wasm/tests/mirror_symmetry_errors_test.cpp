#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "fixtures.h"
#include "rignet_core.h"

TEST(MirrorSymmetryErrors, CubeIsSymmetricAboutAllThree) {
  fx::Mesh c = fx::cube();
  float e[3];
  ASSERT_EQ(rn_mirror_symmetry_errors(c.V.data(), c.nV(), c.F.data(), c.nF(), e), RN_OK);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(e[i], 0, 1e-7);
}

TEST(MirrorSymmetryErrors, TetrahedronKnownValues) {
  // Box [0,1]^3, diagonal sqrt3, centre 0.5. Mirroring about x = 0.5 maps the vertices to
  // (1,0,0), (0,0,0), (1,1,0), (1,0,1): two land on vertices; (1,1,0) is nearest to the
  // midpoint (0.5,0.5,0) of an edge and (1,0,1) to (0.5,0,0.5), both at sqrt(1/2). Same for y
  // and z by symmetry.
  fx::Mesh t = fx::tetrahedron();
  float e[3];
  ASSERT_EQ(rn_mirror_symmetry_errors(t.V.data(), t.nV(), t.F.data(), t.nF(), e), RN_OK);
  const double expected = 2 * std::sqrt(0.5) / 4.0 / std::sqrt(3.0);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(e[i], expected, 1e-6);
}

TEST(MirrorSymmetryErrors, ShearedBoxIsNotSymmetricInX) {
  fx::Mesh c = fx::cube();
  for (int v = 0; v < c.nV(); ++v)  // shear x by y: the top slides to +x
    c.V[3 * v] += 0.5f * c.V[3 * v + 1];
  float e[3];
  ASSERT_EQ(rn_mirror_symmetry_errors(c.V.data(), c.nV(), c.F.data(), c.nF(), e), RN_OK);
  EXPECT_GT(e[0], 0.05);
  EXPECT_NEAR(e[2], 0, 1e-7);  // still symmetric about z
}

namespace {

// The errors over every vertex (the definition without the 2,000-vertex subsample), from
// rn_closest_points on all mirrored vertices.
std::vector<double> full_errors(const fx::Mesh& m) {
  float box[6];
  EXPECT_EQ(rn_bounding_box(m.V.data(), m.nV(), box), RN_OK);
  const double diag = std::sqrt((box[3] - box[0]) * (box[3] - box[0]) + (box[4] - box[1]) * (box[4] - box[1]) +
                                (box[5] - box[2]) * (box[5] - box[2]));
  std::vector<double> e(3);
  for (int axis = 0; axis < 3; ++axis) {
    const double centre = 0.5 * (box[axis] + box[axis + 3]);
    std::vector<float> P = m.V;
    for (int v = 0; v < m.nV(); ++v) P[3 * v + axis] = float(2.0 * centre - P[3 * v + axis]);
    std::vector<int> face(m.nV());
    std::vector<float> bary(3 * m.nV()), dist(m.nV());
    EXPECT_EQ(rn_closest_points(m.V.data(), m.nV(), m.F.data(), m.nF(), P.data(), m.nV(), face.data(),
                                bary.data(), dist.data()),
              RN_OK);
    double sum = 0;
    for (float d : dist) sum += d;
    e[axis] = sum / m.nV() / diag;
  }
  return e;
}

// web/src/rig/orientation.ts symmetryPlane: -1 when x is (about) the most symmetric plane, else
// the axis that is.
int symmetry_plane(const double* e) {
  const double best = std::min({e[0], e[1], e[2]});
  if (e[0] <= best * 1.5 + 1e-3) return -1;
  return e[1] == best ? 1 : 2;
}

}  // namespace

TEST(MirrorSymmetryErrors, SubsampleOfLargeMeshesKeepsTheErrorsAndTheDecision) {
  // Above 2,000 vertices only 2,000 evenly spaced ones are mirrored. Meshes: a sphere bent along
  // x by y^2 (symmetric about y and z, not x), the same turned so that x is a symmetry plane, a
  // cylinder bent along x by y^3 (symmetric about z only), the U of voxels (symmetric about x
  // and z) with ripples on one arm. Measured: the errors move by 0.1% to 2%.
  std::vector<fx::Mesh> meshes;
  fx::Mesh s = fx::uv_sphere(60, 90, 0.5);
  for (int v = 0; v < s.nV(); ++v) s.V[3 * v] += 0.4f * s.V[3 * v + 1] * s.V[3 * v + 1];
  meshes.push_back(s);
  fx::Mesh r = s;  // (x, y, z) -> (y, z, x): the symmetry plane becomes x, then y
  for (int v = 0; v < r.nV(); ++v) {
    const float x = s.V[3 * v], y = s.V[3 * v + 1], z = s.V[3 * v + 2];
    r.V[3 * v] = y;
    r.V[3 * v + 1] = z;
    r.V[3 * v + 2] = x;
  }
  meshes.push_back(r);
  fx::Mesh c = fx::cylinder(0.1, 0, 1, 48, 60);
  for (int v = 0; v < c.nV(); ++v) c.V[3 * v] += 0.3f * c.V[3 * v + 1] * c.V[3 * v + 1] * c.V[3 * v + 1];
  meshes.push_back(c);
  fx::Mesh u = fx::u_shape(12);
  for (int v = 0; v < u.nV(); ++v)
    if (u.V[3 * v] > 2.5f && u.V[3 * v + 1] > 1.5f) u.V[3 * v + 2] += 0.2f * std::sin(6.0f * u.V[3 * v + 1]);
  meshes.push_back(u);
  int planes[4] = {0, 0, 0, 0};  // decisions: x, (unused), y, z
  for (const fx::Mesh& m : meshes) {
    SCOPED_TRACE(m.nV());
    ASSERT_GT(m.nV(), 2500);
    float e[3];
    ASSERT_EQ(rn_mirror_symmetry_errors(m.V.data(), m.nV(), m.F.data(), m.nF(), e), RN_OK);
    const std::vector<double> full = full_errors(m);
    const double sub[3] = {e[0], e[1], e[2]};
    for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(e[axis], full[axis], 0.05 * full[axis] + 1e-5) << axis;
    EXPECT_EQ(symmetry_plane(sub), symmetry_plane(full.data()));
    ++planes[symmetry_plane(full.data()) + 1];  // -1 (x), 1 (y) or 2 (z)
  }
  EXPECT_GT(planes[0], 0);  // both decisions are covered: x, and another plane
  EXPECT_GT(planes[2] + planes[3], 0);
}
