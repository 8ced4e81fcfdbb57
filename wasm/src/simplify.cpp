// Mesh simplification by quadric-error edge collapse (Garland and Heckbert, "Surface
// Simplification Using Quadric Error Metrics", SIGGRAPH 1997), the remeshing RigNet does before
// its networks (the reference decimates to about 4,000 vertices).
//
// - Each vertex carries the area-weighted sum of the plane quadrics of its faces; each boundary
//   edge adds a heavily weighted plane through the edge, perpendicular to its face, so open
//   borders keep their shape.
// - Edges are collapsed cheapest first from a priority queue (entries are checked against a
//   per-vertex version stamp when popped, so stale ones are skipped). The surviving vertex
//   (the lower index) moves to the quadric's optimum, or to the best point of the edge when the
//   quadric is singular.
// - A collapse is refused when it would break the surface: the link condition (the two ends
//   share no neighbour other than the edge's opposite vertices, Dey et al. 1999), an interior edge
//   joining two boundary vertices, the last triangle of a strip end, a tetrahedron (that would
//   make two coincident faces), a face whose normal would turn by 90 degrees or more (a flip)
//   or vanish, or a vertex left with more than kMaxValence neighbours (a star). Vertices on
//   non-manifold edges or with several fans are never moved.
// - Refused edges may become valid after their neighbourhood changed: when the queue runs dry
//   above the target, all edges are queued again, until a pass collapses nothing.
// Deterministic: everything runs in index order, and costs are compared rounded (cost_key): in
// units of L^4 (L the longest bounding-box side), to 11 significant bits (0.05%), and as 0 where
// the mean squared distance they stand for is below 1e-13 L^2 (rounding noise). Equal-cost
// collapses, such as mirror images on a symmetric mesh, then tie exactly and go lowest vertex
// index first, instead of in the order of their last-bit differences: a model scaled by 1e6 and
// back (coordinates 1 ulp apart) simplifies to the same mesh. A cost within rounding noise of a
// rounding boundary can still come out on either side of it, so this makes such changes rare,
// not impossible (measured on spheres, UV spheres and cylinders scaled by 1e6, 1e-6 and 3 and
// back: 4 of 36 cases changed, against 26 before; the samples' humanoid, 439 of whose
// coordinates move by 1 ulp at x1e6, now simplifies the same way).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <queue>
#include <vector>
#include "check.h"
#include "guard.h"
#include "rignet_core.h"

namespace {

constexpr double kBoundaryWeight = 100.0;  // boundary planes vs. face planes, per unit area
constexpr int kCostBitsDropped = 12;       // of float's 23 mantissa bits: 11 are compared
constexpr double kCostFloor = 1e-13;       // mean squared distances below this x L^2 compare as 0
// A collapse may leave its vertex at most this many neighbours. On a flat region every collapse
// costs 0 and ties go to the lowest index, so without a bound one vertex swallows its neighbours
// one after another: a star whose valence, and the queue entries each collapse pushes for it,
// grow without end (a 300K-vertex box ran out of memory). Simplified characters stay well below
// it (at most 21 on the CC0 set), so it only stops stars.
constexpr int kMaxValence = 32;

// Symmetric 4x4 quadric of planes n.x + d = 0: a weighted sum of (n, d)(n, d)^T.
struct Quadric {
  double a2 = 0, ab = 0, ac = 0, ad = 0, b2 = 0, bc = 0, bd = 0, c2 = 0, cd = 0, d2 = 0;
  double w = 0;  // the summed weights: error() / w is a mean squared distance

