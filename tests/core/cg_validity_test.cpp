// DELCG's validity rules (docs/physics.md §4, step 3) and what the tolerance rests on:
// - a thrust step at t_b: each side is evaluated one-sidedly and equals the constant-condition
//   analysis of that side; no sample straddles t_b; the jump is found in the tables;
// - out-of-range trims (linear bound and the nonlinear tables' range), a near-singular damping
//   denominator: named statuses, never a number;
// - the span and count a tolerance rests on, the refinement around the minimum against a
//   closed form, fragile_tolerance, and no_offset_holds_anywhere with its lock-in margin;
// - the cancel flag (before the run and from another thread during it).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <future>
#include <string>

#include "core/cg_tolerance.hpp"
#include "core/flight_condition.hpp"
#include "core/linear_trim.hpp"
#include "core/units.hpp"
#include "tests/support/known_cases.hpp"

namespace rc = rollres::core;
using rollres::testing::ConstantConditions;
using rollres::testing::constant_case;
using rollres::testing::trim_asymmetry;
using rollres::units::deg_to_rad;

namespace {

// Constant conditions over 0..200 s with the motor on until t_b (the propulsion table ends
// there, inside the trajectory): a thrust step T -> 0 at t_b.
rc::Case thrust_step_case(double thrust, double t_b) {
  ConstantConditions cc;
  cc.cant_deg = 0.5;
  cc.time_span_s = 200.0;
  cc.asymmetries = trim_asymmetry(0.01, 0.8);
  rc::Case cs = constant_case(cc);
  cs.vehicle.propulsion = {{0.0, t_b}, {thrust, thrust}, {0.0, 0.0}, cc.nozzle_x_m};
  cs.trajectory.time_s = {0.0, 50.0, 100.0, 150.0, 200.0};
  cs.trajectory.velocity_m_s.assign(5, cc.velocity_m_s);
  cs.trajectory.qbar_pa.assign(5, cc.qbar_pa);
  cs.trajectory.mach.assign(5, cc.mach);
  return cs;
}

// The same vehicle at constant conditions with the motor always on (thrust) or never.
rc::Case side_case(double thrust) {
  ConstantConditions cc;
  cc.cant_deg = 0.5;
  cc.time_span_s = 200.0;
  cc.thrust_n = thrust;
  cc.asymmetries = trim_asymmetry(0.01, 0.8);
  rc::Case cs = constant_case(cc);
  return cs;
}

const rc::CgTimePoint* find(const rc::CgToleranceResult& r, double t, rc::Side side) {
  for (const auto& pt : r.history)
    if (pt.time_s == t && pt.side == side) return &pt;
  return nullptr;
}

}  // namespace

// The propulsion table's end inside the trajectory is a jump: the thrust is on just before it,
// off after it and, at t_b itself, as the trajectory reports it after the event (0 N).
TEST(CgValidity, FlightModelFindsTheJumpAndEvaluatesEachSide) {
  const rc::Case cs = thrust_step_case(800.0, 100.0);
  const rc::FlightModel fm(cs);
  ASSERT_EQ(fm.jumps().size(), 1u);
  EXPECT_EQ(fm.jumps()[0], 100.0);
  EXPECT_EQ(fm.at(100.0, rc::Limit::before).thrust_n, 800.0);
  EXPECT_EQ(fm.at(100.0).thrust_n, 0.0);
  EXPECT_EQ(fm.at(99.999).thrust_n, 800.0);
  EXPECT_EQ(fm.at(100.001).thrust_n, 0.0);
  // A table that ends with the trajectory has no jump: the end keeps the table's value.
  const rc::Case on = side_case(800.0);
  EXPECT_TRUE(rc::FlightModel(on).jumps().empty());
  EXPECT_EQ(rc::FlightModel(on).at(200.0).thrust_n, 800.0);
  // A jump written as two rows 1e-6 s apart (as generated stage tables are): at its time the
  // limit after, inside it either side on request.
  rc::Case rows = side_case(0.0);
  rows.vehicle.propulsion = {{0.0, 100.0, 100.000001, 200.0}, {800, 800, 300, 300}, {0, 0, 0, 0}, 7.5};
  rows.vehicle.mass = {{0.0, 100.0, 100.000001, 200.0}, {400, 400, 300, 300}, {1500, 1500, 1200, 1200},
                       {15, 15, 12, 12}, {4, 4, 3.8, 3.8}};
  const rc::FlightModel fr(rows);
  ASSERT_EQ(fr.jumps().size(), 1u);
  EXPECT_EQ(fr.at(100.0).thrust_n, 300.0);
  EXPECT_EQ(fr.at(100.0).mass_kg, 300.0);
  EXPECT_EQ(fr.at(100.0, rc::Limit::before).thrust_n, 800.0);
  EXPECT_EQ(fr.at(100.0, rc::Limit::before).x_cg_m, 4.0);
  EXPECT_EQ(fr.at(100.0000005, rc::Limit::before).pitch_inertia_kg_m2, 1500.0);
}

