#include <gtest/gtest.h>

#include <vector>

#include "fixtures.h"
#include "rignet_core.h"

namespace {

// Appends b to a, moved by (dx, 0, 0); returns the id the piece's vertices get.
void append(fx::Mesh& a, const fx::Mesh& b, double dx, std::vector<int>& component, int id) {
  const int base = a.nV();
  for (int v = 0; v < b.nV(); ++v) {
    a.add_vertex(b.V[3 * v] + dx, b.V[3 * v + 1], b.V[3 * v + 2]);
    component.push_back(id);
  }
  for (int f = 0; f < b.nF(); ++f) a.add_face(base + b.F[3 * f], base + b.F[3 * f + 1], base + b.F[3 * f + 2]);
}

}  // namespace

TEST(BonesInPieces, SleeveSpansTheElbowPlateHoldsOneBoneSwordNone) {
  // An arm up the y axis: shoulder 0 -> elbow 1 -> wrist 2 -> hand tip 3.
  const std::vector<float> J = {0, 0, 0, 0, 1, 0, 0, 2, 0, 0, 2.5f, 0};
  const std::vector<int> parents = {-1, 0, 1, 2};
  fx::Mesh m;
  std::vector<int> component;
  append(m, fx::cylinder(0.3, 0.5, 1.5, 16, 4), 0, component, 0);   // a sleeve over the elbow
  append(m, fx::cylinder(0.4, 1.2, 1.8, 16, 2), 0, component, 1);   // a plate round the forearm
  append(m, fx::cube(0.1), 2, component, 2);                        // a sword beside the arm
  std::vector<uint8_t> inside(3 * 4, 9), joints(3 * 4, 9);
  ASSERT_EQ(rn_bones_in_pieces(m.V.data(), m.nV(), m.F.data(), m.nF(), component.data(), 3, J.data(),
                               parents.data(), 4, 9, inside.data(), joints.data()),
            RN_OK);
  // Rows: pieces; columns: the bone ending at joint j (none for the root).
  const std::vector<uint8_t> expected = {0, 1, 1, 0,   // the upper arm's and the forearm's bones
                                         0, 0, 1, 0,   // the forearm's alone
                                         0, 0, 0, 0};  // nothing
  EXPECT_EQ(inside, expected);
  // Joints: the elbow lies inside the sleeve; nothing else inside anything.
  EXPECT_EQ(joints, (std::vector<uint8_t>{0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}));
}

TEST(BonesInPieces, RefusesPiecesThatSplitAFaceAndBadSampleCounts) {
  fx::Mesh m = fx::cube(1);
  const std::vector<float> J = {0, 0, 0, 0, 0.5f, 0};
  const std::vector<int> parents = {-1, 0};
  std::vector<int> component(m.nV(), 0);
  std::vector<uint8_t> inside(2 * 2), joints(2 * 2);
  EXPECT_EQ(rn_bones_in_pieces(m.V.data(), m.nV(), m.F.data(), m.nF(), component.data(), 1, J.data(),
                               parents.data(), 2, 1, inside.data(), joints.data()),
            RN_ERR_INVALID_ARGUMENT);
  component[0] = 1;  // vertex 0 in another piece than its faces' other corners
  EXPECT_EQ(rn_bones_in_pieces(m.V.data(), m.nV(), m.F.data(), m.nF(), component.data(), 2, J.data(),
                               parents.data(), 2, 4, inside.data(), joints.data()),
            RN_ERR_INVALID_ARGUMENT);
  component[0] = 2;  // out of range
  EXPECT_EQ(rn_bones_in_pieces(m.V.data(), m.nV(), m.F.data(), m.nF(), component.data(), 2, J.data(),
                               parents.data(), 2, 4, inside.data(), joints.data()),
            RN_ERR_INDEX_OUT_OF_RANGE);
  component.assign(m.nV(), 0);
  inside.resize(2);
  joints.resize(2);
  ASSERT_EQ(rn_bones_in_pieces(m.V.data(), m.nV(), m.F.data(), m.nF(), component.data(), 1, J.data(),
                               parents.data(), 2, 4, inside.data(), joints.data()),
            RN_OK);
  EXPECT_EQ(inside, (std::vector<uint8_t>{0, 1}));
  EXPECT_EQ(joints, (std::vector<uint8_t>{1, 1}));
}
