// One home for scalar root and extremum searches: bracketing (a geometric scan over a range,
// or steps of geometric growth from a point), bisection, the Illinois method (modified regula
// falsi) and golden-section extremum search.
//
// Conventions (shared by every function here):
// - Sign classes. A root of f is where f changes sign class, the class of y being (y > 0):
//   zero counts with the negatives, so on a function that is flat at zero the root found is
//   the edge of the flat part, and on a discontinuous function it is the jump.
// - Tolerances on x are `abs + rel * max(scale, |x|)` (a Tolerance), |x| the larger magnitude
//   of the bracket's ends (scale, default 0, floors it: rel becomes absolute near zero); a
//   bracket that can no longer shrink in floating point also converges.
// - Outcomes are status values: converged, no_bracket (the ends have one sign class, or the
//   bracketing found no change), cap_reached (the iteration cap stopped it; the result is the
//   last bracket or iterate), not_finite (f returned NaN or an infinity where a number was
//   needed; the search stops there with what it had), cancelled (the options' cancel flag was
//   set; checked before each evaluation, the result is the last bracket). Misuse (reversed or non-finite
//   intervals, negative tolerances, caps below one, growth not above one) throws
//   std::invalid_argument.
// - f is called with a double and returns a double; it may throw, and nothing is caught.
// Every function is reentrant and thread-safe: state lives on the caller's stack.
#pragma once

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace rollres::core::roots {

enum class Status { converged, no_bracket, cap_reached, not_finite, cancelled };
const char* to_string(Status s);

// |hi - lo| <= abs + rel * max(scale, |lo|, |hi|).
struct Tolerance {
  double abs = 0.0;
  double rel = 0.0;
  double scale = 0.0;
};

// ---- bracketing ---------------------------------------------------------------------

// A bracket [lo, hi] (lo < hi) with f's values at its ends; when status is converged the
// ends are in different sign classes.
struct Bracket {
  Status status = Status::no_bracket;
  double lo = 0.0, hi = 0.0;
  double f_lo = 0.0, f_hi = 0.0;
  int evaluations = 0;
};

struct ScanOptions {
  int points = 120;  // n: the grid has n + 1 points, first and last included
};

// The first change of sign class along start, x_0, ..., x_n: the geometric grid
// x_i = first (last/first)^(i/n) (n = o.points, 0 < first < last) after a start below it
// (often 0) with f(start) = f_start given. The bracket is the two neighbouring points where
// the class changed; no_bracket when it never does.
template <class F>
Bracket scan_geometric(F&& f, double start, double f_start, double first, double last, const ScanOptions& o = {});

// The first change of sign class along the uniform grid x_i = first + i (last - first) / n,
// i = 0..n (n = o.points, first < last), f evaluated at every point from first on. The
// bracket is the two neighbouring points where the class changed; no_bracket when it never
// does (the bracket is then [first, last]).
template <class F>
Bracket scan_linear(F&& f, double first, double last, const ScanOptions& o = {});

struct GrowthOptions {
  double growth = 2.0;  // each step is `growth` times the one before (> 1)
  int max_steps = 60;   // f evaluations at most
};

// Steps from x0 (f(x0) = f0 given) by step, step*growth, step*growth^2, ... (step < 0 goes
// down) until f changes sign class: the bracket is the last two points. no_bracket when the
// next point would pass `limit`; cap_reached after o.max_steps evaluations.
template <class F>
Bracket bracket_by_growth(F&& f, double x0, double f0, double step, double limit, const GrowthOptions& o = {});

struct RatioOptions {
  double ratio = 2.0;      // the first step's x_{k+1} / x_k (> 0, not 1; below 1 the steps go down)
  double max_ratio = 2.0;  // going up (ratio > 1): the largest ratio (>= ratio)
  int max_steps = 60;      // f evaluations at most
};

// Geometric steps from x0 > 0 (f(x0) = f0 given), x_{k+1} = r_k x_k, until f changes sign
// class: the bracket is the last two points. Going up, each ratio's excess over 1 doubles,
// r_{k+1} = min(1 + 2 (r_k - 1), max_ratio): a cautious first step from a good guess that
// grows back to the full one; going down the ratio is constant. no_bracket when the next point
// would pass `limit` (at once when x0 is at or beyond it), cap_reached after o.max_steps
// evaluations; the last point evaluated is always an end of the bracket.
template <class F>
Bracket bracket_by_ratio(F&& f, double x0, double f0, double limit, const RatioOptions& o = {});

// ---- roots inside a bracket -------------------------------------------------------------

struct Root {
  Status status = Status::no_bracket;
  double x = 0.0;          // the estimate: the bracket's midpoint (bisection), the last iterate (Illinois)
  double lo = 0.0, hi = 0.0;  // the final bracket, lo <= hi
  double f_lo = 0.0, f_hi = 0.0;
  int iterations = 0;      // f evaluations made by the search
};

struct BisectionOptions {
  Tolerance x{0.0, 0.0};      // default: until the bracket is two adjacent doubles
  int max_iterations = 2100;  // enough for any finite bracket to close (2^2100 > DBL_MAX / DBL_TRUE_MIN)
  const std::atomic<bool>* cancel = nullptr;  // set: stop before the next evaluation (cancelled)
};

// Bisection of [a, b] (a < b) on the sign class of f (f(a) = fa, f(b) = fb given): the
// boundary of {f > 0}. Converges on any function, continuous or not.
template <class F>
Root bisect(F&& f, double a, double fa, double b, double fb, const BisectionOptions& o = {});

// Bisection on a predicate: the boundary between pred(x) == in_a (at a) and its negation
// (at b), a < b. x is the midpoint of the final bracket.
template <class P>
Root bisect_boundary(P&& pred, double a, bool in_a, double b, bool in_b, const BisectionOptions& o = {});

struct IllinoisOptions {
  Tolerance x{1e-13, 1e-13};  // on the bracket
  int max_iterations = 80;
};

// The Illinois method on [a, b] with f(a) = fa, f(b) = fb of opposite signs (either may be
// zero: that end is the root). Each step is the secant through the bracket's ends, or the
// midpoint when that falls outside; when the new point keeps the same side twice, the far
// end's value is halved. Stops when f is exactly zero or the bracket (the last iterate and
// the end it is paired with) is within the tolerance. Superlinear on smooth functions; on a jump or a pole it still closes on it,
// but linearly and more slowly than bisection (which suits those better).
template <class F>
Root illinois(F&& f, double a, double fa, double b, double fb, const IllinoisOptions& o = {});

struct AndersonBjorckOptions {
  Tolerance x{0.0, 1e-12};  // on the bracket, and on the next secant correction against |x|
  int max_iterations = 100;
  // false: a NaN value stops the search (not_finite). true: a NaN at x means f is undefined
  // past the root on hi's side (x lies beyond it): x becomes hi, with a nominal value of hi's
  // sign class (+-1), and the secant restarts from the bracket's ends.
  bool nan_past_root = false;
};

// Dekker's scheme on [a, b] (a < b, f(a) = fa and f(b) = fb in different sign classes): a
// secant step through the last two evaluations when it falls inside the bracket, else regula
// falsi on the bracket with the Anderson-Bjorck modification (when the new point falls on the
// same side twice, the far end's value is scaled by 1 - f_new / f_old, or halved if that is
// not positive), else bisection (an unbounded f). Stops when f is exactly zero, the bracket is
// within the tolerance, or the next secant correction is: the iterates converge
// superlinearly, mostly from one side, so the bracket would close only evaluations later.
// x is the last point evaluated (b when none was). Infinities are values like any other, but
// a correction through an infinite value (zero) does not count as convergence. No bound on
// the evaluations: where f is far from linear over the bracket (exp(x) - 1e6 on [0, 30]) the
// secant through two points of one side can land by the other end each time, so the
// Anderson-Bjorck scaling never acts and the cap stops it; illinois() or bisect() are the
// safer general choice. It is here for the seed's trim search (core/seed_resonance.cpp),
// whose results depend on its exact steps.
template <class F>
Root anderson_bjorck(F&& f, double a, double fa, double b, double fb, const AndersonBjorckOptions& o = {});

struct NewtonOptions {
  Tolerance step{1e-13, 0.0};  // converged when a step is within this (against |x|)
  int max_iterations = 50;
};

// Newton's method from x0 kept inside [lo, hi] (each step's result clamped to it, as Boost's
// newton_raphson_iterate does with its bounds). fdf(x) returns {f(x), f'(x)}; a derivative
// that is zero or not finite stops the search (not_finite) at x, so a caller that needs the
// derivative's sign (a maximum: f' = the slope, f'' < 0) returns NaN for the other sign.
// x is the last iterate; converged when |step| <= the tolerance, cap_reached otherwise.
template <class FdF>
Root newton_bounded(FdF&& fdf, double x0, double lo, double hi, const NewtonOptions& o = {});

// ---- extrema ---------------------------------------------------------------------------

struct GoldenOptions {
  Tolerance x{0.0, 1e-10};
  int max_iterations = 100;
};

struct Extremum {
  Status status = Status::converged;
  double x = 0.0;            // the final bracket's midpoint (not evaluated)
  double lo = 0.0, hi = 0.0;  // the final bracket
  double best_x = 0.0;       // the best point evaluated, and its value
  double best_f = 0.0;
  int iterations = 0;
  int evaluations = 0;
};

// Golden-section search for a minimum (maximum) of f on [lo, hi], lo < hi. A NaN value counts
// as the worst. On a unimodal f the bracket holds the extremum; otherwise a local one.
template <class F>
Extremum golden_minimize(F&& f, double lo, double hi, const GoldenOptions& o = {});
template <class F>
Extremum golden_maximize(F&& f, double lo, double hi, const GoldenOptions& o = {});

// ---- implementation ----------------------------------------------------------------------

namespace detail {

inline bool positive(double y) { return y > 0; }

inline void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("roots: ") + what);
}

