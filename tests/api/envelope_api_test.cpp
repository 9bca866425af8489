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
#include <thread>
#include <vector>

#include "api/dispatch.hpp"
#include "api/envelope_memo.hpp"
#include "api/json_envelope.hpp"
#include "api/units_us.hpp"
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
  double V = 500, d = 0.381, qA = 20000 * rollres::units::kPi * 0.381 * 0.381 / 4;
  double tau = 2 * V * 15 / (qA * d * d * 20);                        // roll time constant
  double p_res = std::sqrt(qA * 10 * 0.5 / 1500) / std::sqrt(1 - 0.01);  // omega / sqrt(1 - k)
  // The cant whose steady spin is `p`: delta = -p d C_lp / (2 V C_ld), in degrees.
  double cant_deg(double p) const { return rollres::units::rad_to_deg(p * d * 20 / (2 * V * 5)); }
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
  const double p_end = rollres::units::deg_to_rad(0.238) * 2 * s.V * 5 / (s.d * 20) * (1 - std::exp(-60 / s.tau));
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

// Every shard of a plan, computed by `workers` threads taking indices from a shared counter
// (as the job workers take a job's shards), with the evaluation memo emptied first.
std::vector<std::string> shards_on_workers(const Plan& p, int workers) {
  envelope::EvaluationMemo::instance().clear();
  std::vector<std::string> out(p.shards);
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w)
    pool.emplace_back([&] {
      for (std::size_t i; (i = next.fetch_add(1)) < p.shards;) out[i] = run_shard(p, i, {});
    });
  for (std::thread& t : pool) t.join();
  return out;
}

// Two evaluations a bisection stage (the default): with one bracket they cut it in thirds, so
// the cant whose spin reaches p_res (the closed form of the first test) is found within the
// tolerance, on the passing side, in fewer stages than bisection, and the result is the same
// bit for bit whether one worker or two compute the shards. One evaluation a stage (the
// bisection) finds the same limit within the tolerance.
TEST(EnvelopeApi, TwoEvaluationsAStageFindTheClosedFormLimitAndOneOrTwoWorkersGiveTheSameResult) {
  json body = constant_case();
  body["analyses"]["motion"]["options"]["output_interval_s"] = 0.5;
  const double tol = 2e-4;
  // Up to the nominal 0.25: the band's second crossing (near 0.2545 here) lies above.
  body["design"] = {{"variable", "/vehicle/fins/cant_deg"}, {"from", 0.2}, {"to", 0.25}, {"points", 5}, {"tolerance", tol}};
  body["criterion"] = {{"kind", "no_lock_in"}};
  const Spin s;
  const double limit = s.cant_deg(s.p_res / (1 - std::exp(-60 / s.tau)));
  const Plan p = plan("envelope", body.dump());
  // 5 grid points (the nominal is the last), then 2 shards a stage; the spacing 0.0125 needs
  // ceil(log2(62.5)) = 6 bisection stages.
  EXPECT_EQ(p.shards, 5u + 2u * 6u);
  const json one = json::parse(combine(p, shards_on_workers(p, 1), Format::json).body);
  const json two = json::parse(combine(p, shards_on_workers(p, 2), Format::json).body);
  for (const char* k : {"crossings", "curve", "holds", "runs", "status", "bisection_stages"}) EXPECT_EQ(one.at(k), two.at(k)) << k;
  ASSERT_EQ(two.at("crossings").size(), 1u) << two.dump().substr(0, 2000);
  const json& c = two["crossings"][0];
  EXPECT_EQ(c.at("status"), "converged");
  EXPECT_LE(c.at("limit").get<double>(), limit);
  EXPECT_GE(c.at("limit").get<double>(), limit - tol);
  EXPECT_GE(c["bracket"][1].get<double>(), limit);
  // Thirds: 0.0125 / 3^4 = 1.5e-4 <= tol, so 4 stages of two runs.
  EXPECT_EQ(two.at("bisection_stages"), 4);
  EXPECT_EQ(two.at("runs"), 5 + 2 * 4);
  EXPECT_EQ(two.at("evaluations_per_stage"), 2);

  body["evaluations_per_stage"] = 1;
  const json bisected = run_json(body, 200);
  const json& b = bisected["crossings"][0];
  EXPECT_LE(b.at("limit").get<double>(), limit);
  EXPECT_GE(b.at("limit").get<double>(), limit - tol);
  EXPECT_EQ(bisected.at("bisection_stages"), 6);
  EXPECT_EQ(bisected.at("runs"), 5 + 6);
  body["evaluations_per_stage"] = 0;
  EXPECT_TRUE(has_pointer(run_json(body, 422), "/evaluations_per_stage"));
}

// The structured changes on the Aerobee 150 example (a generated trajectory, a structure),
// each checked against sums written here apart from core/envelope_changes.cpp: first moments
// and second moments about the nose tip (I_o = I + m x^2, then I = I_o - m x^2 back at the
// new c.g.), and the stations moved by hand.
struct ExampleChanges {
  json base = without_nonlinear(json::parse(example("aerobee150")));

