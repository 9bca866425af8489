#include "core/roots.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rollres::core::roots {
namespace {

const double kPi = 3.14159265358979323846;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

// Known-answer problems, shared by every root finder below.
struct Problem {
  std::string name;
  std::function<double(double)> f;
  double a, b;   // a bracket
  double root;   // the boundary of {f > 0} in [a, b]
  bool continuous;
};

std::vector<Problem> problems() {
  return {
      {"sqrt2", [](double x) { return x * x - 2.0; }, 0.0, 2.0, std::sqrt(2.0), true},
      // cos x = x: the Dottie number, 0.739085133215160641655...
      {"dottie", [](double x) { return std::cos(x) - x; }, 0.0, 1.0, 0.7390851332151607, true},
      {"cubic_at_pi", [](double x) { return (x - kPi) * (x * x + 1.0); }, -10.0, 10.0, kPi, true},
      // Steep: the root of exp(x) - 1e6 at ln(1e6).
      {"exp", [](double x) { return std::exp(x) - 1e6; }, 0.0, 30.0, std::log(1e6), true},
      // A step at pi/4: the root is the jump.
      {"step", [](double x) { return x < kPi / 4 ? -1.0 : 2.0; }, 0.0, 3.0, kPi / 4, false},
      // A pole at 1: 1/(x - 1) changes sign there without passing zero.
      {"pole", [](double x) { return 1.0 / (x - 1.0); }, 0.0, 3.0, 1.0, false},
      // Flat at zero on [1, 2]: zero counts with the negatives, so the root is 2.
      {"flat_zero", [](double x) { return x < 1.0 ? x - 1.0 : (x <= 2.0 ? 0.0 : x - 2.0); }, 0.0, 5.0, 2.0, true},
      // Decreasing: the class changes from positive to not positive at 0.5.
      {"decreasing", [](double x) { return 0.5 - x; }, -3.0, 1.0, 0.5, true},
  };
}

TEST(RootsBisect, FindsEveryKnownRootToTheBracketsEnd) {
  for (const Problem& p : problems()) {
    SCOPED_TRACE(p.name);
    const Root r = bisect(p.f, p.a, p.f(p.a), p.b, p.f(p.b));
    EXPECT_EQ(r.status, Status::converged);
    // Default tolerance: until the bracket is two adjacent doubles around the boundary.
    EXPECT_LE(r.hi - r.lo, 4 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::fabs(p.root)));
    EXPECT_LE(r.lo, p.root * (1 + 1e-15) + 1e-300);
    EXPECT_GE(r.hi, p.root * (1 - 1e-15) - 1e-300);
    EXPECT_NEAR(r.x, p.root, 1e-14 * std::max(1.0, std::fabs(p.root)));
    // The ends keep their classes, with the values f had there.
    EXPECT_NE(r.f_lo > 0, r.f_hi > 0);
    EXPECT_EQ(r.f_lo, p.f(r.lo));
    EXPECT_EQ(r.f_hi, p.f(r.hi));
  }
}

TEST(RootsBisect, StopsOnTheToleranceAndTheCap) {
  const auto f = [](double x) { return x * x - 2.0; };
  BisectionOptions o;
  o.x = {1e-6, 0.0};
  const Root r = bisect(f, 0.0, -2.0, 2.0, 2.0, o);
  EXPECT_EQ(r.status, Status::converged);
  EXPECT_LE(r.hi - r.lo, 1e-6);
  EXPECT_GT(r.hi - r.lo, 0.5e-6);  // halving stops at the first width within it
  EXPECT_EQ(r.iterations, 21);     // 2 / 2^21 < 1e-6 < 2 / 2^20
  EXPECT_NEAR(r.x, std::sqrt(2.0), 1e-6);

  BisectionOptions capped;
  capped.max_iterations = 10;
  const Root c = bisect(f, 0.0, -2.0, 2.0, 2.0, capped);
  EXPECT_EQ(c.status, Status::cap_reached);
  EXPECT_EQ(c.iterations, 10);
  EXPECT_DOUBLE_EQ(c.hi - c.lo, 2.0 / 1024);
  EXPECT_LT(c.lo, std::sqrt(2.0));
  EXPECT_GT(c.hi, std::sqrt(2.0));
}

