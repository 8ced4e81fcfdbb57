// Internal BVH over triangles (bvh.h): binned-SAH build, watertight ray tests, closest points.
//
// Determinism: the build uses only float arithmetic, stable partitions and sorts under a total
// order, so native and wasm builds produce the same tree and the same answers, ties included.
#include "bvh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "vec3.h"

namespace rn {
namespace {

constexpr int kBins = 16;
constexpr int kMaxSahDepth = 64;  // past it: median splits, so depth <= 64 + log2(#F) < kStack
constexpr int kStack = 128;
constexpr int kMaxLeaf = 8;       // SAH may keep up to this many triangles in a leaf

struct Box {
  float lo[3] = {std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity(),
                 std::numeric_limits<float>::infinity()};
  float hi[3] = {-std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                 -std::numeric_limits<float>::infinity()};
  void grow(const float* lo_, const float* hi_) {
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], lo_[i]);
      hi[i] = std::max(hi[i], hi_[i]);
    }
  }
  float half_area() const {
    if (!(hi[0] >= lo[0])) return 0;
    float dx = hi[0] - lo[0], dy = hi[1] - lo[1], dz = hi[2] - lo[2];
    return dx * dy + dy * dz + dz * dx;
  }
};

// A ray prepared for the watertight test: sheared so that it runs along +z from the origin.
struct ShearedRay {
  float o[3];
  float inv[3];  // 1 / dir, finite (tiny components replaced) so box slabs never give NaN
  int kx, ky, kz;
  float sx, sy, sz;
};

ShearedRay make_ray(const float o[3], const float d[3]) {
  ShearedRay r;
  for (int i = 0; i < 3; ++i) {
    r.o[i] = o[i];
    float di = std::fabs(d[i]) < 1e-30f ? std::copysign(1e-30f, d[i]) : d[i];
    r.inv[i] = 1.0f / di;
  }
  r.kz = 0;
  if (std::fabs(d[1]) > std::fabs(d[r.kz])) r.kz = 1;
  if (std::fabs(d[2]) > std::fabs(d[r.kz])) r.kz = 2;
  r.kx = (r.kz + 1) % 3;
  r.ky = (r.kx + 1) % 3;
  if (d[r.kz] < 0) std::swap(r.kx, r.ky);  // keep the winding
  r.sx = d[r.kx] / d[r.kz];
  r.sy = d[r.ky] / d[r.kz];
  r.sz = 1.0f / d[r.kz];
  return r;
}

// Sign of the origin against the sheared 2D edge p -> q. Products of floats are exact in double,
// so the sign is exact; an origin exactly on the edge's line is moved by (eps, eps^2).
inline int edge_sign(double e, float px, float py, float qx, float qy) {
  if (e > 0) return 1;
  if (e < 0) return -1;
  float dy = qy - py;
  if (dy != 0) return dy > 0 ? -1 : 1;
  float dx = qx - px;
  if (dx != 0) return dx > 0 ? 1 : -1;
  return 0;
}