// A thrust step at t_b: the history holds t_b- and t_b+, each equal to the constant-condition
// analysis of its side (thrust on, thrust off; pdot_res one-sided, so zero here); the grid
// point at t_b is replaced by the pair, and every two-sided point within the guard of t_b is
// set aside as a discontinuity.
TEST(CgValidity, ThrustStepEachSideEqualsItsConstantConditionLimit) {
  const double t_b = 100.0, thrust = 700.0;  // just above the drag: the quadratic has roots
  rc::CgToleranceOptions o;
  o.window_start_s = 0.0;
  o.times_s = {0.0, 50.0, 99.98, 100.0, 100.03, 150.0, 200.0};
  const rc::CgToleranceResult r = rc::cg_tolerance(thrust_step_case(thrust, t_b), rc::AeroModel::linear, o);
  ASSERT_EQ(r.jumps_s.size(), 1u);
  const rc::CgTimePoint* before = find(r, t_b, rc::Side::before);
  const rc::CgTimePoint* after = find(r, t_b, rc::Side::after);
  ASSERT_TRUE(before && after);
  EXPECT_EQ(find(r, t_b, rc::Side::two_sided), nullptr);
  EXPECT_EQ(before->pdot_res, 0.0);
  EXPECT_EQ(after->pdot_res, 0.0);
  for (const auto& [pt, thr] : {std::pair{before, thrust}, std::pair{after, 0.0}}) {
    const rc::CgTimePoint limit = rc::CgHistory(side_case(thr), rc::AeroModel::linear, {}).at(50.0);
    const rc::RequiredOffset &a = pt->family[0].offset, &b = limit.family[0].offset;
    ASSERT_EQ(a.status, b.status) << "thrust " << thr;
    ASSERT_EQ(a.status, rc::CgPointStatus::offset_required);
    EXPECT_NEAR(a.dcg_m, b.dcg_m, 1e-12 * b.dcg_m) << "thrust " << thr;
    EXPECT_NEAR(a.k2, b.k2, 1e-12 * std::fabs(b.k2)) << "thrust " << thr;
  }
  EXPECT_GT(before->family[0].offset.k2, 0.0);  // thrust above drag
  EXPECT_LT(after->family[0].offset.k2, 0.0);   // drag only
  // No two-sided sample straddles t_b: those within the guard are discontinuities.
  for (const auto& pt : r.history) {
    if (pt.side != rc::Side::two_sided) continue;
    const bool near = std::fabs(pt.time_s - t_b) <= o.discontinuity_guard_s;
    EXPECT_EQ(pt.family[0].offset.status == rc::CgPointStatus::discontinuity, near) << pt.time_s;
    if (!near) {
      EXPECT_EQ(pt.pdot_res, 0.0) << pt.time_s;
    }
  }
  // The tolerance is the smaller side's, and it rests on one side of the jump: fragile.
  const double lowest = std::min(before->family[0].offset.dcg_m, after->family[0].offset.dcg_m);
  ASSERT_EQ(r.status, rc::CgStatus::ok);
  EXPECT_NEAR(r.tolerance_m, lowest, 1e-12 * lowest);
  EXPECT_NE(r.tolerance_side, rc::Side::two_sided);
  EXPECT_TRUE(r.fragile);
  EXPECT_NE(r.fragile_reason.find("one side of a jump"), std::string::npos) << r.fragile_reason;
}

// pdot_res one-sided at a jump in mass: the backward difference on the left, the forward one
// on the right, each against the central difference of a case without the jump on that side.
TEST(CgValidity, OneSidedPdotAtAMassJump) {
  rc::Case cs = side_case(0.0);
  // The roll and pitch inertias ramp on each side; the stack drops mass at 100 s.
  cs.vehicle.mass = {{0.0, 100.0, 100.000001, 200.0}, {400, 380, 300, 280}, {1500, 1400, 1200, 1100},
                     {15, 14, 12, 11}, {4, 4, 3.8, 3.8}};
  rc::CgToleranceOptions o;
  const rc::CgHistory h(cs, rc::AeroModel::linear, o);
  const rc::CgTimePoint b = h.at(100.0, nullptr, nullptr, rc::Side::before);
  const rc::CgTimePoint a = h.at(100.0, nullptr, nullptr, rc::Side::after);
  const rc::FlightModel fm(cs);
  const double dh = o.derivative_step_s;
  const double left = (fm.at(100.0, rc::Limit::before).p_res() - fm.at(100.0 - dh).p_res()) / (100.0 - (100.0 - dh));
  const double right = (fm.at(100.0 + dh).p_res() - fm.at(100.0).p_res()) / ((100.0 + dh) - 100.0);
  EXPECT_DOUBLE_EQ(b.pdot_res, left);
  EXPECT_DOUBLE_EQ(a.pdot_res, right);
  EXPECT_GT(std::fabs(a.p_res - b.p_res), 1e-3 * std::fabs(b.p_res));  // the jump is real
  EXPECT_EQ(h.at(100.0).family[0].offset.status, rc::CgPointStatus::discontinuity);
}

