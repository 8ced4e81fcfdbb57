// Every public entry point runs its body through rn::guarded so that no C++ exception
// (std::bad_alloc above all) crosses the C boundary into JavaScript or Python.
#pragma once
#include <new>
#include "rignet_core.h"

namespace rn {

template <class Body>
int guarded(Body&& body) noexcept {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    return RN_ERR_OUT_OF_MEMORY;
  } catch (...) {
    return RN_ERR_INTERNAL;
  }
}

}  // namespace rn
