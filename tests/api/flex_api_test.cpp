// POST /v1/flex and /v1/fins/stiffness through the shared facade: results agree with the
// core's closed forms where they apply, and bad structures are 422s with pointers.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "api/dispatch.hpp"
#include "core/units.hpp"
#include "tests/support/facade_calls.hpp"

namespace rollres::api {
namespace {

using json = nlohmann::json;
using rollres::testing::has_pointer;
using rollres::testing::run_json;

json flex_case() {
  return json::parse(R"({
    "vehicle": {
      "name": "constant-conditions test vehicle",
      "reference_diameter_m": 0.381,
      "fins": {"count": 4, "cant_deg": 0.5},
      "mass": {"time_s": [0, 100], "mass_kg": [400, 400], "pitch_inertia_kg_m2": [1500, 1500],
               "roll_inertia_kg_m2": [15, 15], "x_cg_m": [4, 4]},
      "aero": {"mach": [0.5, 3.0], "c_n_alpha_per_rad": [10, 10], "x_cp_m": [4.5, 4.5], "c_a": [0.0, 0.0],
               "c_mq": [-200, -200], "c_lp": [-20, -20], "c_l_delta_per_rad": [5, 5], "c_npa": [0, 0]},
      "structure": {
        "blocks": [{"mass_kg": 50, "x_m": 0.5, "roll_inertia_kg_m2": 1}, {"mass_kg": 50, "x_m": 1.5},
                   {"mass_kg": 50, "x_m": 2.5}, {"mass_kg": 50, "x_m": 3.5}, {"mass_kg": 50, "x_m": 4.5},
                   {"mass_kg": 50, "x_m": 5.5}, {"mass_kg": 50, "x_m": 6.5}, {"mass_kg": 50, "x_m": 7.5, "roll_inertia_kg_m2": 1}],
        "segments": [{"x_start_m": 0, "x_end_m": 8, "ei_y_n_m2": 5e6, "gj_n_m2": 4e6}],
        "joints": [{"name": "a", "x_m": 2.0, "k_y_n_m_rad": 2e6, "slop_deg": 0.02},
                   {"name": "b", "x_m": 4.5, "k_y_n_m_rad": 2e6},
                   {"name": "c", "x_m": 6.0, "k_y_n_m_rad": 2e6}]
      }
    },
    "asymmetries": {"c_m0": 0.02, "c_m0_angle_deg": 30},
    "trajectory": {"time_s": [0, 100], "velocity_m_s": [500, 500], "qbar_pa": [20000, 20000], "mach": [1.5, 1.5]},
    "options": {"time_s": 50}
  })");
}

TEST(FlexApi, CorrectionsAtResonance) {
  const json r = run_json("flex", flex_case(), 200);
  EXPECT_EQ(r.at("status"), "ok");
  EXPECT_NEAR(r.at("modes").at("rigid").at("mass_kg").get<double>(), 400.0, 1e-9);
  EXPECT_NEAR(r.at("modes").at("rigid").at("x_cg_m").get<double>(), 4.0, 1e-12);
  EXPECT_GE(r.at("modes").at("pitch").size(), 1u);
  // The rigid state is the linear resonant trim: p = p_res.
  EXPECT_NEAR(r.at("rigid_state").at("p_deg_s").get<double>(), r.at("rigid_state").at("p_res_deg_s").get<double>(), 1e-12);
  const json& k = r.at("correction");
  EXPECT_EQ(k.at("f_e_inv_a").size(), 6u);
  EXPECT_EQ(k.at("f_e_inv_a").at(0).size(), 5u);
  EXPECT_TRUE(std::isfinite(k.at("derivatives").at("d_c_m_alpha_per_rad").get<double>()));
  EXPECT_NEAR(k.at("slop").at("joints").at(0).at("kink_deg").get<double>(), 0.02, 1e-12);
  // Twist modes: two roll inertias on a shaft GJ of length 7 m: Omega^2 = 2 GJ / (7 J).
  EXPECT_NEAR(r.at("modes").at("twist").at(0).at("omega_rad_s").get<double>(), std::sqrt(2 * 4e6 / 7.0), 1e-6);
  EXPECT_EQ(r.at("provenance").at("options").at("slop"), true);
  const Reply csv = run("flex", flex_case().dump(), Format::csv);
  EXPECT_EQ(csv.status, 200);
  EXPECT_EQ(csv.body.substr(0, 18), "station_m,v_m,w_m\n");
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.body.begin(), csv.body.end(), '\n')),
            k.at("deflection").at("station_m").size() + 1);
}

