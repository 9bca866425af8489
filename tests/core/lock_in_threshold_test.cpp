// The dynamic lock-in threshold (core/lock_in_threshold.hpp) against independent truths:
// - at constant conditions, started in the steady resonant state, the threshold at the worst
//   orientation brackets the steady requirement of the self-trim form (docs/physics.md §4,
//   the positive root of K2 dcg^2 - K1 dcg + D = 0): the ±20% test of
//   tests/core/steady_dynamics_test.cpp, closed to the bisection's tolerance;
// - the trim direction of a C_m0 alone is theta_m (docs/physics.md §1);
// - a search that cannot lock in reports no_lock_in_below, a raised cancel flag stops it
//   after at most one run, and the runs are capped.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "core/cg_tolerance.hpp"
#include "core/linear_trim.hpp"
#include "core/lock_in_threshold.hpp"
#include "core/roots.hpp"
#include "core/steady_state.hpp"
#include "core/units.hpp"
#include "tests/support/known_cases.hpp"

namespace rc = rollres::core;
using rollres::testing::lock_in_case;

namespace {

// The steady requirement of the self-trim form at t = 0, and its worst orientation.
rc::RequiredOffset steady_requirement(const rc::Case& cs) {
  const rc::FlightCondition fc = rc::FlightModel(cs).at(0.0);
  rc::Asymmetries a = cs.asymmetries;
  a.cg_offset_m = 0.0;
  const rc::LoadModel l(cs.vehicle, a, rc::AeroModel::linear);
  return rc::required_offset(rc::resonant_state(l, fc, 1.0, fc.p_res(), 0.0), fc);
}

// Runs released from the steady resonant state over `window_s`; locked_in only when the spin
// is still at resonance at the window's end (lock_in_duration_s = the window).
rc::ThresholdOptions released(double window_s, double start_offset_m) {
  rc::ThresholdOptions o;
  o.motion.t_start_s = 0.0;
  o.motion.t_end_s = window_s;
  o.motion.output_interval_s = window_s;
  o.motion.initial.start = rc::StartMode::steady_resonant;
  o.motion.lock_in_duration_s = window_s;
  o.start_offset_m = start_offset_m;
  o.max_offset_m = 0.2;
  o.min_offset_m = 1e-4;
  return o;
}

}  // namespace

TEST(LockInThreshold, TrimDirectionOfACm0AloneIsThetaM) {
  const rc::Case cs = lock_in_case();
  EXPECT_NEAR(rc::trim_direction(cs, rc::AeroModel::linear, 0.0), cs.asymmetries.c_m0_angle_rad, 1e-12);
}

// From a start 30% below the requirement, the search grows the bracket, then bisects: the
// requirement lies in [below, threshold], which is within the 2% tolerance.
TEST(LockInThreshold, AtConstantConditionsItBracketsTheSteadyRequirement) {
  const rc::Case cs = lock_in_case();
  const rc::RequiredOffset req = steady_requirement(cs);
  ASSERT_EQ(req.status, rc::CgPointStatus::offset_required);
  const rc::ThresholdOptions o = released(400.0, 0.7 * req.dcg_m);
  const rc::ThresholdResult t = rc::lock_in_threshold(cs, rc::AeroModel::linear, req.cg_angle_rad, o);
  ASSERT_EQ(t.status, rc::ThresholdStatus::found) << t.message;
  EXPECT_LE(t.threshold_m - t.below_m, o.relative_tolerance * t.threshold_m);
  EXPECT_LE(t.below_m, req.dcg_m) << t.message;
  EXPECT_GE(t.threshold_m, req.dcg_m) << t.message;
  ASSERT_TRUE(t.above && t.below);
  EXPECT_EQ(t.above->verdict, rc::LockInVerdict::locked_in);
  EXPECT_EQ(t.below->verdict, rc::LockInVerdict::passes_through);
  EXPECT_LE(static_cast<long>(t.runs.size()), rc::max_runs(o));
}

