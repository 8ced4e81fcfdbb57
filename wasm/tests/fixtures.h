// Hand-built meshes for the geometry tests, with known answers: a cube, a tetrahedron, two
// disjoint triangles, a flat grid, a UV sphere, a capped cylinder and voxel shapes (a U).
// All closed ones are consistently oriented outwards. Namespace fx keeps them apart from the
// other fixture headers of this folder.
#pragma once
#include <algorithm>
#include <cstdint>
#include <cmath>
#include <functional>
#include <map>
#include <tuple>
#include <vector>

namespace fx {

// Deterministic numbers in [0, 1) for the randomised tests.
struct Lcg {
  uint64_t s;
  double next() {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return double(s >> 11) * (1.0 / 9007199254740992.0);
  }
};

struct Mesh {
  std::vector<float> V;  // #V x 3
  std::vector<int> F;    // #F x 3
  int nV() const { return static_cast<int>(V.size() / 3); }
  int nF() const { return static_cast<int>(F.size() / 3); }
  // Bounding box of the vertices (at least one).
  void bounds(float lo[3], float hi[3]) const {
    for (int a = 0; a < 3; ++a) lo[a] = hi[a] = V[a];
    for (size_t i = 0; i < V.size(); ++i) {
      lo[i % 3] = std::min(lo[i % 3], V[i]);
      hi[i % 3] = std::max(hi[i % 3], V[i]);
    }
  }
  int add_vertex(double x, double y, double z) {
    V.push_back(float(x));
    V.push_back(float(y));
    V.push_back(float(z));
    return nV() - 1;
  }
  void add_face(int a, int b, int c) {
    F.push_back(a);
    F.push_back(b);
    F.push_back(c);
  }
};

constexpr double kPi = 3.14159265358979323846;

// Cube [-h, h]^3: 8 vertices, 12 faces (two per side). skip_side in 0..5 leaves that side
// open (-x, +x, -y, +y, -z, +z); -1 keeps it closed.
inline Mesh cube(double h = 1.0, int skip_side = -1) {
  Mesh m;
  for (int i = 0; i < 8; ++i) m.add_vertex(i & 1 ? h : -h, i & 2 ? h : -h, i & 4 ? h : -h);
  // Each side as a quad a b c d, counter-clockwise seen from outside.
  const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (int s = 0; s < 6; ++s) {
    if (s == skip_side) continue;
    const int* q = quads[s];
    m.add_face(q[0], q[1], q[2]);
    m.add_face(q[0], q[2], q[3]);
  }
  return m;
}

inline Mesh tetrahedron() {
  Mesh m;
  m.add_vertex(0, 0, 0);
  m.add_vertex(1, 0, 0);
  m.add_vertex(0, 1, 0);
  m.add_vertex(0, 0, 1);
  m.add_face(0, 2, 1);
  m.add_face(0, 1, 3);
  m.add_face(0, 3, 2);
  m.add_face(1, 2, 3);
  return m;
}

// Two unit right triangles, the second shifted by 5 on x: two components.
inline Mesh two_triangles() {
  Mesh m;
  m.add_vertex(0, 0, 0);
  m.add_vertex(1, 0, 0);
  m.add_vertex(0, 1, 0);
  m.add_vertex(5, 0, 0);
  m.add_vertex(6, 0, 0);
  m.add_vertex(5, 1, 0);
  m.add_face(0, 1, 2);
  m.add_face(3, 4, 5);
  return m;
}

// Flat grid in z = 0 of nx x ny squares of side h; vertex (i, j) has index j (nx + 1) + i and
// every square is split by its (i, j) -> (i + 1, j + 1) diagonal, so the edge-path distance
// from (0, 0) to (i, j) is h (sqrt2 min(i, j) + |i - j|).
inline Mesh grid(int nx, int ny, double h = 1.0) {
  Mesh m;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.add_vertex(i * h, j * h, 0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      int a = j * (nx + 1) + i, b = a + 1, c = a + nx + 2, d = a + nx + 1;
      m.add_face(a, b, c);
      m.add_face(a, c, d);
    }
  return m;
}

// UV sphere of radius r about (cx, cy, cz), y the polar axis: 2 poles + (rings - 1) x segments
// vertices, every one at distance r (to float rounding).
inline Mesh uv_sphere(int rings, int segments, double r = 1.0, double cx = 0, double cy = 0,
                      double cz = 0) {
  Mesh m;
  const int top = m.add_vertex(cx, cy + r, cz);
  for (int i = 1; i < rings; ++i) {
    const double theta = kPi * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * kPi * j / segments;
      m.add_vertex(cx + r * std::sin(theta) * std::cos(phi), cy + r * std::cos(theta),
                   cz + r * std::sin(theta) * std::sin(phi));
    }
  }
  const int bottom = m.add_vertex(cx, cy - r, cz);
  auto at = [&](int ring, int seg) { return 1 + (ring - 1) * segments + (seg % segments); };
  for (int j = 0; j < segments; ++j) m.add_face(top, at(1, j + 1), at(1, j));
  for (int i = 1; i < rings - 1; ++i)
    for (int j = 0; j < segments; ++j) {
      m.add_face(at(i, j), at(i, j + 1), at(i + 1, j + 1));
      m.add_face(at(i, j), at(i + 1, j + 1), at(i + 1, j));
    }
  for (int j = 0; j < segments; ++j) m.add_face(bottom, at(rings - 1, j), at(rings - 1, j + 1));
  return m;
}

