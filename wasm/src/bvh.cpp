// Internal BVH over triangles (bvh.h): binned-SAH build collapsed to 4-wide nodes, watertight
// ray tests, closest points.
//
// Determinism: the build uses only float arithmetic, stable partitions and sorts under a total
// order, so native and wasm builds produce the same tree and the same answers, ties included.
#include "bvh.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>

#if defined(__SSE__)
#include <xmmintrin.h>
#elif defined(__wasm_simd128__)
#include <wasm_simd128.h>
#endif

#include "ray_triangle.h"
#include "vec3.h"

namespace rn {
namespace {

constexpr int kBins = 16;

// SAH bin of a centroid, clamped before the int conversion: with extents past FLT_MAX the scale
// is 0 and (x - lo) * 0 is inf x 0 = NaN, whose conversion to int is undefined (fuzzer finding).
// fmax turns NaN into 0; finite values get the same bin as plain truncation and clamping.
// Clamped by comparisons, not fmin/fmax: those are libm calls in a native build without
// -ffast-math, and this runs three times per triangle per level.
inline int bin_of(float x, float lo, float scale) {
  const float t = (x - lo) * scale;
  return t > 0.0f ? (t < kBins - 1.0f ? int(t) : kBins - 1) : 0;
}
constexpr int kMaxSahDepth = 64;  // past it: median splits, so depth <= 64 + log2(#F) = 89
constexpr int kStack = 3 * 90 + 8;  // a 4-wide node visit adds at most 3 entries per level
constexpr int kMaxLeaf = 8;         // SAH may keep up to this many triangles in a leaf
constexpr float kRobust = 1.0000004f;  // Ize 2013: 1 + 2 gamma(3) keeps slab rounding conservative

// Four floats in one SIMD register (GCC/clang vector extensions: SSE natively, simd128 in wasm
// with -msimd128, scalar code otherwise). min4(a, b) = a < b ? a : b and max4(a, b) = a > b ? a : b
// lane by lane, which is exactly what SSE minps/maxps and wasm pmin/pmax (arguments swapped)
// compute, so every platform gives the same bits.
typedef float f4 __attribute__((vector_size(16)));
typedef int32_t i4 __attribute__((vector_size(16)));
inline f4 load4(const float* p) {
  f4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline f4 broadcast(float x) { return f4{x, x, x, x}; }
#if defined(__SSE__)
inline f4 min4(f4 a, f4 b) { return _mm_min_ps(a, b); }
inline f4 max4(f4 a, f4 b) { return _mm_max_ps(a, b); }
inline int mask4(i4 m) { return _mm_movemask_ps((__m128)m); }
#elif defined(__wasm_simd128__)
inline f4 min4(f4 a, f4 b) { return (f4)wasm_f32x4_pmin((v128_t)b, (v128_t)a); }
inline f4 max4(f4 a, f4 b) { return (f4)wasm_f32x4_pmax((v128_t)b, (v128_t)a); }
inline int mask4(i4 m) { return int(wasm_i32x4_bitmask((v128_t)m)); }
#else
inline f4 select4(i4 m, f4 a, f4 b) { return (f4)((m & (i4)a) | (~m & (i4)b)); }
inline f4 min4(f4 a, f4 b) { return select4(a < b, a, b); }
inline f4 max4(f4 a, f4 b) { return select4(a > b, a, b); }
inline int mask4(i4 m) { return (m[0] & 1) | (m[1] & 2) | (m[2] & 4) | (m[3] & 8); }
#endif

// Lanes 0-2 are x, y, z (lane 3 unused), so a grow is one min and one max (SSE / simd128).
struct Box {
  f4 lo = broadcast(std::numeric_limits<float>::infinity());
  f4 hi = broadcast(-std::numeric_limits<float>::infinity());
  void grow(f4 lo_, f4 hi_) {
    lo = min4(lo, lo_);
    hi = max4(hi, hi_);
  }
  float half_area() const {
    if (!(hi[0] >= lo[0])) return 0;
    float dx = hi[0] - lo[0], dy = hi[1] - lo[1], dz = hi[2] - lo[2];
    return dx * dy + dy * dz + dz * dx;
  }
};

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

// A node of the binary tree the 4-wide one is collapsed from.
struct BinaryNode {
  float lo[3], hi[3];
  int first;  // inner: the left child (the right one follows); leaf: the first triangle
  int count;  // 0: inner
};

float half_area(const BinaryNode& b) {
  float dx = b.hi[0] - b.lo[0], dy = b.hi[1] - b.lo[1], dz = b.hi[2] - b.lo[2];
  return dx * dy + dy * dz + dz * dx;
}

// Each triangle's bounding box and its centre (the centroid the SAH bins), lanes x, y, z.
struct TriangleBoxes {
  std::vector<f4> lo, hi, cen;
};

TriangleBoxes bound_triangles(const float* V, const int* F, int nF) {
  TriangleBoxes t{std::vector<f4>(nF), std::vector<f4>(nF), std::vector<f4>(nF)};
  for (int f = 0; f < nF; ++f) {
    f4 p[3];
    for (int k = 0; k < 3; ++k) {
      const float* v = V + 3 * size_t(F[3 * f + k]);
      p[k] = f4{v[0], v[1], v[2], 0.0f};
    }
    t.lo[f] = min4(p[0], min4(p[1], p[2]));
    t.hi[f] = max4(p[0], max4(p[1], p[2]));
    t.cen[f] = broadcast(0.5f) * t.lo[f] + broadcast(0.5f) * t.hi[f];
  }
  return t;
}

// How far node boxes are padded, so that rounding in the slab test never culls a triangle that
// the exact triangle test would hit: 1e-6 of the mesh's extent.
float pad_for_slab_rounding(const TriangleBoxes& t) {
  Box all;
  for (size_t f = 0; f < t.lo.size(); ++f) all.grow(t.lo[f], t.hi[f]);
  float extent = 0;
  for (int i = 0; i < 3; ++i) extent = std::max(extent, all.hi[i] - all.lo[i]);
  return 1e-6f * extent;
}

// The box of the triangles order[begin, end) and the box of their centroids.
void bound_range(const TriangleBoxes& t, const std::vector<int>& order, int begin, int end,
                 Box* box, Box* cbox) {
  for (int k = begin; k < end; ++k) {
    int f = order[k];
    box->grow(t.lo[f], t.hi[f]);
    cbox->grow(t.cen[f], t.cen[f]);
  }
}

int widest_axis(const Box& cbox) {
  int axis = 0;
  for (int i = 1; i < 3; ++i)
    if (cbox.hi[i] - cbox.lo[i] > cbox.hi[axis] - cbox.lo[axis]) axis = i;
  return axis;
}

// The cheapest SAH split of a node: triangles whose centroid falls in bins 0..bin of `axis` go
// left. axis -1: no axis has a split with triangles on both sides.
struct SahSplit {
  int axis = -1, bin = -1;
  float cost = std::numeric_limits<float>::infinity();
  float scale[3];  // bins per unit length on each axis; 0 on a flat one
};

SahSplit find_sah_split(const TriangleBoxes& t, const std::vector<int>& order, int begin, int end,
                        const Box& cbox) {
  SahSplit best;
  // Bin all three axes in one pass.
  Box bins[3][kBins];
  int counts[3][kBins] = {{0}};
  for (int a = 0; a < 3; ++a) {
    const float e = cbox.hi[a] - cbox.lo[a];
    best.scale[a] = e > 0 ? kBins / e : 0;
  }
  for (int k = begin; k < end; ++k) {
    const int f = order[k];
    for (int a = 0; a < 3; ++a) {
      const int bi = bin_of(t.cen[f][a], cbox.lo[a], best.scale[a]);
      ++counts[a][bi];
      bins[a][bi].grow(t.lo[f], t.hi[f]);
    }
  }
  for (int a = 0; a < 3; ++a) {
    if (!(best.scale[a] > 0)) continue;
    float right_area[kBins];
    int right_count[kBins];
    Box acc;
    int cnt = 0;
    for (int i = kBins - 1; i > 0; --i) {
      acc.grow(bins[a][i].lo, bins[a][i].hi);
      cnt += counts[a][i];
      right_area[i] = acc.half_area();
      right_count[i] = cnt;
    }
    acc = Box();
    cnt = 0;
    for (int i = 0; i < kBins - 1; ++i) {
      acc.grow(bins[a][i].lo, bins[a][i].hi);
      cnt += counts[a][i];
      if (cnt == 0 || right_count[i + 1] == 0) continue;
      float cost = acc.half_area() * cnt + right_area[i + 1] * right_count[i + 1];
      if (cost < best.cost) {
        best.cost = cost;
        best.axis = a;
        best.bin = i;
      }
    }
  }
  return best;
}

// SAH: a node of n triangles in `box` stays a leaf when splitting costs more than intersecting
// them all, as long as it is small enough for a leaf.
bool sah_prefers_leaf(const SahSplit& split, const Box& box, int n) {
  const float node_area = box.half_area();
  const float split_cost = node_area > 0 ? 1.0f + split.cost / node_area : float(n);
  return split_cost >= float(n) && n <= kMaxLeaf;
}

// Stable partition of order[begin, end) at the split, through one scratch buffer
// (std::stable_partition allocates per node). Returns where the right side starts, or -1 when
// one side is empty.
int partition_at_split(const TriangleBoxes& t, const SahSplit& split, const Box& cbox,
                       std::vector<int>& order, std::vector<int>& scratch, int begin, int end) {
  const float s = split.scale[split.axis], base = cbox.lo[split.axis];
  int left_end = begin, right_end = 0;
  for (int k = begin; k < end; ++k) {
    const int f = order[k];
    if (bin_of(t.cen[f][split.axis], base, s) <= split.bin) order[left_end++] = f;
    else scratch[right_end++] = f;
  }
  std::copy(scratch.begin(), scratch.begin() + right_end, order.begin() + left_end);
  return left_end == begin || left_end == end ? -1 : left_end;
}

// Median split under a total order (centroid, index): deterministic. Returns where the right
// side starts.
int partition_at_median(const TriangleBoxes& t, int axis, std::vector<int>& order, int begin,
                        int end) {
  std::sort(order.begin() + begin, order.begin() + end, [&](int f, int g) {
    float cf = t.cen[f][axis], cg = t.cen[g][axis];
    return cf < cg || (cf == cg && f < g);
  });
  return begin + (end - begin) / 2;
}

// The binary binned-SAH tree over the triangles; order: the triangles in leaf order.
std::vector<BinaryNode> build_binary_tree(const TriangleBoxes& t, std::vector<int>& order) {
  const int nF = int(t.lo.size());
  order.resize(nF);
  std::iota(order.begin(), order.end(), 0);
  std::vector<int> scratch(nF);
  std::vector<BinaryNode> bin;
  bin.reserve(2 * size_t(nF));
  bin.push_back(BinaryNode{});
  const float pad = pad_for_slab_rounding(t);

  struct Task { int node, begin, end, depth; };
  std::vector<Task> tasks{{0, 0, nF, 0}};
  while (!tasks.empty()) {
    Task task = tasks.back();
    tasks.pop_back();
    const int n = task.end - task.begin;
    Box box, cbox;
    bound_range(t, order, task.begin, task.end, &box, &cbox);
    BinaryNode& node = bin[task.node];
    for (int i = 0; i < 3; ++i) {
      node.lo[i] = box.lo[i] - pad;
      node.hi[i] = box.hi[i] + pad;
    }
    node.first = task.begin;
    node.count = n;
    const int axis = widest_axis(cbox);
    if (n <= 2 || !(cbox.hi[axis] > cbox.lo[axis])) continue;  // leaf: nothing to split

    int mid = -1;
    if (task.depth < kMaxSahDepth) {
      const SahSplit split = find_sah_split(t, order, task.begin, task.end, cbox);
      if (split.axis >= 0) {
        if (sah_prefers_leaf(split, box, n)) continue;
        mid = partition_at_split(t, split, cbox, order, scratch, task.begin, task.end);
      }
    }
    if (mid < 0) mid = partition_at_median(t, axis, order, task.begin, task.end);
    const int left = int(bin.size());
    bin.push_back(BinaryNode{});
    bin.push_back(BinaryNode{});
    bin[task.node].first = left;
    bin[task.node].count = 0;
    tasks.push_back({left + 1, mid, task.end, task.depth + 1});
    tasks.push_back({left, task.begin, mid, task.depth + 1});
  }
  return bin;
}

// The up to four binary nodes that become the children of binary node b in the 4-wide tree: its
// two children, then the largest inner one opened until four slots are used. Returns how many.
int gather_wide_children(const std::vector<BinaryNode>& bin, int b, int cand[4]) {
  int nc = 0;
  if (bin[b].count > 0) {
    cand[nc++] = b;  // a root that is a leaf
    return nc;
  }
  cand[nc++] = bin[b].first;
  cand[nc++] = bin[b].first + 1;
  while (nc < 4) {
    int widest = -1;
    for (int k = 0; k < nc; ++k)
      if (bin[cand[k]].count == 0 && (widest < 0 || half_area(bin[cand[k]]) > half_area(bin[cand[widest]])))
        widest = k;
    if (widest < 0) break;
    const int opened = cand[widest];
    cand[widest] = bin[opened].first;
    cand[nc++] = bin[opened].first + 1;
  }
  return nc;
}

// The binary tree collapsed into 4-wide nodes, the root first.
std::vector<WideNode> collapse_to_wide_nodes(const std::vector<BinaryNode>& bin) {
  std::vector<WideNode> nodes;
  nodes.reserve(bin.size() / 2 + 1);
  nodes.push_back(WideNode{});
  std::vector<std::pair<int, int>> work{{0, 0}};  // (binary node, 4-wide node)
  while (!work.empty()) {
    const auto [b, index] = work.back();
    work.pop_back();
    int cand[4];
    const int nc = gather_wide_children(bin, b, cand);
    WideNode node;
    for (int k = 0; k < 4; ++k) {
      for (int i = 0; i < 3; ++i) {
        node.box[0][i][k] = std::numeric_limits<float>::infinity();
        node.box[1][i][k] = -std::numeric_limits<float>::infinity();
      }
      node.child[k] = 0;
      node.count[k] = -1;
    }
    for (int k = 0; k < nc; ++k) {
      const BinaryNode& c = bin[cand[k]];
      for (int i = 0; i < 3; ++i) {
        node.box[0][i][k] = c.lo[i];
        node.box[1][i][k] = c.hi[i];
      }
      if (c.count > 0) {
        node.child[k] = c.first;
        node.count[k] = c.count;
      } else {
        node.child[k] = int(nodes.size());
        node.count[k] = 0;
        nodes.push_back(WideNode{});
        work.push_back({cand[k], node.child[k]});
      }
    }
    nodes[index] = node;
  }
  return nodes;
}

}  // namespace

Bvh::Bvh(const float* V, int /*nV*/, const int* F, int nF) { build(V, F, nF); }

void Bvh::build(const float* V, const int* F, int nF) {
  std::vector<int> order;
  nodes_ = collapse_to_wide_nodes(build_binary_tree(bound_triangles(V, F, nF), order));
  // The triangles in leaf order, so a leaf's are contiguous.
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

// Walks the children whose boxes the ray enters before t_limit; leaf(ray, first, count,
// &t_limit) tests triangles, may shorten t_limit, and returns true to stop.
template <bool kNearestFirst, class Leaf>
void Bvh::traverse(const float origin[3], const float dir[3], float t_limit, Leaf&& leaf) const {
  const ShearedRay r = make_ray(origin, dir);
  const int sx = r.inv[0] < 0, sy = r.inv[1] < 0, sz = r.inv[2] < 0;
  const f4 ox = broadcast(r.o[0]), oy = broadcast(r.o[1]), oz = broadcast(r.o[2]);
  const f4 ix = broadcast(r.inv[0]), iy = broadcast(r.inv[1]), iz = broadcast(r.inv[2]);
  const f4 zero = broadcast(0.0f);
  struct Entry { int child, count; float t; };
  Entry stack[kStack];
  int top = 0;
  stack[top++] = {0, 0, 0.0f};
  while (top > 0) {
    const Entry e = stack[--top];
    if (e.t > t_limit) continue;
    if (e.count > 0) {
      if (leaf(r, e.child, e.count, &t_limit)) return;
      continue;
    }
    const WideNode& n = nodes_[e.child];
    // Four slab tests at once.
    const f4 x0 = (load4(n.box[sx][0]) - ox) * ix, x1 = (load4(n.box[1 - sx][0]) - ox) * ix;
    const f4 y0 = (load4(n.box[sy][1]) - oy) * iy, y1 = (load4(n.box[1 - sy][1]) - oy) * iy;
    const f4 z0 = (load4(n.box[sz][2]) - oz) * iz, z1 = (load4(n.box[1 - sz][2]) - oz) * iz;
    const f4 lo = max4(max4(x0, y0), max4(z0, zero));
    const f4 hi = min4(min4(min4(x1, y1), z1) * kRobust, broadcast(t_limit));
    const i4 hit = lo <= hi;  // empty slots have inverted boxes and never hit
    const int mask = mask4(hit);
    if (mask == 0) continue;
    float t_near[4];
    std::memcpy(t_near, &lo, sizeof t_near);
    if (!kNearestFirst) {
      for (int i = 0; i < 4; ++i)
        if (mask >> i & 1) stack[top++] = {n.child[i], n.count[i], t_near[i]};
      continue;
    }
    Entry found[4];
    int m = 0;
    for (int i = 0; i < 4; ++i)
      if (mask >> i & 1) found[m++] = {n.child[i], n.count[i], t_near[i]};
    for (int i = 1; i < m; ++i)  // farthest pushed first, so the nearest is popped next
      for (int j = i; j > 0 && found[j].t > found[j - 1].t; --j) std::swap(found[j], found[j - 1]);
    for (int i = 0; i < m; ++i) stack[top++] = found[i];
  }
}

RayHit Bvh::closest_hit(const float origin[3], const float dir[3], float t_max) const {
  RayHit hit;
  traverse<true>(origin, dir, t_max, [&](const ShearedRay& r, int first, int count, float* t_limit) {
    for (int k = first; k < first + count; ++k) {
      float t;
      if (intersect(r, &tri_[9 * size_t(k)], *t_limit, &t)) {
        *t_limit = t;
        hit.t = t;
        hit.face = face_[k];
      }
    }
    return false;
  });
  return hit;
}

bool Bvh::occluded(const float origin[3], const float dir[3], float t_max, int ignore_vertex,
                   const int* hints, int n_hints, int* blocker) const {
  auto incident = [&](int k) {
    const int* tv = &tri_vertex_[3 * size_t(k)];
    return tv[0] == ignore_vertex || tv[1] == ignore_vertex || tv[2] == ignore_vertex;
  };
  bool had_hint = false;
  if (n_hints > 0) {
    const ShearedRay r = make_ray(origin, dir);
    for (int i = 0; i < n_hints; ++i) {
      const int k = hints[i];
      if (k < 0 || k >= int(face_.size()) || incident(k)) continue;
      had_hint = true;
      float t;
      if (intersect(r, &tri_[9 * size_t(k)], t_max, &t)) {
        if (blocker) *blocker = k;
        return true;
      }
    }
  }
  bool blocked = false;
  auto leaf = [&](const ShearedRay& r, int first, int count, float* t_limit) {
    for (int k = first; k < first + count; ++k) {
      if (incident(k)) continue;
      float t;
      if (intersect(r, &tri_[9 * size_t(k)], *t_limit, &t)) {
        if (blocker) *blocker = k;
        return blocked = true;
      }
    }
    return false;
  };
  // Near the rays that were blocked, nearest first: the blocker is usually close to the origin
  // (the wall around the bone) and the nearest one is the best hint for the next ray. Elsewhere
  // the ray is probably free, every box on it must be visited anyway, and sorting only costs.
  if (had_hint) traverse<true>(origin, dir, t_max, leaf);
  else traverse<false>(origin, dir, t_max, leaf);
  return blocked;
}

int Bvh::count_crossings(const float origin[3], const float dir[3]) const {
  int crossings = 0;
  traverse<false>(origin, dir, std::numeric_limits<float>::infinity(),
                  [&](const ShearedRay& r, int first, int count, float* t_limit) {
                    float t;
                    for (int k = first; k < first + count; ++k)
                      crossings += intersect(r, &tri_[9 * size_t(k)], *t_limit, &t);
                    return false;
                  });
  return crossings;
}

SurfacePoint Bvh::closest_point(const float p[3]) const {
  // Boxes and triangle bounds are measured in float and pruned only when clearly farther than
  // the best point so far (kPrune), so float rounding never changes the answer; the triangle
  // distances themselves are exact-as-double.
  constexpr float kPrune = 1.0f - 1e-5f;
  SurfacePoint best;
  best.dist2 = std::numeric_limits<double>::infinity();
  float best2 = std::numeric_limits<float>::infinity();  // best.dist2 rounded up to a float
  const Vec3 q = load_vec3(p);
  const f4 px = broadcast(p[0]), py = broadcast(p[1]), pz = broadcast(p[2]), zero = broadcast(0);
  struct Entry { int child, count; float d2; };
  Entry stack[kStack];
  int top = 0;
  stack[top++] = {0, 0, 0.0f};
  while (top > 0) {
    const Entry e = stack[--top];
    if (e.d2 * kPrune > best2) continue;
    if (e.count > 0) {
      for (int k = e.child; k < e.child + e.count; ++k) {
        const float* t = &tri_[9 * size_t(k)];
        float lower = 0;  // squared distance to the triangle's bounding box
        for (int a = 0; a < 3; ++a) {
          const float lo = std::min(t[a], std::min(t[3 + a], t[6 + a]));
          const float hi = std::max(t[a], std::max(t[3 + a], t[6 + a]));
          const float d = std::max(std::max(lo - p[a], p[a] - hi), 0.0f);
          lower += d * d;
        }
        if (lower * kPrune > best2) continue;
        const Vec3 a = load_vec3(t), b = load_vec3(t + 3), c = load_vec3(t + 6);
        double w[3] = {1, 0, 0};
        closest_on_triangle(q, a, b, c, w);
        const double d2 = squared_norm(q - (a * w[0] + b * w[1] + c * w[2]));
        if (d2 < best.dist2) {
          best.dist2 = d2;
          best.face = face_[k];
          for (int i = 0; i < 3; ++i) best.bary[i] = w[i];
          best2 = std::nextafter(float(d2), std::numeric_limits<float>::infinity());
        }
      }
      continue;
    }
    const WideNode& n = nodes_[e.child];
    const f4 dx = max4(max4(load4(n.box[0][0]) - px, px - load4(n.box[1][0])), zero);
    const f4 dy = max4(max4(load4(n.box[0][1]) - py, py - load4(n.box[1][1])), zero);
    const f4 dz = max4(max4(load4(n.box[0][2]) - pz, pz - load4(n.box[1][2])), zero);
    const f4 d2 = dx * dx + dy * dy + dz * dz;  // empty slots: +inf
    float dist2[4];
    std::memcpy(dist2, &d2, sizeof dist2);
    Entry found[4];
    int m = 0;
    for (int i = 0; i < 4; ++i)
      if (n.count[i] >= 0 && dist2[i] * kPrune <= best2) found[m++] = {n.child[i], n.count[i], dist2[i]};
    for (int i = 1; i < m; ++i)  // farthest pushed first
      for (int j = i; j > 0 && found[j].d2 > found[j - 1].d2; --j) std::swap(found[j], found[j - 1]);
    for (int i = 0; i < m; ++i) stack[top++] = found[i];
  }
  return best;
}

}  // namespace rn
