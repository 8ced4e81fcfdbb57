// A 3-vector of doubles for the geometry code: float inputs are widened once, computed on in
// double, and narrowed on output, so results do not depend on the order of float roundings.
#pragma once
#include <cmath>

namespace rn {

struct Vec3 {
  double x = 0, y = 0, z = 0;
  double operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
};

inline Vec3 load_vec3(const float* p) { return {p[0], p[1], p[2]}; }
inline void store_vec3(const Vec3& a, float* p) {
  p[0] = static_cast<float>(a.x);
  p[1] = static_cast<float>(a.y);
  p[2] = static_cast<float>(a.z);
}

inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(const Vec3& a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline Vec3 operator*(double s, const Vec3& a) { return a * s; }
inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double squared_norm(const Vec3& a) { return dot(a, a); }
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

// Closest point of segment [a, b] to p (a == b: a itself).
inline Vec3 closest_point_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  Vec3 ab = b - a;
  double len2 = squared_norm(ab);
  if (len2 <= 0) return a;
  double t = dot(p - a, ab) / len2;
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  return a + ab * t;
}

}  // namespace rn
