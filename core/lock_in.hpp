// Lock-in diagnostics of a motion run (docs/physics.md §2, "Lock-in diagnostics"):
// resonance crossings, time within +-band of resonance, breakout, and a verdict.
//
// The spin ratio used is |p| / p_res: resonance occurs for either sense of spin.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/flight_condition.hpp"

namespace rollres::core {

enum class LockInVerdict {
  passes_through,  // reached resonance and left it
  locked_in,       // held at or under resonance (see LockInCause)
  limit_exceeded,  // alpha_T reached its limit
  no_resonance,    // |p|/p_res never reached 1
};
const char* to_string(LockInVerdict v);

// Why a run is locked_in.
enum class LockInCause {
  none,         // not locked_in
  within_band,  // a resonant interval within 1 +- band lasted lock_in_duration_s, or to the end
  held_below,   // after reaching p_res the spin stayed under it (in or below the band) for
                // lock_in_duration_s, or to the end, while its steady spin p_ss lay above p_res
};
const char* to_string(LockInCause c);

struct LockInInput {
  // |p|/p_res at the integrator's internal step ends, in time order (NaN where p_res = 0).
  std::vector<double> time_s, ratio;
  // Refined times where |p|/p_res passes through 1.
  std::vector<double> crossings_s;
  double band = 0.05;              // "at resonance": |ratio - 1| <= band
  double lock_in_duration_s = 10;  // an interval in the band this long is a lock-in
  bool reached_window_end = true;  // false when the run stopped early (limit, failure)
  bool limit_exceeded = false;
  // |p_ss| / p_res at a time (p_ss the cant-driven steady spin, docs/physics.md §1): above 1 the
  // fins drive the spin past resonance, so a spin staying under p_res is held there. Called
  // only for the samples of a stretch under p_res after resonance. Empty: the held-below rule
  // is off (a held spin, or no steady spin known).
  std::function<double(double)> steady_ratio_at;
};

struct BandInterval {
  double enter_s = 0, exit_s = 0;
  bool open_at_start = false;  // the run began inside the band
  bool open_at_end = false;    // the run ended inside the band
  bool resonant = false;       // contains or follows a crossing of 1, or began inside the band
};

struct LockInSummary {
  LockInVerdict verdict = LockInVerdict::no_resonance;
  LockInCause cause = LockInCause::none;
  std::vector<double> crossings_s;
  std::vector<BandInterval> intervals;
  double time_near_resonance_s = 0;  // total time within the band
  double longest_interval_s = 0;
  std::optional<double> breakout_time_s;  // exit of the last resonant interval; none if the run ends in one
  double closest_ratio = 0;  // the |p|/p_res closest to 1 (for no_resonance)
  // The smallest |p|/p_res from the moment resonance is first reached (the first crossing of
  // 1, or the start when it is inside the band) to the end: below 1 the spin was held back
  // at or under p_res. NaN when resonance is never reached.
  double min_ratio_after_resonance = 0;
  std::optional<double> lock_in_start_s;  // start of the interval or stretch that made the lock-in
  std::string message;       // one sentence
};

// Band intervals by linear interpolation of the ratio between samples; the verdict:
// limit_exceeded if the limit stopped the run; locked_in if a resonant interval lasted
// lock_in_duration_s or stayed open to the window's end (within_band), or else if, from the
// first arrival at resonance, a stretch between crossings of 1 stayed under 1 that long or to
// the window's end with steady_ratio_at > 1 at each of its samples (held_below);
// passes_through if resonance was reached (a crossing of 1, or a start inside the band);
// otherwise no_resonance.
LockInSummary diagnose_lock_in(const LockInInput& in);

// |p_ss| / p_res at a flight condition (LockInInput::steady_ratio_at); NaN when p_res is not
// positive or p_ss is undefined.
double steady_spin_ratio(const FlightCondition& fc, double cant_rad, bool seed_p_res);

}  // namespace rollres::core
