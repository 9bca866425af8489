// POST /v1/motion through the facade every entry point shares (api::run): the result
// agrees with the core and with the closed-form spin-up; bad options are 422s that point
// at the offending field.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "api/dispatch.hpp"
#include "core/motion_tolerances.hpp"
#include "core/units.hpp"
#include "tests/support/facade_calls.hpp"

namespace rollres::api {
namespace {

using json = nlohmann::json;
using rollres::testing::has_pointer;
using rollres::testing::pointers;

json run_json(const json& body, int expected_status) {
  return rollres::testing::run_json("motion", body, expected_status);
}

// The constant-conditions vehicle of tests/support/known_cases (0.5 deg of cant, so the
// spin crosses resonance), on the wire.
json constant_case_json() {
  return json::parse(R"({
    "vehicle": {
      "name": "constant-conditions test vehicle",
      "reference_diameter_m": 0.381,
      "fins": {"count": 4, "cant_deg": 0.5},
      "mass": {"time_s": [0, 100], "mass_kg": [400, 400], "pitch_inertia_kg_m2": [1500, 1500],
               "roll_inertia_kg_m2": [15, 15], "x_cg_m": [4, 4]},
      "aero": {"mach": [0.5, 3.0], "c_n_alpha_per_rad": [10, 10], "x_cp_m": [4.5, 4.5], "c_a": [0.3, 0.3],
               "c_mq": [-200, -200], "c_lp": [-20, -20], "c_l_delta_per_rad": [5, 5], "c_npa": [0, 0]}
    },
    "asymmetries": {"c_m0": 0.002, "c_m0_angle_deg": 30},
    "trajectory": {"time_s": [0, 100], "velocity_m_s": [500, 500], "qbar_pa": [20000, 20000], "mach": [1.5, 1.5]},
    "options": {"t_end_s": 60, "output_interval_s": 0.5}
  })");
}

TEST(MotionApi, SpinUpCrossesResonanceWhereTheExponentialSays) {
  const json r = run_json(constant_case_json(), 200);
  EXPECT_EQ(r.at("status"), "completed");
  // Closed form: p = p_ss (1 - e^{-t/tau}); p_ss = -2 V C_ld delta / (d C_lp).
  const double V = 500, d = 0.381, qA = 20000 * units::kPi * d * d / 4, cant = units::deg_to_rad(0.5);
  const double p_ss = -2 * V * 5 * cant / (d * -20);
  const double tau = 2 * V * 15 / (qA * d * d * 20);
  const double final_p = r.at("summary").at("final").at("p_deg_s").get<double>();
  EXPECT_NEAR(units::deg_s_to_rad_s(final_p), p_ss * (1 - std::exp(-60 / tau)), 1e-3 * p_ss);  // trim retards slightly
  const auto& crossings = r.at("summary").at("resonance_crossings_s");
  ASSERT_EQ(crossings.size(), 1u);
  // p_res = omega / sqrt(1 - k), omega^2 = qbar A C_Na (x_cp - x_cg) / I.
  const double p_res = std::sqrt(qA * 10 * 0.5 / 1500) / std::sqrt(1 - 0.01);
  EXPECT_NEAR(crossings[0].get<double>(), -tau * std::log(1 - p_res / p_ss), 1e-3);
  EXPECT_EQ(r.at("summary").at("verdict"), "passes_through");
  // Time histories: every column has one value per row, in API units.
  const json& s = r.at("series");
  const std::size_t rows = r.at("rows").get<std::size_t>();
  EXPECT_GE(rows, 121u);  // the 0.5 s grid over 60 s, plus the crossing and the peak
  for (const char* c : {"time_s", "alpha_deg", "beta_deg", "alpha_t_deg", "p_deg_s", "q_deg_s", "r_deg_s", "phi_deg",
                        "omega_deg_s", "p_res_deg_s", "p_over_p_res", "theta_nr_deg", "psi_nr_deg", "roll_fins_nm",
                        "roll_damping_nm", "roll_cg_offset_nm", "roll_induced_nm", "event"})
    EXPECT_EQ(s.at(c).size(), rows) << c;
  EXPECT_NEAR(s.at("p_res_deg_s")[0].get<double>(), units::rad_s_to_deg_s(p_res), 1e-9 * p_res);
  // The fin roll moment is qbar A d C_ld delta.
  EXPECT_NEAR(s.at("roll_fins_nm")[0].get<double>(), qA * d * 5 * cant, 1e-9 * qA);
  EXPECT_GT(r.at("integrator").at("steps").get<long>(), 0);
  EXPECT_GT(r.at("integrator").at("rhs_evaluations").get<long>(), r.at("integrator").at("steps").get<long>());
}

TEST(MotionApi, ProvenanceEchoesEveryDefault) {
  json body = constant_case_json();
  body["options"].erase("t_end_s");
  body["options"]["output_interval_s"] = 1.0;
  const json r = run_json(body, 200);
  const json& o = r.at("provenance").at("options");
  EXPECT_EQ(o.at("t_start_s").get<double>(), 0.0);
  EXPECT_EQ(o.at("t_end_s").get<double>(), 100.0);  // the trajectory's span
  EXPECT_EQ(o.at("alpha_t_limit_deg").get<double>(), 30.0);
  EXPECT_EQ(o.at("integrator").at("method"), "erk");
  EXPECT_EQ(o.at("integrator").at("erk_table"), "dormand_prince_5");
  EXPECT_TRUE(o.at("integrator").at("rtol").is_null());  // derived from the accuracy
  EXPECT_TRUE(o.at("integrator").at("atol").is_null());
  EXPECT_EQ(o.at("accuracy").get<double>(), 1e-6);
  // What was used: rtol at its floor, atol = c accuracy per component's scale
  // (core/motion_tolerances.hpp).
  const json& g = r.at("integrator");
  EXPECT_EQ(g.at("rtol_from"), "accuracy");
  EXPECT_EQ(g.at("atol_from"), "accuracy");
  const double c = core::tolerance_factor(core::IntegratorOptions::Method::erk,
                                          core::IntegratorOptions::ErkTable::dormand_prince_5);
  EXPECT_DOUBLE_EQ(g.at("rtol").get<double>(), core::kDerivedRtol);
  const double scale_rad = units::deg_to_rad(g.at("alpha_t_scale_deg").get<double>());
  EXPECT_TRUE(g.at("alpha_t_scale_from") == "start" || g.at("alpha_t_scale_from") == "quasi_steady_peak");
  EXPECT_NEAR(g.at("atol").at("xi_rad").get<double>(), c * 1e-6 * scale_rad, 1e-12 * c * 1e-6 * scale_rad);
  EXPECT_GT(g.at("segments").get<int>(), 0);
  EXPECT_EQ(o.at("initial").at("start"), "given");
  EXPECT_EQ(o.at("aero_model"), "linear");
  EXPECT_EQ(r.at("window").at("t_stop_s").get<double>(), 100.0);
}

// Every method through the API: the same crossing at the default accuracy, and the
// provenance names the method (and the table for erk).
TEST(MotionApi, EveryMethodFindsTheSameCrossing) {
  json body = constant_case_json();
  body["options"]["integrator"] = {{"method", "adams"}};
  const json adams = run_json(body, 200);
  const double t_cross = adams.at("summary").at("resonance_crossings_s")[0].get<double>();
  for (const char* table : {"dormand_prince_5", "verner_6", "fehlberg_8"}) {
    body["options"]["integrator"] = {{"method", "erk"}, {"erk_table", table}};
    const json r = run_json(body, 200);
    EXPECT_EQ(r.at("integrator").at("method"), "erk");
    EXPECT_EQ(r.at("integrator").at("erk_table"), table);
    EXPECT_NEAR(r.at("summary").at("resonance_crossings_s")[0].get<double>(), t_cross, 1e-6) << table;
  }
  body["options"]["integrator"] = {{"method", "bdf"}};
  EXPECT_NEAR(run_json(body, 200).at("summary").at("resonance_crossings_s")[0].get<double>(), t_cross, 1e-6);
}

TEST(MotionApi, CsvHasOneLinePerRow) {
  const Reply j = run("motion", constant_case_json().dump(), Format::json);
  const Reply c = run("motion", constant_case_json().dump(), Format::csv);
  ASSERT_EQ(c.status, 200) << c.body.substr(0, 500);
  EXPECT_EQ(c.content_type.rfind("text/csv", 0), 0u);
  const std::size_t rows = json::parse(j.body).at("rows").get<std::size_t>();
  std::size_t lines = 0;
  for (char ch : c.body) lines += ch == '\n';
  EXPECT_EQ(lines, rows + 1);
  EXPECT_EQ(c.body.rfind("time_s,alpha_deg,beta_deg,alpha_t_deg,p_deg_s,", 0), 0u);
  EXPECT_NE(c.body.find(",resonance_crossing"), std::string::npos);
}

// The lock-in case of tests/support/known_cases (lock_in_case): its hand-calculated
// requirement is 0.021832 m; 20% above it stays locked.
TEST(MotionApi, SvgPlotsAlphaTAndTheSpinRatio) {
  const Reply r = run("motion", constant_case_json().dump(), Format::svg);
  ASSERT_EQ(r.status, 200) << r.body.substr(0, 500);
  EXPECT_EQ(r.content_type, "image/svg+xml");
  EXPECT_EQ(r.body.rfind("<svg", 0), 0u);
  EXPECT_EQ(r.body.substr(r.body.size() - 7), "</svg>\n");
  // The five plots of api/plots_motion.cpp (tests/api/plots_test.cpp parses them in detail).
  auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = r.body.find(what); at != std::string::npos; at = r.body.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("<g class=\"plot\""), 5u);
  EXPECT_GE(count("<polyline"), 5u);
  EXPECT_NE(r.body.find("stroke-dasharray"), std::string::npos);  // the resonance crossing
}

