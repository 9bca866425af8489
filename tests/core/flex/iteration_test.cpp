// The RPM side of the iteration: the linear resonant state satisfies the steady equations
// of docs/physics.md §2 evaluated with LoadModel; the single-point c.g. tolerance matches the
// closed form dcg = D_t / (qbar A C_Na alpha_R) when X = 0 (docs/physics.md §4) at Gamma = theta_m;
// the iteration of an infinitely stiff vehicle converges at once to the rigid tolerance.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "core/flex/iteration.hpp"
#include "core/linear_trim.hpp"
#include "core/loads.hpp"
#include "core/units.hpp"
#include "tests/support/known_cases.hpp"

namespace rollres::core::flex {
namespace {

testing::ConstantConditions lock_in_conditions() {
  testing::ConstantConditions k;
  k.cant_deg = 0.5;  // p_ss above p_res: the fins drive the spin through resonance
  k.c_a = 0.0;       // X = 0: the offset does not move the trim (K2 = 0)
  return k;
}

Case lock_in_case() {
  Case c = testing::constant_case(lock_in_conditions());
  c.asymmetries.c_m0 = 0.02;
  c.asymmetries.c_m0_angle_rad = 0.4;
  return c;
}

Structure eight_blocks(double stiffness_factor) {
  Structure s;
  s.segments.push_back({0.0, 8.0, 5e6 * stiffness_factor, 5e6 * stiffness_factor, 4e6, 0.0, 0.0});
  for (int i = 0; i < 8; ++i) s.blocks.push_back({50.0, 0.5 + i, 0.0, 0.0, 1.0, 0.0, 0.0});
  for (double x : {2.0, 4.5, 6.0}) s.joints.push_back({"j", x, 2e6 * stiffness_factor, 2e6 * stiffness_factor, 0.0});
  return s;
}

TEST(RpmFlexcorIteration, ResonantStateIsSteadyUnderTheLoads) {
  const Case c = lock_in_case();
  const ResonantState s = linear_resonant_state(c, AeroModel::linear, 100.0, false);
  const LoadModel lm(c.vehicle, c.asymmetries, AeroModel::linear);
  const Loads l = lm.evaluate(s.condition, {s.xi, s.w_c, s.p_res_rad_s});
  const FlightCondition& fc = s.condition;
  const cplx I(0, 1);
  const double mV = fc.mass_kg * fc.velocity_m_s;
  // Spec section 2: d xi/dt and d w_c/dt vanish.
  const cplx dxi = s.w_c - I * s.p_res_rad_s * s.xi + l.force_n / mV - (l.axial_n / mV) * s.xi;
  const cplx dwc = I * l.moment_nm / fc.pitch_inertia_kg_m2 - I * (1 - fc.k()) * s.p_res_rad_s * s.w_c;
  EXPECT_LT(std::abs(dxi), 1e-12 * std::abs(s.w_c));
  EXPECT_LT(std::abs(dwc), 1e-10 * std::abs(l.moment_nm) / fc.pitch_inertia_kg_m2 + 1e-14);
}

TEST(RpmFlexcorIteration, SinglePointCgToleranceMatchesTheClosedForm) {
  const Case c = lock_in_case();
  const double t = 100.0;
  const ToleranceMeasure m = single_point_tolerance(c, AeroModel::linear, ToleranceKind::cg_offset, t, false, 72);
  ASSERT_EQ(m.status, "ok") << m.message;
  const FlightCondition fc = FlightModel(c).at(t);
  const double p = fc.p_res();
  const double alpha_r = std::abs(linear_steady_trim(fc, c.asymmetries, p));
  const double qA = fc.qbar_pa * fc.area_m2, d = fc.diameter_m;
  const double d_t = qA * d * (fc.c_l_delta * c.vehicle.fins.cant_rad + fc.c_lp * p * d / (2 * fc.velocity_m_s));
  ASSERT_GT(d_t, 0.0);
  EXPECT_NEAR(*m.value / (d_t / (qA * fc.c_n_alpha * alpha_r)), 1.0, 1e-8);
  // The worst orientation is perpendicular to the trim, ahead of it: Gamma = arg xi + 90 deg,
  // which is theta_m up to the phase offset a Mq / (p b) of the resonant trim from -90 deg.
  const cplx xi = linear_steady_trim(fc, c.asymmetries, p);
  EXPECT_NEAR(std::remainder(m.gamma_rad - std::arg(xi) - units::kPi / 2, 2 * units::kPi), 0.0, 1e-4);
  const LinearTrimTerms tt = linear_trim_terms(fc, c.asymmetries);
  EXPECT_NEAR(std::remainder(m.gamma_rad - c.asymmetries.c_m0_angle_rad, 2 * units::kPi), 0.0,
              1.5 * std::fabs(tt.a * tt.m_q / (p * tt.b)));
  // The linear model has no induced roll: no intercept at dcg = 0.
  EXPECT_EQ(single_point_tolerance(c, AeroModel::linear, ToleranceKind::c_m0_intercept, t, false).status, "no_intercept");
}

TEST(RpmFlexcorIteration, StiffVehicleConvergesToTheRigidTolerance) {
  const Case c = lock_in_case();
  IterationOptions o;
  o.time_s = 100.0;
  const FlexModel stiff(eight_blocks(1e6), {}, c.vehicle.reference_diameter_m, c.vehicle.propulsion.nozzle_x_m);
  const IterationResult r = iterate_rpm_flexcor(c, AeroModel::linear, stiff, o);
  ASSERT_EQ(r.status, "converged") << r.message;
  ASSERT_EQ(r.passes.size(), 2u);
  EXPECT_NEAR(*r.passes[1].tolerance.value / *r.passes[0].tolerance.value, 1.0, 1e-5);
  // The default tolerance is DELCG over the trajectory; FLEXCOR then runs at the time that set it.
  ASSERT_TRUE(r.passes[0].tolerance.time_s.has_value());
  EXPECT_EQ(r.passes[1].flex_condition.time_s, *r.passes[0].tolerance.time_s);
  // A flexible vehicle: every pass reported, each a change against the previous one.
  const FlexModel soft(eight_blocks(1.0), {}, c.vehicle.reference_diameter_m, c.vehicle.propulsion.nozzle_x_m);
  const IterationResult f = iterate_rpm_flexcor(c, AeroModel::linear, soft, o);
  ASSERT_GE(f.passes.size(), 2u) << f.message;
  EXPECT_GT(std::fabs(*f.passes[1].change_fraction), 1e-4);
  for (std::size_t i = 1; i < f.passes.size(); ++i) EXPECT_TRUE(f.passes[i].change_fraction.has_value());
  // A trajectory-wide tolerance names the time that set it; the next pass evaluates there.
  ToleranceFunction named = [](const Case& cc, double) {
    ToleranceMeasure m = single_point_tolerance(cc, AeroModel::linear, ToleranceKind::cg_offset, 70.0, false, 8);
    m.time_s = 70.0;
    return m;
  };
  const IterationResult w = iterate_rpm_flexcor(c, AeroModel::linear, soft, o, named);
  ASSERT_GE(w.passes.size(), 2u);
  EXPECT_EQ(w.passes[1].state.time_s, 70.0);
  EXPECT_EQ(w.passes[1].flex_condition.time_s, 70.0);
  // The contour's elastic variant: the last pass's corrected vehicle.
  const ElasticCase ec = elastic_case(c, AeroModel::linear, eight_blocks(1.0), {}, o);
  EXPECT_EQ(ec.corrected.vehicle.aero.c_n_alpha, ec.iteration.passes.back().corrected.vehicle.aero.c_n_alpha);
  EXPECT_NE(ec.corrected.vehicle.aero.c_n_alpha, c.vehicle.aero.c_n_alpha);
}

}  // namespace
}  // namespace rollres::core::flex

