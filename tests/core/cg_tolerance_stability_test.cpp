// Whether the c.g. tolerance is a threshold (core/cg_tolerance_stability.hpp) against the
// second method, the motion option started in the steady resonant state and released at
// constant conditions (docs/physics.md §4):
// - X < 0 (drag): the locked state at 1.1 x dcg_req is an attractor, within the band, with a
//   negative growth rate, and released there the spin stays locked;
// - 0.9 x dcg_req, and no offset at all: no locked state, and the spin breaks out;
// - the Aerobee 150 frozen at two times of its run (thresholds): tests/api/example_tolerance_test.cpp.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "core/cg_tolerance.hpp"
#include "core/cg_tolerance_stability.hpp"
#include "core/motion.hpp"
#include "tests/support/known_cases.hpp"

namespace rc = rollres::core;
using rollres::testing::ConstantConditions;
using rollres::testing::constant_case;

namespace {

rc::Case drag_case() {
  ConstantConditions cc;
  cc.cant_deg = 0.5;
  rc::Case cs = constant_case(cc);
  cs.asymmetries.c_m0 = 0.01;
  cs.asymmetries.c_m0_angle_rad = 0.8;
  return cs;
}

rc::RequiredOffset requirement(const rc::Case& cs, const rc::FlightCondition& fc) {
  rc::Asymmetries a = cs.asymmetries;
  a.cg_offset_m = 0.0;
  const rc::LoadModel l(cs.vehicle, a, rc::AeroModel::linear);
  return rc::required_offset(rc::resonant_state(l, fc, 1.0, fc.p_res(), 0.0), fc);
}

// Released from the steady resonant state with the offset dcg at angle for 400 s: the largest
// ||p|/p_res - 1| after the release transient (t >= 50 s).
double late_ratio_error(rc::Case cs, double dcg, double angle) {
  cs.asymmetries.cg_offset_m = dcg;
  cs.asymmetries.cg_offset_angle_rad = angle;
  rc::MotionOptions o;
  o.t_start_s = 0.0;
  o.t_end_s = 400.0;
  o.output_interval_s = 1.0;
  o.initial.start = rc::StartMode::steady_resonant;
  const rc::MotionResult r = rc::simulate_motion(cs, rc::AeroModel::linear, o);
  EXPECT_EQ(r.status, rc::MotionStatus::completed) << r.message;
  double worst = 0;
  for (const auto& s : r.samples)
    if (s.time_s >= 50.0) worst = std::max(worst, std::fabs(std::fabs(s.p_over_p_res) - 1.0));
  return worst;
}

}  // namespace

TEST(CgLockStability, UnderDragTheLockedStateIsAnAttractorAndTheMotionStaysLocked) {
  const rc::Case cs = drag_case();
  const rc::FlightCondition fc = rc::FlightModel(cs).at(0.0);
  ASSERT_LT(fc.axial_force_n(), 0.0);
  const rc::RequiredOffset req = requirement(cs, fc);
  ASSERT_EQ(req.status, rc::CgPointStatus::offset_required);
  const rc::CgLockStability s =
      rc::lock_stability(cs, rc::AeroModel::linear, 0.0, 0.0, rc::Side::two_sided, req.dcg_m, req.cg_angle_rad, fc.p_res(), 0.0);
  EXPECT_EQ(s.status, rc::LockStability::attractor) << s.message;
  EXPECT_GE(s.locked_states, 1);
  EXPECT_LT(s.growth_rate_per_s, 0.0);
  EXPECT_NEAR(s.p_over_p_res, 1.0, 0.05);
  EXPECT_NEAR(s.offset_m, 1.1 * req.dcg_m, 1e-15);
  // The second method: released at that offset, the spin stays within 5% of p_res.
  EXPECT_LT(late_ratio_error(cs, s.offset_m, req.cg_angle_rad), 0.05);
}

// A raised cancel flag is seen inside the continuation (the check's bulk): the attractor case
// above answers unavailable, "cancelled", instead of a verdict.
TEST(CgLockStability, ARaisedCancelFlagStopsTheCheckWithoutAVerdict) {
  const rc::Case cs = drag_case();
  const rc::FlightCondition fc = rc::FlightModel(cs).at(0.0);
  const rc::RequiredOffset req = requirement(cs, fc);
  ASSERT_EQ(req.status, rc::CgPointStatus::offset_required);
  std::atomic<bool> cancel{true};
  const rc::CgLockStability s = rc::lock_stability(cs, rc::AeroModel::linear, 0.0, 0.0, rc::Side::two_sided, req.dcg_m,
                                                   req.cg_angle_rad, fc.p_res(), 0.0, {}, &cancel);
  EXPECT_EQ(s.status, rc::LockStability::unavailable);
  EXPECT_EQ(s.message, "cancelled: not checked");
  EXPECT_EQ(s.locked_states, 0);
}

// Below the requirement (0.9 x, the check's factor applied to the requirement itself): no
// locked state in the band, and released there the spin breaks out.
TEST(CgLockStability, BelowTheRequirementThereIsNoLockedStateAndTheSpinBreaksOut) {
  const rc::Case cs = drag_case();
  const rc::FlightCondition fc = rc::FlightModel(cs).at(0.0);
  const rc::RequiredOffset req = requirement(cs, fc);
  ASSERT_EQ(req.status, rc::CgPointStatus::offset_required);
  rc::LockStabilityOptions o;
  o.offset_factor = 0.9;
  const rc::CgLockStability s = rc::lock_stability(cs, rc::AeroModel::linear, 0.0, 0.0, rc::Side::two_sided, req.dcg_m,
                                                   req.cg_angle_rad, fc.p_res(), 0.0, o);
  EXPECT_EQ(s.status, rc::LockStability::no_locked_state) << s.message;
  EXPECT_GT(late_ratio_error(cs, s.offset_m, req.cg_angle_rad), 0.2);
}

TEST(CgLockStability, WithoutAnOffsetThereIsNoLockedStateAndTheSpinBreaksOut) {
  rc::Case cs = drag_case();
  const rc::FlightCondition fc = rc::FlightModel(cs).at(0.0);
  const rc::RequiredOffset req = requirement(cs, fc);
  ASSERT_EQ(req.status, rc::CgPointStatus::offset_required);
  // dcg_m = 0: the factor x 0 leaves only the fins, damping and the trim's own moments.
  const rc::CgLockStability s =
      rc::lock_stability(cs, rc::AeroModel::linear, 0.0, 0.0, rc::Side::two_sided, 0.0, req.cg_angle_rad, fc.p_res(), 0.0);
  EXPECT_EQ(s.status, rc::LockStability::no_locked_state) << s.message;
  EXPECT_EQ(s.locked_states, 0);
  EXPECT_GT(late_ratio_error(cs, 0.0, req.cg_angle_rad), 0.2);
}
