// DELCG (docs/physics.md §4) against independent truths: the full steady solution with
// the offset (closed form including i X Delta) must balance the roll through
// LoadModel::evaluate at dcg_req; the worst orientation against docs/physics.md §4's Gamma =
// theta_m; the symmetries of 9.3; the crossing against the analytic p_ss = p_res time; the
// gamma_intersection meetings against alpha_R = alpha* and the C_lI-free requirement there.
#include <gtest/gtest.h>

#include <cmath>

#include "core/cg_tolerance.hpp"
#include "core/linear_trim.hpp"
#include "core/loads.hpp"
#include "core/steady_state.hpp"
#include "core/units.hpp"
#include "tests/support/known_cases.hpp"

namespace rc = rollres::core;
using rc::cplx;
using rollres::testing::ConstantConditions;
using rollres::testing::constant_case;
using rollres::units::deg_to_rad;
using rollres::units::kPi;

namespace {

double angle_diff(double a, double b) { return std::remainder(a - b, 2 * kPi); }

// Roll moment in the spin's sense minus Ix pdot at the steady trim WITH the offset,
// everything through the closed form and LoadModel::evaluate (linear model).
double roll_balance(const rc::Case& cs, const rc::FlightCondition& fc, double dcg, double gamma, double p,
                    double pdot) {
  rc::Asymmetries a = cs.asymmetries;
  a.cg_offset_m = dcg;
  a.cg_offset_angle_rad = gamma;
  const rc::LoadModel l(cs.vehicle, a, rc::AeroModel::linear);
  const cplx xi = rc::linear_steady_trim(fc, a, p, pdot);
  const rc::Loads ld = l.evaluate(fc, {xi, cplx(0.0), p});
  return (p < 0 ? -1.0 : 1.0) * (ld.roll.total() - fc.roll_inertia_kg_m2 * pdot);
}

rc::Case resonant_case(ConstantConditions cc, double theta_m = 0.8) {
  rc::Case cs = constant_case(cc);
  cs.asymmetries.c_m0 = 0.002;
  cs.asymmetries.c_m0_angle_rad = theta_m;
  return cs;
}

}  // namespace

// Spec section 4: for the linear model and p > 0 the worst orientation is Gamma = theta_m.
// Exact when the trim lags by exactly 90 deg (a Mq = 0, pdot = 0). Reversing the spin flips
// the trim to the other side (phase +90 deg) and with it the worst orientation relative to
// the trim (from arg xi_R + 90 deg to arg xi_R - 90 deg); in absolute terms it stays at
// theta_m, since L_cg = qbar A C_Na dcg alpha_T sin(arg xi - Gamma) must now be positive.
TEST(CgTolerance, WorstOrientationIsThetaMAndFlipsWithSpin) {
  ConstantConditions cc;
  cc.c_mq = 0.0;
  for (double cant : {0.5, -0.5}) {
    cc.cant_deg = cant;
    const rc::Case cs = resonant_case(cc, 0.8);
    rc::CgToleranceOptions o;
    const rc::CgHistory h(cs, rc::AeroModel::linear, o);
    const rc::CgTimePoint pt = h.at(100.0);
    ASSERT_EQ(pt.family.size(), 1u);
    EXPECT_NEAR(angle_diff(pt.family[0].offset.cg_angle_rad, 0.8), 0.0, 1e-10) << "cant " << cant;
    EXPECT_NEAR(pt.family[0].phase, cant > 0 ? -kPi / 2 : kPi / 2, 1e-10);
    const double relative = angle_diff(pt.family[0].offset.cg_angle_rad, 0.8 + pt.family[0].phase);
    EXPECT_NEAR(relative, cant > 0 ? kPi / 2 : -kPi / 2, 1e-10);
  }
  // With pitch damping the lag is not exactly 90 deg; the worst orientation stays
  // perpendicular to the trim, arg xi_R + 90 deg (spec 9.3).
  cc = ConstantConditions{};
  cc.cant_deg = 0.5;
  const rc::Case cs = resonant_case(cc, -2.0);
  const rc::FlightCondition fc = rc::FlightModel(cs).at(0.0);
  const rc::LoadModel l(cs.vehicle, cs.asymmetries, rc::AeroModel::linear);
  const rc::ResonantState s = rc::resonant_state(l, fc, 1.0, fc.p_res(), 0.0);
  ASSERT_TRUE(s.ok);
  const rc::RequiredOffset r = rc::required_offset(s, fc);
  EXPECT_NEAR(angle_diff(r.cg_angle_rad, std::arg(s.xi) + kPi / 2), 0.0, 1e-10);
}

