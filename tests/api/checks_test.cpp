// Design checks: each criterion against results whose answer is known by construction,
// the whole check through the facade (validation pointers, unavailable analyses failing the
// check), and the JUnit rendering parsed as XML.
#include "api/checks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "api/dispatch.hpp"
#include "api/errors.hpp"
#include "tests/support/wire_case.hpp"
#include "tests/support/xml_summary.hpp"

namespace rollres::api {
namespace {

using json = nlohmann::json;

// A normalized criterion, as the checks analysis builds it (through the facade's plan()).
json normalized_criterion(const json& criterion) {
  json design = rollres::testing::with_fin_structure(rollres::testing::minimal_wire_case());
  design["criteria"] = json::array({criterion});
  const Plan p = plan("checks", design.dump());
  return json::parse(p.canonical_request)["criteria"][0];
}

// A motion-like result: alpha_T(t) = peak * exp(-((t - t_peak)/w)^2), sampled every 0.1 s.
json motion_result(double peak_deg, double t_peak_s, double t_end_s, const std::string& status = "completed") {
  json t = json::array(), a = json::array();
  for (int i = 0; 0.1 * i <= t_end_s + 1e-9; ++i) {
    const double ti = 0.1 * i;
    t.push_back(ti);
    a.push_back(peak_deg * std::exp(-std::pow((ti - t_peak_s) / 3.0, 2)));
  }
  return {{"status", status}, {"message", "the run ended"}, {"series", {{"time_s", t}, {"alpha_t_deg", a}}}};
}

TEST(ChecksCriteria, MaxAlphaTFailsWhenThePeakInTheWindowIsAboveTheLimit) {
  const json c = normalized_criterion({{"kind", "max_alpha_t"}, {"max_alpha_t_deg", 5.0}, {"name", "alpha_T below 5 deg"}});
  const json r = motion_result(7.5, 40.0, 60.0);
  const json e = checks::evaluate(c, &r, "");
  EXPECT_EQ(e["status"], "fail");
  EXPECT_EQ(e["name"], "alpha_T below 5 deg");
  EXPECT_EQ(e["analysis"], "motion");
  EXPECT_NEAR(e["figures"]["peak_alpha_t_deg"].get<double>(), 7.5, 1e-9);  // the sample at t = 40 s
  EXPECT_NEAR(e["figures"]["peak_time_s"].get<double>(), 40.0, 1e-9);
}

TEST(ChecksCriteria, MaxAlphaTLooksOnlyInsideItsWindow) {
  const json r = motion_result(7.5, 40.0, 60.0);
  // Before t = 25 s the Gaussian is below 7.5 exp(-25) ~ 1e-10 deg.
  const json c = normalized_criterion({{"kind", "max_alpha_t"}, {"max_alpha_t_deg", 0.01}, {"from_s", 0.0}, {"to_s", 25.0}});
  const json e = checks::evaluate(c, &r, "");
  EXPECT_EQ(e["status"], "pass") << e.dump();
  EXPECT_LE(e["figures"]["peak_alpha_t_deg"].get<double>(), 7.5 * std::exp(-std::pow(15.0 / 3.0, 2)) * 1.0000001);
  EXPECT_EQ(e["figures"]["samples_in_window"], 251);
  EXPECT_EQ(c["name"], "peak alpha_T <= 0.01 deg for t in [0, 25] s");
  EXPECT_EQ(normalized_criterion({{"kind", "max_alpha_t"}, {"max_alpha_t_deg", 5}, {"from_s", 3}})["name"],
            "peak alpha_T <= 5 deg for t in [3, end] s");
}

TEST(ChecksCriteria, MaxAlphaTCannotPassARunThatStoppedInsideTheWindow) {
  // Stopped at 30 s, well below the limit so far: the rest of the window is unknown.
  const json r = motion_result(1.0, 10.0, 30.0, "integrator_failed");
  const json c = normalized_criterion({{"kind", "max_alpha_t"}, {"max_alpha_t_deg", 5.0}, {"to_s", 50.0}});
  EXPECT_EQ(checks::evaluate(c, &r, "")["status"], "unavailable");
  // ... but a run that already exceeded the limit fails however it ended.
  const json r2 = motion_result(9.0, 10.0, 30.0, "alpha_limit_exceeded");
  EXPECT_EQ(checks::evaluate(c, &r2, "")["status"], "fail");
}

TEST(ChecksCriteria, MissingFiguresAreUnavailableNeverPass) {
  const json empty = {{"status", "completed"}};
  for (const json& crit : {json{{"kind", "max_alpha_t"}, {"max_alpha_t_deg", 5.0}}, json{{"kind", "no_lock_in"}},
                           json{{"kind", "cg_tolerance_margin"}, {"expected_cg_offset_m", 0.001}},
                           json{{"kind", "fin_divergence_margin"}}}) {
    const json c = normalized_criterion(crit);
    EXPECT_EQ(checks::evaluate(c, &empty, "")["status"], "unavailable") << crit.dump();
    EXPECT_EQ(checks::evaluate(c, nullptr, "motion answered 501")["status"], "unavailable");
    EXPECT_EQ(checks::evaluate(c, nullptr, "motion answered 501")["message"], "motion answered 501");
  }
}

TEST(ChecksCriteria, LockInVerdicts) {
  const json c = normalized_criterion({{"kind", "no_lock_in"}});
  const auto status_for = [&](const char* verdict, const char* motion_status = "completed") {
    const json r = {{"status", motion_status},
                    {"summary", {{"verdict", verdict}, {"verdict_message", "m"}, {"resonance_crossings_s", {41.2}}}}};
    const json e = checks::evaluate(c, &r, "");
    EXPECT_EQ(e["figures"]["verdict"], verdict);
    return e["status"].get<std::string>();
  };
  EXPECT_EQ(status_for("passes_through"), "pass");
  EXPECT_EQ(status_for("no_resonance"), "pass");
  EXPECT_EQ(status_for("locked_in"), "fail");
  EXPECT_EQ(status_for("limit_exceeded", "alpha_limit_exceeded"), "fail");
  EXPECT_EQ(status_for("passes_through", "integrator_failed"), "unavailable");
}

TEST(ChecksCriteria, CgToleranceMarginIsTheRatioToTheExpectedOffset) {
  const json r = {{"status", "ok"}, {"tolerance", {{"dcg_m", 0.002}, {"time_s", 43.0}}}};
  const json pass = normalized_criterion({{"kind", "cg_tolerance_margin"}, {"expected_cg_offset_m", 0.0005}, {"min_margin_factor", 4.0}});
  const json e = checks::evaluate(pass, &r, "");
  EXPECT_EQ(e["status"], "pass");  // 2 mm / 0.5 mm = 4, exactly the factor asked
  EXPECT_DOUBLE_EQ(e["figures"]["margin_factor"].get<double>(), 4.0);
  const json fail = normalized_criterion({{"kind", "cg_tolerance_margin"}, {"expected_cg_offset_m", 0.0005}, {"min_margin_factor", 4.5}});
  EXPECT_EQ(checks::evaluate(fail, &r, "")["status"], "fail");
  // The default factor is 1: the tolerance must at least cover the expected offset.
  const json dflt = normalized_criterion({{"kind", "cg_tolerance_margin"}, {"expected_cg_offset_m", 0.003}});
  EXPECT_EQ(dflt["min_margin_factor"], 1.0);
  EXPECT_EQ(checks::evaluate(dflt, &r, "")["status"], "fail");
  // No resonance, or no valid time where an offset can hold it (with its lock-in margin):
  // no steady lock-in at any offset, so no failure on a tolerance that does not exist.
  const json no_res = {{"status", "no_resonance"}, {"message", "m"}, {"tolerance", nullptr}};
  EXPECT_EQ(checks::evaluate(dflt, &no_res, "")["status"], "pass");
  const json margin = {{"time_s", 41.0}, {"ratio", 0.4}, {"max_retarding_torque_nm", 2.0}, {"torque_surplus_nm", 5.0}};
  const json nowhere = {{"status", "no_offset_holds_anywhere"}, {"message", "m"}, {"tolerance", nullptr}, {"lock_in_margin", margin}};
  const json e2 = checks::evaluate(dflt, &nowhere, "");
  EXPECT_EQ(e2["status"], "pass");
  EXPECT_DOUBLE_EQ(e2["figures"]["lock_in_margin_ratio"].get<double>(), 0.4);
  EXPECT_DOUBLE_EQ(e2["figures"]["lock_in_margin_time_s"].get<double>(), 41.0);
  EXPECT_NE(e2["message"].get<std::string>().find("no_offset_holds_anywhere"), std::string::npos);
  // Without a valid time to give the margin, nothing vouches for the verdict.
  const json unvouched = {{"status", "no_offset_holds_anywhere"}, {"message", "m"}, {"tolerance", nullptr}, {"lock_in_margin", nullptr}};
  EXPECT_EQ(checks::evaluate(dflt, &unvouched, "")["status"], "unavailable");
  const json broken = {{"status", "ok"}, {"tolerance", nullptr}};
  EXPECT_EQ(checks::evaluate(dflt, &broken, "")["status"], "unavailable");
  // A fragile tolerance is reported beside the verdict.
  const json fragile = {{"status", "ok"},
                        {"tolerance", {{"dcg_m", 0.002}, {"time_s", 43.0}, {"fragile", true}, {"fragile_reason", "it rests on 1 sample"}}}};
  const json e3 = checks::evaluate(pass, &fragile, "");
  EXPECT_EQ(e3["status"], "pass");
  EXPECT_EQ(e3["figures"]["fragile_tolerance"], true);
  EXPECT_NE(e3["message"].get<std::string>().find("fragile_tolerance: it rests on 1 sample"), std::string::npos);
  // Whether it is a threshold or only a bound, beside the margin.
  json bound = fragile;
  bound["tolerance"]["fragile"] = false;
  bound["tolerance"]["kind"] = "bound";
  bound["tolerance"]["lock"] = {{"stability", "not_attractor"}, {"message", "the locked state is unstable"}};
  const json e4 = checks::evaluate(pass, &bound, "");
  EXPECT_EQ(e4["figures"]["tolerance_kind"], "bound");
  EXPECT_NE(e4["message"].get<std::string>().find("the tolerance is only a bound (the locked state is unstable)"), std::string::npos)
      << e4["message"];
}

TEST(ChecksCriteria, FinDivergenceMargin) {
  // As /v1/fins/stiffness writes it: the minimum over the trajectory of q_div/qbar - 1.
  const json c = normalized_criterion({{"kind", "fin_divergence_margin"}, {"min_margin", 1.0}});
  const auto result = [](json margin, const char* status = "ok") {
    return json{{"status", status}, {"rows", 10}, {"summary", {{"min_divergence_margin", margin}, {"min_divergence_margin_time_s", 12.0}}}};
  };
  const json ok = result(1.5), low = result(0.2), never = result(nullptr), diverges = result(-0.1, "divergence");
  EXPECT_EQ(checks::evaluate(c, &ok, "")["status"], "pass");
  EXPECT_EQ(checks::evaluate(c, &low, "")["status"], "fail");
  EXPECT_DOUBLE_EQ(checks::evaluate(c, &low, "")["figures"]["min_divergence_margin"].get<double>(), 0.2);
  EXPECT_EQ(checks::evaluate(c, &never, "")["status"], "pass");  // no finite divergence pressure
  EXPECT_EQ(checks::evaluate(c, &diverges, "")["status"], "fail");
  EXPECT_EQ(normalized_criterion({{"kind", "fin_divergence_margin"}})["min_margin"], 0.5);
}

// ---- through the facade ---------------------------------------------------------------------------

ApiError plan_error(const json& design) {
  try {
    (void)plan("checks", design.dump());
  } catch (const ApiError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted " << design.dump().substr(0, 300);
  return ApiError(ErrorCode::internal, "no error");
}

bool points_to(const ApiError& e, const std::string& pointer) {
  for (const auto& f : e.errors())
    if (f.pointer == pointer) return true;
  return false;
}

TEST(ChecksDesign, InvalidDesignsNameTheField) {
  json d = rollres::testing::minimal_wire_case();
  EXPECT_TRUE(points_to(plan_error(d), "/criteria"));  // required
  d["criteria"] = json::array();
  EXPECT_TRUE(points_to(plan_error(d), "/criteria"));  // empty
  d["criteria"] = {{{"kind", "max_alpha"}}};
  EXPECT_TRUE(points_to(plan_error(d), "/criteria/0/kind"));
  d["criteria"] = {{{"kind", "no_lock_in"}}, {{"kind", "max_alpha_t"}}};
  EXPECT_TRUE(points_to(plan_error(d), "/criteria/1/max_alpha_t_deg"));
  d["criteria"] = {{{"kind", "max_alpha_t"}, {"max_alpha_t_deg", 5}, {"from_s", 10}, {"to_s", 5}}};
  EXPECT_TRUE(points_to(plan_error(d), "/criteria/0/to_s"));
  d["criteria"] = {{{"kind", "cg_tolerance_margin"}, {"expected_cg_offset_m", -1}}};
  EXPECT_TRUE(points_to(plan_error(d), "/criteria/0/expected_cg_offset_m"));
  d["criteria"] = {{{"kind", "no_lock_in"}, {"colour", "red"}}};
  EXPECT_TRUE(points_to(plan_error(d), "/criteria/0/colour"));
  d["criteria"] = {{{"kind", "no_lock_in"}}};
  d["analyses"] = {{"nonsense", json::object()}};
  EXPECT_TRUE(points_to(plan_error(d), "/analyses/nonsense"));
  d["analyses"] = {{"cg-tolerance", json::object()}};  // no criterion needs it
  EXPECT_TRUE(points_to(plan_error(d), "/analyses/cg-tolerance"));
  d.erase("analyses");
  d["vehicle"]["mass"]["mass_kg"][1] = -3;  // the case itself is validated too
  EXPECT_TRUE(points_to(plan_error(d), "/vehicle/mass/mass_kg/1"));
}

TEST(ChecksDesign, OneShardPerNeededAnalysisAndDefaultsFilledIn) {
  json d = rollres::testing::minimal_wire_case();
  d["criteria"] = {{{"kind", "max_alpha_t"}, {"max_alpha_t_deg", 5}},
                   {{"kind", "no_lock_in"}},
                   {{"kind", "cg_tolerance_margin"}, {"expected_cg_offset_m", 0.001}}};
  const Plan p = plan("checks", d.dump());
  EXPECT_EQ(p.shards, 2u);  // motion (twice) and cg-tolerance
  const json n = json::parse(p.canonical_request);
  EXPECT_EQ(n["criteria"][0]["name"], "peak alpha_T <= 5 deg");
  EXPECT_EQ(n["criteria"][1]["analysis"], "motion");
  EXPECT_EQ(n["criteria"][2]["analysis"], "cg-tolerance");
  EXPECT_EQ(n["options"]["aero_model"], "linear");  // "auto" resolved: no tables
}

// An analysis that cannot run the case leaves its criterion without a pass: an error reply
// other than 422 makes it unavailable and the check fails naming it; 422 (the case lacks
// what the analysis needs) makes the design itself a 422.
TEST(ChecksDesign, AnAnalysisThatCannotRunNeverPasses) {
  json d = rollres::testing::minimal_wire_case();
  d["criteria"] = {{{"kind", "fin_divergence_margin"}, {"name", "fins stay below divergence"}}};
  const Reply direct = run("fins/stiffness", rollres::testing::minimal_wire_case().dump(), Format::json);
  const Reply r = run("checks", d.dump(), Format::json);
  if (direct.status == 422) {
    // The same fields the analysis names, in the design.
    EXPECT_EQ(r.status, 422) << r.body.substr(0, 300);
    const json pd = json::parse(direct.body), pc = json::parse(r.body);
    ASSERT_FALSE(pd["errors"].empty());
    EXPECT_EQ(pc["errors"][0]["pointer"], pd["errors"][0]["pointer"]);
    return;
  }
  ASSERT_EQ(r.status, 200) << r.body;
  const json res = json::parse(r.body);
  EXPECT_EQ(res["passed"], false);
  EXPECT_EQ(res["status"], "failed");
  const json& c = res["criteria"][0];
  EXPECT_EQ(c["name"], "fins stay below divergence");
  if (direct.status != 200) {
    EXPECT_EQ(c["status"], "unavailable");
    EXPECT_NE(c["message"].get<std::string>().find(std::to_string(direct.status)), std::string::npos) << c.dump();
  }
  EXPECT_NE(res["message"].get<std::string>().find("fins stay below divergence"), std::string::npos);
  EXPECT_TRUE(res.contains("provenance"));
}

// A motion run stopped by its own alpha_T limit cannot vouch for the rest of the window:
// the criterion is unavailable (and the check fails), though every sample is under its limit.
// Also shows `analyses/motion/options` reaching the motion run, and its errors pointing there.
TEST(ChecksDesign, AMotionRunStoppedEarlyIsUnavailableNotAPass) {
  json c = rollres::testing::minimal_wire_case();
  const Reply m = run("motion", c.dump(), Format::json);
  ASSERT_EQ(m.status, 200);
  const double peak = json::parse(m.body)["summary"]["peak_alpha_t_deg"];
  json d = c;
  d["criteria"] = {{{"kind", "max_alpha_t"}, {"name", "under 10 deg"}, {"max_alpha_t_deg", 10.0}}};
  d["analyses"] = {{"motion", {{"options", {{"alpha_t_limit_deg", 0.5 * peak}}}}}};
  const Reply r = run("checks", d.dump(), Format::json);
  ASSERT_EQ(r.status, 200) << r.body.substr(0, 300);
  const json res = json::parse(r.body);
  EXPECT_EQ(res["analyses"]["motion"]["status"], "alpha_limit_exceeded");
  EXPECT_EQ(res["criteria"][0]["status"], "unavailable") << res["criteria"][0].dump();
  EXPECT_EQ(res["passed"], false);
  d["analyses"]["motion"]["options"]["bogus"] = 1;
  EXPECT_TRUE(points_to(plan_error(d), "/analyses/motion/options/bogus"));
}

// With the real motion analysis: the check's figures are the motion endpoint's own, a limit
// below the peak fails naming that criterion, and the lock-in verdict decides no_lock_in.
TEST(ChecksDesign, RealMotionFailingDesignNamesTheFailingCriterion) {
  json c = rollres::testing::minimal_wire_case();
  c["vehicle"]["fins"]["cant_deg"] = 0.25;  // passes through resonance and stays near it
  const Reply m = run("motion", c.dump(), Format::json);
  ASSERT_EQ(m.status, 200) << m.body.substr(0, 300);
  const json motion = json::parse(m.body);
  const double peak = motion["summary"]["peak_alpha_t_deg"];
  const std::string verdict = motion["summary"]["verdict"];
  ASSERT_GT(peak, 0);

  json d = c;
  d["criteria"] = {{{"kind", "max_alpha_t"}, {"name", "generous limit"}, {"max_alpha_t_deg", 2 * peak}},
                   {{"kind", "max_alpha_t"}, {"name", "tight limit"}, {"max_alpha_t_deg", 0.5 * peak}},
                   {{"kind", "no_lock_in"}, {"name", "no lock-in"}}};
  const Reply r = run("checks", d.dump(), Format::json);
  ASSERT_EQ(r.status, 200) << r.body.substr(0, 300);
  const json res = json::parse(r.body);
  EXPECT_EQ(res["passed"], false);
  const json& cr = res["criteria"];
  EXPECT_EQ(cr[0]["status"], "pass") << cr[0].dump();
  EXPECT_EQ(cr[1]["status"], "fail") << cr[1].dump();
  EXPECT_EQ(cr[1]["name"], "tight limit");
  // The sampled peak is the motion result's refined peak or just below it.
  EXPECT_LE(cr[1]["figures"]["peak_alpha_t_deg"].get<double>(), peak * (1 + 1e-12));
  EXPECT_GT(cr[1]["figures"]["peak_alpha_t_deg"].get<double>(), 0.5 * peak);
  const bool locks = verdict == "locked_in" || verdict == "limit_exceeded";
  EXPECT_EQ(cr[2]["status"], locks ? "fail" : "pass") << verdict;
  EXPECT_EQ(cr[2]["figures"]["verdict"], verdict);
  EXPECT_NE(res["message"].get<std::string>().find("tight limit (fail)"), std::string::npos) << res["message"];
  EXPECT_EQ(res["message"].get<std::string>().find("generous limit"), std::string::npos);
  // The motion ran once for the three criteria, with the same canonical request as direct.
  EXPECT_EQ(res["analyses"]["motion"]["request_sha256"], motion["provenance"]["request_sha256"]);
}

// With the real fins/stiffness analysis: the criterion follows the endpoint's own minimum
// divergence margin (or passes when the fins cannot diverge at all).
TEST(ChecksDesign, RealFinDivergenceMarginAgainstTheEndpoint) {
  const json c = rollres::testing::with_fin_structure(rollres::testing::minimal_wire_case());
  const Reply f = run("fins/stiffness", c.dump(), Format::json);
  ASSERT_EQ(f.status, 200) << f.body.substr(0, 300);
  const json fr = json::parse(f.body);
  json d = c;
  d["criteria"] = {{{"kind", "fin_divergence_margin"}, {"name", "fins"}, {"min_margin", 0.5}}};
  const Reply r = run("checks", d.dump(), Format::json);
  ASSERT_EQ(r.status, 200) << r.body.substr(0, 300);
  const json res = json::parse(r.body);
  const json& crit = res["criteria"][0];
  const json& m = fr["summary"]["min_divergence_margin"];
  if (m.is_null()) {
    EXPECT_EQ(crit["status"], "pass") << crit.dump();  // no finite divergence pressure
  } else {
    EXPECT_EQ(crit["status"], m.get<double>() >= 0.5 ? "pass" : "fail");
    EXPECT_DOUBLE_EQ(crit["figures"]["min_divergence_margin"].get<double>(), m.get<double>());
  }
}

// With the real c.g.-tolerance analysis on the Aerobee 150 example: the margin is the
// endpoint's own tolerance over the expected offset.
TEST(ChecksDesign, RealCgToleranceMarginAgainstTheEndpointsTolerance) {
  const json c = json::parse(example("aerobee150"));
  const Reply t = run("cg-tolerance", c.dump(), Format::json);
  ASSERT_EQ(t.status, 200) << t.body.substr(0, 300);
  const json tol = json::parse(t.body)["tolerance"];
  ASSERT_TRUE(tol.is_object()) << "the example was expected to have a tolerance";
  const double dcg = tol["dcg_m"];
  json d = c;
  d["criteria"] = {{{"kind", "cg_tolerance_margin"}, {"name", "3x covered"}, {"expected_cg_offset_m", dcg / 3}, {"min_margin_factor", 2.0}},
                   {{"kind", "cg_tolerance_margin"}, {"name", "4x wanted"}, {"expected_cg_offset_m", dcg / 3}, {"min_margin_factor", 4.0}}};
  const Reply r = run("checks", d.dump(), Format::json);
  ASSERT_EQ(r.status, 200) << r.body.substr(0, 300);
  const json res = json::parse(r.body);
  EXPECT_EQ(res["criteria"][0]["status"], "pass");
  EXPECT_EQ(res["criteria"][1]["status"], "fail");
  EXPECT_NEAR(res["criteria"][0]["figures"]["margin_factor"].get<double>(), 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(res["criteria"][0]["figures"]["tolerance_m"].get<double>(), dcg);
  // Whether the tolerance is a threshold or only a bound, as the endpoint says.
  EXPECT_EQ(res["criteria"][0]["figures"]["tolerance_kind"], tol["kind"]);
  EXPECT_EQ(res["passed"], false);
  EXPECT_EQ(res["analyses"].size(), 1u);  // cg-tolerance ran once for both
}

// ---- flex_cg_tolerance_margin: the c.g. tolerance of the flexible vehicle (docs/physics.md §6) ----

// A normalized flex criterion as read_criterion builds it (its case needs a structure, which
// the minimal case has not: the criterion is built by hand, the normalization is tested below).
json flex_criterion(double expected_m, double factor, const json& pass) {
  return {{"kind", "flex_cg_tolerance_margin"}, {"name", "flex"}, {"analysis", "flex"},
          {"expected_cg_offset_m", expected_m}, {"min_margin_factor", factor}, {"pass", pass}};
}

json flex_result(const std::string& status, const std::vector<double>& tolerances) {
  json passes = json::array();
  for (std::size_t i = 0; i < tolerances.size(); ++i)
    passes.push_back({{"pass", i}, {"tolerance", tolerances[i]}, {"tolerance_status", "ok"}, {"tolerance_message", ""}});
  return {{"status", "ok"}, {"message", "m"}, {"iteration", {{"status", status}, {"message", "it"}, {"passes", passes}}}};
}

TEST(ChecksCriteria, FlexCgToleranceMarginReadsTheNamedPassOrTheConvergedIteration) {
  const json alternating = flex_result("not_converged", {0.002, 0.001, 0.0});
  // A named pass: its tolerance over the expected offset, against the factor.
  const json e = checks::evaluate(flex_criterion(0.0005, 2.0, 1), &alternating, "");
  EXPECT_EQ(e["status"], "pass") << e;
  EXPECT_DOUBLE_EQ(e["figures"]["margin_factor"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(e["figures"]["tolerance_m"].get<double>(), 0.001);
  EXPECT_DOUBLE_EQ(e["figures"]["rigid_tolerance_m"].get<double>(), 0.002);
  EXPECT_DOUBLE_EQ(*checks::margin(e), 0.0);
  EXPECT_EQ(checks::evaluate(flex_criterion(0.0005, 2.5, 1), &alternating, "")["status"], "fail");
  EXPECT_EQ(checks::evaluate(flex_criterion(0.0005, 1.0, 2), &alternating, "")["status"], "fail");  // 0 m
  // Pass 0 is the rigid vehicle.
  EXPECT_DOUBLE_EQ(checks::evaluate(flex_criterion(0.0005, 1.0, 0), &alternating, "")["figures"]["margin_factor"].get<double>(), 4.0);
  // A pass the iteration did not reach, or no converged tolerance, is no answer.
  const json beyond = checks::evaluate(flex_criterion(0.0005, 1.0, 3), &alternating, "");
  EXPECT_EQ(beyond["status"], "unavailable");
  EXPECT_NE(beyond["message"].get<std::string>().find("before pass 3"), std::string::npos) << beyond["message"];
  const json unsettled = checks::evaluate(flex_criterion(0.0005, 1.0, nullptr), &alternating, "");
  EXPECT_EQ(unsettled["status"], "unavailable");
  EXPECT_NE(unsettled["message"].get<std::string>().find("0.002, 0.001, 0"), std::string::npos) << unsettled["message"];
  EXPECT_FALSE(checks::margin(unsettled));
  // A converged iteration: its last pass.
  const json settled = flex_result("converged", {0.002, 0.0016, 0.0015});
  const json c = checks::evaluate(flex_criterion(0.0005, 1.0, nullptr), &settled, "");
  EXPECT_EQ(c["status"], "pass");
  EXPECT_DOUBLE_EQ(c["figures"]["margin_factor"].get<double>(), 3.0);
  EXPECT_EQ(c["figures"]["pass"], 2);
  // Divergence fails; a result without the iteration is unavailable.
  const json diverging = flex_result("divergence", {0.002});
  EXPECT_EQ(checks::evaluate(flex_criterion(0.0005, 1.0, 1), &diverging, "")["status"], "fail");
  const json rigid_only = {{"status", "ok"}, {"message", "m"}};
  EXPECT_EQ(checks::evaluate(flex_criterion(0.0005, 1.0, 1), &rigid_only, "")["status"], "unavailable");
}

// The check's flex request iterates, in metres, and stops at the pass the criterion names.
TEST(ChecksDesign, AFlexCriterionMakesTheFlexRequestIterateToThePassItNames) {
  json d = json::parse(example("aerobee150"));
  d["criteria"] = {{{"kind", "flex_cg_tolerance_margin"}, {"expected_cg_offset_m", 0.001}, {"pass", 2}}};
  const json n = json::parse(plan("checks", d.dump()).canonical_request);
  EXPECT_EQ(n["criteria"][0]["analysis"], "flex");
  EXPECT_EQ(n["analyses"]["flex"]["options"]["iterate"], true);
  EXPECT_EQ(n["analyses"]["flex"]["options"]["max_passes"], 2);
  EXPECT_EQ(n["criteria"][0]["name"], "flexible-vehicle c.g. tolerance (pass 2) >= 1 x expected offset 0.001 m");
  d["analyses"]["flex"]["options"] = {{"max_passes", 5}};  // the design's own is kept
  EXPECT_EQ(json::parse(plan("checks", d.dump()).canonical_request)["analyses"]["flex"]["options"]["max_passes"], 5);
  d["analyses"]["flex"]["options"] = {{"iterate", false}};
  EXPECT_TRUE(points_to(plan_error(d), "/analyses/flex/options/iterate"));
  d["analyses"]["flex"]["options"] = {{"tolerance", "c_m0_intercept"}};
  EXPECT_TRUE(points_to(plan_error(d), "/analyses/flex/options/tolerance"));
  d.erase("analyses");
  d["criteria"][0]["pass"] = 21;
  EXPECT_TRUE(points_to(plan_error(d), "/criteria/0/pass"));
  d["criteria"][0]["pass"] = 1;
  d["vehicle"].erase("structure");  // FLEXCOR needs the structure: the flex request's own 422
  EXPECT_TRUE(points_to(plan_error(d), "/vehicle/structure"));
}

// On the Aerobee 150 example with its thrust misalignment cut to 0.05 deg and no c.g. offset
// (as given, pass 1 finds that the fins cannot drive the spin through resonance at some
// orientation even without an offset: a zero tolerance): pass 0 of the iteration is the rigid
// vehicle, whose tolerance is /v1/cg-tolerance's own (a second analysis, with the same Gamma
// family); pass 1 is /v1/flex's first corrected pass.
TEST(ChecksDesign, RealFlexToleranceOnTheExampleAgainstTheRigidAndTheFlexEndpoints) {
  json c = json::parse(example("aerobee150"));
  c["asymmetries"]["cg_offset_m"] = 0.0;
  c["asymmetries"]["thrust_misalignment_deg"] = 0.05;
  const Reply t = run("cg-tolerance", c.dump(), Format::json);
  ASSERT_EQ(t.status, 200) << t.body.substr(0, 300);
  const double rigid = json::parse(t.body)["tolerance"]["dcg_m"];
  json f = c;
  f["options"]["iterate"] = true;
  f["options"]["max_passes"] = 1;
  const Reply fr = run("flex", f.dump(), Format::json);
  ASSERT_EQ(fr.status, 200) << fr.body.substr(0, 300);
  const json passes = json::parse(fr.body)["iteration"]["passes"];
  ASSERT_GE(passes.size(), 2u) << passes.dump().substr(0, 500);
  const double first = passes[1]["tolerance"];
  ASSERT_GT(first, 0.0) << passes.dump().substr(0, 500);
  json d = c;
  d["criteria"] = {{{"kind", "flex_cg_tolerance_margin"}, {"name", "rigid"}, {"expected_cg_offset_m", rigid / 2}, {"pass", 0}},
                   {{"kind", "flex_cg_tolerance_margin"}, {"name", "flexible"}, {"expected_cg_offset_m", first / 2}, {"min_margin_factor", 2.0}, {"pass", 1}},
                   {{"kind", "flex_cg_tolerance_margin"}, {"name", "too much"}, {"expected_cg_offset_m", first / 2}, {"min_margin_factor", 2.5}, {"pass", 1}}};
  const Reply r = run("checks", d.dump(), Format::json);
  ASSERT_EQ(r.status, 200) << r.body.substr(0, 300);
  const json res = json::parse(r.body);
  EXPECT_NEAR(res["criteria"][0]["figures"]["tolerance_m"].get<double>(), rigid, 1e-12 * rigid) << res["criteria"][0];
  EXPECT_EQ(res["criteria"][0]["status"], "pass");
  EXPECT_DOUBLE_EQ(res["criteria"][1]["figures"]["tolerance_m"].get<double>(), first);
  EXPECT_EQ(res["criteria"][1]["status"], "pass");
  EXPECT_EQ(res["criteria"][2]["status"], "fail");
  EXPECT_EQ(res["analyses"].size(), 1u);  // one flex run for the three
}

// options.plots on a design: the check has no plot of its own (a warning says so), and the
// analyses it runs get the case without it (the same canonical request as a direct run).
TEST(ChecksDesign, PlotsOptionIsTheChecksOwn) {
  json c = rollres::testing::minimal_wire_case();
  json d = c;
  d["criteria"] = {{{"kind", "no_lock_in"}}};
  d["options"] = {{"plots", true}};
  const Reply r = run("checks", d.dump(), Format::json);
  ASSERT_EQ(r.status, 200) << r.body.substr(0, 300);
  const json res = json::parse(r.body);
  EXPECT_FALSE(res.contains("plots"));
  const std::string warnings = res["provenance"]["warnings"].dump();
  EXPECT_NE(warnings.find("plots: checks has no SVG plot"), std::string::npos) << warnings;
  const json m = json::parse(run("motion", c.dump(), Format::json).body);
  EXPECT_EQ(res["analyses"]["motion"]["request_sha256"], m["provenance"]["request_sha256"]);
}

TEST(ChecksJunit, WellFormedWithOneTestcasePerCriterion) {
  json res = {{"passed", false},
              {"criteria",
               {{{"name", "peak alpha_T <= 5 deg & \"more\" <now>"}, {"kind", "max_alpha_t"}, {"status", "fail"},
                 {"message", "alpha_T reaches 7.5 deg"}, {"figures", {{"peak_alpha_t_deg", 7.5}}}},
                {{"name", "no roll lock-in"}, {"kind", "no_lock_in"}, {"status", "pass"}, {"message", "ok"}, {"figures", json::object()}},
                {{"name", "fins"}, {"kind", "fin_divergence_margin"}, {"status", "unavailable"}, {"message", "501"}, {"figures", json::object()}}}},
              {"provenance", {{"service_version", "0.1.0"}, {"request_sha256", "ab"}}}};
  // A file of this process's own: /tmp is shared by every test process on the machine.
  char name[] = "/tmp/rollres_checks_junit_XXXXXX";
  const int fd = ::mkstemp(name);
  ASSERT_GE(fd, 0);
  ::close(fd);
  const std::string path = name;
  { std::ofstream(path) << checks::junit_xml(res, "design.json"); }
  const json s = rollres::testing::junit_summary(path);
  std::remove(path.c_str());
  EXPECT_EQ(s["root"], "testsuites");
  ASSERT_EQ(s["suites"].size(), 1u);
  const json& suite = s["suites"][0];
  EXPECT_EQ(suite["name"], "design.json");
  EXPECT_EQ(suite["tests"], "3");
  EXPECT_EQ(suite["failures"], "1");
  EXPECT_EQ(suite["errors"], "1");
  ASSERT_EQ(suite["cases"].size(), 3u);
  EXPECT_EQ(suite["cases"][0]["name"], "peak alpha_T <= 5 deg & \"more\" <now>");
  EXPECT_EQ(suite["cases"][0]["outcome"], "failure");
  EXPECT_EQ(suite["cases"][0]["message"], "alpha_T reaches 7.5 deg");
  EXPECT_EQ(json::parse(suite["cases"][0]["system_out"].get<std::string>())["peak_alpha_t_deg"], 7.5);
  EXPECT_EQ(suite["cases"][1]["outcome"], "pass");
  EXPECT_EQ(suite["cases"][2]["outcome"], "error");
  EXPECT_EQ(suite["cases"][2]["classname"], "rollres.check.fin_divergence_margin");
}

}  // namespace
}  // namespace rollres::api
