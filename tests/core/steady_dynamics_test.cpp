// The steady solvers against the motion option (core/motion.hpp, an independent time
// integration of the same section-2 equations):
// - Newton's steady trim (nonlinear, softening C_m) is where a long run with the spin held
//   settles (1e-6);
// - the c.g. tolerance is the condition for a steady lock-in: started in the steady
//   resonant state and released, the spin stays locked 20% above dcg_req and breaks out
//   to p_ss 20% below (drag, X < 0); with the thrust barely above the drag it locks between
//   the two roots and breaks out outside them; under thrust with no real root no offset
//   holds it at any orientation.
#include <gtest/gtest.h>

#include <cmath>

#include "core/cg_tolerance.hpp"
#include "core/linear_trim.hpp"
#include "core/motion.hpp"
#include "core/response_curve.hpp"
#include "core/steady_state.hpp"
#include "core/units.hpp"
#include "tests/support/known_cases.hpp"

namespace rc = rollres::core;
using rc::cplx;
using rollres::testing::ConstantConditions;
using rollres::testing::constant_case;
using rollres::testing::trim_asymmetry;

namespace {

rc::MotionResult hold_spin_run(const rc::Case& cs, double p, const rc::SteadyPoint& start, double duration,
                               rc::AeroModel model = rc::AeroModel::nonlinear) {
  rc::MotionOptions o;
  o.t_start_s = 0.0;
  o.t_end_s = duration;
  o.output_interval_s = duration / 10;
  o.hold_spin = true;
  o.initial.p_rad_s = p;
  o.initial.alpha_rad = start.xi.imag();
  o.initial.beta_rad = start.xi.real();
  o.initial.q_rad_s = start.w_c.imag();
  o.initial.r_rad_s = -start.w_c.real();
  o.integrator.rtol = 1e-11;
  o.integrator.atol = 1e-14;
  return rc::simulate_motion(cs, model, o);
}

}  // namespace

// Linear: Newton (and the closed form) against the held-spin run, 1e-8, with every
// asymmetry, thrust and its side force, Magnus and jet damping (spec 9.1).
TEST(SteadyDynamics, LinearNewtonIsWhereTheHeldSpinMotionSettles) {
  ConstantConditions cc;
  cc.thrust_n = 3000.0;
  cc.mass_flow_kg_s = 10.0;
  cc.c_npa = 0.5;
  cc.asymmetries = trim_asymmetry(0.002, 0.3);
  rc::Case cs = constant_case(cc);
  cs.asymmetries.thrust_misalignment_rad = rollres::units::deg_to_rad(0.1);
  cs.asymmetries.thrust_misalignment_angle_rad = 1.2;
  cs.asymmetries.cg_offset_m = 0.002;
  cs.asymmetries.cg_offset_angle_rad = 2.0;
  const rc::FlightCondition fc = rc::FlightModel(cs).at(0.0);
  const rc::LoadModel l(cs.vehicle, cs.asymmetries, rc::AeroModel::linear);
  const rc::SteadyEquations eq(l, fc);
  const double p = 0.9 * fc.p_res();
  const rc::SteadySolution n = rc::solve_steady(eq, p, 0.0, {});
  ASSERT_EQ(n.status, rc::SteadyStatus::converged);
  EXPECT_LT(std::abs(n.state.xi - rc::linear_steady_trim(fc, cs.asymmetries, p, 0.0)), 1e-10 * std::abs(n.state.xi));
  const rc::MotionResult run = hold_spin_run(cs, p, {cplx(0.0), cplx(0.0)}, 500.0, rc::AeroModel::linear);
  ASSERT_EQ(run.status, rc::MotionStatus::completed) << run.message;
  EXPECT_LT(std::abs(run.samples.back().state.xi - n.state.xi), 1e-8 * std::abs(n.state.xi));
  EXPECT_LT(std::abs(run.samples.back().state.w_c - n.state.w_c), 1e-8 * std::abs(n.state.w_c));
}

