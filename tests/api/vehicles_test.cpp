// The example vehicles, the generated-trajectory case form, /v1/trajectory and
// /v1/aero/estimate through api::run: happy paths and 422s with their pointers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "api/dispatch.hpp"
#include "api/json_case.hpp"
#include "core/flight_condition.hpp"
#include "core/units.hpp"

namespace rollres::api {
namespace {

using json = nlohmann::json;

json example_json(const char* name) { return json::parse(example(name)); }

// An example read as a case (its options left aside); problems go to `errors`.
core::Case read_example_case(const json& ex, Errors& errors) {
  Reader root(ex, "", errors);
  core::Case c = read_case(root);
  root.raw("options");
  return c;
}

Reply run_json(const char* analysis, const json& body) { return run(analysis, body.dump(), Format::json); }

// The pointers of a 422 reply.
std::vector<std::string> pointers(const Reply& r) {
  std::vector<std::string> out;
  const json j = json::parse(r.body);
  for (const auto& e : j.value("errors", json::array())) out.push_back(e.at("pointer").get<std::string>());
  return out;
}

bool has_pointer(const Reply& r, const std::string& p) {
  for (const auto& x : pointers(r))
    if (x == p) return true;
  return false;
}

std::string dump_pointers(const Reply& r) {
  std::string s;
  for (const auto& p : pointers(r)) s += p + " ";
  return s + r.body.substr(0, 600);
}

TEST(Examples, BothExamplesAreValidCasesForTheCaseAnalyses) {
  for (const char* name : {"aerobee150", "aerobee350"}) {
    for (const char* analysis : {"motion", "resonance", "cg-tolerance"}) {
      const Reply r = run(analysis, example(name), Format::json);
      EXPECT_EQ(r.status, 200) << name << " " << analysis << ": " << r.body.substr(0, 800);
    }
    // The example flies its generated trajectory to the end.
    const Reply m = run("motion", example(name), Format::json);
    ASSERT_EQ(m.status, 200) << m.body.substr(0, 800);
    EXPECT_EQ(json::parse(m.body)["status"], "completed") << name;
  }
}

TEST(Examples, GeneratedCaseCarriesTheStackAndTheFlight) {
  const json ex = example_json("aerobee150");
  Errors errors;
  const core::Case c = read_example_case(ex, errors);
  ASSERT_TRUE(errors.empty()) << errors.list().front().pointer << " " << errors.list().front().detail;
  EXPECT_TRUE(core::validate(c).empty());
  // Loaded mass at 0 is the sum of the stages' loaded masses.
  const auto& stages = ex["trajectory"]["generate"]["stages"];
  const double m0 = stages[0]["loaded"]["mass_kg"].get<double>() + stages[1]["loaded"]["mass_kg"].get<double>();
  EXPECT_NEAR(c.vehicle.mass.mass_kg.front(), m0, 1e-9 * m0);
  // The trajectory's first point is rail exit, with the speed the trajectory analysis reports there.
  const Reply tr = run("trajectory", example("aerobee150"), Format::json);
  ASSERT_EQ(tr.status, 200) << tr.body.substr(0, 500);
  const json result = json::parse(tr.body);
  for (const auto& e : result["events"])
    if (e["kind"] == "rail_exit") {
      EXPECT_DOUBLE_EQ(c.trajectory.time_s.front(), e["time_s"].get<double>());
      EXPECT_DOUBLE_EQ(c.trajectory.velocity_m_s.front(), e["velocity_m_s"].get<double>());
    }
}

TEST(Examples, Aerobee150SteadyRollMeetsResonance) {
  // Spec 9.4 and section 10: the altitude where p_ss = -2 V C_ld delta / (d C_lp) meets
  // p_res. The seed says about 58,000 ft, and the example's fin span is calibrated to it
  // (scripts/make_examples.py, through /v1/cg-tolerance's crossing): found again here from
  // the definitions on the case's own flight model, it lies within 1% of 58,000 ft.
  const json ex = example_json("aerobee150");
  Errors errors;
  const core::Case c = read_example_case(ex, errors);
  ASSERT_TRUE(errors.empty()) << errors.list().front().pointer << " " << errors.list().front().detail;
  const core::FlightModel model(c);
  const auto& times = model.trajectory_times();
  double t_cross = -1;
  for (std::size_t i = 1; i < times.size() && t_cross < 0; ++i) {
    const core::FlightCondition a = model.at(times[i - 1]), b = model.at(times[i]);
    const double ga = a.p_ss(c.vehicle.fins.cant_rad) - a.p_res(), gb = b.p_ss(c.vehicle.fins.cant_rad) - b.p_res();
    if (a.qbar_pa > 1000 && ga < 0 && gb >= 0) {
      // Bisection on the interpolated condition.
      double lo = times[i - 1], hi = times[i];
      for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (lo + hi);
        const core::FlightCondition m = model.at(mid);
        (m.p_ss(c.vehicle.fins.cant_rad) - m.p_res() < 0 ? lo : hi) = mid;
      }
      t_cross = 0.5 * (lo + hi);
    }
  }
  ASSERT_GT(t_cross, 0) << "the steady roll rate never reaches p_res";
  const core::FlightCondition f = model.at(t_cross);
  // Recompute both rates from their definitions (docs/physics.md §0 and 9.4).
  const double area = units::kPi * f.diameter_m * f.diameter_m / 4;
  const double c_ma = -f.c_n_alpha * (f.x_cp_m - f.x_cg_m) / f.diameter_m;
  const double omega = std::sqrt(-f.qbar_pa * area * f.diameter_m * c_ma / f.pitch_inertia_kg_m2);
  const double p_res = omega / std::sqrt(1 - f.roll_inertia_kg_m2 / f.pitch_inertia_kg_m2);
  const double p_ss = -2 * f.velocity_m_s * f.c_l_delta * c.vehicle.fins.cant_rad / (f.diameter_m * f.c_lp);
  EXPECT_NEAR(p_ss, p_res, 1e-6 * p_res);
  EXPECT_NEAR(units::m_to_ft(f.altitude_m), 58000.0, 580.0);
  const double alt_ft = units::m_to_ft(f.altitude_m);
  std::printf("Aerobee 150 example: p_ss meets p_res at t = %.2f s, altitude %.0f ft (seed: about 58,000 ft; gap %+.0f ft, %+.1f%%), "
              "p = %.2f Hz, Mach %.2f; %.0f ft above the launch site\n",
              t_cross, alt_ft, alt_ft - 58000.0, 100.0 * (alt_ft - 58000.0) / 58000.0, units::rad_s_to_hz(p_res), f.mach,
              units::m_to_ft(f.altitude_m - ex["trajectory"]["generate"]["launch_altitude_m"].get<double>()));
}

// The reported max qbar is refined between output samples: from the 0.5 s grid it is at
// least the largest sample and agrees with the largest sample of a 0.05 s grid (a second
// method) to 1e-4, which the 0.5 s sample alone does not reach.
TEST(Trajectory, MaxQbarIsRefinedBetweenSamples) {
  json coarse = example_json("aerobee150");
  json fine = coarse;
  fine["trajectory"]["generate"]["output_interval_s"] = 0.05;
  fine["trajectory"]["generate"]["max_time_s"] = 400.0;  // the sample cap counts max_time_s
  const json a = json::parse(run("trajectory", coarse.dump(), Format::json).body);
  const json b = json::parse(run("trajectory", fine.dump(), Format::json).body);
  double sample_max = 0;
  for (const auto& q : a["series"]["qbar_pa"]) sample_max = std::max(sample_max, q.get<double>());
  double fine_max = 0;
  for (const auto& q : b["series"]["qbar_pa"]) fine_max = std::max(fine_max, q.get<double>());
  const double refined = a["summary"]["max_qbar_pa"];
  EXPECT_GE(refined, sample_max);
  EXPECT_NEAR(refined, fine_max, 1e-4 * fine_max);
  EXPECT_GT(std::fabs(sample_max - fine_max), std::fabs(refined - fine_max));
  EXPECT_NEAR(a["summary"]["max_qbar_time_s"].get<double>(), b["summary"]["max_qbar_time_s"].get<double>(), 0.05);
}

TEST(Trajectory, AnalysisReportsEventsAndContinuousMass) {
  const Reply r = run("trajectory", example("aerobee150"), Format::json);
  ASSERT_EQ(r.status, 200) << r.body.substr(0, 500);
  const json j = json::parse(r.body);
  EXPECT_EQ(j["status"], "completed");
  std::vector<std::string> kinds;
  for (const auto& e : j["events"]) kinds.push_back(e["kind"]);
  for (const char* k : {"ignition", "rail_exit", "burnout", "separation", "apogee"})
    EXPECT_NE(std::find(kinds.begin(), kinds.end(), k), kinds.end()) << k;
  // Mass never rises, and falls by more than mdot dt only at the separation.
  const auto& t = j["series"]["time_s"];
  const auto& m = j["series"]["mass_kg"];
  const auto& mdot = j["series"]["mass_flow_kg_s"];
  int jumps = 0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double dm = m[i - 1].get<double>() - m[i].get<double>();
    EXPECT_GE(dm, -1e-9);
    const double bound = 1.001 * (t[i].get<double>() - t[i - 1].get<double>()) *
                             std::max(mdot[i - 1].get<double>(), mdot[i].get<double>()) + 1e-9;
    if (dm > bound) ++jumps;
  }
  EXPECT_EQ(jumps, 1);
  const Reply csv = run("trajectory", example("aerobee150"), Format::csv);
  EXPECT_EQ(csv.status, 200);
  EXPECT_EQ(csv.body.rfind("time_s,altitude_m", 0), 0u);
}