// Spec 9.3: L_cg (through LoadModel::evaluate) is zero for Delta parallel to xi and
// largest, qbar A C_Na dcg alpha_T, for Delta perpendicular.
TEST(CgTolerance, OffsetRollMomentParallelAndPerpendicular) {
  const rc::Case cs = constant_case();
  const rc::FlightCondition fc = rc::FlightModel(cs).at(0.0);
  const cplx xi = std::polar(0.01, 0.6);
  const double dcg = 0.003;
  auto l_cg = [&](double gamma) {
    rc::Asymmetries a;
    a.cg_offset_m = dcg;
    a.cg_offset_angle_rad = gamma;
    return rc::LoadModel(cs.vehicle, a, rc::AeroModel::linear).evaluate(fc, {xi, cplx(0.0), 1.0}).roll.cg_offset_nm;
  };
  const double full = fc.qbar_pa * fc.area_m2 * fc.c_n_alpha * dcg * std::abs(xi);
  EXPECT_NEAR(l_cg(0.6), 0.0, 1e-12 * full);
  EXPECT_NEAR(l_cg(0.6 + kPi), 0.0, 1e-12 * full);
  EXPECT_NEAR(std::fabs(l_cg(0.6 + kPi / 2)), full, 1e-12 * full);
  for (int j = 0; j < 36; ++j) EXPECT_LE(std::fabs(l_cg(j * kPi / 18)), full * (1 + 1e-12));
}

// Spec 9.3: rotating every asymmetry by chi rotates xi_ss by chi (closed form and Newton);
// reversing the forcing reverses xi.
TEST(CgTolerance, RotatingTheAsymmetriesRotatesTheTrim) {
  ConstantConditions cc;
  cc.thrust_n = 2000;
  cc.mass_flow_kg_s = 8;
  rc::Case cs = constant_case(cc);
  cs.asymmetries.c_m0 = 0.002;
  cs.asymmetries.c_m0_angle_rad = 0.4;
  cs.asymmetries.thrust_misalignment_rad = deg_to_rad(0.05);
  cs.asymmetries.thrust_misalignment_angle_rad = 1.9;
  cs.asymmetries.cg_offset_m = 0.001;
  cs.asymmetries.cg_offset_angle_rad = -0.3;
  const rc::FlightCondition fc = rc::FlightModel(cs).at(0.0);
  const double p = 0.95 * fc.p_res();
  const double chi = 1.1;
  rc::Asymmetries r = cs.asymmetries;
  r.c_m0_angle_rad += chi;
  r.thrust_misalignment_angle_rad += chi;
  r.cg_offset_angle_rad += chi;
  const cplx x0 = rc::linear_steady_trim(fc, cs.asymmetries, p, 0.1);
  const cplx x1 = rc::linear_steady_trim(fc, r, p, 0.1);
  EXPECT_LT(std::abs(x1 - x0 * std::polar(1.0, chi)), 1e-12 * std::abs(x0));
  // Newton on LoadModel, a second method.
  const rc::LoadModel l0(cs.vehicle, cs.asymmetries, rc::AeroModel::linear), l1(cs.vehicle, r, rc::AeroModel::linear);
  const rc::SteadyEquations e0(l0, fc), e1(l1, fc);
  const rc::SteadySolution n0 = rc::solve_steady(e0, p, 0.1, {}), n1 = rc::solve_steady(e1, p, 0.1, {});
  ASSERT_EQ(n0.status, rc::SteadyStatus::converged);
  ASSERT_EQ(n1.status, rc::SteadyStatus::converged);
  EXPECT_LT(std::abs(n1.state.xi - n0.state.xi * std::polar(1.0, chi)), 1e-9 * std::abs(n0.state.xi));
  // Reversing the forcing (every asymmetry turned by pi) reverses xi.
  rc::Asymmetries rev = cs.asymmetries;
  rev.c_m0 = -rev.c_m0;
  rev.thrust_misalignment_angle_rad += kPi;
  rev.cg_offset_angle_rad += kPi;
  EXPECT_LT(std::abs(rc::linear_steady_trim(fc, rev, p, 0.1) + x0), 1e-12 * std::abs(x0));
}