  // Without the nonlinear tables, which a lengthening does not move (a 422 says so).
  static json without_nonlinear(json c) {
    c["vehicle"].erase("nonlinear");
    return c;
  }
  envelope::Variable variable(const json& d) const {
    json req = base;
    req["design"] = d;
    Errors errors;
    const json design = envelope::read_design(req, errors);
    EXPECT_TRUE(errors.empty()) << d.dump();
    return envelope::variable(design[0]);
  }
  json changed(const envelope::Variable& v, double value) const {
    json c = base;
    envelope::apply(c, v, value);
    EXPECT_NO_THROW(plan("motion", c.dump())) << v.name << " = " << value << " gives a case the readers refuse";
    return c;
  }
  static const json& stage(const json& c, int i) { return c["trajectory"]["generate"]["stages"][i]; }
  static const json& blocks(const json& c) { return c["vehicle"]["structure"]["blocks"]; }
};

// A body (m, x, I) after parts of it move and parts join it, by moments about the nose tip.
struct Moments {
  double m, mx, io;  // mass, first moment, pitch second moment about x = 0
  explicit Moments(const json& body)
      : m(body["mass_kg"]), mx(m * body["x_cg_m"].get<double>()),
        io(body["pitch_inertia_kg_m2"].get<double>() + m * std::pow(body["x_cg_m"].get<double>(), 2)) {}
  void add(double dm, double x, double own_inertia = 0) { m += dm, mx += dm * x, io += own_inertia + dm * x * x; }
  void move(double dm, double x, double dx) { mx += dm * dx, io += dm * ((x + dx) * (x + dx) - x * x); }
  void expect_is(const json& body, const std::string& what) const {
    const double x = mx / m;
    EXPECT_NEAR(body["mass_kg"].get<double>(), m, 1e-12 * m) << what;
    EXPECT_NEAR(body["x_cg_m"].get<double>(), x, 1e-12 * std::fabs(x)) << what;
    EXPECT_NEAR(body["pitch_inertia_kg_m2"].get<double>(), io - m * x * x, 1e-11 * io) << what;
  }
};

TEST(EnvelopeApi, StructuredChangesAtTheirNominalLeaveTheExampleBitForBit) {
  const ExampleChanges e;
  const envelope::Variable mass = e.variable({{"variable", "payload_mass_kg"}, {"from", 0}, {"to", 50}, {"station_m", 1.143}});
  const envelope::Variable length =
      e.variable({{"variable", "payload_length_m"}, {"from", 0}, {"to", 0.5}, {"station_m", 2.0}, {"mass_per_length_kg_m", 20}});
  const envelope::Variable joints = e.variable({{"variable", "joint_count"}, {"from", 10}, {"to", 14}});
  for (const auto& [v, nominal] : {std::pair{mass, 0.0}, std::pair{length, 0.0}, std::pair{joints, 12.0}}) {
    json same = e.base;
    envelope::apply(same, v, nominal);
    EXPECT_EQ(same.dump(), e.base.dump()) << v.name;
  }
  // With the nonlinear tables the lengthening is refused at the variable.
  json nonlinear = json::parse(example("aerobee150"));
  nonlinear["design"] = {{"variable", "payload_length_m"}, {"from", 0}, {"to", 0.5}, {"station_m", 2.0}, {"mass_per_length_kg_m", 20}};
  Errors errors;
  envelope::read_design(nonlinear, errors);
  ASSERT_FALSE(errors.empty());
  EXPECT_EQ(errors.list().front().pointer, "/design/variable");
}

// 30 kg at the second block's station (1.143 m): the sustainer (the stage never dropped)
// takes it loaded and burnt out, the booster is untouched, and the block at that station
// takes it whole (a point mass at its own station: its inertias stay).
TEST(EnvelopeApi, APayloadOnTheExampleJoinsTheSustainerAndTheBlockByTheParallelAxisTheorem) {
  const ExampleChanges e;
  const double dm = 30, xp = 1.143;
  const json heavy = e.changed(e.variable({{"variable", "payload_mass_kg"}, {"from", 0}, {"to", 50}, {"station_m", xp}}), dm);
  for (const char* state : {"loaded", "burnt_out"}) {
    Moments expected(e.stage(e.base, 1)[state]);
    expected.add(dm, xp);
    expected.expect_is(e.stage(heavy, 1)[state], state);
    EXPECT_EQ(e.stage(heavy, 1)[state]["roll_inertia_kg_m2"], e.stage(e.base, 1)[state]["roll_inertia_kg_m2"]);
  }
  EXPECT_EQ(e.stage(heavy, 0), e.stage(e.base, 0));  // the booster
  const json &b0 = e.blocks(e.base), &b1 = e.blocks(heavy);
  ASSERT_EQ(b1.size(), b0.size());
  for (std::size_t i = 0; i < b0.size(); ++i) {
    json want = b0[i];
    if (i == 1) want["mass_kg"] = b0[i]["mass_kg"].get<double>() + dm;
    EXPECT_EQ(b1[i], want) << i;
  }
}

