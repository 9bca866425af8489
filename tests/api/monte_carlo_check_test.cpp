// `rollres check`'s max_lock_in_probability: gated on the upper bound of Wilson's interval at
// the criterion's confidence (scipy's values), with samples without a verdict counted as
// lock-ins; a partial Monte Carlo is unavailable; the whole check runs through the facade.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "api/checks.hpp"
#include "api/dispatch.hpp"
#include "tests/support/facade_calls.hpp"

namespace rollres::api {
namespace {

using json = nlohmann::json;

// A normal distribution, its parameters in `unit` ("_m", "_deg" or "").
json normal(double mean, double sigma, const std::string& unit = "") {
  return {{"distribution", "normal"}, {"mean" + unit, mean}, {"sigma" + unit, sigma}};
}

json design(const json& criterion, long samples) {
  json d = json::parse(example("aerobee150"));
  d["options"] = {{"aero_model", "linear"}};
  d["criteria"] = json::array({criterion});
  const json dispersions = {{"cg_offset", {{"y", normal(0.0, 0.003, "_m")}, {"z", normal(0.0, 0.003, "_m")}}}};
  const json options = {{"samples", samples}, {"shard_size", 4}, {"dispersions", dispersions}};
  d["analyses"] = {{"monte-carlo", {{"options", options}}}};
  return d;
}

json normalized_criterion(const json& criterion) {
  const Plan p = plan("checks", design(criterion, 8).dump());
  return json::parse(p.canonical_request)["criteria"][0];
}

json mc_result(long locked, long evaluated, long samples, const std::string& status = "completed") {
  return {{"status", status},
          {"message", "every sample was run"},
          {"samples_done", samples},
          {"lock_in_probability", {{"locked_in", locked}, {"evaluated", evaluated}}}};
}

// scipy.stats.binomtest(k, n).proportion_ci(c, 'wilson').high
TEST(MonteCarloCheck, GatesOnTheUpperBoundCountingFailuresAsLockIns) {
  const json c95 = normalized_criterion({{"kind", "max_lock_in_probability"}, {"max_probability", 0.02}});
  EXPECT_EQ(c95["confidence"], 0.95);
  EXPECT_EQ(c95["analysis"], "monte-carlo");
  {
    const json r = mc_result(0, 300, 300);  // upper 0.0126429712245
    const json e = checks::evaluate(c95, &r, "");
    EXPECT_EQ(e["status"], "pass") << e.dump();
    EXPECT_NEAR(e["figures"]["upper_bound"].get<double>(), 0.0126429712245, 1e-11);
  }
  {
    const json r = mc_result(0, 300, 305);  // 5 without a verdict: wilson(5, 305) upper 0.0377952554036
    const json e = checks::evaluate(c95, &r, "");
    EXPECT_EQ(e["status"], "fail") << e.dump();
    EXPECT_NEAR(e["figures"]["upper_bound"].get<double>(), 0.0377952554036, 1e-11);
  }
  const json c99 = normalized_criterion({{"kind", "max_lock_in_probability"}, {"max_probability", 0.03}, {"confidence", 0.99}});
  const json r = mc_result(2, 300, 300);  // upper 0.0333799422048 at 99%
  const json e = checks::evaluate(c99, &r, "");
  EXPECT_EQ(e["status"], "fail");
  EXPECT_NEAR(e["figures"]["upper_bound"].get<double>(), 0.0333799422048, 1e-11);
  const json partial = mc_result(0, 300, 300, "partial");
  EXPECT_EQ(checks::evaluate(c95, &partial, "")["status"], "unavailable");
}

// The whole check: the criterion's figures are those of the Monte Carlo run on its own.
TEST(MonteCarloCheck, TheCheckRunsTheMonteCarloThroughTheFacade) {
  const json d = design({{"kind", "max_lock_in_probability"}, {"max_probability", 0.999}}, 8);
  const json r = json::parse(run("checks", d.dump(), Format::json).body);
  ASSERT_TRUE(r.contains("criteria")) << r.dump().substr(0, 400);
  const json& e = r["criteria"][0];
  json alone = json::parse(example("aerobee150"));
  alone["options"] = d["analyses"]["monte-carlo"]["options"];
  alone["options"]["aero_model"] = "linear";
  const json mc = json::parse(run("monte-carlo", alone.dump(), Format::json).body);
  EXPECT_EQ(e["figures"]["locked_in"], mc["lock_in_probability"]["locked_in"]);
  EXPECT_EQ(e["figures"]["samples"], 8);
  // Eight samples cannot bound the probability below 0.999 unless none locked in... or all did.
  const long k = mc["lock_in_probability"]["locked_in"];
  EXPECT_EQ(e["status"], k == 8 ? "fail" : "pass") << e.dump();
}

TEST(MonteCarloCheck, BadCriterionIs422WithAPointer) {
  const json d = design({{"kind", "max_lock_in_probability"}, {"max_probability", 1.5}}, 8);
  EXPECT_TRUE(testing::has_pointer(testing::run_json("checks", d, 422), "/criteria/0/max_probability"));
}

}  // namespace
}  // namespace rollres::api
