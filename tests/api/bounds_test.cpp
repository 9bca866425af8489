// Issue 14, found by the mutation corpus (tests/server/mutation_test.cpp): magnitudes that
// describe no vehicle are 422s that name the field, the value and the rule
// (api/physical_limits.hpp), and a motion run whose step size collapses stops on its step
// budget, with a status, after a bounded number of steps (core/motion.cpp, beyond_budget).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "api/dispatch.hpp"
#include "api/physical_limits.hpp"
#include "api/units_us.hpp"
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
  expect_refused("trajectory", traj, "/trajectory/generate/stages/0/thrust_n", {1e308}, "thrust above this");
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

// The numbers of a bound's sentence: {limit, value} of "must be <= LIMIT, is VALUE: rule".
std::pair<double, double> bound_figures(const std::string& detail) {
  const std::size_t must = detail.find("must be "), is = detail.find(", is ");
  if (must == std::string::npos || is == std::string::npos) return {NAN, NAN};
  const char* limit = detail.c_str() + detail.find(' ', must + 8) + 1;
  return {std::strtod(limit, nullptr), std::strtod(detail.c_str() + is + 5, nullptr)};
}

void expect_figures(const json& problem, const std::string& pointer, double limit, double value) {
  const std::string d = detail_at(problem, pointer);
  const auto [l, v] = bound_figures(d);
  EXPECT_NEAR(l, limit, 1e-9 * std::fabs(limit)) << pointer << ": " << d;
  EXPECT_NEAR(v, value, 1e-9 * std::fabs(value)) << pointer << ": " << d;
  EXPECT_EQ(d.find("SI"), std::string::npos) << d;
}

// A US case's 422 states the value and the bound in the unit the client wrote (the field's
// name says which), converted once at the boundary: qbar_psf, x_cp_in and gj_lbf_in2 past
// their bounds, the expected figures from the NIST definitions (1 in = 0.0254 m, 1 ft =
// 12 in, 1 lbf = 0.45359237 kg x 9.80665 m/s^2) and the SI bounds of api/physical_limits.hpp.
TEST(PhysicalLimits, AUsCaseIsToldTheValueAndTheBoundInItsOwnUnits) {
  const double in = 0.0254, ft = 12 * in, lbf = 0.45359237 * 9.80665;
  json us = minimal_case();
  api::units::result_to_us(us);
  us["units"] = "us";
  run_json("motion", us, 200);
  us["trajectory"]["qbar_psf"][1] = 1e9;
  us["vehicle"]["aero"]["x_cp_in"][0] = 5e4;
  const json p = run_json("motion", us, 422);
  expect_figures(p, "/trajectory/qbar_psf/1", 1e7 / (lbf / (ft * ft)), 1e9);
  expect_figures(p, "/vehicle/aero/x_cp_in/0", 1e3 / in, 5e4);
  EXPECT_NE(p.at("detail").get<std::string>().find(detail_at(p, p.at("errors")[0].at("pointer"))), std::string::npos)
      << "the summary restates the first error as listed: " << p.dump().substr(0, 600);
  // The same bound in an SI case is stated in SI.
  json si = minimal_case();
  si["trajectory"]["qbar_pa"][1] = 1e9;
  expect_figures(run_json("motion", si, 422), "/trajectory/qbar_pa/1", 1e7, 1e9);
  // A structure's rigidity, lbf in^2.
  json flex = flex_case();
  api::units::result_to_us(flex);
  flex["units"] = "us";
  flex["vehicle"]["structure"]["segments"][0]["gj_lbf_in2"] = 1e20;
  expect_figures(run_json("flex", flex, 422), "/vehicle/structure/segments/0/gj_lbf_in2", 1e15 / (lbf * in * in), 1e20);
}

// Where each physical limit applies: a request of `analysis` (POST /v1/<analysis>) whose
// field at `pointer` the readers bound by `range`.
struct LimitAt {
  std::string analysis;
  json body;
  std::string pointer;
  api::Range range;
};