inline void check_tolerance(const Tolerance& t) {
  require(t.abs >= 0 && t.rel >= 0 && t.scale >= 0 && std::isfinite(t.abs) && std::isfinite(t.rel) &&
              std::isfinite(t.scale),
          "tolerances must be finite and not negative");
}

inline void check_interval(double a, double b) {
  require(std::isfinite(a) && std::isfinite(b), "the interval's ends must be finite");
  require(a < b, "the interval must have lo < hi");
}

inline bool within(const Tolerance& t, double lo, double hi) {
  return hi - lo <= t.abs + t.rel * std::max(t.scale, std::max(std::fabs(lo), std::fabs(hi)));
}

inline bool cancelled(const std::atomic<bool>* c) { return c && c->load(std::memory_order_relaxed); }

}  // namespace detail

namespace detail {

// The one scan loop of scan_geometric and scan_linear: the first change of sign class along
// x_of(i0), ..., x_of(points), from (x_prev, f_prev); a NaN stops it as not_finite. With no
// change: no_bracket over [the start, the last point].
template <class F, class X>
Bracket scan_points(F&& f, X&& x_of, int i0, int points, double x_prev, double f_prev, Bracket b) {
  const double x_start = x_prev, f_start = f_prev;
  for (int i = i0; i <= points; ++i) {
    const double x = x_of(i);
    const double fx = f(x);
    ++b.evaluations;
    if (std::isnan(fx) || positive(fx) != positive(f_prev)) {
      b.status = std::isnan(fx) ? Status::not_finite : Status::converged;
      b.lo = x_prev, b.f_lo = f_prev, b.hi = x, b.f_hi = fx;
      return b;
    }
    x_prev = x;
    f_prev = fx;
  }
  b.status = Status::no_bracket;
  b.lo = x_start, b.f_lo = f_start, b.hi = x_prev, b.f_hi = f_prev;
  return b;
}

// The one march of bracket_by_growth and bracket_by_ratio: x_{k+1} = next(x_k) from (x0, f0)
// until the sign class changes (converged), a NaN (not_finite), past(x) (no_bracket, at the
// last point) or max_steps (cap_reached, at the last point); the bracket is ordered lo <= hi.
template <class F, class Next, class Past>
Bracket march(F&& f, double x0, double f0, Next&& next, Past&& past, int max_steps) {
  Bracket b;
  double x_prev = x0, f_prev = f0;
  const auto close = [&](Status s, double x, double fx) {
    b.status = s;
    const bool above = x > x_prev;
    b.lo = above ? x_prev : x, b.f_lo = above ? f_prev : fx;
    b.hi = above ? x : x_prev, b.f_hi = above ? fx : f_prev;
    return b;
  };
  if (std::isnan(f0)) return close(Status::not_finite, x0, f0);
  for (int k = 0; k < max_steps; ++k) {
    const double x = next(x_prev);
    if (past(x)) return close(Status::no_bracket, x_prev, f_prev);
    const double fx = f(x);
    ++b.evaluations;
    if (std::isnan(fx)) return close(Status::not_finite, x, fx);
    if (positive(fx) != positive(f_prev)) return close(Status::converged, x, fx);
    x_prev = x;
    f_prev = fx;
  }
  return close(Status::cap_reached, x_prev, f_prev);
}

}  // namespace detail