// 0.4 m more forward body at 2.0 m, 20 kg/m: every station aft of the cut moves aft by 0.4 m
// (blocks, segments, joints, fins, nozzles, the booster), the sustainer's part aft of the
// cut moves with them and the 8 kg section (a rod of 0.4 m at 2.2 m, a shell of the
// reference radius) joins it; the lift aft of the cut (C_Na less the nose's 2 per rad) moves
// aft too, so C_Na x_cp grows by (C_Na - 2) dL.
TEST(EnvelopeApi, ALengtheningOnTheExampleMovesTheAftStationsAndAddsTheSection) {
  const ExampleChanges e;
  const double cut = 2.0, dl = 0.4, ms = 20 * dl, xs = cut + dl / 2, r = 0.381 / 2;
  const json longer = e.changed(
      e.variable({{"variable", "payload_length_m"}, {"from", 0}, {"to", 0.5}, {"station_m", cut}, {"mass_per_length_kg_m", 20}}), dl);
  auto moved = [&](double x) { return x > cut ? x + dl : x; };
  double mf = 0, mxf = 0;  // the blocks forward of the cut: the part that stays
  for (const json& b : e.blocks(e.base))
    if (b["x_m"].get<double>() <= cut) mf += b["mass_kg"].get<double>(), mxf += b["mass_kg"].get<double>() * b["x_m"].get<double>();
  ASSERT_EQ(mf, 34.0194 + 34.0194 + 26.2619);
  for (const char* state : {"loaded", "burnt_out"}) {
    const json& before = e.stage(e.base, 1)[state];
    Moments expected(before);
    const double ma = expected.m - mf, xa = (expected.mx - mxf) / ma;
    expected.move(ma, xa, dl);
    expected.add(ms, xs, ms * dl * dl / 12);
    expected.expect_is(e.stage(longer, 1)[state], state);
    EXPECT_NEAR(e.stage(longer, 1)[state]["roll_inertia_kg_m2"].get<double>(), before["roll_inertia_kg_m2"].get<double>() + ms * r * r, 1e-12);
  }
  EXPECT_EQ(e.stage(longer, 0)["loaded"]["x_cg_m"].get<double>(), 8.7122 + dl);  // the booster, wholly aft
  EXPECT_EQ(e.stage(longer, 0)["burnt_out"]["pitch_inertia_kg_m2"], e.stage(e.base, 0)["burnt_out"]["pitch_inertia_kg_m2"]);
  EXPECT_EQ(e.stage(longer, 0)["nozzle_x_m"].get<double>(), 9.7282 + dl);
  EXPECT_EQ(e.stage(longer, 1)["nozzle_x_m"].get<double>(), 7.6962 + dl);
  EXPECT_EQ(longer["vehicle"]["geometry"]["fins"][0]["root_le_x_m"].get<double>(), 6.7056 + dl);
  EXPECT_EQ(longer["vehicle"]["geometry"]["nose"], e.base["vehicle"]["geometry"]["nose"]);
  const json &b0 = e.blocks(e.base), &b1 = e.blocks(longer);
  ASSERT_EQ(b1.size(), b0.size() + 1);
  for (std::size_t i = 0; i < b0.size(); ++i) EXPECT_EQ(b1[i]["x_m"].get<double>(), moved(b0[i]["x_m"])) << i;
  EXPECT_EQ(b1.back()["mass_kg"].get<double>(), ms);
  EXPECT_EQ(b1.back()["x_m"].get<double>(), xs);
  const json &s0 = e.base["vehicle"]["structure"], &s1 = longer["vehicle"]["structure"];
  for (std::size_t i = 0; i < s0["segments"].size(); ++i) {
    EXPECT_EQ(s1["segments"][i]["x_start_m"].get<double>(), moved(s0["segments"][i]["x_start_m"])) << i;
    EXPECT_EQ(s1["segments"][i]["x_end_m"].get<double>(), moved(s0["segments"][i]["x_end_m"])) << i;
  }
  EXPECT_EQ(s1["segments"].back()["x_end_m"].get<double>(), 7.6962 + dl);  // the body is dL longer
  for (std::size_t i = 0; i < s0["joints"].size(); ++i) EXPECT_EQ(s1["joints"][i]["x_m"].get<double>(), moved(s0["joints"][i]["x_m"])) << i;
  const json &a0 = e.base["vehicle"]["aero"], &a1 = longer["vehicle"]["aero"];
  for (std::size_t i = 0; i < a0["x_cp_m"].size(); ++i) {
    const double cna = a0["c_n_alpha_per_rad"][i];
    EXPECT_NEAR(cna * a1["x_cp_m"][i].get<double>(), cna * a0["x_cp_m"][i].get<double>() + (cna - 2) * dl, 1e-12 * cna * 10) << i;
  }
}

