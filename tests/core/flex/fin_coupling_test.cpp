// Fins coupled to the body in FLEXCOR against the fin model itself: on a body too stiff to
// bend, the corrections are exactly the fins' own losses, (e - 1) times the fin lump's
// share, with e from core/fins; infinitely stiff fins change nothing; fins past their
// divergence are left out with a sentence.
#include <gtest/gtest.h>

#include <cmath>

#include "core/fins/fin_aeroelastic.hpp"
#include "core/flex/aeroelastic.hpp"
#include "core/units.hpp"

namespace rollres::core::flex {
namespace {

constexpr double kL = 6.0, kD = 0.4;

// Two rigid bodies on a joint 1e12 N m/rad stiff: the body's own elastic increments are
// ~1e-7 of the fins' losses.
Structure stiff_body() {
  Structure s;
  BeamSegment g{0.0, kL, 0.0, 0.0, 1e7, 40.0, 0.0};
  g.rigid = true;
  s.segments.push_back(g);
  s.blocks.push_back({20.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0});
  s.joints.push_back({"mid", 3.0, 1e12, 1e12, 0.0});
  return s;
}

FlightCondition flight(double qbar_pa) {
  FlightCondition fc;
  fc.velocity_m_s = 600.0;
  fc.mach = 2.0;
  fc.qbar_pa = qbar_pa;
  fc.diameter_m = kD;
  fc.area_m2 = units::kPi * kD * kD / 4.0;
  fc.x_cg_m = 3.0;
  fc.c_n_alpha = 12.0;
  fc.x_cp_m = 4.2;
  fc.c_l_delta = 5.0;
  fc.c_lp = -20.0;
  return fc;
}

FinCoupling soft_fins(double stiffness_scale = 1.0) {
  FinCoupling f;
  f.planform.root_chord_m = 0.5;
  f.planform.tip_chord_m = 0.25;
  f.planform.span_m = 0.4;
  f.planform.sweep_m = 0.2;
  f.planform.root_thickness_m = 0.012;
  f.planform.body_radius_m = 0.2;
  // The twist axis ahead of the supersonic c.p. (half chord): the load twists the fin
  // nose-down and unloads it (e < 1), without divergence.
  f.planform.elastic_axis_chord_fraction = 0.35;
  f.stiffness.k_tt_n_m = 4.0e2 * stiffness_scale;
  f.stiffness.k_bb_n_m = 4.0e6 * stiffness_scale;
  f.stiffness.k_tb_n = 0.0;
  return f;
}

FlexOptions options(std::optional<FinCoupling> fins) {
  FlexOptions o;
  o.beam.min_elements = 30;
  o.slop = false;
  o.fins = std::move(fins);
  return o;
}

TEST(FinCoupling, OnAStiffBodyTheCorrectionsAreTheFinsOwnLosses) {
  const FlightCondition fc = flight(4.0e4);
  const FinCoupling fins = soft_fins();
  const fins::FinStaticResult truth = fins::fin_static_aeroelastic(
      fins.planform, fins.stiffness, fins::estimate_fin_aero(fins.planform, fc.mach), fc.qbar_pa);
  ASSERT_FALSE(truth.diverged);
  ASSERT_LT(truth.effectiveness_uniform, 0.95);  // the fins twist enough to matter
  ASSERT_GT(truth.effectiveness_uniform, 0.3);
  const RigidState gamma{0.01, 0.0, 10.0, 0.0, 0.0};
  const FlexModel with(stiff_body(), options(fins), kD, kL);
  const FlexModel without(stiff_body(), options(std::nullopt), kD, kL);
  const FlexCorrection a = with.correct(fc, {}, gamma), b = without.correct(fc, {}, gamma);
  ASSERT_EQ(a.status, FlexStatus::ok) << a.message;
  ASSERT_TRUE(a.fins && a.fins->applied);
  EXPECT_DOUBLE_EQ(a.fins->lift, truth.effectiveness_uniform);
  EXPECT_DOUBLE_EQ(a.fins->roll, truth.effectiveness_roll);
  // The fin lump of the default distribution: half a calibre from the base, carrying the
  // share of C_Na that puts the c.p. at x_cp with the nose lump at 1.4 d.
  const double xn = 1.4 * kD, xa = kL - 0.5 * kD;
  const double c_fin = fc.c_n_alpha * (fc.x_cp_m - xn) / (xa - xn);
  EXPECT_NEAR(a.fin_x_m, xa, 1e-12);
  EXPECT_NEAR(a.fin_c_n_alpha, c_fin, 1e-12);
  // What is left beyond the fins' own loss is the body's elastic part, which the reduced fin
  // load can only shrink: at most the fin-less body's own increment (~1e-7 of the loss).
  const double loss = (truth.effectiveness_uniform - 1.0) * c_fin, loss_m = -loss * (xa - fc.x_cg_m) / kD;
  ASSERT_LT(std::fabs(b.d_c_n_alpha), 1e-6 * std::fabs(loss));
  ASSERT_LT(std::fabs(b.d_c_m_alpha), 1e-6 * std::fabs(loss_m));
  EXPECT_LE(std::fabs(a.d_c_n_alpha - loss), std::fabs(b.d_c_n_alpha));
  EXPECT_LE(std::fabs(a.d_c_m_alpha - loss_m), std::fabs(b.d_c_m_alpha));
  EXPECT_NEAR(a.d_c_l_delta, (truth.effectiveness_uniform - 1.0) * fc.c_l_delta, 1e-12);
  EXPECT_NEAR(a.d_c_lp, (truth.effectiveness_roll - 1.0) * fc.c_lp, 1e-12);
}

TEST(FinCoupling, InfinitelyStiffFinsChangeNothingOnAFlexibleBody) {
  Structure s = stiff_body();
  s.segments[0].rigid = false;
  s.segments[0].ei_y_n_m2 = s.segments[0].ei_z_n_m2 = 3e6;
  s.joints[0].k_y_n_m_rad = s.joints[0].k_z_n_m_rad = 2e6;
  const FlightCondition fc = flight(4.0e4);
  const RigidState gamma{0.01, 0.0, 10.0, 0.0, 0.0};
  const FlexCorrection a = FlexModel(s, options(soft_fins(1e12)), kD, kL).correct(fc, {}, gamma);
  const FlexCorrection b = FlexModel(s, options(std::nullopt), kD, kL).correct(fc, {}, gamma);
  ASSERT_EQ(a.status, FlexStatus::ok) << a.message;
  ASSERT_NE(b.d_c_n_alpha, 0.0);  // the body itself bends
  EXPECT_NEAR(a.d_c_n_alpha, b.d_c_n_alpha, 1e-8 * std::fabs(b.d_c_n_alpha));
  EXPECT_NEAR(a.d_c_m_alpha, b.d_c_m_alpha, 1e-8 * std::fabs(b.d_c_m_alpha));
  // Soft fins unload the fin lump, so the body carries less lift at its tail: the body's
  // own (elastic) part of dC_ma changes too, beyond the fins' direct loss.
  const FlexCorrection c = FlexModel(s, options(soft_fins()), kD, kL).correct(fc, {}, gamma);
  const double direct = (c.fins->lift - 1.0) * c.fin_c_n_alpha * -(c.fin_x_m - fc.x_cg_m) / kD;
  EXPECT_GT(std::fabs(c.d_c_m_alpha - direct - b.d_c_m_alpha), 1e-6 * std::fabs(b.d_c_m_alpha));
}

TEST(FinCoupling, FinsPastTheirDivergenceAreLeftOutWithASentence) {
  FinCoupling fins = soft_fins(1e-2);
  fins.planform.elastic_axis_chord_fraction = 0.7;  // behind the c.p.: the load twists it up
  const FlightCondition fc = flight(4.0e4);
  const fins::FinStaticResult truth = fins::fin_static_aeroelastic(
      fins.planform, fins.stiffness, fins::estimate_fin_aero(fins.planform, fc.mach), fc.qbar_pa);
  ASSERT_TRUE(truth.diverged) << "divergence qbar " << truth.divergence_qbar_pa;
  const RigidState gamma{0.01, 0.0, 10.0, 0.0, 0.0};
  const FlexCorrection a = FlexModel(stiff_body(), options(fins), kD, kL).correct(fc, {}, gamma);
  const FlexCorrection b = FlexModel(stiff_body(), options(std::nullopt), kD, kL).correct(fc, {}, gamma);
  ASSERT_TRUE(a.fins);
  EXPECT_FALSE(a.fins->applied);
  EXPECT_NE(a.fins->message.find("divergence"), std::string::npos);
  EXPECT_EQ(a.d_c_l_delta, 0.0);
  EXPECT_EQ(a.d_c_n_alpha, b.d_c_n_alpha);  // the fin-less solve, to the bit
  EXPECT_EQ(a.d_c_m_alpha, b.d_c_m_alpha);
}

}  // namespace
}  // namespace rollres::core::flex