template <class F>
Bracket scan_geometric(F&& f, double start, double f_start, double first, double last, const ScanOptions& o) {
  detail::require(o.points >= 1, "ScanOptions::points must be at least 1");
  detail::require(first > 0 && std::isfinite(last) && first < last, "the scan needs 0 < first < last");
  detail::require(std::isfinite(start) && start < first, "the scan's start must be finite and below first");
  Bracket b;
  if (std::isnan(f_start)) {
    b.status = Status::not_finite;
    b.lo = b.hi = start;
    return b;
  }
  const auto x_of = [&](int i) { return first * std::pow(last / first, static_cast<double>(i) / o.points); };
  return detail::scan_points(f, x_of, 0, o.points, start, f_start, b);
}

template <class F>
Bracket scan_linear(F&& f, double first, double last, const ScanOptions& o) {
  detail::require(o.points >= 1, "ScanOptions::points must be at least 1");
  detail::check_interval(first, last);
  Bracket b;
  const double f_first = f(first);
  ++b.evaluations;
  if (std::isnan(f_first)) {
    b.status = Status::not_finite;
    b.lo = b.hi = first, b.f_lo = 0.0, b.f_hi = f_first;
    return b;
  }
  const auto x_of = [&](int i) { return first + (last - first) * (static_cast<double>(i) / o.points); };
  return detail::scan_points(f, x_of, 1, o.points, first, f_first, b);
}

