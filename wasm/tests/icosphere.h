// Unit icospheres for the tests: a regular icosahedron split `levels` times (each triangle into
// four, new vertices pushed onto the sphere). 10 * 4^levels + 2 vertices, 20 * 4^levels faces,
// closed, consistently oriented outwards.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

struct TestMesh {
  std::vector<float> V;  // #V x 3
  std::vector<int> F;    // #F x 3
  int nV() const { return static_cast<int>(V.size() / 3); }
  int nF() const { return static_cast<int>(F.size() / 3); }
};

inline TestMesh icosphere(int levels) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<double> P = {-1, t, 0, 1, t, 0, -1, -t, 0, 1, -t, 0, 0, -1, t, 0, 1, t,
                           0, -1, -t, 0, 1, -t, t, 0, -1, t, 0, 1, -t, 0, -1, -t, 0, 1};
  std::vector<int> F = {0, 11, 5, 0, 5,  1, 0, 1, 7, 0, 7,  10, 0, 10, 11, 1, 5, 9, 5, 11,
                        4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3, 9, 4, 3, 4, 2, 3, 2, 6, 3,
                        6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1};
  auto normalise = [&](int v) {
    double* p = &P[3 * v];
    double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (int c = 0; c < 3; ++c) p[c] /= n;
  };
  for (int v = 0; v < 12; ++v) normalise(v);
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      int v = static_cast<int>(P.size() / 3);
      for (int c = 0; c < 3; ++c) P.push_back((P[3 * a + c] + P[3 * b + c]) / 2);
      normalise(v);
      mid[key] = v;
      return v;
    };
    std::vector<int> G;
    for (size_t f = 0; f < F.size(); f += 3) {
      int a = F[f], b = F[f + 1], c = F[f + 2];
      int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      G.insert(G.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
    }
    F.swap(G);
  }
  TestMesh m;
  m.V.assign(P.begin(), P.end());
  m.F = F;
  return m;
}