TEST(FlexApi, GeometricStiffnessReportsTheAxialLoadAndSoftensTheBody) {
  // Thrust 10 kN at the base (8 m) and C_A 0.4 at qbar 20 kPa: D = C_A qbar A at the nose.
  json body = flex_case();
  body["vehicle"]["propulsion"] = {
      {"time_s", {0, 100}}, {"thrust_n", {1e4, 1e4}}, {"mass_flow_kg_s", {0, 0}}, {"nozzle_x_m", 8.0}};
  body["vehicle"]["aero"]["c_a"] = {0.4, 0.4};
  body["options"]["slop"] = false;
  const json off = run_json("flex", body, 200);
  body["options"]["geometric_stiffness"] = true;
  const json on = run_json("flex", body, 200);
  EXPECT_EQ(off.at("provenance").at("options").at("geometric_stiffness"), false);
  EXPECT_EQ(on.at("provenance").at("options").at("geometric_stiffness"), true);
  // The axial load, reported either way: D ahead of the first block (0.5 m), then rising
  // with the mass forward of x to T behind the last block (7.5 m).
  const double area = rollres::units::kPi * 0.381 * 0.381 / 4.0, drag = 0.4 * 20000.0 * area;
  const json& ax = on.at("correction").at("axial_load");
  ASSERT_EQ(ax, off.at("correction").at("axial_load"));
  const std::vector<double> x = ax.at("x_m"), n = ax.at("compression_n");
  ASSERT_EQ(x.size(), n.size());
  ASSERT_GT(n.size(), 10u);
  for (std::size_t e = 0; e < n.size(); ++e) {
    if (x[e] < 0.5) {
      EXPECT_NEAR(n[e], drag, 1e-9 * drag) << "x = " << x[e];
    }
    if (x[e] > 7.5) {
      EXPECT_NEAR(n[e], 1e4, 1e-9) << "x = " << x[e];
    }
    if (e > 0) {
      EXPECT_GE(n[e], n[e - 1] - 1e-9);
    }
  }
  // Compression everywhere softens the body: a lower divergence dynamic pressure.
  const double q_off = off.at("correction").at("critical_qbar_pa"), q_on = on.at("correction").at("critical_qbar_pa");
  EXPECT_LT(q_on, q_off);
  EXPECT_GT(q_on, 0.5 * q_off);
  // A non-boolean is a 422 that names the field.
  body["options"]["geometric_stiffness"] = "yes";
  EXPECT_TRUE(has_pointer(run_json("flex", body, 422), "/options/geometric_stiffness"));
}

TEST(FlexApi, RigidSegmentsNeedNoStiffnessAndStiffOnesAreWarnedAbout) {
  json body = flex_case();
  const json elastic = run_json("flex", body, 200);
  // The whole body rigid between its three joints: no EI needed; a constraint can only
  // raise the frequencies (Rayleigh).
  json& seg = body["vehicle"]["structure"]["segments"][0];
  seg.erase("ei_y_n_m2");
  seg["rigid"] = true;
  const json rigid = run_json("flex", body, 200);
  const double f_rigid = rigid.at("modes").at("pitch").at(0).at("omega_rad_s");
  const double f_elastic = elastic.at("modes").at("pitch").at(0).at("omega_rad_s");
  EXPECT_GT(f_rigid, f_elastic);
  // Not rigid, an EI is required.
  seg.erase("rigid");
  EXPECT_TRUE(has_pointer(run_json("flex", body, 422), "/vehicle/structure/segments/0/ei_y_n_m2"));
  // Elastic but 1e7 times stiffer than its joints per element: a warning that names the cure.
  seg["ei_y_n_m2"] = 1e13;
  const json stiff = run_json("flex", body, 200);
  bool warned = false;
  for (const auto& w : stiff.at("provenance").at("warnings")) warned = warned || w.get<std::string>().find("segments[].rigid") != std::string::npos;
  EXPECT_TRUE(warned) << stiff.at("provenance").at("warnings").dump();
  for (const auto& w : rigid.at("provenance").at("warnings")) EXPECT_EQ(w.get<std::string>().find("segments[].rigid"), std::string::npos);
}

