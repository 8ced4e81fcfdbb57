// Internal: the inside/outside test of rn_inside, for the other functions that need it.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "bvh.h"
#include "crossing_columns.h"

namespace rn {

// True when p is inside the surface: majority of the crossing parities along three fixed
// directions (inside.cpp).
bool point_inside(const Bvh& bvh, const float p[3]);

// The largest |coordinate| of n points: the reach an InsideTest is built for.
inline float largest_coordinate(const float* P, size_t n) {
  float big = 0;
  for (size_t i = 0; i < 3 * n; ++i) big = std::max(big, std::fabs(P[i]));
  return big;
}

// point_inside for many points of one mesh, with the same answers, faster where the mesh is
// closed (every edge shared by an even number of faces, none with a repeated vertex): then each
// ray's parity is the same for every point of a connected region that no face comes near, so a
// grid over the mesh's box marks the cells within a margin of some face's bounding box as
// crossed, labels the face-connected components of the other cells, and answers every point in
// a component with the exact test of the first point asked there (inside.cpp gives the
// argument). Points in crossed cells, outside the grid, or on an open mesh take the exact test,
// whose rays count their crossings in crossing columns (built for a direction on its first use)
// rather than the BVH: the same counts, several times faster.
class InsideTest {
 public:
  // V, F: the mesh (already checked), kept by pointer; reach: the largest |coordinate| of the
  // points that will be asked (any point is answered; within it, fastest).
  InsideTest(const float* V, int nV, const int* F, int nF, float reach);
  bool operator()(const float p[3]);
  bool has_grid() const { return !label_.empty(); }
  int exact_tests() const { return exact_tests_; }  // points that took the exact test so far

 private:
  const float* V_;
  const int* F_;
  int nV_, nF_;
  float reach_;
  std::unique_ptr<CrossingColumns> columns_[3];  // per direction, built when first needed
  float lo_[3] = {0, 0, 0}, inv_h_ = 0;
  int n_[3] = {0, 0, 0};
  std::vector<int> label_;       // per cell: its component, -1 when crossed
  std::vector<int8_t> answer_;   // per component: -1 not asked yet, else the exact answer
  int exact_tests_ = 0;
  bool exact(const float p[3]);
  int crossings(int direction, const float p[3]);
};

}  // namespace rn
