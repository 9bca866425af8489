#include "core/roots.hpp"

namespace rollres::core::roots {

const char* to_string(Status s) {
  switch (s) {
    case Status::converged: return "converged";
    case Status::no_bracket: return "no_bracket";
    case Status::cap_reached: return "cap_reached";
    case Status::not_finite: return "not_finite";
    case Status::cancelled: return "cancelled";
  }
  return "unknown";
}

}  // namespace rollres::core::roots
