// POST /v1/envelope through the facade: the limit of a variable with a known answer (the fin
// cant at which the steady spin reaches p_res, docs/physics.md §9.4, on constant
// conditions), a criterion built to cross twice, the structured changes at the wire (a zero
// payload leaves the case bit for bit, a payload moves the c.g. and the inertias by the
// parallel-axis theorem), and the bad inputs as 422s with their pointers.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "api/dispatch.hpp"
#include "api/envelope_memo.hpp"
#include "api/json_envelope.hpp"
#include "core/units.hpp"
#include "tests/support/facade_calls.hpp"
#include "tests/support/wire_case.hpp"
#include "tests/support/xml_summary.hpp"

namespace rollres::api {
namespace {

using json = nlohmann::json;
using rollres::testing::has_pointer;

json run_json(const json& body, int expected_status) { return rollres::testing::run_json("envelope", body, expected_status); }

// The constant-conditions vehicle of tests/api/motion_api_test.cpp without asymmetries: the
// spin is p(t) = p_ss (1 - e^{-t/tau}) exactly, p_ss = -2 V C_ld delta / (d C_lp).
json constant_case() {
  return json::parse(R"({
    "vehicle": {
      "reference_diameter_m": 0.381,
      "fins": {"count": 4, "cant_deg": 0.25},
      "mass": {"time_s": [0, 100], "mass_kg": [400, 400], "pitch_inertia_kg_m2": [1500, 1500],
               "roll_inertia_kg_m2": [15, 15], "x_cg_m": [4, 4]},
      "aero": {"mach": [0.5, 3.0], "c_n_alpha_per_rad": [10, 10], "x_cp_m": [4.5, 4.5], "c_a": [0.3, 0.3],
               "c_mq": [-200, -200], "c_lp": [-20, -20], "c_l_delta_per_rad": [5, 5], "c_npa": [0, 0]}
    },
    "trajectory": {"time_s": [0, 100], "velocity_m_s": [500, 500], "qbar_pa": [20000, 20000], "mach": [1.5, 1.5]},
    "analyses": {"motion": {"options": {"t_end_s": 60, "output_interval_s": 0.05}}}
  })");
}

// The closed forms of the constant case.
struct Spin {
  double V = 500, d = 0.381, qA = 20000 * units::kPi * 0.381 * 0.381 / 4;
  double tau = 2 * V * 15 / (qA * d * d * 20);                        // roll time constant
  double p_res = std::sqrt(qA * 10 * 0.5 / 1500) / std::sqrt(1 - 0.01);  // omega / sqrt(1 - k)
  // The cant whose steady spin is `p`: delta = -p d C_lp / (2 V C_ld), in degrees.
  double cant_deg(double p) const { return units::rad_to_deg(p * d * 20 / (2 * V * 5)); }
};

TEST(EnvelopeApi, FindsTheCantWhoseSpinReachesResonanceWithinTheBisectionTolerance) {
  json body = constant_case();
  const double tol = 2e-4;
  body["design"] = {{"variable", "/vehicle/fins/cant_deg"}, {"from", 0.2}, {"to", 0.3}, {"points", 11}, {"tolerance", tol}};
  body["criterion"] = {{"kind", "no_lock_in"}};
  const json r = run_json(body, 200);
  const Spin s;
  // Resonance is reached inside the window [0, 60 s] when p(60) = p_ss (1 - e^{-60/tau}) >= p_res:
  // the run then ends at resonance, which the verdict calls locked in.
  const double limit = s.cant_deg(s.p_res / (1 - std::exp(-60 / s.tau)));
  ASSERT_GE(r.at("crossings").size(), 1u) << r.dump().substr(0, 2000);
  const json& c = r["crossings"][0];
  EXPECT_EQ(c.at("kind"), "upper");
  EXPECT_EQ(c.at("status"), "converged");
  const double found = c.at("limit").get<double>();
  EXPECT_LE(found, limit);  // on the side where the criterion holds
  EXPECT_GE(found, limit - tol);
  EXPECT_LE(c["bracket"][1].get<double>() - c["bracket"][0].get<double>(), tol);
  EXPECT_GE(c["bracket"][1].get<double>(), limit);
  // The curve has every run; each run is one evaluation of the criterion.
  EXPECT_EQ(r.at("curve").size(), r.at("runs").get<std::size_t>());
  EXPECT_GT(r.at("runs").get<int>(), 11);
  EXPECT_EQ(r.at("nominal").at("value").get<double>(), 0.25);
}

// Above the first limit the run ends inside the band (locked in); further up the spin leaves
// the band [1 - b, 1 + b] p_res before lock_in_duration_s D has passed in it. The time in the
// band is tau ln((s - (1 - b)) / (s - (1 + b))), s = p_ss / p_res, which equals D at
// s = ((1 + b) E - (1 - b)) / (E - 1), E = e^{D / tau}.
TEST(EnvelopeApi, ACriterionThatCrossesTwiceReportsBothCrossings) {
  json body = constant_case();
  const double tol = 2e-4, D = 2.0, b = 0.05;
  body["analyses"]["motion"]["options"]["lock_in_duration_s"] = D;
  body["analyses"]["motion"]["options"]["lock_in_band"] = b;
  body["design"] = {{"variable", "/vehicle/fins/cant_deg"}, {"from", 0.2}, {"to", 0.32}, {"points", 13}, {"tolerance", tol}};
  body["criterion"] = {{"kind", "no_lock_in"}};
  const json r = run_json(body, 200);
  const Spin s;
  const double first = s.cant_deg(s.p_res / (1 - std::exp(-60 / s.tau)));
  const double E = std::exp(D / s.tau);
  const double second = s.cant_deg(s.p_res * ((1 + b) * E - (1 - b)) / (E - 1));
  ASSERT_EQ(r.at("crossings").size(), 2u) << r.dump().substr(0, 3000);
  EXPECT_FALSE(r.at("monotonic").get<bool>());
  const json& c0 = r["crossings"][0];
  const json& c1 = r["crossings"][1];
  EXPECT_EQ(c0.at("kind"), "upper");
  EXPECT_EQ(c1.at("kind"), "lower");
  EXPECT_LE(c0.at("limit").get<double>(), first);
  EXPECT_GE(c0.at("limit").get<double>(), first - tol);
  // The band's edges are interpolated between output samples (0.05 s): the time in the band
  // is known to ~dt^2 / (8 tau) ~ 1.4e-4 s, which moves s by ~1e-5 (far inside tol).
  EXPECT_GE(c1.at("limit").get<double>(), second);
  EXPECT_LE(c1.at("limit").get<double>(), second + tol);
  EXPECT_NE(r.at("message").get<std::string>().find("not monotonic"), std::string::npos);
  ASSERT_EQ(r.at("holds").size(), 2u);

  // The same request as SVG: one plot, the variable with its unit, both limits marked; as CSV,
  // one row per evaluation under a header.
  const Reply svg = run("envelope", body.dump(), Format::svg);
  ASSERT_EQ(svg.status, 200) << svg.body.substr(0, 400);
  const json sum = rollres::testing::svg_summary(svg.body, "envelope");
  ASSERT_EQ(sum.at("plots").size(), 1u);
  const json& plot = sum["plots"][0];
  EXPECT_NE(plot["x"]["label"].get<std::string>().find("cant_deg (deg)"), std::string::npos) << plot["x"].dump();
  EXPECT_EQ(plot.at("markers").size(), 2u) << plot.dump().substr(0, 2000);
  const Reply csv = run("envelope", body.dump(), Format::csv);
  ASSERT_EQ(csv.status, 200);
  EXPECT_EQ(csv.body.rfind("/vehicle/fins/cant_deg,outcome,margin,stage,message\n", 0), 0u) << csv.body.substr(0, 200);
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.body.begin(), csv.body.end(), '\n')), r.at("runs").get<std::size_t>() + 1);
}