std::vector<LimitAt> limits_where_they_apply() {
  namespace ph = api::physical;
  const json motion = minimal_case(), flex = flex_case(), fins = with_fin_structure(minimal_wire_case());
  const json traj = generated_trajectory_wire_case(), aero = aero_estimate_wire_body();
  json nonlinear = minimal_case();
  nonlinear["vehicle"]["nonlinear"] = {{"c_li", {{"angle_deg", {0, 10}}, {"mach", {0.5, 3}}, {"values", {{0, 0}, {0, 1}}}}}};
  json cells = fins;
  cells["vehicle"]["fin_structure"]["cells"] = {{"cell_area_m2", {0.001}}, {"walls", {{{"length_m", 0.6}, {"thickness_m", 0.002}}}}};
  json propelled = minimal_wire_case();
  propelled["vehicle"]["propulsion"] = {{"time_s", {0, 100}}, {"thrust_n", {1000, 0}}, {"mass_flow_kg_s", {1, 0}}, {"nozzle_x_m", 5}};
  json table_thrust = traj;
  json& stage = table_thrust["trajectory"]["generate"]["stages"][0];
  stage.erase("thrust_n");
  stage.erase("burn_time_s");
  stage["thrust"] = {{"time_s", {0, 5}}, {"thrust_n", {20000, 20000}}};
  std::vector<LimitAt> out = {
      {"motion", motion, "/trajectory/qbar_pa/1", ph::dynamic_pressure_pa()},
      {"motion", motion, "/vehicle/reference_diameter_m", ph::reference_diameter_m()},
      {"motion", motion, "/vehicle/mass/x_cg_m/0", ph::station_m(0.0)},
      {"motion", motion, "/vehicle/aero/x_cp_m/1", ph::station_m(0.0)},
      {"motion", nonlinear, "/vehicle/nonlinear/c_li/values/1/1", ph::aero_coefficient()},
      {"motion", propelled, "/vehicle/propulsion/thrust_n/0", ph::thrust_n()},
      {"motion", propelled, "/vehicle/propulsion/nozzle_x_m", ph::station_m(0.0)},
      {"flex", flex, "/vehicle/structure/segments/0/ei_y_n_m2", ph::section_stiffness_n_m2()},
      {"flex", flex, "/vehicle/structure/segments/0/gj_n_m2", ph::section_stiffness_n_m2()},
      {"flex", flex, "/vehicle/structure/joints/0/k_y_n_m_rad", ph::joint_stiffness_n_m_rad()},
      {"fins/stiffness", fins, "/vehicle/fin_structure/span_m", ph::dimension_m()},
      {"fins/stiffness", fins, "/vehicle/fin_structure/tip_chord_m", ph::dimension_m(0.0)},
      {"fins/stiffness", fins, "/vehicle/fin_structure/sweep_m", ph::station_m()},
      {"fins/stiffness", fins, "/vehicle/fin_structure/torque_box/root_depth_m", ph::dimension_m()},
      {"fins/stiffness", fins, "/vehicle/fin_structure/torque_box/ei_root_n_m2", ph::section_stiffness_n_m2()},
      {"fins/stiffness", cells, "/vehicle/fin_structure/cells/walls/0/thickness_m", ph::dimension_m()},
      {"trajectory", traj, "/trajectory/generate/stages/0/thrust_n", ph::thrust_n(0.0, true)},
      {"trajectory", table_thrust, "/trajectory/generate/stages/0/thrust/thrust_n/1", ph::thrust_n()},
      {"trajectory", traj, "/trajectory/generate/stages/0/burnt_out/x_cg_m", ph::station_m(0.0)},
      {"trajectory", traj, "/trajectory/generate/stages/0/nozzle_x_m", ph::station_m(0.0)},
      {"aero/estimate", aero, "/geometry/reference_diameter_m", ph::reference_diameter_m()},
      {"aero/estimate", aero, "/geometry/nose/length_m", ph::dimension_m()},
      {"aero/estimate", aero, "/geometry/fins/0/root_chord_m", ph::dimension_m()},
      {"aero/estimate", aero, "/geometry/fins/0/root_le_x_m", ph::station_m(0.0)},
  };
  // C_N alpha: the coefficients' ceiling, and above 0 (core/case.cpp: a statically meaningful
  // normal-force slope).
  out.push_back({"motion", motion, "/vehicle/aero/c_n_alpha_per_rad/0", api::Range{core::Bound::above_to(0.0, 1e5)}});
  for (const char* c : {"c_a", "c_mq", "c_lp", "c_l_delta_per_rad"})
    out.push_back({"motion", motion, std::string("/vehicle/aero/") + c + "/0", ph::aero_coefficient()});
  return out;
}