// The family: member j equals a separate analysis of the case with every asymmetry
// rotated by Gamma_j (dcg equal, worst orientation turned by Gamma_j).
TEST(CgTolerance, FamilyMembersAreRotatedCases) {
  ConstantConditions cc;
  cc.cant_deg = 0.5;
  const rc::Case cs = resonant_case(cc, 0.3);
  rc::CgToleranceOptions o;
  o.gamma_family_rad = {0.0, 0.5, 2.0};
  const rc::CgTimePoint fam = rc::CgHistory(cs, rc::AeroModel::linear, o).at(50.0);
  for (std::size_t j = 0; j < 3; ++j) {
    rc::Case r = cs;
    r.asymmetries.c_m0_angle_rad += o.gamma_family_rad[j];
    const rc::CgTimePoint one = rc::CgHistory(r, rc::AeroModel::linear, {}).at(50.0);
    EXPECT_NEAR(fam.family[j].offset.dcg_m, one.family[0].offset.dcg_m, 1e-12 * one.family[0].offset.dcg_m);
    EXPECT_NEAR(angle_diff(fam.family[j].offset.cg_angle_rad, one.family[0].offset.cg_angle_rad), 0.0, 1e-9);
  }
}

// dcg_req balances the roll of the full steady solution with the offset at the worst
// orientation, for drag (X < 0: one positive root) and thrust (X > 0: the smaller root);
// 20% off it the balance has the expected sign.
TEST(CgTolerance, RequiredOffsetBalancesTheRollOfTheFullTrim) {
  for (double thrust : {0.0, 800.0}) {
    ConstantConditions cc;
    cc.cant_deg = 0.25;
    cc.thrust_n = thrust;
    rc::Case cs = resonant_case(cc, 0.8);
    cs.asymmetries.c_m0 = 0.01;
    const rc::FlightCondition fc = rc::FlightModel(cs).at(0.0);
    const rc::LoadModel l(cs.vehicle, cs.asymmetries, rc::AeroModel::linear);
    const rc::ResonantState s = rc::resonant_state(l, fc, 1.0, fc.p_res(), 0.0);
    const rc::RequiredOffset r = rc::required_offset(s, fc);
    ASSERT_EQ(r.status, rc::CgPointStatus::offset_required) << "T = " << thrust;
    EXPECT_EQ(r.k2 > 0, fc.axial_force_n() > 0);
    const double scale = std::fabs(r.torque_surplus);
    EXPECT_NEAR(roll_balance(cs, fc, r.dcg_m, r.cg_angle_rad, s.p, 0.0), 0.0, 1e-9 * scale);
    EXPECT_GT(roll_balance(cs, fc, 0.8 * r.dcg_m, r.cg_angle_rad, s.p, 0.0), 0.0);
    EXPECT_LT(roll_balance(cs, fc, 1.2 * r.dcg_m, r.cg_angle_rad, s.p, 0.0), 0.0);
    // The spec's coefficients (no lateral thrust): K1 = qbar A C_Na alpha_R and, at exact
    // resonance, K2 = qbar A C_Na X / (I p b) up to the small Re(den) of a Mq != 0.
    const double qA = fc.qbar_pa * fc.area_m2;
    EXPECT_NEAR(r.k1, qA * fc.c_n_alpha * std::abs(s.xi), 1e-10 * r.k1);
    const rc::LinearTrimTerms t = rc::linear_trim_terms(fc, cs.asymmetries);
    const double k2_spec = qA * fc.c_n_alpha * fc.axial_force_n() / (fc.pitch_inertia_kg_m2 * s.p * t.b);
    EXPECT_NEAR(r.k2, k2_spec, 0.01 * std::fabs(k2_spec));
  }
}

// Under thrust (X > 0) the offset's own trim feeds the spin: the retarding moment peaks at
// K1^2 / (4 K2); a larger surplus has no real root and no offset holds resonance. Checked
// against the full trim: the balance never reaches zero over a scan of offsets.
TEST(CgTolerance, ThrustWithNoRealRoot) {
  ConstantConditions cc;
  cc.cant_deg = 2.0;
  cc.thrust_n = 20000.0;
  cc.c_mq = -2000.0;
  const rc::Case cs = resonant_case(cc, 0.8);
  const rc::FlightCondition fc = rc::FlightModel(cs).at(0.0);
  const rc::LoadModel l(cs.vehicle, cs.asymmetries, rc::AeroModel::linear);
  const rc::ResonantState s = rc::resonant_state(l, fc, 1.0, fc.p_res(), 0.0);
  const rc::RequiredOffset r = rc::required_offset(s, fc);
  ASSERT_GT(r.k2, 0.0);
  ASSERT_GT(r.torque_surplus, r.k1 * r.k1 / (4 * r.k2));
  EXPECT_EQ(r.status, rc::CgPointStatus::no_offset_holds);
  EXPECT_TRUE(std::isnan(r.dcg_m));
  const double reach = 4 * r.k1 / r.k2;
  for (int j = 1; j <= 400; ++j)
    EXPECT_GT(roll_balance(cs, fc, reach * j / 400.0, r.cg_angle_rad, s.p, 0.0), 0.0);
}

