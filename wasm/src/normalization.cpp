// RigNet's normalisation (rignet_core.h, rn_normalization and its application and inverse):
// scale by 1 / longest bounding-box side, centre x and z, put the lowest y at 0. The network's
// constants (geodesic radius 0.06, bandwidth 0.04, attention radius 0.02) assume this frame.
// transform = {s, cx, ymin, cz}; p' = ((x - cx) s, (y - ymin) s, (z - cz) s).
#include <algorithm>
#include <cmath>

#include "check.h"
#include "guard.h"
#include "rignet_core.h"

namespace {

int check_transform(const float* transform) {
  if (!transform) return RN_ERR_INVALID_ARGUMENT;
  for (int i = 0; i < 4; ++i)
    if (!std::isfinite(transform[i])) return RN_ERR_NON_FINITE;
  if (!(transform[0] > 0)) return RN_ERR_INVALID_ARGUMENT;
  return RN_OK;
}

int check_io(const float* P, int nP, float* P_out) {
  if (nP < 0 || (nP > 0 && (!P || !P_out))) return RN_ERR_INVALID_ARGUMENT;
  return rn::check_points(P, nP);
}

}  // namespace

int rn_normalization(const float* V, int nV, float* transform_out) {
  return rn::guarded([&]() -> int {
    if (!transform_out) return RN_ERR_INVALID_ARGUMENT;
    float box[6];
    int s = rn_bounding_box(V, nV, box);
    if (s != RN_OK) return s;
    double longest = 0;
    for (int i = 0; i < 3; ++i) longest = std::max(longest, double(box[3 + i]) - box[i]);
    if (!(longest > 0) || !std::isfinite(longest)) return RN_ERR_DEGENERATE_MESH;
    transform_out[0] = static_cast<float>(1.0 / longest);
    transform_out[1] = static_cast<float>(0.5 * (double(box[0]) + box[3]));
    transform_out[2] = box[1];
    transform_out[3] = static_cast<float>(0.5 * (double(box[2]) + box[5]));
    if (!(transform_out[0] > 0) || !std::isfinite(transform_out[0])) return RN_ERR_DEGENERATE_MESH;
    return RN_OK;
  });
}

int rn_apply_normalization(const float* P, int nP, const float* transform, float* P_out) {
  return rn::guarded([&]() -> int {
    int s = check_transform(transform);
    if (s == RN_OK) s = check_io(P, nP, P_out);
    if (s != RN_OK) return s;
    const double scale = transform[0];
    const double origin[3] = {transform[1], transform[2], transform[3]};
    for (long i = 0; i < 3L * nP; ++i)
      P_out[i] = static_cast<float>((double(P[i]) - origin[i % 3]) * scale);
    return RN_OK;
  });
}

int rn_apply_denormalization(const float* P, int nP, const float* transform, float* P_out) {
  return rn::guarded([&]() -> int {
    int s = check_transform(transform);
    if (s == RN_OK) s = check_io(P, nP, P_out);
    if (s != RN_OK) return s;
    const double scale = transform[0];
    const double origin[3] = {transform[1], transform[2], transform[3]};
    for (long i = 0; i < 3L * nP; ++i)
      P_out[i] = static_cast<float>(double(P[i]) / scale + origin[i % 3]);
    return RN_OK;
  });
}