TEST(MotionApi, SteadyResonantStartLocksInAboveTheRequirement) {
  json body = constant_case_json();
  body["asymmetries"] = {{"c_m0", 0.02}, {"c_m0_angle_deg", 30}, {"cg_offset_m", 1.2 * 0.021832}, {"cg_offset_angle_deg", 30}};
  body["options"]["initial"] = {{"start", "steady_resonant"}};
  const json r = run_json(body, 200);
  EXPECT_EQ(r.at("summary").at("verdict"), "locked_in") << r.at("summary").dump();
  EXPECT_TRUE(r.at("summary").at("breakout_time_s").is_null());
}

TEST(MotionApi, TableClampsAreWarnings) {
  json body = constant_case_json();
  body["trajectory"]["mach"] = {4.0, 4.0};  // the aero table ends at Mach 3
  const json r = run_json(body, 200);
  const json& w = r.at("provenance").at("warnings");
  ASSERT_EQ(w.size(), 1u) << w.dump();
  EXPECT_NE(w[0].get<std::string>().find("Mach"), std::string::npos);
  EXPECT_TRUE(run_json(constant_case_json(), 200).at("provenance").at("warnings").empty());
}

TEST(MotionApi, TrajectoryTooShortIs422AtTEnd) {
  json body = constant_case_json();
  body["options"]["t_end_s"] = 150;  // the trajectory ends at 100 s
  const json p = run_json(body, 422);
  EXPECT_TRUE(has_pointer(p, "/options/t_end_s")) << p.dump();
  body["options"]["t_end_s"] = 60;
  body["options"]["t_start_s"] = -5;
  EXPECT_TRUE(has_pointer(run_json(body, 422), "/options/t_start_s"));
}

