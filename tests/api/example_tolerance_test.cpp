// What the c.g. tolerance of the bundled examples rests on (issue 13, docs/physics.md §4),
// checked against the per-point history rather than the summary that reports it, and against
// a second method, the motion option (an independent time integration of the same equations):
// - every example gives either a tolerance resting on a run of at least 3 valid samples over
//   more than 0.5 s, or no_offset_holds_anywhere with the lock-in margin the history implies;
//   at least one gives a tolerance;
// - Aerobee 150 (a tolerance): an offset inside it passes through resonance along the
//   trajectory, at every family member's worst orientation; with the flight frozen at the
//   middle of the run (the tolerance's family member as the vehicle), released from the steady
//   resonant state, 10% above the steady requirement locks in and 10% below breaks out, where
//   the frozen flight's tolerance says it is a threshold; at the tolerance's own time (where a
//   frozen flight needs no offset), released along the trajectory, 10% above holds the spin
//   back and 10% below lets it run ahead;
// - Aerobee 350 (no offset holds): no offset locks in, over a sweep of offsets around the most
//   retarding one, along the trajectory and in the frozen flight of the closest approach;
// - Aerobee 150's rigid run from launch reproduces the seed's capture near 40 s and breakout
//   near 43 s;
// - Aerobee 150 with the gamma_intersection criterion: each meeting is where the trim meets
//   alpha*, bracketed by the history, and none is below the minimum criterion's tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "api/dispatch.hpp"
#include "tests/support/facade_calls.hpp"

