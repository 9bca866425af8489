// POST /v1/resonance and /v1/cg-tolerance through the facade every entry point shares
// (api::run): results in API units agree with the core computed directly, options are
// echoed with their defaults, CSV has a row per time point, and bad options are 422s
// that point at the offending field.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "api/dispatch.hpp"
#include "core/cg_tolerance.hpp"
#include "core/linear_trim.hpp"
#include "core/units.hpp"
#include "tests/support/known_cases.hpp"
#include "tests/support/facade_calls.hpp"

namespace rollres::api {
namespace {

using json = nlohmann::json;
using rollres::testing::has_pointer;
using rollres::testing::run_json;

// tests/support/known_cases' constant-conditions vehicle with 0.5 deg of cant, on the wire.
json case_json() {
  return json::parse(R"({
    "vehicle": {
      "reference_diameter_m": 0.381,
      "fins": {"count": 4, "cant_deg": 0.5},
      "mass": {"time_s": [0, 2000], "mass_kg": [400, 400], "pitch_inertia_kg_m2": [1500, 1500],
               "roll_inertia_kg_m2": [15, 15], "x_cg_m": [4, 4]},
      "aero": {"mach": [0.5, 3.0], "c_n_alpha_per_rad": [10, 10], "x_cp_m": [4.5, 4.5], "c_a": [0.3, 0.3],
               "c_mq": [-200, -200], "c_lp": [-20, -20], "c_l_delta_per_rad": [5, 5], "c_npa": [0, 0]}
    },
    "asymmetries": {"c_m0": 0.002, "c_m0_angle_deg": 30},
    "trajectory": {"time_s": [0, 1000, 2000], "velocity_m_s": [500, 500, 500], "qbar_pa": [20000, 20000, 20000],
                   "mach": [1.5, 1.5, 1.5]}
  })");
}

core::Case core_case() {
  testing::ConstantConditions cc;
  cc.cant_deg = 0.5;
  core::Case cs = testing::constant_case(cc);
  cs.asymmetries.c_m0 = 0.002;
  cs.asymmetries.c_m0_angle_rad = units::deg_to_rad(30);
  return cs;
}

std::size_t lines(const std::string& s) {
  std::size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST(ResonanceApi, LinearClosedFormInDegrees) {
  const json r = run_json("resonance", case_json(), 200);
  EXPECT_EQ(r.at("status"), "ok");
  ASSERT_EQ(r.at("points").size(), 3u);
  const core::Case cs = core_case();
  const core::FlightCondition fc = core::FlightModel(cs).at(1000.0);
  const std::complex<double> xi = core::linear_steady_trim(fc, cs.asymmetries, fc.p_res(), 0.0);
  const json& p = r.at("points")[1];
  EXPECT_NEAR(p.at("alpha_ss_deg").get<double>(), units::rad_to_deg(std::abs(xi)), 1e-9);
  EXPECT_NEAR(p.at("p_res_deg_s").get<double>(), units::rad_s_to_deg_s(fc.p_res()), 1e-9);
  EXPECT_NEAR(p.at("omega_deg_s").get<double>(), units::rad_s_to_deg_s(fc.omega()), 1e-9);
  EXPECT_NEAR(p.at("phase_deg").get<double>(), units::rad_to_deg(std::arg(xi) - units::deg_to_rad(30)), 1e-9);
  // Defaults echoed in provenance.
  const json& o = r.at("provenance").at("options");
  EXPECT_EQ(o.at("spin"), "resonance");
  EXPECT_EQ(o.at("aero_model"), "linear");
  EXPECT_EQ(o.at("p_res_form"), "exact");
  EXPECT_EQ(o.at("nonlinear_method"), "both");
  EXPECT_TRUE(o.at("newton").contains("tolerance"));
  // CSV: a header and one row per point.
  const Reply csv = run("resonance", case_json().dump(), Format::csv);
  ASSERT_EQ(csv.status, 200);
  EXPECT_EQ(lines(csv.body), 4u);
  EXPECT_EQ(csv.body.rfind("time_s,omega_deg_s", 0), 0u);
}

TEST(ResonanceApi, NonlinearGivesRootsSeedAndTheResponseCurve) {
  json body = case_json();
  // Linear tables written in the nonlinear form (C_m about the nose).
  body["vehicle"]["nonlinear"] = json::parse(R"({
    "moment_reference_x_m": 0,
    "c_n": {"angle_deg": [0, 40], "mach": [0.5, 3], "values": [[0, 0], [6.981317007977318, 6.981317007977318]]},
    "c_m": {"angle_deg": [0, 40], "mach": [0.5, 3], "values": [[0, 0], [0, 0]]}
  })");
  // C_m about the nose at 40 deg: -C_Na alpha x_cp / d.
  const double c_m40 = -10 * units::deg_to_rad(40.0) * 4.5 / 0.381;
  body["vehicle"]["nonlinear"]["c_m"]["values"][1] = {c_m40, c_m40};
  body["vehicle"]["nonlinear"]["c_n"]["values"][1] = {10 * units::deg_to_rad(40.0), 10 * units::deg_to_rad(40.0)};
  body["options"] = {{"times_s", {500.0}}, {"response_curve", {{"time_s", 500.0}}}};
  const json r = run_json("resonance", body, 200);
  EXPECT_EQ(r.at("model"), "nonlinear");
  const json& p = r.at("points").at(0);
  ASSERT_EQ(p.at("roots").size(), 1u);
  const json lin = run_json("resonance", case_json(), 200).at("points")[0];
  EXPECT_NEAR(p.at("alpha_ss_deg").get<double>(), lin.at("alpha_ss_deg").get<double>(), 1e-7);
  EXPECT_EQ(p.at("seed").at("status"), "ok");
  EXPECT_TRUE(p.at("peak").is_object());
  const json& c = r.at("response_curve");
  EXPECT_EQ(c.at("continuation_status"), "complete");
  EXPECT_GT(c.at("points").at("p_deg_s").size(), 20u);
  EXPECT_EQ(c.at("points").at("p_deg_s").size(), c.at("points").at("alpha_t_deg").size());
}

TEST(ResonanceApi, SeedPResFormAndLinearResponseCurve) {
  json body = case_json();
  body["options"] = {{"p_res_form", "seed"}, {"response_curve", {{"time_s", 10.0}}}};
  const json r = run_json("resonance", body, 200);
  const json& p = r.at("points")[0];
  EXPECT_DOUBLE_EQ(p.at("p_res_deg_s").get<double>(), p.at("omega_deg_s").get<double>());  // p = omega
  // The linear response curve peaks where the closed form does (k = 0.01 here): at
  // P* = c/(1-k) - b^2/(2 (1-k)^2), checked against a fine scan of the closed form.
  const core::Case cs = core_case();
  const core::FlightCondition fc = core::FlightModel(cs).at(10.0);
  const core::LinearTrimTerms t = core::linear_trim_terms(fc, cs.asymmetries);
  double best = 0, best_p = 0;
  for (int i = 0; i <= 200000; ++i) {
    const double pp = fc.omega() * (0.9 + 0.2 * i / 200000.0);
    const double a = std::abs(core::linear_steady_trim(t, pp, 0.0));
    if (a > best) { best = a; best_p = pp; }
  }
  const json& peak = r.at("response_curve").at("peak");
  EXPECT_NEAR(peak.at("p_deg_s").get<double>(), units::rad_s_to_deg_s(best_p), 1e-5 * units::rad_s_to_deg_s(best_p));
  EXPECT_NEAR(peak.at("alpha_t_deg").get<double>(), units::rad_to_deg(best), 1e-8 * units::rad_to_deg(best));
}

TEST(ResonanceApi, BadOptionsPointAtTheField) {
  json body = case_json();
  body["options"] = {{"spin", "sideways"}, {"times_s", {-1.0, 10.0}}, {"response_curve", {{"time_s", 5000.0}}},
                     {"bogus", 1}};
  const json e = run_json("resonance", body, 422);
  EXPECT_TRUE(has_pointer(e, "/options/spin")) << e.dump();
  EXPECT_TRUE(has_pointer(e, "/options/times_s/0")) << e.dump();
  EXPECT_TRUE(has_pointer(e, "/options/response_curve/time_s")) << e.dump();
  EXPECT_TRUE(has_pointer(e, "/options/bogus")) << e.dump();
}

TEST(CgToleranceApi, AgreesWithTheCore) {
  const json r = run_json("cg-tolerance", case_json(), 200);
  ASSERT_EQ(r.at("status"), "ok") << r.dump();
  core::CgToleranceOptions o;
  for (int j = 0; j < 5; ++j) o.gamma_family_rad.push_back(units::deg_to_rad(18.0 * j));
  const core::CgToleranceResult c = core::cg_tolerance(core_case(), core::AeroModel::linear, o);
  EXPECT_NEAR(r.at("tolerance").at("dcg_m").get<double>(), c.tolerance_m, 1e-12);
  EXPECT_NEAR(r.at("tolerance").at("cg_orientation_deg").get<double>(), units::rad_to_deg(c.tolerance_cg_angle_rad), 1e-9);
  EXPECT_EQ(r.at("crossing").at("found"), true);
  const json& opt = r.at("provenance").at("options");
  EXPECT_EQ(opt.at("criterion"), "minimum");
  EXPECT_EQ(opt.at("gamma_family_deg").size(), 5u);  // five over the fin period 90 deg
  EXPECT_TRUE(opt.at("window").at("start_s").is_null());
  const std::size_t rows = r.at("history").at("time_s").size();
  EXPECT_EQ(r.at("history").at("family").size(), 5u);
  EXPECT_EQ(r.at("history").at("family")[0].at("dcg_req_m").size(), rows);
  const Reply csv = run("cg-tolerance", case_json().dump(), Format::csv);
  ASSERT_EQ(csv.status, 200);
  EXPECT_EQ(lines(csv.body), rows + 1);
  EXPECT_NE(csv.body.find("dcg_req_m[gamma=18]"), std::string::npos);
}

// options.dcg_form: self_trim by default, in provenance and in the result's label; the
// seed's linear form is labelled as not matching the dynamics and warned about; the value
// equals the core's with the option; a bad value is a 422 at its pointer.
TEST(CgToleranceApi, DcgFormIsAnOptionInProvenance) {
  const json d = run_json("cg-tolerance", case_json(), 200);
  EXPECT_EQ(d.at("provenance").at("options").at("dcg_form"), "self_trim");
  EXPECT_EQ(d.at("dcg_form").at("form"), "self_trim");
  EXPECT_EQ(d.at("dcg_form").at("matches_dynamics"), true);
  json body = case_json();
  body["options"] = {{"dcg_form", "seed_linear"}, {"gamma_family_deg", {0}}};
  const json s = run_json("cg-tolerance", body, 200);
  ASSERT_EQ(s.at("status"), "ok") << s.dump();
  EXPECT_EQ(s.at("provenance").at("options").at("dcg_form"), "seed_linear");
  EXPECT_EQ(s.at("dcg_form").at("matches_dynamics"), false);
  EXPECT_NE(s.at("dcg_form").at("note").get<std::string>().find("does not match the dynamics"), std::string::npos);
  bool warned = false;
  for (const auto& w : s.at("provenance").at("warnings")) warned |= w.get<std::string>().find("seed_linear") != std::string::npos;
  EXPECT_TRUE(warned);
  core::CgToleranceOptions o;
  o.dcg_form = core::DcgForm::seed_linear;
  const core::CgToleranceResult c = core::cg_tolerance(core_case(), core::AeroModel::linear, o);
  EXPECT_NEAR(s.at("tolerance").at("dcg_m").get<double>(), c.tolerance_m, 1e-12);
  body["options"] = {{"dcg_form", "linear"}};
  EXPECT_TRUE(has_pointer(run_json("cg-tolerance", body, 422), "/options/dcg_form"));
}

// RunContext::cancel reaches the c.g.-tolerance run (CgToleranceOptions::cancel): a shard
// run with the flag set is cancelled, with no tolerance and no support.
TEST(CgToleranceApi, TheJobsCancelFlagReachesTheRun) {
  const Plan p = plan("cg-tolerance", case_json().dump());
  std::atomic<bool> flag{true};
  RunContext ctx;
  ctx.cancel = &flag;
  const json r = json::parse(run_shard(p, 0, ctx));
  EXPECT_EQ(r.at("status"), "cancelled");
  EXPECT_TRUE(r.at("tolerance").is_null());
  EXPECT_TRUE(r.at("support").empty());
  EXPECT_NE(r.at("message").get<std::string>().find("cancelled"), std::string::npos);
  flag = false;
  EXPECT_EQ(json::parse(run_shard(p, 0, ctx)).at("status"), "ok");
}

TEST(CgToleranceApi, NoResonanceIsAResult) {
  json body = case_json();
  body["vehicle"]["fins"]["cant_deg"] = 0.1;
  const json r = run_json("cg-tolerance", body, 200);
  EXPECT_EQ(r.at("status"), "no_resonance");
  EXPECT_TRUE(r.at("tolerance").is_null());
  EXPECT_LT(r.at("crossing").at("closest_p_over_p_res").get<double>(), 1.0);
}

TEST(CgToleranceApi, BadCriterionEmptyFamilyAndWindowOutside) {
  json body = case_json();
  body["options"] = {{"criterion", "maximum"}, {"gamma_family_deg", json::array()},
                     {"window", {{"start_s", -10.0}, {"end_s", 5000.0}}}};
  const json e = run_json("cg-tolerance", body, 422);
  EXPECT_TRUE(has_pointer(e, "/options/criterion")) << e.dump();
  EXPECT_TRUE(has_pointer(e, "/options/gamma_family_deg")) << e.dump();
  EXPECT_TRUE(has_pointer(e, "/options/window/start_s")) << e.dump();
  EXPECT_TRUE(has_pointer(e, "/options/window/end_s")) << e.dump();
  // A window that ends before it starts.
  body["options"] = {{"window", {{"start_s", 100.0}, {"end_s", 50.0}}}};
  EXPECT_TRUE(has_pointer(run_json("cg-tolerance", body, 422), "/options/window/end_s"));
  // Unknown keys inside the window.
  body["options"] = {{"window", {{"begin_s", 1.0}}}};
  EXPECT_TRUE(has_pointer(run_json("cg-tolerance", body, 422), "/options/window/begin_s"));
}

}  // namespace
}  // namespace rollres::api

namespace rollres::api {
namespace {

// The seed's "conservative" statement along a real trajectory (the bundled Aerobee 150):
// with the c.g. offset well inside the tolerance (half of it, at the orientation that sets
// it), the motion option passes through resonance.
TEST(CgToleranceApi, AerobeeWellInsideTheTolerancePassesThrough) {
  json body = json::parse(example("aerobee150"));
  const json r = run_json("cg-tolerance", body, 200);
  ASSERT_EQ(r.at("status"), "ok") << r.at("message");
  const double dcg = r.at("tolerance").at("dcg_m").get<double>();
  body["asymmetries"]["cg_offset_m"] = 0.5 * dcg;
  body["asymmetries"]["cg_offset_angle_deg"] = r.at("tolerance").at("cg_orientation_deg");
  body["options"] = {{"output_interval_s", 1.0}};
  const json m = run_json("motion", body, 200);
  EXPECT_EQ(m.at("status"), "completed");
  EXPECT_EQ(m.at("summary").at("verdict"), "passes_through") << m.at("summary").dump();
}

}  // namespace
}  // namespace rollres::api