TEST(SteadyDynamics, NewtonIsWhereTheHeldSpinMotionSettles) {
  ConstantConditions cc;
  cc.asymmetries = trim_asymmetry(0.05, rollres::units::kPi);
  rc::Case cs = constant_case(cc);
  rollres::testing::add_softening_moment(cs, cc, 0.05, 0.3);
  const rc::FlightCondition fc = rc::FlightModel(cs).at(0.0);
  const rc::LoadModel nl(cs.vehicle, cs.asymmetries, rc::AeroModel::nonlinear);
  const rc::SteadyEquations eq(nl, fc);
  const rc::LinearTrimTerms terms = rc::linear_trim_terms(fc, cs.asymmetries);
  rc::ContinuationOptions co;
  co.p_end = 1.5 * fc.p_res();
  co.amplitude_scale_rad = std::abs(rc::linear_steady_trim(terms, fc.p_res(), 0.0));
  const cplx xi0 = rc::linear_steady_trim(terms, 0.0, 0.0);
  const rc::ResponseCurve curve = rc::trace_response_curve(eq, 0.0, {xi0, eq.transverse_rate_for(xi0, 0.0)}, co);
  ASSERT_EQ(curve.folds.size(), 2u);
  const double p_lo = std::min(curve.folds[0].p, curve.folds[1].p), p_hi = std::max(curve.folds[0].p, curve.folds[1].p);

  // Below the band (one root), from rest: the run settles on Newton's trim.
  {
    const double p = 0.8 * fc.omega();
    const auto roots = rc::roots_at(eq, curve, p, 0.0);
    ASSERT_EQ(roots.size(), 1u);
    const rc::MotionResult run = hold_spin_run(cs, p, {cplx(0.0), cplx(0.0)}, 300.0);
    ASSERT_EQ(run.status, rc::MotionStatus::completed) << run.message;
    const cplx xi_end = run.samples.back().state.xi;
    EXPECT_LT(std::abs(xi_end - roots[0].state.xi), 1e-6 * std::abs(roots[0].state.xi));
  }
  // Inside the band, started 2% off the upper root: it returns to the upper root (the
  // stable one of the three).
  {
    const double p = 0.5 * (p_lo + p_hi);
    const auto roots = rc::roots_at(eq, curve, p, 0.0);
    ASSERT_EQ(roots.size(), 3u);
    const rc::SteadyPoint upper = roots[2].state;
    const rc::MotionResult run = hold_spin_run(cs, p, {upper.xi * 1.02, upper.w_c * 1.02}, 300.0);
    ASSERT_EQ(run.status, rc::MotionStatus::completed) << run.message;
    EXPECT_LT(std::abs(run.samples.back().state.xi - upper.xi), 1e-6 * std::abs(upper.xi));
  }
}

namespace {

struct Released {
  double final_ratio = 0;  // |p| / p_res at the end
  double final_p = 0;
  double worst_late_ratio_error = 0;  // max ||ratio| - 1| over t >= 50 s (after the release transient)
  rc::LockInVerdict verdict = rc::LockInVerdict::no_resonance;
};

// Starts in the steady resonant state with the offset dcg at orientation gamma, releases
// the spin, and runs for `duration`.
Released release(rc::Case cs, double dcg, double gamma, double duration) {
  cs.asymmetries.cg_offset_m = dcg;
  cs.asymmetries.cg_offset_angle_rad = gamma;
  rc::MotionOptions o;
  o.t_start_s = 0.0;
  o.t_end_s = duration;
  o.output_interval_s = 1.0;
  o.initial.start = rc::StartMode::steady_resonant;
  const rc::MotionResult r = rc::simulate_motion(cs, rc::AeroModel::linear, o);
  EXPECT_EQ(r.status, rc::MotionStatus::completed) << r.message;
  Released out;
  out.final_ratio = r.samples.back().p_over_p_res;
  out.final_p = r.samples.back().state.p;
  out.verdict = r.lock_in.verdict;
  for (const auto& smp : r.samples)
    if (smp.time_s >= 50.0)
      out.worst_late_ratio_error = std::max(out.worst_late_ratio_error, std::fabs(std::fabs(smp.p_over_p_res) - 1.0));
  return out;
}

rc::RequiredOffset requirement(const rc::Case& cs) {
  const rc::FlightCondition fc = rc::FlightModel(cs).at(0.0);
  rc::Asymmetries a = cs.asymmetries;
  a.cg_offset_m = 0.0;
  const rc::LoadModel l(cs.vehicle, a, rc::AeroModel::linear);
  return rc::required_offset(rc::resonant_state(l, fc, 1.0, fc.p_res(), 0.0), fc);
}

}  // namespace

