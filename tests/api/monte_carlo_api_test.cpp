// POST /v1/monte-carlo through the facade: each sample's verdict is that of /v1/motion on the
// sampled case (a second path to the same run); shards in any order combine to the same bytes;
// a cancelled job's finished shards make a partial result; the CSV and the plots; bad input
// is a 422 with a pointer.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "api/dispatch.hpp"
#include "api/units_us.hpp"
#include "tests/support/facade_calls.hpp"
#include "tests/support/xml_summary.hpp"

namespace rollres::api {
namespace {

using json = nlohmann::json;

// A normal distribution, its parameters in `unit` ("_m", "_deg" or "").
json normal(double mean, double sigma, const std::string& unit = "") {
  return {{"distribution", "normal"}, {"mean" + unit, mean}, {"sigma" + unit, sigma}};
}

const json kOffsetPerAxis = {{"y", normal(0.0, 0.004, "_m")}, {"z", normal(0.0, 0.004, "_m")}};

// The Aerobee 150 example, linear aero, with the c.g. offset per axis and the mass dispersed
// (the trajectory, generated from the nominal stages, stays as it is: the motion is about a
// predetermined trajectory, docs/physics.md §2).
json mc_request(long samples, long shard_size, const std::string& sampling = "random",
                json dispersions = {{"cg_offset", kOffsetPerAxis}, {"mass_scale", normal(1.0, 0.02)}}) {
  json c = json::parse(example("aerobee150"));
  c["options"] = {{"aero_model", "linear"}, {"samples", samples}, {"shard_size", shard_size},
                  {"seed", 7},              {"sampling", sampling}, {"dispersions", std::move(dispersions)}};
  return c;
}

// Wire round trips (degrees, inches) move the inputs by an ulp; near resonance the adaptive
// steps then differ and peak alpha_T moves by up to ~1e-5 relative (measured). A unit error
// would be a factor of 39 (inches) or 57 (degrees).
constexpr double kRoundTripPeak = 1e-3;

TEST(MonteCarloApi, ShardsInAnyOrderCombineToTheSameBytes) {
  const json req = mc_request(24, 5);
  const Plan p = plan("monte-carlo", req.dump());
  ASSERT_EQ(p.shards, 5u);  // 5 + 5 + 5 + 5 + 4
  std::vector<std::string> forward(p.shards), backward(p.shards);
  for (std::size_t i = 0; i < p.shards; ++i) forward[i] = run_shard(p, i, {});
  for (std::size_t i = p.shards; i-- > 0;) backward[i] = run_shard(p, i, {});
  EXPECT_EQ(forward, backward);
  const Reply a = combine(p, forward, Format::json), b = combine(p, backward, Format::json);
  ASSERT_EQ(a.status, 200) << a.body;
  EXPECT_EQ(a.body, b.body);
  const Reply whole = run("monte-carlo", req.dump(), Format::json);
  EXPECT_EQ(whole.body, a.body);
  const json r = json::parse(a.body);
  EXPECT_EQ(r.at("samples_done"), 24);
  EXPECT_EQ(r.at("samples").at("index").size(), 24u);
  long total = 0;
  for (const auto& [k, v] : r.at("outcomes").items()) total += v.get<long>();
  EXPECT_EQ(total, 24);
}

// Sample i replayed through /v1/motion: the sampled case (its inputs from the result) gives
// the same verdict and peak alpha_T.
TEST(MonteCarloApi, EachSampleIsTheMotionRunOfItsSampledCase) {
  const json r = json::parse(run("monte-carlo", mc_request(6, 6, "random", {{"cg_offset", kOffsetPerAxis}}).dump(), Format::json).body);
  const json& s = r.at("samples");
  for (std::size_t k = 0; k < 6; ++k) {
    json c = json::parse(example("aerobee150"));
    const double y = s.at("inputs").at("cg_offset.y_m")[k], z = s.at("inputs").at("cg_offset.z_m")[k];
    const double y0 = 0.01 * std::cos(108.0 * M_PI / 180), z0 = 0.01 * std::sin(108.0 * M_PI / 180);
    c["asymmetries"]["cg_offset_m"] = std::hypot(y0 + y, z0 + z);
    c["asymmetries"]["cg_offset_angle_deg"] = std::atan2(z0 + z, y0 + y) * 180 / M_PI;
    const double t_end = r.at("provenance").at("options").at("t_end_s");
    const double t_start = r.at("provenance").at("options").at("t_start_s");
    c["options"] = {{"aero_model", "linear"}, {"output_interval_s", t_end - t_start}};
    const json m = json::parse(run("motion", c.dump(), Format::json).body);
    ASSERT_TRUE(m.contains("summary")) << m.dump().substr(0, 300);
    EXPECT_EQ(m.at("summary").at("verdict"), s.at("outcome")[k]) << k;
    EXPECT_NEAR(m.at("summary").at("peak_alpha_t_deg").get<double>(), s.at("peak_alpha_t_deg")[k].get<double>(),
                kRoundTripPeak * s.at("peak_alpha_t_deg")[k].get<double>())
        << k;
  }
}

TEST(MonteCarloApi, CancelledJobKeepsFinishedShardsAsAPartialResult) {
  const Plan p = plan("monte-carlo", mc_request(20, 5).dump());
  std::vector<std::string> shards(p.shards);
  shards[2] = run_shard(p, 2, {});
  const json r = json::parse(combine(p, shards, Format::json, true).body);
  EXPECT_EQ(r.at("status"), "partial");
  EXPECT_EQ(r.at("samples_done"), 5);
  EXPECT_EQ(r.at("samples").at("index")[0], 10);
  EXPECT_TRUE(r.at("provenance").at("partial").get<bool>());
}

// Shards as run_block writes them, with made-up outcomes (no motion runs): combine's size
// against the sample count.
std::vector<std::string> made_up_shards(long samples, long shard_size) {
  const char* outcomes[] = {"locked_in", "passes_through", "no_resonance", "passes_through", "integrator_failed"};
  std::vector<std::string> out;
  for (long first = 0; first < samples; first += shard_size) {
    json s = {{"first", first}, {"outcome", json::array()}, {"peak_alpha_t_rad", json::array()},
              {"time_near_resonance_s", json::array()}, {"min_p_over_p_res", json::array()}, {"failures", json::array()}};
    for (long i = first; i < std::min(samples, first + shard_size); ++i) {
      const std::string o = outcomes[(i * 7919) % 5];
      s["outcome"].push_back(o);
      s["peak_alpha_t_rad"].push_back(0.001 * static_cast<double>((i * 104729) % 997));
      s["time_near_resonance_s"].push_back(0.01 * static_cast<double>(i % 101));
      s["min_p_over_p_res"].push_back(o == "no_resonance" ? json() : json(0.5 + 0.0001 * static_cast<double>(i % 1000)));
      if (o == "integrator_failed") s["failures"].push_back({{"index", i}, {"outcome", o}, {"message", "made up"}});
    }
    out.push_back(s.dump());
  }
  return out;
}

// The result lists the first listed_samples samples and a histogram: its size does not grow
// with the samples (only the convergence table's 1-2-5 rows do, a few per decade). The CSV
// of every sample comes from the shards, and the result's CSV is its head.
TEST(MonteCarloApi, TheResultSizeDoesNotGrowWithTheSamples) {
  std::size_t sizes[2] = {};
  const long counts[2] = {2'000, 200'000};
  for (int n = 0; n < 2; ++n) {
    const Plan p = plan("monte-carlo", mc_request(counts[n], 1000).dump());
    const std::vector<std::string> shards = made_up_shards(counts[n], 1000);
    const Reply r = combine(p, shards, Format::json);
    ASSERT_EQ(r.status, 200) << r.body.substr(0, 400);
    sizes[n] = r.body.size();
    const json result = json::parse(r.body);
    EXPECT_EQ(result.at("samples_done"), counts[n]);
    EXPECT_EQ(result.at("samples_listed"), 1000);
    EXPECT_EQ(result.at("samples").at("index").size(), 1000u);
    EXPECT_EQ(result.at("failures").size(), 100u);  // of failures_total
    EXPECT_EQ(result.at("failures_total"), counts[n] / 5);
    long binned = 0;
    for (const auto& c : result.at("peak_alpha_t_deg").at("histogram").at("counts")) binned += c.get<long>();
    EXPECT_EQ(binned, result.at("lock_in_probability").at("evaluated").get<long>());
    const Reply all = combine(p, shards, Format::csv);
    ASSERT_EQ(all.status, 200) << all.body.substr(0, 400);
    EXPECT_EQ(std::count(all.body.begin(), all.body.end(), '\n'), counts[n] + 1);
    const Reply head = render("monte-carlo", r.body, Format::csv);
    ASSERT_EQ(head.status, 200);
    EXPECT_EQ(all.body.compare(0, head.body.size(), head.body), 0) << head.body.substr(0, 300);
  }
  EXPECT_LT(sizes[1], sizes[0] + 2000) << sizes[0] << " bytes at " << counts[0] << " samples";
}

TEST(MonteCarloApi, CsvHasOneRowPerSampleAndThePlotsRender) {
  const Reply whole = run("monte-carlo", mc_request(12, 4, "sobol").dump(), Format::json);
  ASSERT_EQ(whole.status, 200) << whole.body;
  const Reply csv = render("monte-carlo", whole.body, Format::csv);
  ASSERT_EQ(csv.status, 200);
  EXPECT_EQ(std::count(csv.body.begin(), csv.body.end(), '\n'), 13);
  EXPECT_EQ(csv.body.rfind("index,outcome,peak_alpha_t_deg,time_near_resonance_s,min_p_over_p_res,cg_offset.y_m", 0), 0u);
  const Reply svg = render("monte-carlo", whole.body, Format::svg);
  ASSERT_EQ(svg.status, 200);
  // Four plots, laid out cleanly (svg_summary fails on colliding labels); the scatter has one
  // series per outcome over the two strongest drivers' inputs.
  const json s = testing::svg_summary(svg.body);
  ASSERT_EQ(s["plots"].size(), 4u);
  EXPECT_NE(s["plots"][0]["title"].get<std::string>().find("lock-in probability"), std::string::npos);
  EXPECT_EQ(s["plots"][0]["series"].size(), 3u);  // the estimate and the interval's two sides
  EXPECT_EQ(s["plots"][2]["series"].size(), 2u);  // the correlations with lock-in and with the peak
  const json r = json::parse(whole.body);
  std::set<std::string> outcomes;
  for (const auto& o : r["samples"]["outcome"]) outcomes.insert(o.get<std::string>());
  EXPECT_EQ(s["plots"][3]["series"].size(), outcomes.size());
  EXPECT_EQ(s["plots"][3]["x"]["label"], r["drivers"][0]["input"]);
}

// The same request written in US customary units (every SI field of the case and the
// dispersions' parameters renamed and converted, e.g. mean_m -> mean_in) runs the same samples:
// the dispersions are converted on arrival like any other field.
TEST(MonteCarloApi, AUsCaseIsTheSameMonteCarlo) {
  const json si = mc_request(8, 4);
  json us = si;
  units::result_to_us(us);
  us["units"] = "us";
  ASSERT_TRUE(us["options"]["dispersions"]["cg_offset"]["y"].contains("sigma_in")) << us["options"]["dispersions"].dump();
  const json a = json::parse(run("monte-carlo", si.dump(), Format::json).body);
  const json b = json::parse(run("monte-carlo", us.dump(), Format::json, {}, Units::si).body);
  ASSERT_TRUE(b.contains("samples")) << b.dump().substr(0, 400);
  EXPECT_EQ(a.at("samples").at("outcome"), b.at("samples").at("outcome"));
  for (std::size_t k = 0; k < 8; ++k) {
    const double pa = a["samples"]["peak_alpha_t_deg"][k], pb = b["samples"]["peak_alpha_t_deg"][k];
    EXPECT_NEAR(pa, pb, kRoundTripPeak * pa) << k;
    const double ya = a["samples"]["inputs"]["cg_offset.y_m"][k], yb = b["samples"]["inputs"]["cg_offset.y_m"][k];
    EXPECT_NEAR(ya, yb, 1e-17) << k;  // an ulp of 4 mm
  }
}

TEST(MonteCarloApi, BadDispersionsAre422WithPointers) {
  using testing::has_pointer;
  const std::string d = "/options/dispersions";
  auto problem = [](const json& req) { return testing::run_json("monte-carlo", req, 422); };
  json req = mc_request(10, 5);
  req["options"]["dispersions"]["cg_offset"]["y"]["distribution"] = "lognormal";
  EXPECT_TRUE(has_pointer(problem(req), d + "/cg_offset/y/distribution"));
  req = mc_request(10, 5);
  req["options"]["dispersions"]["mass_scale"]["sigma"] = -0.1;
  EXPECT_TRUE(has_pointer(problem(req), d + "/mass_scale/sigma"));
  req = mc_request(10, 5);
  req["options"]["dispersions"]["cg_offset"]["y"]["sigma_m"] = -0.1;  // the unit stays in the pointer
  EXPECT_TRUE(has_pointer(problem(req), d + "/cg_offset/y/sigma_m"));
  EXPECT_TRUE(has_pointer(problem(mc_request(1'000'001, 250)), "/options/samples"));
  req = mc_request(10, 5);
  req["options"]["dispersions"]["cg_ofset"] = {{"y", normal(0, 0.001, "_m")}};
  EXPECT_TRUE(has_pointer(problem(req), d + "/cg_ofset"));
  req = mc_request(10, 5);
  req["options"]["dispersions"]["fin_cant"] = {{"misalignment", normal(0, 0.02, "_deg")}};  // no trim coefficient
  EXPECT_TRUE(has_pointer(problem(req), d + "/fin_cant/trim_c_m0_per_deg"));
  req = mc_request(10, 5);
  req["options"].erase("dispersions");
  EXPECT_TRUE(has_pointer(problem(req), d));
}

}  // namespace
}  // namespace rollres::api
