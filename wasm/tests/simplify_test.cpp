#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <vector>
#include "icosphere.h"
#include "rignet_core.h"

namespace {

TestMesh simplify(const TestMesh& m, int target, int* status = nullptr) {
  TestMesh out;
  out.V.resize(m.V.size());
  out.F.resize(m.F.size());
  int nv = -1, nf = -1;
  int s = rn_simplify(m.V.data(), m.nV(), m.F.data(), m.nF(), target, out.V.data(), out.F.data(),
                      &nv, &nf);
  if (status) *status = s;
  EXPECT_EQ(s, RN_OK);
  out.V.resize(3 * std::max(nv, 0));
  out.F.resize(3 * std::max(nf, 0));
  return out;
}

// Directed edge (a, b) -> how many faces use it in that direction.
std::map<std::pair<int, int>, int> directed_edges(const TestMesh& m) {
  std::map<std::pair<int, int>, int> e;
  for (int f = 0; f < m.nF(); ++f)
    for (int k = 0; k < 3; ++k) ++e[{m.F[3 * f + k], m.F[3 * f + (k + 1) % 3]}];
  return e;
}

// Closed, oriented 2-manifold: every directed edge once, its reverse once.
bool is_closed_oriented(const TestMesh& m) {
  const auto e = directed_edges(m);
  for (const auto& [key, count] : e) {
    if (count != 1) return false;
    auto rev = e.find({key.second, key.first});
    if (rev == e.end() || rev->second != 1) return false;
  }
  return true;
}

int euler_characteristic(const TestMesh& m) {
  std::set<std::pair<int, int>> edges;
  for (int f = 0; f < m.nF(); ++f)
    for (int k = 0; k < 3; ++k) {
      int a = m.F[3 * f + k], b = m.F[3 * f + (k + 1) % 3];
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  return m.nV() - static_cast<int>(edges.size()) + m.nF();
}

struct P3 {
  double x, y, z;
};
P3 at(const TestMesh& m, int v) { return {m.V[3 * v], m.V[3 * v + 1], m.V[3 * v + 2]}; }
P3 operator-(P3 a, P3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
P3 operator+(P3 a, P3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
P3 operator*(double s, P3 a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(P3 a, P3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
P3 cross(P3 a, P3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// Distance from p to triangle abc (Ericson, Real-Time Collision Detection 5.1.5).
double point_triangle_distance(P3 p, P3 a, P3 b, P3 c) {
  P3 ab = b - a, ac = c - a, ap = p - a;
  double d1 = dot(ab, ap), d2 = dot(ac, ap);
  P3 q;
  if (d1 <= 0 && d2 <= 0) q = a;
  else {
    P3 bp = p - b;
    double d3 = dot(ab, bp), d4 = dot(ac, bp);
    P3 cp = p - c;
    double d5 = dot(ab, cp), d6 = dot(ac, cp);
    double vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
    if (d3 >= 0 && d4 <= d3) q = b;
    else if (vc <= 0 && d1 >= 0 && d3 <= 0) q = a + (d1 / (d1 - d3)) * ab;
    else if (d6 >= 0 && d5 <= d6) q = c;
    else if (vb <= 0 && d2 >= 0 && d6 <= 0) q = a + (d2 / (d2 - d6)) * ac;
    else if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
      q = b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
    else {
      double den = 1.0 / (va + vb + vc);
      q = a + (vb * den) * ab + (vc * den) * ac;
    }
  }
  P3 d = p - q;
  return std::sqrt(dot(d, d));
}

// One-sided Hausdorff distance: the farthest vertex of `from` from the surface `to`.
double vertex_to_surface(const TestMesh& from, const TestMesh& to) {
  double worst = 0;
  for (int v = 0; v < from.nV(); ++v) {
    double best = INFINITY;
    for (int f = 0; f < to.nF(); ++f)
      best = std::min(best, point_triangle_distance(at(from, v), at(to, to.F[3 * f]),
                                                    at(to, to.F[3 * f + 1]),
                                                    at(to, to.F[3 * f + 2])));
    worst = std::max(worst, best);
  }
  return worst;
}

// A flat n x n grid of squares on [-1, 1]^2 at z = 0, two triangles each, normals +z.
TestMesh flat_grid(int n) {
  TestMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      m.V.insert(m.V.end(), {-1.0f + 2.0f * i / n, -1.0f + 2.0f * j / n, 0});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      m.F.insert(m.F.end(), {a, b, d, a, d, c});
    }
  return m;
}

}  // namespace

TEST(Simplify, FineSphereToTargetStaysClosedAndClose) {
  const TestMesh fine = icosphere(4);  // 2,562 vertices
  ASSERT_EQ(fine.nV(), 2562);
  ASSERT_TRUE(is_closed_oriented(fine));
  const TestMesh coarse = simplify(fine, 300);
  EXPECT_EQ(coarse.nV(), 300);  // never below the target, and it is reachable here
  EXPECT_EQ(coarse.nF(), 2 * 300 - 4);
  EXPECT_TRUE(is_closed_oriented(coarse));
  EXPECT_EQ(euler_characteristic(coarse), 2);
  // Every face still faces outwards (no flips) and has area.
  for (int f = 0; f < coarse.nF(); ++f) {
    P3 a = at(coarse, coarse.F[3 * f]), b = at(coarse, coarse.F[3 * f + 1]),
       c = at(coarse, coarse.F[3 * f + 2]);
    P3 n = cross(b - a, c - a);
    EXPECT_GT(dot(n, (1.0 / 3) * (a + b + c)), 0) << "face " << f;
  }
  // Hausdorff distance both ways; 300 vertices on a unit sphere have spacing about 0.2.
  const double h = std::max(vertex_to_surface(fine, coarse), vertex_to_surface(coarse, fine));
  EXPECT_LT(h, 0.015);  // measured: 0.0093
}

TEST(Simplify, SmallMeshIsCopied) {
  const TestMesh ico = icosphere(0);
  const TestMesh out = simplify(ico, 12);
  EXPECT_EQ(out.V, ico.V);
  EXPECT_EQ(out.F, ico.F);
}

TEST(Simplify, OpenBoundaryKeepsItsShape) {
  const TestMesh grid = flat_grid(20);  // 441 vertices, border of 80 edges
  const TestMesh out = simplify(grid, 60);
  EXPECT_LE(out.nV(), 60);
  double area = 0;
  for (int f = 0; f < out.nF(); ++f) {
    P3 a = at(out, out.F[3 * f]), b = at(out, out.F[3 * f + 1]), c = at(out, out.F[3 * f + 2]);
    P3 n = cross(b - a, c - a);
    EXPECT_GT(n.z, 0) << "face " << f;  // no flips
    area += 0.5 * n.z;
  }
  EXPECT_NEAR(area, 4.0, 1e-4);  // still the whole square: the border did not move
  for (int v = 0; v < out.nV(); ++v) EXPECT_NEAR(out.V[3 * v + 2], 0.0f, 1e-6);
  // Border edges (used once) lie on the square's sides.
  const auto e = directed_edges(out);
  for (const auto& [key, count] : e) {
    if (e.count({key.second, key.first})) continue;
    P3 a = at(out, key.first), b = at(out, key.second);
    const bool same_side = (std::fabs(a.x) > 0.9999 && std::fabs(b.x - a.x) < 1e-5) ||
                           (std::fabs(a.y) > 0.9999 && std::fabs(b.y - a.y) < 1e-5);
    EXPECT_TRUE(same_side) << a.x << "," << a.y << " - " << b.x << "," << b.y;
  }
}

TEST(Simplify, SeparateComponentsAreKept) {
  TestMesh two = icosphere(2);  // 162 vertices each
  const int n = two.nV();
  TestMesh other = icosphere(2);
  for (size_t i = 0; i < other.V.size(); i += 3) other.V[i] += 3.0f;
  two.V.insert(two.V.end(), other.V.begin(), other.V.end());
  for (int x : other.F) two.F.push_back(x + n);
  const TestMesh out = simplify(two, 60);
  EXPECT_EQ(out.nV(), 60);
  EXPECT_TRUE(is_closed_oriented(out));
  EXPECT_EQ(euler_characteristic(out), 4);  // two spheres
  int left = 0, right = 0;
  for (int v = 0; v < out.nV(); ++v) (out.V[3 * v] > 1.5f ? right : left)++;
  EXPECT_GE(left, 4);
  EXPECT_GE(right, 4);
}

TEST(Simplify, AFlatBoxGrowsNoStar) {
  // Every collapse on a flat face costs nothing and ties go to the lowest index: unbounded, one
  // vertex would swallow its neighbours one by one (a 300K-vertex box ran out of memory so).
  const int n = 40;  // a 2 x 1 x 0.5 box, each face an n x n grid
  TestMesh box;
  std::map<std::vector<int>, int> index;  // grid coordinates -> vertex
  const float size[3] = {2.0f, 1.0f, 0.5f};
  auto vertex = [&](int axis, int sign, int i, int j) {
    const int u = (axis + 1) % 3, w = (axis + 2) % 3;
    std::vector<int> key(3);
    key[axis] = sign > 0 ? n : 0;
    key[u] = i;
    key[w] = j;
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    for (int a = 0; a < 3; ++a) box.V.push_back((static_cast<float>(key[a]) / n - 0.5f) * size[a]);
    return index[key] = box.nV() - 1;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {-1, 1})
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const int a = vertex(axis, sign, i, j), b = vertex(axis, sign, i + 1, j);
          const int c = vertex(axis, sign, i + 1, j + 1), d = vertex(axis, sign, i, j + 1);
          for (int x : sign > 0 ? std::vector<int>{a, b, c, a, c, d} : std::vector<int>{a, c, b, a, d, c}) box.F.push_back(x);
        }
  ASSERT_TRUE(is_closed_oriented(box));
  const TestMesh out = simplify(box, 500);
  EXPECT_LE(out.nV(), 500);
  EXPECT_TRUE(is_closed_oriented(out));
  std::vector<std::set<int>> neighbours(out.nV());
  for (size_t f = 0; f < out.F.size(); f += 3)
    for (int k = 0; k < 3; ++k) {
      neighbours[out.F[f + k]].insert(out.F[f + (k + 1) % 3]);
      neighbours[out.F[f + (k + 1) % 3]].insert(out.F[f + k]);
    }
  size_t most = 0;
  for (const auto& s : neighbours) most = std::max(most, s.size());
  EXPECT_LE(most, 32u);
}

TEST(Simplify, TinyTargetsStopAtAValidClosedMesh) {
  // An octahedron cannot lose two vertices without breaking: it stops at a closed mesh.
  const TestMesh octa = {{1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1},
                         {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5}};
  ASSERT_TRUE(is_closed_oriented(octa));
  const TestMesh out = simplify(octa, 4);
  EXPECT_GE(out.nV(), 4);
  EXPECT_LE(out.nV(), 6);
  EXPECT_TRUE(is_closed_oriented(out));
  EXPECT_EQ(euler_characteristic(out), 2);
}

TEST(Simplify, IsDeterministic) {
  const TestMesh fine = icosphere(3);
  const TestMesh a = simplify(fine, 100), b = simplify(fine, 100);
  EXPECT_EQ(a.V, b.V);
  EXPECT_EQ(a.F, b.F);
}

TEST(Simplify, RefusesBadInput) {
  TestMesh m = icosphere(1);
  std::vector<float> V(m.V.size());
  std::vector<int> F(m.F.size());
  int nv, nf;
  EXPECT_EQ(rn_simplify(m.V.data(), m.nV(), m.F.data(), m.nF(), 3, V.data(), F.data(), &nv, &nf),
            RN_ERR_INVALID_ARGUMENT);
  m.F[5] = m.nV();
  EXPECT_EQ(rn_simplify(m.V.data(), m.nV(), m.F.data(), m.nF(), 10, V.data(), F.data(), &nv, &nf),
            RN_ERR_INDEX_OUT_OF_RANGE);
  m.F[5] = 0;
  m.V[7] = NAN;
  EXPECT_EQ(rn_simplify(m.V.data(), m.nV(), m.F.data(), m.nF(), 10, V.data(), F.data(), &nv, &nf),
            RN_ERR_NON_FINITE);
  EXPECT_EQ(rn_simplify(m.V.data(), m.nV(), m.F.data(), 0, 10, V.data(), F.data(), &nv, &nf),
            RN_ERR_EMPTY_MESH);
}

TEST(Simplify, RandomTriangleSoupsGiveValidMeshes) {
  // Non-manifold edges, bow-ties, duplicates, open strips: the output indexes its own vertices,
  // uses every one of them, has no face with a repeated vertex and never grows.
  uint64_t state = 42;
  auto next = [&](int n) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<int>((state >> 33) % n);
  };
  for (int trial = 0; trial < 200; ++trial) {
    TestMesh m;
    const int nV = 5 + next(40), nF = 1 + next(80);
    for (int i = 0; i < 3 * nV; ++i) m.V.push_back(next(1000) / 1000.0f);
    for (int i = 0; i < 3 * nF; ++i) m.F.push_back(next(nV));
    const int target = 4 + next(nV);
    TestMesh out;
    out.V.resize(m.V.size());
    out.F.resize(m.F.size());
    int nv = -1, nf = -1;
    const int s = rn_simplify(m.V.data(), nV, m.F.data(), nF, target, out.V.data(), out.F.data(),
                              &nv, &nf);
    if (s == RN_ERR_DEGENERATE_MESH) continue;  // every face repeated a vertex
    ASSERT_EQ(s, RN_OK) << "trial " << trial;
    ASSERT_LE(nv, nV);
    ASSERT_LE(nf, nF);
    if (nV <= target) continue;  // copied as it is
    std::vector<char> used(nv, 0);
    for (int f = 0; f < nf; ++f) {
      const int a = out.F[3 * f], b = out.F[3 * f + 1], c = out.F[3 * f + 2];
      ASSERT_TRUE(a >= 0 && a < nv && b >= 0 && b < nv && c >= 0 && c < nv) << "trial " << trial;
      ASSERT_TRUE(a != b && b != c && a != c) << "trial " << trial;
      used[a] = used[b] = used[c] = 1;
    }
    for (int v = 0; v < nv; ++v) ASSERT_TRUE(used[v]) << "trial " << trial << " vertex " << v;
  }
}

TEST(Simplify, LastBitChangesOfASymmetricMeshGiveTheSameMesh) {
  // An icosphere (mirror-symmetric many times over: many collapses of equal cost) moved off the
  // origin and stretched, then the same scaled by s and back in float32, which moves a few
  // hundred coordinates by 1 ulp, as a model scaled by 1e6 does after normalisation. Costs are
  // compared rounded (simplify.cpp), so the collapse order and the connectivity do not change;
  // positions are quadric optima of coordinates 1 ulp apart (measured: within 1.1e-6). Before
  // the rounding, 9 of these 12 cases changed the mesh.
  for (double stretch : {1.0, 1.3}) {
    TestMesh m = icosphere(4);
    for (int v = 0; v < m.nV(); ++v) {
      m.V[3 * v] = float(0.37 + 0.5 * m.V[3 * v]);
      m.V[3 * v + 1] = float(0.61 + stretch * m.V[3 * v + 1]);
      m.V[3 * v + 2] = float(0.13 + 0.4 * m.V[3 * v + 2]);
    }
    for (double s : {1e6, 1e-6, 3.0}) {
      TestMesh w = m;
      int moved = 0;
      for (size_t i = 0; i < w.V.size(); ++i) {
        w.V[i] = float(float(m.V[i] * s) / s);
        moved += w.V[i] != m.V[i];
      }
      ASSERT_GT(moved, 100);
      for (int target : {1000, 300}) {
        SCOPED_TRACE(testing::Message() << "stretch " << stretch << " scale " << s << " target " << target);
        const TestMesh a = simplify(m, target), b = simplify(w, target);
        EXPECT_EQ(a.F, b.F);
        ASSERT_EQ(a.V.size(), b.V.size());
        for (size_t i = 0; i < a.V.size(); ++i) EXPECT_NEAR(a.V[i], b.V[i], 1e-5) << i;  // 1e-6 seen
      }
    }
  }
}