// 12 joints to 14: the three forward bays are the longest (0.762 m each, J1 at 0.762, J2 at
// 1.524); the first new joint halves the first (0.381 m), the second the next longest, the
// bay J1-J2 (1.143 m); each copies the joint forward of it (J1 for both, the nose having
// none), and the twelve given joints stay as they were. 12 to 11 removes the joint whose
// two bays are the shortest: J12 (7.112 .. 7.6962 m).
TEST(EnvelopeApi, AJointCountOnTheExampleAddsJointsInTheLongestBaysAndKeepsTheOthers) {
  const ExampleChanges e;
  const envelope::Variable joints = e.variable({{"variable", "joint_count"}, {"from", 10}, {"to", 14}});
  const json& given = e.base["vehicle"]["structure"]["joints"];
  const json more = e.changed(joints, 14)["vehicle"]["structure"]["joints"];
  ASSERT_EQ(more.size(), 14u);
  json want = json::array();
  for (const auto& [x, name] : {std::pair{0.381, "added 1"}, std::pair{1.143, "added 2"}}) {
    json j = given[0];
    j["x_m"] = x, j["name"] = name;
    want.push_back(j);
  }
  EXPECT_EQ(more[0], want[0]);
  EXPECT_EQ(more[1], given[0]);
  EXPECT_EQ(more[2], want[1]);
  for (std::size_t i = 1; i < given.size(); ++i) EXPECT_EQ(more[i + 2], given[i]) << i;
  const json fewer = e.changed(joints, 11)["vehicle"]["structure"]["joints"];
  ASSERT_EQ(fewer.size(), 11u);
  for (std::size_t i = 0; i < 11; ++i) EXPECT_EQ(fewer[i], given[i]) << i;
}
// The lock-in probability (a Monte Carlo of every evaluation) is a criterion like the others:
// its margin along the curve is the allowed probability less the gated upper bound, positive
// exactly where the check passes.
TEST(EnvelopeApi, TheLockInProbabilityIsACriterionWithItsBoundAsTheMargin) {
  json body = constant_case();
  body.erase("analyses");
  body["analyses"]["monte-carlo"]["options"] = {
      {"t_end_s", 60}, {"samples", 12}, {"dispersions", {{"c_l_delta_scale", {{"distribution", "uniform"}, {"low", 0.9}, {"high", 1.1}}}}}};
  body["design"] = {{"variable", "/vehicle/fins/cant_deg"}, {"from", 0.2}, {"to", 0.3}, {"points", 3}};
  body["criterion"] = {{"kind", "max_lock_in_probability"}, {"max_probability", 0.3}};
  const json r = run_json(body, 200);
  ASSERT_GE(r.at("curve").size(), 3u) << r.dump().substr(0, 2000);
  std::size_t passed = 0;
  for (const json& p : r["curve"]) {
    ASSERT_TRUE(p.at("margin").is_number()) << p.dump();
    EXPECT_DOUBLE_EQ(p["margin"].get<double>(), 0.3 - p.at("figures").at("upper_bound").get<double>());
    EXPECT_EQ(p.at("outcome"), p["margin"].get<double>() >= 0 ? "pass" : "fail") << p.dump();
    passed += p["outcome"] == "pass";
  }
  EXPECT_GT(passed, 0u);
  EXPECT_LT(passed, r["curve"].size()) << "near cant 0.25 deg the spin ends near p_res: lock-ins";
}

// A variable the criterion's analysis does not read: the joint count changes only
// vehicle.structure, which the motion (no_lock_in) never reads, so every evaluation is the same
// case to it. The envelope says so, in its sentence and its warnings, instead of a bare
// "holds everywhere"; a variable that matters (the cant above) gets no such warning.
// The nozzle offset's angle with no nozzle offset moves nothing: the motion runs are the same
// at every value, and the result says so instead of a bare "holds everywhere".
TEST(EnvelopeApi, AVariableTheCriterionDoesNotReadIsSaidToSayNothing) {
  json body = constant_case();
  body["analyses"]["motion"]["options"]["output_interval_s"] = 0.5;
  body["asymmetries"] = {{"nozzle_offset_m", 0.0}, {"nozzle_offset_angle_deg", 0.0}};
  body["design"] = {{"variable", "/asymmetries/nozzle_offset_angle_deg"}, {"from", 0}, {"to", 90}, {"points", 3}};
  body["criterion"] = {{"kind", "no_lock_in"}};
  const json r = run_json(body, 200);
  ASSERT_EQ(r.at("curve").size(), 3u) << r.dump().substr(0, 1500);
  EXPECT_EQ(r["curve"][0]["figures"], r["curve"][2]["figures"]);
  const std::string said = "the criterion gave the same outcome and figures at every value of /asymmetries/nozzle_offset_angle_deg";
  EXPECT_NE(r.at("message").get<std::string>().find(said), std::string::npos) << r["message"];
  const json& w = r.at("provenance").at("warnings");
  EXPECT_TRUE(std::any_of(w.begin(), w.end(), [&](const json& s) { return s.get<std::string>().rfind(said, 0) == 0; })) << w.dump();
  json cant = constant_case();
  cant["design"] = {{"variable", "/vehicle/fins/cant_deg"}, {"from", 0.2}, {"to", 0.21}, {"points", 2}};
  cant["criterion"] = {{"kind", "no_lock_in"}};
  const json c = run_json(cant, 200);
  EXPECT_EQ(c.at("message").get<std::string>().find("the same outcome"), std::string::npos) << c["message"];
  EXPECT_EQ(c.at("provenance").at("warnings"), json::array()) << c["provenance"].dump();
}

