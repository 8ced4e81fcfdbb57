// Internal: crossing counts of rays in one fixed direction from many origins, for the parity
// votes of the inside test (inside.cpp). The triangles are binned by their projection along the
// direction (the watertight test's shear) into a 2D grid of columns, so a ray tests only the
// triangles of its own column instead of traversing the BVH: about ten triangles, where a
// traversal visits dozens of boxes on the way through the whole mesh.
//
// count(o) equals Bvh::count_crossings(o, dir): a ray can hit a triangle only when its sheared
// origin lies in the triangle's sheared projection as the test computes it, which is within a
// few float roundings of the exact projection; each column holds every triangle whose exact
// projected box, padded by far more than those roundings, meets it, and the same
// ray_triangle.h test decides each candidate.
#pragma once
#include <vector>

namespace rn {

class CrossingColumns {
 public:
  // V: #V x 3, F: #F x 3, already checked (check_mesh), kept by pointer; dir: the rays'
  // direction; reach: the largest |coordinate| of the origins that will be asked (an origin
  // beyond it and the vertices is still answered, by testing every triangle).
  CrossingColumns(const float* V, int nV, const int* F, int nF, const float dir[3], float reach);
  // Faces crossed at t > 0 by the ray from origin along dir, each counted once.
  int count(const float origin[3]) const;

 private:
  void project(const float v[3], double p[2]) const;
  int column_index(double x, int axis) const;
  const float* V_;
  const int* F_;
  int nF_;
  float dir_[3];
  int kx_ = 0, ky_ = 1, kz_ = 2;
  double sx_ = 0, sy_ = 0;
  float reach_ = 0;              // origins with every |coordinate| <= reach_ use the columns
  double lo_[2] = {0, 0}, hi_[2] = {0, 0}, inv_h_ = 0;
  int n_[2] = {0, 0};
  std::vector<int> start_;       // CSR: column c holds entries start_[c] .. start_[c + 1]
  std::vector<float> tri_;       // 9 floats per entry: the triangle's vertices, column by column
};

}  // namespace rn
