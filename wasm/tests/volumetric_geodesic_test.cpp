// Volumetric geodesic against exact answers (spheres: every vertex seen from the centre) and
// against a brute-force re-implementation of RigNet's definition on a U shape, where the other
// arm is hidden and its vertices must take geo(v, u) + D(u).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "fixtures.h"
#include "rignet_core.h"

namespace {

struct P3 { double x, y, z; };
P3 sub(P3 a, P3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dot(P3 a, P3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
P3 cross(P3 a, P3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
P3 at(const std::vector<float>& A, int i) { return {A[3 * i], A[3 * i + 1], A[3 * i + 2]}; }

// Moeller-Trumbore in double, edges inclusive: does segment o + t d, t in (0, tmax), hit abc?
bool segment_hits(P3 o, P3 d, double tmax, P3 a, P3 b, P3 c) {
  const P3 e1 = sub(b, a), e2 = sub(c, a), p = cross(d, e2);
  const double det = dot(e1, p);
  if (std::fabs(det) < 1e-14) return false;
  const P3 s = sub(o, a);
  const double u = dot(s, p) / det;
  if (u < 0 || u > 1) return false;
  const P3 q = cross(s, e1);
  const double v = dot(d, q) / det;
  if (v < 0 || u + v > 1) return false;
  const double t = dot(e2, q) / det;
  return t > 1e-12 && t < tmax;
}

// RigNet's definition, brute force: candidates[v][j] holds every value D may take (ties in the
// nearest visible vertex can give several).
std::vector<std::vector<std::vector<double>>> oracle(const fx::Mesh& m, const std::vector<float>& J,
                                                     const std::vector<int>& parents) {
  const int nV = m.nV(), nJ = int(parents.size());
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> G(size_t(nV) * nV, inf);  // Floyd-Warshall on the edge graph
  for (int v = 0; v < nV; ++v) G[size_t(v) * nV + v] = 0;
  for (int f = 0; f < m.nF(); ++f)
    for (int k = 0; k < 3; ++k) {
      int a = m.F[3 * f + k], b = m.F[3 * f + (k + 1) % 3];
      P3 d = sub(at(m.V, a), at(m.V, b));
      G[size_t(a) * nV + b] = G[size_t(b) * nV + a] = std::sqrt(dot(d, d));
    }
  for (int k = 0; k < nV; ++k)
    for (int i = 0; i < nV; ++i)
      for (int j = 0; j < nV; ++j)
        G[size_t(i) * nV + j] = std::min(G[size_t(i) * nV + j], G[size_t(i) * nV + k] + G[size_t(k) * nV + j]);
  std::vector<std::vector<std::vector<double>>> out(nV, std::vector<std::vector<double>>(nJ));
  for (int j = 0; j < nJ; ++j) {
    std::vector<double> d(nV);
    std::vector<char> vis(nV);
    for (int v = 0; v < nV; ++v) {
      const P3 q = at(m.V, v), a = at(J, j);
      P3 best = a;
      for (int c = 0; c < nJ; ++c) {
        if (parents[c] != j) continue;
        const P3 ab = sub(at(J, c), a);
        double t = std::max(0.0, std::min(1.0, dot(sub(q, a), ab) / dot(ab, ab)));
        P3 p = {a.x + t * ab.x, a.y + t * ab.y, a.z + t * ab.z};
        if (dot(sub(q, p), sub(q, p)) < dot(sub(q, best), sub(q, best))) best = p;
      }
      d[v] = std::sqrt(dot(sub(q, best), sub(q, best)));
      vis[v] = 1;
      for (int f = 0; f < m.nF() && vis[v]; ++f) {
        const int* t = &m.F[3 * f];
        if (t[0] == v || t[1] == v || t[2] == v) continue;
        if (segment_hits(best, sub(q, best), 1 - 1e-5, at(m.V, t[0]), at(m.V, t[1]), at(m.V, t[2])))
          vis[v] = 0;
      }
    }
    std::vector<double> seen;
    for (int v = 0; v < nV; ++v)
      if (vis[v]) seen.push_back(d[v]);
    std::sort(seen.begin(), seen.end());
    const double h = 0.15 * (seen.size() - 1);
    const size_t lo = size_t(h);
    const double p15 = lo + 1 < seen.size() ? seen[lo] + (h - lo) * (seen[lo + 1] - seen[lo]) : seen[lo];
    for (int v = 0; v < nV; ++v)
      if (d[v] > 1.3 * p15) vis[v] = 0;
    for (int v = 0; v < nV; ++v) {
      if (vis[v]) {
        out[v][j] = {d[v]};
        continue;
      }
      double g = inf;
      for (int u = 0; u < nV; ++u)
        if (vis[u]) g = std::min(g, G[size_t(v) * nV + u]);
      if (g == inf) {
        out[v][j] = {8 + d[v]};
        continue;
      }
      for (int u = 0; u < nV; ++u)
        if (vis[u] && G[size_t(v) * nV + u] <= g + 1e-9) out[v][j].push_back(g + d[u]);
    }
  }
  return out;
}

std::vector<float> volumetric(const fx::Mesh& m, const std::vector<float>& J,
                              const std::vector<int>& parents) {
  std::vector<float> D(size_t(m.nV()) * parents.size(), -1);
  EXPECT_EQ(rn_volumetric_geodesic(m.V.data(), m.nV(), m.F.data(), m.nF(), J.data(),
                                   parents.data(), int(parents.size()), D.data()),
            RN_OK);
  return D;
}

}  // namespace

TEST(VolumetricGeodesic, SphereAroundItsCentreIsTheRadius) {
  fx::Mesh s = fx::uv_sphere(16, 32, 0.5, 0, 0.5, 0);
  std::vector<float> D = volumetric(s, {0, 0.5f, 0}, {-1});
  for (int v = 0; v < s.nV(); ++v) EXPECT_NEAR(D[v], 0.5, 1e-6);
}

TEST(VolumetricGeodesic, HiddenComponentIsEightPlusDistance) {
  // Joint at the centre of sphere A (r 0.5); sphere B (r 0.2, centred 2 away) is seen only
  // through A's surface, so no vertex of B is visible.
  fx::Mesh m = fx::uv_sphere(12, 24, 0.5);
  fx::Mesh b = fx::uv_sphere(8, 16, 0.2, 2, 0, 0);
  const int offset = m.nV();
  for (float x : b.V) m.V.push_back(x);
  for (int i : b.F) m.F.push_back(i + offset);
  std::vector<float> D = volumetric(m, {0, 0, 0}, {-1});
  for (int v = 0; v < offset; ++v) EXPECT_NEAR(D[v], 0.5, 1e-6);
  for (int v = offset; v < m.nV(); ++v) {
    const double d = std::sqrt(double(m.V[3 * v]) * m.V[3 * v] + double(m.V[3 * v + 1]) * m.V[3 * v + 1] +
                               double(m.V[3 * v + 2]) * m.V[3 * v + 2]);
    EXPECT_NEAR(D[v], 8 + d, 1e-5);
  }
}

TEST(VolumetricGeodesic, UShapeMatchesBruteForceAndHidesTheOtherArm) {
  fx::Mesh u = fx::u_shape(2);
  // Root in the base's left corner with bones up the left arm and along the base.
  const std::vector<float> J = {0.47f, 0.37f, 0.53f, 0.43f, 2.61f, 0.47f, 2.55f, 0.45f, 0.51f};
  const std::vector<int> parents = {-1, 0, 0};
  const std::vector<float> D = volumetric(u, J, parents);
  const auto expected = oracle(u, J, parents);
  int hidden_far = 0;
  for (int v = 0; v < u.nV(); ++v)
    for (int j = 0; j < 3; ++j) {
      const double got = D[size_t(v) * 3 + j];
      double nearest = std::numeric_limits<double>::infinity();
      for (double e : expected[v][j])
        if (std::fabs(e - got) < std::fabs(nearest - got)) nearest = e;
      EXPECT_NEAR(got, nearest, 1e-5) << "vertex " << v << " joint " << j;
      // The top of the right arm, seen from the left arm's tip: D well above the straight line.
      const P3 q = at(u.V, v), a = at(J, 1);
      if (j == 1 && q.x >= 2 && q.y >= 2.5) {
        const double straight = std::sqrt(dot(sub(q, a), sub(q, a)));
        EXPECT_GT(got, straight + 0.5) << "vertex " << v;
        ++hidden_far;
      }
    }
  EXPECT_GT(hidden_far, 5);
}

TEST(VolumetricGeodesic, RejectsABadSkeleton) {
  fx::Mesh c = fx::cube();
  std::vector<float> D(8 * 2);
  const float J[6] = {0, 0, 0, 0, 0.5f, 0};
  const int two_roots[2] = {-1, -1};
  EXPECT_EQ(rn_volumetric_geodesic(c.V.data(), 8, c.F.data(), 12, J, two_roots, 2, D.data()),
            RN_ERR_INVALID_SKELETON);
  const int cycle[2] = {1, 0};
  EXPECT_EQ(rn_volumetric_geodesic(c.V.data(), 8, c.F.data(), 12, J, cycle, 2, D.data()),
            RN_ERR_INVALID_SKELETON);
}