// Capped cylinder of radius r around the y axis from y0 to y1: `rings` + 1 rings of `segments`
// vertices at y0 + (y1 - y0) k / rings, plus a centre vertex on each cap.
inline Mesh cylinder(double r, double y0, double y1, int segments, int rings) {
  Mesh m;
  for (int k = 0; k <= rings; ++k)
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * kPi * j / segments;
      m.add_vertex(r * std::cos(phi), y0 + (y1 - y0) * k / rings, r * std::sin(phi));
    }
  auto at = [&](int k, int j) { return k * segments + (j % segments); };
  for (int k = 0; k < rings; ++k)
    for (int j = 0; j < segments; ++j) {
      m.add_face(at(k, j), at(k + 1, j + 1), at(k, j + 1));
      m.add_face(at(k, j), at(k + 1, j), at(k + 1, j + 1));
    }
  const int bottom = m.add_vertex(0, y0, 0), top = m.add_vertex(0, y1, 0);
  for (int j = 0; j < segments; ++j) {
    m.add_face(bottom, at(0, j), at(0, j + 1));
    m.add_face(top, at(rings, j + 1), at(rings, j));
  }
  return m;
}

// Boundary of a union of voxels of side h (filled(x, y, z) over [0, nx) x [0, ny) x [0, nz)):
// two triangles per face between a filled and an empty voxel, vertices shared on the lattice.
// Closed and manifold when no two voxels touch only along an edge or a corner.
inline Mesh voxel_surface(int nx, int ny, int nz, double h,
                          const std::function<bool(int, int, int)>& filled) {
  Mesh m;
  std::map<std::tuple<int, int, int>, int> index;
  auto vertex = [&](int x, int y, int z) {
    auto key = std::make_tuple(x, y, z);
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    int v = m.add_vertex(x * h, y * h, z * h);
    index.emplace(key, v);
    return v;
  };
  auto solid = [&](int x, int y, int z) {
    return x >= 0 && y >= 0 && z >= 0 && x < nx && y < ny && z < nz && filled(x, y, z);
  };
  for (int x = 0; x < nx; ++x)
    for (int y = 0; y < ny; ++y)
      for (int z = 0; z < nz; ++z) {
        if (!solid(x, y, z)) continue;
        for (int axis = 0; axis < 3; ++axis)
          for (int side = 0; side < 2; ++side) {
            int d[3] = {0, 0, 0};
            d[axis] = side ? 1 : -1;
            if (solid(x + d[0], y + d[1], z + d[2])) continue;
            // The face's corners: fix `axis` at the side, walk the other two axes.
            const int u = (axis + 1) % 3, w = (axis + 2) % 3;
            int corner[4][3];
            const int du[4] = {0, 1, 1, 0}, dw[4] = {0, 0, 1, 1};
            for (int c = 0; c < 4; ++c) {
              int p[3] = {x, y, z};
              p[axis] += side;
              p[u] += du[c];
              p[w] += dw[c];
              for (int i = 0; i < 3; ++i) corner[c][i] = p[i];
            }
            int q[4];
            for (int c = 0; c < 4; ++c) q[c] = vertex(corner[c][0], corner[c][1], corner[c][2]);
            // (u, w) is right-handed with axis: counter-clockwise seen from +axis.
            if (side) {
              m.add_face(q[0], q[1], q[2]);
              m.add_face(q[0], q[2], q[3]);
            } else {
              m.add_face(q[0], q[2], q[1]);
              m.add_face(q[0], q[3], q[2]);
            }
          }
      }
  return m;
}

// A U of unit-cube cells, s voxels per cell side (h = 1 / s): cells [0,3) x [0,3) x [0,1) minus
// the slot x in [1, 2), y in [1, 3). Arms at x in [0, 1] and [2, 3], joined by the base y < 1.
inline Mesh u_shape(int s) {
  return voxel_surface(3 * s, 3 * s, s, 1.0 / s, [s](int x, int y, int) {
    return !(x >= s && x < 2 * s && y >= s);
  });
}

}  // namespace fx
