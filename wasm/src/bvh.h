// Internal: a bounding-volume hierarchy over the triangles of one mesh, built once per call and
// queried many times within it (ray casts, visibility, parity counts, closest points).
//
// Build: binned surface-area heuristic (Wald 2007, "On fast construction of SAH-based bounding
// volume hierarchies"), 16 bins on each axis, at most 4 triangles a leaf where SAH allows; past
// depth 64 it falls back to median splits so the depth (and the traversal stack) stays bounded
// whatever the input. Traversal: an explicit stack, nearer child first.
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

class Bvh {
 public:
  // V: #V x 3, F: #F x 3 with indices already checked (check_mesh); nF > 0.
  Bvh(const float* V, int nV, const int* F, int nF);

  // Nearest hit with t in (0, t_max]; dir need not be unit (t is in units of |dir|).
  RayHit closest_hit(const float origin[3], const float dir[3], float t_max) const;
  // True when a face not incident to vertex ignore_vertex (-1: none ignored) is hit with t in
  // (0, t_max). Stops at the first such hit.
  bool occluded(const float origin[3], const float dir[3], float t_max, int ignore_vertex) const;
  // Number of faces the ray crosses at t > 0, each crossing counted once.
  int count_crossings(const float origin[3], const float dir[3]) const;
  // Closest point of the surface to p.
  SurfacePoint closest_point(const float p[3]) const;

 private:
  struct Node {
    float lo[3];
    int first;  // inner: index of the left child (the right one follows); leaf: first triangle
    float hi[3];
    int count;  // 0 for an inner node
  };
  void build(const float* V, const int* F, int nF);

  std::vector<Node> nodes_;
  std::vector<float> tri_;       // 9 floats per triangle (its three vertices), in leaf order
  std::vector<int> face_;        // input face index per triangle, in leaf order
  std::vector<int> tri_vertex_;  // 3 vertex indices per triangle, in leaf order
};

}  // namespace rn
