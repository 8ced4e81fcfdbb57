// Internal: a bounding-volume hierarchy over the triangles of one mesh, built once per call and
// queried many times within it (ray casts, visibility, parity counts, closest points).
//
// Build: binned surface-area heuristic (Wald 2007, "On fast construction of SAH-based bounding
// volume hierarchies"), 16 bins on each axis, leaves of up to 8 triangles where SAH prefers
// them; past depth 64 it falls back to median splits so the depth (and the traversal stack)
// stays bounded whatever the input. The binary tree is then collapsed into a 4-wide one
// (each node holds its four children's boxes side by side, so one node visit tests four boxes
// in a loop the compiler vectorises, SSE natively and simd128 in wasm). Traversal: an explicit
// stack; nearer children first for closest-hit and closest-point queries.
//
// Ray/triangle: the watertight test of Woop, Benthin and Wald (JCGT 2013): the ray is sheared to
// +z, edge functions are evaluated in float, recomputed in double when zero, and a ray exactly
// through an edge or vertex is given to one side by simulation of simplicity (the origin is
// moved by (eps, eps^2) in the sheared plane). So a ray through a shared edge hits exactly one
// of its two triangles: crossing counts (inside tests) are not doubled and nothing leaks through.
#pragma once
#include <cstdint>
#include <vector>

namespace rn {

struct RayHit {
  float t = 0;    // along the direction, in units of |dir|
  int face = -1;  // input face index, -1: no hit
};

struct SurfacePoint {
  int face = -1;         // input face index
  double bary[3] = {0};  // weights of the face's three vertices (sum 1)
  double dist2 = 0;      // squared distance from the query point
};

// A node of the 4-wide tree: its four children's boxes side by side.
struct WideNode {
  float box[2][3][4];  // [lo, hi][axis][child slot]
  int child[4];        // inner child: its node index; leaf child: its first triangle
  int count[4];        // 0: inner child; > 0: leaf of that many triangles; -1: empty slot
};

class Bvh {
 public:
  // V: #V x 3, F: #F x 3 with indices already checked (check_mesh); nF > 0.
  Bvh(const float* V, int nV, const int* F, int nF);

  // Nearest hit with t in (0, t_max]; dir need not be unit (t is in units of |dir|).
  RayHit closest_hit(const float origin[3], const float dir[3], float t_max) const;
  // True when a face not incident to vertex ignore_vertex (-1: none ignored) is hit with t in
  // (0, t_max). Stops at the first such hit. hints: n_hints triangles (ids as returned in
  // *blocker; -1 entries skipped) to try before traversing; blocker (may be null): out, the
  // triangle that blocked the ray (unchanged when none did). Coherent rays (one joint to
  // neighbouring vertices) are mostly blocked by the same few faces, so passing recent blockers
  // back skips most traversals; the answer never depends on the hints.
  bool occluded(const float origin[3], const float dir[3], float t_max, int ignore_vertex,
                const int* hints = nullptr, int n_hints = 0, int* blocker = nullptr) const;
  // Number of faces the ray crosses at t > 0, each crossing counted once.
  int count_crossings(const float origin[3], const float dir[3]) const;
  // Closest point of the surface to p.
  SurfacePoint closest_point(const float p[3]) const;

 private:
  void build(const float* V, const int* F, int nF);
  template <bool kNearestFirst, class Leaf>
  void traverse(const float origin[3], const float dir[3], float t_limit, Leaf&& leaf) const;

  std::vector<WideNode> nodes_;  // nodes_[0] is the root
  std::vector<float> tri_;       // 9 floats per triangle (its three vertices), in leaf order
  std::vector<int> face_;        // input face index per triangle, in leaf order
  std::vector<int> tri_vertex_;  // 3 vertex indices per triangle, in leaf order
};

}  // namespace rn