TEST(Trajectory, ThrustTableWithConstantMassFlowDerivesTheBurntOutMass) {
  json ex = example_json("aerobee150");
  json& st = ex["trajectory"]["generate"]["stages"][1];
  const double thrust = st["thrust_n"].get<double>(), burn = st["burn_time_s"].get<double>();
  st.erase("thrust_n");
  st.erase("burn_time_s");
  st.erase("specific_impulse_s");
  st["burnt_out"].erase("mass_kg");
  st["thrust"] = {{"time_s", {0.0, 1.0, burn}}, {"thrust_n", {0.8 * thrust, thrust, thrust}}};
  st["mass_flow_kg_s"] = 9.0;
  ex["options"] = {{"include_case_tables", true}};
  const Reply r = run_json("trajectory", ex);
  ASSERT_EQ(r.status, 200) << r.body.substr(0, 600);
  const json j = json::parse(r.body);
  const double loaded = st["loaded"]["mass_kg"].get<double>();
  for (const auto& e : j["events"])
    if (e["kind"] == "burnout" && e["stage"] == "sustainer") {
      EXPECT_NEAR(e["mass_kg"].get<double>(), loaded - 9.0 * burn, 1e-9 * loaded);
    }
  EXPECT_EQ(j["provenance"]["options"]["include_case_tables"], true);
  const json& mass = j["case_tables"]["mass"];
  EXPECT_EQ(mass["time_s"].size(), mass["mass_kg"].size());
  EXPECT_DOUBLE_EQ(j["case_tables"]["propulsion"]["nozzle_x_m"].get<double>(), st["nozzle_x_m"].get<double>());
}