// joint_count (and a pointer into vehicle.structure) changes only the structure, which only
// flex_cg_tolerance_margin's analysis reads: with any other criterion a 422 at the variable
// naming the criterion and the one that reads it, before anything runs, instead of a flat
// envelope (walked on the Aerobee 150: "holds everywhere").
TEST(EnvelopeApi, AStructureOnlyVariableWithACriterionThatDoesNotReadTheStructureIsA422) {
  json body = json::parse(example("aerobee150"));
  body["criterion"] = {{"kind", "no_lock_in"}};
  for (const json& design : {json{{"variable", "joint_count"}, {"from", 10}, {"to", 14}, {"points", 3}},
                             json{{"variable", "/vehicle/structure/joints/0/slop_deg"}, {"from", 0}, {"to", 0.05}}}) {
    body["design"] = design;
    const json p = run_json(body, 422);
    ASSERT_TRUE(has_pointer(p, "/design/variable")) << p.dump();
    const std::string said = p.at("errors")[0].at("detail");
    for (const char* named : {"no_lock_in", "motion", "vehicle.structure", "/v1/flex", "flex_cg_tolerance_margin"})
      EXPECT_NE(said.find(named), std::string::npos) << named << ": " << said;
    EXPECT_NE(said.find(design["variable"].get<std::string>()), std::string::npos) << said;
  }
  body["criterion"] = {{"kind", "cg_tolerance_margin"}, {"expected_cg_offset_m", 0.001}};
  body["design"] = json::array({{{"variable", "payload_mass_kg"}, {"from", 0}, {"to", 10}, {"station_m", 1.0}},
                                {{"variable", "joint_count"}, {"from", 10}, {"to", 14}}});
  const json p = run_json(body, 422);
  EXPECT_TRUE(has_pointer(p, "/design/1/variable")) << p.dump();
  EXPECT_FALSE(has_pointer(p, "/design/0/variable")) << p.dump();
}

// The maximum number of joints (the seed's section 6 question) with the criterion that reads
// the structure: the flexible vehicle's c.g. tolerance after the first FLEXCOR pass. On the
// Aerobee 150 with its thrust misalignment cut to 0.05 deg and no c.g. offset (with the
// example's 0.3 deg the first pass finds no tolerance at any joint count: the fins cannot
// drive the spin through resonance at some orientation of the family even without an offset),
// more joints cost tolerance. The second method: the check itself on the case with the limit's
// joint count passes, and with one more it fails.
TEST(EnvelopeApi, TheMaximumJointCountIsWhereTheFlexibleToleranceStopsCoveringTheOffset) {
  json body = json::parse(example("aerobee150"));
  body["asymmetries"]["cg_offset_m"] = 0.0;
  body["asymmetries"]["thrust_misalignment_deg"] = 0.05;
  const json criterion = {{"kind", "flex_cg_tolerance_margin"}, {"expected_cg_offset_m", 0.0005}, {"min_margin_factor", 2.0}, {"pass", 1}};
  body["design"] = {{"variable", "joint_count"}, {"from", 0}, {"to", 12}, {"points", 5}};
  body["criterion"] = criterion;
  const json r = run_json(body, 200);
  ASSERT_EQ(r.at("crossings").size(), 1u) << r.dump().substr(0, 3000);
  const json& x = r["crossings"][0];
  EXPECT_EQ(x.at("kind"), "upper") << x.dump();
  const long limit = x.at("limit").get<long>();
  EXPECT_GT(limit, 0);
  EXPECT_LT(limit, 12);
  Errors errors;
  const json design = envelope::read_design(body, errors);
  ASSERT_TRUE(errors.empty());
  const envelope::Variable joints = envelope::variable(design[0]);
  for (const long n : {limit, limit + 1}) {
    json check = body;
    check.erase("design");
    check.erase("criterion");
    envelope::apply(check, joints, static_cast<double>(n));
    ASSERT_EQ(check["vehicle"]["structure"]["joints"].size(), static_cast<std::size_t>(n));
    check["criteria"] = json::array({criterion});
    const json c = rollres::testing::run_json("checks", check, 200);
    EXPECT_EQ(c["criteria"][0]["status"], n == limit ? "pass" : "fail") << n << " joints: " << c["criteria"][0].dump();
  }
  // The rigid vehicle's tolerance (pass 0) is the same at every joint count.
  for (const auto& p : r.at("curve")) EXPECT_EQ(p["figures"]["rigid_tolerance_m"], r["curve"][0]["figures"]["rigid_tolerance_m"]);
}