TEST(FlexApi, IteratesAndReportsEveryPass) {
  json body = flex_case();
  body["options"]["iterate"] = true;
  body["options"]["max_passes"] = 3;
  const json r = run_json("flex", body, 200);
  const json& it = r.at("iteration");
  EXPECT_EQ(it.at("tolerance"), "delcg");
  ASSERT_GE(it.at("passes").size(), 2u);
  EXPECT_EQ(it.at("passes").at(0).at("pass"), 0);
  EXPECT_TRUE(it.at("passes").at(1).at("change_fraction").is_number());
}

// options.dcg_form reaches the delcg tolerance of the iteration: pass 0 (the rigid case)
// equals /v1/cg-tolerance of the same case with the same form and family {0}.
TEST(FlexApi, DcgFormReachesTheDelcgTolerance) {
  for (const char* form : {"self_trim", "seed_linear"}) {
    json body = flex_case();
    body["options"]["iterate"] = true;
    body["options"]["max_passes"] = 1;
    body["options"]["dcg_form"] = form;
    const json r = run_json("flex", body, 200);
    EXPECT_EQ(r.at("provenance").at("options").at("dcg_form"), form);
    json cg = flex_case();
    cg["options"] = {{"dcg_form", form}, {"gamma_family_deg", {0}}};
    const json t = run_json("cg-tolerance", cg, 200);
    ASSERT_EQ(t.at("status"), "ok") << t.dump().substr(0, 300);
    EXPECT_DOUBLE_EQ(r.at("iteration").at("passes").at(0).at("tolerance").get<double>(),
                     t.at("tolerance").at("dcg_m").get<double>()) << form;
  }
}

TEST(FlexApi, BadStructuresAre422WithPointers) {
  {
    json b = flex_case();
    b["vehicle"]["structure"]["segments"][0]["ei_y_n_m2"] = 0;
    b["vehicle"]["structure"]["joints"][1]["k_y_n_m_rad"] = -5;
    const json p = run_json("flex", b, 422);
    EXPECT_TRUE(has_pointer(p, "/vehicle/structure/segments/0/ei_y_n_m2"));
    EXPECT_TRUE(has_pointer(p, "/vehicle/structure/joints/1/k_y_n_m_rad"));
  }
  {
    json b = flex_case();
    b["vehicle"]["structure"]["joints"][2]["x_m"] = 8.5;
    const json p = run_json("flex", b, 422);
    EXPECT_TRUE(has_pointer(p, "/vehicle/structure/joints/2/x_m"));
  }
  {
    json b = flex_case();
    b["vehicle"]["structure"]["blocks"][1]["length_m"] = 1.2;  // [0.9, 2.1] overlaps [2.5, ...]? no: block 2 at 2.5
    b["vehicle"]["structure"]["blocks"][2]["length_m"] = 1.0;  // [2.0, 3.0] overlaps [0.9, 2.1]
    const json p = run_json("flex", b, 422);
    EXPECT_TRUE(has_pointer(p, "/vehicle/structure/blocks/2"));
  }
  {
    json b = flex_case();
    b["options"]["time_s"] = 120;  // the one trajectory-span rule of api/trajectory_span.hpp
    const json p = run_json("flex", b, 422);
    ASSERT_TRUE(has_pointer(p, "/options/time_s")) << p.dump();
    EXPECT_EQ(p["errors"][0]["detail"], "must lie within the trajectory, which spans 0 to 100 s; is 120");
  }
  {
    json b = flex_case();
    b["vehicle"].erase("structure");
    b["options"]["tolerance"] = "sideways";
    const json p = run_json("flex", b, 422);
    EXPECT_TRUE(has_pointer(p, "/vehicle/structure"));
    EXPECT_TRUE(has_pointer(p, "/options/tolerance"));
  }
  {
    json b = flex_case();
    b["vehicle"]["structure"]["joints"][0]["stiffness"] = 1;  // unknown key
    const json p = run_json("flex", b, 422);
    EXPECT_TRUE(has_pointer(p, "/vehicle/structure/joints/0/stiffness"));
  }
}

json fins_case() {
  json b = flex_case();
  b["vehicle"].erase("structure");
  b["options"] = json::object();
  b["vehicle"]["fin_structure"] = json::parse(R"({
    "root_chord_m": 0.99, "tip_chord_m": 0.69, "span_m": 0.41, "sweep_m": 0.3, "root_thickness_m": 0.012,
    "elastic_axis_chord_fraction": 0.4, "shear_modulus_pa": 2.6e10,
    "torque_box": {"root_width_m": 0.3, "tip_width_m": 0.3, "root_depth_m": 0.012, "tip_depth_m": 0.012,
                   "gj_root_n_m2": 4000, "ei_root_n_m2": 12000}
  })");
  return b;
}

