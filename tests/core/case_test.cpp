// Validation of every case part: each broken rule is reported with its pointer.
#include "core/case.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <string>
#include <vector>

#include "core/flight_condition.hpp"
#include "core/units.hpp"
#include "tests/support/known_cases.hpp"

namespace rollres::core {
namespace {

bool has(const Issues& issues, const std::string& pointer) {
  return std::any_of(issues.begin(), issues.end(), [&](const Issue& i) { return i.pointer == pointer; });
}

TEST(CaseValidation, KnownGoodCaseIsValid) { EXPECT_TRUE(validate(testing::constant_case()).empty()); }

TEST(CaseValidation, VehicleRules) {
  Case c = testing::constant_case();
  c.vehicle.reference_diameter_m = 0.0;
  c.vehicle.mass.mass_kg[1] = -1.0;
  c.vehicle.mass.roll_inertia_kg_m2[0] = 2000.0;  // above pitch inertia
  c.vehicle.aero.mach = {1.0, 1.0};
  c.vehicle.fins.count = 40;
  const Issues v = validate(c.vehicle);
  EXPECT_TRUE(has(v, "/vehicle/reference_diameter_m"));
  EXPECT_TRUE(has(v, "/vehicle/mass/mass_kg/1"));
  EXPECT_TRUE(has(v, "/vehicle/mass/roll_inertia_kg_m2/0"));
  EXPECT_TRUE(has(v, "/vehicle/aero/mach/1"));
  EXPECT_TRUE(has(v, "/vehicle/fins/count"));
}

TEST(CaseValidation, ColumnLengthAndNonFinite) {
  Case c = testing::constant_case();
  c.vehicle.aero.x_cp_m = {4.5};
  c.vehicle.aero.c_lp[0] = std::nan("");
  const Issues v = validate(c.vehicle);
  EXPECT_TRUE(has(v, "/vehicle/aero/x_cp_m"));
  EXPECT_TRUE(has(v, "/vehicle/aero/c_lp/0"));
}

TEST(CaseValidation, PropulsionRules) {
  Case c = testing::constant_case([] {
    testing::ConstantConditions k;
    k.thrust_n = 1000;
    return k;
  }());
  c.vehicle.propulsion.thrust_n[0] = -5.0;
  EXPECT_TRUE(has(validate(c.vehicle), "/vehicle/propulsion/thrust_n/0"));
  c.vehicle.propulsion.time_s = {1.0};
  c.vehicle.propulsion.thrust_n = {1.0};
  c.vehicle.propulsion.mass_flow_kg_s = {1.0};
  EXPECT_TRUE(has(validate(c.vehicle), "/vehicle/propulsion/time_s"));
}

TEST(CaseValidation, TrajectoryForms) {
  Trajectory t;
  t.time_s = {0.0, 1.0};
  t.velocity_m_s = {100.0, 200.0};
  EXPECT_TRUE(has(validate(t), "/trajectory"));  // neither form
  t.altitude_m = {0.0, 100.0};
  EXPECT_TRUE(validate(t).empty());
  t.qbar_pa = {1.0, 2.0};
  t.mach = {0.5, 0.6};
  EXPECT_TRUE(has(validate(t), "/trajectory"));  // both forms
  t.altitude_m.clear();
  t.mach = {0.5, 0.0};
  EXPECT_TRUE(has(validate(t), "/trajectory/mach/1"));
  t.time_s = {0.0};
  EXPECT_TRUE(has(validate(t), "/trajectory/time_s"));
  Trajectory u;
  u.time_s = {2.0, 1.0};
  EXPECT_TRUE(has(validate(u), "/trajectory/time_s/1"));
}

TEST(CaseValidation, AsymmetryBounds) {
  Asymmetries a;
  a.cg_offset_m = -0.1;
  a.thrust_misalignment_rad = units::deg_to_rad(20.0);
  a.c_m0 = std::nan("");
  const Issues v = validate(a);
  EXPECT_TRUE(has(v, "/asymmetries/cg_offset_m"));
  EXPECT_TRUE(has(v, "/asymmetries/thrust_misalignment_deg"));
  EXPECT_TRUE(has(v, "/asymmetries/c_m0"));
}

TEST(CaseValidation, NonlinearTableShape) {
  Vehicle v = testing::constant_case().vehicle;
  v.nonlinear.c_n = {{0.0, 0.1}, {0.5, 3.0}, {1.0, 2.0, 3.0}};
  EXPECT_TRUE(has(validate(v), "/vehicle/nonlinear/c_n/values"));
  v.nonlinear.c_n = {{-0.1, 0.1}, {0.5, 3.0}, {1.0, 2.0, 3.0, 4.0}};
  EXPECT_TRUE(has(validate(v), "/vehicle/nonlinear/c_n/angle_deg/0"));
}

// The flight condition: omega^2 = -qbar A d C_ma / I and p_res = omega / sqrt(1-k).
TEST(FlightCondition, ResonanceFrequency) {
  const testing::ConstantConditions k;
  const FlightModel m(testing::constant_case(k));
  const FlightCondition fc = m.at(5.0);
  const double area = units::kPi * k.diameter_m * k.diameter_m / 4;
  const double omega2 = k.qbar_pa * area * k.c_n_alpha * (k.x_cp_m - k.x_cg_m) / k.pitch_inertia_kg_m2;
  EXPECT_NEAR(fc.omega_squared(), omega2, 1e-12 * omega2);
  const double kk = k.roll_inertia_kg_m2 / k.pitch_inertia_kg_m2;
  EXPECT_NEAR(fc.p_res(), std::sqrt(omega2 / (1 - kk)), 1e-12);
  EXPECT_NEAR(fc.p_res(true), std::sqrt(omega2), 1e-12);
  EXPECT_NEAR(fc.p_ss(units::deg_to_rad(k.cant_deg)),
              -2 * k.velocity_m_s * k.c_l_delta * units::deg_to_rad(k.cant_deg) / (k.diameter_m * k.c_lp), 1e-12);
  EXPECT_EQ(fc.clamps, 0u);
  EXPECT_NE(m.at(5000.0).clamps & kClampTrajectory, 0u);
}

TEST(FlightCondition, AltitudeFormUsesUs76) {
  Case c = testing::constant_case();
  c.trajectory.qbar_pa.clear();
  c.trajectory.mach.clear();
  c.trajectory.altitude_m = {10000.0, 10000.0};
  const FlightCondition fc = FlightModel(c).at(1.0);
  EXPECT_NEAR(fc.qbar_pa, 0.5 * 0.41351 * 500.0 * 500.0, 0.5e-4 * fc.qbar_pa);
  EXPECT_NEAR(fc.mach, 500.0 / 299.532, 1e-4);
}

// A case whose every time table has many uneven points, a jump in mass (two rows 1e-6 s
// apart) and a motor that stops inside the trajectory, over a Mach table of several points.
Case varying_case() {
  Case c = testing::constant_case();
  auto& tr = c.trajectory;
  tr = {};
  for (int i = 0; i <= 60; ++i) {
    const double t = 0.3 * i + 0.002 * i * i;
    tr.time_s.push_back(t);
    tr.velocity_m_s.push_back(100.0 + 60.0 * t - 1.5 * t * t);
    tr.altitude_m.push_back(20.0 * t * t);
  }
  auto& m = c.vehicle.mass;
  m = {{0.0, 2.0, 4.0, 6.0, 6.000001, 9.0, 30.0}, {}, {}, {}, {}};
  for (std::size_t i = 0; i < m.time_s.size(); ++i) {
    const double burnt = i < 4 ? 0.1 * double(i) : 0.5 + 0.01 * double(i);
    m.mass_kg.push_back(300.0 * (1.0 - burnt));
    m.pitch_inertia_kg_m2.push_back(900.0 * (1.0 - burnt));
    m.roll_inertia_kg_m2.push_back(9.0 * (1.0 - burnt));
    m.x_cg_m.push_back(3.0 - 0.2 * burnt);
  }
  c.vehicle.propulsion = {{0.0, 1.0, 3.0, 6.0}, {9000.0, 12000.0, 11000.0, 10000.0}, {20.0, 25.0, 24.0, 22.0}, 6.0};
  auto& a = c.vehicle.aero;
  a.mach = {0.0, 0.5, 0.8, 0.95, 1.05, 1.2, 1.6, 2.0, 3.0, 5.0};
  auto column = [&](double base, double slope) {
    std::vector<double> v;
    for (const double mach : a.mach) v.push_back(base + slope * mach * (1.0 + 0.1 * std::sin(3.0 * mach)));
    return v;
  };
  a.c_n_alpha = column(10.0, -0.8);
  a.x_cp_m = column(4.0, 0.05);
  a.c_a = column(0.4, 0.1);
  a.c_mq = column(-900.0, 50.0);
  a.c_lp = column(-20.0, 1.0);
  a.c_l_delta = column(15.0, -1.0);
  a.c_npa = column(0.5, 0.0);
  return c;
}

void expect_same_condition(const FlightCondition& a, const FlightCondition& b, const std::string& where) {
  const double FlightCondition::*fields[] = {
      &FlightCondition::time_s, &FlightCondition::velocity_m_s, &FlightCondition::qbar_pa,
      &FlightCondition::mach, &FlightCondition::altitude_m, &FlightCondition::mass_kg,
      &FlightCondition::pitch_inertia_kg_m2, &FlightCondition::roll_inertia_kg_m2, &FlightCondition::x_cg_m,
      &FlightCondition::thrust_n, &FlightCondition::mass_flow_kg_s, &FlightCondition::nozzle_arm_m,
      &FlightCondition::c_n_alpha, &FlightCondition::x_cp_m, &FlightCondition::c_a, &FlightCondition::c_mq,
      &FlightCondition::c_lp, &FlightCondition::c_l_delta, &FlightCondition::c_npa,
      &FlightCondition::diameter_m, &FlightCondition::area_m2};
  for (std::size_t k = 0; k < std::size(fields); ++k) ASSERT_EQ(a.*fields[k], b.*fields[k]) << where << ", field " << k;
  ASSERT_EQ(a.clamps, b.clamps) << where;
}

// The cursor (the cells of the last lookup, a hint for the next) changes no condition: the
// same numbers bit for bit as the lookup without one, whether the times move forward in
// small steps, backward, at random, onto the tables' points and jump, or past their ends,
// on both sides of the jumps, and from a cursor left by another model.
TEST(FlightCondition, CursorGivesTheSameConditionInAnyOrder) {
  const Case c = varying_case();
  ASSERT_TRUE(validate(c).empty());
  const FlightModel m(c);
  ASSERT_FALSE(m.jumps().empty());
  std::vector<double> times;
  for (int k = -10; k <= 4000; ++k) times.push_back(0.0065 * k);  // forward, past the end (25.2 s)
  for (int k = 4000; k >= 0; k -= 13) times.push_back(0.0059 * k);  // backward
  std::uint64_t state = 7;
  for (int k = 0; k < 400; ++k) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    times.push_back(-1.0 + 28.0 * double(state >> 11) / double(1ULL << 53));
  }
  for (const auto* table : {&c.trajectory.time_s, &c.vehicle.mass.time_s, &c.vehicle.propulsion.time_s})
    for (const double t : *table) times.push_back(t);
  FlightModel::Cursor other;
  (void)FlightModel(testing::constant_case()).at(0.5, Limit::after, &other);
  for (const FlightModel::Cursor start : {FlightModel::Cursor{}, other, FlightModel::Cursor{59, 5, 2, 9},
                                          FlightModel::Cursor{SIZE_MAX, SIZE_MAX, SIZE_MAX, SIZE_MAX}}) {
    for (const Limit side : {Limit::after, Limit::before}) {
      FlightModel::Cursor cursor = start;
      for (const double t : times) {
        const FlightCondition plain = m.at(t, side);
        expect_same_condition(m.at(t, side, &cursor), plain, "t = " + std::to_string(t));
        FlightModel::Cursor stale = start;
        expect_same_condition(m.at(t, side, &stale), plain, "stale, t = " + std::to_string(t));
      }
    }
  }
}

}  // namespace
}  // namespace rollres::core
