// The motion options on the wire (window, start, lock-in diagnostics, accuracy,
// integrator), read by /v1/motion and by the ensembles of motion runs (/v1/lock-in-threshold,
// /v1/monte-carlo), so that every run is configured by one reader. Degrees and deg/s on the
// wire, radians in core (units.hpp).
#pragma once

#include <optional>

#include "api/json_case.hpp"
#include "api/json_reader.hpp"
#include "core/motion.hpp"

namespace rollres::api {

// What differs between the callers.
struct MotionOptionRules {
  // The default output interval; nullopt: 0.1 s. Ensembles take the whole window (one grid
  // row besides the events: the verdict and peak alpha_T come from the internal steps and
  // the refined events, not from the grid).
  bool whole_window_output = false;
  bool allow_hold_spin = true;        // ensembles refuse it: a held spin cannot lock in
  bool read_alpha_t_limit = true;     // ensembles read it once, at the top of their options,
  double alpha_t_limit_deg = core::kDefaultAlphaTLimitDeg;  // and pass it here
};

// Reads the motion members of `o` into MotionOptions and writes the values used into `echo`
// (every default filled in, wire units). `case_ok`: the case read without errors, so the
// options are checked against its flight (core::validate) and the window filled in.
core::MotionOptions read_motion_options(Reader& o, const core::Case& c, bool case_ok, const CommonOptions& common,
                                        json& echo, const MotionOptionRules& rules = {});

}  // namespace rollres::api