namespace rollres::api {
namespace {

using json = nlohmann::json;
using rollres::testing::run_json;

bool holds_offset(const json& status) { return status == "offset_required" || status == "none_needed"; }

// Linear interpolation of the series y(t) at `at` (inside the series).
double interp(const json& t, const json& y, double at) {
  std::size_t i = 1;
  while (i + 1 < t.size() && t[i].get<double>() < at) ++i;
  const double t0 = t[i - 1].get<double>(), t1 = t[i].get<double>(), y0 = y[i - 1].get<double>(), y1 = y[i].get<double>();
  return y0 + (y1 - y0) * (at - t0) / (t1 - t0);
}

// The example's flight frozen at time t: the generated trajectory's mass, inertias, c.g.,
// thrust and mass flow, and its dynamic pressure, Mach and speed there, held for 2000 s (the
// aerodynamic and nonlinear tables unchanged, no c.g. offset).
json frozen_at(const json& example, const json& series, double t) {
  const double span = 2000.0;
  auto held = [&](const char* key, int n) { return json(std::vector<double>(n, interp(series.at("time_s"), series.at(key), t))); };
  double nozzle_x_m = 0;
  for (const json& st : example.at("trajectory").at("generate").at("stages"))
    if (st.at("ignition_s").get<double>() <= t) nozzle_x_m = st.at("nozzle_x_m").get<double>();
  json c;
  c["vehicle"] = example.at("vehicle");
  c["vehicle"]["mass"] = {{"time_s", {0.0, span}}, {"mass_kg", held("mass_kg", 2)},
                          {"pitch_inertia_kg_m2", held("pitch_inertia_kg_m2", 2)},
                          {"roll_inertia_kg_m2", held("roll_inertia_kg_m2", 2)}, {"x_cg_m", held("x_cg_m", 2)}};
  c["vehicle"]["propulsion"] = {{"time_s", {0.0, span}}, {"thrust_n", held("thrust_n", 2)},
                                {"mass_flow_kg_s", held("mass_flow_kg_s", 2)}, {"nozzle_x_m", nozzle_x_m}};
  c["asymmetries"] = example.at("asymmetries");
  c["asymmetries"]["cg_offset_m"] = 0.0;
  c["trajectory"] = {{"time_s", {0.0, span / 2, span}}, {"velocity_m_s", held("velocity_m_s", 3)},
                     {"qbar_pa", held("qbar_pa", 3)}, {"mach", held("mach", 3)}};
  c["options"] = example.value("options", json::object());
  return c;
}

// The family member gamma_deg as a vehicle: every asymmetry rotated by gamma about the axis
// (docs/physics.md §4, the Gamma family; CgHistory), so that its requirement (family {0}) and a
// release at its worst orientation are of one and the same vehicle. (Releasing the unrotated
// case at the member's orientation puts the offset gamma away from its trim plane: the offset
// torque is cos(gamma) of the requirement's, 0.951 at 18 deg, which once read as a linear
// threshold 5-10% above dcg_req and as an unstable lock at 46.4 s.)
json rotated(json c, double gamma_deg) {
  for (const char* key : {"c_m0_angle_deg", "thrust_misalignment_angle_deg", "nozzle_offset_angle_deg"})
    c["asymmetries"][key] = c["asymmetries"].value(key, 0.0) + gamma_deg;
  return c;
}

struct Requirement {
  std::string status;
  std::string kind;  // the frozen flight's tolerance: threshold or bound (its locked state's stability)
  double lock_offset_m = 0, lock_p_over_p_res = 0;  // the locked state its check found
  double dcg_m = 0, most_retarding_m = 0, cg_orientation_deg = 0;
};

// The steady requirement at the frozen flight, for the family member gamma_deg (its first
// history point).
Requirement frozen_requirement(const json& frozen, double gamma_deg) {
  json body = frozen;
  body["options"]["gamma_family_deg"] = {gamma_deg};
  body["options"]["window"] = {{"start_s", 0.0}, {"end_s", 10.0}};
  const json r = run_json("cg-tolerance", body, 200);
  const json& f = r.at("history").at("family").at(0);
  Requirement q;
  q.status = f.at("status").at(0);
  q.dcg_m = f.at("dcg_req_m").at(0).is_number() ? f.at("dcg_req_m").at(0).get<double>() : 0.0;
  q.most_retarding_m = f.at("k1_n").at(0).get<double>() / (2 * f.at("k2_n_per_m").at(0).get<double>());
  q.cg_orientation_deg = f.at("cg_orientation_deg").at(0);
  if (r.at("tolerance").is_object()) {
    const json& t = r.at("tolerance");
    q.kind = t.at("kind");
    if (t.at("lock").at("p_over_p_res").is_number()) {
      q.lock_offset_m = t.at("lock").at("offset_m");
      q.lock_p_over_p_res = t.at("lock").at("p_over_p_res");
    }
  }
  return q;
}

// Started in the steady resonant state of the frozen flight with the offset dcg at
// orientation angle_deg, released for 300 s: the motion summary.
json release(json frozen, double dcg_m, double angle_deg) {
  frozen["asymmetries"]["cg_offset_m"] = dcg_m;
  frozen["asymmetries"]["cg_offset_angle_deg"] = angle_deg;
  frozen["options"].update(json{{"t_start_s", 0.0}, {"t_end_s", 300.0}, {"output_interval_s", 1.0},
                                {"initial", {{"start", "steady_resonant"}}}});
  const json m = run_json("motion", frozen, 200);
  EXPECT_EQ(m.at("status"), "completed") << m.at("message");
  return m.at("summary");
}

// Along the example's trajectory with the offset dcg at orientation angle_deg: the verdict.
std::string trajectory_verdict(json example, double dcg_m, double angle_deg) {
  example["asymmetries"]["cg_offset_m"] = dcg_m;
  example["asymmetries"]["cg_offset_angle_deg"] = angle_deg;
  example["options"]["output_interval_s"] = 1.0;
  const json m = run_json("motion", example, 200);
  EXPECT_EQ(m.at("status"), "completed") << m.at("message");
  return m.at("summary").at("verdict");
}

std::size_t member(const json& history, double gamma_deg) {
  const json& fam = history.at("family");
  for (std::size_t j = 0; j < fam.size(); ++j)
    if (std::fabs(fam[j].at("gamma_deg").get<double>() - gamma_deg) < 1e-9) return j;
  ADD_FAILURE() << "no family member at gamma " << gamma_deg;
  return 0;
}

std::size_t nearest(const json& times, double t) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < times.size(); ++i)
    if (std::fabs(times[i].get<double>() - t) < std::fabs(times[best].get<double>() - t)) best = i;
  return best;
}