// Linear: a resonant trim beyond max_trim is trim_out_of_range and never a number; raising the
// bound lets the same points set a tolerance (it is the guard, not the physics, that removed
// them). The trim is the closed form's |xi_R|, checked independently.
TEST(CgValidity, LinearTrimBeyondTheBoundIsOutOfRange) {
  ConstantConditions cc;
  cc.cant_deg = 0.5;
  rc::Case cs = constant_case(cc);
  cs.asymmetries.c_m0 = 0.3;  // a large trim asymmetry: alpha_R of about 18 deg
  const rc::FlightCondition fc = rc::FlightModel(cs).at(0.0);
  const double alpha_r = std::abs(rc::linear_steady_trim(fc, cs.asymmetries, fc.p_res(), 0.0));
  ASSERT_GT(alpha_r, deg_to_rad(15.0));
  rc::CgToleranceOptions o;
  const rc::CgToleranceResult r = rc::cg_tolerance(cs, rc::AeroModel::linear, o);
  EXPECT_EQ(r.status, rc::CgStatus::no_offset_holds_anywhere);
  EXPECT_TRUE(std::isnan(r.tolerance_m));
  for (const auto& pt : r.history) {
    EXPECT_EQ(pt.family[0].offset.status, rc::CgPointStatus::trim_out_of_range);
    EXPECT_TRUE(std::isnan(pt.family[0].offset.dcg_m));
    EXPECT_NEAR(pt.family[0].alpha_r, alpha_r, 1e-9 * alpha_r);
  }
  EXPECT_FALSE(r.margin.found);  // no valid point gives a margin
  o.max_trim_rad = 1.1 * alpha_r;
  const rc::CgToleranceResult wide = rc::cg_tolerance(cs, rc::AeroModel::linear, o);
  EXPECT_EQ(wide.status, rc::CgStatus::ok);
  EXPECT_GT(wide.tolerance_m, 0.0);
}

// Nonlinear: the tables' angle range is the bound (linear tables to 10 deg, trim about 12).
TEST(CgValidity, NonlinearTrimBeyondTheTablesIsOutOfRange) {
  ConstantConditions cc;
  cc.cant_deg = 0.5;
  cc.c_mq = 0.0;
  rc::Case cs = constant_case(cc);
  rollres::testing::add_linear_tables_as_nonlinear(cs, cc, 10.0);
  cs.asymmetries.c_m0 = 0.12;
  const rc::FlightCondition fc = rc::FlightModel(cs).at(0.0);
  const double alpha_r = std::abs(rc::linear_steady_trim(fc, cs.asymmetries, fc.p_res(), 0.0));
  ASSERT_GT(alpha_r, deg_to_rad(10.0));
  ASSERT_LT(alpha_r, deg_to_rad(15.0));
  rc::CgToleranceOptions o;
  o.gamma_family_rad = {0.0};
  const rc::CgTimePoint pt = rc::CgHistory(cs, rc::AeroModel::nonlinear, o).at(0.0);
  EXPECT_EQ(pt.family[0].offset.status, rc::CgPointStatus::trim_out_of_range);
  EXPECT_TRUE(std::isnan(pt.family[0].offset.dcg_m));
  // The same trim on the linear model is inside its 15 deg bound.
  const rc::CgTimePoint lin = rc::CgHistory(cs, rc::AeroModel::linear, o).at(0.0);
  EXPECT_EQ(lin.family[0].offset.status, rc::CgPointStatus::offset_required);
}