template <class F>
Bracket bracket_by_growth(F&& f, double x0, double f0, double step, double limit, const GrowthOptions& o) {
  detail::require(o.growth > 1 && std::isfinite(o.growth), "GrowthOptions::growth must be finite and above 1");
  detail::require(o.max_steps >= 1, "GrowthOptions::max_steps must be at least 1");
  detail::require(std::isfinite(x0) && std::isfinite(step) && step != 0, "the start and step must be finite, step nonzero");
  detail::require(!std::isnan(limit) && (step > 0 ? limit > x0 : limit < x0), "the limit must lie in the step's direction");
  double h = step;
  const auto next = [&](double x) {
    const double x_next = x + h;
    h *= o.growth;
    return x_next;
  };
  const auto past = [&](double x) { return step > 0 ? x > limit : x < limit; };
  return detail::march(f, x0, f0, next, past, o.max_steps);
}

template <class F>
Bracket bracket_by_ratio(F&& f, double x0, double f0, double limit, const RatioOptions& o) {
  const bool up = o.ratio > 1;
  detail::require(o.ratio > 0 && o.ratio != 1 && std::isfinite(o.ratio), "RatioOptions::ratio must be finite, above 0, not 1");
  detail::require(!up || (std::isfinite(o.max_ratio) && o.max_ratio >= o.ratio), "RatioOptions::max_ratio must be finite and >= ratio");
  detail::require(o.max_steps >= 1, "RatioOptions::max_steps must be at least 1");
  detail::require(std::isfinite(x0) && x0 > 0, "the start must be finite and above 0");
  detail::require(!std::isnan(limit), "the limit must not be NaN");
  double r = o.ratio;
  const auto next = [&](double x) {
    const double x_next = x * r;
    if (up) r = std::min(1.0 + 2.0 * (r - 1.0), o.max_ratio);
    return x_next;
  };
  const auto past = [&](double x) { return up ? x > limit : x < limit; };
  return detail::march(f, x0, f0, next, past, o.max_steps);
}

