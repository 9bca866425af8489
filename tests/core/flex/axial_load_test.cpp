// Geometric stiffness K_G of the axial load against textbook truths: Euler's buckling loads
// of a pinned-pinned and a clamped-free column from the element matrices, the axial load's
// closed form along a uniform and a loaded body, and a free-free column under equal end
// loads, which buckles at pi^2 EI / L^2 in the mean-axes modal equation of the steady
// aeroelastic solve.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>

#include "core/flex/aeroelastic.hpp"
#include "core/flex/axial_load.hpp"
#include "core/units.hpp"

namespace rollres::core::flex {
namespace {

constexpr double kL = 6.0, kEI = 2.0e6, kMu = 30.0;
const double kEuler = units::kPi * units::kPi * kEI / (kL * kL);  // pi^2 EI / L^2

// A uniform column; the block rule needs one block (1e-12 of the mass changes nothing).
Structure column(double block_kg = 1e-12 * kMu * kL, double block_x_m = 0.0) {
  Structure s;
  s.segments.push_back({0.0, kL, kEI, kEI, 1.0, kMu, 0.0});
  s.blocks.push_back({block_kg, block_x_m, 0.0, 0.0, 0.0, 0.0, 0.0});
  return s;
}

// Smallest P with det(K - P K_G) = 0 after removing the constrained DOFs.
double buckling_load(const BeamModel& b, const std::vector<int>& fixed) {
  const Eigen::MatrixXd K = b.stiffness;
  const Eigen::MatrixXd G = geometric_stiffness(b, std::vector<double>(b.station_m.size() - 1, 1.0));
  std::vector<int> keep;
  for (int i = 0; i < b.dofs(); ++i)
    if (std::find(fixed.begin(), fixed.end(), i) == fixed.end()) keep.push_back(i);
  const int n = static_cast<int>(keep.size());
  Eigen::MatrixXd Kr(n, n), Gr(n, n);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) Kr(r, c) = K(keep[r], keep[c]), Gr(r, c) = G(keep[r], keep[c]);
  // K_G is positive definite once the column cannot translate rigidly: K v = P K_G v.
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Kr, Gr);
  return es.eigenvalues().minCoeff();
}

TEST(GeometricStiffness, EulerBucklingOfPinnedAndClampedColumns) {
  BeamOptions o;
  o.min_elements = 40;
  const BeamModel b = build_beam(column(), Plane::pitch, o);
  const int last = static_cast<int>(b.station_m.size()) - 1;
  // Pinned-pinned: pi^2 EI / L^2. Clamped-free: pi^2 EI / (4 L^2).
  EXPECT_NEAR(buckling_load(b, {b.w_dof[0], b.w_dof[last]}) / kEuler, 1.0, 1e-6);
  EXPECT_NEAR(buckling_load(b, {b.w_dof[0], b.theta_dof(0)}) / (kEuler / 4.0), 1.0, 1e-6);
  // Clamped-clamped: 4 pi^2 EI / L^2.
  EXPECT_NEAR(buckling_load(b, {b.w_dof[0], b.theta_dof(0), b.w_dof[last], b.theta_dof(last)}) / (4.0 * kEuler), 1.0,
              1e-5);
}