TEST(SteadyDynamics, CgToleranceHoldsTheLockInUnderDrag) {
  ConstantConditions cc;
  cc.cant_deg = 0.5;
  cc.asymmetries = trim_asymmetry(0.01, 0.8);
  rc::Case cs = constant_case(cc);
  const rc::FlightCondition fc = rc::FlightModel(cs).at(0.0);
  ASSERT_LT(fc.axial_force_n(), 0.0);
  const double p_ss = fc.p_ss(cs.vehicle.fins.cant_rad);
  ASSERT_GT(p_ss, 1.5 * fc.p_res());
  const rc::RequiredOffset req = requirement(cs);
  ASSERT_EQ(req.status, rc::CgPointStatus::offset_required);

  // Locked: after the release transient (the spin first dips, then the trim re-forms) the
  // spin stays within 5% of p_res to the end of a 400 s run.
  const Released above = release(cs, 1.2 * req.dcg_m, req.cg_angle_rad, 400.0);
  EXPECT_LT(above.worst_late_ratio_error, 0.05);
  EXPECT_NEAR(above.final_ratio, 1.0, 0.05);

  const Released below = release(cs, 0.8 * req.dcg_m, req.cg_angle_rad, 400.0);
  EXPECT_EQ(below.verdict, rc::LockInVerdict::passes_through);
  EXPECT_NEAR(below.final_p, p_ss, 0.05 * p_ss);
}

// X >> 0 (a thrust far above the drag): the quadratic has no real root, and no offset locks
// in at any orientation: a sweep of offsets from a quarter to four times the most retarding
// one, K1 / (2 K2), at eight orientations around the worst, all break out to p_ss.
TEST(SteadyDynamics, UnderThrustWithNoRealRootNoOffsetHolds) {
  const ConstantConditions cc = rollres::testing::thrust_far_above_drag();
  const rc::Case cs = constant_case(cc);
  const rc::FlightCondition fc = rc::FlightModel(cs).at(0.0);
  ASSERT_GT(fc.axial_force_n(), 20.0 * fc.qbar_pa * fc.area_m2 * cc.c_a);
  const rc::RequiredOffset req = requirement(cs);
  ASSERT_EQ(req.status, rc::CgPointStatus::no_offset_holds);
  ASSERT_LT(req.max_retarding_nm, req.torque_surplus);
  const double p_ss = fc.p_ss(cs.vehicle.fins.cant_rad);
  const double most = req.k1 / (2 * req.k2);
  int runs = 0;
  for (double f : {0.25, 0.5, 1.0, 2.0, 4.0})
    for (int k = 0; k < 8; ++k) {
      const double gamma = req.cg_angle_rad + k * rollres::units::kPi / 4;
      const Released r = release(cs, f * most, gamma, 400.0);
      EXPECT_EQ(r.verdict, rc::LockInVerdict::passes_through) << f << " x, orientation " << k;
      EXPECT_NEAR(r.final_p, p_ss, 0.05 * p_ss) << f << " x, orientation " << k;
      ++runs;
    }
  EXPECT_EQ(runs, 40);
}

