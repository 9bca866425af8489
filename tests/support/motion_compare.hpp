// Comparing a motion run with a reference run on their output grid (the rows with on_grid).
// Header-only; shared by the core accuracy tests and the ensemble accuracy test.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "core/motion.hpp"

namespace rollres::testing {

// max |alpha_T - alpha_T,ref| over the grid rows both runs reached, and each run's grid rows.
struct AlphaTDifference {
  double max_rad = 0.0;
  std::size_t rows = 0;      // grid rows of the run
  std::size_t ref_rows = 0;  // grid rows of the reference
};

inline AlphaTDifference alpha_t_difference(const core::MotionResult& a, const core::MotionResult& ref) {
  AlphaTDifference d;
  auto next_ref = ref.samples.begin();
  for (const auto& s : ref.samples) d.ref_rows += s.on_grid ? 1 : 0;
  for (const auto& s : a.samples) {
    if (!s.on_grid) continue;
    ++d.rows;
    next_ref = std::find_if(next_ref, ref.samples.end(), [](const core::MotionSample& r) { return r.on_grid; });
    if (next_ref == ref.samples.end()) continue;
    d.max_rad = std::max(d.max_rad, std::fabs(s.alpha_t - next_ref->alpha_t));
    ++next_ref;
  }
  return d;
}

}  // namespace rollres::testing
