#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "fixtures.h"
#include "rignet_core.h"

namespace {

struct Repaired {
  int status;
  std::vector<float> V;
  std::vector<int> F, map, report;
};

Repaired repair(const fx::Mesh& m, float tolerance = 0) {
  Repaired r;
  r.V.assign(m.V.size(), -1);
  r.F.assign(m.F.size(), -1);
  r.map.assign(m.nV(), -2);
  r.report.assign(RN_REPORT_SIZE, -2);
  r.status = rn_repair_mesh(m.V.data(), m.nV(), m.F.data(), m.nF(), tolerance, r.V.data(),
                            r.F.data(), r.map.data(), r.report.data());
  return r;
}

// The cube split into 6 sides of 4 vertices each (as glTF does at normal seams): 24 vertices.
fx::Mesh split_cube(float jitter) {
  fx::Mesh c = fx::cube(), m;
  for (int f = 0; f < c.nF(); f += 2) {
    int base = m.nV();
    const int q[4] = {c.F[3 * f], c.F[3 * f + 1], c.F[3 * f + 2], c.F[3 * f + 5]};
    for (int k = 0; k < 4; ++k)
      m.add_vertex(c.V[3 * q[k]] + jitter * k, c.V[3 * q[k] + 1], c.V[3 * q[k] + 2]);
    m.add_face(base, base + 1, base + 2);
    m.add_face(base, base + 2, base + 3);
  }
  return m;
}

TEST(RepairMesh, CleanCubeIsUnchanged) {
  fx::Mesh m = fx::cube();
  Repaired r = repair(m);
  ASSERT_EQ(r.status, RN_OK);
  EXPECT_EQ(r.report[RN_REPORT_VERTICES], 8);
  EXPECT_EQ(r.report[RN_REPORT_FACES], 12);
  EXPECT_EQ(r.report[RN_REPORT_WELDED], 0);
  EXPECT_EQ(r.report[RN_REPORT_DEGENERATE_FACES], 0);
  EXPECT_EQ(r.report[RN_REPORT_DUPLICATE_FACES], 0);
  EXPECT_EQ(r.report[RN_REPORT_UNREFERENCED], 0);
  EXPECT_EQ(r.report[RN_REPORT_COMPONENTS], 1);
  EXPECT_EQ(r.report[RN_REPORT_BOUNDARY_EDGES], 0);
  EXPECT_EQ(r.report[RN_REPORT_NON_MANIFOLD_EDGES], 0);
  EXPECT_EQ(r.report[RN_REPORT_BAD_ELEMENT], -1);
  for (int v = 0; v < 8; ++v) EXPECT_EQ(r.map[v], v);
  for (int i = 0; i < 36; ++i) EXPECT_EQ(r.F[i], m.F[i]);
}

TEST(RepairMesh, WeldsExactSeamDuplicates) {
  fx::Mesh m = split_cube(0);
  Repaired r = repair(m);
  ASSERT_EQ(r.status, RN_OK);
  EXPECT_EQ(r.report[RN_REPORT_VERTICES], 8);
  EXPECT_EQ(r.report[RN_REPORT_WELDED], 16);  // each corner appears on 3 sides
  EXPECT_EQ(r.report[RN_REPORT_FACES], 12);
  EXPECT_EQ(r.report[RN_REPORT_BOUNDARY_EDGES], 0);
  EXPECT_EQ(r.report[RN_REPORT_COMPONENTS], 1);
  // Every input vertex maps to an output vertex at the same position.
  for (int v = 0; v < m.nV(); ++v)
    for (int i = 0; i < 3; ++i) EXPECT_EQ(r.V[3 * r.map[v] + i], m.V[3 * v + i]);
}

TEST(RepairMesh, ToleranceDecidesNearDuplicates) {
  // Copies of a corner are moved by up to 3e-4 on x (diagonal 2 sqrt3 = 3.46).
  fx::Mesh m = split_cube(1e-4f);
  Repaired exact = repair(m, 0);
  ASSERT_EQ(exact.status, RN_OK);
  EXPECT_GT(exact.report[RN_REPORT_VERTICES], 8);
  Repaired loose = repair(m, 1e-3f);  // 3.5e-3 absolute
  ASSERT_EQ(loose.status, RN_OK);
  EXPECT_EQ(loose.report[RN_REPORT_VERTICES], 8);
  EXPECT_EQ(loose.report[RN_REPORT_WELDED], 16);
  EXPECT_EQ(loose.report[RN_REPORT_BOUNDARY_EDGES], 0);
}

TEST(RepairMesh, DropsDegenerateDuplicateAndUnreferenced) {
  fx::Mesh m = fx::tetrahedron();
  m.add_face(0, 0, 1);               // repeated vertex
  m.add_face(2, 1, 0);               // same set as face 0, other order
  m.add_face(3, 1, 2);               // same set as face 3
  int far = m.add_vertex(9, 9, 9);   // unreferenced
  m.add_vertex(0.5, 0, 0);           // on edge 0-1: the face below has zero area
  m.add_face(0, 1, far + 1);
  Repaired r = repair(m);
  ASSERT_EQ(r.status, RN_OK);
  EXPECT_EQ(r.report[RN_REPORT_FACES], 4);
  EXPECT_EQ(r.report[RN_REPORT_DEGENERATE_FACES], 2);
  EXPECT_EQ(r.report[RN_REPORT_DUPLICATE_FACES], 2);
  EXPECT_EQ(r.report[RN_REPORT_UNREFERENCED], 2);
  EXPECT_EQ(r.report[RN_REPORT_VERTICES], 4);
  EXPECT_EQ(r.map[far], -1);
  EXPECT_EQ(r.map[far + 1], -1);
}

TEST(RepairMesh, CountsBoundaryNonManifoldAndComponents) {
  fx::Mesh m = fx::two_triangles();
  Repaired r = repair(m);
  ASSERT_EQ(r.status, RN_OK);
  EXPECT_EQ(r.report[RN_REPORT_COMPONENTS], 2);
  EXPECT_EQ(r.report[RN_REPORT_BOUNDARY_EDGES], 6);
  fx::Mesh fin = fx::cube();
  int a = fin.add_vertex(0, 0, 3);
  fin.add_face(0, 1, a);  // a third face on the cube edge 0-1
  r = repair(fin);
  ASSERT_EQ(r.status, RN_OK);
  EXPECT_EQ(r.report[RN_REPORT_NON_MANIFOLD_EDGES], 1);
  EXPECT_EQ(r.report[RN_REPORT_BOUNDARY_EDGES], 2);
}

TEST(RepairMesh, RejectsNonFiniteWithTheOffendingVertex) {
  fx::Mesh m = fx::cube();
  m.V[3 * 5 + 1] = std::numeric_limits<float>::quiet_NaN();
  Repaired r = repair(m);
  EXPECT_EQ(r.status, RN_ERR_NON_FINITE);
  EXPECT_EQ(r.report[RN_REPORT_BAD_ELEMENT], 5);
  m.V[3 * 5 + 1] = std::numeric_limits<float>::infinity();
  EXPECT_EQ(repair(m).status, RN_ERR_NON_FINITE);
}

TEST(RepairMesh, RejectsOutOfRangeWithTheOffendingFace) {
  fx::Mesh m = fx::cube();
  m.F[3 * 7 + 2] = 8;
  Repaired r = repair(m);
  EXPECT_EQ(r.status, RN_ERR_INDEX_OUT_OF_RANGE);
  EXPECT_EQ(r.report[RN_REPORT_BAD_ELEMENT], 7);
  m.F[3 * 7 + 2] = -1;
  EXPECT_EQ(repair(m).status, RN_ERR_INDEX_OUT_OF_RANGE);
}

TEST(RepairMesh, RejectsEmptyDegenerateAndBadTolerance) {
  fx::Mesh m = fx::cube();
  std::vector<float> Vo(24);
  std::vector<int> Fo(36), map(8), report(RN_REPORT_SIZE);
  EXPECT_EQ(rn_repair_mesh(m.V.data(), 8, m.F.data(), 0, 0, Vo.data(), Fo.data(), map.data(),
                           report.data()),
            RN_ERR_EMPTY_MESH);
  EXPECT_EQ(rn_repair_mesh(m.V.data(), 0, m.F.data(), 12, 0, Vo.data(), Fo.data(), map.data(),
                           report.data()),
            RN_ERR_EMPTY_MESH);
  EXPECT_EQ(repair(m, -1).status, RN_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(repair(m, std::numeric_limits<float>::quiet_NaN()).status, RN_ERR_NON_FINITE);
  fx::Mesh flat;  // three collinear points: no face survives
  flat.add_vertex(0, 0, 0);
  flat.add_vertex(1, 0, 0);
  flat.add_vertex(2, 0, 0);
  flat.add_face(0, 1, 2);
  EXPECT_EQ(repair(flat).status, RN_ERR_DEGENERATE_MESH);
  fx::Mesh point = flat;  // all at one point: zero-size box
  for (float& x : point.V) x = 0;
  EXPECT_EQ(repair(point).status, RN_ERR_DEGENERATE_MESH);
}

}  // namespace
