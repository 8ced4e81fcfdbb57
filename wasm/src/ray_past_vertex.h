// Internal: the length of a ray cast from a mesh vertex into the shape, to the first face not
// incident to that vertex. A ray leaving a vertex can graze the vertex's own faces (at t ~ 0, or
// along a crease); those hits are stepped over, up to kMaxIncidentSkips of them. Shared by the
// joint network's surface inputs (vertex_thickness.cpp, cone_thickness.cpp).
#pragma once
#include <algorithm>
#include <limits>

#include "bvh.h"

namespace rn {

constexpr int kMaxIncidentSkips = 8;

inline bool face_has_vertex(const int* F, int f, int v) {
  return F[3 * f] == v || F[3 * f + 1] == v || F[3 * f + 2] == v;
}

// Distance from V[v] along the unit direction dir to the first face not incident to v, or -1
// when the ray leaves the mesh first.
inline double ray_past_vertex(const Bvh& bvh, const float* V, const int* F, int v, const float dir[3]) {
  float origin[3] = {V[3 * v], V[3 * v + 1], V[3 * v + 2]};
  const float inf = std::numeric_limits<float>::infinity();
  double travelled = 0;
  for (int k = 0; k <= kMaxIncidentSkips; ++k) {
    const RayHit hit = bvh.closest_hit(origin, dir, inf);
    if (hit.face < 0) return -1;
    if (!face_has_vertex(F, hit.face, v)) return travelled + hit.t;
    travelled += hit.t;  // grazing our own face: step past it and go on
    for (int c = 0; c < 3; ++c) origin[c] += hit.t * dir[c];
  }
  return -1;
}

}  // namespace rn