TEST(RootsBisect, ReportsNoBracketAndNaN) {
  const auto f = [](double x) { return x * x + 1.0; };
  EXPECT_EQ(bisect(f, -1.0, 2.0, 1.0, 2.0).status, Status::no_bracket);
  // Zero at an end counts with the negatives.
  const auto id = [](double x) { return x; };
  const Root z = bisect(id, 0.0, 0.0, 1.0, 1.0);  // 0 vs 1: the boundary is 0
  EXPECT_EQ(z.status, Status::converged);          // the default cap lets any bracket close (here at denormals)
  EXPECT_EQ(z.lo, 0.0);
  EXPECT_EQ(z.hi, std::numeric_limits<double>::denorm_min());
  const auto nan_inside = [](double x) { return x > 0.4 && x < 0.6 ? kNaN : x - 0.5; };
  const Root n = bisect(nan_inside, 0.0, -0.5, 1.0, 0.5);
  EXPECT_EQ(n.status, Status::not_finite);
  EXPECT_EQ(n.lo, 0.0);
  EXPECT_EQ(n.hi, 1.0);
  EXPECT_EQ(bisect(f, 0.0, kNaN, 1.0, 1.0).status, Status::not_finite);
}

TEST(RootsBisect, MisuseThrows) {
  const auto f = [](double x) { return x; };
  EXPECT_THROW(bisect(f, 1.0, 1.0, -1.0, -1.0), std::invalid_argument);  // reversed
  EXPECT_THROW(bisect(f, 1.0, 1.0, 1.0, 1.0), std::invalid_argument);    // empty
  EXPECT_THROW(bisect(f, -std::numeric_limits<double>::infinity(), -1.0, 1.0, 1.0), std::invalid_argument);
  BisectionOptions o;
  o.x.rel = -1.0;
  EXPECT_THROW(bisect(f, -1.0, -1.0, 1.0, 1.0, o), std::invalid_argument);
  o = {};
  o.max_iterations = 0;
  EXPECT_THROW(bisect(f, -1.0, -1.0, 1.0, 1.0, o), std::invalid_argument);
}

TEST(RootsBisect, TheScaleFloorsTheRelativeTolerance) {
  // Root at 1e-3: rel 1e-6 against max(1, |x|) is 1e-6 absolute here, where rel alone would
  // shrink the bracket to ~1e-9.
  const auto f = [](double x) { return x - 1e-3; };
  BisectionOptions o;
  o.x = {0.0, 1e-6, 1.0};
  const Root r = bisect(f, -1.0, f(-1.0), 1.0, f(1.0), o);
  EXPECT_EQ(r.status, Status::converged);
  EXPECT_LE(r.hi - r.lo, 1e-6);
  EXPECT_GT(r.hi - r.lo, 0.5e-6);
  EXPECT_EQ(r.iterations, 21);  // 2 / 2^21 < 1e-6 < 2 / 2^20
  EXPECT_NEAR(r.x, 1e-3, 1e-6);
  // Far from zero |x| rules: at 1000 the same rel gives a bracket within 1e-3.
  const auto g = [](double x) { return x - 1000.5; };
  const Root big = bisect(g, 0.0, g(0.0), 2048.0, g(2048.0), o);
  EXPECT_LE(big.hi - big.lo, 1e-6 * big.hi);
  EXPECT_GT(big.hi - big.lo, 0.5e-6 * big.hi);
  EXPECT_NEAR(big.x, 1000.5, 1e-3);
  o.x.scale = -1.0;
  EXPECT_THROW(bisect(f, -1.0, f(-1.0), 1.0, f(1.0), o), std::invalid_argument);
}

TEST(RootsBisect, StopsBeforeTheNextEvaluationWhenCancelled) {
  std::atomic<bool> cancel{false};
  int calls = 0;
  const auto f = [&](double x) {
    if (++calls == 5) cancel = true;
    return x * x - 2.0;
  };
  BisectionOptions o;
  o.cancel = &cancel;
  const Root r = bisect(f, 0.0, -2.0, 2.0, 2.0, o);
  EXPECT_EQ(r.status, Status::cancelled);
  EXPECT_EQ(r.iterations, 5);
  EXPECT_EQ(calls, 5);
  EXPECT_DOUBLE_EQ(r.hi - r.lo, 2.0 / 32);  // the bracket of the five halvings made
  EXPECT_LT(r.lo, std::sqrt(2.0));
  EXPECT_GT(r.hi, std::sqrt(2.0));
  // Set before the search: no evaluation.
  const Root none = bisect_boundary([](double x) { return x > 1.0; }, 0.0, false, 2.0, true, o);
  EXPECT_EQ(none.status, Status::cancelled);
  EXPECT_EQ(none.iterations, 0);
}

