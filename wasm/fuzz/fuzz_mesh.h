// Turns fuzzer bytes into the arrays the core takes: a header of counts and parameters, then raw
// floats and ints (any bit pattern: NaN, Inf, negative and huge indices are the point).
#pragma once
#include <cstdint>
#include <cstring>
#include <vector>

struct FuzzMesh {
  std::vector<float> V;
  std::vector<int> F;
  int nV = 0, nF = 0;
  float param = 0;
  uint32_t choice = 0;
};

class FuzzReader {
 public:
  FuzzReader(const uint8_t* data, size_t size) : p_(data), end_(data + size) {}
  template <class T>
  T take() {
    T v{};
    if (end_ - p_ >= static_cast<long>(sizeof(T))) {
      std::memcpy(&v, p_, sizeof(T));
      p_ += sizeof(T);
    }
    return v;
  }
  size_t left() const { return static_cast<size_t>(end_ - p_); }

 private:
  const uint8_t* p_;
  const uint8_t* end_;
};

// Small meshes keep every run fast: at most 256 vertices and 512 faces.
inline FuzzMesh read_fuzz_mesh(const uint8_t* data, size_t size) {
  FuzzReader r(data, size);
  FuzzMesh m;
  m.nV = r.take<uint8_t>() + 1;
  m.nF = (r.take<uint16_t>() % 512) + 1;
  m.param = r.take<float>();
  m.choice = r.take<uint32_t>();
  m.V.resize(3 * m.nV);
  m.F.resize(3 * m.nF);
  // Coordinates: mostly small integers (so faces share vertices and meshes close up), sometimes raw bits.
  for (float& x : m.V) {
    uint8_t tag = r.take<uint8_t>();
    x = (tag & 0x80) ? r.take<float>() : static_cast<float>(static_cast<int8_t>(tag << 1) / 16.0);
  }
  // Indices: mostly in range, sometimes raw.
  for (int& i : m.F) {
    uint8_t tag = r.take<uint8_t>();
    i = (tag == 0xFF) ? r.take<int32_t>() : tag % m.nV;
  }
  return m;
}
