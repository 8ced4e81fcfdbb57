// A uniform grid over 3D points for fixed-radius neighbour queries, hashed so that only occupied
// cells cost memory. Deterministic on every platform: our own hash, cells numbered in order of
// first use, the points of a cell kept in input order, neighbour cells visited in a fixed order.
// Internal to the mean-shift step.
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>

namespace rn {

struct CellKey {
  int64_t x, y, z;
  bool operator==(const CellKey& o) const { return x == o.x && y == o.y && z == o.z; }
};

// Cell key -> dense id (0, 1, ... in order of first insertion); open addressing, linear probing.
class CellIndex {
 public:
  explicit CellIndex(size_t expected = 16) {
    size_t cap = 16;
    while (cap < 2 * expected) cap *= 2;
    table_.assign(cap, -1);
  }
  int size() const { return static_cast<int>(keys_.size()); }
  int find(const CellKey& k) const {
    for (size_t i = slot(k);; i = (i + 1) & (table_.size() - 1)) {
      int id = table_[i];
      if (id < 0) return -1;
      if (keys_[id] == k) return id;
    }
  }
  int insert(const CellKey& k) {
    if (2 * (keys_.size() + 1) > table_.size()) grow();
    for (size_t i = slot(k);; i = (i + 1) & (table_.size() - 1)) {
      int id = table_[i];
      if (id < 0) {
        table_[i] = static_cast<int>(keys_.size());
        keys_.push_back(k);
        return table_[i];
      }
      if (keys_[id] == k) return id;
    }
  }

 private:
  static uint64_t mix(uint64_t z) {  // splitmix64 finaliser
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  size_t slot(const CellKey& k) const {
    uint64_t h = mix(static_cast<uint64_t>(k.x) + 0x9E3779B97F4A7C15ull);
    h = mix(h ^ static_cast<uint64_t>(k.y));
    h = mix(h ^ static_cast<uint64_t>(k.z));
    return static_cast<size_t>(h & (table_.size() - 1));
  }
  void grow() {
    std::vector<int> old;
    old.swap(table_);
    table_.assign(old.size() * 2, -1);
    for (int id = 0; id < size(); ++id)
      for (size_t i = slot(keys_[id]);; i = (i + 1) & (table_.size() - 1))
        if (table_[i] < 0) {
          table_[i] = id;
          break;
        }
  }
  std::vector<CellKey> keys_;
  std::vector<int> table_;
};

// The cell of a point for cells of size `cell` from `origin`. Indices are clamped to +-2^52, which
// keeps them exact and, being monotone, keeps "within one cell" queries correct.
inline CellKey cell_of(const double* p, const double* origin, double cell) {
  auto index = [&](int c) {
    double t = std::floor((p[c] - origin[c]) / cell);
    const double lim = 4503599627370496.0;  // 2^52
    t = t < -lim ? -lim : (t > lim ? lim : t);
    return static_cast<int64_t>(t);
  };
  return {index(0), index(1), index(2)};
}

// Points P (#n x 3, double) bucketed into cells of size `cell`; around() finds the points within
// reach x cell of a query.
struct CellGrid {
  double origin[3] = {0, 0, 0};
  double cell = 1;
  CellIndex index;
  std::vector<int> start;  // #cells + 1
  std::vector<int> items;  // point indices, cell by cell, input order within a cell

  CellGrid(const double* P, int n, const double* origin_, double cell_) : cell(cell_), index(n) {
    for (int c = 0; c < 3; ++c) origin[c] = origin_[c];
    std::vector<int> id(n);
    for (int i = 0; i < n; ++i) id[i] = index.insert(cell_of(P + 3 * i, origin, cell));
    start.assign(index.size() + 1, 0);
    for (int i = 0; i < n; ++i) ++start[id[i] + 1];
    for (int c = 0; c < index.size(); ++c) start[c + 1] += start[c];
    items.resize(n);
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int i = 0; i < n; ++i) items[fill[id[i]]++] = i;
  }

  // Calls visit(i) for every point in the (2 reach + 1)^3 cells around q's: a superset of the
  // points within reach x cell of q.
  template <class Visit>
  void around(const double* q, int reach, Visit&& visit) const {
    const CellKey k = cell_of(q, origin, cell);
    for (int64_t dz = -reach; dz <= reach; ++dz)
      for (int64_t dy = -reach; dy <= reach; ++dy)
        for (int64_t dx = -reach; dx <= reach; ++dx) {
          const int c = index.find({k.x + dx, k.y + dy, k.z + dz});
          if (c < 0) continue;
          for (int t = start[c]; t < start[c + 1]; ++t) visit(items[t]);
        }
  }
};

}  // namespace rn
