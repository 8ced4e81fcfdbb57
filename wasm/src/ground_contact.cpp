// How the surface would rest on the ground with each axis direction as "down"
// (rignet_core.h, rn_ground_contact): the flat contact area and the footprint of the lowest slab,
// the height, and where the surface area sits. The app compares the four directions across the
// symmetry plane x to tell an upright character (flat, wide soles at the bottom, y tallest) from
// one upside down or lying on its back or front, which the mirror-symmetry errors cannot see.
#include <algorithm>
#include <cmath>

#include "check.h"
#include "guard.h"
#include "rignet_core.h"
#include "vec3.h"

namespace {
// A face counts as contact when its normal is within acos(0.9) = 25.8 degrees of the direction.
constexpr double kFlatCos = 0.9;
}  // namespace

int rn_ground_contact(const float* V, int nV, const int* F, int nF, float slab, float* measures_out) {
  return rn::guarded([&]() -> int {
    int s = rn::check_mesh(V, nV, F, nF);
    if (s != RN_OK) return s;
    if (!measures_out) return RN_ERR_INVALID_ARGUMENT;
    if (!std::isfinite(slab)) return RN_ERR_NON_FINITE;
    if (!(slab >= 0 && slab <= 1)) return RN_ERR_INVALID_ARGUMENT;
    float box[6];
    if ((s = rn_bounding_box(V, nV, box)) != RN_OK) return s;
    const rn::Vec3 lo = rn::load_vec3(box), hi = rn::load_vec3(box + 3);
    const double L = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    if (!(L > 0) || !std::isfinite(L)) return RN_ERR_DEGENERATE_MESH;
    const double band = double(slab) * L;

    // Face areas, unit normals and area-weighted centroid (direction-independent).
    double total = 0;
    rn::Vec3 moment{0, 0, 0};
    for (int f = 0; f < nF; ++f) {
      const rn::Vec3 a = rn::load_vec3(V + 3 * size_t(F[3 * f])), b = rn::load_vec3(V + 3 * size_t(F[3 * f + 1])),
                     c = rn::load_vec3(V + 3 * size_t(F[3 * f + 2]));
      const double area = 0.5 * rn::norm(rn::cross(b - a, c - a));
      total += area;
      moment = moment + (a + b + c) * (area / 3.0);
    }
    if (!(total > 0) || !std::isfinite(total)) return RN_ERR_DEGENERATE_MESH;
    const rn::Vec3 centroid = moment * (1.0 / total);

    for (int d = 0; d < 6; ++d) {
      const int axis = d / 2;
      const double sign = d % 2 ? 1.0 : -1.0;  // -x, +x, -y, +y, -z, +z
      // Height above the ground when d points down: 0 at the lowest point, growing upwards.
      const double bottom = sign > 0 ? hi[axis] : lo[axis];
      auto height = [&](double coord) { return sign > 0 ? bottom - coord : coord - bottom; };
      const double extent = hi[axis] - lo[axis];
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;

      double contact = 0;
      for (int f = 0; f < nF; ++f) {
        const rn::Vec3 a = rn::load_vec3(V + 3 * size_t(F[3 * f])), b = rn::load_vec3(V + 3 * size_t(F[3 * f + 1])),
                       c = rn::load_vec3(V + 3 * size_t(F[3 * f + 2]));
        if (std::max({height(a[axis]), height(b[axis]), height(c[axis])}) > band) continue;
        const rn::Vec3 n = rn::cross(b - a, c - a);
        const double len = rn::norm(n);
        if (!(len > 0)) continue;
        if (std::fabs(n[axis]) >= kFlatCos * len) contact += 0.5 * len;
      }

      double umin = INFINITY, umax = -INFINITY, wmin = INFINITY, wmax = -INFINITY;
      for (int v = 0; v < nV; ++v) {
        const float* p = V + 3 * size_t(v);
        if (height(p[axis]) > band) continue;
        umin = std::min(umin, double(p[u]));
        umax = std::max(umax, double(p[u]));
        wmin = std::min(wmin, double(p[w]));
        wmax = std::max(wmax, double(p[w]));
      }

      float* out = measures_out + 4 * d;
      out[0] = float(contact / (L * L));
      out[1] = float((umax - umin) * (wmax - wmin) / (L * L));  // the lowest vertex is always in
      out[2] = float(extent / L);
      out[3] = extent > 0 ? float(height(centroid[axis]) / extent) : 0.f;
    }
    return RN_OK;
  });
}