TEST(MotionApi, ZeroAlphaLimitIs422) {
  json body = constant_case_json();
  body["options"]["alpha_t_limit_deg"] = 0;
  EXPECT_TRUE(has_pointer(run_json(body, 422), "/options/alpha_t_limit_deg"));
  body["options"]["alpha_t_limit_deg"] = -3;
  EXPECT_TRUE(has_pointer(run_json(body, 422), "/options/alpha_t_limit_deg"));
}

TEST(MotionApi, TolerancesOutOfRangeAre422) {
  for (const auto& [key, value] : std::vector<std::pair<const char*, double>>{
           {"rtol", 1.0}, {"rtol", 1e-20}, {"atol", 0.0}, {"atol", -1e-9}, {"max_step_s", -1.0}}) {
    json body = constant_case_json();
    body["options"]["integrator"] = {{key, value}};
    const json p = run_json(body, 422);
    EXPECT_TRUE(has_pointer(p, std::string("/options/integrator/") + key)) << key << " " << value << " " << p.dump();
  }
  json body = constant_case_json();
  body["options"]["integrator"] = {{"method", "rk4"}};
  EXPECT_TRUE(has_pointer(run_json(body, 422), "/options/integrator/method"));
  body["options"]["integrator"] = {{"method", "erk"}, {"erk_table", "rk4"}};
  EXPECT_TRUE(has_pointer(run_json(body, 422), "/options/integrator/erk_table"));
  body["options"]["integrator"] = {{"method", "erk"}, {"max_order", 3}};
  EXPECT_TRUE(has_pointer(run_json(body, 422), "/options/integrator/max_order"));
  body["options"].erase("integrator");
  for (const double a : {0.0, 1e-13, 0.1}) {
    body["options"]["accuracy"] = a;
    EXPECT_TRUE(has_pointer(run_json(body, 422), "/options/accuracy")) << a;
  }
}