TEST(EnvelopeApi, AZeroPayloadLeavesTheCaseBitForBitAndAPayloadFollowsTheParallelAxisTheorem) {
  json request = constant_case();
  request["design"] = {{"variable", "payload_mass_kg"}, {"from", 0}, {"to", 50}, {"station_m", 1.5}, {"pitch_gyration_radius_m", 0.2}};
  Errors errors;
  const json design = envelope::read_design(request, errors);
  ASSERT_TRUE(errors.empty());
  const envelope::Variable v = envelope::variable(design[0]);
  json same = request;
  envelope::apply(same, v, 0.0);
  EXPECT_EQ(same.dump(), request.dump());
  json heavy = request;
  envelope::apply(heavy, v, 40.0);
  const json& m = heavy["vehicle"]["mass"];
  // m = 440, x = (400 * 4 + 40 * 1.5) / 440, I = 1500 + 40 * 0.2^2 + 400 (4 - x)^2 + 40 (1.5 - x)^2.
  const double x = (400 * 4 + 40 * 1.5) / 440.0;
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_DOUBLE_EQ(m["mass_kg"][i].get<double>(), 440.0);
    EXPECT_NEAR(m["x_cg_m"][i].get<double>(), x, 1e-12);
    EXPECT_NEAR(m["pitch_inertia_kg_m2"][i].get<double>(), 1500 + 40 * 0.04 + 400 * (4 - x) * (4 - x) + 40 * (1.5 - x) * (1.5 - x), 1e-9);
    EXPECT_DOUBLE_EQ(m["roll_inertia_kg_m2"][i].get<double>(), 15.0);
  }
}