// The run recounted from the history's per-point statuses: the contiguous points around the
// grid minimum of the tolerance's family member that hold an offset, on one side of any jump.
struct ValidRun {
  std::size_t samples = 0;
  double start_s = 0, end_s = 0;
};
ValidRun recount_run(const json& r) {
  const json& h = r.at("history");
  const json& tol = r.at("tolerance");
  const std::size_t j = member(h, tol.at("gamma_deg"));
  const json& status = h.at("family")[j].at("status");
  const json& t = h.at("time_s");
  const json& side = h.at("side");
  double min_time = 0;
  for (const json& s : r.at("support"))
    if (s.at("gamma_deg") == tol.at("gamma_deg")) min_time = s.at("min_time_s");
  const std::size_t m = nearest(t, min_time);
  EXPECT_TRUE(holds_offset(status[m])) << "the grid minimum at " << min_time << " s is " << status[m];
  auto same_piece = [&](std::size_t a, std::size_t b) {  // no jump between them
    return t[a].get<double>() < t[b].get<double>() && side[a] != "before" && side[b] != "after";
  };
  std::size_t lo = m, hi = m;
  while (lo > 0 && holds_offset(status[lo - 1]) && same_piece(lo - 1, lo)) --lo;
  while (hi + 1 < t.size() && holds_offset(status[hi + 1]) && same_piece(hi, hi + 1)) ++hi;
  return {hi - lo + 1, t[lo].get<double>(), t[hi].get<double>()};
}

TEST(ExampleTolerance, RestsOnARunOfValidSamplesOrSaysNoOffsetHoldsAnywhere) {
  int tolerances = 0;
  for (const std::string& name : example_names()) {
    SCOPED_TRACE(name);
    const json r = run_json("cg-tolerance", json::parse(example(name)), 200);
    const std::string status = r.at("status");
    ASSERT_TRUE(status == "ok" || status == "no_offset_holds_anywhere") << status << ": " << r.at("message");
    const json& fam = r.at("history").at("family");
    if (status == "ok") {
      ++tolerances;
      const json& tol = r.at("tolerance");
      const ValidRun run = recount_run(r);
      EXPECT_GE(run.samples, 3u);
      EXPECT_GT(run.end_s - run.start_s, 0.5);
      EXPECT_EQ(tol.at("rests_on").at("run_samples").get<std::size_t>(), run.samples);
      EXPECT_NEAR(tol.at("rests_on").at("run_s").get<double>(), run.end_s - run.start_s, 1e-9);
      EXPECT_FALSE(tol.at("fragile").get<bool>()) << tol.at("fragile_reason");
      EXPECT_TRUE(holds_offset(tol.at("point_status")));
      // The tolerance is no larger than any valid grid point of the run (the refinement only
      // adds points between them).
      const json& dcg = fam[member(r.at("history"), tol.at("gamma_deg"))].at("dcg_req_m");
      const json& t = r.at("history").at("time_s");
      for (std::size_t i = 0; i < t.size(); ++i) {
        if (t[i].get<double>() < run.start_s || t[i].get<double>() > run.end_s) continue;
        EXPECT_LE(tol.at("dcg_m").get<double>(), dcg[i].get<double>() * (1 + 1e-12)) << "t = " << t[i];
      }
    } else {
      // No point of any member holds an offset, and the margin is the largest ratio of the
      // most retarding torque to the surplus over the valid (no_offset_holds) points.
      double ratio = 0;
      for (const json& f : fam)
        for (std::size_t i = 0; i < f.at("status").size(); ++i) {
          EXPECT_FALSE(holds_offset(f.at("status")[i])) << "gamma " << f.at("gamma_deg") << ", point " << i;
          if (f.at("status")[i] == "no_offset_holds")
            ratio = std::max(ratio, f.at("max_retarding_torque_nm")[i].get<double>() / f.at("torque_surplus_nm")[i].get<double>());
        }
      const json& margin = r.at("lock_in_margin");
      ASSERT_TRUE(margin.is_object()) << r.at("message");
      EXPECT_GT(ratio, 0.0);
      EXPECT_LT(ratio, 1.0);
      EXPECT_NEAR(margin.at("ratio").get<double>(), ratio, 1e-12 * ratio);
    }
  }
  EXPECT_GE(tolerances, 1);
}