  void add_plane(double a, double b, double c, double d, double weight) {
    a2 += weight * a * a; ab += weight * a * b; ac += weight * a * c; ad += weight * a * d;
    b2 += weight * b * b; bc += weight * b * c; bd += weight * b * d;
    c2 += weight * c * c; cd += weight * c * d; d2 += weight * d * d;
    w += weight;
  }
  void add(const Quadric& q) {
    a2 += q.a2; ab += q.ab; ac += q.ac; ad += q.ad; b2 += q.b2;
    bc += q.bc; bd += q.bd; c2 += q.c2; cd += q.cd; d2 += q.d2;
    w += q.w;
  }
  double error(const double* p) const {
    const double x = p[0], y = p[1], z = p[2];
    return a2 * x * x + 2 * ab * x * y + 2 * ac * x * z + 2 * ad * x + b2 * y * y +
           2 * bc * y * z + 2 * bd * y + c2 * z * z + 2 * cd * z + d2;
  }
};

struct Vec3 {
  double x, y, z;
};
Vec3 sub(const double* a, const double* b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// Where the merged quadric q puts the vertex replacing edge (p, r), and its error there.
double best_position(const Quadric& q, const double* p, const double* r, double* out) {
  // Solve A x = -b for the 3x3 block A; fall back to the edge when A is near singular.
  const double A[3][3] = {{q.a2, q.ab, q.ac}, {q.ab, q.b2, q.bc}, {q.ac, q.bc, q.c2}};
  const double b[3] = {-q.ad, -q.bd, -q.cd};
  const double c00 = A[1][1] * A[2][2] - A[1][2] * A[2][1];
  const double c01 = A[1][2] * A[2][0] - A[1][0] * A[2][2];
  const double c02 = A[1][0] * A[2][1] - A[1][1] * A[2][0];
  const double det = A[0][0] * c00 + A[0][1] * c01 + A[0][2] * c02;
  const double scale = (A[0][0] + A[1][1] + A[2][2]) / 3.0;
  const Vec3 e = sub(r, p);
  const double len2 = dot(e, e);
  if (std::fabs(det) > 1e-9 * scale * scale * scale) {
    const double inv[3][3] = {
        {c00, A[0][2] * A[2][1] - A[0][1] * A[2][2], A[0][1] * A[1][2] - A[0][2] * A[1][1]},
        {c01, A[0][0] * A[2][2] - A[0][2] * A[2][0], A[0][2] * A[1][0] - A[0][0] * A[1][2]},
        {c02, A[0][1] * A[2][0] - A[0][0] * A[2][1], A[0][0] * A[1][1] - A[0][1] * A[1][0]}};
    double x[3];
    for (int i = 0; i < 3; ++i)
      x[i] = (inv[i][0] * b[0] + inv[i][1] * b[1] + inv[i][2] * b[2]) / det;
    // Keep the optimum local: far from the edge it is an artefact of a nearly flat quadric.
    const double mid[3] = {(p[0] + r[0]) / 2, (p[1] + r[1]) / 2, (p[2] + r[2]) / 2};
    const Vec3 dm = sub(x, mid);
    if (dot(dm, dm) <= len2) {
      for (int i = 0; i < 3; ++i) out[i] = x[i];
      return std::max(q.error(out), 0.0);
    }
  }
  // The error along p + t e is quadratic in t: take its minimum on [0, 1].
  const double e0 = q.error(p), e1 = q.error(r);
  const double mid[3] = {(p[0] + r[0]) / 2, (p[1] + r[1]) / 2, (p[2] + r[2]) / 2};
  const double em = q.error(mid);
  // Through (0, e0), (1/2, em), (1, e1): e(t) = e0 + k1 t + k2 t^2, least at t = -k1 / 2 k2.
  const double k2 = 2 * (e0 + e1 - 2 * em), k1 = 4 * em - 3 * e0 - e1;
  double t = e0 <= e1 ? 0.0 : 1.0;
  if (k2 > 0) t = std::min(1.0, std::max(0.0, -k1 / (2 * k2)));
  for (int i = 0; i < 3; ++i) out[i] = p[i] + t * (r[i] - p[i]);
  return std::max(q.error(out), 0.0);
}

// A queued collapse, 16 bytes: the queue sees about ten per vertex over a run and its memory
// traffic is most of the time. Stamps only grow, so their sum changes whenever either does and
// one number tells a stale entry. The position is recomputed when the entry is used (same
// stamps, same quadrics: the same point).
struct Candidate {
  float cost;  // Simplifier::cost_key
  int u, v;  // u < v; u survives
  uint32_t stamps;
  bool operator>(const Candidate& o) const {
    if (cost != o.cost) return cost > o.cost;
    if (u != o.u) return u > o.u;
    return v > o.v;
  }
};

class Simplifier {
 public:
  Simplifier(const float* V, int nV, const int* F, int nF);
  int referenced() const { return live_; }
  void run(int target);
  void write(float* V_out, int* F_out, int* nV_out, int* nF_out) const;

 private:
  const std::vector<int>& faces_of(int v);  // live faces only (drops dead ones in place)
  void neighbors_of(int v, std::vector<int>& out);
  int faces_on_edge(int a, int b);
  Candidate candidate(int a, int b, double* p) const;
  void push_edge(int a, int b);
  bool can_collapse(const Candidate& c, const double* p);
  void collapse(const Candidate& c, const double* p);
  bool face_keeps_orientation(int f, int moved, const double* p) const;

  float cost_key(double cost, double weight) const;

  double length2_ = 1;       // L^2, L the longest bounding-box side
  double cost_unit_ = 1;     // L^4
  int nV_;
  std::vector<double> pos_;  // #V x 3
  std::vector<int> tri_;     // #F x 3, rewritten as vertices merge
  std::vector<char> face_alive_, vertex_alive_, locked_, boundary_;
  std::vector<uint32_t> stamp_;
  std::vector<Quadric> quadric_;
  std::vector<std::vector<int>> vf_;  // vertex -> incident faces
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<Candidate>> queue_;
  std::vector<int> scratch_a_, scratch_b_;
  int live_ = 0;
};

Simplifier::Simplifier(const float* V, int nV, const int* F, int nF)
    : nV_(nV), pos_(V, V + 3L * nV), face_alive_(nF, 0), vertex_alive_(nV, 0), locked_(nV, 0),
      boundary_(nV, 0), stamp_(nV, 0), quadric_(nV), vf_(nV) {
  tri_.assign(F, F + 3L * nF);
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  for (int v = 0; v < nV; ++v)
    for (int a = 0; a < 3; ++a) {
      lo[a] = v == 0 ? pos_[a] : std::min(lo[a], pos_[3 * v + a]);
      hi[a] = v == 0 ? pos_[a] : std::max(hi[a], pos_[3 * v + a]);
    }
  const double L = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  if (L > 0) {
    length2_ = L * L;
    cost_unit_ = length2_ * length2_;  // costs are area x squared distance
  }
  for (int f = 0; f < nF; ++f) {
    const int a = tri_[3 * f], b = tri_[3 * f + 1], c = tri_[3 * f + 2];
    if (a == b || b == c || a == c) continue;  // a repeated vertex: no face at all
    face_alive_[f] = 1;
    for (int k = 0; k < 3; ++k) vf_[tri_[3 * f + k]].push_back(f);
  }
  // Face plane quadrics, weighted by area.
  for (int f = 0; f < nF; ++f) {
    if (!face_alive_[f]) continue;
    const double* p0 = &pos_[3 * tri_[3 * f]];
    const Vec3 n = cross(sub(&pos_[3 * tri_[3 * f + 1]], p0), sub(&pos_[3 * tri_[3 * f + 2]], p0));
    const double len = std::sqrt(dot(n, n));
    if (len == 0) continue;
    const double a = n.x / len, b = n.y / len, c = n.z / len;
    const double d = -(a * p0[0] + b * p0[1] + c * p0[2]);
    for (int k = 0; k < 3; ++k) quadric_[tri_[3 * f + k]].add_plane(a, b, c, d, len / 2);
  }
  // Per vertex: edge face counts (boundary, non-manifold) and the number of fans.
  std::vector<std::pair<int, int>> around;  // (other vertex, face)
  for (int v = 0; v < nV; ++v) {
    if (vf_[v].empty()) continue;
    vertex_alive_[v] = 1;
    ++live_;
    around.clear();
    for (int f : vf_[v])
      for (int k = 0; k < 3; ++k)
        if (tri_[3 * f + k] != v) around.push_back({tri_[3 * f + k], f});
    std::sort(around.begin(), around.end());
    // Union-find over v's faces: two faces sharing an edge at v belong to one fan.
    std::vector<int> root(vf_[v].size());
    for (size_t i = 0; i < root.size(); ++i) root[i] = static_cast<int>(i);
    auto local = [&](int f) {
      return static_cast<int>(std::lower_bound(vf_[v].begin(), vf_[v].end(), f) - vf_[v].begin());
    };
    auto find = [&](int i) {
      while (root[i] != i) i = root[i] = root[root[i]];
      return i;
    };
    for (size_t i = 0; i < around.size();) {
      size_t j = i;
      while (j < around.size() && around[j].first == around[i].first) ++j;
      const size_t count = j - i;
      if (count == 1) {
        boundary_[v] = 1;
        // The boundary plane of edge (v, x): through the edge, perpendicular to its face.
        const int x = around[i].first, f = around[i].second;
        if (v < x) {
          const double* p0 = &pos_[3 * tri_[3 * f]];
          const Vec3 n =
              cross(sub(&pos_[3 * tri_[3 * f + 1]], p0), sub(&pos_[3 * tri_[3 * f + 2]], p0));
          const Vec3 e = sub(&pos_[3 * x], &pos_[3 * v]);
          Vec3 m = cross(e, n);
          const double len = std::sqrt(dot(m, m));
          if (len > 0) {
            m = {m.x / len, m.y / len, m.z / len};
            const double d = -(m.x * pos_[3 * v] + m.y * pos_[3 * v + 1] + m.z * pos_[3 * v + 2]);
            const double w = kBoundaryWeight * dot(e, e);
            quadric_[v].add_plane(m.x, m.y, m.z, d, w);
            quadric_[x].add_plane(m.x, m.y, m.z, d, w);
          }
        }
      }
      if (count > 2) locked_[v] = 1;  // a non-manifold edge (its other end sees it too)
      for (size_t k = i + 1; k < j; ++k)
        root[find(local(around[k].second))] = find(local(around[i].second));
      i = j;
    }
    int fans = 0;
    for (int i = 0; i < static_cast<int>(root.size()); ++i) fans += find(i) == i;
    if (fans > 1) locked_[v] = 1;  // a bow-tie vertex: two surfaces touching at a point
  }
}

const std::vector<int>& Simplifier::faces_of(int v) {
  auto& list = vf_[v];
  list.erase(std::remove_if(list.begin(), list.end(), [&](int f) { return !face_alive_[f]; }),
             list.end());
  return list;
}

void Simplifier::neighbors_of(int v, std::vector<int>& out) {
  out.clear();
  for (int f : faces_of(v))
    for (int k = 0; k < 3; ++k)
      if (tri_[3 * f + k] != v) out.push_back(tri_[3 * f + k]);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

int Simplifier::faces_on_edge(int a, int b) {
  int n = 0;
  for (int f : faces_of(a))
    n += tri_[3 * f] == b || tri_[3 * f + 1] == b || tri_[3 * f + 2] == b;
  return n;
}

// The cost as compared (see the file comment): 0 when the mean squared distance it stands for
// (cost / quadric weight) is below kCostFloor x L^2, rounding noise of the quadric's own terms;
// else monotone in the cost.
float Simplifier::cost_key(double cost, double weight) const {
  const double c = cost / cost_unit_;
  if (!(cost >= kCostFloor * weight * length2_)) return 0.0f;  // NaN too
  if (!(c < 3.0e38)) return std::numeric_limits<float>::infinity();  // beyond float's range
  float f = static_cast<float>(c);
  uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  bits &= ~((uint32_t(1) << kCostBitsDropped) - 1);  // positive: truncation keeps the order
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

Candidate Simplifier::candidate(int a, int b, double* p) const {
  Candidate c;
  c.u = std::min(a, b);
  c.v = std::max(a, b);
  c.stamps = stamp_[c.u] + stamp_[c.v];
  Quadric q = quadric_[c.u];
  q.add(quadric_[c.v]);
  c.cost = cost_key(best_position(q, &pos_[3 * c.u], &pos_[3 * c.v], p), q.w);
  return c;
}

void Simplifier::push_edge(int a, int b) {
  double p[3];
  queue_.push(candidate(a, b, p));
}

// Face f (not on the collapsing edge) with vertex `moved` placed at p: does its normal keep
// pointing within 90 degrees of where it pointed, and keep a length?
bool Simplifier::face_keeps_orientation(int f, int moved, const double* p) const {
  const double* q[3];
  const double* r[3];
  for (int k = 0; k < 3; ++k) {
    const int x = tri_[3 * f + k];
    q[k] = &pos_[3 * x];
    r[k] = x == moved ? p : q[k];
  }
  const Vec3 n0 = cross(sub(q[1], q[0]), sub(q[2], q[0]));
  const Vec3 n1 = cross(sub(r[1], r[0]), sub(r[2], r[0]));
  if (dot(n0, n0) == 0) return true;  // already degenerate in the input: no direction to keep
  return dot(n0, n1) > 0;
}

// c is current (stamps checked); p its position.
bool Simplifier::can_collapse(const Candidate& c, const double* p) {
  const int u = c.u, v = c.v;
  if (locked_[u] || locked_[v]) return false;
  // Opposite vertices: the third vertex of each face on the edge.
  int opposite[2], n_opp = 0;
  for (int f : faces_of(u)) {
    const int* t = &tri_[3 * f];
    if (t[0] != v && t[1] != v && t[2] != v) continue;
    if (n_opp == 2) return false;  // more than two faces on the edge
    opposite[n_opp++] = t[0] != u && t[0] != v ? t[0] : (t[1] != u && t[1] != v ? t[1] : t[2]);
  }
  if (n_opp == 0) return false;
  const bool boundary_edge = n_opp == 1;
  if (!boundary_edge && boundary_[u] && boundary_[v]) return false;  // would pinch the surface
  if (boundary_edge && faces_on_edge(u, opposite[0]) == 1 && faces_on_edge(v, opposite[0]) == 1)
    return false;  // the last triangle of a strip: it would vanish
  // Link condition: common neighbours are exactly the opposite vertices.
  neighbors_of(u, scratch_a_);
  neighbors_of(v, scratch_b_);
  int common = 0;
  for (size_t i = 0, j = 0; i < scratch_a_.size() && j < scratch_b_.size();) {
    if (scratch_a_[i] < scratch_b_[j]) ++i;
    else if (scratch_a_[i] > scratch_b_[j]) ++j;
    else { ++common; ++i; ++j; }
  }
  if (common != n_opp) return false;
  // The merged vertex's neighbours: both ends' but the two themselves and the shared ones once.
  if (static_cast<int>(scratch_a_.size() + scratch_b_.size()) - common - 2 > kMaxValence) return false;
  // A tetrahedron: faces (u, a, b) and (v, a, b) would become the same face.
  if (n_opp == 2) {
    const int a = opposite[0], b = opposite[1];
    bool abu = false, abv = false;
    for (int f : faces_of(a)) {
      const int* t = &tri_[3 * f];
      const bool has_b = t[0] == b || t[1] == b || t[2] == b;
      const bool has_u = t[0] == u || t[1] == u || t[2] == u;
      const bool has_v = t[0] == v || t[1] == v || t[2] == v;
      abu = abu || (has_b && has_u && !has_v);
      abv = abv || (has_b && has_v && !has_u);
    }
    if (abu && abv) return false;
  }
  // No face may flip or degenerate.
  for (int end : {u, v})
    for (int f : faces_of(end)) {
      const int* t = &tri_[3 * f];
      const int other = end == u ? v : u;
      if (t[0] == other || t[1] == other || t[2] == other) continue;  // removed by the collapse
      if (!face_keeps_orientation(f, end, p)) return false;
    }
  return true;
}

void Simplifier::collapse(const Candidate& c, const double* p) {
  const int u = c.u, v = c.v;
  for (int f : faces_of(v)) {
    int* t = &tri_[3 * f];
    if (t[0] == u || t[1] == u || t[2] == u) {
      face_alive_[f] = 0;  // on the edge: gone
      continue;
    }
    for (int k = 0; k < 3; ++k)
      if (t[k] == v) t[k] = u;
    vf_[u].push_back(f);
  }
  vf_[v].clear();
  vertex_alive_[v] = 0;
  --live_;
  for (int k = 0; k < 3; ++k) pos_[3 * u + k] = p[k];
  quadric_[u].add(quadric_[v]);
  boundary_[u] = boundary_[u] || boundary_[v];
  ++stamp_[u];
  faces_of(u);  // drop the dead faces from u's list
  std::sort(vf_[u].begin(), vf_[u].end());
  std::vector<int> nbr;
  neighbors_of(u, nbr);
  for (int x : nbr) push_edge(u, x);
}

void Simplifier::run(int target) {
  std::vector<int> nbr;
  while (live_ > target) {
    std::vector<Candidate> all;  // every edge once, heapified in one go
    double p[3];
    for (int a = 0; a < nV_; ++a) {
      if (!vertex_alive_[a]) continue;
      neighbors_of(a, nbr);
      for (int b : nbr)
        if (b > a) all.push_back(candidate(a, b, p));
    }
    all.reserve(all.size() * 3);
    queue_ = decltype(queue_)(std::greater<Candidate>(), std::move(all));
    int collapsed = 0;
    while (live_ > target && !queue_.empty()) {
      const Candidate c = queue_.top();
      queue_.pop();
      if (!vertex_alive_[c.u] || !vertex_alive_[c.v] || stamp_[c.u] + stamp_[c.v] != c.stamps)
        continue;  // stale: an end has moved or gone since this entry was queued
      candidate(c.u, c.v, p);
      if (!can_collapse(c, p)) continue;
      collapse(c, p);
      ++collapsed;
    }
    queue_ = decltype(queue_)();
    if (collapsed == 0) break;  // every remaining edge is refused
  }
}

void Simplifier::write(float* V_out, int* F_out, int* nV_out, int* nF_out) const {
  std::vector<int> remap(nV_, -1);
  int nv = 0, nf = 0;
  for (int v = 0; v < nV_; ++v)
    if (vertex_alive_[v]) {
      remap[v] = nv;
      for (int k = 0; k < 3; ++k) V_out[3 * nv + k] = static_cast<float>(pos_[3 * v + k]);
      ++nv;
    }
  for (size_t f = 0; f < face_alive_.size(); ++f)
    if (face_alive_[f]) {
      for (int k = 0; k < 3; ++k) F_out[3 * nf + k] = remap[tri_[3 * f + k]];
      ++nf;
    }
  *nV_out = nv;
  *nF_out = nf;
}

}  // namespace

extern "C" int rn_simplify(const float* V, int nV, const int* F, int nF, int target_vertices,
                           float* V_out, int* F_out, int* nV_out, int* nF_out) {
  return rn::guarded([&]() -> int {
    if (!nV_out || !nF_out) return RN_ERR_INVALID_ARGUMENT;
    *nV_out = 0;
    *nF_out = 0;
    int s = rn::check_mesh(V, nV, F, nF);
    if (s != RN_OK) return s;
    if (target_vertices < 4 || !V_out || !F_out) return RN_ERR_INVALID_ARGUMENT;
    if (nV <= target_vertices) {  // already small enough: copied as it is
      std::copy(V, V + 3L * nV, V_out);
      std::copy(F, F + 3L * nF, F_out);
      *nV_out = nV;
      *nF_out = nF;
      return RN_OK;
    }
    Simplifier simplifier(V, nV, F, nF);
    if (simplifier.referenced() == 0) return RN_ERR_DEGENERATE_MESH;  // every face repeats a vertex
    simplifier.run(target_vertices);
    simplifier.write(V_out, F_out, nV_out, nF_out);
    return RN_OK;
  });
}
