// Point-mass trajectory generator against closed forms (rocket equation, ballistic
// apogee, Kepler energy and angular momentum) and the stage mass rules.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "core/atmosphere.hpp"
#include "core/table.hpp"
#include "core/trajectory.hpp"
#include "core/units.hpp"

namespace rollres::core {
namespace {

constexpr double g0 = units::kG0;

Vehicle drag_free_vehicle() {
  Vehicle v;
  v.reference_diameter_m = 0.4;
  v.aero.mach = {0.0};
  v.aero.c_a = {0.0};
  return v;
}

Stage stage(const char* name, double ignition, std::vector<double> times, std::vector<double> thrust, double m0,
            double m1, double x0, double x1) {
  Stage s;
  s.name = name;
  s.ignition_s = ignition;
  s.thrust_time_s = std::move(times);
  s.thrust_n = std::move(thrust);
  s.loaded = {m0, 400.0, 4.0, x0};
  s.burnt_out = {m1, 300.0, 3.0, x1};
  s.nozzle_x_m = 8.0;
  return s;
}

// Tight integrator tolerances, so that the closed forms are compared at 1e-7.
TrajectorySpec tight() {
  TrajectorySpec s;
  s.integrator.rtol = 1e-11;
  s.integrator.atol = 1e-9;
  return s;
}

const TrajectoryEvent* find(const TrajectoryResult& r, TrajectoryEvent::Kind k, const std::string& stage = "") {
  for (const auto& e : r.events)
    if (e.kind == k && (stage.empty() || e.stage == stage)) return &e;
  return nullptr;
}

TEST(Trajectory, VacuumNoGravityBurnoutSpeedIsTheRocketEquation) {
  TrajectorySpec spec = tight();
  spec.vacuum = true;
  spec.gravity = TrajectorySpec::Gravity::none;
  spec.flat_earth = true;  // so that the flight path stays at the launch elevation
  spec.launch_elevation_rad = units::deg_to_rad(80.0);
  spec.max_time_s = 30.0;
  // A ramped thrust table: the rocket equation holds for any thrust history when the
  // mass flow is T / (g0 Isp).
  Stage s = stage("motor", 0.0, {0.0, 2.0, 10.0, 12.0}, {20000.0, 30000.0, 25000.0, 5000.0}, 1000.0, std::nan(""), 4.0, 4.5);
  s.specific_impulse_s = 220.0;
  spec.stages = {s};
  const TrajectoryResult r = generate_trajectory(spec, drag_free_vehicle());
  ASSERT_EQ(r.status, TrajectoryResult::Status::time_limit) << r.message;
  const auto* bo = find(r, TrajectoryEvent::Kind::burnout);
  ASSERT_NE(bo, nullptr);
  const double impulse = 0.5 * (20000 + 30000) * 2 + 0.5 * (30000 + 25000) * 8 + 0.5 * (25000 + 5000) * 2;
  const double m1 = 1000.0 - impulse / (g0 * 220.0);
  EXPECT_NEAR(bo->at.stack.mass_kg, m1, 1e-9 * m1);
  const double dv = g0 * 220.0 * std::log(1000.0 / m1);
  EXPECT_NEAR(bo->at.velocity_m_s, dv, 1e-7 * dv);
  // No gravity: the flight path is a straight line at the launch elevation.
  EXPECT_NEAR(r.samples.back().flight_path_rad, spec.launch_elevation_rad, 1e-9);
}

TEST(Trajectory, TwoStageBurnoutSpeedIsTheSumOfRocketEquations) {
  TrajectorySpec spec = tight();
  spec.vacuum = true;
  spec.gravity = TrajectorySpec::Gravity::none;
  spec.max_time_s = 60.0;
  // Booster (dropped at 3 s) and sustainer (ignites at 3.5 s; coasts in between).
  Stage boost = stage("boost", 0.0, {0.0, 2.5}, {80000.0, 80000.0}, 300.0, 100.0, 7.5, 7.6);
  boost.separation_s = 3.0;
  Stage sust = stage("sustainer", 3.5, {0.0, 50.0}, {18000.0, 18000.0}, 700.0, 200.0, 3.0, 2.5);
  spec.stages = {boost, sust};
  const TrajectoryResult r = generate_trajectory(spec, drag_free_vehicle());
  const auto* bo = find(r, TrajectoryEvent::Kind::burnout, "sustainer");
  ASSERT_NE(bo, nullptr) << r.message;
  // Mass flow follows the thrust; each burn gives V_e ln(m0/m1) with V_e = I / m_p.
  const double ve1 = 80000.0 * 2.5 / 200.0, ve2 = 18000.0 * 50.0 / 500.0;
  const double dv = ve1 * std::log(1000.0 / 800.0) + ve2 * std::log(700.0 / 200.0);
  EXPECT_NEAR(bo->at.velocity_m_s, dv, 1e-7 * dv);
  const auto* sep = find(r, TrajectoryEvent::Kind::separation, "boost");
  ASSERT_NE(sep, nullptr);
  EXPECT_NEAR(sep->at.stack.mass_kg, 700.0, 1e-9);  // just after the drop: the sustainer alone
}

TEST(Trajectory, VacuumConstantGravityApogeeIsTheBallisticFormula) {
  TrajectorySpec spec = tight();
  spec.vacuum = true;
  spec.gravity = TrajectorySpec::Gravity::constant;
  spec.flat_earth = true;
  spec.launch_elevation_rad = units::deg_to_rad(80.0);
  spec.rail_length_m = 20.0;
  spec.launch_altitude_m = 1200.0;
  spec.stages = {stage("motor", 0.0, {0.0, 20.0}, {30000.0, 30000.0}, 1000.0, 400.0, 4.0, 4.5)};
  const TrajectoryResult r = generate_trajectory(spec, drag_free_vehicle());
  ASSERT_EQ(r.status, TrajectoryResult::Status::completed) << r.message;
  const auto* bo = find(r, TrajectoryEvent::Kind::burnout);
  const auto* ap = find(r, TrajectoryEvent::Kind::apogee);
  ASSERT_TRUE(bo && ap);
  const double vz = bo->at.velocity_m_s * std::sin(bo->at.flight_path_rad);
  const double vx = bo->at.velocity_m_s * std::cos(bo->at.flight_path_rad);
  EXPECT_NEAR(ap->at.altitude_m, bo->at.altitude_m + vz * vz / (2 * g0), 1e-6 * ap->at.altitude_m);
  EXPECT_NEAR(ap->at.time_s, bo->at.time_s + vz / g0, 1e-6);
  EXPECT_NEAR(ap->at.velocity_m_s, vx, 1e-6 * vx);
  EXPECT_NEAR(ap->at.downrange_m, bo->at.downrange_m + vx * vz / g0, 1e-6 * ap->at.downrange_m);
  // The rail holds the elevation until the path length reaches the rail length.
  const auto* rail = find(r, TrajectoryEvent::Kind::rail_exit);
  ASSERT_NE(rail, nullptr);
  EXPECT_NEAR((rail->at.altitude_m - 1200.0) / std::sin(spec.launch_elevation_rad), 20.0, 1e-6);
  EXPECT_NEAR(rail->at.flight_path_rad, spec.launch_elevation_rad, 1e-12);
  // Along the rail from rest, constant thrust and mass flow (k = mdot / m0, ve = T / mdot):
  // V = -ve ln(1 - k t) - g t sin(elev), so the path length is
  // s(t) = ve [(1 - k t) ln(1 - k t) + k t] / k - g t^2 sin(elev) / 2. Solve s = 20 m.
  const double mdot = 600.0 / 20.0, ve = 30000.0 / mdot, k = mdot / 1000.0;
  const double gs = g0 * std::sin(spec.launch_elevation_rad);
  auto path = [&](double tt) { return ve * ((1 - k * tt) * std::log(1 - k * tt) + k * tt) / k - 0.5 * gs * tt * tt; };
  double lo = 0, hi = 10;
  for (int i = 0; i < 200; ++i) (path(0.5 * (lo + hi)) < 20.0 ? lo : hi) = 0.5 * (lo + hi);
  EXPECT_NEAR(rail->at.time_s, lo, 1e-7);
}

TEST(Trajectory, SphericalVacuumCoastConservesEnergyAndAngularMomentum) {
  TrajectorySpec spec = tight();
  spec.vacuum = true;  // inverse-square gravity, spherical Earth (the defaults)
  spec.launch_elevation_rad = units::deg_to_rad(70.0);
  spec.end = TrajectorySpec::End::impact;
  spec.stages = {stage("motor", 0.0, {0.0, 30.0}, {60000.0, 60000.0}, 1000.0, 250.0, 4.0, 4.5)};
  const TrajectoryResult r = generate_trajectory(spec, drag_free_vehicle());
  ASSERT_EQ(r.status, TrajectoryResult::Status::completed) << r.message;
  const auto* bo = find(r, TrajectoryEvent::Kind::burnout);
  const auto* im = find(r, TrajectoryEvent::Kind::impact);
  ASSERT_TRUE(bo && im);
  const double mu = g0 * units::kEarthRadius * units::kEarthRadius;
  auto energy = [&](const TrajectorySample& s) {
    return 0.5 * s.velocity_m_s * s.velocity_m_s - mu / (units::kEarthRadius + s.altitude_m);
  };
  auto momentum = [&](const TrajectorySample& s) {
    return (units::kEarthRadius + s.altitude_m) * s.velocity_m_s * std::cos(s.flight_path_rad);
  };
  for (const auto& s : r.samples) {
    if (s.time_s <= bo->at.time_s) continue;
    EXPECT_NEAR(energy(s), energy(bo->at), 1e-7 * std::abs(energy(bo->at)));
    EXPECT_NEAR(momentum(s), momentum(bo->at), 1e-7 * momentum(bo->at));
  }
  // Impact at the launch altitude, descending at the burnout flight-path angle mirrored
  // (the orbit is symmetric about apogee, and the burnout altitude is above launch).
  EXPECT_NEAR(im->at.altitude_m, 0.0, 1e-3);
  EXPECT_LT(im->at.flight_path_rad, -bo->at.flight_path_rad);
}

TEST(Stages, MassPropertiesAreContinuousAcrossBurnsAndJumpOnlyAtSeparation) {
  Stage boost = stage("boost", 0.0, {0.0, 0.5, 2.5}, {60000.0, 80000.0, 70000.0}, 300.0, 100.0, 7.5, 7.6);
  boost.separation_s = 3.0;
  Stage sust = stage("sustainer", 2.5, {0.0, 50.0}, {18000.0, 16000.0}, 700.0, 200.0, 3.0, 2.5);
  const StageModel m({boost, sust});
  // Burnout of the boost and ignition of the sustainer at 2.5 s: thrust jumps, mass does not.
  for (double t : {0.5, 2.5, 52.5}) {
    const auto l = m.at(t, false), r = m.at(t, true);
    EXPECT_NEAR(l.mass_kg, r.mass_kg, 1e-9) << t;
    EXPECT_NEAR(l.pitch_inertia_kg_m2, r.pitch_inertia_kg_m2, 1e-9) << t;
    EXPECT_NEAR(l.roll_inertia_kg_m2, r.roll_inertia_kg_m2, 1e-12) << t;
    EXPECT_NEAR(l.x_cg_m, r.x_cg_m, 1e-12) << t;
  }
  // Within a burn, successive samples differ by at most max(mdot) dt (no hidden jumps),
  // and the mass lost equals the integrated mass flow (a second method).
  const double dt = 1e-3;
  double lost = 0;
  for (double t = 0; t < 60.0; t += dt) {
    if (std::abs(t - 3.0) < 2 * dt) continue;  // separation
    const auto a = m.at(t), b = m.at(t + dt);
    EXPECT_LE(std::abs(a.mass_kg - b.mass_kg), 1.01 * dt * std::max(a.mass_flow_kg_s, b.mass_flow_kg_s) + 1e-12) << t;
    lost += 0.5 * (a.mass_flow_kg_s + b.mass_flow_kg_s) * dt;
  }
  EXPECT_NEAR(lost, 200.0 + 500.0, 0.05);
  // Separation: the jump is the dropped stage's burnt-out mass, and the stack c.g. and
  // inertia jump to the sustainer's own (parallel-axis theorem undone).
  const auto before = m.at(3.0, false), after = m.at(3.0, true);
  EXPECT_NEAR(before.mass_kg - after.mass_kg, 100.0, 1e-9);
  const double f = 0.5 / 50.0 * (18000.0 + 0.5 * (16000.0 - 18000.0) * 0.5 / 50.0) * 50.0 / (0.5 * (18000.0 + 16000.0) * 50.0);
  EXPECT_NEAR(after.x_cg_m, 3.0 + f * (2.5 - 3.0), 1e-9);
  EXPECT_NEAR(after.pitch_inertia_kg_m2, 400.0 + f * (300.0 - 400.0), 1e-6);
  const double x_stack = (before.mass_kg - 100.0) * after.x_cg_m / before.mass_kg + 100.0 * 7.6 / before.mass_kg;
  EXPECT_NEAR(before.x_cg_m, x_stack, 1e-9);
  const double i_stack = after.pitch_inertia_kg_m2 + after.mass_kg * std::pow(after.x_cg_m - x_stack, 2) + 300.0 +
                         100.0 * std::pow(7.6 - x_stack, 2);
  EXPECT_NEAR(before.pitch_inertia_kg_m2, i_stack, 1e-6);
}

TEST(Trajectory, CaseTablesRepresentTheStackAndItsJumps) {
  TrajectorySpec spec;
  Stage boost = stage("boost", 0.0, {0.0, 2.5}, {80000.0, 80000.0}, 300.0, 100.0, 7.5, 7.6);
  boost.separation_s = 2.5;
  Stage sust = stage("sustainer", 2.5, {0.0, 50.0}, {18000.0, 18000.0}, 700.0, 200.0, 3.0, 2.5);
  spec.stages = {boost, sust};
  Vehicle v = drag_free_vehicle();
  v.aero.mach = {0.0, 1.0, 3.0};
  v.aero.c_a = {0.4, 0.7, 0.3};
  const TrajectoryResult r = generate_trajectory(spec, v);
  ASSERT_EQ(r.status, TrajectoryResult::Status::completed) << r.message;
  const MassProperties mp = case_mass(spec, r);
  EXPECT_TRUE(check_abscissa(mp.time_s).empty());
  const Table1D mass(mp.time_s, mp.mass_kg);
  EXPECT_NEAR(mass(2.5), 800.0, 1e-6);                 // before the drop
  EXPECT_NEAR(mass(2.5 + kJumpWidth_s), 700.0, 1e-6);  // after it
  const StageModel m(spec.stages);
  EXPECT_NEAR(mass(20.0), m.at(20.0).mass_kg, 1e-9);   // on the output grid
  const Trajectory tr = case_trajectory(r);
  EXPECT_TRUE(validate(tr).empty());
  EXPECT_GT(tr.time_s.front(), 0.0);  // starts at rail exit
  EXPECT_NEAR(tr.time_s.front(), find(r, TrajectoryEvent::Kind::rail_exit)->at.time_s, 1e-12);
  // Drag: apogee is below the vacuum apogee of the same vehicle.
  TrajectorySpec vac = spec;
  vac.vacuum = true;
  const TrajectoryResult rv = generate_trajectory(vac, v);
  EXPECT_LT(find(r, TrajectoryEvent::Kind::apogee)->at.altitude_m, find(rv, TrajectoryEvent::Kind::apogee)->at.altitude_m);
}

TEST(Trajectory, OutputSatisfiesTheStatedEquationsWithDragAndAtmosphere) {
  // Central differences of the sampled flight against the right-hand side written in
  // core/trajectory.hpp, evaluated independently from the sample's own fields and US76.
  TrajectorySpec spec = tight();
  spec.launch_elevation_rad = units::deg_to_rad(80.0);
  spec.output_interval_s = 0.01;
  spec.max_time_s = 60.0;
  spec.stages = {stage("motor", 0.0, {0.0, 5.0, 30.0}, {40000.0, 30000.0, 20000.0}, 1200.0, 400.0, 4.0, 4.5)};
  Vehicle v = drag_free_vehicle();
  v.aero.mach = {0.0, 0.9, 1.2, 3.0, 6.0};
  v.aero.c_a = {0.4, 0.45, 0.8, 0.45, 0.3};
  const TrajectoryResult r = generate_trajectory(spec, v);
  const double r0 = units::kEarthRadius, h = spec.output_interval_s;
  int checked = 0;
  for (std::size_t i = 1; i + 1 < r.samples.size(); ++i) {
    const auto &a = r.samples[i - 1], &s = r.samples[i], &b = r.samples[i + 1];
    if (s.time_s < 2.0 || std::abs(s.time_s - 5.0) < 0.05 || std::abs(s.time_s - 30.0) < 0.05) continue;
    if (std::abs(b.time_s - a.time_s - 2 * h) > 1e-9) continue;  // an event sample in between
    const AtmosphereState atm = us76(s.altitude_m);
    const double mach = s.velocity_m_s / atm.speed_of_sound_m_s;
    const double ca = Table1D(v.aero.mach, v.aero.c_a)(mach);
    const double drag = 0.5 * atm.density_kg_m3 * s.velocity_m_s * s.velocity_m_s * v.reference_area() * ca;
    const double g = g0 * std::pow(r0 / (r0 + s.altitude_m), 2);
    const double dv = (s.stack.thrust_n - drag) / s.stack.mass_kg - g * std::sin(s.flight_path_rad);
    const double dgam = -(g / s.velocity_m_s - s.velocity_m_s / (r0 + s.altitude_m)) * std::cos(s.flight_path_rad);
    const double dh = s.velocity_m_s * std::sin(s.flight_path_rad);
    EXPECT_NEAR((b.velocity_m_s - a.velocity_m_s) / (2 * h), dv, 1e-4 * (std::abs(dv) + 1)) << s.time_s;
    EXPECT_NEAR((b.flight_path_rad - a.flight_path_rad) / (2 * h), dgam, 1e-4 * (std::abs(dgam) + 1e-3)) << s.time_s;
    EXPECT_NEAR((b.altitude_m - a.altitude_m) / (2 * h), dh, 1e-4 * std::abs(dh)) << s.time_s;
    EXPECT_NEAR(s.drag_n, drag, 1e-9 * drag);
    ++checked;
  }
  EXPECT_GT(checked, 5000);
}

TEST(Trajectory, ThrustBelowWeightNeverLeavesTheRail) {
  TrajectorySpec spec;
  spec.stages = {stage("weak", 0.0, {0.0, 5.0}, {5000.0, 5000.0}, 1000.0, 900.0, 4.0, 4.0)};
  const TrajectoryResult r = generate_trajectory(spec, drag_free_vehicle());
  EXPECT_EQ(r.status, TrajectoryResult::Status::no_liftoff);
  EXPECT_EQ(r.samples.back().velocity_m_s, 0.0);
}

// Issue 14: a fine output grid over a flight with stage events used to step the grid time
// by repeated addition, and a grid time a little below a restart (an event) fell outside the
// step CVODE could interpolate: "CVodeGetDky outside the last step". Every grid time
// k * interval is sampled once, and the samples strictly increase.
TEST(Trajectory, AFineOutputGridAcrossStageEventsIsSampledExactly) {
  TrajectorySpec spec;
  spec.launch_elevation_rad = units::deg_to_rad(87.0);
  spec.rail_length_m = 43.0;
  spec.output_interval_s = 0.001;
  spec.max_time_s = 20.0;
  Stage boost = stage("boost", 0.0, {0.0, 2.5}, {80000.0, 80000.0}, 1400.0, 1200.0, 6.0, 6.0);
  boost.separation_s = 2.5;
  spec.stages = {boost, stage("sustainer", 2.5, {0.0, 52.0}, {18000.0, 18000.0}, 900.0, 400.0, 4.0, 4.5)};
  Vehicle v = drag_free_vehicle();
  v.aero.mach = {0.0, 1.2, 3.0};
  v.aero.c_a = {0.4, 0.8, 0.45};
  const TrajectoryResult r = generate_trajectory(spec, v);
  ASSERT_EQ(r.status, TrajectoryResult::Status::time_limit) << r.message;
  long grid = 0;
  for (std::size_t i = 1; i < r.samples.size(); ++i) {
    ASSERT_GT(r.samples[i].time_s, r.samples[i - 1].time_s) << i;
    const double k = std::round(r.samples[i].time_s / spec.output_interval_s);
    if (std::abs(r.samples[i].time_s - k * spec.output_interval_s) < 1e-12 * (1 + r.samples[i].time_s)) ++grid;
  }
  EXPECT_EQ(grid, 20000);  // 0.001 to 20.000 (t = 0 is the first sample)
  ASSERT_NE(find(r, TrajectoryEvent::Kind::rail_exit), nullptr);
}

TEST(Trajectory, MaxStepsBoundsTheWholeFlightAcrossItsSegments) {
  TrajectorySpec spec;
  spec.max_time_s = 100.0;
  spec.stages = {stage("boost", 0.0, {0.0, 2.5}, {80000.0, 80000.0}, 1400.0, 1200.0, 6.0, 6.0),
                 stage("sustainer", 2.5, {0.0, 10.0}, {18000.0, 18000.0}, 900.0, 400.0, 4.0, 4.5)};
  const TrajectoryResult whole = generate_trajectory(spec, drag_free_vehicle());
  ASSERT_EQ(whole.status, TrajectoryResult::Status::completed) << whole.message;  // apogee
  // The flight is integrated in segments (rail, boost, sustainer, coast), each a restart of
  // CVODE: the steps are counted over all of them, and the cap applies to the sum.
  spec.integrator.max_steps = whole.steps;
  EXPECT_EQ(generate_trajectory(spec, drag_free_vehicle()).status, TrajectoryResult::Status::completed);
  spec.integrator.max_steps = whole.steps - 1;
  const TrajectoryResult capped = generate_trajectory(spec, drag_free_vehicle());
  EXPECT_EQ(capped.status, TrajectoryResult::Status::integrator_failed);
  EXPECT_NE(capped.message.find("max_steps"), std::string::npos) << capped.message;
  EXPECT_EQ(capped.steps, whole.steps);
}

TEST(Trajectory, ACancelledGenerationStopsWithinAStep) {
  TrajectorySpec spec;
  spec.stages = {stage("motor", 0.0, {0.0, 30.0}, {40000.0, 40000.0}, 1200.0, 400.0, 4.0, 4.5)};
  std::atomic<bool> cancel{true};
  spec.cancel = &cancel;
  const TrajectoryResult r = generate_trajectory(spec, drag_free_vehicle());
  EXPECT_EQ(r.status, TrajectoryResult::Status::cancelled);
  EXPECT_EQ(r.steps, 0);
  EXPECT_NE(r.message.find("cancelled"), std::string::npos);
  // Set from another thread while a flight of 2e7 steps runs (no gravity, so no impact: 20000
  // s at steps of at most 1 ms, a 1e-12 tolerance and a step cap of 1e8 take minutes; with
  // gravity the flight impacted early enough to finish inside the 200 ms now and then: 1 run
  // in 5 on 2026-12-18): the generation stops mid-flight with status cancelled (the flag is
  // read every step, as the preset flag above shows with no step taken).
  TrajectorySpec longer = spec;
  std::atomic<bool> flag{false};
  longer.cancel = &flag;
  longer.gravity = TrajectorySpec::Gravity::none;
  longer.end = TrajectorySpec::End::impact;
  longer.max_time_s = 20000.0;
  longer.output_interval_s = 1.0;
  longer.integrator.rtol = 1e-12;
  longer.integrator.atol = 1e-12;
  longer.integrator.max_steps = 100000000;
  longer.integrator.max_step_s = 1e-3;
  std::thread setter([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    flag = true;
  });
  const TrajectoryResult c = generate_trajectory(longer, drag_free_vehicle());
  setter.join();
  EXPECT_EQ(c.status, TrajectoryResult::Status::cancelled) << c.message;
  EXPECT_GT(c.steps, 0);
}

TEST(Stages, ValidationNamesTheOffendingField) {
  Stage bad = stage("s", 0.0, {0.0, 2.0}, {1000.0, -5.0}, 10.0, 5.0, 1.0, 1.0);
  auto issues = validate(std::vector<Stage>{bad}, "/p");
  ASSERT_FALSE(issues.empty());
  EXPECT_EQ(issues.front().pointer, "/p/0/thrust/thrust_n/1");
  Stage no_burn = stage("s", 0.0, {0.0}, {1000.0}, 10.0, 5.0, 1.0, 1.0);
  issues = validate(std::vector<Stage>{no_burn}, "/p");
  ASSERT_FALSE(issues.empty());
  EXPECT_EQ(issues.front().pointer, "/p/0/thrust/time_s");
  Stage isp = stage("s", 0.0, {0.0, 2.0}, {1000.0, 1000.0}, 10.0, 5.0, 1.0, 1.0);
  isp.specific_impulse_s = 200.0;  // implies 1.02 kg, not the 5 kg of loaded - burnt_out
  issues = validate(std::vector<Stage>{isp}, "/p");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues.front().pointer, "/p/0/specific_impulse_s");
  Stage sep = stage("s", 0.0, {0.0, 2.0}, {1000.0, 1000.0}, 10.0, 5.0, 1.0, 1.0);
  sep.separation_s = 1.0;  // before burnout; and then no stage remains
  issues = validate(std::vector<Stage>{sep}, "/p");
  ASSERT_EQ(issues.size(), 2u);
  EXPECT_EQ(issues[0].pointer, "/p/0/separation_s");
  EXPECT_EQ(issues[1].pointer, "/p");
}

}  // namespace
}  // namespace rollres::core
