#include "core/lock_in_threshold.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/format.hpp"
#include "core/loads.hpp"
#include "core/roots.hpp"

namespace rollres::core {

const char* to_string(ThresholdStatus s) {
  switch (s) {
    case ThresholdStatus::found: return "found";
    case ThresholdStatus::no_lock_in_below: return "no_lock_in_below";
    case ThresholdStatus::locked_at_minimum: return "locked_at_minimum";
    case ThresholdStatus::integrator_failed: return "integrator_failed";
    case ThresholdStatus::cancelled: return "cancelled";
  }
  return "unknown";
}

std::string check(const ThresholdOptions& o) {
  auto finite_positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!(o.relative_tolerance >= 1e-4 && o.relative_tolerance <= 0.5)) return "relative_tolerance must be in [1e-4, 0.5]";
  if (!finite_positive(o.max_offset_m) || o.max_offset_m > 1.0) return "max_offset_m must be > 0 and <= 1 m";
  if (!finite_positive(o.min_offset_m) || o.min_offset_m > o.max_offset_m) return "min_offset_m must be > 0 and <= max_offset_m";
  if (!finite_positive(o.start_offset_m)) return "start_offset_m must be > 0";
  if (!(o.growth > 1.0 && o.growth <= 100.0)) return "growth must be > 1 and <= 100";
  if (o.motion.hold_spin) return "hold_spin must be false: with the spin held, no run can lock in";
  return "";
}

namespace {

std::string num(double v) { return format_number(v, 4); }

// The points of a geometric scan from `first` to `last` with a ratio of at most `growth`.
int scan_points(double first, double last, double growth) {
  return std::max(1, static_cast<int>(std::ceil(std::log(last / first) / std::log(growth) - 1e-9)));
}

// Halvings that take a bracket [h / growth, h] to (hi - lo) <= tol * hi (hi >= h / growth,
// so the width must fall below tol h / growth from h (1 - 1 / growth)), and one spare.
int bisection_cap(const ThresholdOptions& o) {
  return static_cast<int>(std::ceil(std::log2((o.growth - 1.0) / o.relative_tolerance))) + 1;
}

}  // namespace

long max_runs(const ThresholdOptions& o) {
  const double d0 = std::clamp(o.start_offset_m, o.min_offset_m, o.max_offset_m);
  const long up = d0 < o.max_offset_m ? scan_points(d0, o.max_offset_m, o.growth) + 1 : 1;
  const long down = d0 > o.min_offset_m ? scan_points(o.min_offset_m, d0, o.growth) + 1 : 1;
  return 1 + std::max(up, down + 1) + bisection_cap(o);
}

namespace {

// Ends a search early: a run that could not be completed, or a cancelled job.
struct SearchStop {
  ThresholdStatus status;
  std::string message;
};

// The motion runs of one orientation, each offset run once (the searches revisit ends).
class Runner {
 public:
  Runner(const Case& c, AeroModel model, double angle, const ThresholdOptions& o, ThresholdResult& out)
      : case_(c), model_(model), motion_(o.motion), after_run_(o.after_run), out_(out) {
    case_.asymmetries.cg_offset_angle_rad = angle;
  }

  const ThresholdRun& run(double offset_m) {
    for (const ThresholdRun& r : out_.runs)
      if (r.offset_m == offset_m) return r;
    case_.asymmetries.cg_offset_m = offset_m;
    const MotionResult m = simulate_motion(case_, model_, motion_);
    ThresholdRun r;
    r.offset_m = offset_m;
    r.status = m.status;
    r.verdict = m.lock_in.verdict;
    r.fails = m.lock_in.verdict == LockInVerdict::locked_in || m.lock_in.verdict == LockInVerdict::limit_exceeded;
    r.peak_alpha_t_rad = m.peak_alpha_t;
    r.time_near_resonance_s = m.lock_in.time_near_resonance_s;
    r.min_ratio_after_resonance = m.lock_in.min_ratio_after_resonance;
    r.lock_in_start_s = m.lock_in.lock_in_start_s;
    r.stop_s = m.t_stop_s;
    r.end_ratio = m.samples.empty() ? std::numeric_limits<double>::quiet_NaN() : std::fabs(m.samples.back().p_over_p_res);
    r.held_below = !r.fails && m.lock_in.verdict == LockInVerdict::passes_through &&
                   r.end_ratio < 1.0 - motion_.lock_in_band;
    r.steps = m.steps;
    r.message = m.status == MotionStatus::completed || m.status == MotionStatus::alpha_limit_exceeded ? m.lock_in.message
                                                                                                       : m.message;
    out_.steps += m.steps;
    out_.runs.push_back(r);
    if (after_run_) after_run_();
    if (m.status == MotionStatus::cancelled) throw SearchStop{ThresholdStatus::cancelled, "the search was cancelled"};
    if (m.status == MotionStatus::integrator_failed)
      throw SearchStop{ThresholdStatus::integrator_failed,
                       "the motion run at dcg = " + num(offset_m) + " m could not be completed: " + m.message};
    return out_.runs.back();
  }
  bool fails(double offset_m) { return run(offset_m).fails; }
  // The sign class for core/roots.hpp: above zero fails.
  double sign(double offset_m) { return fails(offset_m) ? 1.0 : -1.0; }

