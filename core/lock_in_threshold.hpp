// The dynamic lock-in threshold (docs/physics.md §4, "The dynamic lock-in threshold"): the
// smallest lateral c.g. offset at which the full motion (core/motion.hpp, the /v1/motion
// run) locks in, for one offset orientation, found by bracketing and bisection on motion runs
// (core/roots.hpp). It is the ground truth that both steady DELCG forms (core/cg_tolerance.hpp)
// approximate.
//
// A run "fails" when its verdict is locked_in, or limit_exceeded: alpha_T reached the run's
// stop limit (MotionOptions::alpha_t_limit_rad; the analysis sets it to
// options.alpha_t_limit_deg when that is given). The search:
//   1. runs the start offset d0 (the steady tolerance when there is one);
//   2. passes at d0: steps up geometrically (d0 g, d0 g^2, ...) to max_offset_m until a run
//      fails (roots::scan_geometric); none fails: no_lock_in_below max_offset_m;
//      fails at d0: steps down (d0 / g, ...) to min_offset_m until a run passes; none passes:
//      locked_at_minimum, with one run at zero offset to tell whether it locks in without one;
//   3. bisects between the largest passing and the smallest failing offset
//      (roots::bisect_boundary) until (hi - lo) <= relative_tolerance * hi.
// The threshold is hi, the smallest offset seen to fail. Where the verdict is not monotonic in
// the offset (the two roots of the self-trim form, X barely above zero), the bracket from below
// still finds the lowest boundary above the largest passing offset seen.
//
// Thread-safety: every function here is reentrant; runs share nothing.
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/case.hpp"
#include "core/cg_tolerance.hpp"
#include "core/motion.hpp"

namespace rollres::core {

struct ThresholdOptions {
  MotionOptions motion;            // every run's options (window, start, accuracy, integrator)
  double relative_tolerance = 0.02;  // (hi - lo) <= tol * hi
  double start_offset_m = 0;       // d0 (> 0)
  double max_offset_m = 0;         // the upward bracket's end (> d0 is not required)
  double min_offset_m = 0;         // the downward bracket's end (0 < min <= d0)
  double growth = 2.0;             // bracket step ratio (> 1)
  // Called after every motion run (the analysis counts runs for /metrics and job progress);
  // empty: nothing. Called on the search's thread; it must not throw.
  std::function<void()> after_run;
};

// Every rule the options break ("" when none); names follow the wire form.
std::string check(const ThresholdOptions& o);

// The most motion runs one search makes with these options (the bound of a shard's cost):
// the start, a geometric scan of ratio <= growth to either end (and the zero-offset run when
// it locks at the minimum), and the bisection from a bracket of ratio growth down to the
// relative tolerance.
long max_runs(const ThresholdOptions& o);

enum class ThresholdStatus {
  found,              // lo passes, hi fails, hi - lo within the tolerance
  no_lock_in_below,   // every run up to max_offset_m passes
  locked_at_minimum,  // every run down to min_offset_m fails
  integrator_failed,  // a run could not be completed: no verdict at that offset
  cancelled,
};
const char* to_string(ThresholdStatus s);

// One motion run of the search.
struct ThresholdRun {
  double offset_m = 0;
  MotionStatus status = MotionStatus::completed;
  LockInVerdict verdict = LockInVerdict::no_resonance;
  bool fails = false;  // locked_in or limit_exceeded
  double peak_alpha_t_rad = 0;
  double time_near_resonance_s = 0;
  double min_ratio_after_resonance = 0;  // NaN: resonance never reached
  std::optional<double> lock_in_start_s;  // locked_in: entry of the interval that locked
  double stop_s = 0;                      // where the run stopped (the limit, or the window's end)
  double end_ratio = 0;                   // |p| / p_res at the stop (NaN where p_res = 0)
  // Not failing, yet it reached resonance and ends below 1 - band. A spin held under p_res
  // while the fins drive it above is locked_in (LockInCause::held_below), so this is a spin
  // left behind by p_res (the steady spin not above it throughout), or a late dip.
  bool held_below = false;
  long steps = 0;
  std::string message;  // the verdict's sentence, or why the run failed
};

struct ThresholdResult {
  ThresholdStatus status = ThresholdStatus::found;
  std::string message;
  double cg_angle_rad = 0;  // the offset orientation (absolute, from +y toward +z)
  double threshold_m = 0;   // found: hi; locked_at_minimum: min_offset_m; else NaN
  double below_m = 0;       // found: lo, the largest offset that passes; else NaN
  std::optional<ThresholdRun> below, above;  // the runs on each side of the threshold
  std::optional<bool> locks_without_offset;  // locked_at_minimum: the zero-offset run's outcome
  std::vector<ThresholdRun> runs;             // every run, in the order made
  long steps = 0;                             // integrator steps over every run
};

// The search for one orientation. The case's own c.g. offset is replaced by each run's.
// Throws std::invalid_argument when the options break a rule (check()) or the motion options
// do not validate against the case.
ThresholdResult lock_in_threshold(const Case& c, AeroModel model, double cg_angle_rad, const ThresholdOptions& o);

// The static trim direction of the case's asymmetries at time t (rad, from +y toward +z):
// arg(i M_c) of the asymmetry moment at zero crossflow and rates without the c.g. offset, so
// that a C_m0 alone gives theta_m (docs/physics.md §1). 0 when the case has no asymmetry
// moment. The orientations of the threshold's family are measured from it.
double trim_direction(const Case& c, AeroModel model, double t);

// Where and why a threshold lies below the steady tolerance (the "explains" of the result):
// the steady requirement history at the time the motion locked in.
struct BelowSteadyExplanation {
  double time_s = 0;         // the lock-in's start (or where alpha_T reached its limit)
  bool in_window = false;    // inside the steady analysis' window
  std::optional<double> steady_dcg_m;  // the lowest requirement over the family at the history
                                       // point nearest that time (none: no offset holds there)
  std::string point_status;  // that point's status (core CgPointStatus name)
  std::string message;       // one or two sentences
};
BelowSteadyExplanation explain_below_steady(const CgToleranceResult& steady, const ThresholdRun& failing);

}  // namespace rollres::core
