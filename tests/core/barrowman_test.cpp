// Barrowman estimate against Barrowman's Aerobee 350 worked example (docs/physics.md §9.7),
// closed forms of strip theory and of linear supersonic theory (rectangular and delta wings),
// the Aerobee 150's measured supersonic lift, body lift, and internal consistency.
#include <gtest/gtest.h>

#include <cmath>

#include "core/barrowman.hpp"
#include "core/barrowman_drag.hpp"
#include "core/units.hpp"

namespace rollres::core {
namespace {

using units::inch_to_m;

// Spec 9.7: 22 in diameter, 110 in ogive nose, four fins with 50 in root, 25 in tip,
// 34.2 in span and 34.2 in sweep distance, root leading edge at 400.45 in. The worked
// example's figures (21.5 /rad, 391 in) are reproduced by the nose and the fins alone:
// no transition is part of the geometry spec 9.7 gives, and none is added here.
AeroGeometry aerobee350() {
  AeroGeometry g;
  g.reference_diameter_m = inch_to_m(22.0);
  g.nose = {NoseCone::Shape::ogive, inch_to_m(110.0), 0.0, 0.0};
  TrapezoidalFins f;
  f.count = 4;
  f.root_chord_m = inch_to_m(50.0);
  f.tip_chord_m = inch_to_m(25.0);
  f.span_m = inch_to_m(34.2);
  f.sweep_m = inch_to_m(34.2);
  f.root_le_x_m = inch_to_m(400.45);
  g.fin_sets = {f};
  return g;
}

TEST(Barrowman, Aerobee350WorkedExample) {
  const AeroEstimate e = estimate_aero(aerobee350(), 0.0);
  EXPECT_NEAR(e.c_n_alpha, 21.5, 0.01 * 21.5);
  EXPECT_NEAR(e.x_cp_m / units::kMetrePerInch, 391.0, 0.01 * 391.0);
  std::printf("Aerobee 350 (nose + fins): C_Na = %.3f /rad (Barrowman 21.5), x_cp = %.2f in (Barrowman 391)\n", e.c_n_alpha,
              e.x_cp_m / units::kMetrePerInch);
}

TEST(Barrowman, ConicalTransitionFromZeroIsACone) {
  AeroGeometry cone;
  cone.reference_diameter_m = 0.5;
  cone.nose = {NoseCone::Shape::cone, 2.0, 0.0, 0.0};
  AeroGeometry shoulder = cone;  // a tiny ogive nose, then a "transition" from ~0 to d
  shoulder.nose = {NoseCone::Shape::ogive, 1e-6, 1e-9, 0.0};
  shoulder.transitions = {{0.0, 2.0, 1e-9, 0.5}};
  const AeroEstimate a = estimate_aero(cone, 0.3), b = estimate_aero(shoulder, 0.3);
  EXPECT_NEAR(a.c_n_alpha, 2.0, 1e-12);
  EXPECT_NEAR(b.c_n_alpha, 2.0, 1e-9);
  EXPECT_NEAR(a.x_cp_m, 2.0 * 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(b.x_cp_m, a.x_cp_m, 1e-6);
  // A boattail carries negative normal force, moving x_cp forward.
  AeroGeometry tail = aerobee350();
  tail.transitions = {{inch_to_m(460.0), inch_to_m(20.0), inch_to_m(22.0), inch_to_m(18.0)}};
  const AeroEstimate t = estimate_aero(tail, 0.0), base = estimate_aero(aerobee350(), 0.0);
  EXPECT_NEAR(t.c_n_alpha - base.c_n_alpha, 2.0 * ((18.0 / 22.0) * (18.0 / 22.0) - 1.0), 1e-12);
  EXPECT_LT(t.x_cp_m, base.x_cp_m);
}

TEST(Barrowman, RectangularFinStripTheoryClosedForm) {
  // Rectangular fin, chord c, span s on radius R: int c r dr = c ((R+s)^2 - R^2)/2 and
  // int c r^2 dr = c ((R+s)^3 - R^3)/3; p_ss / (V delta) is their ratio.
  AeroGeometry g;
  g.reference_diameter_m = 0.4;
  g.nose = {NoseCone::Shape::ogive, 1.2, 0.0, 0.0};
  TrapezoidalFins f;
  f.count = 3;
  f.root_chord_m = f.tip_chord_m = 0.5;
  f.span_m = 0.3;
  f.root_le_x_m = 5.0;
  g.fin_sets = {f};
  const double R = 0.2, s = 0.3, c = 0.5, d = 0.4;
  for (double mach : {0.2, 1.2, 3.0}) {
    const AeroEstimate e = estimate_aero(g, mach);
    const double p_ss_over_v_delta = -2.0 * e.c_l_delta / (d * e.c_lp);
    const double i1 = c * (std::pow(R + s, 2) - R * R) / 2, i2 = c * (std::pow(R + s, 3) - std::pow(R, 3)) / 3;
    EXPECT_NEAR(p_ss_over_v_delta, i1 / i2, 1e-12 * i1 / i2) << mach;
    EXPECT_LT(e.c_lp, 0.0);
    EXPECT_GT(e.c_l_delta, 0.0);
  }
}

TEST(Barrowman, TrapezoidalStripIntegralsAgainstFineQuadrature) {
  const AeroGeometry g = aerobee350();
  const TrapezoidalFins& f = g.fin_sets[0];
  const double R = 0.5 * g.reference_diameter_m, d = g.reference_diameter_m;
  const int n = 20000;
  double i1 = 0, i2 = 0;
  for (int k = 0; k < n; ++k) {  // midpoint rule, a second method
    const double y = (k + 0.5) * f.span_m / n;
    const double chord = f.root_chord_m + (f.tip_chord_m - f.root_chord_m) * y / f.span_m;
    i1 += chord * (R + y) * f.span_m / n;
    i2 += chord * (R + y) * (R + y) * f.span_m / n;
  }
  const AeroEstimate e = estimate_aero(g, 0.5);
  EXPECT_NEAR(-2.0 * e.c_l_delta / (d * e.c_lp), i1 / i2, 1e-8 * i1 / i2);
  // Roll forcing equals OpenRocket's form N (y_MAC + R) C_Na1 / d, y_MAC = s (c_r + 2 c_t) / (3 (c_r + c_t)).
  const double cna1 = e.components[1].c_n_alpha / (1.0 + R / (f.span_m + R)) / (0.5 * f.count);
  const double y_mac = f.span_m * (f.root_chord_m + 2 * f.tip_chord_m) / (3 * (f.root_chord_m + f.tip_chord_m));
  EXPECT_NEAR(e.c_l_delta, f.count * (y_mac + R) * cna1 / d, 1e-10 * e.c_l_delta);
}

TEST(Barrowman, SubsonicFinLiftAndItsSonicLimit) {
  const AeroGeometry g = aerobee350();
  // The lift slope grows with Mach (Prandtl-Glauert) and reaches slender-wing theory,
  // pi A / 2 per fin area with A = 2 s^2 / A_fin, at M = 1.
  EXPECT_GT(estimate_aero(g, 0.8).c_n_alpha, estimate_aero(g, 0.0).c_n_alpha);
  const TrapezoidalFins& f = g.fin_sets[0];
  const double fin_area = 0.5 * (f.root_chord_m + f.tip_chord_m) * f.span_m;
  EXPECT_NEAR(subsonic_panel(f, 1.0).lift_slope, units::kPi * (2 * f.span_m * f.span_m / fin_area) / 2, 1e-12);
  EXPECT_NEAR(fin_lift(f, 1.0, 0.5).cp_fraction_of_mac, 0.25, 1e-12);  // quarter MAC (Barrowman)
}

// Linear theory for a rectangular wing with streamwise tips, beta A >= 1 (A = 2s/c for
// the fin and its image): C_La = 4/beta (1 - 1/(2 beta A)), x_cp/c = (beta A - 2/3)/(2 beta A - 1).
TEST(Barrowman, SupersonicRectangularFinIsLinearTheoryWithTipCones) {
  TrapezoidalFins f;
  f.root_chord_m = f.tip_chord_m = 0.4;
  f.span_m = 0.3;
  const double aspect = 2 * f.span_m / f.root_chord_m;
  for (double mach : {1.25, 1.5, 2.0, 3.0, 5.0}) {
    const double beta = std::sqrt(mach * mach - 1), ba = beta * aspect;
    ASSERT_GE(ba, 1.0);
    const PanelLoad p = supersonic_panel(f, mach);
    EXPECT_NEAR(p.lift_slope, 4 / beta * (1 - 1 / (2 * ba)), 1e-9) << mach;
    EXPECT_NEAR(p.x_cp_m / f.root_chord_m, (ba - 2.0 / 3.0) / (2 * ba - 1), 1e-9) << mach;
  }
}

// A delta wing (tip chord 0): linear theory gives 4/beta with a supersonic leading edge and
// 2 pi cot(L) / E(sqrt(1 - m^2)) with a subsonic one (m = beta cot L); conical flow puts the
// centre of pressure at 2/3 of the root chord.
TEST(Barrowman, SupersonicDeltaFin) {
  TrapezoidalFins f;
  f.root_chord_m = 0.6;
  f.tip_chord_m = 0.0;
  f.span_m = 0.3;
  f.sweep_m = 0.6;  // tan L = 2
  for (double mach : {1.5, 2.0, 3.0}) {
    const double beta = std::sqrt(mach * mach - 1), m = beta / 2.0;
    const double expect = m >= 1 ? 4 / beta : 2 * units::kPi * 0.5 / std::comp_ellint_2(std::sqrt(1 - m * m));
    const PanelLoad p = supersonic_panel(f, mach);
    EXPECT_NEAR(p.lift_slope, expect, 1e-9 * expect) << mach;
    EXPECT_NEAR(p.x_cp_m, 0.4, 1e-9) << mach;
  }
}

TEST(Barrowman, FinLiftIsContinuousAcrossTheRegimesAndItsCentreMovesAft) {
  const AeroGeometry g = aerobee350();
  const TrapezoidalFins& f = g.fin_sets[0];
  const double m_s = supersonic_from_mach(f);
  EXPECT_EQ(estimate_aero(g, 1.1).regime, AeroEstimate::Regime::transonic_blend);
  EXPECT_EQ(estimate_aero(g, m_s + 0.01).regime, AeroEstimate::Regime::supersonic);
  for (double edge : {kSubsonicLimitMach, m_s}) {
    EXPECT_NEAR(estimate_aero(g, edge - 1e-9).c_n_alpha, estimate_aero(g, edge + 1e-9).c_n_alpha, 1e-6);
    EXPECT_NEAR(estimate_aero(g, edge - 1e-9).x_cp_m, estimate_aero(g, edge + 1e-9).x_cp_m, 1e-6);
  }
  double previous = 0.0;
  for (double mach : {0.5, 1.0, m_s, m_s + 0.1, 2.0, 3.0, 5.0}) {
    const double frac = fin_lift(f, 1.0, mach).cp_fraction_of_mac;
    EXPECT_GE(frac, previous - 1e-12) << mach;
    EXPECT_LT(frac, 0.5) << mach;
    previous = frac;
  }
}

// Issue 13 / docs/physics.md §10: the Aerobee 150's measured C_Na is 0.30-0.33 /deg
// subsonic, 0.42 at M 1.5, 0.26 at M 4 and 0.22 at M 6. The geometry is partly synthesized
// (examples/aerobee150.json), so the test compares the whole vehicle's C_Na(M) / C_Na(0),
// which a common geometry error largely cancels from. The bound was fixed before the run
// (notes of issue 22): the measured ratio band (subsonic 0.30-0.33) widened by the accuracy
// credited to component build-up methods, +-10% on each C_Na, independent, worst case, so
// the ratio within [0.9/1.1, 1.1/0.9] of the band. The estimate meets it at M 1.5 and M 4
// and misses it at M 6 (docs/physics.md §11).
struct MeasuredRatio {
  double mach, c_n_alpha_per_deg;
};
constexpr double kSubsonicLow = 0.30, kSubsonicHigh = 0.33, kMethodAccuracy = 0.10;
double ratio_lower(const MeasuredRatio& m) { return m.c_n_alpha_per_deg / kSubsonicHigh * (1 - kMethodAccuracy) / (1 + kMethodAccuracy); }
double ratio_upper(const MeasuredRatio& m) { return m.c_n_alpha_per_deg / kSubsonicLow * (1 + kMethodAccuracy) / (1 - kMethodAccuracy); }

AeroGeometry aerobee150() {
  AeroGeometry g;  // examples/aerobee150.json, vehicle.geometry
  g.reference_diameter_m = 0.381;
  g.nose = {NoseCone::Shape::ogive, 1.143, 0.0, 0.0};
  TrapezoidalFins f;
  f.count = 4;
  f.root_chord_m = 0.9906;
  f.tip_chord_m = 0.6858;
  f.span_m = 0.4064;
  f.sweep_m = 0.3048;
  f.root_le_x_m = 6.7056;
  g.fin_sets = {f};
  return g;
}

TEST(Barrowman, Aerobee150SupersonicRatioAgainstMeasured) {
  const AeroGeometry g = aerobee150();
  for (const Interference model : {Interference::barrowman, Interference::slender_body}) {
    EstimateOptions o;
    o.interference = model;
    const double sub = estimate_aero(g, 0.0, o).c_n_alpha;
    std::printf("Aerobee 150 (%s): C_Na(M 0) = %.3f /deg (measured 0.30-0.33)\n", to_string(model), units::deg_to_rad(sub));
    for (const MeasuredRatio m : {MeasuredRatio{1.5, 0.42}, MeasuredRatio{4.0, 0.26}, MeasuredRatio{6.0, 0.22}}) {
      const double r = estimate_aero(g, m.mach, o).c_n_alpha / sub;
      std::printf("  C_Na(M %.1f) / C_Na(M 0) = %.3f; measured %.3f-%.3f; bound [%.3f, %.3f]\n", m.mach, r,
                  m.c_n_alpha_per_deg / kSubsonicHigh, m.c_n_alpha_per_deg / kSubsonicLow, ratio_lower(m), ratio_upper(m));
      if (model != Interference::barrowman) continue;  // the default is held to the bound
      EXPECT_LE(r, ratio_upper(m)) << "M " << m.mach;
      if (m.mach == 6.0) {
        // The known miss, kept visible rather than re-bounded: linear theory's fin lift falls
        // as 1/beta and the measured C_Na falls slower; at M 6 the ratio is about 25% under
        // the band, below the bound. When this fails the estimate meets the bound at M 6:
        // check it there like the other points, and update docs/physics.md §11.
        EXPECT_LT(r, ratio_lower(m)) << "M 6 now meets the a-priori bound";
      } else {
        EXPECT_GE(r, ratio_lower(m)) << "M " << m.mach;
      }
    }
  }
  // The centre of pressure moves aft with the supersonic loading.
  EXPECT_GT(estimate_aero(g, 1.5).x_cp_m, estimate_aero(g, 0.0).x_cp_m + 0.3);
}

TEST(Barrowman, RollModelsDifferByTheDampingSlopeAndInterference) {
  const AeroGeometry g = aerobee350();
  const TrapezoidalFins& f = g.fin_sets[0];
  const double d = g.reference_diameter_m, R = d / 2, area = units::kPi * d * d / 4;
  const double fin_area = 0.5 * (f.root_chord_m + f.tip_chord_m) * f.span_m;
  EstimateOptions peer;
  peer.roll_model = RollModel::openrocket_like;
  for (double mach : {0.3, 0.8, 2.5}) {
    const AeroEstimate a = estimate_aero(g, mach), b = estimate_aero(g, mach, peer);
    const double p_a = -2 * a.c_l_delta / (d * a.c_lp), p_b = -2 * b.c_l_delta / (d * b.c_lp);
    const double a_fin = fin_lift(f, area, mach).c_n_alpha1 * area / fin_area;
    const double a_2d = mach < 1 ? 2 * units::kPi / std::sqrt(1 - mach * mach) : 4 / std::sqrt(mach * mach - 1);
    EXPECT_NEAR(p_b / p_a, (1 + R / (f.span_m + R)) * a_fin / a_2d, 1e-10) << mach;
    if (mach < 1) {
      EXPECT_LT(p_b, 0.5 * p_a);  // subsonic: the 2-D slope damps far more
    }
    EXPECT_EQ(a.c_n_alpha, b.c_n_alpha);
  }
}

TEST(Barrowman, NoseCentreOfPressureFromItsVolume) {
  AeroGeometry g;
  g.reference_diameter_m = 0.2;
  g.nose = {NoseCone::Shape::cone, 1.0, 0.0, 0.0};
  EXPECT_NEAR(estimate_aero(g, 0.3).x_cp_m, 2.0 / 3.0, 1e-9);
  g.nose.shape = NoseCone::Shape::ogive;  // fineness 5: Barrowman's 0.466 L
  EXPECT_NEAR(estimate_aero(g, 0.3).x_cp_m, 0.466, 0.002);
  g.nose.shape = NoseCone::Shape::ellipsoid;  // V = 2/3 pi R^2 L: x_cp = L/3
  EXPECT_NEAR(estimate_aero(g, 0.3).x_cp_m, 1.0 / 3.0, 2e-4);
  g.nose.shape = NoseCone::Shape::power;  // r ~ u^k: V = pi R^2 L / (2k + 1)
  g.nose.shape_parameter = 0.5;
  EXPECT_NEAR(estimate_aero(g, 0.3).x_cp_m, 0.5, 1e-4);
  for (const auto shape : {NoseCone::Shape::parabolic, NoseCone::Shape::haack}) {
    g.nose.shape = shape;
    g.nose.shape_parameter = 0.0;
    EXPECT_NEAR(estimate_aero(g, 0.3).c_n_alpha, 2.0, 1e-12);
  }
}

// Body lift: a cone on a cylinder, planform in closed form; C_N at alpha is the linear
// sum in sin(alpha) and alpha plus 1.1 A_plan/A_ref sin^2(alpha) at the planform centroid.
TEST(Barrowman, BodyLiftTables) {
  AeroGeometry g = aerobee350();
  g.nose = {NoseCone::Shape::cone, 1.0, 0.0, 0.0};
  g.length_m = 12.0;
  const double d = g.reference_diameter_m, R = d / 2, area = units::kPi * d * d / 4;
  const BodyPlanform b = body_planform(g);
  const double a_cone = R * 1.0, a_cyl = d * 11.0;
  EXPECT_NEAR(b.area_m2, a_cone + a_cyl, 1e-6);
  EXPECT_NEAR(b.centroid_x_m, (a_cone * 2.0 / 3.0 + a_cyl * 6.5) / (a_cone + a_cyl), 1e-6);
  const std::vector<double> mach = {0.3, 2.0}, angles = default_nonlinear_angles_rad();
  const NonlinearAero nl = estimate_nonlinear(g, mach, angles);
  for (std::size_t j = 0; j < mach.size(); ++j) {
    const AeroEstimate e = estimate_aero(g, mach[j]);
    EXPECT_EQ(nl.c_n.values[j], 0.0);
    for (std::size_t i = 1; i < angles.size(); ++i) {
      const double a = angles[i];
      const double nose = e.components[0].c_n_alpha * std::sin(a), fins = e.components[1].c_n_alpha * a;
      const double lift = 1.1 * b.area_m2 / area * std::sin(a) * std::sin(a);
      const double c_n = nose + fins + lift;
      const double x_cp = (nose * e.components[0].x_cp_m + fins * e.components[1].x_cp_m + lift * b.centroid_x_m) / c_n;
      EXPECT_NEAR(nl.c_n.values[i * 2 + j], c_n, 1e-12 * c_n);
      EXPECT_NEAR(nl.c_m.values[i * 2 + j], -c_n * x_cp / d, 1e-10 * c_n * x_cp / d);
    }
    // Small angles: the linear estimate.
    const NormalForce small = normal_force(e, b, area, 1e-7);
    EXPECT_NEAR(small.c_n / 1e-7, e.c_n_alpha, 1e-5 * e.c_n_alpha);
    EXPECT_NEAR(small.x_cp_m, e.x_cp_m, 1e-5);
  }
}

TEST(Barrowman, PitchDampingIsAtLeastTheLumpedForm) {
  // -sum C_i l_i^2 <= -(sum C_i) (mean l)^2 (Jensen), equal for one component.
  const AeroGeometry g = aerobee350();
  const double x_cg = inch_to_m(300.0), d = g.reference_diameter_m;
  const AeroEstimate e = estimate_aero(g, 0.5, x_cg);
  EXPECT_LT(e.c_mq, -e.c_n_alpha * std::pow((e.x_cp_m - x_cg) / d, 2));
  EXPECT_TRUE(std::isnan(estimate_aero(g, 0.5).c_mq));
}

TEST(Barrowman, ValidationNamesZeroSpan) {
  AeroGeometry g = aerobee350();
  g.fin_sets[0].span_m = 0.0;
  const Issues issues = validate(g, "/geometry");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].pointer, "/geometry/fins/0/span_m");
  EXPECT_THROW(estimate_aero(g, 0.5), std::invalid_argument);
}

// The drag estimate's closed-form pieces: the turbulent flat-plate friction of a smooth body
// at a chosen Reynolds number, a base equal to the reference area with 0.12 + 0.13 M^2, and
// continuity of every piece where the formulas change (M 0.8, 0.9, 1, 1.2), but for the
// skin friction's documented step at M 1.
TEST(BarrowmanDrag, ClosedFormsAndContinuity) {
  AeroGeometry g = aerobee350();
  g.length_m = inch_to_m(600.0);
  g.roughness_m = 0.0;  // smooth: the turbulent formula alone
  const DragEstimate low = estimate_drag(g, 0.3, 0.0);
  const double cf = 1.0 / std::pow(1.50 * std::log(low.reynolds) - 5.6, 2) * (1.0 - 0.1 * 0.09);
  // The wetted areas scale C_f; its Mach and Reynolds dependence is the formula's:
  const DragEstimate other = estimate_drag(g, 0.6, 0.0);
  const double cf2 = 1.0 / std::pow(1.50 * std::log(other.reynolds) - 5.6, 2) * (1.0 - 0.1 * 0.36);
  EXPECT_NEAR(other.friction / low.friction, cf2 / cf, 1e-12);
  EXPECT_NEAR(low.reynolds * 2.0, other.reynolds, 1e-6 * other.reynolds);
  EXPECT_NEAR(low.base, 0.12 + 0.13 * 0.09, 1e-12);  // the base is the reference area (no boattail)
  for (double m : {0.8, 0.9, 1.0, 1.2}) {
    const DragEstimate a = estimate_drag(g, m - 1e-7), b = estimate_drag(g, m + 1e-7);
    EXPECT_NEAR(a.pressure, b.pressure, 1e-5) << m;
    EXPECT_NEAR(a.base, b.base, 1e-5) << m;
    // The skin friction's compressibility corrections meet with a step at M 1 (turbulent,
    // smooth): (1 - 0.1) below, 1 / 1.15^0.58 above.
    const double step = m == 1.0 ? 1.0 / std::pow(1.15, 0.58) / 0.9 : 1.0;
    EXPECT_NEAR(b.friction / a.friction, step, 1e-5) << m;
  }
  for (double m = 0.0; m <= 6.0; m += 0.1) {
    const DragEstimate e = estimate_drag(g, m);
    EXPECT_TRUE(std::isfinite(e.c_a) && e.c_a > 0) << m;
  }
  g.length_m = 0.0;
  EXPECT_THROW(estimate_drag(g, 0.5), std::invalid_argument);
}

}  // namespace
}  // namespace rollres::core