 private:
  Case case_;
  AeroModel model_;
  MotionOptions motion_;
  const std::function<void()>& after_run_;
  ThresholdResult& out_;
};

// From d0 (passes) upward: the bracket [passes, fails], or no_bracket up to max_offset_m.
roots::Bracket bracket_up(Runner& run, double d0, const ThresholdOptions& o) {
  const double first = d0 * o.growth, last = o.max_offset_m;
  if (!(first < last)) {
    roots::Bracket b;
    b.lo = d0, b.f_lo = -1.0;
    b.hi = last, b.f_hi = last > d0 ? run.sign(last) : -1.0;
    b.status = b.f_hi > 0 ? roots::Status::converged : roots::Status::no_bracket;
    return b;
  }
  return roots::scan_geometric([&](double d) { return run.sign(d); }, d0, -1.0, first, last,
                               {scan_points(first, last, o.growth)});
}

// From d0 (fails) downward, scanning u = d0 / dcg from 1: the bracket in dcg [passes, fails],
// or no_bracket down to min_offset_m (then lo is the smallest offset run, which failed).
roots::Bracket bracket_down(Runner& run, double d0, const ThresholdOptions& o) {
  const double first = o.growth, last = d0 / o.min_offset_m;
  auto at = [&](double v) { return run.sign(d0 / v); };
  roots::Bracket u;
  if (!(first < last)) {
    u.lo = 1.0, u.f_lo = 1.0;
    u.hi = last, u.f_hi = last > 1.0 ? at(last) : 1.0;
    u.status = u.f_hi > 0 ? roots::Status::no_bracket : roots::Status::converged;
  } else {
    u = roots::scan_geometric(at, 1.0, 1.0, first, last, {scan_points(first, last, o.growth)});
  }
  roots::Bracket b = u;
  b.lo = d0 / u.hi, b.f_lo = u.f_hi;
  b.hi = d0 / u.lo, b.f_hi = u.f_lo;
  return b;
}

void finish_found(Runner& run, double lo, double hi, const ThresholdOptions& o, ThresholdResult& r) {
  roots::BisectionOptions bo;
  bo.x = {0.0, o.relative_tolerance};
  bo.max_iterations = bisection_cap(o);
  const roots::Root root = roots::bisect_boundary([&](double d) { return run.fails(d); }, lo, false, hi, true, bo);
  r.status = ThresholdStatus::found;
  r.threshold_m = root.hi;
  r.below_m = root.lo;
  r.below = run.run(root.lo);
  r.above = run.run(root.hi);
  r.message = "the motion locks in (or reaches the alpha_T limit) at " + num(root.hi) + " m and passes at " +
              num(root.lo) + " m (" + std::to_string(r.runs.size()) + " runs)";
}

}  // namespace