// Watertight ray/triangle test: true with *t when the ray hits tri (9 floats) at t in
// (0, t_limit).
inline bool intersect(const ShearedRay& r, const float* tri, float t_limit, float* t) {
  const float* a = tri;
  const float* b = tri + 3;
  const float* c = tri + 6;
  const float az = a[r.kz] - r.o[r.kz], bz = b[r.kz] - r.o[r.kz], cz = c[r.kz] - r.o[r.kz];
  const float ax = (a[r.kx] - r.o[r.kx]) - r.sx * az, ay = (a[r.ky] - r.o[r.ky]) - r.sy * az;
  const float bx = (b[r.kx] - r.o[r.kx]) - r.sx * bz, by = (b[r.ky] - r.o[r.ky]) - r.sy * bz;
  const float cx = (c[r.kx] - r.o[r.kx]) - r.sx * cz, cy = (c[r.ky] - r.o[r.ky]) - r.sy * cz;
  const double U = double(cx) * by - double(cy) * bx;
  const double V = double(ax) * cy - double(ay) * cx;
  const double W = double(bx) * ay - double(by) * ax;
  // Quick reject on strict signs, then resolve exact zeros.
  if ((U < 0 || V < 0 || W < 0) && (U > 0 || V > 0 || W > 0)) return false;
  const int su = edge_sign(U, cx, cy, bx, by);
  const int sv = edge_sign(V, ax, ay, cx, cy);
  const int sw = edge_sign(W, bx, by, ax, ay);
  if (su == 0 || su != sv || sv != sw) return false;
  const double det = U + V + W;
  if (det == 0) return false;
  const double T = (U * az + V * bz + W * cz) * double(r.sz);
  const double tt = T / det;
  if (!(tt > 0) || !(tt < t_limit)) return false;
  *t = static_cast<float>(tt);
  return *t > 0;
}

// Entry distance of the ray into the node's box if it enters before t_limit.
template <class Node>
inline bool hit_box(const Node& n, const ShearedRay& r, float t_limit, float* t_enter) {
  float t0 = (n.lo[0] - r.o[0]) * r.inv[0], t1 = (n.hi[0] - r.o[0]) * r.inv[0];
  float tmin = std::min(t0, t1), tmax = std::max(t0, t1);
  t0 = (n.lo[1] - r.o[1]) * r.inv[1];
  t1 = (n.hi[1] - r.o[1]) * r.inv[1];
  tmin = std::max(tmin, std::min(t0, t1));
  tmax = std::min(tmax, std::max(t0, t1));
  t0 = (n.lo[2] - r.o[2]) * r.inv[2];
  t1 = (n.hi[2] - r.o[2]) * r.inv[2];
  tmin = std::max(tmin, std::min(t0, t1));
  tmax = std::min(tmax, std::max(t0, t1));
  tmax *= 1.0000004f;  // Ize 2013: 1 + 2 gamma(3) keeps slab rounding conservative
  tmin = std::max(tmin, 0.0f);
  tmax = std::min(tmax, t_limit);
  *t_enter = tmin;
  return tmin <= tmax;
}

template <class Node>
inline double box_distance2(const Node& n, const float p[3]) {
  double d2 = 0;
  for (int i = 0; i < 3; ++i) {
    double d = 0;
    if (p[i] < n.lo[i]) d = double(n.lo[i]) - p[i];
    else if (p[i] > n.hi[i]) d = double(p[i]) - n.hi[i];
    d2 += d * d;
  }
  return d2;
}

// Closest point of segment [a, b] to p as the weight of b.
inline double segment_parameter(const Vec3& p, const Vec3& a, const Vec3& b) {
  Vec3 ab = b - a;
  double len2 = squared_norm(ab);
  if (!(len2 > 0)) return 0;
  double t = dot(p - a, ab) / len2;
  return t < 0 ? 0 : (t > 1 ? 1 : t);
}

// Closest point of triangle abc to p as barycentric weights (Ericson, Real-Time Collision
// Detection, 5.1.5), with every division guarded: a degenerate triangle falls back to its edges.
void closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
                         double w[3]) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) { w[0] = 1; w[1] = w[2] = 0; return; }
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) { w[1] = 1; w[0] = w[2] = 0; return; }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0 && d1 - d3 > 0) {
    double v = d1 / (d1 - d3);
    w[0] = 1 - v; w[1] = v; w[2] = 0;
    return;
  }
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) { w[2] = 1; w[0] = w[1] = 0; return; }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0 && d2 - d6 > 0) {
    double v = d2 / (d2 - d6);
    w[0] = 1 - v; w[1] = 0; w[2] = v;
    return;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0 && (d4 - d3) + (d5 - d6) > 0) {
    double v = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    w[0] = 0; w[1] = 1 - v; w[2] = v;
    return;
  }
  const double denom = va + vb + vc;
  if (denom > 0 && va >= 0 && vb >= 0 && vc >= 0) {
    w[1] = vb / denom; w[2] = vc / denom; w[0] = 1 - w[1] - w[2];
    return;
  }
  // Degenerate (or rounding left no region): the best of the three edges.
  const Vec3* q[3] = {&a, &b, &c};
  double best = std::numeric_limits<double>::infinity();
  for (int e = 0; e < 3; ++e) {
    const Vec3& s = *q[e];
    const Vec3& t = *q[(e + 1) % 3];
    double u = segment_parameter(p, s, t);
    double d = squared_norm(p - (s + (t - s) * u));
    if (d < best) {
      best = d;
      w[e] = 1 - u; w[(e + 1) % 3] = u; w[(e + 2) % 3] = 0;
    }
  }
}

}  // namespace

