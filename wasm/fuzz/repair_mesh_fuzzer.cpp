// libFuzzer target: mesh ingest must refuse or repair any input, never crash or read out of bounds.
#include <vector>
#include "fuzz_mesh.h"
#include "rignet_core.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzMesh m = read_fuzz_mesh(data, size);
  std::vector<float> V(m.V.size());
  std::vector<int> F(m.F.size()), map(m.nV), report(RN_REPORT_SIZE);
  int s = rn_repair_mesh(m.V.data(), m.nV, m.F.data(), m.nF, m.param, V.data(), F.data(), map.data(), report.data());
  if (s == RN_OK) {
    // The result must be a valid mesh: indices in range of the reported vertex count.
    for (int i = 0; i < 3 * report[RN_REPORT_FACES]; ++i)
      if (F[i] < 0 || F[i] >= report[RN_REPORT_VERTICES]) __builtin_trap();
  }
  return 0;
}
