// First hit of each ray against the surface (rignet_core.h, rn_ray_cast), through the BVH and
// the watertight triangle test (bvh.h). Used by the attention supervision, the local shape
// diameter and the web app's picking.
#include <cmath>
#include <limits>

#include "bvh.h"
#include "check.h"
#include "guard.h"
#include "rignet_core.h"
#include "vec3.h"

int rn_ray_cast(const float* V, int nV, const int* F, int nF, const float* origins,
                const float* dirs, int nR, float* t_out, int* face_out) {
  return rn::guarded([&]() -> int {
    int s = rn::check_mesh(V, nV, F, nF);
    if (s != RN_OK) return s;
    if (nR < 0 || (nR > 0 && (!origins || !dirs || !t_out || !face_out)))
      return RN_ERR_INVALID_ARGUMENT;
    if ((s = rn::check_points(origins, nR)) != RN_OK) return s;
    if ((s = rn::check_points(dirs, nR)) != RN_OK) return s;
    for (int r = 0; r < nR; ++r)
      if (!(rn::norm(rn::load_vec3(dirs + 3 * size_t(r))) > 0)) return RN_ERR_INVALID_ARGUMENT;
    const rn::Bvh bvh(V, nV, F, nF);
    const float inf = std::numeric_limits<float>::infinity();
    for (int r = 0; r < nR; ++r) {
      const rn::Vec3 d = rn::load_vec3(dirs + 3 * size_t(r));
      float unit[3];
      rn::store_vec3(d * (1.0 / rn::norm(d)), unit);
      const rn::RayHit hit = bvh.closest_hit(origins + 3 * size_t(r), unit, inf);
      t_out[r] = hit.face >= 0 ? hit.t : inf;
      face_out[r] = hit.face;
    }
    return RN_OK;
  });
}