// The /ui form description that the build reads out of openapi.yaml (ui/form_schema.mjs:
// every analysis's request schema with its $refs resolved), from the build tree.
json form_schema() {
  const auto path = std::filesystem::path(ROLLRES_BINARY).parent_path() / "generated" / "form_schema.json";
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  return json::parse(in, nullptr, false);
}

// The schema of the SI request field at `pointer` in that description, or null.
json schema_at(const json& form, const std::string& analysis, const std::string& pointer) {
  const json& request = form["requests"]["/v1/" + analysis][0];
  std::vector<std::string> keys;
  for (std::size_t at = 1; at <= pointer.size();) {
    const std::size_t next = std::min(pointer.find('/', at), pointer.size());
    keys.push_back(pointer.substr(at, next - at));
    at = next + 1;
  }
  if (!request.contains(keys.at(0))) return nullptr;
  json node = form["parts"][request[keys[0]].get<std::size_t>()];
  for (std::size_t i = 1; i < keys.size(); ++i) {
    if (node.value("type", "") == "oneOf") {
      json chosen;
      for (const json& alt : node["alternatives"])
        if (chosen.is_null() && alt.contains("properties") && alt["properties"].contains(keys[i])) chosen = alt;
      node = chosen;
    }
    if (node.value("type", "") == "array") node = node.value("items", json());
    else if (node.contains("properties") && node["properties"].contains(keys[i])) node = node["properties"][keys[i]];
    else return nullptr;
  }
  return node;
}

// openapi.yaml states each physical limit where the readers apply it (minimum or
// exclusiveMinimum, maximum: the US schemas are generated from these), and the readers apply
// it there: the bound itself passes the field, a value just beyond it is a 422 at its pointer.
// The nonlinear tables (2-D, which the form leaves to its JSON view) are checked through the
// readers only.
TEST(PhysicalLimits, OpenapiStatesTheLimitsTheReadersApply) {
  const json form = form_schema();
  for (const LimitAt& w : limits_where_they_apply()) {
    const std::string where = w.analysis + " " + w.pointer;
    if (w.pointer.find("/nonlinear/") == std::string::npos) {
      const json s = schema_at(form, w.analysis, w.pointer);
      ASSERT_TRUE(s.is_object()) << where << " is not in openapi.yaml's request schema";
      EXPECT_EQ(s.value("maximum", std::nan("")), w.range.bound.hi) << where << ": " << s.dump();
      EXPECT_EQ(s.value(w.range.bound.lo_open ? "exclusiveMinimum" : "minimum", std::nan("")), w.range.bound.lo) << where << ": " << s.dump();
    }
    const std::vector<std::pair<double, bool>> tries = {{w.range.bound.hi, false},
                                                        {w.range.bound.hi * (1 + 1e-9) + 1e-12, true},
                                                        {w.range.bound.lo, w.range.bound.lo_open},
                                                        {w.range.bound.lo - 1e-9 * std::fabs(w.range.bound.lo) - 1e-12, true}};
    for (const auto& [value, refused] : tries) {
      json c = w.body;
      c[json::json_pointer(w.pointer)] = value;
      std::string detail;
      try {
        api::plan(w.analysis, c.dump());
      } catch (const api::ApiError& e) {
        for (const auto& f : e.errors())
          if (f.pointer == w.pointer) detail = f.detail;
      }
      EXPECT_EQ(!detail.empty(), refused) << where << " = " << value << ": " << detail;
      if (refused) {
        EXPECT_NE(detail.find(w.range.rule ? w.range.rule : "must be"), std::string::npos) << detail;
      }
    }
  }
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
