// Internal: the watertight ray/triangle test (Woop, Benthin and Wald, JCGT 2013) shared by the
// BVH's traversals (bvh.cpp) and the crossing columns (crossing_columns.h), so both count
// exactly the same hits.
#pragma once
#include <cmath>
#include <utility>

namespace rn {

// A ray prepared for the watertight test: sheared so that it runs along +z from the origin.
struct ShearedRay {
  float o[3];
  float inv[3];  // 1 / dir, finite (tiny components replaced) so box slabs never give NaN
  int kx, ky, kz;
  float sx, sy, sz;
};

inline ShearedRay make_ray(const float o[3], const float d[3]) {
  ShearedRay r;
  for (int i = 0; i < 3; ++i) {
    r.o[i] = o[i];
    float di = std::fabs(d[i]) < 1e-30f ? std::copysign(1e-30f, d[i]) : d[i];
    r.inv[i] = 1.0f / di;
  }
  r.kz = 0;
  if (std::fabs(d[1]) > std::fabs(d[r.kz])) r.kz = 1;
  if (std::fabs(d[2]) > std::fabs(d[r.kz])) r.kz = 2;
  r.kx = (r.kz + 1) % 3;
  r.ky = (r.kx + 1) % 3;
  if (d[r.kz] < 0) std::swap(r.kx, r.ky);  // keep the winding
  r.sx = d[r.kx] / d[r.kz];
  r.sy = d[r.ky] / d[r.kz];
  r.sz = 1.0f / d[r.kz];
  return r;
}

// Sign of the origin against the sheared 2D edge p -> q. Products of floats are exact in double,
// so the sign is exact; an origin exactly on the edge's line is moved by (eps, eps^2).
inline int edge_sign(double e, float px, float py, float qx, float qy) {
  if (e > 0) return 1;
  if (e < 0) return -1;
  float dy = qy - py;
  if (dy != 0) return dy > 0 ? -1 : 1;
  float dx = qx - px;
  if (dx != 0) return dx > 0 ? 1 : -1;
  return 0;
}

// Watertight ray/triangle test: true with *t when the ray hits tri (9 floats) at t in
// (0, t_limit).
inline bool intersect(const ShearedRay& r, const float* tri, float t_limit, float* t) {
  const float* a = tri;
  const float* b = tri + 3;
  const float* c = tri + 6;
  const float az = a[r.kz] - r.o[r.kz], bz = b[r.kz] - r.o[r.kz], cz = c[r.kz] - r.o[r.kz];
  const float ax = (a[r.kx] - r.o[r.kx]) - r.sx * az, ay = (a[r.ky] - r.o[r.ky]) - r.sy * az;
  const float bx = (b[r.kx] - r.o[r.kx]) - r.sx * bz, by = (b[r.ky] - r.o[r.ky]) - r.sy * bz;
  const float cx = (c[r.kx] - r.o[r.kx]) - r.sx * cz, cy = (c[r.ky] - r.o[r.ky]) - r.sy * cz;
  const double U = double(cx) * by - double(cy) * bx;
  const double V = double(ax) * cy - double(ay) * cx;
  const double W = double(bx) * ay - double(by) * ax;
  // Quick reject on strict signs, then resolve exact zeros.
  if ((U < 0 || V < 0 || W < 0) && (U > 0 || V > 0 || W > 0)) return false;
  const int su = edge_sign(U, cx, cy, bx, by);
  const int sv = edge_sign(V, ax, ay, cx, cy);
  const int sw = edge_sign(W, bx, by, ax, ay);
  if (su == 0 || su != sv || sv != sw) return false;
  const double det = U + V + W;
  if (det == 0) return false;
  const double T = (U * az + V * bz + W * cz) * double(r.sz);
  const double tt = T / det;
  if (!(tt > 0) || !(tt < t_limit)) return false;
  *t = static_cast<float>(tt);
  return *t > 0;
}

}  // namespace rn