TEST(MotionApi, LimitsOnOutputAndSimulatedTimeAre422) {
  json body = constant_case_json();
  body["options"]["output_interval_s"] = 1e-4;  // 600001 rows over 60 s
  EXPECT_TRUE(has_pointer(run_json(body, 422), "/options/output_interval_s"));
  body["options"]["output_interval_s"] = 0;
  EXPECT_TRUE(has_pointer(run_json(body, 422), "/options/output_interval_s"));
}

TEST(MotionApi, EveryBadFieldIsNamedAtOnce) {
  json body = constant_case_json();
  body["options"]["alpha_t_limit_deg"] = 0;
  body["options"]["integrator"] = {{"rtol", 5.0}};
  body["options"]["bogus"] = 1;
  body["options"]["initial"] = {{"start", "somewhere"}};
  const json p = run_json(body, 422);
  EXPECT_TRUE(has_pointer(p, "/options/bogus")) << p.dump();
  EXPECT_TRUE(has_pointer(p, "/options/initial/start")) << p.dump();
  EXPECT_TRUE(has_pointer(p, "/options/alpha_t_limit_deg")) << p.dump();
  EXPECT_TRUE(has_pointer(p, "/options/integrator/rtol")) << p.dump();
}

TEST(MotionApi, IntegratorFailureIsAResultNotAnError) {
  json body = constant_case_json();
  body["options"]["integrator"] = {{"max_steps", 10}};
  const json r = run_json(body, 200);
  EXPECT_EQ(r.at("status"), "integrator_failed");
  EXPECT_NE(r.at("message").get<std::string>().find("max_steps"), std::string::npos);
}

TEST(MotionApi, AlphaLimitIsAResult) {
  json body = constant_case_json();
  body["options"]["hold_spin"] = true;
  body["options"]["initial"] = {{"p_deg_s", 159.0}};  // close to p_res (2.77 rad/s)
  body["options"]["alpha_t_limit_deg"] = 0.05;
  const json r = run_json(body, 200);
  EXPECT_EQ(r.at("status"), "alpha_limit_exceeded");
  EXPECT_EQ(r.at("summary").at("verdict"), "limit_exceeded");
  EXPECT_NEAR(r.at("summary").at("peak_alpha_t_deg").get<double>(), 0.05, 1e-7);
}

}  // namespace
}  // namespace rollres::api
