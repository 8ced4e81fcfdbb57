// Bone heat skinning weights (rignet_core.h, rn_bone_heat): Baran and Popovic 2007, "Automatic
// rigging and animation of 3D characters", section 4, the method behind Blender's "automatic
// weights". Each bone's weights are the equilibrium of heat diffusing over the surface from the
// vertices nearest to that bone that can see it:
//     (-Laplacian + H) w_b = H p_b
// with H_vv = 1 / d_v^2 (d_v the distance from v to its nearest bone) when one of v's nearest bones
// (within a relative 1e-4 of d_v) is visible from v, else 0; p_b,v = 1 / n when b is one of the n
// nearest bones v sees. Bones as in rn_volumetric_geodesic: joint j's bone is the segments from j to
// its children, a leaf's the joint's point; visibility is the same any-hit ray from the bone point
// to the vertex.
//
// Solved in the symmetric form (L + M H) w_b = M H p_b (L the cotangent stiffness matrix, M the
// lumped vertex areas, so the equation is the paper's multiplied by M) by conjugate gradients with
// a Jacobi preconditioner, one bone at a time. L is positive semidefinite on any triangulation and
// M H positive wherever a vertex sees its bone, so the system is positive definite on every
// connected component that has such a vertex; a component without one has a zero right-hand side
// and stays at zero, and its vertices take their nearest bone. Negative results of an obtuse
// triangulation are clamped to 0 before the rows are normalised.
#include <algorithm>
#include <cmath>
#include <vector>

#include "bones.h"
#include "bvh.h"
#include "check.h"
#include "guard.h"
#include "rignet_core.h"
#include "vec3.h"

namespace {

using rn::Vec3;

constexpr double kStopShort = 1e-5;    // as rn_volumetric_geodesic: the ray stops short of v
constexpr double kNearestTie = 1e-4;   // bones within this relative distance of the nearest tie
constexpr double kMinDistance = 1e-4;  // d_v floor (Blender's), so H stays finite on a bone
constexpr double kMaxCot = 1e4;        // a degenerate triangle's cotangent, clamped
constexpr double kTolerance = 1e-7;    // CG: relative residual
constexpr int kMinIterations = 200;    // CG: at least, else 40 sqrt(#V) (the Laplacian's condition)

// Symmetric sparse matrix in CSR with the diagonal stored apart.
struct Csr {
  std::vector<int> offset, col;
  std::vector<double> val, diag;
};

double cotangent(const Vec3& a, const Vec3& b) {  // of the angle between a and b
  const double s = rn::norm(rn::cross(a, b));
  const double c = rn::dot(a, b);
  if (s <= 1e-300) return c >= 0 ? kMaxCot : -kMaxCot;
  return std::clamp(c / s, -kMaxCot, kMaxCot);
}

// The cotangent stiffness matrix L (L_uv = -(cot a + cot b) / 2 off the diagonal, rows summing to
// 0) and the lumped areas (a third of each incident triangle's).
Csr stiffness_matrix(const float* V, int nV, const int* F, int nF, std::vector<double>& area) {
  std::vector<std::vector<std::pair<int, double>>> rows(nV);
  area.assign(nV, 0.0);
  for (int f = 0; f < nF; ++f) {
    const int* t = F + 3 * size_t(f);
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    const Vec3 p[3] = {rn::load_vec3(V + 3 * size_t(t[0])), rn::load_vec3(V + 3 * size_t(t[1])),
                       rn::load_vec3(V + 3 * size_t(t[2]))};
    const double a = rn::norm(rn::cross(p[1] - p[0], p[2] - p[0])) / 2;
    for (int k = 0; k < 3; ++k) {
      area[t[k]] += a / 3;
      const int i = (k + 1) % 3, j = (k + 2) % 3;  // the edge opposite corner k
      const double w = cotangent(p[i] - p[k], p[j] - p[k]) / 2;
      rows[t[i]].push_back({t[j], -w});
      rows[t[j]].push_back({t[i], -w});
    }
  }
  Csr L;
  L.offset.assign(nV + 1, 0);
  L.diag.assign(nV, 0.0);
  for (int v = 0; v < nV; ++v) {
    auto& r = rows[v];
    std::sort(r.begin(), r.end());
    int kept = 0;
    for (size_t e = 0; e < r.size(); ++e) {  // merge the two triangles of each edge
      if (kept > 0 && r[kept - 1].first == r[e].first) r[kept - 1].second += r[e].second;
      else r[kept++] = r[e];
    }
    r.resize(kept);
    for (const auto& [u, w] : r) {
      L.col.push_back(u);
      L.val.push_back(w);
      L.diag[v] -= w;
    }
    L.offset[v + 1] = int(L.col.size());
  }
  return L;
}

// y = (L + diag(extra)) x
void multiply(const Csr& L, const std::vector<double>& extra, const std::vector<double>& x,
              std::vector<double>& y) {
  const int n = int(x.size());
  for (int v = 0; v < n; ++v) {
    double s = (L.diag[v] + extra[v]) * x[v];
    for (int e = L.offset[v]; e < L.offset[v + 1]; ++e) s += L.val[e] * x[L.col[e]];
    y[v] = s;
  }
}

// Solves (L + diag(extra)) x = b by Jacobi-preconditioned conjugate gradients, x starting at 0.
void solve(const Csr& L, const std::vector<double>& extra, const std::vector<double>& b,
           std::vector<double>& x) {
  const int n = int(b.size());
  std::vector<double> r(b), z(n), p(n), q(n), inv(n);
  for (int v = 0; v < n; ++v) {
    const double d = L.diag[v] + extra[v];
    inv[v] = d > 0 ? 1.0 / d : 0.0;
  }
  std::fill(x.begin(), x.end(), 0.0);
  double bb = 0, rz = 0;
  for (int v = 0; v < n; ++v) {
    bb += b[v] * b[v];
    z[v] = inv[v] * r[v];
    p[v] = z[v];
    rz += r[v] * z[v];
  }
  if (bb == 0) return;
  const int max_iterations = std::max(kMinIterations, int(40 * std::sqrt(double(n))));
  for (int it = 0; it < max_iterations; ++it) {
    multiply(L, extra, p, q);
    double pq = 0;
    for (int v = 0; v < n; ++v) pq += p[v] * q[v];
    if (!(pq > 0)) break;
    const double alpha = rz / pq;
    double rr = 0, rz_next = 0;
    for (int v = 0; v < n; ++v) {
      x[v] += alpha * p[v];
      r[v] -= alpha * q[v];
      rr += r[v] * r[v];
    }
    if (rr <= kTolerance * kTolerance * bb) break;
    for (int v = 0; v < n; ++v) {
      z[v] = inv[v] * r[v];
      rz_next += r[v] * z[v];
    }
    const double beta = rz_next / rz;
    rz = rz_next;
    for (int v = 0; v < n; ++v) p[v] = z[v] + beta * p[v];
  }
}

}  // namespace

