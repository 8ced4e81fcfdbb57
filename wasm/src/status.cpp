// Names and sentences for rn_status values (rignet_core.h).
#include "rignet_core.h"

const char* rn_status_name(int status) {
  switch (status) {
    case RN_OK: return "RN_OK";
    case RN_ERR_EMPTY_MESH: return "RN_ERR_EMPTY_MESH";
    case RN_ERR_NON_FINITE: return "RN_ERR_NON_FINITE";
    case RN_ERR_INDEX_OUT_OF_RANGE: return "RN_ERR_INDEX_OUT_OF_RANGE";
    case RN_ERR_DEGENERATE_MESH: return "RN_ERR_DEGENERATE_MESH";
    case RN_ERR_INVALID_ARGUMENT: return "RN_ERR_INVALID_ARGUMENT";
    case RN_ERR_TOO_LARGE: return "RN_ERR_TOO_LARGE";
    case RN_ERR_INVALID_SKELETON: return "RN_ERR_INVALID_SKELETON";
    case RN_ERR_OUT_OF_MEMORY: return "RN_ERR_OUT_OF_MEMORY";
    case RN_ERR_INTERNAL: return "RN_ERR_INTERNAL";
    default: return "RN_UNKNOWN_STATUS";
  }
}

const char* rn_status_message(int status) {
  switch (status) {
    case RN_OK: return "ok";
    case RN_ERR_EMPTY_MESH: return "the mesh has no vertices or no faces (a point cloud cannot be rigged)";
    case RN_ERR_NON_FINITE: return "a coordinate or parameter is NaN or infinite";
    case RN_ERR_INDEX_OUT_OF_RANGE: return "a face or parent index refers to an element that does not exist";
    case RN_ERR_DEGENERATE_MESH: return "the mesh is degenerate: zero size or no face with area";
    case RN_ERR_INVALID_ARGUMENT: return "an argument is outside its allowed range";
    case RN_ERR_TOO_LARGE: return "the input is larger than the core accepts";
    case RN_ERR_INVALID_SKELETON: return "the joint parents do not form a single tree with one root";
    case RN_ERR_OUT_OF_MEMORY: return "out of memory";
    case RN_ERR_INTERNAL: return "internal error in the geometry core";
    default: return "unknown status";
  }
}
