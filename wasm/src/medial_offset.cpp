// Offset of each joint from the centre of the mesh's cross-section there (rignet_core.h,
// rn_medial_offset), relative to its half-width: a predicted skeleton should run down the middle
// of each limb. A chord through the joint along d has its midpoint at m = c.d, c the centre's
// offset, so antipodal pairs of the fan (ray_fan.h) give c = 2 mean(m d) with no fit to solve;
// the chord's half-length w and the centre's distance h from it give the radius, R^2 = w^2 + h^2
// with h^2 = |c|^2 - m^2: exactly R for a round section wherever the joint is.
// The -d rays negate the fan's directions exactly: its i + n/2 has its angle rounded afresh.
// A joint outside (the rn_inside vote, inside.h) is +inf: its chords would span the gap to the
// mesh, not a section of it.
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "bvh.h"
#include "check.h"
#include "guard.h"
#include "inside.h"
#include "ray_fan.h"
#include "rignet_core.h"
#include "vec3.h"

int rn_medial_offset(const float* V, int nV, const int* F, int nF, const float* J,
                     const int* parents, int nJ, int n_rays, float* offset_out, float* radius_out) {
  return rn::guarded([&]() -> int {
    int s = rn::check_mesh(V, nV, F, nF);
    if (s != RN_OK) return s;
    if ((s = rn::check_skeleton(J, parents, nJ)) != RN_OK) return s;
    if (n_rays < 2 || n_rays > 4096 || n_rays % 2 != 0 || !offset_out || !radius_out)
      return RN_ERR_INVALID_ARGUMENT;
    const rn::Bvh bvh(V, nV, F, nF);
    rn::InsideTest inside(V, nV, F, nF, rn::largest_coordinate(J, size_t(nJ)));
    const rn::RayFan fan(J, parents, nJ);
    const float inf = std::numeric_limits<float>::infinity();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::vector<rn::Vec3> dirs;
    for (int j = 0; j < nJ; ++j) {
      const float* p = J + 3 * size_t(j);
      if (!inside(p)) {
        offset_out[j] = inf;
        radius_out[j] = nan;
        continue;
      }
      fan.directions(j, n_rays, &dirs);
      rn::Vec3 sum_md;
      double sum_w2_m2 = 0;
      int pairs = 0;
      for (int i = 0; i < n_rays / 2; ++i) {
        float plus[3], minus[3];
        rn::store_vec3(dirs[i], plus);
        for (int c = 0; c < 3; ++c) minus[c] = -plus[c];
        const rn::RayHit a = bvh.closest_hit(p, plus, inf);
        if (a.face < 0) continue;
        const rn::RayHit b = bvh.closest_hit(p, minus, inf);
        if (b.face < 0) continue;
        const double m = 0.5 * (double(a.t) - double(b.t)), w = 0.5 * (double(a.t) + double(b.t));
        sum_md = sum_md + dirs[i] * m;
        sum_w2_m2 += w * w - m * m;
        ++pairs;
      }
      if (pairs == 0) {
        offset_out[j] = radius_out[j] = nan;
        continue;
      }
      const double offset = 2 * rn::norm(sum_md * (1.0 / pairs));
      const double r2 = sum_w2_m2 / pairs + offset * offset;
      const double radius = r2 > 0 ? std::sqrt(r2) : 0;
      radius_out[j] = float(radius);
      // radius 0 only when every chord has zero length (a joint on a sheet): no width to scale by.
      offset_out[j] = radius > 0 ? float(offset / radius) : nan;
    }
    return RN_OK;
  });
}