int rn_bone_heat(const float* V, int nV, const int* F, int nF, const float* J, const int* parents,
                 int nJ, float* W_out) {
  return rn::guarded([&]() -> int {
    int s = rn::check_mesh(V, nV, F, nF);
    if (s != RN_OK) return s;
    if ((s = rn::check_skeleton(J, parents, nJ)) != RN_OK) return s;
    if (!W_out) return RN_ERR_INVALID_ARGUMENT;

    const rn::Bones bones(J, parents, nJ);

    // 1. Each vertex's nearest bones, which of them it sees: H and the sources p.
    const rn::Bvh bvh(V, nV, F, nF);
    std::vector<double> dist(nJ), heat(nV, 0.0);
    std::vector<Vec3> closest(nJ);
    std::vector<int> nearest(nV, 0);
    std::vector<std::vector<int>> sources(nV);  // the bones v sees among its nearest
    for (int v = 0; v < nV; ++v) {
      const Vec3 q = rn::load_vec3(V + 3 * size_t(v));
      double best = INFINITY;
      for (int j = 0; j < nJ; ++j) {
        closest[j] = bones.closest_point(j, q);
        dist[j] = rn::norm(q - closest[j]);
        if (dist[j] < best) {
          best = dist[j];
          nearest[v] = j;
        }
      }
      for (int j = 0; j < nJ; ++j) {
        if (dist[j] > best * (1 + kNearestTie) + 1e-12) continue;
        bool seen = true;
        if (dist[j] > 0) {
          float origin[3], dir[3];
          rn::store_vec3(closest[j], origin);
          rn::store_vec3(q - closest[j], dir);
          seen = !bvh.occluded(origin, dir, float(1.0 - kStopShort), v);
        }
        if (seen) sources[v].push_back(j);
      }
      if (!sources[v].empty()) {
        const double d = std::max(best, kMinDistance);
        heat[v] = 1.0 / (d * d);
      }
    }

    // 2. One screened Poisson solve per bone.
    std::vector<double> area;
    const Csr L = stiffness_matrix(V, nV, F, nF, area);
    std::vector<double> extra(nV), b(nV), x(nV);
    for (int v = 0; v < nV; ++v) extra[v] = area[v] * heat[v];
    std::fill(W_out, W_out + size_t(nV) * nJ, 0.0f);
    for (int j = 0; j < nJ; ++j) {
      bool any = false;
      for (int v = 0; v < nV; ++v) {
        b[v] = 0;
        for (int k : sources[v])
          if (k == j) b[v] = extra[v] / double(sources[v].size());
        any = any || b[v] > 0;
      }
      if (!any) continue;  // no vertex sees this bone first: it gets no weight
      solve(L, extra, b, x);
      for (int v = 0; v < nV; ++v) W_out[size_t(v) * nJ + j] = float(std::max(x[v], 0.0));
    }

    // 3. Rows normalised; a vertex with no weight takes its nearest bone.
    for (int v = 0; v < nV; ++v) {
      float* row = W_out + size_t(v) * nJ;
      double sum = 0;
      for (int j = 0; j < nJ; ++j) sum += row[j];
      if (sum > 1e-8) {
        for (int j = 0; j < nJ; ++j) row[j] = float(row[j] / sum);
      } else {
        std::fill(row, row + nJ, 0.0f);
        row[nearest[v]] = 1.0f;
      }
    }
    return RN_OK;
  });
}