namespace rollres::core::flex {
namespace {

// The lock-in case with an induced roll moment C_lI = 0.8 alpha_T sin(4 phi_a), the trim
// oriented so that sin(4 phi_a) is near -1 at resonance: the induced roll opposes the fins.
Case induced_case() {
  Case c = lock_in_case();
  c.asymmetries.c_m0_angle_rad = units::deg_to_rad(67.5);
  CoefficientTable& t = c.vehicle.nonlinear.c_li;
  t.angle_rad = {0.0, 0.2};
  t.mach = {0.5, 3.0};
  t.values = {0.0, 0.0, 0.16, 0.16};
  return c;
}

TEST(RpmFlexcorIteration, CmoInterceptBalancesTheRollAndSurvivesAStiffStructure) {
  const Case c = induced_case();
  const double t = 100.0;
  const ToleranceMeasure m = single_point_tolerance(c, AeroModel::nonlinear, ToleranceKind::c_m0_intercept, t, false);
  ASSERT_EQ(m.status, "ok") << m.message;
  // At the intercept the roll balance holds: the resonant trim's loads give zero surplus.
  auto surplus = [&](double mag) {
    Case cc = c;
    cc.asymmetries.c_m0 = mag;
    const ResonantState s = linear_resonant_state(cc, AeroModel::nonlinear, t, false);
    const LoadModel lm(cc.vehicle, cc.asymmetries, AeroModel::nonlinear);
    return lm.evaluate(s.condition, {s.xi, s.w_c, s.p_res_rad_s}).roll.total();
  };
  EXPECT_GT(surplus(0.99 * *m.value), 0.0);
  EXPECT_LT(surplus(1.01 * *m.value), 0.0);
  IterationOptions o;
  o.time_s = t;
  o.tolerance = ToleranceKind::c_m0_intercept;
  const FlexModel stiff(eight_blocks(1e6), {}, c.vehicle.reference_diameter_m, c.vehicle.propulsion.nozzle_x_m);
  const IterationResult r = iterate_rpm_flexcor(c, AeroModel::nonlinear, stiff, o);
  ASSERT_EQ(r.status, "converged") << r.message;
  EXPECT_NEAR(*r.passes[1].tolerance.value / *m.value, 1.0, 1e-5);
  // A flexible structure moves the intercept; each pass is reported against the previous.
  const FlexModel soft(eight_blocks(1.0), {}, c.vehicle.reference_diameter_m, c.vehicle.propulsion.nozzle_x_m);
  const IterationResult f = iterate_rpm_flexcor(c, AeroModel::nonlinear, soft, o);
  ASSERT_GE(f.passes.size(), 2u) << f.message;
  ASSERT_TRUE(f.passes[1].change_fraction.has_value()) << f.message;
  EXPECT_GT(std::fabs(*f.passes[1].change_fraction), 1e-4);
}

}  // namespace
}  // namespace rollres::core::flex