// Along the example's trajectory from t0, started in the steady resonant state there with the
// offset dcg at orientation angle_deg: the series of p / p_res over the next 0.05 s (every 5 ms).
std::vector<double> released_along(json example, double dcg_m, double angle_deg, double t0) {
  example["asymmetries"]["cg_offset_m"] = dcg_m;
  example["asymmetries"]["cg_offset_angle_deg"] = angle_deg;
  example["options"].update(json{{"t_start_s", t0}, {"t_end_s", t0 + 0.05}, {"output_interval_s", 0.005},
                                 {"initial", {{"start", "steady_resonant"}}}});
  const json m = run_json("motion", example, 200);
  EXPECT_EQ(m.at("status"), "completed") << m.at("message");
  return m.at("series").at("p_over_p_res").get<std::vector<double>>();
}

// Aerobee 150. Inside the tolerance the spin passes through resonance in flight: from the normal
// start (launch, at rest in roll), 0.9 of the tolerance at the worst orientation of EVERY family
// member's minimum, each on its own vehicle (the member's rotation), passes through along the
// trajectory. (The example's own offset, far above the tolerance, is captured for about 3 s:
// Aerobee150RigidRunLocksInNear40sAndBreaksOutNear43s.)
// The requirement itself, by the motion:
// - frozen at the middle of the run the tolerance rests on (the flight held, released from the
//   steady resonant state), 1.1 x the steady requirement there locks in, settling where the
//   frozen flight's threshold/bound check puts the locked state, and 0.9 x breaks out;
// - at the tolerance's own time that check cannot be made: the minimum sits at the window start,
//   where p_ss = p_res and the requirement exists only because p_res moves (D_t is the roll
//   inertia times pdot_res); frozen there, pdot_res = 0 and no offset is needed (asserted). So it
//   is checked along the trajectory instead, released there from the steady resonant state:
//   1.1 x the tolerance holds the spin back below p_res and 0.9 x lets it run ahead from the
//   first step, over the 0.05 s before the rising requirement passes 1.1 x the tolerance.
// Measured, not asserted (docs/physics.md §4): at 0.05 s p/p_res is 0.99990 at 1.1 x, 1.00013 at
// 1.0 x (the requirement rises behind it), 1.00037 at 0.9 x; integration error ~1e-6.
TEST(ExampleTolerance, Aerobee150InsideTheTolerancePassesThroughAndTheRequirementHoldsTheSpin) {
  const json ex = json::parse(example("aerobee150"));
  const json r = run_json("cg-tolerance", ex, 200);
  ASSERT_EQ(r.at("status"), "ok") << r.at("message");
  const json& tol = r.at("tolerance");
  const double dcg = tol.at("dcg_m"), gamma = tol.at("gamma_deg");
  const json& h = r.at("history");
  for (const json& s : r.at("support")) {
    const json& f = h.at("family")[member(h, s.at("gamma_deg"))];
    const double angle = f.at("cg_orientation_deg")[nearest(h.at("time_s"), s.at("min_time_s"))];
    EXPECT_EQ(trajectory_verdict(rotated(ex, s.at("gamma_deg")), 0.9 * dcg, angle), "passes_through")
        << "member gamma " << s.at("gamma_deg") << ", 0.9 x the tolerance at " << angle << " deg";
  }

  const json series = run_json("trajectory", ex, 200).at("series");
  const ValidRun run = recount_run(r);
  const json& t = h.at("time_s");
  const double middle = t[nearest(t, 0.5 * (run.start_s + run.end_s))];
  {
    SCOPED_TRACE("frozen at the middle of the run, t = " + std::to_string(middle));
    const json frozen = rotated(frozen_at(ex, series, middle), gamma);
    const Requirement q = frozen_requirement(frozen, 0.0);
    ASSERT_EQ(q.status, "offset_required");
    EXPECT_EQ(q.kind, "threshold");
    const json above = release(frozen, 1.1 * q.dcg_m, q.cg_orientation_deg);
    EXPECT_EQ(above.at("verdict"), "locked_in") << above.dump();
    EXPECT_NEAR(above.at("final").at("p_over_p_res").get<double>(), 1.0, 0.05) << above.dump();
    // ... and settles where the check puts the locked state (the same offset).
    EXPECT_NEAR(q.lock_offset_m, 1.1 * q.dcg_m, 1e-9 * q.dcg_m);
    EXPECT_NEAR(above.at("final").at("p_over_p_res").get<double>(), q.lock_p_over_p_res, 0.005) << above.dump();
    const json below = release(frozen, 0.9 * q.dcg_m, q.cg_orientation_deg);
    EXPECT_EQ(below.at("verdict"), "passes_through") << below.dump();
  }

  const double t_min = tol.at("time_s");
  SCOPED_TRACE("at the tolerance's time, t = " + std::to_string(t_min));
  EXPECT_EQ(frozen_requirement(rotated(frozen_at(ex, series, t_min), gamma), 0.0).status, "none_needed");
  const json member_vehicle = rotated(ex, gamma);
  const std::vector<double> above = released_along(member_vehicle, 1.1 * dcg, tol.at("cg_orientation_deg"), t_min);
  const std::vector<double> below = released_along(member_vehicle, 0.9 * dcg, tol.at("cg_orientation_deg"), t_min);
  ASSERT_EQ(above.size(), below.size());
  ASSERT_GE(above.size(), 10u);
  for (std::size_t i = 2; i < above.size(); ++i) {  // from 10 ms on (the first steps: within 2e-5)
    EXPECT_LT(above[i], 1.0) << "1.1 x, sample " << i;
    EXPECT_GT(below[i], 1.0) << "0.9 x, sample " << i;
  }
}

