// Inside/outside by ray parity (rignet_core.h, rn_inside). A ray from a point inside a closed
// surface crosses it an odd number of times. Game meshes are rarely closed, so three rays in
// fixed, non-axis-aligned directions vote: a hole, a slit or a non-manifold fin can flip one
// ray's parity but rarely two. Each direction has a different dominant axis, so from the centre
// of a box at most one of them leaves through any one face. Crossings through shared edges and
// vertices are counted once by the watertight triangle test (ray_triangle.h).
//
// RigNet voxelises the mesh (88^3, binvox) instead; parity on the surface itself needs no grid
// and no resolution choice.
#include "inside.h"

#include <algorithm>
#include <cmath>

#include "check.h"
#include "guard.h"
#include "rignet_core.h"

namespace rn {
namespace {

// Unnormalised on purpose (the parity does not depend on length); irrational-looking
// components keep the rays off axis-aligned edges and faces of hand-made meshes.
const float kDirections[3][3] = {
    {0.9128709f, 0.3162278f, 0.2581989f},
    {-0.2672612f, 0.9258201f, 0.2672612f},
    {0.3015113f, -0.2156655f, 0.9287093f},
};

// The majority of the three rays' parities; crossings(i) counts along kDirections[i]. When the
// first two agree the third cannot change the majority: it is cast only to break a tie.
template <class Crossings>
bool parity_vote(Crossings&& crossings) {
  const int first = crossings(0) & 1, second = crossings(1) & 1;
  if (first == second) return first != 0;
  return (crossings(2) & 1) != 0;
}

}  // namespace

bool point_inside(const Bvh& bvh, const float p[3]) {
  return parity_vote([&](int i) { return bvh.count_crossings(p, kDirections[i]); });
}

// InsideTest's grid. Why its answers are point_inside's, for a closed mesh (every edge in an
// even number of faces, no face with a repeated vertex) and a point p whose cell is not crossed:
// - p is at least ~margin from every face's bounding box along some axis (the cell index is a
//   monotone function of the coordinate, computed alike for the points and the boxes' corners),
//   so every face it could hit lies at t |dir| >= ~margin.
// - For one ray, the test works on the sheared vertices rounded once each (shared by all their
//   faces) with exact edge signs and one consistent tie-break: the faces hit are exactly those
//   whose rounded projection contains the (perturbed) origin. Crossing a projected edge flips
//   the containment of the faces on it, an even number, so the count over the whole line is
//   even, and the count at t > 0 is the parity of the origin against the rounded surface. Each
//   hit's t is a convex combination of its vertices' sheared depths, the depth of a point of the
//   face, so its sign is right with the margin to spare (rounding moves vertices by ~1e-7 of the
//   coordinates' size, the margin is 1e-4 of it); the rounded surface is the true one moved far
//   less than the margin, so the parity is the true inside/outside of p, whatever the direction.
// - So all three rays agree with the true answer, which is constant on a connected region that
//   no face enters: a face-connected set of uncrossed cells (boxes sharing faces).
namespace {

constexpr float kMargin = 1e-4f;  // relative to the largest vertex coordinate
constexpr int kMaxCellsPerAxis = 64;

// Every edge in an even number of faces and no face with a repeated vertex.
bool closed_mesh(const int* F, int nF) {
  std::vector<uint64_t> edges;
  edges.reserve(3 * size_t(nF));
  for (int f = 0; f < nF; ++f) {
    const int* t = F + 3 * size_t(f);
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) return false;
    for (int i = 0; i < 3; ++i) {
      const uint32_t a = uint32_t(t[i]), b = uint32_t(t[(i + 1) % 3]);
      edges.push_back(a < b ? (uint64_t(a) << 32 | b) : (uint64_t(b) << 32 | a));
    }
  }
  std::sort(edges.begin(), edges.end());
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if ((j - i) & 1) return false;
    i = j;
  }
  return true;
}

}  // namespace