TEST(CgTolerance, RootsOfTheQuadratic) {
  // Independent: the roots of K2 x^2 - K1 x + D by the textbook formula.
  const double k1 = 3.0, d = 1.0;
  EXPECT_NEAR(rc::smallest_positive_root(0.5, k1, d), (k1 - std::sqrt(k1 * k1 - 4 * 0.5 * d)) / (2 * 0.5), 1e-14);
  EXPECT_NEAR(rc::smallest_positive_root(-0.5, k1, d), (k1 - std::sqrt(k1 * k1 + 4 * 0.5 * d)) / (2 * -0.5), 1e-14);
  EXPECT_NEAR(rc::smallest_positive_root(0.0, k1, d), d / k1, 1e-15);
  EXPECT_TRUE(std::isnan(rc::smallest_positive_root(3.0, k1, d)));
}

// The nominal crossing against the analytic time where p_ss = p_res (V ramps linearly, qbar
// constant); no crossing is no_resonance with the closest approach.
TEST(CgTolerance, CrossingAndNoResonance) {
  ConstantConditions cc;
  cc.cant_deg = 0.5;
  rc::Case cs = constant_case(cc);
  cs.asymmetries.c_m0 = 0.002;
  cs.trajectory.velocity_m_s = {100.0, 600.0};  // over 0..2000 s
  const rc::FlightCondition f0 = rc::FlightModel(cs).at(0.0);
  // p_ss = -2 V C_ld delta / (d C_lp) = c V; p_res is constant.
  const double c = -2 * cc.c_l_delta * deg_to_rad(cc.cant_deg) / (cc.diameter_m * cc.c_lp);
  const double v_cross = f0.p_res() / c;
  const double t_cross = (v_cross - 100.0) / 500.0 * 2000.0;
  ASSERT_GT(t_cross, 0.0);
  const rc::CgToleranceResult res = rc::cg_tolerance(cs, rc::AeroModel::linear, {});
  ASSERT_TRUE(res.crossing_found);
  EXPECT_NEAR(res.crossing_time_s, t_cross, 1e-6);
  EXPECT_EQ(res.status, rc::CgStatus::ok);
  EXPECT_DOUBLE_EQ(res.window_start_s, res.crossing_time_s);
  EXPECT_GE(res.tolerance_time_s, res.crossing_time_s);

  cs.vehicle.fins.cant_rad = deg_to_rad(0.1);
  const rc::CgToleranceResult none = rc::cg_tolerance(cs, rc::AeroModel::linear, {});
  EXPECT_EQ(none.status, rc::CgStatus::no_resonance);
  EXPECT_FALSE(none.crossing_found);
  // Closest approach: at the end, V = 600.
  EXPECT_NEAR(none.closest_ratio, c / 5 * 600.0 / f0.p_res(), 1e-12);
  EXPECT_DOUBLE_EQ(none.closest_time_s, 2000.0);
}

namespace {

// qbar(t) through the given breakpoints over 0..100 s; a nonlinear model with linear
// tables, so that only C_lI (added by the caller) is nonlinear.
rc::Case induced_case(const std::vector<double>& t, const std::vector<double>& qbar) {
  ConstantConditions cc;
  cc.cant_deg = 1.0;
  cc.time_span_s = t.back();
  rc::Case cs = constant_case(cc);
  rollres::testing::add_linear_tables_as_nonlinear(cs, cc);
  cs.asymmetries.c_m0 = 0.003;
  cs.asymmetries.c_m0_angle_rad = 0.2;
  cs.trajectory.time_s = t;
  cs.trajectory.qbar_pa = qbar;
  cs.trajectory.velocity_m_s.assign(t.size(), cc.velocity_m_s);
  cs.trajectory.mach.assign(t.size(), cc.mach);
  return cs;
}

void add_c_li(rc::Case& cs, double alpha_star) {
  auto& t = cs.vehicle.nonlinear.c_li;
  t.angle_rad = {0.0, deg_to_rad(40.0)};
  t.mach = {0.5, 3.0};
  const double slope = 2.0;  // C_lI = slope (alpha - alpha*)
  for (double a : t.angle_rad) t.values.insert(t.values.end(), {slope * (a - alpha_star), slope * (a - alpha_star)});
}

std::vector<double> grid(double t1, int n) {
  std::vector<double> g;
  for (int i = 0; i <= n; ++i) g.push_back(t1 * i / n);
  return g;
}

}  // namespace