ThresholdResult lock_in_threshold(const Case& c, AeroModel model, double cg_angle_rad, const ThresholdOptions& o) {
  if (const std::string e = check(o); !e.empty()) throw std::invalid_argument("lock_in_threshold: " + e);
  if (const Issues issues = validate(o.motion, FlightModel(c)); !issues.empty())
    throw std::invalid_argument("lock_in_threshold: " + issues.front().pointer + " " + issues.front().detail);
  ThresholdResult r;
  r.cg_angle_rad = cg_angle_rad;
  r.threshold_m = r.below_m = std::numeric_limits<double>::quiet_NaN();
  Runner run(c, model, cg_angle_rad, o, r);
  const double d0 = std::clamp(o.start_offset_m, o.min_offset_m, o.max_offset_m);
  try {
    if (!run.fails(d0)) {
      const roots::Bracket b = bracket_up(run, d0, o);
      if (b.status != roots::Status::converged) {
        r.status = ThresholdStatus::no_lock_in_below;
        r.below = run.run(b.hi);
        r.below_m = r.below->offset_m;
        r.message = "no run locks in up to max_offset_m = " + num(o.max_offset_m) + " m (" +
                    std::to_string(r.runs.size()) + " runs)";
        return r;
      }
      finish_found(run, b.lo, b.hi, o, r);
      return r;
    }
    const roots::Bracket b = bracket_down(run, d0, o);
    if (b.status != roots::Status::converged) {
      r.status = ThresholdStatus::locked_at_minimum;
      r.above = run.run(b.lo);
      r.threshold_m = r.above->offset_m;
      r.locks_without_offset = run.fails(0.0);
      r.message = "every run locks in down to min_offset_m = " + num(o.min_offset_m) + " m; with no offset the run " +
                  (*r.locks_without_offset ? "locks in too" : "passes");
      return r;
    }
    finish_found(run, b.lo, b.hi, o, r);
  } catch (const SearchStop& stop) {
    r.status = stop.status;
    r.message = stop.message;
  }
  return r;
}

double trim_direction(const Case& c, AeroModel model, double t) {
  Asymmetries a = c.asymmetries;
  a.cg_offset_m = 0.0;
  const LoadModel loads(c.vehicle, a, model);
  const FlightCondition fc = FlightModel(c).at(t);
  const cplx m = loads.evaluate(fc, LoadState{}).moment_nm;
  return std::abs(m) > 0 ? std::arg(cplx(0.0, 1.0) * m) : 0.0;
}

namespace {

// The history point nearest t.
const CgTimePoint* nearest_point(const CgToleranceResult& steady, double t) {
  const CgTimePoint* best = nullptr;
  for (const CgTimePoint& p : steady.history)
    if (!best || std::fabs(p.time_s - t) < std::fabs(best->time_s - t)) best = &p;
  return best;
}

}  // namespace

BelowSteadyExplanation explain_below_steady(const CgToleranceResult& steady, const ThresholdRun& failing) {
  BelowSteadyExplanation e;
  e.time_s = failing.lock_in_start_s.value_or(failing.stop_s);
  const std::string what = failing.verdict == LockInVerdict::limit_exceeded
                               ? "alpha_T reached its limit at t = " + num(e.time_s) + " s"
                               : "the motion locked in from t = " + num(e.time_s) + " s";
  e.in_window = steady.status != CgStatus::no_resonance && e.time_s >= steady.window_start_s &&
                e.time_s <= steady.window_end_s;
  const CgTimePoint* p = nearest_point(steady, e.time_s);
  if (p) {
    const CgFamilyValue* low = nullptr;
    for (const CgFamilyValue& v : p->family)
      if (holds_offset(v.offset.status) && (!low || v.offset.dcg_m < low->offset.dcg_m)) low = &v;
    if (low) e.steady_dcg_m = low->offset.dcg_m;
    e.point_status = to_string((low ? *low : p->family.front()).offset.status);
  }
  const std::string at = p ? " (history point " + num(p->time_s) + " s)" : "";
  if (!e.in_window) {
    e.message = what + ", outside the steady analysis' window" +
                (steady.status == CgStatus::no_resonance ? std::string(" (the quasi-steady spin never reaches p_res)")
                                                         : " (" + num(steady.window_start_s) + " to " +
                                                               num(steady.window_end_s) + " s)") +
                ": the steady tolerance does not look there.";
  } else if (!e.steady_dcg_m) {
    e.message = what + ", where the steady analysis holds no offset" + at + ": status " + e.point_status +
                ", so the steady criterion does not apply there.";
  } else if (*e.steady_dcg_m > failing.offset_m) {
    e.message = what + " at dcg = " + num(failing.offset_m) + " m, below the steady requirement there, " +
                num(*e.steady_dcg_m) + " m" + at +
                ": the passage through resonance captures the spin below the equilibrium requirement, so the "
                "steady criterion is not conservative at that time.";
  } else {
    e.message = what + "; the steady requirement there is " + num(*e.steady_dcg_m) + " m" + at +
                ", at or below this offset, but the steady tolerance excludes or misses that time (status " +
                e.point_status + ").";
  }
  return e;
}

}  // namespace rollres::core