InsideTest::InsideTest(const float* V, int nV, const int* F, int nF, float reach)
    : V_(V), F_(F), nV_(nV), nF_(nF), reach_(reach) {
  if (nV <= 0 || nF <= 0 || !closed_mesh(F, nF)) return;
  float lo[3], hi[3], big = 0;
  for (int a = 0; a < 3; ++a) lo[a] = hi[a] = V[a];
  for (int v = 0; v < nV; ++v)
    for (int a = 0; a < 3; ++a) {
      const float x = V[3 * size_t(v) + a];
      lo[a] = std::min(lo[a], x);
      hi[a] = std::max(hi[a], x);
      big = std::max(big, std::fabs(x));
    }
  if (!(big > 1e-20f && big < 1e30f)) return;
  float extent = 0;
  for (int a = 0; a < 3; ++a) extent = std::max(extent, hi[a] - lo[a]);
  const int per_axis = std::min(kMaxCellsPerAxis, std::max(4, int(2 * std::cbrt(double(nF)))));
  const float h = extent / per_axis, margin = kMargin * big;
  if (!(h > 4 * margin)) return;  // every cell would be crossed
  inv_h_ = 1.0f / h;
  for (int a = 0; a < 3; ++a) {
    lo_[a] = lo[a] - h;
    n_[a] = std::min(kMaxCellsPerAxis + 3, int((hi[a] - lo[a]) * inv_h_) + 3);
  }
  const size_t nx = n_[0], ny = n_[1], nz = n_[2];
  std::vector<uint8_t> crossed(nx * ny * nz, 0);
  auto index = [&](float x, int a) {  // clamped to the grid: conservative for the boxes
    const float f = (x - lo_[a]) * inv_h_;
    return f < 0 ? 0 : (f >= float(n_[a]) ? n_[a] - 1 : int(f));
  };
  for (int f = 0; f < nF; ++f) {
    int c0[3], c1[3];
    for (int a = 0; a < 3; ++a) {
      const int* t = F + 3 * size_t(f);
      const float x = V[3 * size_t(t[0]) + a], y = V[3 * size_t(t[1]) + a], z = V[3 * size_t(t[2]) + a];
      c0[a] = index(std::min(x, std::min(y, z)) - margin, a);
      c1[a] = index(std::max(x, std::max(y, z)) + margin, a);
    }
    for (int k = c0[2]; k <= c1[2]; ++k)
      for (int j = c0[1]; j <= c1[1]; ++j)
        for (int i = c0[0]; i <= c1[0]; ++i) crossed[(k * ny + j) * nx + i] = 1;
  }
  // Face-connected components of the uncrossed cells.
  label_.assign(crossed.size(), -1);
  std::vector<int> stack;
  int components = 0;
  for (size_t c = 0; c < crossed.size(); ++c) {
    if (crossed[c] || label_[c] >= 0) continue;
    label_[c] = components;
    stack.push_back(int(c));
    while (!stack.empty()) {
      const size_t d = size_t(stack.back());
      stack.pop_back();
      const size_t i = d % nx, j = (d / nx) % ny, k = d / (nx * ny);
      const size_t nb[6] = {i > 0 ? d - 1 : d, i + 1 < nx ? d + 1 : d,
                            j > 0 ? d - nx : d, j + 1 < ny ? d + nx : d,
                            k > 0 ? d - nx * ny : d, k + 1 < nz ? d + nx * ny : d};
      for (size_t e : nb)
        if (!crossed[e] && label_[e] < 0) {
          label_[e] = components;
          stack.push_back(int(e));
        }
    }
    ++components;
  }
  answer_.assign(components, -1);
}

int InsideTest::crossings(int direction, const float p[3]) {
  std::unique_ptr<CrossingColumns>& columns = columns_[direction];
  if (!columns) columns.reset(new CrossingColumns(V_, nV_, F_, nF_, kDirections[direction], reach_));
  return columns->count(p);
}

// point_inside's vote, with the crossings counted in columns.
bool InsideTest::exact(const float p[3]) {
  ++exact_tests_;
  return parity_vote([&](int i) { return crossings(i, p); });
}

bool InsideTest::operator()(const float p[3]) {
  if (label_.empty()) return exact(p);
  int c[3];
  for (int a = 0; a < 3; ++a) {
    const float f = (p[a] - lo_[a]) * inv_h_;
    if (!(f >= 0) || !(f < float(n_[a]))) return exact(p);
    c[a] = int(f);
  }
  const int component = label_[(size_t(c[2]) * n_[1] + c[1]) * n_[0] + c[0]];
  if (component < 0) return exact(p);
  int8_t& answer = answer_[component];
  if (answer < 0) answer = exact(p) ? 1 : 0;
  return answer != 0;
}

}  // namespace rn

int rn_inside(const float* V, int nV, const int* F, int nF, const float* P, int nP,
              uint8_t* inside_out) {
  return rn::guarded([&]() -> int {
    int s = rn::check_mesh(V, nV, F, nF);
    if (s != RN_OK) return s;
    if (nP < 0 || (nP > 0 && (!P || !inside_out))) return RN_ERR_INVALID_ARGUMENT;
    if ((s = rn::check_points(P, nP)) != RN_OK) return s;
    rn::InsideTest inside(V, nV, F, nF, rn::largest_coordinate(P, size_t(nP)));
    for (int i = 0; i < nP; ++i) inside_out[i] = inside(P + 3 * size_t(i)) ? 1 : 0;
    return RN_OK;
  });
}