TEST(FinsApi, UniformBoxAndTrajectoryFigures) {
  const json r = run_json("fins/stiffness", fins_case(), 200);
  EXPECT_NEAR(r.at("torque_box").at("k_tt_n_m_per_rad").get<double>(), 4000 / (3 * 0.41), 1e-9);
  EXPECT_NEAR(r.at("torque_box").at("k_bb_n_per_m").get<double>(), 4 * 12000 / (5 * std::pow(0.41, 3)), 1e-6);
  const json& s = r.at("series");
  EXPECT_EQ(s.at("time_s").size(), 2u);
  // Supersonic (M 1.5): c.p. at mid-chord, aft of the 40% axis: the fin loses effectiveness.
  EXPECT_LT(s.at("effectiveness").at(0).get<double>(), 1.0);
  EXPECT_TRUE(s.at("divergence_qbar_pa").at(0).is_null());  // cannot diverge
  EXPECT_TRUE(s.at("flutter_velocity_m_s").at(0).is_number());
  // The tip twist is consistent with the load lost: uniform incidence, twist tau(eta) q_t,
  // lift with twist / rigid = 1 + q_t int c tau / int c, and the tip twist is q_t tau(1).
  // For the planform (chord 0.99 -> 0.69 m): int c tau / int c = 0.3197..., tau(1) = 1/2.
  const double c_r = 0.99, c_t = 0.69;
  const double ratio = (c_r / 3 + (c_t - c_r) * 5.0 / 24.0) / (0.5 * (c_r + c_t));  // int (c_r + (c_t - c_r) eta) tau
  const double qt = (s.at("effectiveness").at(0).get<double>() - 1.0) / ratio;
  EXPECT_NEAR(s.at("tip_twist_deg").at(0).get<double>(), qt * 0.5 * 1.0, 1e-9);  // incidence_deg = 1
  const Reply csv = run("fins/stiffness", fins_case().dump(), Format::csv);
  EXPECT_EQ(csv.status, 200);
  EXPECT_EQ(csv.body.substr(0, 15), "time_s,qbar_pa,");
}

TEST(FinsApi, CellsGiveGJAndBadInputIs422) {
  json b = fins_case();
  b["vehicle"]["fin_structure"]["torque_box"].erase("gj_root_n_m2");
  const double R = 0.01, t = 0.001;
  b["vehicle"]["fin_structure"]["cells"] = {{"cell_area_m2", {units::kPi * R * R}},
                                            {"walls", {{{"length_m", 2 * units::kPi * R}, {"thickness_m", t}}}}};
  const json r = run_json("fins/stiffness", b, 200);
  EXPECT_NEAR(r.at("torsion_constant_m4").get<double>(), 2 * units::kPi * R * R * R * t, 1e-18);
  EXPECT_NEAR(r.at("torque_box").at("gj_root_n_m2").get<double>(), 2.6e10 * 2 * units::kPi * R * R * R * t, 1e-3);
  json bad = fins_case();
  bad["vehicle"]["fin_structure"]["root_chord_m"] = 0;
  bad["vehicle"]["fin_structure"]["torque_box"].erase("gj_root_n_m2");
  const json p = run_json("fins/stiffness", bad, 422);
  EXPECT_TRUE(has_pointer(p, "/vehicle/fin_structure/root_chord_m"));
}

}  // namespace
}  // namespace rollres::api