namespace rollres::core::flex {
namespace {

TEST(RpmFlexcorIteration, ResonanceAnalysisStateAgreesWithTheLinearTrimWithoutOffset) {
  // For linear aerodynamics the resonance analysis is the same closed form; without a c.g.
  // offset the two sources must agree.
  Case c = lock_in_case();
  c.asymmetries.cg_offset_m = 0.0;
  const ResonantState a = linear_resonant_state(c, AeroModel::linear, 100.0, false);
  const ResonanceStateResult b = resonance_analysis_state(c, AeroModel::linear, 100.0, false);
  ASSERT_TRUE(b.ok) << b.message;
  EXPECT_NEAR(std::abs(b.state.xi - a.xi), 0.0, 1e-14);
  EXPECT_NEAR(std::abs(b.state.w_c - a.w_c), 0.0, 1e-14);
  EXPECT_EQ(b.state.p_res_rad_s, a.p_res_rad_s);
  // Nonlinear: at the seed's p1/p2 state, w_c makes d xi/dt vanish under the loads (spec 2).
  const Case ci = induced_case();
  const ResonanceStateResult n = resonance_analysis_state(ci, AeroModel::nonlinear, 100.0, false);
  ASSERT_TRUE(n.ok) << n.message;
  ASSERT_GT(std::abs(n.state.xi), 0.0);
  Asymmetries no_offset = ci.asymmetries;
  no_offset.cg_offset_m = 0.0;
  const LoadModel lm(ci.vehicle, no_offset, AeroModel::nonlinear);
  const FlightCondition& fc = n.state.condition;
  const Loads l = lm.evaluate(fc, {n.state.xi, n.state.w_c, n.state.p_res_rad_s});
  const double mV = fc.mass_kg * fc.velocity_m_s;
  const cplx dxi = n.state.w_c - cplx(0, 1) * n.state.p_res_rad_s * n.state.xi + l.force_n / mV - (l.axial_n / mV) * n.state.xi;
  EXPECT_LT(std::abs(dxi), 1e-12 * std::abs(n.state.w_c));
}

}  // namespace
}  // namespace rollres::core::flex