namespace detail {

// The bisection loop: side(m) is 0 when m joins the lower end, 1 the upper, -1 to stop
// (not_finite). r arrives with the ends set.
template <class S>
void bisect_loop(S&& side, Root& r, const BisectionOptions& o) {
  check_tolerance(o.x);
  require(o.max_iterations >= 1, "BisectionOptions::max_iterations must be at least 1");
  r.status = Status::cap_reached;
  for (int k = 0; k <= o.max_iterations; ++k) {
    const double m = 0.5 * (r.lo + r.hi);
    if (within(o.x, r.lo, r.hi) || !(m > r.lo && m < r.hi)) {  // within tolerance, or adjacent doubles
      r.status = Status::converged;
      break;
    }
    if (k == o.max_iterations) break;
    if (cancelled(o.cancel)) {
      r.status = Status::cancelled;
      break;
    }
    ++r.iterations;
    const int s = side(m);
    if (s < 0) {
      r.status = Status::not_finite;
      break;
    }
    (s == 0 ? r.lo : r.hi) = m;
  }
  r.x = 0.5 * (r.lo + r.hi);
}

}  // namespace detail

template <class P>
Root bisect_boundary(P&& pred, double a, bool in_a, double b, bool in_b, const BisectionOptions& o) {
  detail::check_interval(a, b);
  Root r;
  r.lo = a, r.hi = b;
  r.x = 0.5 * (a + b);
  if (in_a == in_b) return r;  // no_bracket
  detail::bisect_loop([&](double m) { return pred(m) == in_a ? 0 : 1; }, r, o);
  return r;
}

template <class F>
Root bisect(F&& f, double a, double fa, double b, double fb, const BisectionOptions& o) {
  detail::check_interval(a, b);
  Root r;
  r.lo = a, r.hi = b, r.f_lo = fa, r.f_hi = fb;
  r.x = 0.5 * (a + b);
  if (std::isnan(fa) || std::isnan(fb)) {
    r.status = Status::not_finite;
    return r;
  }
  const bool in_a = detail::positive(fa);
  if (in_a == detail::positive(fb)) return r;  // no_bracket
  detail::bisect_loop(
      [&](double m) {
        const double fm = f(m);
        if (std::isnan(fm)) return -1;
        const bool lower = detail::positive(fm) == in_a;
        (lower ? r.f_lo : r.f_hi) = fm;
        return lower ? 0 : 1;
      },
      r, o);
  return r;
}

