// options.accuracy (core/motion_tolerances.hpp): every method and ERK table, at the
// default accuracy, meets its target, max_t |alpha_T - alpha_T,ref| <= accuracy alpha_s,
// against a reference run at rtol 1e-12 (CVODE Adams, atol 1e-14), on the known-answer
// cases of docs/physics.md §9, the lock-in cases (released from the steady resonant state,
// 20% above and below the requirement) and the benchmark's Aerobee-class trajectory, with
// linear and with nonlinear principal aerodynamics (the same reference, same model).
// The known-answer cases are also held to their closed forms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "bench/motion_cases.hpp"
#include "core/linear_trim.hpp"
#include "core/motion.hpp"
#include "core/motion_tolerances.hpp"
#include "core/units.hpp"
#include "tests/support/known_cases.hpp"
#include "tests/support/motion_compare.hpp"

namespace rollres::core {
namespace {

using testing::ConstantConditions;
using testing::constant_case;
using units::deg_to_rad;
using Method = IntegratorOptions::Method;
using Table = IntegratorOptions::ErkTable;

struct MethodCase {
  const char* name;
  Method method;
  Table table;
};
void PrintTo(const MethodCase& m, std::ostream* os) { *os << m.name; }

// A motion case: the case, its window and start, and the grid.
struct MotionRun {
  Case c;
  MotionOptions o;
  AeroModel model = AeroModel::linear;
};

MotionOptions window(double t_end, double interval) {
  MotionOptions o;
  o.t_start_s = 0.0;
  o.t_end_s = t_end;
  o.output_interval_s = interval;
  return o;
}

// 9.1: the spin held at resonance with every asymmetry, from rest (the trim builds up).
MotionRun held_at_resonance() {
  ConstantConditions cc;
  cc.c_npa = 0.8;
  cc.thrust_n = 6000.0;
  cc.mass_flow_kg_s = 12.0;
  MotionRun r{constant_case(cc), window(300.0, 0.5)};
  r.c.asymmetries = {0.004, deg_to_rad(200.0), 0.002, deg_to_rad(30.0), deg_to_rad(0.1), deg_to_rad(-50.0), 0.002,
                     deg_to_rad(100.0)};
  r.o.hold_spin = true;
  r.o.initial.p_rad_s = FlightModel(r.c).at(0.0).p_res();
  return r;
}

// 9.2: free motion without spin, released with a pitch rate.
MotionRun free_motion() {
  MotionRun r{constant_case(), window(20.0, 0.01)};
  r.c.vehicle.fins.cant_rad = 0.0;
  r.o.initial.q_rad_s = deg_to_rad(5.0);
  return r;
}

// 9.3/9.4: powered, every asymmetry, spinning up through resonance.
MotionRun spin_up_through_resonance() {
  ConstantConditions cc;
  cc.thrust_n = 6000.0;
  cc.mass_flow_kg_s = 12.0;
  cc.c_npa = 0.5;
  cc.cant_deg = 0.5;
  MotionRun r{constant_case(cc), window(40.0, 0.05)};
  r.c.asymmetries = {0.003, deg_to_rad(40.0), 0.002, deg_to_rad(10.0), deg_to_rad(0.05), deg_to_rad(-70.0), 0.001,
                     deg_to_rad(135.0)};
  return r;
}

// The lock-in cases of motion_test.cpp: 0.5 deg cant, C_m0 = 0.02 at 30 deg, the c.g.
// offset at `factor` times the hand-calculated requirement (0.021832 m), released from
// the steady resonant state for 300 s.
MotionRun lock_in(double factor) {
  MotionRun r{testing::lock_in_case(), window(300.0, 0.5)};
  r.c.asymmetries.cg_offset_m = factor * 0.021832;
  r.c.asymmetries.cg_offset_angle_rad = r.c.asymmetries.c_m0_angle_rad;
  r.o.initial.start = StartMode::steady_resonant;
  return r;
}

MotionRun aerobee_trajectory() { return {bench::aerobee_class_case(), window(60.0, 0.1)}; }

// The benchmark's nonlinear case: the same trajectory, principal C_N and C_m tabulated in angle.
MotionRun aerobee_nonlinear() {
  return {bench::aerobee_class_nonlinear_case(), window(60.0, 0.1), AeroModel::nonlinear};
}

MotionResult reference(const MotionRun& r) {
  MotionOptions o = r.o;
  o.integrator.method = Method::adams;
  o.integrator.rtol = 1e-12;
  o.integrator.atol = 1e-14;
  return simulate_motion(r.c, r.model, o);
}

// max over the grid of |alpha_T - alpha_T,ref|; both runs give the same grid.
double alpha_t_error(const MotionResult& a, const MotionResult& ref) {
  const testing::AlphaTDifference d = testing::alpha_t_difference(a, ref);
  EXPECT_EQ(d.rows, d.ref_rows);
  return d.max_rad;
}

double max_alpha_t(const MotionResult& r) {
  double m = 0;
  for (const auto& s : r.samples)
    if (s.on_grid) m = std::max(m, s.alpha_t);
  return m;
}

class Accuracy : public ::testing::TestWithParam<MethodCase> {
 protected:
  // The run at the default accuracy meets its target against the reference; returns it.
  MotionResult check(const char* what, const MotionRun& r) {
    MotionOptions o = r.o;
    o.integrator.method = GetParam().method;
    o.integrator.erk_table = GetParam().table;
    const MotionResult got = simulate_motion(r.c, r.model, o);
    EXPECT_EQ(got.status, MotionStatus::completed) << what << ": " << got.message;
    const MotionResult ref = reference(r);
    // The target holds relative to the scale and to the reference's own max alpha_T.
    const double target = kDefaultAccuracy * std::min(got.tolerances.alpha_t_scale_rad, max_alpha_t(ref));
    const double err = alpha_t_error(got, ref);
    EXPECT_LE(err, target) << what << ": " << got.steps << " steps";
    std::printf("  %-22s %-17s err/target %.3f  scale/max %.3f (%s)  steps %ld  rhs %ld\n", what, GetParam().name,
                err / target, got.tolerances.alpha_t_scale_rad / max_alpha_t(ref), got.tolerances.alpha_t_scale_from,
                got.steps, got.rhs_evaluations);
    EXPECT_FALSE(got.tolerances.rtol_given);
    EXPECT_EQ(got.tolerances.accuracy, kDefaultAccuracy);
    return got;
  }
};

TEST_P(Accuracy, HeldAtResonanceMeetsTheTargetAndTheClosedFormTrim) {
  const MotionRun r = held_at_resonance();
  const MotionResult got = check("held at resonance", r);
  // 300 s is about 20 trim time constants: the end is the closed-form steady trim.
  const FlightCondition fc = FlightModel(r.c).at(0.0);
  const cplx xi_ss = linear_steady_trim(fc, r.c.asymmetries, r.o.initial.p_rad_s);
  EXPECT_LT(std::abs(got.samples.back().state.xi - xi_ss), 2 * kDefaultAccuracy * got.tolerances.alpha_t_scale_rad);
}

TEST_P(Accuracy, FreeMotionMeetsTheTargetAndTheClosedFormPeak) {
  const MotionRun r = free_motion();
  const MotionResult got = check("free motion", r);
  const FlightCondition fc = FlightModel(r.c).at(0.0);
  const LinearTrimTerms t = linear_trim_terms(fc, r.c.asymmetries);
  const double sigma = (t.a - t.m_q) / 2.0, omega_d = std::sqrt(t.omega_squared - t.a * t.m_q - sigma * sigma);
  const double t_peak = std::atan(omega_d / sigma) / omega_d;
  const double peak = r.o.initial.q_rad_s / omega_d * std::exp(-sigma * t_peak) * std::sin(omega_d * t_peak);
  EXPECT_NEAR(got.peak_alpha_t, peak, kDefaultAccuracy * got.tolerances.alpha_t_scale_rad);
}

TEST_P(Accuracy, SpinUpThroughResonanceMeetsTheTarget) { check("spin-up", spin_up_through_resonance()); }

TEST_P(Accuracy, LockInCasesMeetTheTargetAndKeepTheirVerdicts) {
  EXPECT_EQ(check("lock-in 1.2", lock_in(1.2)).lock_in.verdict, LockInVerdict::locked_in);
  EXPECT_EQ(check("lock-in 0.8", lock_in(0.8)).lock_in.verdict, LockInVerdict::passes_through);
}

TEST_P(Accuracy, AerobeeClassTrajectoryMeetsTheTarget) { check("aerobee trajectory", aerobee_trajectory()); }

TEST_P(Accuracy, AerobeeClassNonlinearAeroMeetsTheTarget) { check("aerobee nonlinear", aerobee_nonlinear()); }

INSTANTIATE_TEST_SUITE_P(Methods, Accuracy,
                         ::testing::Values(MethodCase{"adams", Method::adams, Table::dormand_prince_5},
                                           MethodCase{"bdf", Method::bdf, Table::dormand_prince_5},
                                           MethodCase{"erk_dormand_prince_5", Method::erk, Table::dormand_prince_5},
                                           MethodCase{"erk_verner_6", Method::erk, Table::verner_6},
                                           MethodCase{"erk_fehlberg_8", Method::erk, Table::fehlberg_8}),
                         [](const ::testing::TestParamInfo<MethodCase>& i) { return std::string(i.param.name); });

// Given tolerances override the derived ones, each on its own; provenance says which.
TEST(AccuracyOptions, GivenToleranceOverridesItsDerivedOne) {
  const MotionRun r = spin_up_through_resonance();
  MotionOptions o = r.o;
  o.integrator.rtol = 1e-9;
  MotionResult got = simulate_motion(r.c, AeroModel::linear, o);
  EXPECT_TRUE(got.tolerances.rtol_given);
  EXPECT_FALSE(got.tolerances.atol_given);
  EXPECT_EQ(got.tolerances.rtol, 1e-9);
  const double derived_atol = got.tolerances.atol[0];
  o.integrator.atol = 1e-13;
  got = simulate_motion(r.c, AeroModel::linear, o);
  EXPECT_TRUE(got.tolerances.atol_given);
  for (const double a : got.tolerances.atol) EXPECT_EQ(a, 1e-13);
  EXPECT_NE(derived_atol, 1e-13);
}

// The scale is the closed-form steady trim at the start (or the initial motion, or the
// floor), the derived atol is proportional to the accuracy, and the derived rtol is its
// floor at every accuracy (the error test is absolute).
TEST(AccuracyOptions, ScaleIsTheStartTrimAndTolerancesFollowTheAccuracy) {
  const MotionRun r = held_at_resonance();
  const FlightCondition fc = FlightModel(r.c).at(0.0);
  MotionState s0;
  s0.p = r.o.initial.p_rad_s;
  const double trim = std::abs(linear_steady_trim(fc, r.c.asymmetries, s0.p));
  EXPECT_DOUBLE_EQ(alpha_t_scale(fc, r.c.asymmetries, s0), trim);
  EXPECT_EQ(alpha_t_scale(fc, Asymmetries{}, MotionState{}), kAlphaTScaleFloorRad);
  s0.w_c = cplx(0.0, 10.0 * fc.omega() * trim);  // a pitch rate worth ten trims
  EXPECT_DOUBLE_EQ(alpha_t_scale(fc, r.c.asymmetries, s0), 10.0 * trim);
  MotionIntegratorOptions g;
  const MotionTolerances a = derive_tolerances(1e-6, g, fc, r.c.asymmetries, s0);
  const MotionTolerances b = derive_tolerances(1e-8, g, fc, r.c.asymmetries, s0);
  EXPECT_EQ(a.rtol, kDerivedRtol);
  EXPECT_EQ(b.rtol, kDerivedRtol);
  for (int i = 0; i < MotionState::kSize; ++i) EXPECT_NEAR(b.atol[i] / a.atol[i], 1e-2, 1e-15);
  EXPECT_NEAR(a.atol[2] / a.atol[0], fc.omega(), 1e-12 * fc.omega());  // w_c scales with omega
}

// The quasi-steady peak: with constant conditions it is the closed-form trim at the held
// spin, or at the steady roll rate p_ss of the cant; on the trajectory it sets the scale,
// above the start's trim and below the reference's max alpha_T.
TEST(AccuracyOptions, QuasiSteadyPeakIsTheClosedFormTrimOfTheQuasiSteadySpin) {
  const MotionRun held = held_at_resonance();
  const FlightModel fh(held.c);
  MotionState s0;
  s0.p = held.o.initial.p_rad_s;
  const double cant = held.c.vehicle.fins.cant_rad;
  EXPECT_DOUBLE_EQ(quasi_steady_trim_peak(fh, 0.0, 300.0, held.c.asymmetries, cant, s0, true),
                   std::abs(linear_steady_trim(fh.at(0.0), held.c.asymmetries, s0.p)));
  const MotionRun up = spin_up_through_resonance();
  const FlightModel fu(up.c);
  const double p_ss = fu.at(0.0).p_ss(up.c.vehicle.fins.cant_rad);
  EXPECT_NEAR(quasi_steady_trim_peak(fu, 0.0, 40.0, up.c.asymmetries, up.c.vehicle.fins.cant_rad, MotionState{}, false),
              std::abs(linear_steady_trim(fu.at(0.0), up.c.asymmetries, p_ss)), 1e-12);
  const MotionRun tr = aerobee_trajectory();
  const MotionResult got = simulate_motion(tr.c, AeroModel::linear, tr.o);
  EXPECT_STREQ(got.tolerances.alpha_t_scale_from, "quasi_steady_peak");
  const FlightModel ft(tr.c);
  EXPECT_GT(got.tolerances.alpha_t_scale_rad, alpha_t_scale(ft.at(0.0), tr.c.asymmetries, MotionState{}));
  EXPECT_LT(got.tolerances.alpha_t_scale_rad, max_alpha_t(reference(tr)));
}

}  // namespace
}  // namespace rollres::core