namespace rollres::core::flex {
namespace {

// Cancellation (FlexOptions::cancel, IterationOptions::cancel): a named outcome, no
// corrections, and the passes finished before the flag are kept.
TEST(RpmFlexcorIteration, CancellationIsANamedOutcomeAtEveryLevel) {
  const Case c = lock_in_case();
  std::atomic<bool> cancel{true};
  FlexOptions fo;
  fo.cancel = &cancel;
  // Set before the model is built: the construction stops before the modes.
  const FlexModel stopped(eight_blocks(1.0), fo, c.vehicle.reference_diameter_m, c.vehicle.propulsion.nozzle_x_m);
  EXPECT_TRUE(stopped.cancelled());
  const FlightCondition fc = FlightModel(c).at(100.0);
  EXPECT_EQ(stopped.correct(fc, c.asymmetries, {}).status, FlexStatus::cancelled);
  // Set after: the model is whole, correct() stops at once.
  cancel = false;
  const FlexModel built(eight_blocks(1.0), fo, c.vehicle.reference_diameter_m, c.vehicle.propulsion.nozzle_x_m);
  EXPECT_FALSE(built.cancelled());
  const FlexCorrection whole = built.correct(fc, c.asymmetries, linear_resonant_state(c, AeroModel::linear, 100.0, false).gamma);
  EXPECT_EQ(whole.status, FlexStatus::ok) << whole.message;
  cancel = true;
  EXPECT_EQ(built.correct(fc, c.asymmetries, {}).status, FlexStatus::cancelled);
  // The iteration: the flag set while pass 1's tolerance is measured stops it before pass 2.
  cancel = false;
  IterationOptions o;
  o.time_s = 100.0;
  o.cancel = &cancel;
  int calls = 0;
  ToleranceFunction tol = [&](const Case& cc, double t) {
    if (++calls == 2) cancel = true;  // pass 0, then pass 1
    return single_point_tolerance(cc, AeroModel::linear, ToleranceKind::cg_offset, t, false, 8);
  };
  const IterationResult r = iterate_rpm_flexcor(c, AeroModel::linear, built, o, tol);
  EXPECT_EQ(r.status, "cancelled") << r.message;
  EXPECT_EQ(r.passes.size(), 2u);
  EXPECT_NE(r.message.find("before pass 2"), std::string::npos) << r.message;
  // The same iteration without the flag runs on.
  cancel = false;
  calls = -100;
  const IterationResult full = iterate_rpm_flexcor(c, AeroModel::linear, built, o, tol);
  EXPECT_NE(full.status, "cancelled");
  EXPECT_GT(full.passes.size(), 2u);
}

TEST(FlexModelMesh, TheMeshSizeIsKnownBeforeAnythingIsBuilt) {
  const Structure s = eight_blocks(1.0);
  for (int n : {8, 60, 123}) {
    FlexOptions o;
    o.beam.min_elements = n;
    const FlexModel m(s, o, 0.38, 7.5);
    EXPECT_EQ(FlexModel::mesh_elements(s, o, 0.38, 7.5), static_cast<int>(m.plane(Plane::pitch).beam.station_m.size()) - 1);
  }
}

}  // namespace
}  // namespace rollres::core::flex
