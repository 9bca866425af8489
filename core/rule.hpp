// A broken rule, and numeric rules stated once. A Bound is the one statement of an
// interval: its test (admits) and the sentence of its error (violation) are made from the
// same numbers, so the two can never disagree (docs/architecture.md, "One rule in one
// place"). The sentence names the rule and the offending value: "must be > 0 and <= 90 deg,
// is 120". All types here are values; every function is thread-safe.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace rollres::core {

// The side of a Bound that a finite value breaks: the value must be `relation` `limit`.
struct Breach {
  double limit = 0.0;
  const char* relation = "<=";  // ">=", ">", "<=" or "<"
};

// One broken rule: where (a JSON Pointer into the request) and what is wrong.
struct Issue {
  std::string pointer;
  std::string detail;
};
using Issues = std::vector<Issue>;

struct Bound {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;  // lo < v rather than lo <= v
  bool hi_open = false;  // v < hi rather than v <= hi
  const char* unit = "";  // printed after the bounds and the value ("deg", "s", "m")

  static Bound at_least(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, false}; }
  static Bound above(double lo) { return {lo, std::numeric_limits<double>::infinity(), true, false}; }
  static Bound closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Bound above_to(double lo, double hi) { return {lo, hi, true, false}; }  // (lo, hi]
  Bound in(const char* u) const {
    Bound b = *this;
    b.unit = u;
    return b;
  }

  // Finite and within the bounds.
  bool admits(double v) const;
  // The side a finite v breaks (the lower one first); nullopt when v is admitted or is not
  // finite. admits(v) == (isfinite(v) && !breach(v)).
  std::optional<Breach> breach(double v) const;
  // "must be a finite number", or "must be > 0 and <= 90 deg, is 120" (the value as given).
  std::string violation(double v) const;
};

// A time given against a trajectory must lie within the span [t_begin_s, t_end_s] on which
// every time table is defined (core::FlightModel): the one statement of that rule, for motion's
// t_start_s and the API's time fields (api/trajectory_span.hpp).
struct TimeSpan {
  double t_begin_s = 0.0;
  double t_end_s = 0.0;

  // Finite and t_begin_s <= t_s <= t_end_s.
  bool admits(double t_s) const;
  // "must lie within the trajectory, which spans 0 to 100 s; is 120".
  std::string violation(double t_s) const;
};

// Appends {pointer, b.violation(v)} to `out` when b does not admit v; returns b.admits(v).
bool check(Issues& out, const std::string& pointer, double v, const Bound& b);
// The same for a time against a trajectory's span.
bool check(Issues& out, const std::string& pointer, double t_s, const TimeSpan& span);

}  // namespace rollres::core
