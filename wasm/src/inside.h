// Internal: the inside/outside test of rn_inside, for the other functions that need it.
#pragma once
#include <cstdint>
#include <vector>

#include "bvh.h"

namespace rn {

// True when p is inside the surface: majority of the crossing parities along three fixed
// directions (inside.cpp).
bool point_inside(const Bvh& bvh, const float p[3]);

// point_inside for many points of one mesh, with the same answers, faster where the mesh is
// closed (every edge shared by an even number of faces, none with a repeated vertex): then each
// ray's parity is the same for every point of a connected region that no face comes near, so a
// grid over the mesh's box marks the cells within a margin of some face's bounding box as
// crossed, labels the face-connected components of the other cells, and answers every point in
// a component with the exact test of the first point asked there (inside.cpp gives the
// argument). Points in crossed cells, outside the grid, or on an open mesh take the exact test.
class InsideTest {
 public:
  // V, F: the mesh bvh was built from (already checked).
  InsideTest(const Bvh& bvh, const float* V, int nV, const int* F, int nF);
  bool operator()(const float p[3]);
  bool has_grid() const { return !label_.empty(); }
  int exact_tests() const { return exact_tests_; }  // points that took point_inside so far

 private:
  const Bvh& bvh_;
  float lo_[3] = {0, 0, 0}, inv_h_ = 0;
  int n_[3] = {0, 0, 0};
  std::vector<int> label_;       // per cell: its component, -1 when crossed
  std::vector<int8_t> answer_;   // per component: -1 not asked yet, else the exact answer
  int exact_tests_ = 0;
  bool exact(const float p[3]) {
    ++exact_tests_;
    return point_inside(bvh_, p);
  }
};

}  // namespace rn
