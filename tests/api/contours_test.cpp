// The contour sweep against a second method: every point equals a /v1/cg-tolerance run at
// that magnitude; shards run one by one combine to the same result as one run; a cancelled
// sweep keeps its finished magnitudes; bad sweeps are 422 with pointers.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "api/dispatch.hpp"
#include "api/errors.hpp"

namespace rollres::api {
namespace {

using json = nlohmann::json;

json sweep_case(json sweep) {
  json c = json::parse(example("aerobee150"));
  c["options"] = {{"sweep", std::move(sweep)}};
  return c;
}

TEST(Contours, EveryPointEqualsTheCgToleranceAtThatMagnitude) {
  const json req = sweep_case({{"parameter", "c_m0"}, {"values", {0.0, 0.002, 0.006}}});
  const Reply r = run("contours", req.dump(), Format::json);
  ASSERT_EQ(r.status, 200) << r.body.substr(0, 400);
  const json result = json::parse(r.body);
  const json& pts = result.at("contours").at("rigid_linear");
  ASSERT_EQ(pts.size(), 3u);
  for (const json& p : pts) {
    json cg = json::parse(example("aerobee150"));
    cg["asymmetries"]["c_m0"] = p.at("magnitude");
    cg["asymmetries"]["cg_offset_m"] = 0.0;
    cg["options"] = {{"aero_model", "linear"}};
    const Reply c = run("cg-tolerance", cg.dump(), Format::json);
    ASSERT_EQ(c.status, 200) << c.body.substr(0, 400);
    const json t = json::parse(c.body);
    EXPECT_EQ(p.at("status"), t.at("status"));
    if (t.at("tolerance").is_null()) {
      EXPECT_TRUE(p.at("dcg_allow_m").is_null());
    } else {
      EXPECT_DOUBLE_EQ(p.at("dcg_allow_m").get<double>(), t.at("tolerance").at("dcg_m").get<double>());
      EXPECT_DOUBLE_EQ(p.at("time_s").get<double>(), t.at("tolerance").at("time_s").get<double>());
    }
  }
  EXPECT_EQ(result.at("provenance").at("options").at("sweep").at("values").size(), 3u);
}

// options.cg_tolerance.dcg_form reaches the sweep: a point equals /v1/cg-tolerance with the
// same form, and the seed's linear form is warned about.
TEST(Contours, DcgFormReachesTheSweep) {
  json req = sweep_case({{"parameter", "c_m0"}, {"values", {0.002, 0.006}}});
  req["options"]["cg_tolerance"] = {{"dcg_form", "seed_linear"}, {"gamma_family_deg", {0}}};
  req["options"]["aero_model"] = "linear";
  const Reply r = run("contours", req.dump(), Format::json);
  ASSERT_EQ(r.status, 200) << r.body.substr(0, 400);
  const json result = json::parse(r.body);
  EXPECT_EQ(result.at("provenance").at("options").at("cg_tolerance").at("dcg_form"), "seed_linear");
  bool warned = false;
  for (const auto& w : result.at("provenance").at("warnings")) warned |= w.get<std::string>().find("seed_linear") != std::string::npos;
  EXPECT_TRUE(warned);
  const json& p = result.at("contours").at("rigid_linear").at(1);
  json cg = json::parse(example("aerobee150"));
  cg["asymmetries"]["c_m0"] = p.at("magnitude");
  cg["asymmetries"]["cg_offset_m"] = 0.0;
  cg["options"] = {{"aero_model", "linear"}, {"dcg_form", "seed_linear"}, {"gamma_family_deg", {0}}};
  const json t = json::parse(run("cg-tolerance", cg.dump(), Format::json).body);
  EXPECT_EQ(p.at("status"), t.at("status"));
  ASSERT_FALSE(t.at("tolerance").is_null());
  EXPECT_DOUBLE_EQ(p.at("dcg_allow_m").get<double>(), t.at("tolerance").at("dcg_m").get<double>());
}

TEST(Contours, ShardsOneByOneCombineToTheSameResult) {
  const json req = sweep_case({{"parameter", "thrust_misalignment_deg"}, {"from", 0.0}, {"to", 0.3}, {"count", 4}});
  const Plan p = plan("contours", req.dump());
  ASSERT_EQ(p.shards, 4u);
  std::vector<std::string> shards(p.shards);
  for (std::size_t i = p.shards; i-- > 0;) shards[i] = run_shard(p, i, {});  // out of order
  const Reply pieced = combine(p, shards, Format::json);
  const Reply whole = run("contours", req.dump(), Format::json);
  ASSERT_EQ(whole.status, 200);
  json a = json::parse(pieced.body), b = json::parse(whole.body);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.at("parameter"), "thrust_misalignment_deg");
  // The CSV has a header and one row per magnitude.
  const Reply csv = render("contours", whole.body, Format::csv);
  EXPECT_EQ(std::count(csv.body.begin(), csv.body.end(), '\n'), 5);
  EXPECT_EQ(csv.body.find("dynamic"), std::string::npos);  // the dynamic columns are verify.mode threshold's
}

TEST(Contours, CancelledSweepKeepsFinishedMagnitudes) {
  const json req = sweep_case({{"parameter", "c_m0"}, {"from", 0.0}, {"to", 0.004}, {"count", 5}});
  const Plan p = plan("contours", req.dump());
  std::vector<std::string> shards(p.shards);
  shards[0] = run_shard(p, 0, {});
  shards[1] = run_shard(p, 1, {});
  const json r = json::parse(combine(p, shards, Format::json, true).body);
  EXPECT_EQ(r.at("status"), "partial");
  EXPECT_EQ(r.at("magnitudes_done"), 2);
  EXPECT_EQ(r.at("contours").at("rigid_linear").size(), 2u);
  EXPECT_TRUE(r.at("provenance").at("partial").get<bool>());
}

TEST(Contours, VerificationRunsReportVerdicts) {
  json req = sweep_case({{"parameter", "c_m0"}, {"values", {0.001, 0.002}}});
  req["options"]["verify"] = {{"enabled", true}, {"output_interval_s", 1.0}};
  const Reply r = run("contours", req.dump(), Format::json);
  ASSERT_EQ(r.status, 200) << r.body.substr(0, 300);
  for (const json& p : json::parse(r.body).at("contours").at("rigid_linear")) {
    if (!p.at("dcg_allow_m").is_number() || p.at("dcg_allow_m").get<double>() <= 0) continue;
    ASSERT_TRUE(p.contains("verification"));
    ASSERT_EQ(p.at("verification").size(), 2u);
    // Inside the equilibrium contour the vehicle must pass through (the seed's
    // "conservative" statement): no steady lock-in exists below dcg_req.
    const json& inside = p.at("verification")[0];
    EXPECT_LT(inside.at("factor").get<double>(), 1.0);
    EXPECT_NE(inside.at("verdict"), "locked_in") << p.dump();
  }
}

// A structure stiffened a million times with no slop has no elastic corrections to speak
// of: the elastic contour equals the rigid one of the same aerodynamics (FLEXCOR's
// infinitely-stiff limit; the example has induced tables, so both are nonlinear).
TEST(Contours, ElasticVariantOfAStiffStructureEqualsTheRigidContour) {
  json req = sweep_case({{"parameter", "c_m0"}, {"values", {0.0, 0.002}}});
  req["options"]["variants"] = {"rigid_nonlinear", "elastic"};
  json& st = req["vehicle"]["structure"];
  for (json& seg : st["segments"])
    for (const char* k : {"ei_y_n_m2", "ei_z_n_m2", "gj_n_m2"}) seg[k] = seg[k].get<double>() * 1e6;
  for (json& j : st["joints"]) {
    j["k_y_n_m_rad"] = j["k_y_n_m_rad"].get<double>() * 1e6;
    j["k_z_n_m_rad"] = j["k_z_n_m_rad"].get<double>() * 1e6;
    j["slop_deg"] = 0.0;
  }
  const Reply r = run("contours", req.dump(), Format::json);
  ASSERT_EQ(r.status, 200) << r.body.substr(0, 400);
  const json res = json::parse(r.body);
  const json& rigid = res.at("contours").at("rigid_nonlinear");
  const json& elastic = res.at("contours").at("elastic");
  ASSERT_EQ(rigid.size(), elastic.size());
  for (std::size_t i = 0; i < rigid.size(); ++i) {
    ASSERT_TRUE(rigid[i].at("dcg_allow_m").is_number());
    ASSERT_TRUE(elastic[i].at("dcg_allow_m").is_number()) << elastic[i].dump();
    EXPECT_NEAR(elastic[i].at("dcg_allow_m").get<double>(), rigid[i].at("dcg_allow_m").get<double>(),
                1e-4 * rigid[i].at("dcg_allow_m").get<double>());
    EXPECT_TRUE(elastic[i].contains("flexcor"));
  }
  ASSERT_EQ(res.at("intercept_changes").size(), 1u);
  EXPECT_EQ(res.at("intercept_changes")[0].at("variant"), "elastic");
}

// The example's jointed, slack structure moves the contour: the elastic vehicle needs a
// different offset to hold resonance (the direction is what FLEXCOR reports).
TEST(Contours, ElasticVariantOfTheExampleStructureDiffersFromRigid) {
  json req = sweep_case({{"parameter", "c_m0"}, {"values", {0.0, 0.002}}});
  req["options"]["variants"] = {"rigid_linear", "elastic"};
  const Reply r = run("contours", req.dump(), Format::json);
  ASSERT_EQ(r.status, 200) << r.body.substr(0, 400);
  const json res = json::parse(r.body);
  const json& a = res.at("contours").at("rigid_linear")[0];
  const json& b = res.at("contours").at("elastic")[0];
  ASSERT_TRUE(a.at("dcg_allow_m").is_number() && b.at("dcg_allow_m").is_number()) << b.dump();
  EXPECT_GT(std::fabs(b.at("dcg_allow_m").get<double>() - a.at("dcg_allow_m").get<double>()),
            1e-3 * a.at("dcg_allow_m").get<double>());
}

// The elastic variant runs the RPM-FLEXCOR passes of /v1/flex for the same case iterated
// (the contour's magnitude, no c.g. offset) and ends where they end: the same status, number
// of passes and last tolerance (the iteration's DELCG takes the family {0}, so the contour's
// does too). On the recalibrated example the passes do not settle: FLEXCOR at the time that
// sets the rigid tolerance (a resonant trim near its 15 deg bound) gives large slop corrections.
TEST(Contours, ElasticVariantRunsTheIterationAsFlexDoes) {
  json req = sweep_case({{"parameter", "c_m0"}, {"values", {0.0005, 0.001}}});
  req["options"]["variants"] = {"elastic"};
  req["options"]["cg_tolerance"] = {{"gamma_family_deg", {0}}};
  const json res = json::parse(run("contours", req.dump(), Format::json).body);
  const json& p = res.at("contours").at("elastic")[0];
  json flex = json::parse(example("aerobee150"));
  flex["asymmetries"]["c_m0"] = 0.0005;
  flex["asymmetries"]["cg_offset_m"] = 0.0;
  flex["options"] = {{"iterate", true}, {"gamma_family_deg", {0}}};  // the contour's family
  const json f = json::parse(run("flex", flex.dump(), Format::json).body);
  EXPECT_EQ(p.at("flexcor").at("iteration_status"), f.at("iteration").at("status")) << p.dump();
  const double last = f.at("iteration").at("passes").back().at("tolerance").get<double>();
  EXPECT_EQ(p.at("flexcor").at("passes"), f.at("iteration").at("passes").size());
  EXPECT_NEAR(p.at("dcg_allow_m").get<double>(), last, 1e-9 * last);
}

TEST(Contours, ElasticVariantCouplesTheFinsAsFlexDoes) {
  // Soft fins (vehicle.fin_structure) reach the contour's FLEXCOR passes as they reach
  // /v1/flex: the same allowable offset as the last pass of the same iteration there.
  const json fins = json::parse(R"({
    "root_chord_m": 0.99, "tip_chord_m": 0.69, "span_m": 0.41, "sweep_m": 0.3, "root_thickness_m": 0.012,
    "elastic_axis_chord_fraction": 0.4,
    "torque_box": {"root_width_m": 0.3, "tip_width_m": 0.3, "root_depth_m": 0.012, "tip_depth_m": 0.012,
                   "gj_root_n_m2": 4000, "ei_root_n_m2": 12000}
  })");
  json req = sweep_case({{"parameter", "c_m0"}, {"values", {0.0005, 0.001}}});
  req["options"]["variants"] = {"elastic"};
  req["options"]["cg_tolerance"] = {{"gamma_family_deg", {0}}};  // and /v1/flex's below
  const json plain = json::parse(run("contours", req.dump(), Format::json).body);
  req["vehicle"]["fin_structure"] = fins;
  const json res = json::parse(run("contours", req.dump(), Format::json).body);
  const json& p = res.at("contours").at("elastic")[0];
  json flex = json::parse(example("aerobee150"));
  flex["vehicle"]["fin_structure"] = fins;
  flex["asymmetries"]["c_m0"] = 0.0005;
  flex["asymmetries"]["cg_offset_m"] = 0.0;
  flex["options"] = {{"iterate", true}, {"gamma_family_deg", {0}}};  // the contour's family
  const json f = json::parse(run("flex", flex.dump(), Format::json).body);
  ASSERT_TRUE(f.at("correction").at("fins").at("applied").get<bool>());
  ASSERT_LT(f.at("correction").at("fins").at("lift_effectiveness").get<double>(), 0.999);
  const double last = f.at("iteration").at("passes").back().at("tolerance").get<double>();
  EXPECT_EQ(p.at("flexcor").at("passes"), f.at("iteration").at("passes").size());
  EXPECT_NEAR(p.at("dcg_allow_m").get<double>(), last, 1e-9 * last);
  EXPECT_NE(p.at("dcg_allow_m"), plain.at("contours").at("elastic")[0].at("dcg_allow_m"));  // the fins matter
}