template <class F>
Root illinois(F&& f, double a, double fa, double b, double fb, const IllinoisOptions& o) {
  detail::check_interval(std::min(a, b), std::max(a, b));
  detail::check_tolerance(o.x);
  detail::require(o.max_iterations >= 1, "IllinoisOptions::max_iterations must be at least 1");
  Root r;
  auto finish = [&](Status s, double x) {
    r.status = s;
    r.x = x;
    r.lo = std::min(a, b), r.hi = std::max(a, b);
    r.f_lo = a < b ? fa : fb, r.f_hi = a < b ? fb : fa;
    return r;
  };
  if (!std::isfinite(fa) || !std::isfinite(fb)) return finish(Status::not_finite, b);
  if (fa == 0.0) return finish(Status::converged, a);
  if (fb == 0.0) return finish(Status::converged, b);
  if ((fa < 0) == (fb < 0)) return finish(Status::no_bracket, b);
  double c = b;
  for (int it = 0; it < o.max_iterations; ++it) {
    c = (a * fb - b * fa) / (fb - fa);
    if (!(c > std::min(a, b) && c < std::max(a, b))) c = 0.5 * (a + b);
    const double fc = f(c);
    ++r.iterations;
    if (!std::isfinite(fc)) return finish(Status::not_finite, c);
    if (fc == 0.0) return finish(Status::converged, c);
    if ((fc < 0) != (fb < 0)) {
      a = b;
      fa = fb;
    } else {
      fa *= 0.5;
    }
    b = c;
    fb = fc;
    if (detail::within(o.x, std::min(a, b), std::max(a, b))) return finish(Status::converged, c);
  }
  return finish(Status::cap_reached, c);
}

namespace detail {

// The state of Dekker's scheme: the bracket, the two latest evaluations, and which end the
// last point replaced (0: none since the secant restarted, +1 hi, -1 lo).
struct DekkerState {
  double lo, hi, f_lo, f_hi;
  double x_last, f_last, x_before, f_before;
  int side = 0;
  bool up;  // hi's sign class
  void restart() { x_last = hi, f_last = f_hi, x_before = lo, f_before = f_lo, side = 0; }
  double next() const {
    double m = x_last - f_last * (x_last - x_before) / (f_last - f_before);  // secant
    if (!(m > lo && m < hi)) m = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);   // regula falsi
    if (!(m > lo && m < hi)) m = 0.5 * (lo + hi);
    return m;
  }
  // Takes f(m) = g into the bracket; returns the next secant correction.
  double take(double m, double g) {
    auto scale = [](double g_new, double g_old) {
      const double s = 1.0 - g_new / g_old;
      return s > 0 && std::isfinite(s) ? s : 0.5;
    };
    if (positive(g) == up) {
      if (side == 1) f_lo *= scale(g, f_hi);
      hi = m, f_hi = g, side = 1;
    } else {
      if (side == -1) f_hi *= scale(g, f_lo);
      lo = m, f_lo = g, side = -1;
    }
    x_before = x_last, f_before = f_last;
    x_last = m, f_last = g;
    return f_last * (x_last - x_before) / (f_last - f_before);
  }
};

}  // namespace detail

template <class F>
Root anderson_bjorck(F&& f, double a, double fa, double b, double fb, const AndersonBjorckOptions& o) {
  detail::check_interval(a, b);
  detail::check_tolerance(o.x);
  detail::require(o.max_iterations >= 1, "AndersonBjorckOptions::max_iterations must be at least 1");
  Root r;
  r.x = b;
  detail::DekkerState d{a, b, fa, fb, b, fb, a, fa, 0, detail::positive(fb)};
  auto finish = [&](Status s) {
    r.status = s;
    r.lo = d.lo, r.hi = d.hi, r.f_lo = d.f_lo, r.f_hi = d.f_hi;
    return r;
  };
  if (std::isnan(fa) || std::isnan(fb)) return finish(Status::not_finite);
  if (detail::positive(fa) == d.up) return finish(Status::no_bracket);
  const Tolerance& t = o.x;
  for (int it = 0; it < o.max_iterations; ++it) {
    if (detail::within(t, d.lo, d.hi)) return finish(Status::converged);
    const double m = d.next();
    const double g = f(m);
    ++r.iterations;
    r.x = m;
    if (std::isnan(g)) {
      if (!o.nan_past_root) return finish(Status::not_finite);
      d.hi = m, d.f_hi = d.up ? 1.0 : -1.0;
      d.restart();
      continue;
    }
    const bool through_finite = std::isfinite(g) && std::isfinite(d.f_last);
    const double correction = d.take(m, g);
    if (g == 0 || (through_finite && std::fabs(correction) <= t.abs + t.rel * std::max(t.scale, std::fabs(m))))
      return finish(Status::converged);
  }
  return finish(detail::within(t, d.lo, d.hi) ? Status::converged : Status::cap_reached);
}