// Started above the requirement, the search steps down instead, to the same bracket.
TEST(LockInThreshold, FromAboveItStepsDownToTheSameRequirement) {
  const rc::Case cs = lock_in_case();
  const rc::RequiredOffset req = steady_requirement(cs);
  rc::ThresholdOptions o = released(400.0, 1.5 * req.dcg_m);
  std::size_t counted = 0;
  o.after_run = [&] { ++counted; };
  const rc::ThresholdResult t = rc::lock_in_threshold(cs, rc::AeroModel::linear, req.cg_angle_rad, o);
  EXPECT_EQ(counted, t.runs.size());
  ASSERT_EQ(t.status, rc::ThresholdStatus::found) << t.message;
  EXPECT_LE(t.threshold_m - t.below_m, o.relative_tolerance * t.threshold_m);
  EXPECT_LE(t.below_m, req.dcg_m);
  EXPECT_GE(t.threshold_m, req.dcg_m);
  EXPECT_LE(static_cast<long>(t.runs.size()), rc::max_runs(o));
}

// The spin a steady state holds below resonance (pdot = 0): the highest p < p_res where the
// roll moment of the steady trim at p (Newton on the section-2 equations, offset included)
// changes sign from driving (below) to braking (above), by bisection on that sign.
double held_spin_ratio(const rc::Case& cs) {
  const rc::FlightCondition fc = rc::FlightModel(cs).at(0.0);
  const rc::LoadModel loads(cs.vehicle, cs.asymmetries, rc::AeroModel::linear);
  const rc::SteadyEquations eq(loads, fc);
  const double p_res = fc.p_res();
  auto roll_moment = [&](double ratio) {
    const double p = ratio * p_res;
    rc::SteadyPoint guess;
    guess.xi = rc::linear_steady_trim(fc, cs.asymmetries, p);
    guess.w_c = eq.transverse_rate_for(guess.xi, p);
    const rc::SteadySolution s = rc::solve_steady(eq, p, 0.0, guess);
    EXPECT_EQ(s.status, rc::SteadyStatus::converged) << s.message;
    return loads.evaluate(fc, {s.state.xi, s.state.w_c, p}).roll.total();
  };
  double hi = 1.0;
  EXPECT_LT(roll_moment(hi), 0.0);  // the offset holds resonance: braking at p_res
  double lo = hi;
  while (lo > 0.5 && roll_moment(lo) < 0.0) lo -= 0.01;
  const rc::roots::Root r = rc::roots::bisect([&](double x) { return roll_moment(x); }, lo, roll_moment(lo),
                                              lo + 0.01, roll_moment(lo + 0.01), {{1e-12, 0.0}});
  EXPECT_EQ(r.status, rc::roots::Status::converged);
  return r.x;
}

// Far above the requirement (3x) the release transient leaves the spin held under p_res and
// below the 5% band, where the fins would drive it to p_ss = 2 p_res: locked_in, held_below,
// at the spin where the steady roll moment balances.
TEST(LockInThreshold, ARunHeldBelowTheBandIsLockedIn) {
  rc::Case cs = lock_in_case();
  const rc::RequiredOffset req = steady_requirement(cs);
  const rc::ThresholdOptions o = released(400.0, 3.0 * req.dcg_m);
  cs.asymmetries.cg_offset_m = 3.0 * req.dcg_m;
  cs.asymmetries.cg_offset_angle_rad = req.cg_angle_rad;
  const rc::MotionResult m = rc::simulate_motion(cs, rc::AeroModel::linear, o.motion);
  ASSERT_EQ(m.status, rc::MotionStatus::completed) << m.message;
  EXPECT_EQ(m.lock_in.verdict, rc::LockInVerdict::locked_in) << m.lock_in.message;
  EXPECT_EQ(m.lock_in.cause, rc::LockInCause::held_below);
  // The transient swings the spin down and back through p_res; the hold starts at the last
  // crossing, down through 1.
  ASSERT_FALSE(m.lock_in.crossings_s.empty());
  EXPECT_EQ(m.lock_in.lock_in_start_s, m.lock_in.crossings_s.back());
  const double end_ratio = std::fabs(m.samples.back().p_over_p_res), held = held_spin_ratio(cs);
  EXPECT_LT(end_ratio, 1.0 - o.motion.lock_in_band);
  EXPECT_NEAR(end_ratio, held, 1e-6);  // measured: equal to 1e-9 after 390 s held

  // The search run there fails, and is not marked as held below a passing verdict.
  rc::ThresholdOptions one = o;
  one.max_offset_m = 3.0 * req.dcg_m;
  const rc::ThresholdResult t = rc::lock_in_threshold(lock_in_case(), rc::AeroModel::linear, req.cg_angle_rad, one);
  ASSERT_FALSE(t.runs.empty());
  EXPECT_TRUE(t.runs.front().fails);
  EXPECT_FALSE(t.runs.front().held_below);
}