// rollres check gates on the envelope: the flown payload (100 kg of the case's 400 kg, at
// 4.3 m, aft of the c.g.) against the payload at which no_lock_in first fails. A payload aft
// of the c.g. cuts the static margin, so p_res falls as the payload grows, to the spin at the
// end of the run, p_ss (1 - e^{-60/tau}) (cant 0.238 deg): the limit solves
// p_res(m) = omega(m) / sqrt(1 - Ix / I(m)), omega^2 = qbar A C_Na (x_cp - x_cg(m)) / I(m),
// with x_cg and I of the parallel-axis theorem. Solved here by bisection on the closed form.
TEST(EnvelopeApi, ACheckGatesOnTheFlownPayloadsFractionBelowItsLimit) {
  json design = constant_case();
  design["vehicle"]["fins"]["cant_deg"] = 0.238;
  const double tol = 0.05;
  design["analyses"]["envelope"] = {
      {"design", {{"variable", "payload_mass_kg"}, {"from", 100}, {"to", 200}, {"station_m", 4.3}, {"included_kg", 100}, {"tolerance", tol}}},
      {"criterion", {{"kind", "no_lock_in"}}},
      {"analyses", design["analyses"]}};
  design["analyses"].erase("motion");
  const Spin s;
  const double p_end = units::deg_to_rad(0.238) * 2 * s.V * 5 / (s.d * 20) * (1 - std::exp(-60 / s.tau));
  auto p_res = [&](double dm) {
    const double m = 400 + dm, x = 4 + dm * 0.3 / m, I = 1500 + 400 * (4 - x) * (4 - x) + dm * (4.3 - x) * (4.3 - x);
    return std::sqrt(s.qA * 10 * (4.5 - x) / I) / std::sqrt(1 - 15 / I);
  };
  double lo = 0, hi = 100;
  for (int i = 0; i < 200; ++i) (p_res(0.5 * (lo + hi)) > p_end ? lo : hi) = 0.5 * (lo + hi);
  const double limit = 100 + lo;  // the total payload; about 122 kg
  const double best = (limit - 100) / limit, worst = (limit - tol - 100) / (limit - tol);
  for (const double need : {0.15, 0.2}) {
    design["criteria"] = json::array({{{"kind", "envelope_margin"}, {"min_margin_fraction", need}}});
    const json r = rollres::testing::run_json("checks", design, 200);
    const json& c = r.at("criteria").at(0);
    ASSERT_TRUE(c.at("figures").at("margin_fraction").is_number()) << c.dump();
    const double f = c["figures"]["margin_fraction"];
    EXPECT_LE(f, best) << c.dump();
    EXPECT_GE(f, worst);
    EXPECT_EQ(c.at("status"), need < worst ? "pass" : "fail") << c.dump();
    EXPECT_NEAR(c["figures"]["upper_limit"].get<double>(), limit, tol);
  }
}