TEST(AxialLoad, ClosedFormAlongAUniformAndALoadedBody) {
  BeamOptions o;
  o.min_elements = 30;
  const double T = 18000.0, D = 2500.0;
  {
    // Nozzle at the base: N(x) = D + (T - D) x / L, from D at the nose to T at the base.
    const BeamModel b = build_beam(column(), Plane::pitch, o);
    const AxialLoadShares s = axial_load_shares(b, kL);
    const std::vector<double> n = s.compression_n(T, D);
    ASSERT_EQ(n.size(), b.station_m.size() - 1);
    for (std::size_t e = 0; e < n.size(); ++e)
      EXPECT_NEAR(n[e], D + (T - D) * s.x_mid_m[e] / kL, 1e-9 * T) << "element " << e;
  }
  {
    // A 200 kg block at 0.3 L and the nozzle at 0.8 L: a = (T - D) / m,
    // N(x) = D + a (mu x + 200 [x > 0.3 L]) - T [x > 0.8 L]; N tends to 0 at the base.
    const double mb = 200.0, xb = 0.3 * kL, xn = 0.8 * kL;
    const BeamModel b = build_beam(column(mb, xb), Plane::pitch, o, {xn});
    const AxialLoadShares s = axial_load_shares(b, xn);
    const std::vector<double> n = s.compression_n(T, D);
    const double a = (T - D) / (kMu * kL + mb);
    for (std::size_t e = 0; e < n.size(); ++e) {
      const double x = s.x_mid_m[e];
      const double expected = D + a * (kMu * x + (x > xb ? mb : 0.0)) - (x > xn ? T : 0.0);
      EXPECT_NEAR(n[e], expected, 1e-9 * T) << "element " << e << " at x = " << x;
    }
    EXPECT_NEAR(n.back(), a * kMu * (kL - s.x_mid_m.back()) * -1.0, 1e-9 * T);  // -a mu (L - x): tension
  }
}

FlightCondition end_loads(double thrust_n, double drag_n) {
  FlightCondition fc;
  fc.velocity_m_s = 300.0;
  fc.mach = 1.0;
  fc.diameter_m = 0.4;
  fc.area_m2 = units::kPi * 0.04;
  fc.qbar_pa = 1000.0;
  fc.c_a = drag_n / (fc.qbar_pa * fc.area_m2);
  fc.thrust_n = thrust_n;
  fc.x_cg_m = 0.5 * kL;
  fc.c_n_alpha = 10.0;
  fc.x_cp_m = 0.6 * kL;
  return fc;
}

FlexOptions geometric_only(bool on) {
  FlexOptions o;
  o.beam.min_elements = 40;
  o.elastic_modes = -1;
  o.aero_stiffness = o.centrifugal = o.follower_thrust = o.slop = false;
  o.geometric_stiffness = on;
  return o;
}

TEST(GeometricStiffness, FreeFreeColumnUnderEqualEndLoadsBucklesAtEuler) {
  // Thrust T at the base and drag D at the nose with T = D: no acceleration, N = T along
  // the whole body. A free-free column so loaded buckles at pi^2 EI / L^2 (its symmetric
  // mode sin(pi x / L) less its mean lies in the elastic, mean-axes subspace).
  const FlexModel fm(column(), geometric_only(true), 0.4, kL);
  const FlexCorrection below = fm.correct(end_loads(0.98 * kEuler, 0.98 * kEuler), {}, {});
  EXPECT_EQ(below.status, FlexStatus::ok) << below.message;
  const FlexCorrection above = fm.correct(end_loads(1.02 * kEuler, 1.02 * kEuler), {}, {});
  EXPECT_EQ(above.status, FlexStatus::divergence);
  // With T held at pi^2 EI / L^2, the critical drag is the same load: for D below it,
  // N = T x / L + D (1 - x / L) is below the Euler load everywhere. The drag scales with
  // qbar, so the reported critical qbar gives D_cr = C_A qbar_cr A.
  const FlightCondition fc = end_loads(kEuler, 0.5 * kEuler);
  const FlexCorrection at = fm.correct(fc, {}, {});
  ASSERT_EQ(at.status, FlexStatus::ok) << at.message;
  EXPECT_NEAR(fc.c_a * at.critical_qbar_pa * fc.area_m2 / kEuler, 1.0, 1e-5);
  // The reported axial load is the uniform T.
  for (double n : above.axial_compression_n) EXPECT_NEAR(n, 1.02 * kEuler, 1e-9 * kEuler);
}

