// Internal: joint ray fans (ray_fan.h).
//
// cos and sin come from our own series, not <cmath>: libm differs between glibc and the
// emscripten libc in the last bit, and the fans must be identical in native and wasm builds.
#include "ray_fan.h"

#include <cmath>

namespace rn {
namespace {

constexpr double kPi = 3.14159265358979323846;

// cos and sin of theta in [0, 2 pi) by Taylor series around pi (|x| <= pi, 30 terms: error
// below 1e-15); only +, *, / so every IEEE platform gives the same bits.
void cos_sin(double theta, double* c, double* s) {
  const double x = theta - kPi;
  double term_c = 1, term_s = x, sum_c = 1, sum_s = x;
  for (int n = 1; n <= 30; ++n) {
    term_c *= -x * x / ((2.0 * n - 1) * (2.0 * n));
    term_s *= -x * x / ((2.0 * n) * (2.0 * n + 1));
    sum_c += term_c;
    sum_s += term_s;
  }
  *c = -sum_c;  // cos(x + pi) = -cos x
  *s = -sum_s;  // sin(x + pi) = -sin x
}

}  // namespace

RayFan::RayFan(const float* J, const int* parents, int nJ)
    : J_(J), parents_(parents), first_child_(nJ, -1) {
  for (int j = 0; j < nJ; ++j) {
    const int p = parents[j];
    if (p >= 0 && first_child_[p] < 0) first_child_[p] = j;
  }
}

Vec3 RayFan::bone_direction(int j) const {
  Vec3 d;
  const int c = first_child_[j];
  if (c >= 0) d = load_vec3(J_ + 3 * c) - load_vec3(J_ + 3 * j);
  else if (parents_[j] >= 0) d = load_vec3(J_ + 3 * j) - load_vec3(J_ + 3 * parents_[j]);
  const double len = norm(d);
  if (!(len > 0)) return {0, 1, 0};
  return d * (1.0 / len);
}

void RayFan::directions(int j, int n, std::vector<Vec3>* out) const {
  const Vec3 d = bone_direction(j);
  // A fixed perpendicular basis (u, w): u from the world axis least aligned with d.
  const double ax = std::fabs(d.x), ay = std::fabs(d.y), az = std::fabs(d.z);
  Vec3 axis = (ax <= ay && ax <= az) ? Vec3{1, 0, 0} : (ay <= az ? Vec3{0, 1, 0} : Vec3{0, 0, 1});
  Vec3 u = cross(d, axis);
  u = u * (1.0 / norm(u));
  const Vec3 w = cross(d, u);
  out->resize(n);
  for (int i = 0; i < n; ++i) {
    double c, s;
    cos_sin(2.0 * kPi * i / n, &c, &s);
    (*out)[i] = u * c + w * s;
  }
}

}  // namespace rn
