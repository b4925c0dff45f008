#include "object.h"

namespace rice {

const char* to_string(SegmentFlag flag) {
  switch (flag) {
    case SegmentFlag::kept: return "kept";
    case SegmentFlag::dust: return "dust";
    case SegmentFlag::clump: return "clump";
    case SegmentFlag::edge: return "edge";
  }
  return "unknown";
}

const char* to_string(ObjectStatus status) {
  switch (status) {
    case ObjectStatus::unknown: return "unknown";
    case ObjectStatus::single: return "single";
    case ObjectStatus::touching: return "touching";
    case ObjectStatus::edge: return "edge";
    case ObjectStatus::clump: return "clump";
    case ObjectStatus::dust: return "dust";
  }
  return "unknown";
}

const char* to_string(GrainClass grain_class) {
  switch (grain_class) {
    case GrainClass::unknown: return "unknown";
    case GrainClass::head: return "head";
    case GrainClass::broken: return "broken";
  }
  return "unknown";
}

}  // namespace rice