TEST(CgTolerance, GammaIntersectionOneAndTwoMeetings) {
  rc::CgToleranceOptions o;
  o.criterion = rc::CgCriterion::gamma_intersection;
  o.gamma_family_rad = {0.0, deg_to_rad(10.0), deg_to_rad(25.0), deg_to_rad(40.0)};
  o.times_s = grid(100.0, 50);
  for (int meetings : {1, 2}) {
    const std::vector<double> t = meetings == 1 ? std::vector<double>{0, 100} : std::vector<double>{0, 50, 100};
    const std::vector<double> q = meetings == 1 ? std::vector<double>{10000, 40000} : std::vector<double>{10000, 40000, 12000};
    rc::Case cs = induced_case(t, q);
    // alpha_R at the ends and at the qbar peak, without C_lI (it does not change the trim).
    const rc::CgHistory plain(cs, rc::AeroModel::nonlinear, o);
    const double a_lo = plain.at(meetings == 1 ? 100.0 : 50.0).family[0].alpha_r;
    const double a_hi = plain.at(0.0).family[0].alpha_r;
    ASSERT_LT(a_lo, a_hi);
    const double alpha_star = std::sqrt(a_lo * a_hi);
    add_c_li(cs, alpha_star);
    const rc::CgToleranceResult res = rc::cg_tolerance(cs, rc::AeroModel::nonlinear, o);
    ASSERT_EQ(res.status, rc::CgStatus::ok) << res.message;
    ASSERT_EQ(res.intersections.size(), static_cast<std::size_t>(meetings));
    EXPECT_EQ(res.criterion_used, rc::CgCriterion::gamma_intersection);
    EXPECT_FALSE(res.fell_back);
    double lowest = 1e9;
    for (const auto& x : res.intersections) {
      EXPECT_NEAR(x.alpha_star, alpha_star, 1e-12);
      EXPECT_NEAR(x.alpha_r, alpha_star, 1e-9 * alpha_star);
      // The family's curves meet there: no induced roll for any orientation.
      EXPECT_LT(x.family_spread_m, 1e-6 * x.dcg_m);
      // And the requirement equals that of the case without C_lI at that time.
      const double plain_dcg = plain.at(x.time_s).family[0].offset.dcg_m;
      EXPECT_NEAR(x.dcg_m, plain_dcg, 1e-6 * plain_dcg);
      lowest = std::min(lowest, x.dcg_m);
    }
    EXPECT_DOUBLE_EQ(res.tolerance_m, lowest);
    // Away from the meetings the family's curves differ (induced roll with sin(N phi_a)).
    const rc::CgTimePoint end = rc::CgHistory(cs, rc::AeroModel::nonlinear, o).at(0.0);
    EXPECT_GT(std::fabs(end.family[0].offset.dcg_m - end.family[2].offset.dcg_m), 1e-3 * end.family[0].offset.dcg_m);
  }
}

TEST(CgTolerance, GammaIntersectionFallsBackToMinimum) {
  ConstantConditions cc;
  cc.cant_deg = 0.5;
  const rc::Case cs = resonant_case(cc);
  rc::CgToleranceOptions o;
  o.criterion = rc::CgCriterion::gamma_intersection;
  const rc::CgToleranceResult g = rc::cg_tolerance(cs, rc::AeroModel::linear, o);
  const rc::CgToleranceResult m = rc::cg_tolerance(cs, rc::AeroModel::linear, {});
  EXPECT_TRUE(g.fell_back);
  EXPECT_EQ(g.criterion_used, rc::CgCriterion::minimum);
  EXPECT_DOUBLE_EQ(g.tolerance_m, m.tolerance_m);
  EXPECT_FALSE(g.criterion_message.empty());
}

TEST(CgTolerance, WindowOutsideTheTrajectoryIsMisuse) {
  const rc::Case cs = resonant_case(ConstantConditions{});
  rc::CgToleranceOptions o;
  o.window_start_s = -5.0;
  EXPECT_THROW(rc::cg_tolerance(cs, rc::AeroModel::linear, o), std::invalid_argument);
}

