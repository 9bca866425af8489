// Issue 14, found by the mutation corpus (tests/server/mutation_test.cpp): magnitudes that
// describe no vehicle are 422s that name the field, the value and the rule
// (api/physical_limits.hpp), and a motion run whose step size collapses stops on its step
// budget, with a status, after a bounded number of steps (core/motion.cpp, beyond_budget).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "api/dispatch.hpp"
#include "tests/support/facade_calls.hpp"
#include "tests/server/wire_case.hpp"
#include "tests/support/wire_case.hpp"

namespace rollres::testing {
namespace {

using json = nlohmann::json;

const double k2to53 = 9007199254740993.0;  // 2^53 + 1 as written; a double reads 2^53

json flex_case() {
  json c = minimal_wire_case();
  c["vehicle"]["structure"] = json::parse(R"({
    "blocks": [{"mass_kg": 100, "x_m": 1, "roll_inertia_kg_m2": 1}, {"mass_kg": 100, "x_m": 3},
               {"mass_kg": 100, "x_m": 5}, {"mass_kg": 100, "x_m": 7, "roll_inertia_kg_m2": 1}],
    "segments": [{"x_start_m": 0, "x_end_m": 8, "ei_y_n_m2": 5e6, "gj_n_m2": 4e6}],
    "joints": [{"name": "a", "x_m": 4.0, "k_y_n_m_rad": 2e6, "slop_deg": 0.02}]})");
  c["options"] = {{"time_s", 50}};
  return c;
}

// The 422's error at `pointer` (its detail), or "" when it names no such field.
std::string detail_at(const json& problem, const std::string& pointer) {
  for (const auto& e : problem.value("errors", json::array()))
    if (e.value("pointer", "") == pointer) return e.value("detail", "");
  return "";
}

// Each value at `pointer` of `base` is refused by `analysis` with a 422 that names the field,
// the value and the rule (the rule's sentence contains `rule_word`).
void expect_refused(const std::string& analysis, const json& base, const std::string& pointer,
                    std::initializer_list<double> values, const std::string& rule_word) {
  for (const double v : values) {
    json c = base;
    c[json::json_pointer(pointer)] = v;
    const json p = run_json(analysis, c, 422);
    const std::string d = detail_at(p, pointer);
    EXPECT_FALSE(d.empty()) << analysis << " " << pointer << " = " << v << ": " << p.dump().substr(0, 600);
    const std::string value = v == k2to53 ? "9.007199255e+15" : (v < 0 ? "-" : "") + std::string(std::fabs(v) > 1 ? "1e+308" : "1e-308");
    EXPECT_NE(d.find(", is " + value + ": "), std::string::npos) << d;
    EXPECT_NE(d.find(rule_word), std::string::npos) << d;
  }
}

// Mutation corpus: flex with segments[0].gj_n_m2 = 1e308 or 1e-308 was a 500 (the twist
// modes' eigen-solve threw past the analysis: K infinite, or K + sigma J singular).
TEST(PhysicalLimits, StiffnessesOutsideAnyStructureAreRefusedWithThePointerValueAndRule) {
  run_json("flex", flex_case(), 200);
  for (const char* p : {"/vehicle/structure/segments/0/gj_n_m2", "/vehicle/structure/segments/0/ei_y_n_m2",
                        "/vehicle/structure/joints/0/k_y_n_m_rad"})
    expect_refused("flex", flex_case(), p, {1e308, 1e-308, k2to53}, "describes no structure");
  // The fins' torque box reads the same rule.
  const json fins = with_fin_structure(minimal_wire_case());
  run_json("fins/stiffness", fins, 200);
  expect_refused("fins/stiffness", fins, "/vehicle/fin_structure/torque_box/gj_root_n_m2", {1e308, 1e-308},
                 "describes no structure");
  // The edges are inside: a stiff joint and a soft one still give finite modes.
  json edge = flex_case();
  edge["vehicle"]["structure"]["segments"][0]["gj_n_m2"] = 1.0;
  const json r = run_json("flex", edge, 200);
  EXPECT_FALSE(r.at("modes").at("twist").empty());
  for (const auto& m : r.at("modes").at("twist")) EXPECT_GT(m.at("omega_rad_s").get<double>(), 0.0);
}

// Mutation corpus: motion with trajectory.qbar_pa[1] = 2^53 ran for minutes (a pitch
// frequency of 1e4 rad/s and more over a 2000 s window), and checks with vehicle.aero.c_lp[0]
// = 2^53 likewise (a roll damping rate of 1e12 /s on an explicit method).
TEST(PhysicalLimits, DynamicPressureAndAeroCoefficientsBeyondAnyFlightAreRefused) {
  const json base = minimal_case();  // the trajectory in the qbar/Mach form
  expect_refused("motion", base, "/trajectory/qbar_pa/1", {1e308, k2to53}, "dynamic pressure");
  for (const char* p : {"/vehicle/aero/c_lp/0", "/vehicle/aero/c_mq/1", "/vehicle/aero/c_n_alpha_per_rad/0",
                        "/vehicle/aero/c_l_delta_per_rad/0", "/vehicle/aero/c_a/1"})
    expect_refused("motion", base, p, {1e308, k2to53}, "aerodynamic coefficient");
  json checks = base;
  checks["criteria"] = {{{"kind", "max_alpha_t"}, {"max_alpha_t_deg", 5.0}}};
  run_json("checks", checks, 200);
  expect_refused("checks", checks, "/vehicle/aero/c_lp/0", {k2to53, -1e308}, "aerodynamic coefficient");
  // A nonlinear table's values are coefficients too.
  json nl = base;
  nl["vehicle"]["nonlinear"] = {{"c_li", {{"angle_deg", {0, 10}}, {"mach", {0.5, 3}}, {"values", {{0, 0}, {0, k2to53}}}}}};
  EXPECT_FALSE(detail_at(run_json("motion", nl, 422), "/vehicle/nonlinear/c_li/values/1/1").empty());
}

// Mutation corpus: lengths, stations and thrusts of no rocket were 200s with status non_finite
// (x_cp_m = 1e308: an infinite moment arm; a fin span of 1e-308 m: non-finite derivatives; a
// thrust of 1e308 N: an infinite mass flow); they are 422s naming the field, value and rule.
TEST(PhysicalLimits, LengthsStationsAndThrustsOfNoRocketAreRefusedNotComputedIntoNonFinite) {
  expect_refused("motion", minimal_case(), "/vehicle/aero/x_cp_m/0", {1e308, -1e308}, "lies on no sounding rocket");
  expect_refused("flex", flex_case(), "/vehicle/mass/x_cg_m/1", {1e308}, "lies on no sounding rocket");
  const json fins = with_fin_structure(minimal_wire_case());
  for (const char* p : {"/vehicle/fin_structure/span_m", "/vehicle/fin_structure/root_chord_m",
                        "/vehicle/fin_structure/torque_box/root_depth_m", "/vehicle/fin_structure/torque_box/tip_width_m"})
    expect_refused("fins/stiffness", fins, p, {1e308, 1e-308}, "describes no rocket part");
  expect_refused("fins/stiffness", fins, "/vehicle/fin_structure/tip_chord_m", {1e308}, "describes no rocket part");
  const json traj = generated_trajectory_wire_case();
  run_json("trajectory", traj, 200);
  expect_refused("trajectory", traj, "/trajectory/generate/stages/0/thrust_n", {1e308}, "thrust above 1e8 N");
  expect_refused("trajectory", traj, "/trajectory/generate/stages/0/loaded/x_cg_m", {1e308}, "lies on no sounding rocket");
  const json aero = aero_estimate_wire_body();
  run_json("aero/estimate", aero, 200);
  for (const char* p : {"/geometry/fins/0/span_m", "/geometry/fins/0/root_chord_m", "/geometry/nose/length_m"})
    expect_refused("aero/estimate", aero, p, {1e308, 1e-308}, "describes no rocket part");
  expect_refused("aero/estimate", aero, "/geometry/fins/0/root_le_x_m", {1e308}, "lies on no sounding rocket");
  // The reference diameter reads one rule wherever it is given (the case's and the geometry's).
  expect_refused("aero/estimate", aero, "/geometry/reference_diameter_m", {1e308, 1e-308}, "reference diameter");
  expect_refused("motion", minimal_case(), "/vehicle/reference_diameter_m", {1e308, 1e-308}, "reference diameter");
  // The edge is inside: a 10 um fin span still gives finite estimates.
  json edge = aero;
  edge["geometry"]["fins"][0]["span_m"] = 1e-5;
  const json r = run_json("aero/estimate", edge, 200);
  EXPECT_NE(r.value("status", ""), "non_finite") << r.dump().substr(0, 400);
}

// Within the limits, magnitudes can still combine into a step size that collapses: here a
// roll damping rate of 1e6 /s (C_lp = -1e5 at 1e7 Pa) on the explicit Adams method, which
// would need some 1e9 steps. The run stops on its step budget's projection after a bounded
// count of steps (at 1% of max_steps, doubling; the count is what is asserted, not the time),
// with status integrator_failed, a sentence that says why, and finite numbers.
TEST(StepBudget, AMotionRunWhoseStepSizeCollapsesStopsEarlyWithAStatus) {
  json c = minimal_case();
  c["trajectory"]["qbar_pa"] = {1e7, 1e7};
  c["vehicle"]["aero"]["c_lp"] = {-1e5, -1e5};
  for (const long max_steps : {5'000'000L, 200'000L}) {
    c["options"]["integrator"] = {{"max_steps", max_steps}};
    const json r = run_json("motion", c, 200);
    EXPECT_EQ(r.at("status"), "integrator_failed") << r.dump().substr(0, 600);
    const long steps = r.at("integrator").at("steps");
    EXPECT_GE(steps, max_steps / 100);
    EXPECT_LE(steps, max_steps / 100 + 10);  // the first look stops it
    EXPECT_NE(r.at("message").get<std::string>().find("the step size collapsed"), std::string::npos) << r.at("message");
  }
  // The same case with the implicit method it suggests completes (a shorter window: the
  // pitch motion at 1e7 Pa still takes many steps).
  c["options"] = {{"t_end_s", 20.0}, {"integrator", {{"method", "bdf"}}}};
  const json bdf = run_json("motion", c, 200);
  EXPECT_EQ(bdf.at("status"), "completed") << bdf.at("message");
}

// The projection leaves an ordinary run alone: the minimal case's steps are well under
// max_steps / 100, and a budget set just above its need still lets it complete (every look
// finds the pace within the margin).
TEST(StepBudget, AnOrdinaryRunIsNotStoppedByTheProjection) {
  json c = minimal_case();
  const json r = run_json("motion", c, 200);
  ASSERT_EQ(r.at("status"), "completed");
  const long steps = r.at("integrator").at("steps");
  c["options"]["integrator"] = {{"max_steps", steps + 10}};
  const json tight = run_json("motion", c, 200);
  EXPECT_EQ(tight.at("status"), "completed") << tight.at("message");
  EXPECT_EQ(tight.at("integrator").at("steps"), steps);
}

}  // namespace
}  // namespace rollres::testing
