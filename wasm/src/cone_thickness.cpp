// The cone of rays behind each vertex (rignet_core.h, rn_cone_thickness): an optional input of
// the joint network beside rn_vertex_thickness. One ray along -normal says how far the far side
// is; a cone of rays sees the middle of the shape as the mean of their midpoints (the offset the
// network otherwise has to form as normal x thickness), and their mean length is the shape
// diameter function (Shapira et al. 2008). Measured level with the one ray alone (two seeds,
// docs/TRAINING.md §6 session 9): the shipped network does not take it.
//
// Rays: the axis -n, then n_rays - 1 evenly around it at half_angle degrees, in a frame built from
// the axis alone (so the same normal gives the same rays). Each runs to the first face not
// incident to the vertex (ray_past_vertex.h), its length capped at max_thickness; rays that leave
// the mesh are left out of both means.
#include <algorithm>
#include <cmath>

#include "bvh.h"
#include "check.h"
#include "guard.h"
#include "ray_past_vertex.h"
#include "rignet_core.h"
#include "vec3.h"

namespace {

constexpr int kMaxRays = 64;
constexpr double kPi = 3.14159265358979323846;

// Two unit vectors completing the unit axis a to an orthonormal frame: u from the coordinate
// axis least aligned with a.
void frame(const rn::Vec3& a, rn::Vec3* u, rn::Vec3* w) {
  const double ax = std::fabs(a.x), ay = std::fabs(a.y), az = std::fabs(a.z);
  const rn::Vec3 e = ax <= ay && ax <= az ? rn::Vec3{1, 0, 0} : ay <= az ? rn::Vec3{0, 1, 0} : rn::Vec3{0, 0, 1};
  rn::Vec3 p = rn::cross(a, e);
  *u = p * (1.0 / rn::norm(p));
  *w = rn::cross(a, *u);
}

}  // namespace

extern "C" int rn_cone_thickness(const float* V, int nV, const int* F, int nF, const float* normals,
                                 float max_thickness, int n_rays, float half_angle, float* out) {
  return rn::guarded([&]() -> int {
    int s = rn::check_mesh(V, nV, F, nF);
    if (s != RN_OK) return s;
    if (!normals || !out || n_rays < 1 || n_rays > kMaxRays) return RN_ERR_INVALID_ARGUMENT;
    if ((s = rn::check_points(normals, nV)) != RN_OK) return s;
    if (!std::isfinite(max_thickness) || !std::isfinite(half_angle)) return RN_ERR_NON_FINITE;
    if (!(max_thickness > 0) || !(half_angle >= 0) || !(half_angle < 90)) return RN_ERR_INVALID_ARGUMENT;

    const double c = std::cos(half_angle * kPi / 180), sn = std::sin(half_angle * kPi / 180);
    const rn::Bvh bvh(V, nV, F, nF);
    for (int v = 0; v < nV; ++v) {
      float* o = out + 4 * size_t(v);
      o[0] = o[1] = o[2] = o[3] = 0.0f;
      const rn::Vec3 n = rn::load_vec3(normals + 3 * size_t(v));
      const double len = rn::norm(n);
      if (!(len > 0)) continue;
      const rn::Vec3 a = n * (-1.0 / len);
      rn::Vec3 u, w;
      frame(a, &u, &w);
      rn::Vec3 offset{0, 0, 0};
      double length = 0;
      int hits = 0;
      for (int r = 0; r < n_rays; ++r) {
        const double phi = r == 0 ? 0 : 2 * kPi * (r - 1) / (n_rays - 1);
        const rn::Vec3 d = r == 0 ? a : c * a + sn * (std::cos(phi) * u + std::sin(phi) * w);
        float dir[3];
        rn::store_vec3(d, dir);
        const double t = rn::ray_past_vertex(bvh, V, F, v, dir);
        if (t < 0) continue;
        const double capped = std::min(t, double(max_thickness));
        offset = offset + d * (capped / 2);
        length += capped;
        ++hits;
      }
      if (hits == 0) continue;
      rn::store_vec3(offset * (1.0 / hits), o);
      o[3] = float(length / hits);
    }
    return RN_OK;
  });
}