Bvh::Bvh(const float* V, int nV, const int* F, int nF) { build(V, F, nF); }

void Bvh::build(const float* V, const int* F, int nF) {
  std::vector<float> lo(3 * size_t(nF)), hi(3 * size_t(nF)), cen(3 * size_t(nF));
  for (int f = 0; f < nF; ++f)
    for (int i = 0; i < 3; ++i) {
      float a = V[3 * F[3 * f] + i], b = V[3 * F[3 * f + 1] + i], c = V[3 * F[3 * f + 2] + i];
      lo[3 * f + i] = std::min(a, std::min(b, c));
      hi[3 * f + i] = std::max(a, std::max(b, c));
      cen[3 * f + i] = 0.5f * lo[3 * f + i] + 0.5f * hi[3 * f + i];
    }
  std::vector<int> order(nF);
  std::iota(order.begin(), order.end(), 0);
  nodes_.clear();
  nodes_.reserve(2 * size_t(nF));
  nodes_.push_back(Node{});

  // Pad boxes so that rounding in the slab test never culls a triangle that the exact
  // triangle test would hit.
  Box all;
  for (int f = 0; f < nF; ++f) all.grow(&lo[3 * f], &hi[3 * f]);
  float extent = 0;
  for (int i = 0; i < 3; ++i) extent = std::max(extent, all.hi[i] - all.lo[i]);
  const float pad = 1e-6f * extent;

  struct Task { int node, begin, end, depth; };
  std::vector<Task> tasks{{0, 0, nF, 0}};
  std::vector<int> bin_of(nF);
  while (!tasks.empty()) {
    Task task = tasks.back();
    tasks.pop_back();
    const int n = task.end - task.begin;
    Box box, cbox;
    for (int k = task.begin; k < task.end; ++k) {
      int f = order[k];
      box.grow(&lo[3 * f], &hi[3 * f]);
      cbox.grow(&cen[3 * f], &cen[3 * f]);
    }
    Node& node = nodes_[task.node];
    for (int i = 0; i < 3; ++i) {
      node.lo[i] = box.lo[i] - pad;
      node.hi[i] = box.hi[i] + pad;
    }
    node.first = task.begin;
    node.count = n;
    int axis = 0;
    for (int i = 1; i < 3; ++i)
      if (cbox.hi[i] - cbox.lo[i] > cbox.hi[axis] - cbox.lo[axis]) axis = i;
    if (n <= 2 || !(cbox.hi[axis] > cbox.lo[axis])) continue;  // leaf: nothing to split

    int mid = -1;
    if (task.depth < kMaxSahDepth) {
      float best_cost = std::numeric_limits<float>::infinity();
      int best_axis = -1, best_split = -1;
      for (int a = 0; a < 3; ++a) {
        const float extent_a = cbox.hi[a] - cbox.lo[a];
        if (!(extent_a > 0)) continue;
        const float scale = kBins / extent_a;
        Box bins[kBins];
        int counts[kBins] = {0};
        for (int k = task.begin; k < task.end; ++k) {
          int f = order[k];
          int bi = std::min(kBins - 1, int((cen[3 * f + a] - cbox.lo[a]) * scale));
          bi = std::max(bi, 0);
          ++counts[bi];
          bins[bi].grow(&lo[3 * f], &hi[3 * f]);
        }
        float right_area[kBins];
        int right_count[kBins];
        Box acc;
        int cnt = 0;
        for (int i = kBins - 1; i > 0; --i) {
          acc.grow(bins[i].lo, bins[i].hi);
          cnt += counts[i];
          right_area[i] = acc.half_area();
          right_count[i] = cnt;
        }
        acc = Box();
        cnt = 0;
        for (int i = 0; i < kBins - 1; ++i) {
          acc.grow(bins[i].lo, bins[i].hi);
          cnt += counts[i];
          if (cnt == 0 || right_count[i + 1] == 0) continue;
          float cost = acc.half_area() * cnt + right_area[i + 1] * right_count[i + 1];
          if (cost < best_cost) {
            best_cost = cost;
            best_axis = a;
            best_split = i;
          }
        }
      }
      if (best_axis >= 0) {
        const float node_area = box.half_area();
        const float split_cost = node_area > 0 ? 1.0f + best_cost / node_area : float(n);
        if (split_cost >= float(n) && n <= kMaxLeaf) continue;  // SAH prefers a leaf
        const float scale = kBins / (cbox.hi[best_axis] - cbox.lo[best_axis]);
        auto it = std::stable_partition(
            order.begin() + task.begin, order.begin() + task.end, [&](int f) {
              int bi = std::min(kBins - 1, int((cen[3 * f + best_axis] - cbox.lo[best_axis]) * scale));
              return std::max(bi, 0) <= best_split;
            });
        mid = int(it - order.begin());
        if (mid == task.begin || mid == task.end) mid = -1;
      }
    }
    if (mid < 0) {  // median split under a total order (centroid, index): deterministic
      std::sort(order.begin() + task.begin, order.begin() + task.end, [&](int f, int g) {
        float cf = cen[3 * f + axis], cg = cen[3 * g + axis];
        return cf < cg || (cf == cg && f < g);
      });
      mid = task.begin + n / 2;
    }
    const int left = int(nodes_.size());
    nodes_.push_back(Node{});
    nodes_.push_back(Node{});
    nodes_[task.node].first = left;
    nodes_[task.node].count = 0;
    tasks.push_back({left + 1, mid, task.end, task.depth + 1});
    tasks.push_back({left, task.begin, mid, task.depth + 1});
  }

  tri_.resize(9 * size_t(nF));
  face_.resize(nF);
  tri_vertex_.resize(3 * size_t(nF));
  for (int k = 0; k < nF; ++k) {
    int f = order[k];
    face_[k] = f;
    for (int i = 0; i < 3; ++i) {
      int v = F[3 * f + i];
      tri_vertex_[3 * k + i] = v;
      for (int j = 0; j < 3; ++j) tri_[9 * k + 3 * i + j] = V[3 * v + j];
    }
  }
}