// Each shard is a pure function of the request and its index: shards run one at a time, each
// with the evaluation memo emptied first (as on another replica, or after a restart), combine
// to the result of one run. A raised cancel flag stops a shard without an evaluation, and
// that non-answer is not remembered.
TEST(EnvelopeApi, ShardsComputedApartCombineToTheSameResultAndCancellationIsNotRemembered) {
  json body = constant_case();
  body["analyses"]["motion"]["options"]["output_interval_s"] = 0.5;
  body["design"] = {{"variable", "/vehicle/fins/cant_deg"}, {"from", 0.2}, {"to", 0.3}, {"points", 5}, {"tolerance", 0.005}};
  body["criterion"] = {{"kind", "no_lock_in"}};
  const Plan p = plan("envelope", body.dump());
  ASSERT_GT(p.shards, 5u);  // 5 grid points, the nominal, and the bisection stages
  std::atomic<bool> cancel{true};
  RunContext stopped;
  stopped.cancel = &cancel;
  envelope::EvaluationMemo::instance().clear();
  const json none = json::parse(run_shard(p, 0, stopped));
  ASSERT_EQ(none.at("points").size(), 1u);
  EXPECT_EQ(none["points"][0].at("outcome"), "unavailable");
  EXPECT_EQ(none["points"][0].at("message").get<std::string>().rfind("not evaluated", 0), 0u) << none.dump();
  EXPECT_EQ(envelope::EvaluationMemo::instance().size(), 0u);
  std::vector<std::string> shards(p.shards);
  for (std::size_t i = 0; i < p.shards; ++i) {
    envelope::EvaluationMemo::instance().clear();
    shards[i] = run_shard(p, i, {});
  }
  const json apart = json::parse(combine(p, shards, Format::json).body);
  envelope::EvaluationMemo::instance().clear();
  const json whole = run_json(body, 200);
  for (const char* k : {"crossings", "curve", "holds", "runs", "status"}) EXPECT_EQ(apart.at(k), whole.at(k)) << k;
  EXPECT_EQ(whole.at("crossings").size(), 2u);  // both, as in the test above (D = 10 s here)
  // Counted for /metrics and job progress: in one process (one memo) every evaluation is one
  // motion run, made once, and each shard's work is the runs it answers for.
  envelope::EvaluationMemo::instance().clear();
  std::atomic<long> motion_runs{0}, work{0};
  RunContext counted;
  counted.motion_runs = &motion_runs;
  counted.work_done = &work;
  for (std::size_t i = 0; i < p.shards; ++i) run_shard(p, i, counted);
  EXPECT_EQ(motion_runs.load(), whole.at("runs").get<long>());
  EXPECT_EQ(work.load(), whole.at("runs").get<long>());
}

TEST(EnvelopeApi, APointerThatDoesNotExistIsA422AtTheVariable) {
  json body = constant_case();
  body["design"] = {{"variable", "/vehicle/fins/cant_angle_deg"}, {"from", 0.1}, {"to", 0.3}};
  body["criterion"] = {{"kind", "no_lock_in"}};
  const json p = run_json(body, 422);
  EXPECT_TRUE(has_pointer(p, "/design/variable")) << p.dump();
}

TEST(EnvelopeApi, ARangeOutsideTheSchemaBoundsIsA422AtItsEnd) {
  json body = constant_case();
  // Fin cant is bounded in the schema, |cant| <= 10 deg.
  body["design"] = json::array({{{"variable", "/vehicle/fins/cant_deg"}, {"from", 0.1}, {"to", 12}}});
  body["criterion"] = {{"kind", "no_lock_in"}};
  const json p = run_json(body, 422);
  EXPECT_TRUE(has_pointer(p, "/design/0/to")) << p.dump();
  EXPECT_FALSE(has_pointer(p, "/design/0/from")) << p.dump();
  // A payload below what the case already includes.
  body["design"] = {{"variable", "payload_mass_kg"}, {"from", -5}, {"to", 50}, {"station_m", 1.5}};
  EXPECT_TRUE(has_pointer(run_json(body, 422), "/design/from"));
}