TEST(GeometricStiffness, AFreeFreeBeamUnderADeadThrustDivergesAtItsRitzLoad) {
  // Thrust at the base, constant in direction (follower off), no drag: N = T x / L on the
  // uniform free-free beam. A second method, Rayleigh-Ritz on the analytic free-free modes
  // (cosh/cos shapes, tests/core/flex/free_free_thrust_ritz.py), converges from above:
  // T_cr L^2/EI = 17.3934 (4 modes), 17.2958 (6), 17.2658 (8), 17.2535 (10). N is below
  // the constant T of the equal-end-load case everywhere, so T_cr > pi^2 EI / L^2 too.
  FlexOptions o = geometric_only(true);
  const FlexModel fm(column(), o, 0.4, kL);
  const double unit = kEI / (kL * kL);
  const FlexCorrection below = fm.correct(end_loads(10.0 * unit, 0.0), {}, {});
  ASSERT_EQ(below.status, FlexStatus::ok) << below.message;
  const double t_cr = below.critical_thrust_n / unit;
  EXPECT_LT(t_cr, 17.2535);
  EXPECT_GT(t_cr, 17.2535 * (1 - 2e-3));  // the 10-mode series is within ~1e-3 of its limit
  EXPECT_GT(t_cr, units::kPi * units::kPi);
  const FlexCorrection above = fm.correct(end_loads(1.01 * t_cr * unit, 0.0), {}, {});
  EXPECT_EQ(above.status, FlexStatus::divergence);
  EXPECT_NE(above.message.find("critical thrust"), std::string::npos) << above.message;
  // The same thrust as a follower force: no static divergence (Beck's column loses
  // stability by flutter, which a steady solve cannot show), at twice that load.
  o.follower_thrust = true;
  const FlexCorrection follower = FlexModel(column(), o, 0.4, kL).correct(end_loads(2.0 * t_cr * unit, 0.0), {}, {});
  EXPECT_EQ(follower.status, FlexStatus::ok) << follower.message;
}

TEST(GeometricStiffness, OffLeavesTheSolveAsItWasAndNoLoadAddsNothing) {
  const FlightCondition loaded = end_loads(0.9 * kEuler, 0.9 * kEuler);
  const FlexModel off(column(), geometric_only(false), 0.4, kL);
  const FlexCorrection c_off = off.correct(loaded, {}, {}, {{0.0, cplx(0.0, 500.0), 0.0}});
  ASSERT_EQ(c_off.status, FlexStatus::ok);
  EXPECT_TRUE(std::isinf(c_off.critical_qbar_pa));  // no qbar-dependent stiffness at all
  // On, but with no thrust and no drag: the same deflection.
  const FlexModel on(column(), geometric_only(true), 0.4, kL);
  const FlexCorrection c_none = on.correct(end_loads(0.0, 0.0), {}, {}, {{0.0, cplx(0.0, 500.0), 0.0}});
  const FlexCorrection c_none_off = off.correct(end_loads(0.0, 0.0), {}, {}, {{0.0, cplx(0.0, 500.0), 0.0}});
  ASSERT_EQ(c_none.deflection_m.size(), c_none_off.deflection_m.size());
  for (std::size_t i = 0; i < c_none.deflection_m.size(); ++i)
    EXPECT_EQ(c_none.deflection_m[i], c_none_off.deflection_m[i]) << "station " << i;
  // On and compressed to 90% of Euler: the same nose load bends the column more. In its
  // lowest mode alone the deflection grows by 1 / (1 - N / N_cr) = 10x; the nose load
  // excites higher modes too, so the growth lies between 1x and 10x.
  const FlexCorrection c_on = on.correct(loaded, {}, {}, {{0.0, cplx(0.0, 500.0), 0.0}});
  ASSERT_EQ(c_on.status, FlexStatus::ok) << c_on.message;
  const double growth = std::abs(c_on.deflection_m.front()) / std::abs(c_off.deflection_m.front());
  EXPECT_GT(growth, 1.5);
  EXPECT_LT(growth, 10.0);
}

}  // namespace
}  // namespace rollres::core::flex
