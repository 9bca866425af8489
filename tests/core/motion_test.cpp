// The RPM dynamic option against independent truths: the closed forms of docs/physics.md
// §9 (9.1 steady trim, 9.2 free motion, 9.3 symmetry, 9.4 steady roll), the
// exponential spin-up, and a hand calculation of the lock-in requirement (docs/physics.md §4).
#include "core/motion.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <complex>
#include <vector>

#include "core/linear_trim.hpp"
#include "core/units.hpp"
#include "tests/support/known_cases.hpp"

namespace rollres::core {
namespace {

using testing::ConstantConditions;
using testing::constant_case;
using units::deg_to_rad;

const cplx kI(0.0, 1.0);

MotionOptions tight(double t_end, double interval) {
  MotionOptions o;
  o.t_start_s = 0.0;
  o.t_end_s = t_end;
  o.output_interval_s = interval;
  o.integrator.rtol = 1e-12;
  o.integrator.atol = 1e-14;
  return o;
}

FlightCondition condition_of(const Case& c) { return FlightModel(c).at(0.0); }

// ---- 9.1: steady trim with the spin held ----------------------------------------------

struct TrimCase {
  const char* name;
  double spin_over_p_res;
  int forcing;  // 0: C_m0 + Magnus; 1: thrust terms + jet damping; 2: everything + c.g. offset
};

void PrintTo(const TrimCase& c, std::ostream* os) { *os << c.name; }

class SteadyTrim : public ::testing::TestWithParam<TrimCase> {};

TEST_P(SteadyTrim, MatchesClosedFormTrim) {
  const TrimCase tc = GetParam();
  ConstantConditions cc;
  cc.c_npa = tc.forcing != 1 ? 0.8 : 0.0;  // Magnus
  if (tc.forcing >= 1) {
    cc.thrust_n = 6000.0;
    cc.mass_flow_kg_s = 12.0;  // jet damping
  }
  Case c = constant_case(cc);
  Asymmetries& a = c.asymmetries;
  if (tc.forcing != 1) {
    a.c_m0 = 0.002;
    a.c_m0_angle_rad = deg_to_rad(30.0);
  }
  if (tc.forcing >= 1) {
    a.thrust_misalignment_rad = deg_to_rad(0.1);
    a.thrust_misalignment_angle_rad = deg_to_rad(-50.0);
    a.nozzle_offset_m = 0.002;
    a.nozzle_offset_angle_rad = deg_to_rad(100.0);
  }
  if (tc.forcing == 2) {
    a.cg_offset_m = 0.004;
    a.cg_offset_angle_rad = deg_to_rad(200.0);
  }
  const FlightCondition fc = condition_of(c);
  const double p = tc.spin_over_p_res * fc.p_res();
  MotionOptions o = tight(800.0, 10.0);
  o.hold_spin = true;
  o.initial.p_rad_s = p;
  const MotionResult r = simulate_motion(c, AeroModel::linear, o);
  ASSERT_EQ(r.status, MotionStatus::completed) << r.message;

  const LinearTrimTerms terms = linear_trim_terms(fc, a);
  const cplx xi_ss = linear_steady_trim(terms, p, 0.0);
  const MotionState& end = r.samples.back().state;
  EXPECT_LT(std::abs(end.xi - xi_ss), 1e-8 * std::abs(xi_ss)) << "xi " << end.xi << " closed form " << xi_ss;
  // And the transverse rate that makes d xi/dt = 0: w_c = (i p + a) xi - f.
  const cplx w_ss = (kI * p + terms.a) * xi_ss - terms.f;
  EXPECT_LT(std::abs(end.w_c - w_ss), 1e-8 * std::abs(w_ss));
  EXPECT_DOUBLE_EQ(end.p, p);  // held
}

INSTANTIATE_TEST_SUITE_P(
    Spec91, SteadyTrim,
    ::testing::Values(TrimCase{"below_cm0_magnus", 0.5, 0}, TrimCase{"at_cm0_magnus", 1.0, 0},
                      TrimCase{"above_cm0_magnus", 1.6, 0}, TrimCase{"below_thrust", 0.4, 1},
                      TrimCase{"at_thrust", 1.0, 1}, TrimCase{"above_thrust", 2.0, 1},
                      TrimCase{"below_all_cg", 0.7, 2}, TrimCase{"at_all_cg", 1.0, 2},
                      TrimCase{"above_all_cg", 1.3, 2}),
    [](const ::testing::TestParamInfo<TrimCase>& i) { return std::string(i.param.name); });

// At p_res the steady trim lags the static trim by 90 deg (spec 9.1), seen in the motion.
TEST(SteadyTrim, PhaseIsMinus90AtResonanceWhenAMqVanishes) {
  ConstantConditions cc;
  cc.c_mq = 0.0;  // a Mq = 0, so the denominator at p_res is purely -i p b
  Case c = constant_case(cc);
  c.asymmetries.c_m0 = 0.002;
  c.asymmetries.c_m0_angle_rad = deg_to_rad(75.0);
  const FlightCondition fc = condition_of(c);
  MotionOptions o = tight(1000.0, 10.0);
  o.hold_spin = true;
  o.initial.p_rad_s = fc.p_res();
  const MotionResult r = simulate_motion(c, AeroModel::linear, o);
  const cplx xi = r.samples.back().state.xi;
  const double phase = std::arg(xi / static_trim(fc, c.asymmetries));
  EXPECT_NEAR(phase, -units::kPi / 2, 1e-8);
}

// ---- 9.2: free motion ----------------------------------------------------------------

// Times where alpha changes sign (linear interpolation on a fine grid).
std::vector<double> zero_crossings(const MotionResult& r) {
  std::vector<double> z;
  for (std::size_t i = 1; i < r.samples.size(); ++i) {
    const double a0 = r.samples[i - 1].alpha(), a1 = r.samples[i].alpha();
    if ((a0 < 0) != (a1 < 0) && a0 != 0.0) {
      const double t0 = r.samples[i - 1].time_s, t1 = r.samples[i].time_s;
      z.push_back(t0 + a0 / (a0 - a1) * (t1 - t0));
    }
  }
  return z;
}

TEST(FreeMotion, ZeroSpinFrequencyDecayAndPeakMatchClosedForm) {
  Case c = constant_case();
  c.vehicle.fins.cant_rad = 0.0;
  const FlightCondition fc = condition_of(c);
  const LinearTrimTerms t = linear_trim_terms(fc, c.asymmetries);
  const double sigma = (t.a - t.m_q) / 2.0;                          // decay rate
  const double omega_d = std::sqrt(t.omega_squared - t.a * t.m_q - sigma * sigma);  // frequency
  // Released with a pitch rate from alpha = 0: alpha = (q0/omega_d) e^{-sigma t} sin(omega_d t).
  const double q0 = deg_to_rad(5.0);
  MotionOptions o = tight(20.0, 1e-3);
  o.initial.q_rad_s = q0;
  const MotionResult r = simulate_motion(c, AeroModel::linear, o);
  ASSERT_EQ(r.status, MotionStatus::completed) << r.message;

  const std::vector<double> z = zero_crossings(r);
  ASSERT_GE(z.size(), 10u);
  const double half_period = (z.back() - z.front()) / double(z.size() - 1);
  EXPECT_NEAR(units::kPi / half_period, omega_d, 1e-6 * omega_d);

  // Decay: alpha at the same phase one period apart, at the sampled grid (exact instants).
  const double period = 2.0 * units::kPi / omega_d;
  auto alpha_at = [&](double tt) {  // the grid value nearest tt, and its time
    const std::size_t i = std::size_t(std::llround(tt / 1e-3));
    return std::pair<double, double>(r.samples[i].time_s, r.samples[i].alpha());
  };
  const auto [ta, xa] = alpha_at(0.3);
  const auto [tb, xb] = alpha_at(0.3 + 5 * period);
  // Remove the (known) phase mismatch of the grid times, then fit the decay.
  const double ratio = (xb / std::sin(omega_d * tb)) / (xa / std::sin(omega_d * ta));
  EXPECT_NEAR(-std::log(ratio) / (tb - ta), sigma, 1e-6 * sigma);

  // The refined peak of alpha_T: tan(omega_d t*) = omega_d / sigma.
  const double t_peak = std::atan(omega_d / sigma) / omega_d;
  const double peak = q0 / omega_d * std::exp(-sigma * t_peak) * std::sin(omega_d * t_peak);
  EXPECT_NEAR(r.peak_alpha_t_time_s, t_peak, 1e-7);
  EXPECT_NEAR(r.peak_alpha_t, peak, 1e-9 * peak);
  // The planes decouple without spin: beta stays zero.
  for (const auto& s : r.samples) ASSERT_EQ(s.beta(), 0.0);
}

TEST(FreeMotion, SpinWithoutDampingGivesTheTwoFixedPlaneFrequencies) {
  ConstantConditions cc;
  cc.c_mq = 0.0;
  cc.c_a = cc.c_n_alpha;  // X = -qbar A C_Na makes a = 0 exactly: no damping at all
  cc.roll_inertia_kg_m2 = 300.0;  // k = 0.2, so the gyroscopic split is large
  cc.cant_deg = 0.0;
  const Case c = constant_case(cc);
  const FlightCondition fc = condition_of(c);
  ASSERT_NEAR(linear_trim_terms(fc, c.asymmetries).a, 0.0, 1e-15);
  const double k = fc.k(), w2 = fc.omega_squared();
  for (const double p : {1.7, 5.0, -3.0}) {
    const double root = std::sqrt(k * k * p * p + 4.0 * w2);
    const double nu1 = (k * p + root) / 2.0, nu2 = (k * p - root) / 2.0;
    MotionOptions o = tight(30.0, 0.01);
    o.hold_spin = true;
    o.initial.p_rad_s = p;
    o.initial.alpha_rad = deg_to_rad(1.0);
    o.initial.beta_rad = deg_to_rad(-0.4);
    o.initial.q_rad_s = deg_to_rad(2.0);
    o.initial.phi_rad = 0.3;
    const MotionResult r = simulate_motion(c, AeroModel::linear, o);
    ASSERT_EQ(r.status, MotionStatus::completed) << r.message;
    // Fixed-plane crossflow z = xi e^{i phi}; least squares z = c1 e^{i nu1 t} + c2 e^{i nu2 t}.
    cplx g11 = 0, g12 = 0, g22 = 0, h1 = 0, h2 = 0;
    std::vector<cplx> zs;
    for (const auto& s : r.samples) {
      const cplx z = s.state.xi * std::polar(1.0, s.state.phi);
      const cplx e1 = std::polar(1.0, nu1 * s.time_s), e2 = std::polar(1.0, nu2 * s.time_s);
      g11 += std::conj(e1) * e1;
      g12 += std::conj(e1) * e2;
      g22 += std::conj(e2) * e2;
      h1 += std::conj(e1) * z;
      h2 += std::conj(e2) * z;
      zs.push_back(z);
    }
    const cplx det = g11 * g22 - g12 * std::conj(g12);
    const cplx c1 = (g22 * h1 - g12 * h2) / det, c2 = (g11 * h2 - std::conj(g12) * h1) / det;
    double worst = 0, scale = 0;
    for (std::size_t i = 0; i < zs.size(); ++i) {
      const double tt = r.samples[i].time_s;
      worst = std::max(worst, std::abs(zs[i] - c1 * std::polar(1.0, nu1 * tt) - c2 * std::polar(1.0, nu2 * tt)));
      scale = std::max(scale, std::abs(zs[i]));
    }
    EXPECT_LT(worst, 1e-8 * scale) << "p = " << p;
    // With a = 0 the velocity does not turn, so the inertial attitude change is the
    // fixed-plane crossflow change: theta_nr + i psi_nr = -i (z - z0).
    for (std::size_t i = 0; i < zs.size(); ++i)
      ASSERT_LT(std::abs(r.samples[i].state.attitude_nr - (-kI) * (zs[i] - zs[0])), 1e-9 * scale);
  }
}

// ---- 9.3: symmetry -------------------------------------------------------------------

Case asymmetric_powered_case() {
  ConstantConditions cc;
  cc.thrust_n = 6000.0;
  cc.mass_flow_kg_s = 12.0;
  cc.c_npa = 0.5;
  cc.cant_deg = 0.5;  // spins up through resonance
  Case c = constant_case(cc);
  c.asymmetries = {0.003, deg_to_rad(40.0), 0.002, deg_to_rad(10.0), deg_to_rad(0.05),
                   deg_to_rad(-70.0), 0.001, deg_to_rad(135.0)};
  return c;
}

Asymmetries rotated(Asymmetries a, double chi) {
  a.cg_offset_angle_rad += chi;
  a.c_m0_angle_rad += chi;
  a.thrust_misalignment_angle_rad += chi;
  a.nozzle_offset_angle_rad += chi;
  return a;
}

TEST(Symmetry, RotatingEveryAsymmetryRotatesTheMotion) {
  const Case c = asymmetric_powered_case();
  MotionOptions o = tight(40.0, 0.05);
  o.integrator.rtol = 1e-11;
  const MotionResult r0 = simulate_motion(c, AeroModel::linear, o);
  ASSERT_EQ(r0.status, MotionStatus::completed) << r0.message;
  ASSERT_FALSE(r0.lock_in.crossings_s.empty());  // the run does cross resonance
  for (const double chi_deg : {37.0, 180.0, -115.0}) {
    const double chi = deg_to_rad(chi_deg);
    Case cr = c;
    cr.asymmetries = rotated(c.asymmetries, chi);
    const MotionResult r1 = simulate_motion(cr, AeroModel::linear, o);
    const cplx turn = std::polar(1.0, chi);  // chi = 180 deg: reversing the forcing reverses xi
    auto grid = [](const MotionResult& r) {
      std::vector<MotionSample> g;
      for (const auto& s : r.samples)
        if (s.on_grid) g.push_back(s);
      return g;
    };
    const auto g0 = grid(r0), g1 = grid(r1);
    ASSERT_EQ(g0.size(), g1.size());
    const double scale = r0.peak_alpha_t;
    for (std::size_t i = 0; i < g0.size(); ++i) {
      ASSERT_LT(std::abs(g1[i].state.xi - turn * g0[i].state.xi), 1e-8 * scale) << "chi " << chi_deg << " t " << g0[i].time_s;
      ASSERT_NEAR(g1[i].state.p, g0[i].state.p, 1e-8 * std::fabs(g0.back().state.p));
    }
    EXPECT_NEAR(r1.peak_alpha_t, r0.peak_alpha_t, 1e-8 * scale);
  }
}

// ---- 9.4: steady roll and the spin-up -------------------------------------------------

TEST(SteadyRoll, SpinFollowsTheExponentialToPss) {
  ConstantConditions cc;
  cc.cant_deg = 0.5;
  const Case c = constant_case(cc);
  const FlightCondition fc = condition_of(c);
  const double p_ss = -2.0 * fc.velocity_m_s * fc.c_l_delta * c.vehicle.fins.cant_rad / (fc.diameter_m * fc.c_lp);
  // dp/dt = (qbar A d / Ix)(C_ld delta + C_lp p d / 2V): p = p_ss (1 - e^{-t/tau}).
  const double tau = 2.0 * fc.velocity_m_s * fc.roll_inertia_kg_m2 /
                     (-fc.qbar_pa * fc.area_m2 * fc.diameter_m * fc.diameter_m * fc.c_lp);
  MotionOptions o = tight(80.0, 0.1);
  const MotionResult r = simulate_motion(c, AeroModel::linear, o);
  ASSERT_EQ(r.status, MotionStatus::completed) << r.message;
  for (const auto& s : r.samples)
    ASSERT_NEAR(s.state.p, p_ss * (1.0 - std::exp(-s.time_s / tau)), 1e-9 * p_ss) << s.time_s;
  EXPECT_NEAR(r.samples.back().state.p, p_ss, 1e-9 * p_ss);
  // No asymmetry: no trim.
  EXPECT_EQ(r.peak_alpha_t, 0.0);

  // The resonance crossing and the time within +-5%, from the same exponential.
  ASSERT_GT(p_ss, 1.1 * fc.p_res());
  auto time_at = [&](double p) { return -tau * std::log(1.0 - p / p_ss); };
  ASSERT_EQ(r.lock_in.crossings_s.size(), 1u);
  EXPECT_NEAR(r.lock_in.crossings_s[0], time_at(fc.p_res()), 1e-8);
  EXPECT_NEAR(r.lock_in.time_near_resonance_s, time_at(1.05 * fc.p_res()) - time_at(0.95 * fc.p_res()), 1e-8);
  ASSERT_TRUE(r.lock_in.breakout_time_s.has_value());
  EXPECT_NEAR(*r.lock_in.breakout_time_s, time_at(1.05 * fc.p_res()), 1e-8);
  EXPECT_EQ(r.lock_in.verdict, LockInVerdict::passes_through);
  // The crossing is a row of the output, at p/p_res = 1.
  int rows = 0;
  for (const auto& s : r.samples)
    if (s.is(MotionSample::resonance_crossing)) {
      ++rows;
      EXPECT_NEAR(s.p_over_p_res, 1.0, 1e-9);
    }
  EXPECT_EQ(rows, 1);
}

TEST(SteadyRoll, NoResonanceWhenPssIsBelowPres) {
  const Case c = constant_case();  // 0.15 deg cant: p_ss below p_res
  const FlightCondition fc = condition_of(c);
  ASSERT_LT(fc.p_ss(c.vehicle.fins.cant_rad), 0.95 * fc.p_res());
  const MotionResult r = simulate_motion(c, AeroModel::linear, tight(60.0, 0.5));
  EXPECT_EQ(r.lock_in.verdict, LockInVerdict::no_resonance);
  EXPECT_NEAR(r.lock_in.closest_ratio, fc.p_ss(c.vehicle.fins.cant_rad) / fc.p_res(), 1e-9);
}

// A second method: BDF (Newton, dense) and Adams (fixed point) agree on the same run.
TEST(SecondMethod, BdfAndAdamsAgree) {
  const Case c = asymmetric_powered_case();
  MotionOptions o = tight(40.0, 0.5);
  o.integrator.rtol = 1e-11;
  o.integrator.method = IntegratorOptions::Method::adams;
  const MotionResult adams = simulate_motion(c, AeroModel::linear, o);
  o.integrator.method = IntegratorOptions::Method::bdf;
  const MotionResult bdf = simulate_motion(c, AeroModel::linear, o);
  ASSERT_EQ(bdf.status, MotionStatus::completed) << bdf.message;
  ASSERT_EQ(adams.samples.size(), bdf.samples.size());
  for (std::size_t i = 0; i < adams.samples.size(); ++i) {
    ASSERT_LT(std::abs(adams.samples[i].state.xi - bdf.samples[i].state.xi), 1e-7 * adams.peak_alpha_t);
    ASSERT_NEAR(adams.samples[i].state.p, bdf.samples[i].state.p, 1e-7 * std::fabs(adams.samples.back().state.p));
  }
  ASSERT_EQ(adams.lock_in.crossings_s.size(), bdf.lock_in.crossings_s.size());
  for (std::size_t i = 0; i < adams.lock_in.crossings_s.size(); ++i)
    EXPECT_NEAR(adams.lock_in.crossings_s[i], bdf.lock_in.crossings_s[i], 1e-6);
  EXPECT_NEAR(adams.peak_alpha_t_time_s, bdf.peak_alpha_t_time_s, 1e-5);
}

// The short-vector N_Vector kernels change how CVODE's and ARKODE's vector arithmetic is
// executed, not what it computes: Adams, BDF and ERK runs with and without them agree to
// the last bit.
TEST(SecondMethod, ShortVectorKernelsChangeNoBit) {
  const Case c = asymmetric_powered_case();
  for (const auto method :
       {IntegratorOptions::Method::adams, IntegratorOptions::Method::bdf, IntegratorOptions::Method::erk}) {
    MotionOptions o = tight(40.0, 0.5);
    o.integrator.method = method;
    const MotionResult fast = simulate_motion(c, AeroModel::linear, o);
    o.integrator.short_vector_kernels = false;
    const MotionResult library = simulate_motion(c, AeroModel::linear, o);
    ASSERT_EQ(fast.status, MotionStatus::completed) << fast.message;
    EXPECT_EQ(fast.steps, library.steps);
    ASSERT_EQ(fast.samples.size(), library.samples.size());
    for (std::size_t i = 0; i < fast.samples.size(); ++i) {
      ASSERT_EQ(fast.samples[i].time_s, library.samples[i].time_s);
      ASSERT_EQ(fast.samples[i].state.xi, library.samples[i].state.xi) << i;
      ASSERT_EQ(fast.samples[i].state.w_c, library.samples[i].state.w_c) << i;
      ASSERT_EQ(fast.samples[i].state.p, library.samples[i].state.p) << i;
      ASSERT_EQ(fast.samples[i].state.attitude_nr, library.samples[i].state.attitude_nr) << i;
    }
  }
}

// Table clamps are reported, not hidden: Mach beyond the aerodynamic table.
TEST(Clamps, MachPastTheAeroTableIsReported) {
  ConstantConditions cc;
  cc.mach = 4.0;  // the table spans 0.5 to 3
  const Case c = constant_case(cc);
  const MotionResult r = simulate_motion(c, AeroModel::linear, tight(1.0, 0.5));
  EXPECT_NE(r.clamps & kClampAeroMach, 0u);
  const MotionResult inside = simulate_motion(constant_case(), AeroModel::linear, tight(1.0, 0.5));
  EXPECT_EQ(inside.clamps, 0u);
}

// ---- lock-in at constant conditions ---------------------------------------------------

// The vehicle of the lock-in tests (tests/support): drag only (X < 0), no thrust, so the
// requirement's quadratic has one positive real root. Fin cant puts p_ss well above p_res.
using testing::lock_in_case;

// Hand calculation of the c.g. offset that holds steady resonance (docs/physics.md §4), at the
// worst orientation Gamma = theta_m. The closed-form trim is linear in the offset,
// xi = xi_R + dcg e^{i Gamma} c with c = (X/I)/(a Mq - i p b), so the roll moment of the
// normal force about the offset c.g., L_cg = qbar A C_Na Im(conj(Delta) xi), is
//   L_cg(dcg) = -K1 dcg + K2 dcg^2,  K1 = -qbar A C_Na Im(e^{-i Gamma} xi_R),
//                                    K2 = qbar A C_Na Im(c)  (~ qbar A C_Na X/(I p b)).
// With D the fin and damping torque at p_res, the requirement is the positive root of
// K2 dcg^2 - K1 dcg + D = 0.
double lock_in_requirement(const Case& c) {
  const FlightCondition fc = condition_of(c);
  Asymmetries without = c.asymmetries;
  without.cg_offset_m = 0.0;
  const LinearTrimTerms t = linear_trim_terms(fc, without);
  const double p = fc.p_res();
  const cplx xi_r = linear_steady_trim(t, p, 0.0);
  const double gamma = c.asymmetries.c_m0_angle_rad;
  const double qa_cna = fc.qbar_pa * fc.area_m2 * fc.c_n_alpha;
  const double X = fc.axial_force_n();
  const cplx cc = (X / fc.pitch_inertia_kg_m2) / cplx(t.a * t.m_q, -p * t.b);
  const double k1 = -qa_cna * std::imag(std::polar(1.0, -gamma) * xi_r);
  const double k2 = qa_cna * cc.imag();
  const double qad = fc.qbar_pa * fc.area_m2 * fc.diameter_m;
  const double d = qad * (fc.c_l_delta * c.vehicle.fins.cant_rad + fc.c_lp * p * fc.diameter_m / (2 * fc.velocity_m_s));
  EXPECT_LT(X, 0.0);
  EXPECT_GT(k1, 0.0);
  EXPECT_GT(d, 0.0);
  // Smallest positive root of k2 x^2 - k1 x + d = 0 (k2 < 0 for X < 0: one positive root).
  const double disc = k1 * k1 - 4 * k2 * d;
  EXPECT_GT(disc, 0.0);
  EXPECT_LT(k2, 0.0);
  return (k1 - std::sqrt(disc)) / (2 * k2);  // the positive root when k2 < 0
}

TEST(LockIn, RequirementBalancesTheRollTorqueOfTheClosedFormTrim) {
  Case c = lock_in_case();
  const double req = lock_in_requirement(c);
  c.asymmetries.cg_offset_m = req;
  c.asymmetries.cg_offset_angle_rad = c.asymmetries.c_m0_angle_rad;
  // The motion model's roll torque at the steady resonant state (LoadModel) is zero.
  const FlightCondition fc = condition_of(c);
  const MotionState s = steady_resonant_state(fc, c.asymmetries, false);
  const LoadModel lm(c.vehicle, c.asymmetries, AeroModel::linear);
  const Loads l = lm.evaluate(fc, {s.xi, s.w_c, s.p});
  EXPECT_NEAR(l.roll.total(), 0.0, 1e-9 * std::fabs(l.roll.fins_nm));
  // And Gamma = theta_m is the worst orientation: any other retards less.
  for (double dg : {-20.0, -5.0, 5.0, 20.0}) {
    Asymmetries a = c.asymmetries;
    a.cg_offset_angle_rad += deg_to_rad(dg);
    const LoadModel lg(c.vehicle, a, AeroModel::linear);
    const MotionState sg = steady_resonant_state(fc, a, false);
    EXPECT_GT(lg.evaluate(fc, {sg.xi, sg.w_c, sg.p}).roll.total(), 0.0) << dg;
  }
}

// The spin held at resonance settles where the roll balance with the closed-form trim
// holds (bisection on the LoadModel's roll torque at xi_ss(p)), within [lo, hi].
double roll_equilibrium(const Case& c, double lo, double hi) {
  const FlightCondition fc = condition_of(c);
  const LoadModel lm(c.vehicle, c.asymmetries, AeroModel::linear);
  const LinearTrimTerms t = linear_trim_terms(fc, c.asymmetries);
  auto torque = [&](double p) {
    const cplx xi = linear_steady_trim(t, p, 0.0);
    return lm.evaluate(fc, {xi, (kI * p + t.a) * xi - t.f, p}).roll.total();
  };
  EXPECT_GT(torque(lo), 0.0);
  EXPECT_LT(torque(hi), 0.0);
  for (int i = 0; i < 200; ++i) (torque(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}

// The steady resonant start is an equilibrium of the motion with the spin held: the
// closed-form trim and its w_c = (i p + a) xi - f make every derivative but phi's zero.
TEST(LockIn, SteadyResonantStartIsAnEquilibriumWithTheSpinHeld) {
  Case c = lock_in_case();
  c.asymmetries.cg_offset_m = 0.01;
  c.asymmetries.cg_offset_angle_rad = deg_to_rad(-70.0);
  MotionOptions o = tight(50.0, 1.0);
  o.hold_spin = true;
  o.initial.start = StartMode::steady_resonant;
  const MotionResult r = simulate_motion(c, AeroModel::linear, o);
  ASSERT_EQ(r.status, MotionStatus::completed) << r.message;
  const MotionState& s0 = r.samples.front().state;
  EXPECT_NEAR(s0.p, condition_of(c).p_res(), 1e-12);
  for (const auto& s : r.samples) {
    ASSERT_LT(std::abs(s.state.xi - s0.xi), 1e-9 * std::abs(s0.xi)) << s.time_s;
    ASSERT_LT(std::abs(s.state.w_c - s0.w_c), 1e-9 * std::abs(s0.w_c)) << s.time_s;
  }
}

// A lock-in case started in the steady resonant state and released for 300 s.
MotionResult released_lock_in_run(const Case& c) {
  MotionOptions o = tight(300.0, 0.5);
  o.integrator.rtol = 1e-10;
  o.initial.start = StartMode::steady_resonant;
  return simulate_motion(c, AeroModel::linear, o);
}

// The lock-in case with the c.g. offset at `factor` times the requirement, at the worst
// orientation (Gamma = theta_m).
Case lock_in_case_at(double factor) {
  Case c = lock_in_case();
  c.asymmetries.cg_offset_m = factor * lock_in_requirement(c);
  c.asymmetries.cg_offset_angle_rad = c.asymmetries.c_m0_angle_rad;
  return c;
}

TEST(LockIn, TwentyPercentAboveTheRequirementStaysLocked) {
  const Case c = lock_in_case_at(1.2);
  const MotionResult r = released_lock_in_run(c);
  ASSERT_EQ(r.status, MotionStatus::completed) << r.message;
  EXPECT_EQ(r.lock_in.verdict, LockInVerdict::locked_in) << r.lock_in.message;
  EXPECT_FALSE(r.lock_in.breakout_time_s.has_value());
  // Released, the spin first hunts about its locked state (the trim builds with a time
  // constant of about 2/b, slower than the spin changes), then stays in the band.
  ASSERT_FALSE(r.lock_in.intervals.empty());
  EXPECT_TRUE(r.lock_in.intervals.back().open_at_end);
  EXPECT_GT(r.lock_in.intervals.back().exit_s - r.lock_in.intervals.back().enter_s, 250.0);
  for (const auto& s : r.samples) {
    if (s.time_s <= 50.0) continue;
    ASSERT_NEAR(s.p_over_p_res, 1.0, 0.05) << s.time_s;
  }
  // It is locked just below p_res, where the c.g. offset's roll torque balances the fins.
  const FlightCondition fc = condition_of(c);
  const double p_lock = roll_equilibrium(c, 0.9 * fc.p_res(), fc.p_res());
  EXPECT_NEAR(r.samples.back().state.p, p_lock, 1e-7 * p_lock);
}

TEST(LockIn, TwentyPercentBelowTheRequirementBreaksOutToPss) {
  const Case c = lock_in_case_at(0.8);
  const MotionResult r = released_lock_in_run(c);
  ASSERT_EQ(r.status, MotionStatus::completed) << r.message;
  EXPECT_EQ(r.lock_in.verdict, LockInVerdict::passes_through) << r.lock_in.message;
  ASSERT_TRUE(r.lock_in.breakout_time_s.has_value());
  const FlightCondition fc = condition_of(c);
  const double p_ss = fc.p_ss(c.vehicle.fins.cant_rad);
  // The spin settles where the roll balance with the closed-form trim holds, which lies
  // just below p_ss (the c.g. offset still retards a little).
  const double p_eq = roll_equilibrium(c, 1.1 * fc.p_res(), 1.01 * p_ss);
  EXPECT_NEAR(r.samples.back().state.p, p_eq, 1e-7 * p_eq);
  EXPECT_NEAR(p_eq, p_ss, 0.01 * p_ss);
}

// ---- nonlinear and induced forms ------------------------------------------------------

TEST(NonlinearForm, LinearTablesGiveTheLinearMotion) {
  Case c = asymmetric_powered_case();
  const FlightCondition fc = condition_of(c);
  NonlinearAero& nl = c.vehicle.nonlinear;
  const double x_ref = 3.0, d = fc.diameter_m, cna = fc.c_n_alpha, xcp = fc.x_cp_m;
  std::vector<double> angles;
  for (int i = 0; i <= 8; ++i) angles.push_back(deg_to_rad(5.0 * i));
  const std::vector<double> machs{0.5, 3.0};
  nl.moment_reference_x_m = x_ref;
  nl.c_n = {angles, machs, {}};
  nl.c_m = {angles, machs, {}};
  for (double a : angles)
    for (std::size_t j = 0; j < machs.size(); ++j) {
      nl.c_n.values.push_back(cna * a);
      nl.c_m.values.push_back(-cna * a * (xcp - x_ref) / d);  // C_N acting at x_cp, about x_ref
    }
  MotionOptions o = tight(40.0, 0.05);
  o.integrator.rtol = 1e-11;
  const MotionResult lin = simulate_motion(c, AeroModel::linear, o);
  const MotionResult non = simulate_motion(c, AeroModel::nonlinear, o);
  ASSERT_EQ(non.status, MotionStatus::completed) << non.message;
  ASSERT_FALSE(lin.lock_in.crossings_s.empty());
  ASSERT_EQ(lin.samples.size(), non.samples.size());
  for (std::size_t i = 0; i < lin.samples.size(); ++i) {
    ASSERT_LT(std::abs(lin.samples[i].state.xi - non.samples[i].state.xi), 1e-8 * lin.peak_alpha_t);
    ASSERT_NEAR(lin.samples[i].state.p, non.samples[i].state.p, 1e-8 * std::fabs(lin.samples.back().state.p));
  }
  EXPECT_EQ(non.clamps & (kClampNonlinearAngle | kClampNonlinearMach), 0u);
}

TEST(NonlinearForm, InducedRollTorqueHasTheSignOfSin4PhiA) {
  Case c = constant_case();
  c.vehicle.fins.count = 4;
  c.vehicle.fins.cant_rad = 0.0;
  c.vehicle.fins.fin1_roll_rad = deg_to_rad(10.0);
  const double c_li = 0.004;
  c.vehicle.nonlinear.c_li = {{0.0, deg_to_rad(30.0)}, {0.5, 3.0}, {c_li, c_li, c_li, c_li}};
  const FlightCondition fc = condition_of(c);
  const double qad = fc.qbar_pa * fc.area_m2 * fc.diameter_m;
  for (const double phi_a_deg : {22.5, -22.5, 67.5}) {
    const double windward = deg_to_rad(phi_a_deg + 10.0);  // arg xi = phi_a + phi_fin1
    MotionOptions o = tight(0.05, 0.01);
    o.initial.alpha_rad = deg_to_rad(2.0) * std::sin(windward);
    o.initial.beta_rad = deg_to_rad(2.0) * std::cos(windward);
    const MotionResult r = simulate_motion(c, AeroModel::nonlinear, o);
    ASSERT_EQ(r.status, MotionStatus::completed) << r.message;
    const double expected = qad * c_li * std::sin(4.0 * deg_to_rad(phi_a_deg));  // +-1
    EXPECT_NEAR(r.samples.front().roll.induced_nm, expected, 1e-9 * std::fabs(expected)) << phi_a_deg;
    // The torque spins the vehicle in its sense.
    EXPECT_GT(r.samples.back().state.p * expected, 0.0) << phi_a_deg;
  }
}

// ---- stops and failures --------------------------------------------------------------

TEST(Stops, AlphaLimitStopsTheRunAtTheLimit) {
  Case c = constant_case();
  c.asymmetries.c_m0 = 0.01;
  const FlightCondition fc = condition_of(c);
  MotionOptions o = tight(200.0, 0.1);
  o.hold_spin = true;
  o.initial.p_rad_s = fc.p_res();
  o.alpha_t_limit_rad = deg_to_rad(0.4);
  ASSERT_GT(std::abs(linear_steady_trim(fc, c.asymmetries, fc.p_res())), o.alpha_t_limit_rad);
  const MotionResult r = simulate_motion(c, AeroModel::linear, o);
  EXPECT_EQ(r.status, MotionStatus::alpha_limit_exceeded);
  EXPECT_EQ(r.lock_in.verdict, LockInVerdict::limit_exceeded);
  EXPECT_LT(r.t_stop_s, 200.0);
  EXPECT_NEAR(r.samples.back().alpha_t, o.alpha_t_limit_rad, 1e-9);
  EXPECT_TRUE(r.samples.back().is(MotionSample::stop));
  EXPECT_NEAR(r.peak_alpha_t, o.alpha_t_limit_rad, 1e-9);
}

TEST(Stops, IntegratorFailureIsANamedResult) {
  Case c = constant_case();
  c.asymmetries.c_m0 = 0.001;
  MotionOptions o = tight(100.0, 1.0);
  o.integrator.max_steps = 20;
  const MotionResult r = simulate_motion(c, AeroModel::linear, o);
  EXPECT_EQ(r.status, MotionStatus::integrator_failed);
  EXPECT_FALSE(r.message.empty());
  EXPECT_LT(r.t_stop_s, 100.0);
  EXPECT_TRUE(r.samples.back().is(MotionSample::stop));
}

TEST(Stops, CancellationStopsSoonAndKeepsTheResultSoFar) {
  const Case c = asymmetric_powered_case();
  const std::atomic<bool> cancel{true};
  MotionOptions o = tight(100.0, 0.5);
  o.cancel = &cancel;
  const MotionResult r = simulate_motion(c, AeroModel::linear, o);
  EXPECT_EQ(r.status, MotionStatus::cancelled);
  EXPECT_EQ(r.steps, 1);  // checked after every step
  EXPECT_TRUE(r.samples.back().is(MotionSample::stop));
  EXPECT_LT(r.t_stop_s, 1.0);
}

TEST(Stops, BadOptionsAreNamedWithPointers) {
  const Case c = constant_case();
  const FlightModel fm(c);
  MotionOptions o;
  o.t_end_s = 5000.0;  // the trajectory ends at 2000 s
  o.alpha_t_limit_rad = 0.0;
  o.integrator.rtol = 1.0;
  const Issues is = validate(o, fm);
  auto has = [&](const std::string& p) {
    for (const auto& i : is)
      if (i.pointer == p) return true;
    return false;
  };
  EXPECT_TRUE(has("/options/t_end_s"));
  EXPECT_TRUE(has("/options/alpha_t_limit_deg"));
  EXPECT_TRUE(has("/options/integrator/rtol"));
  EXPECT_THROW(simulate_motion(c, AeroModel::linear, o), std::invalid_argument);
}

}  // namespace
}  // namespace rollres::core
