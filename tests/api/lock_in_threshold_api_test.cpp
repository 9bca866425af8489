// POST /v1/lock-in-threshold through the facade (api::plan, run_shard, combine, run):
// - at constant conditions, started in the steady resonant state, the threshold brackets the
//   steady tolerance that /v1/cg-tolerance gives for the same case and form (a second method:
//   the motion against the steady requirement), within the 2% bisection tolerance;
// - on the bundled Aerobee 150 example every orientation's threshold is at least the steady
//   tolerance, or the orientation says where and why it is not;
// - shards run in any order combine to the same result, a cancelled job keeps its finished
//   orientations, and bad options are 422s with pointers.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <sstream>
#include <nlohmann/json.hpp>
#include <string>

#include "api/dispatch.hpp"
#include "tests/support/facade_calls.hpp"
#include "tests/support/lock_in_wire_case.hpp"

namespace rollres::api {
namespace {

using json = nlohmann::json;
using rollres::testing::has_pointer;
using rollres::testing::lock_in_case_json;

// Runs released from the steady resonant state for 400 s; locked_in only when the spin is
// still at resonance at the end (lock_in_duration_s = the window).
json released_motion() {
  return {{"t_start_s", 0}, {"t_end_s", 400}, {"initial", {{"start", "steady_resonant"}}}, {"lock_in_duration_s", 400}};
}

json run_threshold(const json& body) { return rollres::testing::run_json("lock-in-threshold", body, 200); }

TEST(LockInThresholdApi, AtConstantConditionsItBracketsTheSteadyTolerance) {
  json cg = lock_in_case_json();
  cg["options"] = {{"aero_model", "linear"}, {"gamma_family_deg", {0}}};
  const json steady = rollres::testing::run_json("cg-tolerance", cg, 200);
  ASSERT_EQ(steady.at("status"), "ok") << steady.at("message");
  const double tol = steady.at("tolerance").at("dcg_m");
  EXPECT_NEAR(tol, 0.021832, 1e-3 * 0.021832);  // the hand calculation (tests/core/motion_test.cpp)
  const double relative = steady.at("tolerance").at("cg_orientation_relative_deg");

  json body = lock_in_case_json();
  body["options"]["orientations_deg"] = {relative};
  body["options"]["motion"] = released_motion();
  const json r = run_threshold(body);
  EXPECT_EQ(r.at("status"), "completed");
  EXPECT_DOUBLE_EQ(r.at("steady").at("tolerance_m").get<double>(), tol);
  ASSERT_EQ(r.at("orientations").size(), 1u);
  const json& o = r.at("orientations")[0];
  ASSERT_EQ(o.at("status"), "found") << o.at("message");
  const double hi = o.at("threshold_m"), lo = o.at("below_m");
  EXPECT_LE(hi - lo, 0.02 * hi);
  EXPECT_LE(lo, tol);
  EXPECT_GE(hi, tol);
  EXPECT_EQ(o.at("above").at("verdict"), "locked_in");
  EXPECT_EQ(o.at("below").at("verdict"), "passes_through");
  EXPECT_EQ(o.at("run_count").get<std::size_t>(), o.at("runs").size());
  EXPECT_LE(o.at("run_count").get<long>(), o.at("max_runs").get<long>());
  EXPECT_NEAR(r.at("worst").at("ratio_to_steady").get<double>(), hi / tol, 1e-12);
  EXPECT_EQ(r.at("runs"), o.at("run_count"));
}

// The Aerobee 150 example: 12 orientations from its trim direction.
TEST(LockInThresholdApi, OnTheExampleTheThresholdIsAtLeastTheSteadyToleranceOrSaysWhy) {
  json body = json::parse(example("aerobee150"));
  body["options"] = {{"aero_model", "linear"}};
  const json r = run_threshold(body);
  EXPECT_EQ(r.at("status"), "completed");
  ASSERT_EQ(r.at("orientations").size(), 12u);
  const json& steady = r.at("steady");
  int explained = 0;
  for (const json& o : r.at("orientations")) {
    ASSERT_NE(o.at("status"), "integrator_failed") << o.at("message");
    if (!o.at("threshold_m").is_number()) {
      EXPECT_EQ(o.at("status"), "no_lock_in_below") << o.dump();
      continue;
    }
    if (steady.at("tolerance_m").is_number() && o.at("threshold_m").get<double>() >= steady.at("tolerance_m").get<double>()) {
      EXPECT_TRUE(o.at("below_steady").is_null());
      continue;
    }
    const json& why = o.at("below_steady");
    ASSERT_TRUE(why.is_object()) << o.dump();
    EXPECT_TRUE(why.at("time_s").is_number());
    EXPECT_FALSE(why.at("message").get<std::string>().empty());
    ++explained;
  }
  EXPECT_EQ(r.at("steady_is_conservative").get<bool>(), explained == 0);
  ASSERT_TRUE(r.at("worst").is_object()) << r.at("message");
  std::printf("aerobee150: %s\n", r.at("message").get<std::string>().c_str());
}

TEST(LockInThresholdApi, ShardsInAnyOrderCombineToTheSameResult) {
  json body = lock_in_case_json();
  body["options"]["orientations"] = 3;
  body["options"]["motion"] = released_motion();
  body["options"]["motion"]["t_end_s"] = 100;
  body["options"]["motion"]["lock_in_duration_s"] = 100;
  const Plan p = plan("lock-in-threshold", body.dump());
  ASSERT_EQ(p.shards, 3u);
  std::vector<std::string> forward(3), backward(3);
  for (std::size_t i = 0; i < 3; ++i) forward[i] = run_shard(p, i, {});
  for (std::size_t i = 3; i-- > 0;) backward[i] = run_shard(p, i, {});
  const Reply a = combine(p, forward, Format::json), b = combine(p, backward, Format::json);
  ASSERT_EQ(a.status, 200) << a.body.substr(0, 400);
  EXPECT_EQ(a.body, b.body);
  // Cancelled after the first: the finished orientation is kept, the result is partial.
  std::vector<std::string> first{forward[0], "", ""};
  const json partial = json::parse(combine(p, first, Format::json, true).body);
  EXPECT_EQ(partial.at("status"), "partial");
  EXPECT_EQ(partial.at("orientations").size(), 1u);
  // CSV: one row per orientation; SVG: the threshold against orientation.
  const Reply csv = combine(p, forward, Format::csv);
  ASSERT_EQ(csv.status, 200);
  std::size_t lines = 0;
  for (char ch : csv.body) lines += ch == '\n';
  EXPECT_EQ(lines, 4u);
  const Reply svg = combine(p, forward, Format::svg);
  ASSERT_EQ(svg.status, 200);
  EXPECT_NE(svg.body.find("steady tolerance"), std::string::npos);
}

TEST(LockInThresholdApi, ACancelledShardStopsWithoutAThreshold) {
  json body = lock_in_case_json();
  body["options"]["orientations"] = 1;
  body["options"]["motion"] = released_motion();
  const Plan p = plan("lock-in-threshold", body.dump());
  std::atomic<bool> cancel{true};
  RunContext ctx;
  ctx.cancel = &cancel;
  const json s = json::parse(run_shard(p, 0, ctx));
  EXPECT_EQ(s.at("status"), "cancelled");
  EXPECT_TRUE(s.at("threshold_m").is_null());
  EXPECT_LE(s.at("run_count").get<long>(), 1);
}

TEST(LockInThresholdApi, BadOptionsAre422WithPointers) {
  struct Bad {
    const char* pointer;
    json options;
  };
  const std::vector<Bad> bad = {
      {"/options/relative_tolerance", {{"relative_tolerance", -0.02}}},
      {"/options/relative_tolerance", {{"relative_tolerance", 0}}},
      {"/options/relative_tolerance", {{"relative_tolerance", "2%"}}},
      {"/options/max_offset_m", {{"max_offset_m", 0}}},
      {"/options/max_offset_m", {{"max_offset_m", -0.01}}},
      {"/options/min_offset_m", {{"min_offset_m", 0.5}, {"max_offset_m", 0.1}}},
      {"/options/orientations", {{"orientations", 0}}},
      {"/options/orientations", {{"orientations", 100000}}},
      {"/options/orientations", {{"orientations", 4}, {"orientations_deg", {0, 90}}}},
      {"/options/orientations_deg/1", {{"orientations_deg", {0, 1e9}}}},
      {"/options/growth", {{"growth", 1.0}}},
      {"/options/alpha_t_limit_deg", {{"alpha_t_limit_deg", -5}}},
      {"/options/motion/hold_spin", {{"motion", {{"hold_spin", true}}}}},
      {"/options/motion/alpha_t_limit_deg", {{"motion", {{"alpha_t_limit_deg", 10}}}}},
      {"/options/motion/t_end_s", {{"motion", {{"t_end_s", 1e6}}}}},
      {"/options/cg_tolerance/dcg_form", {{"cg_tolerance", {{"dcg_form", "guess"}}}}},
  };
  for (const Bad& b : bad) {
    json body = lock_in_case_json();
    body["options"] = b.options;
    const json problem = rollres::testing::run_json("lock-in-threshold", body, 422);
    EXPECT_TRUE(has_pointer(problem, b.pointer)) << b.options.dump() << " -> " << problem.dump();
  }
  // A NaN literal (the reader takes it) is named like any other bad number.
  json body = lock_in_case_json();
  body["options"] = {{"relative_tolerance", "@"}};
  std::string text = body.dump();
  text.replace(text.find("\"@\""), 3, "NaN");
  const Reply nan = run("lock-in-threshold", text, Format::json);
  EXPECT_EQ(nan.status, 422) << nan.body;
  EXPECT_TRUE(has_pointer(json::parse(nan.body), "/options/relative_tolerance")) << nan.body;
}

// /v1/contours with verify.mode threshold: at constant conditions (released from the steady
// resonant state) the dynamic contour brackets the steady one at every magnitude, and each
// point's search is the one /v1/lock-in-threshold makes at that orientation.
TEST(LockInThresholdApi, ContoursThresholdModeBracketsTheSteadyContour) {
  json body = lock_in_case_json();
  body["options"]["sweep"] = {{"parameter", "c_m0"}, {"values", {0.01, 0.02}}};
  body["options"]["variants"] = {"rigid_linear"};
  body["options"]["verify"] = {{"enabled", true}, {"mode", "threshold"}, {"threshold", {{"motion", released_motion()}}}};
  const json r = rollres::testing::run_json("contours", body, 200);
  const json& pts = r.at("contours").at("rigid_linear");
  ASSERT_EQ(pts.size(), 2u);
  for (const json& p : pts) {
    ASSERT_TRUE(p.at("dcg_allow_m").is_number()) << p.dump();
    const double steady = p.at("dcg_allow_m");
    const json& t = p.at("threshold");
    ASSERT_EQ(t.at("status"), "found") << t.dump();
    const double hi = t.at("threshold_m"), lo = t.at("below_m");
    EXPECT_LE(hi - lo, 0.02 * hi);
    EXPECT_LE(lo, steady) << p.dump();
    EXPECT_GE(hi, steady) << p.dump();
    EXPECT_FALSE(p.contains("verification"));
  }
  // The larger trim needs the smaller offset (docs/physics.md §4: K1 grows with the trim).
  EXPECT_GT(pts[0].at("dcg_allow_m").get<double>(), pts[1].at("dcg_allow_m").get<double>());
  const Reply svg = run("contours", body.dump(), Format::svg);
  ASSERT_EQ(svg.status, 200);
  EXPECT_NE(svg.body.find("rigid_linear dynamic threshold"), std::string::npos);
  // The CSV has the dynamic contour beside the steady one: each row's threshold, status and
  // ratio are the JSON point's.
  const Reply csv = render("contours", r.dump(), Format::csv);
  ASSERT_EQ(csv.status, 200);
  std::istringstream lines(csv.body);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "c_m0,dcg_allow_m[rigid_linear],time_s[rigid_linear],status[rigid_linear],"
                  "dynamic_threshold_m[rigid_linear],dynamic_status[rigid_linear],dynamic_ratio_to_steady[rigid_linear]");
  for (const json& p : pts) {
    ASSERT_TRUE(std::getline(lines, line));
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 7u) << line;
    const json& t = p.at("threshold");
    EXPECT_NEAR(std::stod(cells[4]), t.at("threshold_m").get<double>(), 1e-9 * t.at("threshold_m").get<double>());
    EXPECT_EQ(cells[5], t.at("status").get<std::string>());
    EXPECT_NEAR(std::stod(cells[6]), t.at("ratio_to_steady").get<double>(), 1e-9);
  }
  // verify.threshold without mode threshold, and an unknown mode, are 422s.
  body["options"]["verify"].erase("mode");
  EXPECT_TRUE(has_pointer(rollres::testing::run_json("contours", body, 422), "/options/verify/threshold"));
  body["options"]["verify"]["mode"] = "guess";
  EXPECT_TRUE(has_pointer(rollres::testing::run_json("contours", body, 422), "/options/verify/mode"));
}

}  // namespace
}  // namespace rollres::api