TEST(RootsBisectBoundary, FindsAPredicatesEdge) {
  // The smallest integer-valued floor(x) >= 3 starts at x = 3: a boundary, not a root.
  const auto pred = [](double x) { return std::floor(x) >= 3.0; };
  const Root r = bisect_boundary(pred, 0.0, false, 10.0, true);
  EXPECT_EQ(r.status, Status::converged);
  EXPECT_LT(r.lo, 3.0);
  EXPECT_GE(r.hi, 3.0);
  EXPECT_NEAR(r.x, 3.0, 1e-15);
  // The predicate may be true at the lower end.
  const Root d = bisect_boundary([](double x) { return x < 0.25; }, 0.0, true, 1.0, false);
  EXPECT_NEAR(d.x, 0.25, 1e-15);
  EXPECT_EQ(bisect_boundary(pred, 0.0, true, 1.0, true).status, Status::no_bracket);
}

TEST(RootsIllinois, FindsEveryKnownRoot) {
  for (const Problem& p : problems()) {
    SCOPED_TRACE(p.name);
    // A jump or a pole costs the Illinois method its superlinear convergence: more steps
    // than bisection (88 for the pole).
    IllinoisOptions o;
    if (!p.continuous) o.max_iterations = 200;
    const Root r = illinois(p.f, p.a, p.f(p.a), p.b, p.f(p.b), o);
    if (p.name == "flat_zero") {
      // Illinois stops on an exact zero: any point of the flat part is a root of f.
      EXPECT_EQ(r.status, Status::converged);
      EXPECT_EQ(p.f(r.x), 0.0);
      EXPECT_GE(r.x, 1.0);
      EXPECT_LE(r.x, 2.0);
      continue;
    }
    EXPECT_EQ(r.status, Status::converged);
    EXPECT_NEAR(r.x, p.root, 1e-12 * std::max(1.0, std::fabs(p.root)));
    if (p.continuous) {  // fewer steps than bisection to the same tolerance
      BisectionOptions bo;
      bo.x = o.x;
      EXPECT_LT(r.iterations, bisect(p.f, p.a, p.f(p.a), p.b, p.f(p.b), bo).iterations);
    }
  }
}

TEST(RootsIllinois, BeatsBisectionOnSmoothFunctions) {
  const auto f = [](double x) { return std::cos(x) - x; };
  IllinoisOptions io;
  BisectionOptions bo;
  bo.x = io.x;
  const Root a = illinois(f, 0.0, f(0.0), 1.0, f(1.0), io);
  const Root b = bisect(f, 0.0, f(0.0), 1.0, f(1.0), bo);
  EXPECT_EQ(a.status, Status::converged);
  EXPECT_EQ(b.status, Status::converged);
  EXPECT_NEAR(a.x, b.x, 1e-12);
  EXPECT_LT(a.iterations * 3, b.iterations);
}

TEST(RootsIllinois, EndsAtZeroAndOutcomes) {
  const auto f = [](double x) { return x - 1.0; };
  EXPECT_EQ(illinois(f, 1.0, 0.0, 2.0, 1.0).x, 1.0);
  EXPECT_EQ(illinois(f, 0.0, -1.0, 1.0, 0.0).x, 1.0);
  EXPECT_EQ(illinois(f, 2.0, 1.0, 3.0, 2.0).status, Status::no_bracket);
  // The ends may come in either order.
  const Root rev = illinois([](double x) { return x * x - 2.0; }, 2.0, 2.0, 0.0, -2.0);
  EXPECT_EQ(rev.status, Status::converged);
  EXPECT_NEAR(rev.x, std::sqrt(2.0), 1e-13);
  EXPECT_LE(rev.lo, rev.hi);
  IllinoisOptions capped;
  capped.max_iterations = 2;
  const Root c = illinois([](double x) { return std::exp(x) - 1e6; }, 0.0, -1e6 + 1, 30.0, std::exp(30.0) - 1e6, capped);
  EXPECT_EQ(c.status, Status::cap_reached);
  EXPECT_EQ(c.iterations, 2);
  EXPECT_EQ(illinois([](double x) { return x > 0.3 ? kNaN : -1.0; }, 0.0, -1.0, 1.0, 1.0).status, Status::not_finite);
  EXPECT_THROW(illinois(f, 1.0, 0.0, 1.0, 0.0), std::invalid_argument);
}