// Started at 3x, where the spin is held below the band, the search now steps down (the
// verdict is monotonic in the offset there) to the same bracket.
TEST(LockInThreshold, FromFarAboveItStepsDownToTheSameRequirement) {
  const rc::Case cs = lock_in_case();
  const rc::RequiredOffset req = steady_requirement(cs);
  const rc::ThresholdOptions o = released(400.0, 3.0 * req.dcg_m);
  const rc::ThresholdResult t = rc::lock_in_threshold(cs, rc::AeroModel::linear, req.cg_angle_rad, o);
  ASSERT_EQ(t.status, rc::ThresholdStatus::found) << t.message;
  EXPECT_LE(t.below_m, req.dcg_m);
  EXPECT_GE(t.threshold_m, req.dcg_m);
  EXPECT_LE(t.threshold_m - t.below_m, o.relative_tolerance * t.threshold_m);
}

// Opposite the trim direction the offset's roll moment drives the spin on: below a
// max_offset_m of half the requirement nothing locks in.
TEST(LockInThreshold, NothingLocksInBelowASmallMaximum) {
  const rc::Case cs = lock_in_case();
  const rc::RequiredOffset req = steady_requirement(cs);
  const double gamma = rc::trim_direction(cs, rc::AeroModel::linear, 0.0);
  rc::ThresholdOptions o = released(200.0, 0.1 * req.dcg_m);
  o.max_offset_m = 0.5 * req.dcg_m;
  const rc::ThresholdResult t = rc::lock_in_threshold(cs, rc::AeroModel::linear, gamma, o);
  EXPECT_EQ(t.status, rc::ThresholdStatus::no_lock_in_below) << t.message;
  EXPECT_TRUE(std::isnan(t.threshold_m));
  ASSERT_TRUE(t.below);
  EXPECT_EQ(t.below->offset_m, o.max_offset_m);
  EXPECT_FALSE(t.below->fails);
}

TEST(LockInThreshold, ARaisedCancelFlagStopsTheSearchAtOnce) {
  const rc::Case cs = lock_in_case();
  std::atomic<bool> cancel{true};
  rc::ThresholdOptions o = released(400.0, 0.01);
  o.motion.cancel = &cancel;
  const rc::ThresholdResult t = rc::lock_in_threshold(cs, rc::AeroModel::linear, 0.0, o);
  EXPECT_EQ(t.status, rc::ThresholdStatus::cancelled);
  EXPECT_LE(t.runs.size(), 1u);
}

TEST(LockInThreshold, BadOptionsAreRefused) {
  const rc::Case cs = lock_in_case();
  rc::ThresholdOptions o = released(100.0, 0.01);
  o.relative_tolerance = std::nan("");
  EXPECT_THROW(rc::lock_in_threshold(cs, rc::AeroModel::linear, 0.0, o), std::invalid_argument);
  o = released(100.0, 0.01);
  o.max_offset_m = 0.0;
  EXPECT_THROW(rc::lock_in_threshold(cs, rc::AeroModel::linear, 0.0, o), std::invalid_argument);
  o = released(100.0, 0.01);
  o.motion.hold_spin = true;
  EXPECT_THROW(rc::lock_in_threshold(cs, rc::AeroModel::linear, 0.0, o), std::invalid_argument);
}