// A damping denominator p b + pdot near zero: p_res falls along the trajectory at nearly the
// rate p b (qbar falling), so the trim is near its singularity; the reported damping ratio
// is (p b + pdot)/(p b) from the closed form's terms.
TEST(CgValidity, NearSingularDenominatorIsSetAside) {
  ConstantConditions cc;
  cc.cant_deg = 0.5;
  rc::Case cs = constant_case(cc);
  const rc::FlightCondition f0 = rc::FlightModel(cs).at(0.0);
  const double pb = f0.p_res() * rc::linear_trim_terms(f0, cs.asymmetries).b;
  // qbar(t) = q0 (1 - t/T): p_res ~ sqrt(qbar), so dp_res/dt = -p_res / (2 (T - t)); pick T so
  // that at t = 0 the fall is 0.95 p b.
  const double horizon = f0.p_res() / (2.0 * 0.95 * pb);
  cs.trajectory.time_s = {0.0, 0.5 * horizon};
  cs.trajectory.qbar_pa = {cc.qbar_pa, 0.5 * cc.qbar_pa};
  cs.trajectory.velocity_m_s = {cc.velocity_m_s, cc.velocity_m_s};
  cs.trajectory.mach = {cc.mach, cc.mach};
  cs.asymmetries.c_m0 = 0.0005;
  rc::CgToleranceOptions o;
  const rc::CgHistory h(cs, rc::AeroModel::linear, o);
  const rc::CgTimePoint pt = h.at(0.0);
  const rc::FlightCondition fc = h.flight().at(0.0);
  const double ratio = (pt.p_res * rc::linear_trim_terms(fc, cs.asymmetries).b + pt.pdot_res) /
                       (pt.p_res * rc::linear_trim_terms(fc, cs.asymmetries).b);
  EXPECT_NEAR(pt.family[0].offset.damping_ratio, ratio, 1e-12);
  ASSERT_LT(std::fabs(ratio), o.near_singular_fraction);
  EXPECT_EQ(pt.family[0].offset.status, rc::CgPointStatus::near_singular);
  EXPECT_TRUE(std::isnan(pt.family[0].offset.dcg_m));
  o.validity_guards = false;
  EXPECT_TRUE(rc::holds_offset(rc::CgHistory(cs, rc::AeroModel::linear, o).at(0.0).family[0].offset.status) ||
              rc::CgHistory(cs, rc::AeroModel::linear, o).at(0.0).family[0].offset.status == rc::CgPointStatus::no_offset_holds);
}

// What the tolerance rests on: on a smooth minimum (qbar dipping through a parabola) the span
// within 10% covers several samples and the refinement converges on a dense scan's minimum;
// a tolerance resting on two samples is fragile_tolerance.
TEST(CgValidity, SpanRefinementAndFragility) {
  ConstantConditions cc;
  cc.cant_deg = 0.5;
  cc.asymmetries = trim_asymmetry(0.01, 0.8);
  rc::Case cs = constant_case(cc);
  // V falls then rises (a parabola, tabulated every 0.5 s) through 300 m/s, where dcg_req
  // rises with V (p_ss/p_res about 1.24): a smooth minimum near 103.3 s, between the analysis
  // grid's points (every 7 s).
  cs.trajectory.time_s.clear();
  cs.trajectory.velocity_m_s.clear();
  for (int i = 0; i <= 400; ++i) {
    const double t = 0.5 * i;
    cs.trajectory.time_s.push_back(t);
    cs.trajectory.velocity_m_s.push_back(300.0 + 0.01 * (t - 103.3) * (t - 103.3));
  }
  cs.trajectory.qbar_pa.assign(401, cc.qbar_pa);
  cs.trajectory.mach.assign(401, cc.mach);
  rc::CgToleranceOptions o;
  o.window_start_s = 0.0;
  for (double t = 0.0; t <= 200.0; t += 7.0) o.times_s.push_back(t);
  const rc::CgToleranceResult r = rc::cg_tolerance(cs, rc::AeroModel::linear, o);
  ASSERT_EQ(r.status, rc::CgStatus::ok) << r.message;
  const rc::CgSupport& s = r.support.at(0);
  EXPECT_EQ(s.samples, r.history.size());
  EXPECT_EQ(s.holding, s.samples);
  EXPECT_EQ(s.run_samples, s.samples);  // every point holds an offset
  EXPECT_GE(s.span_samples, 3u);
  EXPECT_GT(s.span_end_s - s.span_start_s, 14.0);
  EXPECT_FALSE(r.fragile) << r.fragile_reason;
  // The refined tolerance against a dense scan (0.01 s) around the minimum: within the 1%
  // the refinement stops at, and never above the grid's minimum.
  const rc::CgHistory h(cs, rc::AeroModel::linear, o);
  double dense = 1e9;
  for (int k = 0; k <= 2000; ++k) dense = std::min(dense, h.at(93.0 + 0.01 * k).family[0].offset.dcg_m);
  EXPECT_LT(r.tolerance_m, r.refinement.grid_tolerance_m);
  EXPECT_GE(r.tolerance_m, dense * (1 - 1e-12));
  EXPECT_LT(r.tolerance_m, 1.01 * dense);
  EXPECT_TRUE(r.refinement.converged);
  EXPECT_NEAR(r.tolerance_time_s, 103.3, 3.5);
  // A window holding two samples: the tolerance rests on fewer than 3, fragile.
  o.window_start_s = 98.0;
  o.window_end_s = 98.5;
  o.times_s = {98.0, 98.5};
  const rc::CgToleranceResult sparse = rc::cg_tolerance(cs, rc::AeroModel::linear, o);
  ASSERT_EQ(sparse.status, rc::CgStatus::ok);
  EXPECT_EQ(sparse.support.at(0).run_samples, 2u);
  EXPECT_TRUE(sparse.fragile);
  EXPECT_NE(sparse.fragile_reason.find("rests on 2 valid samples"), std::string::npos) << sparse.fragile_reason;
}