// Aerobee 150, the seed's rigid run (seed 2.4, docs/physics.md §10: lock-in after about 40 s,
// a rigid simulation breaks out near 43 s). The bundled example as it is, from its normal start
// (launch, at rest in roll): the first stay in the +-5% band that lasts more than a second
// begins within 1 s of 40 s and ends within 1 s of 43 s, the spin then leaves upward (p/p_res
// above 1.05 one second later, towards p_ss, not dragged below p_res), and the run passes
// through. Measured: 39.5 s to 42.2 s (scripts/make_examples.py, where the asymmetries that give
// it are calibrated). The capture agrees with the tolerance: the example's offset is above the
// minimum requirement of the vehicle as flown (the family member gamma 0), so the tolerance says
// it holds resonance for a while (10 mm against 1.13 mm).
TEST(ExampleTolerance, Aerobee150RigidRunLocksInNear40sAndBreaksOutNear43s) {
  json ex = json::parse(example("aerobee150"));
  const json r = run_json("cg-tolerance", ex, 200);
  ASSERT_EQ(r.at("status"), "ok") << r.at("message");
  const json& own = r.at("support")[member(r.at("history"), 0.0)];
  EXPECT_GT(ex.at("asymmetries").at("cg_offset_m").get<double>(), own.at("min_dcg_m").get<double>());
  ex["options"]["output_interval_s"] = 0.25;
  const json m = run_json("motion", ex, 200);
  ASSERT_EQ(m.at("status"), "completed") << m.at("message");
  const json& s = m.at("summary");
  EXPECT_EQ(s.at("verdict"), "passes_through") << s.dump();
  const json* lock = nullptr;
  for (const json& iv : s.at("near_resonance_intervals"))
    if (iv.at("exit_s").get<double>() - iv.at("enter_s").get<double>() > 1.0) {
      lock = &iv;
      break;
    }
  ASSERT_NE(lock, nullptr) << s.dump();
  const double enter = lock->at("enter_s"), exit = lock->at("exit_s");
  EXPECT_NEAR(enter, 40.0, 1.0);
  EXPECT_NEAR(exit, 43.0, 1.0);
  const json& series = m.at("series");
  EXPECT_GT(interp(series.at("time_s"), series.at("p_over_p_res"), exit + 1.0), 1.05) << "breakout at " << exit << " s";
}