namespace rollres::api {
namespace {

TEST(FlexApi, Aerobee150ExampleRunsWithItsTwelveJoints) {
  json ex = json::parse(example("aerobee150"));
  double mass = 0, moment = 0;
  for (const auto& b : ex["vehicle"]["structure"]["blocks"]) {
    mass += b["mass_kg"].get<double>();
    moment += b["mass_kg"].get<double>() * b["x_m"].get<double>();
  }
  ex["options"] = {{"iterate", true}, {"shapes_reported", 1}};
  const json r = run_json("flex", ex, 200);
  EXPECT_NEAR(r.at("modes").at("rigid").at("mass_kg").get<double>(), mass, 1e-9 * mass);
  EXPECT_NEAR(r.at("modes").at("rigid").at("x_cg_m").get<double>(), moment / mass, 1e-9);
  EXPECT_EQ(r.at("correction").at("slop").at("joints").size(), 12u);
  EXPECT_TRUE(r.at("resonance").at("crossed").get<bool>());
  EXPECT_GT(r.at("correction").at("qbar_margin").get<double>(), 0.0);
  // Slop only adds equivalent asymmetry: compare with the same run without slop.
  json tight = ex;
  tight["options"]["slop"] = false;
  const json t = run_json("flex", tight, 200);
  EXPECT_GT(r.at("correction").at("equivalent_asymmetries").at("d_c_m0").get<double>(),
            t.at("correction").at("equivalent_asymmetries").at("d_c_m0").get<double>());
  // On this example the passes do not settle, with K_G or without: the time that sets the
  // tolerance alternates between points of the window (FLEXCOR at a resonant trim near its
  // 15 deg bound gives large slop corrections), and the message says so with the range.
  json geometric = ex;
  geometric["options"]["geometric_stiffness"] = true;
  const json g = run_json("flex", geometric, 200);
  for (const json* it : {&g.at("iteration"), &r.at("iteration")}) {
    EXPECT_EQ(it->at("status"), "not_converged");
    const std::string why = it->at("message");
    EXPECT_NE(why.find("the time that set the tolerance moved between passes"), std::string::npos) << why;
  }
  // The derivative corrections do not depend on slop (it enters the constant column only).
  EXPECT_NEAR(r.at("correction").at("derivatives").at("d_c_m_alpha_per_rad").get<double>(),
              t.at("correction").at("derivatives").at("d_c_m_alpha_per_rad").get<double>(), 1e-9);
}

}  // namespace
}  // namespace rollres::api

namespace rollres::api {
namespace {

TEST(FlexApi, FinStructureGivesTheSameEffectivenessAsTheFinsEndpoint) {
  json body = flex_case();
  body["vehicle"]["fin_structure"] = fins_case()["vehicle"]["fin_structure"];
  const json r = run_json("flex", body, 200);
  json fb = fins_case();
  fb["options"]["times_s"] = {50.0};
  const json f = run_json("fins/stiffness", fb, 200);
  const double eff = f.at("series").at("effectiveness").at(0).get<double>();
  const double eff_roll = f.at("series").at("roll_damping_effectiveness").at(0).get<double>();
  EXPECT_NEAR(r.at("correction").at("derivatives").at("d_c_l_delta_per_rad").get<double>(), (eff - 1.0) * 5.0, 1e-12);
  EXPECT_NEAR(r.at("correction").at("derivatives").at("d_c_lp").get<double>(), (eff_roll - 1.0) * -20.0, 1e-12);
  // The fins are coupled into the body's solve: the fin lump's lift is scaled by the same
  // effectiveness, and the fin loss is part of dC_Na (compare the same request without fins).
  const json& fins = r.at("correction").at("fins");
  EXPECT_EQ(fins.at("applied"), true);
  EXPECT_NEAR(fins.at("lift_effectiveness").get<double>(), eff, 1e-12);
  ASSERT_LT(eff, 0.999);
  const json plain = run_json("flex", flex_case(), 200);
  const double with = r.at("correction").at("derivatives").at("d_c_n_alpha_per_rad");
  const double without = plain.at("correction").at("derivatives").at("d_c_n_alpha_per_rad");
  const double direct = (eff - 1.0) * fins.at("fin_lump_c_n_alpha_per_rad").get<double>();
  EXPECT_LT(with, without);
  // Beyond the direct loss, the body's own elastic increment changes with the smaller fin
  // load (3% of the loss here), by less than that whole increment.
  EXPECT_GT(std::fabs(with - without - direct), 1e-6 * std::fabs(direct));
  EXPECT_LT(std::fabs(with - without - direct), std::fabs(without));
}

}  // namespace
}  // namespace rollres::api