// No valid time holds an offset under a large thrust (X >> 0): no_offset_holds_anywhere, no
// number, and the lock-in margin is the largest K1^2/(4 K2) / D_t over the history, against
// the values at each point.
TEST(CgValidity, NoOffsetHoldsAnywhereGivesTheLockInMargin) {
  const ConstantConditions cc = rollres::testing::thrust_far_above_drag();
  const rc::Case cs = constant_case(cc);
  const rc::CgToleranceResult r = rc::cg_tolerance(cs, rc::AeroModel::linear, {});
  ASSERT_EQ(r.status, rc::CgStatus::no_offset_holds_anywhere);
  EXPECT_TRUE(std::isnan(r.tolerance_m));
  ASSERT_TRUE(r.margin.found);
  double best = 0;
  for (const auto& pt : r.history) {
    const rc::RequiredOffset& ro = pt.family[0].offset;
    ASSERT_EQ(ro.status, rc::CgPointStatus::no_offset_holds);
    EXPECT_NEAR(ro.max_retarding_nm, ro.k1 * ro.k1 / (4 * ro.k2), 1e-12 * ro.max_retarding_nm);
    best = std::max(best, ro.max_retarding_nm / ro.torque_surplus);
  }
  EXPECT_DOUBLE_EQ(r.margin.ratio, best);
  EXPECT_LT(r.margin.ratio, 1.0);
  EXPECT_NE(r.message.find("closest approach"), std::string::npos) << r.message;
}

// CgToleranceOptions::cancel (docs/service.md, cancellation): a flag set before the run
// gives CgStatus::cancelled with no history and no tolerance; a flag set from another thread
// while a long history runs stops it within a history point (the history is kept, shorter
// than the full run's), never a tolerance from the partial history.
TEST(CgValidity, CancelFlagStopsTheRun) {
  ConstantConditions cc;
  cc.cant_deg = 0.5;
  cc.asymmetries = trim_asymmetry(0.002, 0.8);
  rc::Case cs = constant_case(cc);
  std::atomic<bool> flag{true};
  rc::CgToleranceOptions o;
  o.cancel = &flag;
  const rc::CgToleranceResult pre = rc::cg_tolerance(cs, rc::AeroModel::linear, o);
  EXPECT_EQ(pre.status, rc::CgStatus::cancelled);
  EXPECT_STREQ(rc::to_string(pre.status), "cancelled");
  EXPECT_TRUE(pre.history.empty());
  EXPECT_TRUE(std::isnan(pre.tolerance_m));
  EXPECT_NE(pre.message.find("cancelled"), std::string::npos) << pre.message;

  // 200,001 points over the window, 24 orientations: far longer than setting the flag.
  for (int i = 0; i <= 200000; ++i) o.times_s.push_back(cc.time_span_s * i / 200000.0);
  for (int j = 0; j < 24; ++j) o.gamma_family_rad.push_back(deg_to_rad(3.75 * j));
  flag = false;
  auto run = std::async(std::launch::async, [&] { return rc::cg_tolerance(cs, rc::AeroModel::linear, o); });
  flag = true;
  const auto set_at = std::chrono::steady_clock::now();
  const rc::CgToleranceResult mid = run.get();
  const double latency_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - set_at).count();
  RecordProperty("return_after_flag_s", std::to_string(latency_s));
  EXPECT_EQ(mid.status, rc::CgStatus::cancelled);
  EXPECT_TRUE(std::isnan(mid.tolerance_m));
  EXPECT_LT(mid.history.size(), o.times_s.size());  // stopped before the end of the history
}