// The seed's steps assemble the moment from LoadModel's coefficient accessors; against
// LoadModel::evaluate at every step the history is the same (induced roll, side and pitch
// moments present), and a model whose induced forces act elsewhere is caught by the check.
TEST(CgTolerance, AssembledMomentMatchesEvaluate) {
  rc::Case cs = induced_case({0, 100}, {10000, 40000});
  add_c_li(cs, 0.002);
  auto& nl = cs.vehicle.nonlinear;
  nl.c_nyi = nl.c_li;
  for (double& v : nl.c_nyi.values) v *= 0.3;
  nl.c_mi = nl.c_li;
  for (double& v : nl.c_mi.values) v *= -0.2;
  rc::CgToleranceOptions fast;
  fast.gamma_family_rad = {0.0, 0.3};
  rc::CgToleranceOptions slow = fast;
  slow.seed.assembly = rc::SeedOptions::Assembly::evaluate;
  const rc::CgHistory hf(cs, rc::AeroModel::nonlinear, fast), hs(cs, rc::AeroModel::nonlinear, slow);
  for (double t : {0.0, 37.0, 100.0}) {
    const rc::CgTimePoint a = hf.at(t), b = hs.at(t);
    for (std::size_t j = 0; j < 2; ++j) {
      EXPECT_NEAR(a.family[j].alpha_r, b.family[j].alpha_r, 1e-10 * b.family[j].alpha_r);
      EXPECT_NEAR(a.family[j].offset.dcg_m, b.family[j].offset.dcg_m, 1e-9 * b.family[j].offset.dcg_m);
    }
  }
  // Induced normal force with the principal C_m not tabulated: its station differs from the
  // plane's reference, so `verify` must fall back to evaluate (and agree with it).
  rc::Case other = cs;
  other.vehicle.nonlinear.c_m = {};
  other.vehicle.nonlinear.moment_reference_x_m = 1.0;
  other.vehicle.nonlinear.c_ni = other.vehicle.nonlinear.c_li;
  for (double& v : other.vehicle.nonlinear.c_ni.values) v *= 0.05;
  const rc::FlightCondition fc = rc::FlightModel(other).at(50.0);
  const rc::LoadModel l(other.vehicle, other.asymmetries, rc::AeroModel::nonlinear);
  rc::SeedOptions v, e;
  e.assembly = rc::SeedOptions::Assembly::evaluate;
  const rc::SeedResonance rv = rc::seed_resonance(l, fc, 0.0, 1.0, v), re = rc::seed_resonance(l, fc, 0.0, 1.0, e);
  ASSERT_EQ(rv.status, rc::SeedStatus::ok);
  EXPECT_FALSE(rv.assembled);
  EXPECT_NEAR(rv.alpha_p, re.alpha_p, 1e-12 * re.alpha_p);
}