ApiError plan_error(const json& req) {
  try {
    (void)plan("contours", req.dump());
  } catch (const ApiError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted " << req.dump().substr(0, 200);
  return ApiError(ErrorCode::internal, "none");
}

bool points_to(const ApiError& e, const std::string& ptr) {
  return std::any_of(e.errors().begin(), e.errors().end(), [&](const FieldError& f) { return f.pointer == ptr; });
}

TEST(Contours, FlexcorOptionsReachTheElasticVariantAsInFlex) {
  // options.flexcor takes /v1/flex's model and pass options: with slop off and two passes,
  // the contour's allowable equals the last pass of the same /v1/flex iteration.
  json req = sweep_case({{"parameter", "c_m0"}, {"values", {0.0005, 0.001}}});
  req["options"]["variants"] = {"elastic"};
  req["options"]["flexcor"] = {{"slop", false}, {"max_passes", 2}, {"min_elements", 40}};
  req["options"]["cg_tolerance"] = {{"gamma_family_deg", {0}}};  // and /v1/flex's below
  const json res = json::parse(run("contours", req.dump(), Format::json).body);
  const json& p = res.at("contours").at("elastic")[0];
  EXPECT_EQ(res.at("provenance").at("options").at("flexcor").at("slop"), false);
  json flex = json::parse(example("aerobee150"));
  flex["asymmetries"]["c_m0"] = 0.0005;
  flex["asymmetries"]["cg_offset_m"] = 0.0;
  flex["options"] = {{"iterate", true}, {"slop", false}, {"max_passes", 2}, {"min_elements", 40}, {"gamma_family_deg", {0}}};
  const json f = json::parse(run("flex", flex.dump(), Format::json).body);
  EXPECT_EQ(f.at("iteration").at("passes").size(), 3u);  // the rigid pass and two
  EXPECT_EQ(p.at("flexcor").at("passes"), 3);
  const double last = f.at("iteration").at("passes").back().at("tolerance").get<double>();
  EXPECT_NEAR(p.at("dcg_allow_m").get<double>(), last, 1e-9 * last);
  // Without the elastic variant, options.flexcor is a 422 that says why.
  json rigid = req;
  rigid["options"]["variants"] = {"rigid_linear"};
  EXPECT_TRUE(points_to(plan_error(rigid), "/options/flexcor"));
  json bad = req;
  bad["options"]["flexcor"] = {{"max_passes", 0}};
  EXPECT_TRUE(points_to(plan_error(bad), "/options/flexcor/max_passes"));
}

TEST(Contours, BadSweepsAre422WithPointers) {
  json no_sweep = json::parse(example("aerobee150"));
  no_sweep["options"] = json::object();
  EXPECT_TRUE(points_to(plan_error(no_sweep), "/options/sweep"));
  EXPECT_TRUE(points_to(plan_error(sweep_case({{"values", {0.002, 0.001}}})), "/options/sweep/values/1"));
  EXPECT_TRUE(points_to(plan_error(sweep_case({{"from", 0.0}, {"to", 0.01}, {"count", 100000}})), "/options/sweep/count"));
  EXPECT_TRUE(points_to(plan_error(sweep_case({{"parameter", "mass"}, {"values", {0, 1}}})), "/options/sweep/parameter"));
  json elastic = sweep_case({{"values", {0.0, 0.001}}});
  elastic["options"]["variants"] = {"elastic"};
  elastic["vehicle"].erase("structure");
  EXPECT_TRUE(points_to(plan_error(elastic), "/vehicle/structure"));
  json unknown = sweep_case({{"values", {0.0, 0.001}}});
  unknown["options"]["variants"] = {"plastic"};
  EXPECT_TRUE(points_to(plan_error(unknown), "/options/variants/0"));
  json bad_cg = sweep_case({{"values", {0.0, 0.001}}});
  bad_cg["options"]["cg_tolerance"] = {{"criterion", "maximum"}};
  EXPECT_TRUE(points_to(plan_error(bad_cg), "/options/cg_tolerance/criterion"));
}

}  // namespace
}  // namespace rollres::api
