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
#include "core/lock_in_threshold.hpp"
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

// Started above the requirement, the search steps down instead, to the same bracket. (At
// 3x the requirement the release transient leaves the spin held at 0.92 p_res, outside the
// verdict's 5% band: passes_through; the analysis warns of such runs, see held_below.)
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

// Held below resonance out of the band: the run passes by its verdict, and says so.
TEST(LockInThreshold, ARunHeldBelowTheBandIsMarked) {
  const rc::Case cs = lock_in_case();
  const rc::RequiredOffset req = steady_requirement(cs);
  rc::ThresholdOptions o = released(400.0, 3.0 * req.dcg_m);
  o.max_offset_m = 3.0 * req.dcg_m;
  const rc::ThresholdResult t = rc::lock_in_threshold(cs, rc::AeroModel::linear, req.cg_angle_rad, o);
  ASSERT_FALSE(t.runs.empty());
  EXPECT_FALSE(t.runs.front().fails);
  EXPECT_TRUE(t.runs.front().held_below);
  EXPECT_LT(t.runs.front().end_ratio, 0.95);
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