TEST(BadInput, NegativeThrust) {
  json ex = example_json("aerobee150");
  ex["trajectory"]["generate"]["stages"][1]["thrust_n"] = -100.0;
  for (const char* a : {"trajectory", "motion"}) {
    const Reply r = run_json(a, ex);
    EXPECT_EQ(r.status, 422);
    EXPECT_TRUE(has_pointer(r, "/trajectory/generate/stages/1/thrust_n")) << dump_pointers(r);
  }
  json table = example_json("aerobee150");
  table["trajectory"]["generate"]["stages"][0].erase("thrust_n");
  table["trajectory"]["generate"]["stages"][0].erase("burn_time_s");
  table["trajectory"]["generate"]["stages"][0]["thrust"] = {{"time_s", {0.0, 1.0, 2.5}}, {"thrust_n", {80000.0, -1.0, 70000.0}}};
  const Reply r = run_json("trajectory", table);
  EXPECT_EQ(r.status, 422);
  EXPECT_TRUE(has_pointer(r, "/trajectory/generate/stages/0/thrust/thrust_n/1")) << dump_pointers(r);
}

TEST(BadInput, StageWithNoBurnTime) {
  json ex = example_json("aerobee150");
  ex["trajectory"]["generate"]["stages"][0]["burn_time_s"] = 0.0;
  Reply r = run_json("resonance", ex);
  EXPECT_EQ(r.status, 422);
  EXPECT_TRUE(has_pointer(r, "/trajectory/generate/stages/0/burn_time_s")) << dump_pointers(r);
  ex["trajectory"]["generate"]["stages"][0].erase("burn_time_s");
  r = run_json("trajectory", ex);
  EXPECT_EQ(r.status, 422);
  EXPECT_TRUE(has_pointer(r, "/trajectory/generate/stages/0/burn_time_s")) << dump_pointers(r);
  // A thrust table with a single point burns for no time.
  json table = example_json("aerobee150");
  table["trajectory"]["generate"]["stages"][0].erase("thrust_n");
  table["trajectory"]["generate"]["stages"][0].erase("burn_time_s");
  table["trajectory"]["generate"]["stages"][0]["thrust"] = {{"time_s", {0.0}}, {"thrust_n", {80000.0}}};
  r = run_json("trajectory", table);
  EXPECT_EQ(r.status, 422);
  EXPECT_TRUE(has_pointer(r, "/trajectory/generate/stages/0/thrust/time_s")) << dump_pointers(r);
}

