// Bone heat on hand-built shapes with known answers: a two-bone arm (a capped cylinder) whose
// weights pass from the upper to the lower bone at the elbow, mirror-symmetric around its axis;
// a one-joint skeleton; the errors of the checked arguments.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "fixtures.h"
#include "rignet_core.h"

namespace {

// Shoulder (0, 0.1, 0) -> elbow (0, 1, 0) -> wrist (0, 1.9, 0), inside a cylinder y in [0, 2].
struct Arm {
  fx::Mesh m = fx::cylinder(0.2, 0.0, 2.0, 24, 40);
  std::vector<float> J = {0, 0.1f, 0, 0, 1.0f, 0, 0, 1.9f, 0};
  std::vector<int> parents = {-1, 0, 1};
  std::vector<float> W;
  int status;
  Arm() : W(size_t(m.nV()) * 3) {
    status = rn_bone_heat(m.V.data(), m.nV(), m.F.data(), m.nF(), J.data(), parents.data(), 3, W.data());
  }
};

TEST(BoneHeat, PassesFromTheUpperToTheLowerBoneAtTheElbow) {
  Arm a;
  ASSERT_EQ(a.status, RN_OK);
  for (int v = 0; v < a.m.nV(); ++v) {
    const float* w = &a.W[3 * size_t(v)];
    EXPECT_NEAR(w[0] + w[1] + w[2], 1.0, 1e-5);
    for (int j = 0; j < 3; ++j) EXPECT_GE(w[j], 0.0f);
    const float y = a.m.V[3 * size_t(v) + 1];
    if (y < 0.6f) EXPECT_GT(w[0], 0.9f) << "v " << v << " y " << y;
    if (y > 1.4f && y < 1.7f) EXPECT_GT(w[1], 0.9f) << "v " << v << " y " << y;
  }
  // Along one generator line the upper bone's weight falls monotonically, through 1/2 near the elbow.
  double previous = 2.0;
  for (int k = 0; k <= 40; ++k) {
    const float w0 = a.W[3 * size_t(k * 24)];
    EXPECT_LE(w0, previous + 1e-4) << "ring " << k;
    previous = w0;
    if (k == 20) EXPECT_NEAR(w0, 0.5, 0.15);
  }
}

TEST(BoneHeat, IsSymmetricAroundTheArmsAxis) {
  Arm a;
  ASSERT_EQ(a.status, RN_OK);
  for (int k = 0; k <= 40; ++k)
    for (int s = 1; s < 24; ++s)
      for (int j = 0; j < 3; ++j)
        EXPECT_NEAR(a.W[3 * size_t(k * 24 + s) + j], a.W[3 * size_t(k * 24) + j], 2e-3) << k << " " << s;
}

TEST(BoneHeat, OneJointTakesEverything) {
  const fx::Mesh m = fx::uv_sphere(8, 12);
  const std::vector<float> J = {0, 0, 0};
  const std::vector<int> parents = {-1};
  std::vector<float> W(m.nV());
  ASSERT_EQ(rn_bone_heat(m.V.data(), m.nV(), m.F.data(), m.nF(), J.data(), parents.data(), 1, W.data()), RN_OK);
  for (float w : W) EXPECT_FLOAT_EQ(w, 1.0f);
}

TEST(BoneHeat, RefusesBadArguments) {
  Arm a;
  std::vector<int> two_roots = {-1, -1, 1};
  EXPECT_EQ(rn_bone_heat(a.m.V.data(), a.m.nV(), a.m.F.data(), a.m.nF(), a.J.data(), two_roots.data(), 3,
                         a.W.data()), RN_ERR_INVALID_SKELETON);
  EXPECT_EQ(rn_bone_heat(a.m.V.data(), 0, a.m.F.data(), 0, a.J.data(), a.parents.data(), 3, a.W.data()),
            RN_ERR_EMPTY_MESH);
  EXPECT_EQ(rn_bone_heat(a.m.V.data(), a.m.nV(), a.m.F.data(), a.m.nF(), a.J.data(), a.parents.data(), 3,
                         nullptr), RN_ERR_INVALID_ARGUMENT);
  std::vector<float> J = a.J;
  J[4] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(rn_bone_heat(a.m.V.data(), a.m.nV(), a.m.F.data(), a.m.nF(), J.data(), a.parents.data(), 3,
                         a.W.data()), RN_ERR_NON_FINITE);
}

}  // namespace