// Aerobee 150 with the seed's criterion, gamma_intersection (docs/physics.md §4), on the bundled
// case's nonlinear (induced-roll) path: the tolerance is the lowest meeting of the family; each
// meeting is where the member's resonant trim alpha_R equals alpha*, between the two history
// samples where alpha_R - alpha* changes sign, with dcg between theirs; and no meeting is below
// the minimum criterion's tolerance (the minimum is over every valid point of every member).
// Measured: one meeting, 1.709 mm at 44.12 s (member 18 deg; samples 44.0 and 44.5 s).
TEST(ExampleTolerance, Aerobee150GammaIntersectionIsWhereTheTrimMeetsAlphaStar) {
  json ex = json::parse(example("aerobee150"));
  const double minimum = run_json("cg-tolerance", ex, 200).at("tolerance").at("dcg_m");
  ex["options"]["criterion"] = "gamma_intersection";
  const json r = run_json("cg-tolerance", ex, 200);
  ASSERT_EQ(r.at("status"), "ok") << r.at("message");
  const json& meets = r.at("intersections");
  ASSERT_FALSE(meets.empty());
  const json& h = r.at("history");
  const json& t = h.at("time_s");
  double lowest = std::numeric_limits<double>::infinity();
  for (const json& m : meets) {
    const double at = m.at("time_s"), dcg = m.at("dcg_m");
    SCOPED_TRACE("meeting at " + std::to_string(at) + " s, gamma " + m.at("gamma_deg").dump());
    lowest = std::min(lowest, dcg);
    EXPECT_NEAR(m.at("alpha_r_deg").get<double>(), m.at("alpha_star_deg").get<double>(), 1e-6);
    EXPECT_GE(dcg, minimum);
    const json& f = h.at("family")[member(h, m.at("gamma_deg"))];
    std::size_t i = 1;
    while (i + 1 < t.size() && t[i].get<double>() < at) ++i;
    ASSERT_LE(t[i - 1].get<double>(), at);
    ASSERT_GE(t[i].get<double>(), at);
    const double before = f.at("alpha_r_deg")[i - 1].get<double>() - h.at("alpha_star_deg")[i - 1].get<double>();
    const double after = f.at("alpha_r_deg")[i].get<double>() - h.at("alpha_star_deg")[i].get<double>();
    EXPECT_LE(before * after, 0.0) << before << ", " << after;
    const double d0 = f.at("dcg_req_m")[i - 1], d1 = f.at("dcg_req_m")[i];
    EXPECT_GE(dcg, std::min(d0, d1));
    EXPECT_LE(dcg, std::max(d0, d1));
  }
  EXPECT_DOUBLE_EQ(r.at("tolerance").at("dcg_m").get<double>(), lowest);
}

// Aerobee 350 (no_offset_holds_anywhere): offsets of 0.5 to 4 x the most retarding one,
// K1 / (2 K2) at the closest approach, at its orientation and half a fin period from it, all
// pass through along the trajectory; frozen at the closest approach, the steady solve finds
// no offset either, and released from the steady resonant state 0.5 to 2 x the most
// retarding offset break out.
TEST(ExampleTolerance, Aerobee350NoOffsetLocksIn) {
  const json ex = json::parse(example("aerobee350"));
  const json r = run_json("cg-tolerance", ex, 200);
  ASSERT_EQ(r.at("status"), "no_offset_holds_anywhere") << r.at("message");
  const json& margin = r.at("lock_in_margin");
  const json& h = r.at("history");
  const json& f = h.at("family")[member(h, margin.at("gamma_deg"))];
  const std::size_t i = nearest(h.at("time_s"), margin.at("time_s"));
  const double most = f.at("k1_n")[i].get<double>() / (2 * f.at("k2_n_per_m")[i].get<double>());
  const double angle = f.at("cg_orientation_deg")[i];
  const double half_fin_period_deg = 180.0 / ex.at("vehicle").at("fins").at("count").get<double>();
  const double gamma = margin.at("gamma_deg");
  for (double k : {0.5, 1.0, 2.0, 4.0})
    for (double a : {angle, angle + half_fin_period_deg})
      EXPECT_EQ(trajectory_verdict(rotated(ex, gamma), k * most, a), "passes_through") << k << " x at " << a << " deg";

  const json series = run_json("trajectory", ex, 200).at("series");
  const json frozen = rotated(frozen_at(ex, series, margin.at("time_s")), gamma);
  const Requirement q = frozen_requirement(frozen, 0.0);
  EXPECT_EQ(q.status, "no_offset_holds");
  for (double k : {0.5, 1.0, 2.0}) {
    const json s = release(frozen, k * q.most_retarding_m, q.cg_orientation_deg);
    EXPECT_EQ(s.at("verdict"), "passes_through") << k << " x: " << s.dump();
  }
}

}  // namespace
}  // namespace rollres::api
