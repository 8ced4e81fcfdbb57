// Prints 64-bit FNV-1a digests of the outputs of the core's geometric functions (volumetric
// geodesic, geodesic neighbours, ray fans, inside, closest points, ray casts, mirror errors,
// geodesic distances) on fixed meshes, so that two builds can be compared bit for bit. Measured:
// g++ 12 -O3, clang 14 -O3 and em++ 3.1.6 -O3 with and without -msimd128 print the same lines.
//   build/native/rignet_core_digest
//   em++ -O3 -msimd128 -std=c++17 -sENVIRONMENT=node -sALLOW_MEMORY_GROWTH=1 -Iinclude \
//        tools/rignet_core_digest.cpp src/*.cpp -o digest.js && node --no-experimental-fetch digest.js
#include <cstdint>
#include <cstdio>
#include <vector>

#include "../tests/fixtures.h"
#include "rignet_core.h"

namespace {

uint64_t digest = 1469598103934665603ull;

template <class T>
void mix(const std::vector<T>& v) {
  const unsigned char* p = reinterpret_cast<const unsigned char*>(v.data());
  for (size_t i = 0; i < v.size() * sizeof(T); ++i) {
    digest ^= p[i];
    digest *= 1099511628211ull;
  }
}

void print(const char* what) { std::printf("%s %016llx\n", what, (unsigned long long)digest); }

}  // namespace

int main() {
  // A U shape and an overlapping cylinder: occlusion, several components, edge-on rays.
  fx::Mesh u = fx::u_shape(3);
  const fx::Mesh c = fx::cylinder(0.3, 0, 1, 37, 9);
  const int offset = u.nV();
  for (float x : c.V) u.V.push_back(x + 0.1f);
  for (int i : c.F) u.F.push_back(i + offset);
  const int nV = u.nV(), nF = u.nF();
  const float* V = u.V.data();
  const int* F = u.F.data();
  const std::vector<float> J = {0.47f, 0.37f, 0.53f, 0.43f, 2.61f, 0.47f,
                                2.55f, 0.45f, 0.51f, 0.1f,  0.5f,  0.1f};
  const std::vector<int> parents = {-1, 0, 0, 0};

  std::vector<float> D(size_t(nV) * 4);
  rn_volumetric_geodesic(V, nV, F, nF, J.data(), parents.data(), 4, D.data());
  mix(D);
  print("volumetric_geodesic");
  std::vector<int> nbr(size_t(nV) * 11);
  rn_geodesic_neighbors(V, nV, F, nF, 0.4f, 11, 5, nbr.data());
  mix(nbr);
  print("geodesic_neighbors");
  std::vector<uint8_t> mask(nV);
  rn_attention_mask(V, nV, F, nF, J.data(), parents.data(), 4, 14, 0.1f, mask.data());
  mix(mask);
  std::vector<float> diam(4);
  rn_local_shape_diameter(V, nV, F, nF, J.data(), parents.data(), 4, 14, diam.data());
  mix(diam);
  print("ray_fans");

  const int nP = 3000;
  std::vector<float> P, dirs(3 * nP);
  for (int i = 0; i < nP; ++i) P.insert(P.end(), {0.001f * i, 0.0013f * (i % 2000), 0.0007f * (i % 1300)});
  for (int i = 0; i < 3 * nP; ++i) dirs[i] = ((i * 7919) % 200 - 100) * 0.01f + 0.005f;
  std::vector<uint8_t> inside(nP);
  rn_inside(V, nV, F, nF, P.data(), nP, inside.data());
  mix(inside);
  std::vector<int> face(nP);
  std::vector<float> bary(3 * nP), dist(nP), t(nP);
  rn_closest_points(V, nV, F, nF, P.data(), nP, face.data(), bary.data(), dist.data());
  mix(face);
  mix(bary);
  mix(dist);
  rn_ray_cast(V, nV, F, nF, P.data(), dirs.data(), nP, t.data(), face.data());
  mix(t);
  mix(face);
  std::vector<float> errors(3);
  rn_mirror_symmetry_errors(V, nV, F, nF, errors.data());
  mix(errors);
  std::vector<float> G(3 * size_t(nV));
  const int sources[3] = {0, 5, 77};
  rn_geodesic_distances(V, nV, F, nF, sources, 3, G.data());
  mix(G);
  print("all");
  return 0;
}
