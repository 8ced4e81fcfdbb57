// Volumetric geodesic distance from every vertex to every bone (rignet_core.h,
// rn_volumetric_geodesic), RigNet section 6 and its reference code: an approximation of the
// shortest path from the bone to the vertex through the inside of the shape.
//
// For bone b (the segments from joint j to its children; a leaf: the joint's point) and vertex v,
// p = closest point of b and d = |v - p|.
// 1. v is visible from b when the segment p -> v meets no face before v. Faces incident to v are
//    ignored and the segment stops 1e-5 d short of v, so v's own neighbourhood never hides it.
// 2. Visible vertices farther than 1.3 x the 15th percentile of the visible distances (numpy's
//    linear interpolation) become invisible: a vertex seen from far through the body cavity is
//    not reached through the volume.
// 3. A visible v has D = d. An invisible v takes its nearest visible vertex u by surface geodesic
//    (edge paths): D = geo(v, u) + D(u); a vertex whose component has no visible vertex gets
//    8 + d (RigNet's value for unreachable pairs); when no vertex at all is visible, D = d (as the
//    reference does).
//
// Speed: the reference casts each ray through trimesh and builds an all-pairs geodesic matrix
// (minutes per model). Here the visibility rays go through one BVH (bvh.h) with any-hit
// queries, and step 3 is one multi-source Dijkstra per bone seeded at the visible vertices that
// tracks each vertex's source: O(#J (#V log #V)) time and O(#V) memory besides the output.
#include <algorithm>
#include <cmath>
#include <vector>

#include "bones.h"
#include "bvh.h"
#include "check.h"
#include "guard.h"
#include "mesh_graph.h"
#include "rignet_core.h"
#include "vec3.h"

namespace {

using rn::Vec3;

constexpr double kStopShort = 1e-5;      // relative to d
constexpr double kPercentile = 0.15;
constexpr double kFarFactor = 1.3;
constexpr double kUnreachable = 8.0;
constexpr int kMaxHints = 8;             // blocker hints tried before a BVH traversal

// numpy.percentile(values, 100 q) with linear interpolation; values is reordered.
double percentile(std::vector<double>& values, double q) {
  const size_t n = values.size();
  const double h = q * double(n - 1);
  const size_t lo = size_t(std::floor(h));
  std::nth_element(values.begin(), values.begin() + lo, values.end());
  const double a = values[lo];
  if (lo + 1 >= n) return a;
  const double b = *std::min_element(values.begin() + lo + 1, values.end());
  return a + (h - double(lo)) * (b - a);
}

}  // namespace

int rn_volumetric_geodesic(const float* V, int nV, const int* F, int nF, const float* J,
                           const int* parents, int nJ, float* dist_out) {
  return rn::guarded([&]() -> int {
    int s = rn::check_mesh(V, nV, F, nF);
    if (s != RN_OK) return s;
    if ((s = rn::check_skeleton(J, parents, nJ)) != RN_OK) return s;
    if (!dist_out) return RN_ERR_INVALID_ARGUMENT;

    const rn::Bvh bvh(V, nV, F, nF);
    const rn::MeshGraph graph = rn::build_mesh_graph(V, nV, F, nF, /*bridge_components=*/true);
    rn::Dijkstra dijkstra(graph);

    const rn::Bones bones(J, parents, nJ);

    std::vector<double> bone_dist(nV);
    std::vector<int> blocker_of(nV);  // per bone: the face that hid each vertex, -1 if none
    std::vector<uint8_t> visible(nV);
    std::vector<double> visible_dist;
    std::vector<int> seeds;
    visible_dist.reserve(nV);
    seeds.reserve(nV);

    for (int j = 0; j < nJ; ++j) {
      // 1. Closest bone point and visibility of every vertex.
      visible_dist.clear();
      std::fill(blocker_of.begin(), blocker_of.end(), -1);
      int last_blocker = -1;
      for (int v = 0; v < nV; ++v) {
        const Vec3 q = rn::load_vec3(V + 3 * size_t(v));
        const Vec3 p = bones.closest_point(j, q);
        const double d = std::sqrt(rn::squared_norm(q - p));
        bone_dist[v] = d;
        bool seen = true;
        if (d > 0) {
          float origin[3], dir[3];
          rn::store_vec3(p, origin);
          rn::store_vec3(q - p, dir);
          // Hints: the faces that hid the previous vertex and v's already-visited neighbours.
          int hints[kMaxHints];
          int n_hints = 0;
          hints[n_hints++] = last_blocker;
          for (int e = graph.offset[v]; e < graph.offset[v + 1] && n_hints < kMaxHints; ++e) {
            const int u = graph.nbr[e];
            const int b = u < v ? blocker_of[u] : -1;
            if (b >= 0 && b != hints[n_hints - 1]) hints[n_hints++] = b;
          }
          int blocker = -1;
          seen = !bvh.occluded(origin, dir, float(1.0 - kStopShort), v, hints, n_hints, &blocker);
          blocker_of[v] = blocker;
          if (blocker >= 0) last_blocker = blocker;
        }
        visible[v] = seen;
        if (seen) visible_dist.push_back(d);
      }
      float* column = dist_out + j;
      if (visible_dist.empty()) {  // the reference: plain distance to the bone
        for (int v = 0; v < nV; ++v) column[size_t(v) * nJ] = float(bone_dist[v]);
        continue;
      }
      // 2. Too far to be reached through the volume.
      const double far = kFarFactor * percentile(visible_dist, kPercentile);
      seeds.clear();
      for (int v = 0; v < nV; ++v) {
        if (visible[v] && bone_dist[v] > far) visible[v] = 0;
        if (visible[v]) seeds.push_back(v);
      }
      // 3. Hidden vertices: nearest visible vertex along the surface.
      dijkstra.run(seeds.data(), nullptr, int(seeds.size()), rn::Dijkstra::kInfinity);
      for (int v = 0; v < nV; ++v) {
        double D;
        if (visible[v]) {
          D = bone_dist[v];
        } else {
          const int src = dijkstra.source(v);
          D = src >= 0 ? dijkstra.distance(v) + bone_dist[seeds[src]] : kUnreachable + bone_dist[v];
        }
        column[size_t(v) * nJ] = float(D);
      }
    }
    return RN_OK;
  });
}
