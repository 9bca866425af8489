// The steady aeroelastic solve (Appendix A checks) against independent truths: statics of
// two stiff bars on a joint spring with inertia relief, the closed-form divergence and
// critical spin of that system, the 90-degree symmetry of the two planes, and the limit of
// an infinitely stiff structure.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/flex/aeroelastic.hpp"
#include "core/units.hpp"

namespace rollres::core::flex {
namespace {

// Two bars of length l and line mass mu (stiff beams, EI = 1e5 k l: their own compliance
// is ~1e-5 of the joint's, which sets the tolerances below), joined at x = l by k.
// Coarse elements (20) keep K well conditioned against the joint spring.
FlexOptions coarse() {
  FlexOptions o;
  o.beam.min_elements = 20;
  return o;
}
Structure two_bars(double l, double mu, double k, double stiffness_factor = 1e5, double slop = 0.0) {
  Structure s;
  s.segments.push_back({0.0, 2 * l, stiffness_factor * k * l, stiffness_factor * k * l, 1e9, mu, 0.0});
  s.blocks.push_back({1e-9, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0});
  s.joints.push_back({"middle", l, k, k, slop});
  return s;
}

FlightCondition still_air(double x_cg) {
  FlightCondition fc;
  fc.velocity_m_s = 300.0;
  fc.qbar_pa = 0.0;
  fc.mach = 1.0;
  fc.diameter_m = 0.4;
  fc.area_m2 = units::kPi * 0.04;
  fc.x_cg_m = x_cg;
  fc.c_n_alpha = 10.0;
  fc.x_cp_m = x_cg + 0.3;
  return fc;
}

TEST(SteadyAeroelastic, StaticLoadWithInertiaReliefMatchesStatics) {
  // p = 0, qbar = 0, T = 0, a force P at the nose. Inertia relief: a0 = P/(2 mu l),
  // angular acceleration -3P/(2 mu l^2); the moment at the joint is P l / 4, so the joint
  // opens by P l / (4 k).
  const double l = 1.2, mu = 25.0, k = 3e5, P = 800.0;
  const FlexModel fm(two_bars(l, mu, k), coarse(), 0.4, 2 * l);
  const FlexCorrection c = fm.correct(still_air(l), {}, {}, {{0.0, cplx(0.0, P), 0.0}});
  ASSERT_EQ(c.status, FlexStatus::ok) << c.message;
  ASSERT_EQ(c.joint_moment_nm.size(), 1u);
  EXPECT_NEAR(std::abs(c.joint_moment_nm[0]) / (P * l / 4), 1.0, 1e-5);
  // Mean-axis deflection of the nose for a joint opening delta: u(0) = delta l / 4 (equal
  // bars); the pitch plane only.
  const double delta = P * l / (4 * k);
  EXPECT_NEAR(std::fabs(c.deflection_m.front().imag()) / (delta * l / 4), 1.0, 1e-4);
  EXPECT_NEAR(c.deflection_m.front().real(), 0.0, 1e-15);
  // The same load along +y deflects the yaw plane identically.
  const FlexCorrection cy = fm.correct(still_air(l), {}, {}, {{0.0, cplx(P, 0.0), 0.0}});
  EXPECT_NEAR(cy.deflection_m.front().real(), c.deflection_m.front().imag(), 1e-12);
}

TEST(SteadyAeroelastic, RigidBarsGiveTheStaticsExactlyOnAFineMesh) {
  // The same statics with the bars declared rigid, on 400 elements (stiff elastic bars need
  // the coarse mesh): joint moment P l / 4 and nose deflection delta l / 4, to round-off.
  const double l = 1.2, mu = 25.0, k = 3e5, P = 800.0;
  Structure s = two_bars(l, mu, k);
  s.segments[0].rigid = true;
  FlexOptions o;
  o.beam.min_elements = 400;
  o.elastic_modes = -1;
  const FlexModel fm(s, o, 0.4, 2 * l);
  const FlexCorrection c = fm.correct(still_air(l), {}, {}, {{0.0, cplx(0.0, P), 0.0}});
  ASSERT_EQ(c.status, FlexStatus::ok) << c.message;
  EXPECT_NEAR(std::abs(c.joint_moment_nm[0]) / (P * l / 4), 1.0, 1e-9);
  const double delta = P * l / (4 * k);
  EXPECT_NEAR(std::fabs(c.deflection_m.front().imag()) / (delta * l / 4), 1.0, 1e-9);
}

TEST(SteadyAeroelastic, EndCouplesBendAUniformBeamIntoAParabola) {
  // p = 0, qbar = 0, T = 0: equal and opposite couples M at the ends of a free-free uniform
  // beam are self-equilibrated (no inertia relief); the bending moment is M everywhere, so
  // the deflection from the chord is M x (L - x) / (2 EI), in the plane of the couple.
  const double L = 6.0, ei = 2.5e6, M = 1.2e3;
  Structure s;
  s.segments.push_back({0.0, L, ei, ei, 1e6, 12.0, 0.0});
  s.blocks.push_back({1e-9, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0});
  FlexOptions o;
  o.elastic_modes = -1;
  const FlexModel fm(s, o, 0.4, L);
  // M_c = M_y + i M_z: a pitch couple M_y = M at the nose and -M at the base.
  const FlexCorrection c = fm.correct(still_air(L / 2), {}, {}, {{0.0, 0.0, cplx(M, 0.0)}, {L, 0.0, cplx(-M, 0.0)}});
  ASSERT_EQ(c.status, FlexStatus::ok);
  // At every node: w(x) - (chord between the ends) = +-M x (L - x) / (2 EI).
  const double w0 = c.deflection_m.front().imag(), w1 = c.deflection_m.back().imag();
  const double peak = M * L * L / (8 * ei);
  double worst = 0.0, yaw = 0.0;
  const double sign = c.deflection_m[c.station_m.size() / 2].imag() - 0.5 * (w0 + w1) > 0 ? 1.0 : -1.0;
  for (std::size_t i = 0; i < c.station_m.size(); ++i) {
    const double x = c.station_m[i];
    const double rel = c.deflection_m[i].imag() - (w0 + (w1 - w0) * x / L);
    worst = std::max(worst, std::fabs(rel - sign * M * x * (L - x) / (2 * ei)));
    yaw = std::max(yaw, std::fabs(c.deflection_m[i].real()));
  }
  EXPECT_LT(worst, 1e-6 * peak);
  EXPECT_LT(yaw, 1e-12 * peak);
}

TEST(SteadyAeroelastic, DivergenceAndCriticalSpinOfTwoBars) {
  // A nose lump c_n only: qbar_D = 8 k / (A c_n l). Spin: p_crit = Omega = sqrt(24 k/(m l^2)).
  const double l = 1.0, mu = 20.0, k = 2e5;
  Structure s = two_bars(l, mu, k);
  s.normal_force.x_m = {0.0};
  s.normal_force.weight = {1.0};
  const FlexModel fm(s, coarse(), 0.4, 2 * l);
  FlightCondition fc = still_air(l);  // qbar = 0, p = 0: each critical value holds the other at 0
  const FlexCorrection c = fm.correct(fc, {}, {});
  ASSERT_EQ(c.status, FlexStatus::ok) << c.message;
  const double qd = 8 * k / (fc.area_m2 * fc.c_n_alpha * l);
  EXPECT_NEAR(c.critical_qbar_pa / qd, 1.0, 1e-4);
  const double m = mu * l;
  EXPECT_NEAR(c.critical_p_rad_s / std::sqrt(24 * k / (m * l * l)), 1.0, 1e-4);
  // Past it: a divergence status and its critical value, no numbers.
  fc.qbar_pa = 1.02 * qd;
  const FlexCorrection d = fm.correct(fc, {}, {});
  EXPECT_EQ(d.status, FlexStatus::divergence);
  EXPECT_NEAR(d.critical_qbar_pa / qd, 1.0, 1e-4);
  EXPECT_EQ(d.fea.cwiseAbs().maxCoeff(), 0.0);
  // Below it, with one elastic mode, the nose-lump C_Na correction is proportional to
  // qbar / (1 - qbar / qbar_D).
  auto dcn = [&](double q) {
    FlightCondition f = still_air(l);
    f.qbar_pa = q;
    return fm.correct(f, {}, {}).d_c_n_alpha;
  };
  const double r1 = dcn(0.2 * qd) * (1 - 0.2) / 0.2, r2 = dcn(0.6 * qd) * (1 - 0.6) / 0.6;
  EXPECT_NEAR(r1 / r2, 1.0, 1e-4);
  EXPECT_GT(dcn(0.5 * qd), 0.0);  // a forward lump on a soft joint raises C_Na
}

TEST(SteadyAeroelastic, FollowerThrustStiffensTheJointAsTheMeanAxisKinematicsSay) {
  // Mean axes of two equal bars opened by delta: the base slope is +delta/2 and the base
  // moves delta l / 4, so a follower thrust T at the base does work -T l delta^2 / 16:
  // generalized stiffness k + T l / 8 and critical spin p^2 = Omega^2 (1 + T l / (8 k)).
  const double l = 1.0, mu = 20.0, k = 2e5, T = 4e5;
  const FlexModel fm(two_bars(l, mu, k), coarse(), 0.4, 2 * l);
  FlightCondition fc = still_air(l);
  fc.thrust_n = T;
  const FlexCorrection c = fm.correct(fc, {}, {});
  ASSERT_EQ(c.status, FlexStatus::ok) << c.message;
  const double omega2 = 24 * k / (mu * l * l * l);
  EXPECT_NEAR(c.critical_p_rad_s / std::sqrt(omega2 * (1 + T * l / (8 * k))), 1.0, 1e-4);
  // The thrust misalignment's side force bends the joint; the follower thrust turns with the
  // base slope, a change of thrust direction d eps = -theta_base.
  Asymmetries a;
  a.thrust_misalignment_rad = 0.01;
  const FlexCorrection e = fm.correct(fc, a, {});
  EXPECT_NEAR(std::abs(e.d_eps - (-e.slope_rad.back())), 0.0, 1e-15);
  EXPECT_GT(std::abs(e.d_eps), 0.0);
}

Structure vehicle_like(double stiffness_factor, double slop_deg = 0.0) {
  // A 6 m body, 10 blocks, 3 joints, a uniform shell.
  Structure s;
  const double L = 6.0;
  s.segments.push_back({0.0, 2.0, 4e6 * stiffness_factor, 4e6 * stiffness_factor, 3e6, 5.0, 0.0});
  s.segments.push_back({2.0, L, 8e6 * stiffness_factor, 8e6 * stiffness_factor, 6e6, 8.0, 0.0});
  for (int i = 0; i < 10; ++i) s.blocks.push_back({20.0 + 3 * i, 0.3 + 0.6 * i, 0.5, 0.4, 0.3, 0.0, 0.0});
  for (double x : {1.5, 3.0, 4.5}) s.joints.push_back({"j", x, 3e6 * stiffness_factor, 3e6 * stiffness_factor, units::deg_to_rad(slop_deg)});
  return s;
}

FlightCondition flying(const Structure& s) {
  FlightCondition fc;
  fc.velocity_m_s = 600.0;
  fc.qbar_pa = 4.0e4;
  fc.mach = 2.0;
  fc.diameter_m = 0.38;
  fc.area_m2 = units::kPi * 0.38 * 0.38 / 4;
  double m = 0, mx = 0;
  for (const auto& b : s.blocks) m += b.mass_kg, mx += b.mass_kg * b.x_m;
  fc.x_cg_m = mx / m;
  fc.c_n_alpha = 12.0;
  fc.x_cp_m = fc.x_cg_m + 0.6;
  fc.c_mq = -300;
  fc.thrust_n = 1.8e4;
  return fc;
}

TEST(SteadyAeroelastic, TwoPlanesAgreeUnderA90DegreeRotation) {
  const Structure s = vehicle_like(1.0);
  const FlexModel fm(s, {}, 0.38, 6.0);
  const FlightCondition fc = flying(s);
  RigidState g;
  g.p_rad_s = 12.0;
  g.alpha_rad = 0.01;
  const FlexCorrection c = fm.correct(fc, {}, g);
  ASSERT_EQ(c.status, FlexStatus::ok) << c.message;
  const auto& F = c.fea;  // rows X Y Z L M N; columns alpha -beta p q r
  const double tol = 1e-9 * F.cwiseAbs().maxCoeff();
  EXPECT_NEAR(F(1, 1), -F(2, 0), tol);  // Y(-beta) = -Z(alpha)
  EXPECT_NEAR(F(5, 1), F(4, 0), tol);   // N(-beta) = M(alpha)
  EXPECT_NEAR(F(1, 4), -F(2, 3), tol);  // r column is the rotated q column
  EXPECT_NEAR(F(5, 4), F(4, 3), tol);
  EXPECT_GT(std::fabs(F(2, 0)), 0.0);
  // Constant column: C_m0 at theta and theta + 90 deg.
  Asymmetries a;
  a.c_m0 = 0.01;
  a.c_m0_angle_rad = 0.3;
  Asymmetries b = a;
  b.c_m0_angle_rad += units::kPi / 2;
  const FlexCorrection ca = fm.correct(fc, a, {}), cb = fm.correct(fc, b, {});
  EXPECT_NEAR(std::abs(cb.d_c_m0 - cplx(0, 1) * ca.d_c_m0), 0.0, 1e-9 * std::abs(ca.d_c_m0));
  EXPECT_GT(std::abs(ca.d_c_m0), 0.0);
}

TEST(SteadyAeroelastic, InfinitelyStiffStructureGivesNoCorrections) {
  Asymmetries a;
  a.c_m0 = 0.01;
  a.thrust_misalignment_rad = 0.002;
  RigidState g;
  g.p_rad_s = 12.0;
  g.alpha_rad = 0.01;
  g.q_rad_s = 0.02;
  double prev = 0.0;
  for (double f : {1.0, 1e3, 1e6}) {
    const Structure s = vehicle_like(f);
    const FlexModel fm(s, {}, 0.38, 6.0);
    const FlexCorrection c = fm.correct(flying(s), a, g);
    ASSERT_EQ(c.status, FlexStatus::ok);
    const double size = std::fabs(c.d_c_n_alpha) + std::fabs(c.d_c_m_alpha) + std::abs(c.d_c_m0) + std::abs(c.d_eps);
    if (prev > 0) {
      EXPECT_NEAR(size / prev, 1e-3, 2e-5);  // every increment falls as 1 / stiffness
    }
    prev = size;
    if (f == 1e6) {
      EXPECT_LT(std::fabs(c.d_c_n_alpha) / 12.0, 1e-6);
      EXPECT_LT(c.fea.cwiseAbs().maxCoeff() / (flying(s).qbar_pa * flying(s).area_m2 * 12.0), 1e-6);
    }
  }
}

TEST(SteadyAeroelastic, SlopKinksSettleAlongTheJointMoments) {
  const Structure s = vehicle_like(1.0, 0.05);
  const FlexModel fm(s, {}, 0.38, 6.0);
  Asymmetries a;
  a.c_m0 = 0.005;
  a.c_m0_angle_rad = 0.7;
  RigidState g;
  g.p_rad_s = 12.0;
  g.alpha_rad = 0.004;
  g.beta_rad = -0.002;
  const FlexCorrection c = fm.correct(flying(s), a, g);
  ASSERT_EQ(c.status, FlexStatus::ok) << c.message;
  EXPECT_GE(c.slop_iterations, 2);
  for (std::size_t j = 0; j < c.kink_rad.size(); ++j) {
    EXPECT_NEAR(std::abs(c.kink_rad[j]), units::deg_to_rad(0.05), 1e-15);
    // Each settled kink lies along its joint's bending moment (G = i M_c).
    const cplx g_form = cplx(0, 1) * c.joint_moment_nm[j];
    EXPECT_NEAR(std::arg(c.kink_rad[j] / g_form), 0.0, 1e-5);
  }
  // Slop adds to the equivalent asymmetry.
  const FlexModel tight(vehicle_like(1.0), {}, 0.38, 6.0);
  EXPECT_GT(std::abs(c.d_c_m0), std::abs(tight.correct(flying(s), a, g).d_c_m0));
}

}  // namespace
}  // namespace rollres::core::flex