RayHit Bvh::closest_hit(const float origin[3], const float dir[3], float t_max) const {
  const ShearedRay r = make_ray(origin, dir);
  RayHit hit;
  float best = t_max;
  int stack[kStack];
  int top = 0;
  float t_enter;
  if (!hit_box(nodes_[0], r, best, &t_enter)) return hit;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (n.count > 0) {
      for (int k = n.first; k < n.first + n.count; ++k) {
        float t;
        if (intersect(r, &tri_[9 * size_t(k)], best, &t)) {
          best = t;
          hit.t = t;
          hit.face = face_[k];
        }
      }
      continue;
    }
    float tl, tr;
    bool hl = hit_box(nodes_[n.first], r, best, &tl);
    bool hr = hit_box(nodes_[n.first + 1], r, best, &tr);
    if (hl && hr) {
      if (tl <= tr) {
        stack[top++] = n.first + 1;
        stack[top++] = n.first;
      } else {
        stack[top++] = n.first;
        stack[top++] = n.first + 1;
      }
    } else if (hl) {
      stack[top++] = n.first;
    } else if (hr) {
      stack[top++] = n.first + 1;
    }
  }
  return hit;
}

bool Bvh::occluded(const float origin[3], const float dir[3], float t_max,
                   int ignore_vertex) const {
  const ShearedRay r = make_ray(origin, dir);
  int stack[kStack];
  int top = 0;
  float t_enter;
  if (!hit_box(nodes_[0], r, t_max, &t_enter)) return false;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (n.count > 0) {
      for (int k = n.first; k < n.first + n.count; ++k) {
        const int* tv = &tri_vertex_[3 * size_t(k)];
        if (tv[0] == ignore_vertex || tv[1] == ignore_vertex || tv[2] == ignore_vertex) continue;
        float t;
        if (intersect(r, &tri_[9 * size_t(k)], t_max, &t)) return true;
      }
      continue;
    }
    if (hit_box(nodes_[n.first], r, t_max, &t_enter)) stack[top++] = n.first;
    if (hit_box(nodes_[n.first + 1], r, t_max, &t_enter)) stack[top++] = n.first + 1;
  }
  return false;
}