TEST(EnvelopeApi, ACriterionTheCaseCannotRunIsA422) {
  json body = constant_case();
  body["design"] = {{"variable", "/vehicle/fins/cant_deg"}, {"from", 0.1}, {"to", 0.3}};
  // Fin divergence needs vehicle.fin_structure, which this case does not give.
  body["criterion"] = {{"kind", "fin_divergence_margin"}};
  const json p = run_json(body, 422);
  bool about_criterion = false;
  for (const auto& e : p.at("errors")) about_criterion = about_criterion || e.dump().find("fin_structure") != std::string::npos;
  EXPECT_TRUE(about_criterion) << p.dump();
  body["criterion"] = {{"kind", "lock_in_probability_below"}};
  EXPECT_TRUE(has_pointer(run_json(body, 422), "/criterion/kind"));
}

// Cant against C_ld (the table's first row is the flight Mach, 1.5, so the pointer sets the
// flown C_ld): p_ss is proportional to delta C_ld, so the boundary is the two hyperbolas
// delta C_ld = K_1, K_2 of the 1-D crossings above (band 0.5, D = 2 s). Every edge the boundary
// crosses brackets one of them, and each vertex lies within its edge's tolerance of it.
TEST(EnvelopeApi, TwoVariablesTraceTheBoundaryOnTheGridEdges) {
  json body = constant_case();
  const double D = 2.0, b = 0.5;
  body["vehicle"]["aero"]["mach"] = {1.5, 3.0};
  json& o = body["analyses"]["motion"]["options"];
  o["output_interval_s"] = 0.05, o["lock_in_duration_s"] = D, o["lock_in_band"] = b;
  body["design"] = json::array({{{"variable", "/vehicle/fins/cant_deg"}, {"from", 0.1}, {"to", 0.5}, {"points", 5}, {"tolerance", 0.01}},
                                {{"variable", "/vehicle/aero/c_l_delta_per_rad/0"}, {"from", 3}, {"to", 7}, {"points", 5}, {"tolerance", 0.1}}});
  body["criterion"] = {{"kind", "no_lock_in"}};
  const json r = run_json(body, 200);
  ASSERT_EQ(r.at("dimensions"), 2);
  EXPECT_EQ(r.at("grid").at("a").size(), 5u);
  EXPECT_EQ(r.at("grid").at("b").size(), 5u);
  const Spin s;
  const double E = std::exp(D / s.tau);
  // delta_deg C_ld at each crossing (cant_deg is written for C_ld = 5).
  const double k1 = 5 * s.cant_deg(s.p_res / (1 - std::exp(-60 / s.tau)));
  const double k2 = 5 * s.cant_deg(s.p_res * ((1 + b) * E - (1 - b)) / (E - 1));
  ASSERT_FALSE(r.at("edges").empty()) << r["grid"].dump();
  for (const json& e : r["edges"]) {
    const double lo = e["bracket"][0], hi = e["bracket"][1], at = e["at"];
    bool brackets = false;
    for (double k : {k1, k2}) brackets = brackets || (k / at >= lo && k / at <= hi);  // along either axis: x = k / other
    EXPECT_TRUE(brackets) << e.dump() << " k1 " << k1 << " k2 " << k2;
    EXPECT_EQ(e.at("status"), "converged");
  }
  ASSERT_FALSE(r.at("boundary").empty()) << r["edges"].dump();
  for (const json& line : r["boundary"])
    for (const json& v : line) {
      const double prod = v[0].get<double>() * v[1].get<double>();
      // A vertex is its bracket's midpoint: within half a tolerance along one axis.
      const double slack = 0.5 * (0.01 * v[1].get<double>() + 0.1 * v[0].get<double>());
      EXPECT_TRUE(std::fabs(prod - k1) <= slack || std::fabs(prod - k2) <= slack) << v.dump();
    }
}

}  // namespace
}  // namespace rollres::api