template <class FdF>
Root newton_bounded(FdF&& fdf, double x0, double lo, double hi, const NewtonOptions& o) {
  detail::check_interval(lo, hi);
  detail::check_tolerance(o.step);
  detail::require(o.max_iterations >= 1, "NewtonOptions::max_iterations must be at least 1");
  detail::require(x0 >= lo && x0 <= hi, "Newton's start must lie inside its bounds");
  Root r;
  r.lo = lo, r.hi = hi;
  r.x = x0;
  r.status = Status::cap_reached;
  for (int it = 0; it < o.max_iterations; ++it) {
    const auto [y, dy] = fdf(r.x);
    ++r.iterations;
    if (!(std::isfinite(dy) && dy != 0.0) || !std::isfinite(y)) {
      r.status = Status::not_finite;
      break;
    }
    const double step = -y / dy;
    r.x = std::clamp(r.x + step, lo, hi);
    if (std::fabs(step) <= o.step.abs + o.step.rel * std::max(o.step.scale, std::fabs(r.x))) {
      r.status = Status::converged;
      break;
    }
  }
  return r;
}

namespace detail {

// Golden section minimising `cost`, NaN the worst.
template <class F>
Extremum golden(F&& cost, double lo, double hi, const GoldenOptions& o) {
  check_interval(lo, hi);
  check_tolerance(o.x);
  require(o.max_iterations >= 1, "GoldenOptions::max_iterations must be at least 1");
  auto better = [](double u, double v) { return !std::isnan(u) && (std::isnan(v) || u < v); };
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  Extremum e;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double c1 = cost(x1), c2 = cost(x2);
  e.evaluations = 2;
  e.status = Status::cap_reached;
  for (int it = 0; it < o.max_iterations; ++it) {
    if (within(o.x, lo, hi)) {
      e.status = Status::converged;
      break;
    }
    ++e.iterations;
    if (better(c1, c2)) {
      hi = x2, x2 = x1, c2 = c1;
      x1 = hi - g * (hi - lo);
      c1 = cost(x1);
    } else {
      lo = x1, x1 = x2, c1 = c2;
      x2 = lo + g * (hi - lo);
      c2 = cost(x2);
    }
    ++e.evaluations;
  }
  if (e.status == Status::cap_reached && within(o.x, lo, hi)) e.status = Status::converged;
  e.lo = lo, e.hi = hi;
  e.x = 0.5 * (lo + hi);
  const bool first = better(c1, c2) || (std::isnan(c2) && std::isnan(c1));
  e.best_x = first ? x1 : x2;
  e.best_f = first ? c1 : c2;
  return e;
}

}  // namespace detail

template <class F>
Extremum golden_minimize(F&& f, double lo, double hi, const GoldenOptions& o) {
  return detail::golden(f, lo, hi, o);
}

template <class F>
Extremum golden_maximize(F&& f, double lo, double hi, const GoldenOptions& o) {
  Extremum e = detail::golden([&](double x) { return -f(x); }, lo, hi, o);
  e.best_f = -e.best_f;
  return e;
}

}  // namespace rollres::core::roots
