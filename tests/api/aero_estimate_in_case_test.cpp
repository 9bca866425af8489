// `"aero": {"estimate": {...}}` inside a case (api/json_aero_estimate.hpp): the same as pasting
// /v1/aero/estimate's result (a second method: the pasted columns and tables give identical
// analysis results), every case analysis runs on it including the nonlinear paths, the
// generated stack's c.g. sets C_mq, and the rules that keep it one source are 422s.
#include <algorithm>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "api/dispatch.hpp"
#include "api/import_openrocket.hpp"
#include "tests/support/facade_calls.hpp"
#include "tests/support/shared_data.hpp"

namespace rollres::api {
namespace {

using json = nlohmann::json;
using testing::has_pointer;
using testing::run_json;

json imported_case(const char* file) {
  ImportInput in;
  const std::string bytes = testing::shared_openrocket_file(file);
  in.design = bytes;
  const Reply r = import_openrocket(in, {});
  EXPECT_EQ(r.status, 200) << r.body.substr(0, 500);
  return json::parse(r.body).at("case");
}

// The imported case with its aero and body-lift tables replaced by the estimate of its
// geometry on the same grid, with its c_a and x_cg.
json with_estimate(json c, double x_cg) {
  json& v = c["vehicle"];
  const json mach = v["aero"]["mach"], c_a = v["aero"]["c_a"];
  v["aero"] = {{"estimate", {{"x_cg_m", x_cg}}}, {"mach", mach}, {"c_a", c_a}};
  v.erase("nonlinear");
  return c;
}

// The pasted form: the columns and tables /v1/aero/estimate returns for that geometry.
json with_pasted_estimate(json c, double x_cg) {
  json& v = c["vehicle"];
  const json request = {{"geometry", v["geometry"]}, {"options", {{"mach", v["aero"]["mach"]}, {"x_cg_m", x_cg}}}};
  const json e = run_json("aero/estimate", request, 200);
  const json c_a = v["aero"]["c_a"];
  v["aero"] = e.at("aero");
  v["aero"]["c_a"] = c_a;
  v["nonlinear"] = e.at("nonlinear");
  return c;
}

TEST(AeroEstimateInCase, IsThePastedEstimate) {
  const json c = imported_case("A_simple_model_rocket.ork");
  const double x_cg = 0.25;
  for (const char* analysis : {"motion", "resonance"}) {
    SCOPED_TRACE(analysis);
    json a = run_json(analysis, with_estimate(c, x_cg), 200);
    json b = run_json(analysis, with_pasted_estimate(c, x_cg), 200);
    a.erase("provenance"), b.erase("provenance");  // the requests differ, the results must not
    EXPECT_EQ(a, b);
  }
}

TEST(AeroEstimateInCase, EveryCaseAnalysisRunsOnItIncludingTheNonlinearPaths) {
  json c = with_estimate(imported_case("Simulation_scripting.ork"), 1.6);
  c["asymmetries"]["cg_offset_m"] = 0.001;
  c["asymmetries"]["c_m0"] = 0.001;
  for (const char* analysis : {"motion", "resonance", "cg-tolerance"}) {
    SCOPED_TRACE(analysis);
    json request = c;
    request["options"] = {{"aero_model", "nonlinear"}};
    const json r = run_json(analysis, request, 200);
    EXPECT_EQ(r.at("provenance").at("model_variant"), "nonlinear");
  }
  json sweep = c;
  sweep["options"] = {{"sweep", {{"parameter", "c_m0"}, {"from", 0.0}, {"to", 0.002}, {"count", 2}}},
                      {"variants", {"rigid_linear", "rigid_nonlinear"}}};
  run_json("contours", sweep, 200);
  run_json("aero/estimate", c, 200);
}

TEST(AeroEstimateInCase, TheGeneratedStacksCgSetsPitchDamping) {
  // The Aerobee 150 example flies a generated trajectory; its geometry has no length (no
  // body lift, no drag), so its c_a goes with the estimate.
  json ex = json::parse(example("aerobee150"));
  const json mach = ex["vehicle"]["aero"]["mach"], c_a = ex["vehicle"]["aero"]["c_a"];
  json defaulted = ex;
  defaulted["vehicle"]["aero"] = {{"estimate", json::object()}, {"mach", mach}, {"c_a", c_a}};
  json tables = ex;
  tables["options"] = {{"include_case_tables", true}};
  const json traj = run_json("trajectory", tables, 200);
  const json& x_cg = traj.at("case_tables").at("mass").at("x_cg_m");
  double mean = 0;
  for (const auto& x : x_cg) mean += x.get<double>();
  mean /= static_cast<double>(x_cg.size());
  for (const char* interference : {"barrowman", "slender_body"}) {
    SCOPED_TRACE(interference);
    json model = defaulted;
    model["vehicle"]["aero"]["estimate"]["interference"] = interference;
    json given = model;
    given["vehicle"]["aero"]["estimate"]["x_cg_m"] = mean;
    json a = run_json("resonance", model, 200), b = run_json("resonance", given, 200);
    a.erase("provenance"), b.erase("provenance");
    EXPECT_EQ(a, b);
  }
  // The option reaches the columns: the carry-over raises C_Na.
  json slender = defaulted;
  slender["vehicle"]["aero"]["estimate"]["interference"] = "slender_body";
  EXPECT_NE(run_json("resonance", slender, 200).at("points"), run_json("resonance", defaulted, 200).at("points"));
}

TEST(AeroEstimateInCase, OneSourcePerColumnAndTable) {
  const json c = with_estimate(imported_case("A_simple_model_rocket.ork"), 0.25);
  auto expect_422_at = [](const json& request, const std::string& pointer) {
    const json p = run_json("motion", request, 422);
    EXPECT_TRUE(has_pointer(p, pointer)) << p.dump().substr(0, 600);
  };
  json twice = c;
  twice["vehicle"]["aero"]["c_n_alpha_per_rad"] = twice["vehicle"]["aero"]["c_a"];
  expect_422_at(twice, "/vehicle/aero/c_n_alpha_per_rad");
  json no_geometry = c;
  no_geometry["vehicle"].erase("geometry");
  expect_422_at(no_geometry, "/vehicle/geometry");
  json other_reference = c;
  other_reference["vehicle"]["reference_diameter_m"] = 0.03;
  expect_422_at(other_reference, "/vehicle/geometry/reference_diameter_m");
  json no_grid = c;
  no_grid["vehicle"]["aero"].erase("mach");
  expect_422_at(no_grid, "/vehicle/aero/c_a");
  json tables = c;
  tables["vehicle"]["nonlinear"] = {{"c_n", {{"angle_deg", {0, 10}}, {"mach", {0, 1}}, {"values", {{0, 0}, {1, 1}}}}}};
  expect_422_at(tables, "/vehicle/nonlinear/c_n");
  json bad_option = c;
  bad_option["vehicle"]["aero"]["estimate"]["roll_model"] = "magic";
  expect_422_at(bad_option, "/vehicle/aero/estimate/roll_model");
  // Induced tables may go beside the estimated ones.
  json induced = c;
  induced["vehicle"]["nonlinear"] = {{"c_li", {{"angle_deg", {0, 10}}, {"mach", {0, 1}}, {"values", {{0, 0}, {0.01, 0.01}}}}}};
  run_json("motion", induced, 200);
}

// A broken geometry is reported once, whichever reader finds it (the estimate in the case, and
// any other reader of vehicle/geometry): a field the reader refuses, and a rule of the whole
// geometry (core::validate).
TEST(AeroEstimateInCase, ABadGeometryIsReportedOnce) {
  const json c = with_estimate(imported_case("A_simple_model_rocket.ork"), 0.25);
  auto expect_once = [](const json& request, const std::string& pointer) {
    const json p = run_json("motion", request, 422);
    const std::vector<std::string> all = testing::pointers(p);
    EXPECT_EQ(std::count(all.begin(), all.end(), pointer), 1) << p.dump().substr(0, 800);
    EXPECT_EQ(all.size(), 1u) << p.dump().substr(0, 800);
  };
  json bad_field = c;
  bad_field["vehicle"]["geometry"]["fins"][0]["span_m"] = -0.01;
  expect_once(bad_field, "/vehicle/geometry/fins/0/span_m");
  json bad_rule = c;
  bad_rule["vehicle"]["geometry"]["length_m"] = 0.01;  // shorter than the nose
  expect_once(bad_rule, "/vehicle/geometry/length_m");
}

}  // namespace
}  // namespace rollres::api