// X barely above zero (thrust a little above the drag): K2 > 0 and small, the quadratic has
// two positive roots x1 < x2, and the offset holds resonance between them: released from the
// steady resonant state the spin stays locked at the roots' geometric mean and 20% inside
// each root, and breaks out to p_ss 20% below x1 and 20% above x2.
TEST(SteadyDynamics, ThrustBarelyAboveDragLocksBetweenTheTwoRoots) {
  ConstantConditions cc;
  cc.cant_deg = 0.5;
  rc::Case cs = constant_case(cc);
  const double drag = cc.qbar_pa * rc::FlightModel(cs).at(0.0).area_m2 * cc.c_a;
  cc.thrust_n = 1.1 * drag;
  cc.asymmetries = trim_asymmetry(0.03, 0.8);
  cs = constant_case(cc);
  const rc::FlightCondition fc = rc::FlightModel(cs).at(0.0);
  ASSERT_GT(fc.axial_force_n(), 0.0);
  ASSERT_LT(fc.axial_force_n(), 0.2 * drag);
  const rc::RequiredOffset req = requirement(cs);
  ASSERT_EQ(req.status, rc::CgPointStatus::offset_required);
  ASSERT_GT(req.k2, 0.0);
  const double x1 = req.dcg_m, x2 = req.k1 / req.k2 - x1;  // the product of the roots is D/K2
  ASSERT_GT(x2, 2.0 * x1);
  EXPECT_NEAR(x1 * x2, req.torque_surplus / req.k2, 1e-9 * x1 * x2);
  const double p_ss = fc.p_ss(cs.vehicle.fins.cant_rad);
  for (double x : {1.2 * x1, std::sqrt(x1 * x2), x2 / 1.2}) {
    const Released r = release(cs, x, req.cg_angle_rad, 400.0);
    EXPECT_LT(r.worst_late_ratio_error, 0.05) << "dcg " << x;
    EXPECT_NEAR(r.final_ratio, 1.0, 0.05) << "dcg " << x;
  }
  for (double x : {0.8 * x1, 1.2 * x2}) {
    const Released r = release(cs, x, req.cg_angle_rad, 400.0);
    EXPECT_EQ(r.verdict, rc::LockInVerdict::passes_through) << "dcg " << x;
    EXPECT_NEAR(r.final_p, p_ss, 0.05 * p_ss) << "dcg " << x;
  }
}

// Negative cant (docs/physics.md §4 and the motion option's steady resonant start): the spin
// direction follows p_ss < 0, so the start holds p = -p_res; with the spin held it is an
// equilibrium (the closed form at -p_res), and released with the requirement found for
// sigma = -1 the spin stays locked at -p_res 20% above it and breaks out to p_ss 20% below.
TEST(SteadyDynamics, NegativeCantStartsAtMinusPresAndLocksThere) {
  ConstantConditions cc;
  cc.cant_deg = -0.5;
  cc.asymmetries = trim_asymmetry(0.01, 0.8);
  rc::Case cs = constant_case(cc);
  const rc::FlightCondition fc = rc::FlightModel(cs).at(0.0);
  const double p_ss = fc.p_ss(cs.vehicle.fins.cant_rad);
  ASSERT_LT(p_ss, -1.5 * fc.p_res());
  // Held: the start is -p_res and stays at the closed-form trim there.
  rc::MotionOptions held;
  held.t_start_s = 0.0;
  held.t_end_s = 50.0;
  held.output_interval_s = 5.0;
  held.hold_spin = true;
  held.initial.start = rc::StartMode::steady_resonant;
  held.integrator.rtol = 1e-12;
  held.integrator.atol = 1e-14;
  const rc::MotionResult h = rc::simulate_motion(cs, rc::AeroModel::linear, held);
  ASSERT_EQ(h.status, rc::MotionStatus::completed) << h.message;
  EXPECT_DOUBLE_EQ(h.samples.front().state.p, -fc.p_res());
  const rc::cplx xi = rc::linear_steady_trim(fc, cs.asymmetries, -fc.p_res(), 0.0);
  for (const auto& s : h.samples) ASSERT_LT(std::abs(s.state.xi - xi), 1e-9 * std::abs(xi)) << s.time_s;
  // Released, against the requirement for the negative spin.
  rc::Asymmetries a = cs.asymmetries;
  a.cg_offset_m = 0.0;
  const rc::LoadModel l(cs.vehicle, a, rc::AeroModel::linear);
  const rc::RequiredOffset req = rc::required_offset(rc::resonant_state(l, fc, -1.0, fc.p_res(), 0.0), fc);
  ASSERT_EQ(req.status, rc::CgPointStatus::offset_required);
  const Released above = release(cs, 1.2 * req.dcg_m, req.cg_angle_rad, 400.0);
  EXPECT_LT(above.worst_late_ratio_error, 0.05);
  EXPECT_LT(above.final_p, 0.0);
  EXPECT_NEAR(above.final_ratio, -1.0, 0.05);  // the sample's ratio is signed: p / p_res
  const Released below = release(cs, 0.8 * req.dcg_m, req.cg_angle_rad, 400.0);
  EXPECT_EQ(below.verdict, rc::LockInVerdict::passes_through);
  EXPECT_NEAR(below.final_p, p_ss, 0.05 * std::fabs(p_ss));
}
