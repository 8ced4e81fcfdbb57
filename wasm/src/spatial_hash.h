// Points bucketed in a uniform grid of cubic cells of side h, by hashing the integer cell
// coordinates: inserting is O(1) and a query visits only the 27 cells around the query point,
// so welding and radius searches stay linear in the number of points (no O(n^2) pair loop).
// Different cells may share a bucket (hash collision); callers always check the real distance.
#pragma once
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>
#include "vec3.h"

namespace rn {

class SpatialHash {
 public:
  // h > 0: the cell side, normally the search radius. capacity: the largest id + 1.
  SpatialHash(double h, int capacity) : inv_h_(1.0 / h), next_(capacity, -1) {
    head_.reserve(static_cast<size_t>(capacity));
  }

  void insert(int id, const Vec3& p) {
    int64_t c[3];
    cell_of(p, c);
    uint64_t key = hash_cell(c[0], c[1], c[2]);
    auto it = head_.find(key);
    if (it == head_.end()) {
      head_.emplace(key, id);
    } else {
      next_[id] = it->second;
      it->second = id;
    }
  }

  // Calls visit(id) for every inserted point in the 27 cells around p (a superset of the
  // points within h of p); visit returns false to stop early.
  template <class Visit>
  void for_each_near(const Vec3& p, Visit&& visit) const {
    int64_t c[3];
    cell_of(p, c);
    for (int64_t dx = -1; dx <= 1; ++dx)
      for (int64_t dy = -1; dy <= 1; ++dy)
        for (int64_t dz = -1; dz <= 1; ++dz) {
          auto it = head_.find(hash_cell(c[0] + dx, c[1] + dy, c[2] + dz));
          if (it == head_.end()) continue;
          for (int id = it->second; id >= 0; id = next_[id])
            if (!visit(id)) return;
        }
  }

 private:
  void cell_of(const Vec3& p, int64_t c[3]) const {
    const double limit = 4.0e18;  // keep far-away cells representable; collisions are harmless
    for (int i = 0; i < 3; ++i) {
      double q = std::floor(p[i] * inv_h_);
      if (q != q) q = 0;  // 0 x inf: h is tiny and p[i] is 0
      q = q < -limit ? -limit : (q > limit ? limit : q);
      c[i] = static_cast<int64_t>(q);
    }
  }
  static uint64_t hash_cell(int64_t x, int64_t y, int64_t z) {
    uint64_t h = static_cast<uint64_t>(x) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<uint64_t>(y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= static_cast<uint64_t>(z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    return h;
  }

  double inv_h_;
  std::unordered_map<uint64_t, int> head_;  // bucket -> most recently inserted id
  std::vector<int> next_;                   // id -> next id in the same bucket, -1 ends
};

}  // namespace rn