namespace rollres::api {
namespace {

// The mesh is bounded before any work starts (api/json_flex_options.hpp): the eigensolutions
// are dense and cannot be interrupted, so their size is what bounds a cancellation's delay.
TEST(FlexApi, TheMeshIsBoundedWithAPointerAndTheCount) {
  json c = flex_case();
  c["options"] = {{"min_elements", 401}};
  EXPECT_TRUE(has_pointer(run_json("flex", c, 422), "/options/min_elements"));
  c["options"] = {{"elastic_modes", 201}};
  EXPECT_TRUE(has_pointer(run_json("flex", c, 422), "/options/elastic_modes"));
  // 390 elements from min_elements, plus a break at each of 40 blocks: over 400.
  c["options"] = {{"min_elements", 390}};
  json& blocks = c["vehicle"]["structure"]["blocks"];
  blocks = json::array();
  for (int i = 0; i < 40; ++i) blocks.push_back({{"mass_kg", 10}, {"x_m", 0.1 + 0.19 * i + 0.003}});
  const json p = run_json("flex", c, 422);
  ASSERT_TRUE(has_pointer(p, "/options/min_elements")) << p.dump();
  EXPECT_NE(p.dump().find("the limit is 400"), std::string::npos) << p.dump();
  c["options"] = {{"min_elements", 300}};
  run_json("flex", c, 200);
}

// Issue 14: after a synchronous request's 503 a flex run kept its worker for 220 s. The run
// now sees RunContext::cancel between its uninterruptible steps (the eigensolutions, whose
// size the mesh bound above caps; the planes and slop iterations of a correction; every
// RPM-FLEXCOR pass: tests/core/flex/iteration_test.cpp counts the passes after the flag). Here
// the wiring through the facade, by the event rather than this machine's speed: a flag set
// before the shard stops it before the modes; a flag set while a long run (380 elements with
// distributed mass, 200 modes, 20 passes to 1e-9) is under way stops it where it is, which
// the result names, never after its 20 passes.
TEST(FlexApi, ACancelledRunStopsWhereTheFlagIsSeen) {
  json ex = json::parse(example("aerobee150"));
  for (auto& s : ex["vehicle"]["structure"]["segments"]) s["mass_per_length_kg_m"] = 1.0;
  ex["options"] = {{"min_elements", 380}, {"elastic_modes", 0}, {"iterate", true}, {"max_passes", 20},
                   {"convergence_fraction", 1e-9}};
  std::atomic<bool> cancel{true};
  RunContext ctx;
  ctx.cancel = &cancel;
  // A plan's one shard run directly: api::run would skip a shard cancelled before it starts.
  const Plan p = plan("flex", ex.dump());
  const json before = json::parse(run_shard(p, 0, ctx));
  EXPECT_EQ(before.at("status"), "cancelled");
  EXPECT_EQ(before.at("message"), "the FLEXCOR run was cancelled while the modes were built");
  EXPECT_FALSE(before.contains("modes"));

  cancel = false;
  std::thread setter([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    cancel = true;
  });
  const Reply r = run("flex", ex.dump(), Format::json, ctx);
  setter.join();
  ASSERT_EQ(r.status, 200) << r.body.substr(0, 400);
  const json j = json::parse(r.body);
  EXPECT_EQ(j.at("status"), "cancelled") << r.body.substr(0, 400);
  const std::string where = j.at("message");
  EXPECT_EQ(where.rfind("the FLEXCOR run was cancelled ", 0), 0u) << where;
  // Within the iteration it names the pass, one of the 20 (the flag is read before each).
  if (where.find("iteration") != std::string::npos) {
    const std::size_t at = where.find("pass ");
    ASSERT_NE(at, std::string::npos) << where;
    EXPECT_LT(std::stoi(where.substr(at + 5)), 20) << where;
  }
}

// Issue 14: trajectory.generate.output_interval_s = 0.001 with max_time_s = 20 was a 500
// ("CVodeGetDky outside the last step") on every analysis that flies the trajectory.
TEST(TrajectoryApi, AFineOutputGridIsServedByEveryAnalysisThatFliesIt) {
  json ex = json::parse(example("aerobee150"));
  ex["trajectory"]["generate"]["output_interval_s"] = 0.001;
  ex["trajectory"]["generate"]["max_time_s"] = 20;
  const json t = run_json("trajectory", ex, 200);
  EXPECT_EQ(t.at("status"), "time_limit");
  EXPECT_EQ(t.at("series").at("time_s").size(), t.at("series").at("altitude_m").size());
  EXPECT_GT(t.at("series").at("time_s").size(), 20000u);
  json m = ex;
  m["options"]["t_end_s"] = 19.0;
  run_json("motion", m, 200);
  run_json("resonance", ex, 200);
}

TEST(TrajectoryApi, ACancelledGenerationIsCancelled) {
  json ex = json::parse(example("aerobee150"));
  std::atomic<bool> cancel{true};
  RunContext ctx;
  ctx.cancel = &cancel;
  // A plan with its one shard run directly: api::run would skip a cancelled shard.
  const Plan p = plan("trajectory", ex.dump());
  const json j = json::parse(run_shard(p, 0, ctx));
  EXPECT_EQ(j.at("status"), "cancelled");
}

}  // namespace
}  // namespace rollres::api