TEST(RootsScan, FindsTheFirstChangeOnAGeometricGrid) {
  // Two roots, 0.01 and 0.5: the scan brackets the first.
  const auto f = [](double x) { return (x - 0.01) * (x - 0.5); };
  ScanOptions o;
  o.points = 60;
  const Bracket b = scan_geometric(f, 0.0, f(0.0), 1e-6, 1.0, o);
  EXPECT_EQ(b.status, Status::converged);
  EXPECT_LT(b.lo, 0.01);
  EXPECT_GT(b.hi, 0.01);
  EXPECT_NEAR(b.hi / b.lo, std::pow(1e6, 1.0 / 60), 1e-12);  // neighbours on the grid
  EXPECT_EQ(b.f_lo, f(b.lo));
  EXPECT_EQ(b.f_hi, f(b.hi));
  // A change between the start and the first point.
  const Bracket s = scan_geometric([](double x) { return x - 1e-9; }, 0.0, -1e-9, 1e-6, 1.0);
  EXPECT_EQ(s.status, Status::converged);
  EXPECT_EQ(s.lo, 0.0);
  EXPECT_EQ(s.hi, 1e-6);
  EXPECT_EQ(s.evaluations, 1);
  const Bracket none = scan_geometric([](double x) { return x + 1.0; }, 0.0, 1.0, 1e-6, 1.0, o);
  EXPECT_EQ(none.status, Status::no_bracket);
  EXPECT_EQ(none.evaluations, 61);
  EXPECT_EQ(scan_geometric([](double x) { return x > 0.1 ? kNaN : -1.0; }, 0.0, -1.0, 1e-6, 1.0).status,
            Status::not_finite);
  EXPECT_THROW(scan_geometric(f, 0.0, 1.0, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(scan_geometric(f, 2e-6, 1.0, 1e-6, 1.0), std::invalid_argument);
  o.points = 0;
  EXPECT_THROW(scan_geometric(f, 0.0, 1.0, 1e-6, 1.0, o), std::invalid_argument);
}

TEST(RootsScan, FindsTheFirstChangeOnAUniformGrid) {
  // sin x on [0.05, 9.95] every 0.1: roots at pi, 2 pi, 3 pi; the scan brackets pi.
  const auto f = [](double x) { return std::sin(x); };
  ScanOptions o;
  o.points = 99;
  const Bracket b = scan_linear(f, 0.05, 9.95, o);
  EXPECT_EQ(b.status, Status::converged);
  EXPECT_LT(b.lo, kPi);
  EXPECT_GT(b.hi, kPi);
  EXPECT_NEAR(b.lo, 3.05, 1e-14);  // neighbours on the grid 0.05 + 0.1 i
  EXPECT_NEAR(b.hi, 3.15, 1e-14);
  EXPECT_EQ(b.evaluations, 32);
  EXPECT_EQ(b.f_lo, f(b.lo));
  EXPECT_EQ(b.f_hi, f(b.hi));
  // A step: the jump at 0.42 is bracketed by the grid points around it.
  const Bracket j = scan_linear([](double x) { return x < 0.42 ? -1.0 : 1.0; }, 0.0, 1.0, {10});
  EXPECT_EQ(j.status, Status::converged);
  EXPECT_NEAR(j.lo, 0.4, 1e-15);
  EXPECT_NEAR(j.hi, 0.5, 1e-15);
  // Flat at zero up to 0.6, then positive: zero counts with the negatives, the change is at the flat part's end.
  const Bracket flat = scan_linear([](double x) { return x <= 0.6 ? 0.0 : x - 0.6; }, 0.0, 1.0, {10});
  EXPECT_EQ(flat.status, Status::converged);
  EXPECT_NEAR(flat.lo, 0.6, 1e-15);
  EXPECT_NEAR(flat.hi, 0.7, 1e-15);
  const Bracket none = scan_linear([](double x) { return x + 1.0; }, 0.0, 1.0, {10});
  EXPECT_EQ(none.status, Status::no_bracket);
  EXPECT_EQ(none.evaluations, 11);
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_EQ(none.hi, 1.0);
  EXPECT_EQ(scan_linear([](double x) { return x > 0.3 ? kNaN : -1.0; }, 0.0, 1.0, {10}).status, Status::not_finite);
  EXPECT_THROW(scan_linear(f, 1.0, 0.0), std::invalid_argument);
  o.points = 0;
  EXPECT_THROW(scan_linear(f, 0.0, 1.0, o), std::invalid_argument);
}

TEST(RootsAndersonBjorck, FindsEveryKnownRoot) {
  for (const Problem& p : problems()) {
    if (p.name == "exp") continue;  // its limit: RootsAndersonBjorck.AFarFromLinearFunctionCanExhaustTheCap
    SCOPED_TRACE(p.name);
    const Root r = anderson_bjorck(p.f, p.a, p.f(p.a), p.b, p.f(p.b), {{1e-12, 1e-12}, 200});
    EXPECT_EQ(r.status, Status::converged);
    if (p.name == "flat_zero") {
      EXPECT_EQ(p.f(r.x), 0.0);  // an exact zero stops it: any point of the flat part
      EXPECT_GE(r.x, 1.0);
      EXPECT_LE(r.x, 2.0);
    } else {
      EXPECT_NEAR(r.x, p.root, 1e-9 * std::max(1.0, std::fabs(p.root)));
    }
    EXPECT_LE(r.lo, r.x);
    EXPECT_GE(r.hi, r.x);
  }
}

TEST(RootsAndersonBjorck, BeatsBisectionOnSmoothFunctions) {
  for (const Problem& p : problems()) {
    if (!p.continuous || p.name == "flat_zero" || p.name == "exp") continue;
    SCOPED_TRACE(p.name);
    const Tolerance t{0.0, 1e-12};
    const Root ab = anderson_bjorck(p.f, p.a, p.f(p.a), p.b, p.f(p.b), {t, 100});
    const Root bi = bisect(p.f, p.a, p.f(p.a), p.b, p.f(p.b), {t, 2100});
    EXPECT_EQ(ab.status, Status::converged);
    EXPECT_NEAR(ab.x, p.root, 1e-10 * std::max(1.0, std::fabs(p.root)));
    EXPECT_LT(ab.iterations, bi.iterations / 2);
  }
}

TEST(RootsAndersonBjorck, AFarFromLinearFunctionCanExhaustTheCap) {
  // exp(x) - 1e6 on [0, 30]: the secant through two points near 0 lands by 30, and back; the
  // documented limit (illinois() and bisect() find this root).
  const auto f = [](double x) { return std::exp(x) - 1e6; };
  const Root r = anderson_bjorck(f, 0.0, f(0.0), 30.0, f(30.0), {{1e-12, 1e-12}, 100});
  EXPECT_EQ(r.status, Status::cap_reached);
  EXPECT_LT(r.lo, std::log(1e6));
  EXPECT_GT(r.hi, std::log(1e6));
  EXPECT_EQ(illinois(f, 0.0, f(0.0), 30.0, f(30.0)).status, Status::converged);
}

TEST(RootsAndersonBjorck, AnInfiniteValueIsNoConvergence) {
  // -inf below 0.3 (unbounded), x - 0.7 above: the correction through -inf is zero, which
  // must not stop the search at the next point.
  const auto f = [](double x) { return x < 0.3 ? -std::numeric_limits<double>::infinity() : x - 0.7; };
  const Root r = anderson_bjorck(f, 0.0, f(0.0), 1.0, f(1.0), {{0.0, 1e-12}, 100});
  EXPECT_EQ(r.status, Status::converged);
  EXPECT_NEAR(r.x, 0.7, 1e-11);
}

TEST(RootsAndersonBjorck, NaNPastTheRootShrinksTheBracketFromAbove) {
  // f = x^3 - 1 up to 1.5, undefined above: the root 1 is found from a bracket reaching 4.
  const auto f = [](double x) { return x > 1.5 ? kNaN : x * x * x - 1.0; };
  AndersonBjorckOptions o;
  o.nan_past_root = true;
  const Root r = anderson_bjorck(f, 0.0, -1.0, 4.0, 1.0, o);
  EXPECT_EQ(r.status, Status::converged);
  EXPECT_NEAR(r.x, 1.0, 1e-11);
  EXPECT_LE(r.hi, 2.0);  // the NaN at 2 (the first regula falsi point) became the upper end
  EXPECT_TRUE(std::isfinite(r.f_hi));
  // Without it a NaN stops the search.
  o.nan_past_root = false;
  EXPECT_EQ(anderson_bjorck(f, 0.0, -1.0, 4.0, 1.0, o).status, Status::not_finite);
  // A decreasing f (hi not positive): the NaN end takes hi's class, -1.
  const auto d = [](double x) { return x > 1.5 ? kNaN : 1.0 - x * x * x; };
  o.nan_past_root = true;
  const Root rd = anderson_bjorck(d, 0.0, 1.0, 4.0, -1.0, o);
  EXPECT_EQ(rd.status, Status::converged);
  EXPECT_NEAR(rd.x, 1.0, 1e-11);
}

TEST(RootsAndersonBjorck, OutcomesAndMisuse) {
  const auto f = [](double x) { return x * x + 1.0; };
  EXPECT_EQ(anderson_bjorck(f, -1.0, 2.0, 1.0, 2.0).status, Status::no_bracket);
  EXPECT_EQ(anderson_bjorck(f, -1.0, kNaN, 1.0, 2.0).status, Status::not_finite);
  const auto g = [](double x) { return x * x * x - 2.0; };
  const Root c = anderson_bjorck(g, 0.0, -2.0, 2.0, 6.0, {{0.0, 0.0}, 3});
  EXPECT_EQ(c.status, Status::cap_reached);
  EXPECT_EQ(c.iterations, 3);
  // Already within the tolerance: no evaluation, x is b.
  const Root w = anderson_bjorck(g, 1.25, g(1.25), 1.26, g(1.26), {{0.1, 0.0}, 10});
  EXPECT_EQ(w.status, Status::converged);
  EXPECT_EQ(w.iterations, 0);
  EXPECT_EQ(w.x, 1.26);
  EXPECT_THROW(anderson_bjorck(g, 1.0, -1.0, 0.0, -2.0), std::invalid_argument);
  EXPECT_THROW(anderson_bjorck(g, 0.0, -2.0, 2.0, 6.0, {{0.0, 0.0}, 0}), std::invalid_argument);
}

TEST(RootsNewton, ConvergesQuadraticallyInsideItsBounds) {
  const auto sq = [](double x) { return std::pair{x * x - 2.0, 2.0 * x}; };
  const Root r = newton_bounded(sq, 1.0, 0.0, 2.0);
  EXPECT_EQ(r.status, Status::converged);
  EXPECT_NEAR(r.x, std::sqrt(2.0), 1e-15);
  EXPECT_LE(r.iterations, 7);
  // The maximum of sin on [1, 2] as the zero of its slope; the curvature must be negative.
  const auto slope = [](double x) {
    const double c = -std::sin(x);
    return std::pair{std::cos(x), c < 0 ? c : kNaN};
  };
  const Root m = newton_bounded(slope, 1.1, 1.0, 2.0);
  EXPECT_EQ(m.status, Status::converged);
  EXPECT_NEAR(m.x, kPi / 2, 1e-14);
  // From a minimum's side (curvature positive) it stops where it starts.
  const Root at_min = newton_bounded(slope, 4.5, 4.0, 5.0);
  EXPECT_EQ(at_min.status, Status::not_finite);
  EXPECT_EQ(at_min.x, 4.5);
  EXPECT_EQ(at_min.iterations, 1);
}

TEST(RootsNewton, TheBoundsHoldWhereNewtonWouldDiverge) {
  // atan from 1.5 diverges unbounded (|x0| > 1.39); clamped to [-10, 10] it never leaves them.
  std::vector<double> seen;
  const auto f = [&](double x) {
    seen.push_back(x);
    return std::pair{std::atan(x), 1.0 / (1.0 + x * x)};
  };
  const Root r = newton_bounded(f, 1.5, -10.0, 10.0, {{1e-13, 0.0}, 20});
  EXPECT_EQ(r.status, Status::cap_reached);
  EXPECT_EQ(r.iterations, 20);
  for (double x : seen) {
    EXPECT_GE(x, -10.0);
    EXPECT_LE(x, 10.0);
  }
  // A flat function (zero derivative) and a jump (infinite derivative) stop it.
  EXPECT_EQ(newton_bounded([](double) { return std::pair{1.0, 0.0}; }, 0.5, 0.0, 1.0).status, Status::not_finite);
  const auto jump = [](double x) {
    return std::pair{x < 0.3 ? -1.0 : 1.0, std::numeric_limits<double>::infinity()};
  };
  EXPECT_EQ(newton_bounded(jump, 0.5, 0.0, 1.0).status, Status::not_finite);
  EXPECT_THROW(newton_bounded(f, 2.0, 0.0, 1.0), std::invalid_argument);  // the start outside its bounds
}

TEST(RootsRatio, StepsByAGrowingRatioUpAndAConstantOneDown) {
  // Up from 1 towards the root 10 with ratio 1.25 growing back to 2: 1.25, then x 1.5 = 1.875,
  // then x 2: 3.75, 7.5, 15: the bracket [7.5, 15].
  std::vector<double> seen;
  const auto f = [&](double x) {
    seen.push_back(x);
    return x - 10.0;
  };
  const Bracket b = bracket_by_ratio(f, 1.0, -9.0, 1e3, {1.25, 2.0, 60});
  EXPECT_EQ(b.status, Status::converged);
  EXPECT_EQ(seen, (std::vector<double>{1.25, 1.875, 3.75, 7.5, 15.0}));
  EXPECT_EQ(b.lo, 7.5);
  EXPECT_EQ(b.hi, 15.0);
  EXPECT_EQ(b.f_lo, -2.5);
  EXPECT_EQ(b.evaluations, 5);
  // Down by 1/4 from 1 to the step at 0.01: 0.25, 0.0625, 0.015625, 0.00390625.
  const auto step = [](double x) { return x < 0.01 ? 1.0 : -1.0; };
  const Bracket d = bracket_by_ratio(step, 1.0, -1.0, 0.0, {0.25, 0.25, 60});
  EXPECT_EQ(d.status, Status::converged);
  EXPECT_EQ(d.lo, 0.00390625);
  EXPECT_EQ(d.hi, 0.015625);
  // Flat at zero below 0.5, then positive: zero counts with the negatives, so going down from
  // 2 (1, then 0.5) the class changes at the flat part's edge, 0.5.
  const auto flat = [](double x) { return x < 0.5 ? 0.0 : x - 0.5; };
  const Bracket z = bracket_by_ratio(flat, 2.0, 1.5, 0.0, {0.5, 0.5, 60});
  EXPECT_EQ(z.status, Status::converged);
  EXPECT_EQ(z.lo, 0.5);
  EXPECT_EQ(z.hi, 1.0);
}

TEST(RootsRatio, OutcomesAndMisuse) {
  const auto never = [](double x) { return -1.0 - x; };
  const Bracket lim = bracket_by_ratio(never, 1.0, -2.0, 100.0, {2.0, 2.0, 60});
  EXPECT_EQ(lim.status, Status::no_bracket);  // 128 would pass the limit
  EXPECT_EQ(lim.evaluations, 6);              // 2 .. 64
  EXPECT_EQ(lim.hi, 64.0);
  const Bracket cap = bracket_by_ratio(never, 1.0, -2.0, 1e300, {2.0, 2.0, 5});
  EXPECT_EQ(cap.status, Status::cap_reached);
  EXPECT_EQ(cap.lo, 32.0);  // the last point evaluated
  const Bracket n = bracket_by_ratio([](double x) { return x > 3 ? kNaN : -1.0; }, 1.0, -1.0, 1e3);
  EXPECT_EQ(n.status, Status::not_finite);
  EXPECT_EQ(n.hi, 4.0);
  EXPECT_THROW(bracket_by_ratio(never, 1.0, -2.0, 10.0, {1.0, 2.0, 5}), std::invalid_argument);
  EXPECT_THROW(bracket_by_ratio(never, 1.0, -2.0, 10.0, {3.0, 2.0, 5}), std::invalid_argument);
  // A start at or past the limit: the first step passes it.
  const Bracket past = bracket_by_ratio(never, 1.0, -2.0, 0.5, {2.0, 2.0, 5});
  EXPECT_EQ(past.status, Status::no_bracket);
  EXPECT_EQ(past.evaluations, 0);
  EXPECT_THROW(bracket_by_ratio(never, 1.0, -2.0, kNaN, {2.0, 2.0, 5}), std::invalid_argument);
  EXPECT_THROW(bracket_by_ratio(never, 0.0, -2.0, 10.0, {2.0, 2.0, 5}), std::invalid_argument);
}

TEST(RootsGrowth, StepsOutGeometrically) {
  const auto f = [](double x) { return x - 100.0; };
  // 0 + 1, 3, 7, 15, 31, 63, 127: steps 1, 2, 4, ...
  const Bracket b = bracket_by_growth(f, 0.0, -100.0, 1.0, 1e9);
  EXPECT_EQ(b.status, Status::converged);
  EXPECT_EQ(b.lo, 63.0);
  EXPECT_EQ(b.hi, 127.0);
  EXPECT_EQ(b.evaluations, 7);
  EXPECT_EQ(bracket_by_growth(f, 0.0, -100.0, 1.0, 50.0).status, Status::no_bracket);
  GrowthOptions o;
  o.max_steps = 3;
  EXPECT_EQ(bracket_by_growth(f, 0.0, -100.0, 1.0, 1e9, o).status, Status::cap_reached);
  // Downward, with growth 3: 200 - 1, -3, -9, -27, -81: 199, 196, 187, 160, 79.
  o = {};
  o.growth = 3.0;
  const Bracket d = bracket_by_growth(f, 200.0, 100.0, -1.0, -1e9, o);
  EXPECT_EQ(d.status, Status::converged);
  EXPECT_EQ(d.lo, 79.0);
  EXPECT_EQ(d.hi, 160.0);
  EXPECT_LT(d.f_lo, 0.0);
  EXPECT_GT(d.f_hi, 0.0);
  // The bracket feeds the root finders.
  const Root r = illinois(f, d.lo, d.f_lo, d.hi, d.f_hi);
  EXPECT_NEAR(r.x, 100.0, 1e-11);
  o.growth = 1.0;
  EXPECT_THROW(bracket_by_growth(f, 0.0, -100.0, 1.0, 1e9, o), std::invalid_argument);
  EXPECT_THROW(bracket_by_growth(f, 0.0, -100.0, 1.0, -5.0), std::invalid_argument);  // limit behind
  EXPECT_THROW(bracket_by_growth(f, 0.0, -100.0, 0.0, 5.0), std::invalid_argument);
}

TEST(RootsGolden, FindsKnownExtrema) {
  const Extremum m = golden_minimize([](double x) { return (x - 1.0) * (x - 1.0) + 2.0; }, 0.0, 3.0);
  EXPECT_EQ(m.status, Status::converged);
  // A smooth minimum is located to about sqrt(eps) in x at best; the tolerance is 1e-10 rel.
  EXPECT_NEAR(m.x, 1.0, 1e-7);
  EXPECT_NEAR(m.best_f, 2.0, 1e-14);
  EXPECT_LE(m.hi - m.lo, 1e-10 * 3.0);
  const Extremum s = golden_maximize([](double x) { return std::sin(x); }, 0.0, 3.0);
  EXPECT_EQ(s.status, Status::converged);
  EXPECT_NEAR(s.x, kPi / 2, 1e-7);
  EXPECT_NEAR(s.best_f, 1.0, 1e-14);
  // A kink (not differentiable): located to the tolerance itself.
  const Extremum v = golden_minimize([](double x) { return std::fabs(x - 0.3); }, 0.0, 1.0);
  EXPECT_NEAR(v.x, 0.3, 1e-9);
  // A jump at the minimum: f = x on [0.3, 1], 1 + x below; the infimum's point is 0.3.
  const Extremum j = golden_minimize([](double x) { return x < 0.3 ? 1.0 + x : x; }, 0.0, 1.0);
  EXPECT_NEAR(j.x, 0.3, 1e-9);
  EXPECT_GE(j.best_x, 0.3);
}

TEST(RootsGolden, FlatNaNAndCaps) {
  // Flat: converges on the bracket's width; any point is a minimum.
  const Extremum flat = golden_minimize([](double) { return 5.0; }, -1.0, 1.0);
  EXPECT_EQ(flat.status, Status::converged);
  EXPECT_EQ(flat.best_f, 5.0);
  // NaN counts as the worst: the minimum of (x-1)^2 where f is NaN beyond 2.
  const Extremum n = golden_minimize([](double x) { return x > 2.0 ? kNaN : (x - 1.0) * (x - 1.0); }, 0.0, 3.0);
  EXPECT_NEAR(n.x, 1.0, 1e-7);
  GoldenOptions o;
  o.max_iterations = 10;
  const Extremum c = golden_minimize([](double x) { return x * x; }, -1.0, 2.0, o);
  EXPECT_EQ(c.status, Status::cap_reached);
  EXPECT_EQ(c.iterations, 10);
  EXPECT_EQ(c.evaluations, 12);
  EXPECT_NEAR(c.hi - c.lo, 3.0 * std::pow(0.5 * (std::sqrt(5.0) - 1.0), 10), 1e-12);
  EXPECT_THROW(golden_minimize([](double x) { return x; }, 1.0, 0.0), std::invalid_argument);
  o.x.abs = -1;
  EXPECT_THROW(golden_minimize([](double x) { return x; }, 0.0, 1.0, o), std::invalid_argument);
}

TEST(RootsStatus, Names) {
  EXPECT_STREQ(to_string(Status::converged), "converged");
  EXPECT_STREQ(to_string(Status::no_bracket), "no_bracket");
  EXPECT_STREQ(to_string(Status::cap_reached), "cap_reached");
  EXPECT_STREQ(to_string(Status::not_finite), "not_finite");
  EXPECT_STREQ(to_string(Status::cancelled), "cancelled");
}

}  // namespace
}  // namespace rollres::core::roots