int Bvh::count_crossings(const float origin[3], const float dir[3]) const {
  const ShearedRay r = make_ray(origin, dir);
  const float inf = std::numeric_limits<float>::infinity();
  int stack[kStack];
  int top = 0, crossings = 0;
  float t_enter;
  if (!hit_box(nodes_[0], r, inf, &t_enter)) return 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (n.count > 0) {
      float t;
      for (int k = n.first; k < n.first + n.count; ++k)
        crossings += intersect(r, &tri_[9 * size_t(k)], inf, &t);
      continue;
    }
    if (hit_box(nodes_[n.first], r, inf, &t_enter)) stack[top++] = n.first;
    if (hit_box(nodes_[n.first + 1], r, inf, &t_enter)) stack[top++] = n.first + 1;
  }
  return crossings;
}

SurfacePoint Bvh::closest_point(const float p[3]) const {
  SurfacePoint best;
  best.dist2 = std::numeric_limits<double>::infinity();
  const Vec3 q = load_vec3(p);
  struct Entry { int node; double d2; };
  Entry stack[kStack];
  int top = 0;
  stack[top++] = {0, box_distance2(nodes_[0], p)};
  while (top > 0) {
    const Entry e = stack[--top];
    if (e.d2 > best.dist2) continue;
    const Node& n = nodes_[e.node];
    if (n.count > 0) {
      for (int k = n.first; k < n.first + n.count; ++k) {
        const float* t = &tri_[9 * size_t(k)];
        const Vec3 a = load_vec3(t), b = load_vec3(t + 3), c = load_vec3(t + 6);
        double w[3];
        closest_on_triangle(q, a, b, c, w);
        const double d2 = squared_norm(q - (a * w[0] + b * w[1] + c * w[2]));
        if (d2 < best.dist2) {
          best.dist2 = d2;
          best.face = face_[k];
          for (int i = 0; i < 3; ++i) best.bary[i] = w[i];
        }
      }
      continue;
    }
    const double dl = box_distance2(nodes_[n.first], p);
    const double dr = box_distance2(nodes_[n.first + 1], p);
    if (dl <= dr) {  // nearer child on top
      if (dr <= best.dist2) stack[top++] = {n.first + 1, dr};
      if (dl <= best.dist2) stack[top++] = {n.first, dl};
    } else {
      if (dl <= best.dist2) stack[top++] = {n.first, dl};
      if (dr <= best.dist2) stack[top++] = {n.first + 1, dr};
    }
  }
  return best;
}

}  // namespace rn