// An integer variable's values are JSON integers everywhere (the design echo, the curve, the
// nominal) and integers in the CSV: 4, not 4.0.
TEST(EnvelopeApi, AnIntegerVariablesValuesAreIntegersInTheResultAndTheCsv) {
  json body = constant_case();
  body["analyses"]["motion"]["options"]["output_interval_s"] = 0.5;
  body["analyses"]["motion"]["options"]["t_end_s"] = 5;
  body["design"] = {{"variable", "/vehicle/fins/count"}, {"from", 3}, {"to", 6}, {"points", 4}};
  body["criterion"] = {{"kind", "no_lock_in"}};
  const json r = run_json(body, 200);
  const json& d = r.at("design").at(0);
  EXPECT_TRUE(d.at("integer").get<bool>());
  for (const char* k : {"from", "to", "nominal"}) EXPECT_TRUE(d.at(k).is_number_integer()) << k << ": " << d.dump();
  EXPECT_TRUE(r.at("nominal").at("value").is_number_integer()) << r["nominal"].dump();
  ASSERT_EQ(r.at("curve").size(), 4u);
  for (const json& p : r["curve"]) EXPECT_TRUE(p.at("value").is_number_integer()) << p["value"].dump();
  const Reply csv = run("envelope", body.dump(), Format::csv);
  ASSERT_EQ(csv.status, 200);
  for (const char* row : {"\n3,", "\n4,", "\n5,", "\n6,"}) EXPECT_NE(csv.body.find(row), std::string::npos) << row << csv.body.substr(0, 400);
  EXPECT_EQ(csv.body.find(".0,"), std::string::npos) << csv.body.substr(0, 400);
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

// ---- US customary requests (docs/service.md "Units") -------------------------------------------
// A US request spells the design variable in its units (payload_mass_lbm, a pointer to the
// field as the case spells it) and gives from/to/tolerance in them; its SI twin here is written
// by hand with NIST SP 811's exact factors. The US envelope is the SI twin's, every value of
// a variable divided by its unit.
constexpr double kLbm = 0.45359237, kIn = 0.0254;

// The gate test's case (cant 0.238 deg: the payload limit is near 122 kg), in US units: the
// case by the library's outbound conversion, the design as given.
json with_design(json c, const json& design) {
  c["vehicle"]["fins"]["cant_deg"] = 0.238;
  c["analyses"]["motion"]["options"]["output_interval_s"] = 0.5;
  c["design"] = design;
  c["criterion"] = {{"kind", "no_lock_in"}};
  return c;
}

json us_request(const json& design) {
  json c = constant_case();
  units::result_to_us(c);
  c["units"] = "us";
  return with_design(c, design);
}

json si_twin_request(const json& design) { return with_design(constant_case(), design); }

// us * f agrees with si to 1e-12 relative, number by number (arrays alike); nulls alike.
void expect_converted(const json& us, const json& si, double f, const std::string& what) {
  if (si.is_array()) {
    ASSERT_TRUE(us.is_array()) << what;
    ASSERT_EQ(us.size(), si.size()) << what;
    for (std::size_t i = 0; i < si.size(); ++i) expect_converted(us[i], si[i], f, what + "/" + std::to_string(i));
    return;
  }
  if (!si.is_number()) {
    EXPECT_EQ(us, si) << what;
    return;
  }
  ASSERT_TRUE(us.is_number()) << what << ": " << us.dump();
  EXPECT_NEAR(us.get<double>() * f, si.get<double>(), 1e-12 * std::fabs(si.get<double>())) << what;
}

const json kPayloadLbm = {{"variable", "payload_mass_lbm"}, {"from", 220}, {"to", 330}, {"points", 5},
                          {"station_in", 170}, {"included_lbm", 220}, {"tolerance", 0.5}};
const json kPayloadKg = {{"variable", "payload_mass_kg"}, {"from", 220 * kLbm}, {"to", 330 * kLbm}, {"points", 5},
                         {"station_m", 170 * kIn}, {"included_kg", 220 * kLbm}, {"tolerance", 0.5 * kLbm}};

TEST(EnvelopeApi, AUsRequestGivesItsSiTwinsEnvelopeInPoundsAndInches) {
  envelope::EvaluationMemo::instance().clear();
  const json us = run_json(us_request(kPayloadLbm), 200);
  const json si = run_json(si_twin_request(kPayloadKg), 200);
  EXPECT_EQ(us.at("provenance").at("units"), "us");
  const json& d = us.at("design").at(0);
  EXPECT_EQ(d.at("variable"), "payload_mass_lbm");
  expect_converted(d.at("station_in"), si["design"][0]["station_m"], kIn, "station");
  for (const char* k : {"from", "to", "tolerance", "nominal"}) expect_converted(d.at(k), si["design"][0][k], kLbm, k);
  expect_converted(d.at("included_lbm"), si["design"][0]["included_kg"], kLbm, "included");
  EXPECT_NEAR(d["from"].get<double>(), 220, 1e-12);
  EXPECT_NEAR(d["tolerance"].get<double>(), 0.5, 1e-14);
  ASSERT_EQ(us.at("crossings").size(), 1u) << us.dump().substr(0, 2000);
  ASSERT_EQ(si.at("crossings").size(), 1u);
  for (const char* k : {"limit", "bracket", "unavailable_at"}) expect_converted(us["crossings"][0][k], si["crossings"][0][k], kLbm, k);
  EXPECT_EQ(us["crossings"][0]["kind"], "upper");
  EXPECT_EQ(us["crossings"][0]["status"], "converged");
  expect_converted(us.at("holds"), si.at("holds"), kLbm, "holds");
  for (const char* k : {"value", "lower_limit", "upper_limit"}) expect_converted(us["nominal"][k], si["nominal"][k], kLbm, k);
  EXPECT_EQ(us["nominal"]["holds"], si["nominal"]["holds"]);
  ASSERT_EQ(us.at("curve").size(), si.at("curve").size());
  for (std::size_t i = 0; i < si["curve"].size(); ++i) {
    expect_converted(us["curve"][i]["value"], si["curve"][i]["value"], kLbm, "curve");
    EXPECT_EQ(us["curve"][i]["outcome"], si["curve"][i]["outcome"]) << i;
  }
  EXPECT_EQ(us.at("runs"), si.at("runs"));
  // The sentence too: "... in payload_mass_lbm; holds up to <limit in lbm> (fails from ...)".
  char limit[80];
  std::snprintf(limit, sizeof limit, "holds up to %.6g (fails from %.6g)", us["crossings"][0]["limit"].get<double>(),
                us["crossings"][0]["bracket"][1].get<double>());
  EXPECT_NE(us.at("message").get<std::string>().find(std::string("in payload_mass_lbm; ") + limit), std::string::npos) << us["message"];
  // The limit itself, against the closed form of the gate test below (station 4.318 m):
  // within the bracket, on the side that holds.
  const Spin s;
  const double p_end = rollres::units::deg_to_rad(0.238) * 2 * s.V * 5 / (s.d * 20) * (1 - std::exp(-60 / s.tau));
  const double xp = 170 * kIn, m0 = 220 * kLbm;
  auto p_res = [&](double dm) {
    const double m = 400 + dm, x = 4 + dm * (xp - 4) / m, I = 1500 + 400 * (4 - x) * (4 - x) + dm * (xp - x) * (xp - x);
    return std::sqrt(s.qA * 10 * (4.5 - x) / I) / std::sqrt(1 - 15 / I);
  };
  double lo = 0, hi = 200;
  for (int i = 0; i < 200; ++i) (p_res(0.5 * (lo + hi)) > p_end ? lo : hi) = 0.5 * (lo + hi);
  const double limit_lbm = (m0 + lo) / kLbm;
  EXPECT_LE(us["crossings"][0]["limit"].get<double>(), limit_lbm);
  EXPECT_GE(us["crossings"][0]["limit"].get<double>(), limit_lbm - 0.5);
  // CSV in US units: the variable's column renamed and in lbm.
  const Reply csv = run("envelope", us_request(kPayloadLbm).dump(), Format::csv);
  ASSERT_EQ(csv.status, 200);
  ASSERT_EQ(csv.body.rfind("payload_mass_lbm,outcome,margin,stage,message\n", 0), 0u) << csv.body.substr(0, 200);
  const std::string row = csv.body.substr(csv.body.find('\n') + 1);
  EXPECT_NEAR(std::stod(row.substr(0, row.find(','))), us["curve"][0]["value"].get<double>(), 1e-8);
}

// Two variables, one of them a pointer to a field the US case spells in inches: the grid, the
// refined edges (each along its own variable, at the other's value) and the boundary in the
// request's units.
TEST(EnvelopeApi, AUsTwoDimensionalEnvelopeIsItsSiTwinsInTheRequestsUnits) {
  json payload = kPayloadLbm, payload_kg = kPayloadKg;
  payload["points"] = payload_kg["points"] = 3;
  payload["tolerance"] = 5, payload_kg["tolerance"] = 5 * kLbm;
  const json diameter = {{"variable", "/vehicle/reference_diameter_in"}, {"from", 14.5}, {"to", 15.5}, {"points", 3}, {"tolerance", 0.05}};
  const json diameter_m = {{"variable", "/vehicle/reference_diameter_m"}, {"from", 14.5 * kIn}, {"to", 15.5 * kIn}, {"points", 3}, {"tolerance", 0.05 * kIn}};
  const json us = run_json(us_request(json::array({payload, diameter})), 200);
  const json si = run_json(si_twin_request(json::array({payload_kg, diameter_m})), 200);
  EXPECT_EQ(us.at("design").at(1).at("variable"), "/vehicle/reference_diameter_in");
  expect_converted(us["design"][1]["nominal"], si["design"][1]["nominal"], kIn, "nominal diameter");
  expect_converted(us.at("grid").at("a"), si["grid"]["a"], kLbm, "grid a");
  expect_converted(us["grid"]["b"], si["grid"]["b"], kIn, "grid b");
  EXPECT_EQ(us["grid"]["outcome"], si["grid"]["outcome"]);
  ASSERT_EQ(us.at("edges").size(), si.at("edges").size());
  ASSERT_GE(si["edges"].size(), 1u) << si.dump().substr(0, 2000);
  for (std::size_t i = 0; i < si["edges"].size(); ++i) {
    const json &u = us["edges"][i], &e = si["edges"][i];
    const bool mass = e["along"] == "payload_mass_kg";
    EXPECT_EQ(u["along"], mass ? "payload_mass_lbm" : "/vehicle/reference_diameter_in") << i;
    expect_converted(u["limit"], e["limit"], mass ? kLbm : kIn, "edge limit");
    expect_converted(u["bracket"], e["bracket"], mass ? kLbm : kIn, "edge bracket");
    expect_converted(u["at"], e["at"], mass ? kIn : kLbm, "edge at");
  }
  ASSERT_EQ(us.at("boundary").size(), si.at("boundary").size());
  for (std::size_t l = 0; l < si["boundary"].size(); ++l)
    for (std::size_t k = 0; k < si["boundary"][l].size(); ++k) {
      expect_converted(us["boundary"][l][k][0], si["boundary"][l][k][0], kLbm, "boundary a");
      expect_converted(us["boundary"][l][k][1], si["boundary"][l][k][1], kIn, "boundary b");
    }
  ASSERT_EQ(us.at("curve").size(), si.at("curve").size());
  for (std::size_t i = 0; i < si["curve"].size(); ++i) {
    expect_converted(us["curve"][i]["values"][0], si["curve"][i]["values"][0], kLbm, "curve a");
    expect_converted(us["curve"][i]["values"][1], si["curve"][i]["values"][1], kIn, "curve b");
  }
  const Reply csv = run("envelope", us_request(json::array({payload, diameter})).dump(), Format::csv);
  EXPECT_EQ(csv.body.rfind("payload_mass_lbm,/vehicle/reference_diameter_in,outcome,", 0), 0u) << csv.body.substr(0, 200);
}

// The variable is spelled in the case's system, like every field: an SI spelling in a US
// case, or a US one in an SI case, is a 422 at the variable that says how to write it.
TEST(EnvelopeApi, AVariableSpelledInTheOtherSystemIsA422AtTheVariable) {
  for (const auto& [spelled, write] : {std::pair{"payload_mass_kg", "payload_mass_lbm"}, std::pair{"/vehicle/reference_diameter_m", "reference_diameter_in"}}) {
    json d = kPayloadLbm;
    d["variable"] = spelled;
    const json p = run_json(us_request(d), 422);
    EXPECT_TRUE(has_pointer(p, "/design/variable")) << p.dump();
    EXPECT_NE(p.dump().find(write), std::string::npos) << p.dump();
  }
  json d = kPayloadKg;
  d["variable"] = "payload_mass_lbm";
  const json p = run_json(si_twin_request(d), 422);
  EXPECT_TRUE(has_pointer(p, "/design/variable")) << p.dump();
  EXPECT_NE(p.dump().find("payload_mass_kg"), std::string::npos) << p.dump();
}

// rollres check's envelope_margin on a US case: the envelope under analyses/envelope in US
// units, the flown value and limits in the figures in them, the fraction unitless.
TEST(EnvelopeApi, AUsCheckOfTheEnvelopeMarginGivesItsFiguresInPounds) {
  auto check = [](json c, const json& design) {
    json env = {{"design", design}, {"criterion", {{"kind", "no_lock_in"}}}, {"analyses", c["analyses"]}};
    c.erase("design"), c.erase("criterion");
    c["analyses"]["envelope"] = env;
    c["analyses"].erase("motion");
    c["criteria"] = json::array({{{"kind", "envelope_margin"}, {"min_margin_fraction", 0.1}}});
    return rollres::testing::run_json("checks", c, 200).at("criteria").at(0);
  };
  const json us = check(us_request(kPayloadLbm), kPayloadLbm), si = check(si_twin_request(kPayloadKg), kPayloadKg);
  EXPECT_EQ(us.at("status"), si.at("status")) << us.dump();
  const json &fu = us.at("figures"), &fs = si.at("figures");
  EXPECT_EQ(fu.at("variable"), "payload_mass_lbm");
  for (const char* k : {"flown_value", "lower_limit", "upper_limit"}) expect_converted(fu.at(k), fs.at(k), kLbm, k);
  EXPECT_NEAR(fu.at("flown_value").get<double>(), 220, 1e-9);
  EXPECT_NEAR(fu.at("margin_fraction").get<double>(), fs.at("margin_fraction").get<double>(), 1e-12);
  // The sentence says it in pounds: the flown 220 lbm (99.79 kg in the SI twin).
  EXPECT_EQ(us.at("message").get<std::string>().rfind("the flown value 220 of payload_mass_lbm is ", 0), 0u) << us["message"];
  EXPECT_EQ(si.at("message").get<std::string>().rfind("the flown value 99.79 of payload_mass_kg is ", 0), 0u) << si["message"];
}

}  // namespace
}  // namespace rollres::api
