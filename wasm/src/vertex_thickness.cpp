// Outward vertex normals and the inward thickness at each vertex (rignet_core.h,
// rn_vertex_thickness): extra per-vertex inputs of the joint network. The skeleton lies about
// halfway through the shape, but the network's neighbourhoods (one-ring, geodesic balls of radius
// 0.06) are local: on a thick torso, or a low-poly mesh whose balls hold a vertex or two, it cannot
// see how far the opposite side is. One ray per vertex tells it.
//
// Normals: area-weighted sums of the incident faces' normals, flipped per connected component
// when that component's signed volume is negative (inside-out winding), so they point out of a
// closed surface. Thickness: distance along -normal to the first face not incident to the vertex,
// capped at max_thickness; 0 when the ray leaves the mesh (an open sheet) or the normal is zero.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "bvh.h"
#include "check.h"
#include "guard.h"
#include "rignet_core.h"
#include "vec3.h"

namespace {

// A ray leaving a vertex can graze the vertex's own faces (at t ~ 0, or along a crease): that many
// such hits are stepped over before the ray counts as lost.
constexpr int kMaxIncidentSkips = 8;

bool face_has_vertex(const int* F, int f, int v) {
  return F[3 * f] == v || F[3 * f + 1] == v || F[3 * f + 2] == v;
}

// Distance from V[v] along the unit direction dir to the first face not incident to v, or -1
// when the ray leaves the mesh first.
double ray_past_vertex(const rn::Bvh& bvh, const float* V, const int* F, int v, const float dir[3]) {
  float origin[3] = {V[3 * v], V[3 * v + 1], V[3 * v + 2]};
  const float inf = std::numeric_limits<float>::infinity();
  double travelled = 0;
  for (int k = 0; k <= kMaxIncidentSkips; ++k) {
    const rn::RayHit hit = bvh.closest_hit(origin, dir, inf);
    if (hit.face < 0) return -1;
    if (!face_has_vertex(F, hit.face, v)) return travelled + hit.t;
    travelled += hit.t;  // grazing our own face: step past it and go on
    for (int c = 0; c < 3; ++c) origin[c] += hit.t * dir[c];
  }
  return -1;
}

}  // namespace

extern "C" int rn_vertex_thickness(const float* V, int nV, const int* F, int nF, float max_thickness,
                                   float* normal_out, float* thickness_out) {
  return rn::guarded([&]() -> int {
    int s = rn::check_mesh(V, nV, F, nF);
    if (s != RN_OK) return s;
    if (!std::isfinite(max_thickness)) return RN_ERR_NON_FINITE;
    if (!(max_thickness > 0) || !normal_out || !thickness_out) return RN_ERR_INVALID_ARGUMENT;

    std::vector<int> component(nV);
    int n_components = 0;
    if ((s = rn_connected_components(F, nF, nV, component.data(), &n_components)) != RN_OK) return s;
    std::vector<rn::Vec3> normal(nV, rn::Vec3{0, 0, 0});
    std::vector<double> volume(n_components, 0.0);
    for (int f = 0; f < nF; ++f) {
      const int* t = F + 3 * f;
      const rn::Vec3 a = rn::load_vec3(V + 3 * t[0]), b = rn::load_vec3(V + 3 * t[1]),
                     c = rn::load_vec3(V + 3 * t[2]);
      const rn::Vec3 n = rn::cross(b - a, c - a);  // twice the area, along the face normal
      for (int i = 0; i < 3; ++i) normal[t[i]] = normal[t[i]] + n;
      volume[component[t[0]]] += rn::dot(a, rn::cross(b, c));
    }

    const rn::Bvh bvh(V, nV, F, nF);
    for (int v = 0; v < nV; ++v) {
      rn::Vec3 n = normal[v];
      const double len = rn::norm(n);
      float* out = normal_out + 3 * size_t(v);
      thickness_out[v] = 0.0f;
      if (!(len > 0)) {
        out[0] = out[1] = out[2] = 0.0f;
        continue;
      }
      n = n * ((volume[component[v]] < 0 ? -1.0 : 1.0) / len);
      rn::store_vec3(n, out);
      float dir[3];
      rn::store_vec3(n * -1.0, dir);
      const double t = ray_past_vertex(bvh, V, F, v, dir);
      if (t >= 0) thickness_out[v] = float(std::min(t, double(max_thickness)));
    }
    return RN_OK;
  });
}