TEST(BadInput, FinsWithZeroSpan) {
  json req = {{"geometry", example_json("aerobee350")["vehicle"]["geometry"]}};
  req["geometry"]["fins"][0]["span_m"] = 0.0;
  const Reply r = run_json("aero/estimate", req);
  EXPECT_EQ(r.status, 422);
  EXPECT_TRUE(has_pointer(r, "/geometry/fins/0/span_m")) << dump_pointers(r);
}

TEST(BadInput, MachTablesOutOfOrder) {
  json ex = example_json("aerobee150");
  ex["vehicle"]["aero"]["mach"][3] = 0.1;  // 0, 0.5, 0.8, 0.1, ...
  for (const char* a : {"trajectory", "motion"}) {
    const Reply r = run_json(a, ex);
    EXPECT_EQ(r.status, 422);
    EXPECT_TRUE(has_pointer(r, "/vehicle/aero/mach/3")) << a << " " << dump_pointers(r);
  }
  json req = {{"geometry", example_json("aerobee350")["vehicle"]["geometry"]}, {"options", {{"mach", {0.0, 2.0, 1.0}}}}};
  const Reply r = run_json("aero/estimate", req);
  EXPECT_EQ(r.status, 422);
  EXPECT_TRUE(has_pointer(r, "/options/mach/2")) << dump_pointers(r);
}

TEST(BadInput, GeneratedStackAndAMassTableTogether) {
  json ex = example_json("aerobee150");
  ex["vehicle"]["mass"] = {{"time_s", {0.0}}, {"mass_kg", {1.0}}, {"pitch_inertia_kg_m2", {1.0}},
                           {"roll_inertia_kg_m2", {0.1}}, {"x_cg_m", {1.0}}};
  const Reply r = run_json("motion", ex);
  EXPECT_EQ(r.status, 422);
  EXPECT_TRUE(has_pointer(r, "/vehicle/mass")) << dump_pointers(r);
  json table = example_json("aerobee150");
  table["trajectory"] = {{"time_s", {0.0, 1.0}}, {"velocity_m_s", {10.0, 20.0}}, {"altitude_m", {0.0, 10.0}}};
  const Reply t = run_json("trajectory", table);
  EXPECT_EQ(t.status, 422);
  EXPECT_TRUE(has_pointer(t, "/trajectory/generate")) << dump_pointers(t);
}

TEST(AeroEstimate, AcceptsAWholeCaseAndReadsItsVehicleGeometry) {
  const Reply whole = run("aero/estimate", example("aerobee350"), Format::json);
  ASSERT_EQ(whole.status, 200) << whole.body.substr(0, 500);
  json req = {{"geometry", example_json("aerobee350")["vehicle"]["geometry"]}};
  const Reply alone = run_json("aero/estimate", req);
  ASSERT_EQ(alone.status, 200);
  EXPECT_EQ(json::parse(whole.body)["aero"], json::parse(alone.body)["aero"]);
  const Reply csv = run("aero/estimate", example("aerobee350"), Format::csv);
  ASSERT_EQ(csv.status, 200);
  EXPECT_EQ(csv.body.rfind("mach,regime,c_n_alpha_per_rad,x_cp_m", 0), 0u);
  EXPECT_EQ(std::count(csv.body.begin(), csv.body.end(), '\n'), 1 + 14);  // header + the default Mach grid
  json bad = example_json("aerobee350");
  bad["vehicle"]["geometry"]["fins"][0]["span_m"] = 0.0;
  const Reply r = run_json("aero/estimate", bad);
  EXPECT_EQ(r.status, 422);
  EXPECT_TRUE(has_pointer(r, "/vehicle/geometry/fins/0/span_m")) << dump_pointers(r);
}

TEST(AeroEstimate, Aerobee350AtSubsonicMach) {
  json req = {{"geometry", example_json("aerobee350")["vehicle"]["geometry"]}, {"options", {{"mach", {0.0, 2.0}}}}};
  const Reply r = run_json("aero/estimate", req);
  ASSERT_EQ(r.status, 200) << r.body.substr(0, 500);
  const json j = json::parse(r.body);
  EXPECT_NEAR(j["estimates"][0]["c_n_alpha_per_rad"].get<double>(), 21.5, 0.01 * 21.5);
  EXPECT_NEAR(j["estimates"][0]["x_cp_m"].get<double>() / units::kMetrePerInch, 391.0, 0.01 * 391.0);
  EXPECT_EQ(j["estimates"][1]["regime"], "supersonic");
  EXPECT_EQ(j["provenance"]["options"]["mach"].size(), 2u);
}

}  // namespace
}  // namespace rollres::api