// The history's starting guesses (the previous point, the extrapolation of the two before,
// or a poor one from far away) only speed up the search: every point equals the point
// computed on its own, without a guess.
TEST(CgTolerance, HistoryGuessesDoNotChangeTheAnswer) {
  rc::Case cs = induced_case({0, 100}, {10000, 40000});
  add_c_li(cs, 0.002);
  rc::CgToleranceOptions o;
  o.gamma_family_rad = {0.0, 0.4, 1.1};
  const rc::CgHistory h(cs, rc::AeroModel::nonlinear, o);
  std::vector<rc::CgTimePoint> hist;
  hist.reserve(60);
  const rc::CgTimePoint far = h.at(95.0);
  int compared = 0;
  for (int i = 0; i < 50; ++i) {
    const double t = 2.0 * i;
    const std::size_t n = hist.size();
    hist.push_back(h.at(t, n > 0 ? &hist[n - 1] : nullptr, n > 1 ? &hist[n - 2] : nullptr));
    const rc::CgTimePoint alone = h.at(t), poor = h.at(t, &far);
    for (std::size_t j = 0; j < o.gamma_family_rad.size(); ++j) {
      const rc::CgTimePoint* guessed[] = {&hist.back(), &poor};
      for (const rc::CgTimePoint* q : guessed) {
        ASSERT_EQ(q->family[j].offset.status, alone.family[j].offset.status) << t;
        if (alone.family[j].offset.status == rc::CgPointStatus::no_trim) continue;
        EXPECT_NEAR(q->family[j].alpha_r, alone.family[j].alpha_r, 1e-10 * alone.family[j].alpha_r) << t;
        if (std::isfinite(alone.family[j].offset.dcg_m)) {
          EXPECT_NEAR(q->family[j].offset.dcg_m, alone.family[j].offset.dcg_m, 1e-9 * alone.family[j].offset.dcg_m) << t;
        }
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 200);
}

// The lock-in problem shared with the motion tests (tests/support): its hand-calculated
// requirement at Gamma = theta_m is 0.021832 m. The numerical search finds an orientation
// a little off theta_m (pitch damping turns the lag off 90 deg), which can only need less;
// the difference is second order in that angle.
TEST(CgTolerance, SharedLockInCaseHandCalculation) {
  const rc::Case cs = rollres::testing::lock_in_case();
  const rc::CgTimePoint pt = rc::CgHistory(cs, rc::AeroModel::linear, {}).at(0.0);
  const rc::RequiredOffset& r = pt.family[0].offset;
  ASSERT_EQ(r.status, rc::CgPointStatus::offset_required);
  EXPECT_LE(r.dcg_m, 0.021832 + 5e-7);
  EXPECT_NEAR(r.dcg_m, 0.021832, 1e-3 * 0.021832);
  EXPECT_NEAR(angle_diff(r.cg_angle_rad, cs.asymmetries.c_m0_angle_rad), 0.0, deg_to_rad(3.0));
}

// The nominal crossing from a motion run of the symmetric vehicle: spun up from rest at
// constant conditions, p = p_ss (1 - e^{-t/tau}) with tau = 2 V Ix / (qbar A d^2 |C_lp|)
// reaches p_res at t = -tau ln(1 - p_res/p_ss). (The quasi-steady crossing is at t = 0.)
TEST(CgTolerance, CrossingFromAMotionRun) {
  ConstantConditions cc;
  cc.cant_deg = 0.5;
  cc.time_span_s = 100.0;
  const rc::Case cs = resonant_case(cc);
  const rc::FlightCondition fc = rc::FlightModel(cs).at(0.0);
  const double p_ss = fc.p_ss(cs.vehicle.fins.cant_rad), p_res = fc.p_res();
  const double tau = 2 * cc.velocity_m_s * cc.roll_inertia_kg_m2 /
                     (fc.qbar_pa * fc.area_m2 * cc.diameter_m * cc.diameter_m * std::fabs(cc.c_lp));
  rc::CgToleranceOptions o;
  o.crossing_from_motion = true;
  const rc::CgToleranceResult r = rc::cg_tolerance(cs, rc::AeroModel::linear, o);
  ASSERT_TRUE(r.crossing_found);
  EXPECT_NEAR(r.crossing_time_s, -tau * std::log(1 - p_res / p_ss), 1e-4);
  EXPECT_DOUBLE_EQ(r.window_start_s, r.crossing_time_s);
  EXPECT_DOUBLE_EQ(rc::cg_tolerance(cs, rc::AeroModel::linear, {}).crossing_time_s, 0.0);
}

// The nonlinear path (the seed's point B, the assembled moments, the local slope) on linear
// tables written in the nonlinear form agrees with the linear closed-form path. Without
// pitch damping (Mq = 0), B lies exactly at p_res, so the two must agree to rounding; with
// thrust misalignment the lateral thrust enters F_R, K1 and the forcing alike.
TEST(CgTolerance, NonlinearPathOnLinearTablesMatchesLinear) {
  ConstantConditions cc;
  cc.c_mq = 0.0;
  cc.cant_deg = 0.25;
  cc.thrust_n = 800.0;
  rc::Case cs = resonant_case(cc, 0.8);
  cs.asymmetries.c_m0 = 0.01;
  cs.asymmetries.thrust_misalignment_rad = deg_to_rad(0.02);
  cs.asymmetries.thrust_misalignment_angle_rad = 2.0;
  rollres::testing::add_linear_tables_as_nonlinear(cs, cc);
  rc::CgToleranceOptions o;
  o.gamma_family_rad = {0.0, 0.4};
  const rc::CgTimePoint lin = rc::CgHistory(cs, rc::AeroModel::linear, o).at(10.0);
  const rc::CgTimePoint nl = rc::CgHistory(cs, rc::AeroModel::nonlinear, o).at(10.0);
  for (std::size_t j = 0; j < 2; ++j) {
    ASSERT_EQ(nl.family[j].offset.status, lin.family[j].offset.status);
    EXPECT_NEAR(nl.family[j].alpha_r, lin.family[j].alpha_r, 1e-9 * lin.family[j].alpha_r);
    EXPECT_NEAR(nl.family[j].offset.k1, lin.family[j].offset.k1, 1e-9 * lin.family[j].offset.k1);
    EXPECT_NEAR(nl.family[j].offset.k2, lin.family[j].offset.k2, 1e-8 * std::fabs(lin.family[j].offset.k2));
    EXPECT_NEAR(nl.family[j].offset.dcg_m, lin.family[j].offset.dcg_m, 1e-8 * lin.family[j].offset.dcg_m);
    EXPECT_NEAR(angle_diff(nl.family[j].offset.cg_angle_rad, lin.family[j].offset.cg_angle_rad), 0.0, 1e-9);
  }
  EXPECT_NEAR(nl.p_res, lin.p_res, 1e-10 * lin.p_res);
}

// The seed's linear form (docs/physics.md §4, K2 = 0): dcg_req = D_t / K1, with K1 checked
// against LoadModel::evaluate: the roll moment of the offset at the resonant trim WITHOUT
// the offset's own trim (xi fixed at xi_R) cancels the surplus there. Against the self-trim
// form: under drag (K2 < 0) the self-trim root is the smaller one; under thrust with no
// real root the linear form still gives a number (the lock-in it predicts does not happen,
// tests/core/steady_dynamics_test.cpp).
TEST(CgTolerance, SeedLinearFormIsSurplusOverK1) {
  for (double thrust : {0.0, 20000.0}) {
    ConstantConditions cc;
    cc.cant_deg = thrust > 0 ? 2.0 : 0.25;
    cc.thrust_n = thrust;
    if (thrust > 0) cc.c_mq = -2000.0;
    rc::Case cs = resonant_case(cc, 0.8);
    cs.asymmetries.c_m0 = thrust > 0 ? 0.002 : 0.01;
    const rc::FlightCondition fc = rc::FlightModel(cs).at(0.0);
    const rc::LoadModel l(cs.vehicle, cs.asymmetries, rc::AeroModel::linear);
    const rc::ResonantState s = rc::resonant_state(l, fc, 1.0, fc.p_res(), 0.0);
    const rc::RequiredOffset self = rc::required_offset(s, fc, 16, rc::DcgForm::self_trim);
    const rc::RequiredOffset seed = rc::required_offset(s, fc, 16, rc::DcgForm::seed_linear);
    ASSERT_EQ(seed.status, rc::CgPointStatus::offset_required) << "T = " << thrust;
    EXPECT_EQ(seed.k2, 0.0);
    EXPECT_DOUBLE_EQ(seed.k1, self.k1);
    EXPECT_DOUBLE_EQ(seed.torque_surplus, self.torque_surplus);
    EXPECT_NEAR(seed.dcg_m, seed.torque_surplus / seed.k1, 1e-15 * seed.dcg_m);
    rc::Asymmetries a = cs.asymmetries;
    a.cg_offset_m = seed.dcg_m;
    a.cg_offset_angle_rad = seed.cg_angle_rad;
    const rc::Loads at_xi_r = rc::LoadModel(cs.vehicle, a, rc::AeroModel::linear).evaluate(fc, {s.xi, cplx(0.0), s.p});
    EXPECT_NEAR(at_xi_r.roll.cg_offset_nm + seed.torque_surplus, 0.0, 1e-9 * seed.torque_surplus);
    if (thrust == 0.0) {
      ASSERT_EQ(self.status, rc::CgPointStatus::offset_required);
      EXPECT_LT(self.dcg_m, seed.dcg_m);
    } else {
      EXPECT_EQ(self.status, rc::CgPointStatus::no_offset_holds);
    }
  }
  // The option reaches every time point of the history.
  ConstantConditions cc;
  cc.cant_deg = 0.5;
  const rc::Case cs = resonant_case(cc, 0.8);
  rc::CgToleranceOptions o;
  o.dcg_form = rc::DcgForm::seed_linear;
  const rc::CgToleranceResult seed = rc::cg_tolerance(cs, rc::AeroModel::linear, o);
  const rc::CgToleranceResult self = rc::cg_tolerance(cs, rc::AeroModel::linear, {});
  ASSERT_EQ(seed.status, rc::CgStatus::ok);
  for (const auto& pt : seed.history) EXPECT_EQ(pt.family[0].offset.k2, 0.0);
  EXPECT_GT(seed.tolerance_m, self.tolerance_m);
}
