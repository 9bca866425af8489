// The plots of each analysis, from results built here with known content: each plot parses
// as SVG, has both axes labelled with units, its series with the right number of points,
// and the events marked where the result puts them.
#include "api/plots.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "api/dispatch.hpp"
#include "api/errors.hpp"
#include "tests/support/wire_case.hpp"
#include "tests/support/xml_summary.hpp"

namespace rollres::api::plots {
namespace {

using nlohmann::json;
using rollres::testing::svg_summary;

std::size_t points_of(const json& series) {
  std::size_t n = 0;
  for (const auto& l : series["polylines"]) n += l.size();
  return n + series["circles"].size();
}

void expect_axes_with_units(const json& plot) {
  for (const char* axis : {"x", "y"}) {
    const std::string label = plot[axis]["label"];
    EXPECT_NE(label.find('('), std::string::npos) << plot["title"] << " " << axis << ": " << label;
    EXPECT_GE(plot[axis]["ticks"].size(), 3u) << plot["title"];
  }
  EXPECT_FALSE(plot["series"].empty()) << plot["title"];
  EXPECT_EQ(plot["legend"].size(), plot["series"].size()) << plot["title"];
}

// One request through the facade as JSON and as SVG: the result and the plots' summary,
// both null unless both replies are 200 (which the test then reports).
struct Rendered {
  json result, plots;
};
Rendered json_and_svg(const std::string& analysis, const std::string& body) {
  const Reply j = run(analysis, body, Format::json);
  EXPECT_EQ(j.status, 200) << analysis << ": " << j.body.substr(0, 400);
  const Reply s = run(analysis, body, Format::svg);
  EXPECT_EQ(s.status, 200) << analysis << ": " << s.body.substr(0, 400);
  if (j.status != 200 || s.status != 200) return {};
  return {json::parse(j.body), svg_summary(s.body)};
}

// A spun-up coning motion: alpha_T rises and falls, p ramps through p_res at t = 20 s.
json motion_result() {
  json s = {{"time_s", json::array()}, {"alpha_deg", json::array()}, {"beta_deg", json::array()},
            {"alpha_t_deg", json::array()}, {"p_deg_s", json::array()}, {"p_res_deg_s", json::array()},
            {"p_over_p_res", json::array()}, {"theta_nr_deg", json::array()}, {"psi_nr_deg", json::array()}};
  for (int i = 0; i <= 400; ++i) {
    const double t = 0.1 * i, amp = 1.0 + 2.0 * std::exp(-std::pow((t - 20) / 4, 2));
    const double p = 100.0 + 10.0 * t, pres = 300.0;
    s["time_s"].push_back(t);
    s["alpha_deg"].push_back(amp * std::sin(0.8 * t));
    s["beta_deg"].push_back(amp * std::cos(0.8 * t));
    s["alpha_t_deg"].push_back(amp);
    s["p_deg_s"].push_back(p);
    s["p_res_deg_s"].push_back(pres);
    s["p_over_p_res"].push_back(p / pres);
    s["theta_nr_deg"].push_back(0.01 * t);
    s["psi_nr_deg"].push_back(0.02 * std::sin(0.1 * t));
  }
  return {{"status", "completed"},
          {"message", "reached the end of the window"},
          {"series", s},
          {"summary",
           {{"verdict", "passes_through"}, {"verdict_message", "passed through resonance"},
            {"resonance_crossings_s", {20.0}}, {"peak_alpha_t_deg", 3.0}, {"peak_alpha_t_time_s", 20.0},
            {"lock_in_band", 0.05}}},
          {"provenance", {{"options", {{"alpha_t_limit_deg", 30.0}}}}}};
}

TEST(MotionPlots, FivePlotsWithAxesSeriesAndMarkedEvents) {
  const json r = motion_result();
  const json s = svg_summary(motion_svg(r));
  ASSERT_EQ(s["plots"].size(), 5u);
  for (const auto& p : s["plots"]) expect_axes_with_units(p);
  const json& ab = s["plots"][0];
  EXPECT_NE(ab["title"].get<std::string>().find("α-β"), std::string::npos);
  EXPECT_EQ(ab["series"][0]["name"], "ξ = β + iα");
  EXPECT_GE(points_of(ab["series"][0]), 300u);  // thinning keeps the curve
  EXPECT_NE(s["plots"][1]["title"].get<std::string>().find("inertial attitude"), std::string::npos);

  const json& at = s["plots"][2];
  EXPECT_EQ(at["y"]["label"], "αT (deg)");  // α with a subscript T
  ASSERT_EQ(at["markers"].size(), 2u);  // the crossing and the peak
  EXPECT_DOUBLE_EQ(at["markers"][0]["x"].get<double>(), 20.0);
  EXPECT_NE(at["markers"][0]["label"].get<std::string>().find("p = pres"), std::string::npos);
  EXPECT_TRUE(at["reflines"].empty());  // a 30 deg limit would flatten a 3 deg curve

  const json& spin = s["plots"][3];
  ASSERT_EQ(spin["series"].size(), 2u);  // p never negative: no -p_res
  EXPECT_EQ(spin["series"][0]["name"], "p");
  EXPECT_EQ(spin["series"][1]["name"], "pres");
  EXPECT_EQ(spin["markers"].size(), 1u);
  // Where p meets p_res the two lines share a pixel: p = 300 deg/s at t = 20 s.
  const json& ratio = s["plots"][4];
  ASSERT_EQ(ratio["reflines"].size(), 3u);
  EXPECT_DOUBLE_EQ(ratio["reflines"][0]["y"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(ratio["reflines"][1]["y"].get<double>(), 1.05);
  EXPECT_NE(ratio["note"].get<std::string>().find("passes_through"), std::string::npos);
}

TEST(MotionPlots, NegativeSpinAddsMinusPresAndAResultWithoutHistoryStillRenders) {
  json r = motion_result();
  for (auto& v : r["series"]["p_deg_s"]) v = -v.get<double>();
  const json s = svg_summary(motion_svg(r));
  EXPECT_EQ(s["plots"][3]["series"].size(), 3u);
  EXPECT_EQ(s["plots"][3]["series"][2]["name"], "−pres");
  // A result with no series (a failed run) gives well-formed "no data" plots, not a crash.
  const json empty = svg_summary(motion_svg({{"status", "integrator_failed"}, {"message", "CVODE error"}}));
  ASSERT_EQ(empty["plots"].size(), 5u);
  EXPECT_TRUE(empty["plots"][2]["no_data"]);
}

// A resonance result as api/analysis_resonance.cpp writes it: points along the trajectory and
// a response curve with a peak and two folds.
json resonance_result() {
  json pts = json::array();
  for (int i = 0; i <= 20; ++i)
    pts.push_back({{"time_s", 5.0 * i}, {"p_over_p_res", 0.05 * i}, {"alpha_ss_deg", 0.1 + 0.01 * i},
                   {"alpha_st_deg", 0.1}, {"status", "ok"}});
  json p = json::array(), a = json::array();
  for (int i = 0; i <= 300; ++i) {
    const double r = 0.005 * i;
    p.push_back(400.0 * r);
    a.push_back(0.1 / std::sqrt(std::pow(1 - r * r, 2) + std::pow(0.1 * r, 2)));
  }
  return {{"status", "ok"},
          {"message", "a steady trim at every time point"},
          {"model", "nonlinear"},
          {"points", pts},
          {"response_curve",
           {{"time_s", 40.0}, {"omega_deg_s", 380.0}, {"p_res_deg_s", 400.0}, {"continuation_status", "complete"},
            {"message", ""}, {"peak", {{"p_deg_s", 398.0}, {"alpha_t_deg", 1.0}}},
            {"folds", {{{"p_deg_s", 390.0}, {"alpha_t_deg", 0.8}}, {{"p_deg_s", 405.0}, {"alpha_t_deg", 0.5}}}},
            {"points", {{"p_deg_s", p}, {"alpha_t_deg", a}}}}}};
}

TEST(ResonancePlots, ResponseCurveWithPresPeakAndFoldsAndTheRatioAgainstTime) {
  const json s = svg_summary(resonance_svg(resonance_result()));
  ASSERT_EQ(s["plots"].size(), 3u);
  for (const auto& p : s["plots"]) expect_axes_with_units(p);
  const json& c = s["plots"][2];  // the curve last: the trajectory plots lead
  EXPECT_NE(c["title"].get<std::string>().find("t = 40 s"), std::string::npos);
  EXPECT_EQ(c["x"]["label"], "spin p (deg/s)");
  ASSERT_EQ(c["series"].size(), 3u);  // the curve, the peak, the folds
  EXPECT_EQ(points_of(c["series"][1]), 1u);
  EXPECT_EQ(points_of(c["series"][2]), 2u);
  ASSERT_EQ(c["markers"].size(), 2u);  // p_res and omega
  EXPECT_DOUBLE_EQ(c["markers"][0]["x"].get<double>(), 400.0);
  const json& ratio = s["plots"][0];
  EXPECT_EQ(points_of(ratio["series"][0]), 2u * 21u);  // a line through 21 points, and their dots
  EXPECT_DOUBLE_EQ(ratio["reflines"][0]["y"].get<double>(), 1.0);
  // Without a requested curve the last plot says, in the plot, how to get one.
  json r = resonance_result();
  r["response_curve"] = nullptr;
  const json s2 = svg_summary(resonance_svg(r));
  EXPECT_FALSE(s2["plots"][0]["no_data"]);
  EXPECT_TRUE(s2["plots"][2]["no_data"]);
  EXPECT_NE(s2["plots"][2]["no_data_text"].get<std::string>().find("options.response_curve.time_s"), std::string::npos);
}

// A c.g.-tolerance result as api/analysis_cg_tolerance.cpp writes it: three orientations.
TEST(CgTolerancePlots, FamilyInMillimetresWithTheToleranceAndCrossingMarked) {
  json fam = json::array();
  json t = json::array(), ratio = json::array();
  for (int i = 0; i <= 50; ++i) {
    t.push_back(30.0 + 0.5 * i);
    ratio.push_back(0.9 + 0.005 * i);
  }
  for (int g = 0; g < 3; ++g) {
    json d = json::array();
    for (int i = 0; i <= 50; ++i) d.push_back(i < 5 ? json() : json(0.02 + 0.001 * g + 0.0001 * i));
    fam.push_back({{"gamma_deg", 45.0 * g}, {"dcg_req_m", d}});
  }
  const json r = {{"status", "ok"},
                  {"message", "tolerance found"},
                  {"tolerance", {{"dcg_m", 0.0205}, {"time_s", 32.5}}},
                  {"criterion", {{"used", "minimum"}}},
                  {"crossing", {{"found", true}, {"time_s", 32.0}}},
                  {"window", {{"start_s", 32.0}, {"end_s", 55.0}}},
                  {"history", {{"time_s", t}, {"p_over_p_res", ratio}, {"family", fam}}}};
  const json s = svg_summary(cg_tolerance_svg(r));
  ASSERT_EQ(s["plots"].size(), 2u);
  for (const auto& p : s["plots"]) expect_axes_with_units(p);
  const json& f = s["plots"][0];
  EXPECT_EQ(f["y"]["label"], "Δcgreq (mm)");
  ASSERT_EQ(f["series"].size(), 3u);
  EXPECT_EQ(f["series"][1]["name"], "Γ = 45°");
  EXPECT_EQ(points_of(f["series"][0]), 46u);  // the 5 nulls (no offset holds) are a gap
  ASSERT_EQ(f["reflines"].size(), 1u);
  EXPECT_DOUBLE_EQ(f["reflines"][0]["y"].get<double>(), 20.5);  // 0.0205 m in mm
  EXPECT_NE(f["reflines"][0]["label"].get<std::string>().find("minimum"), std::string::npos);
  ASSERT_EQ(f["markers"].size(), 2u);  // the crossing (= window start) and the window end
  EXPECT_DOUBLE_EQ(f["markers"][0]["x"].get<double>(), 32.0);
  EXPECT_DOUBLE_EQ(f["markers"][1]["x"].get<double>(), 55.0);
}

// Lock-in threshold: the threshold and the largest passing offset in mm against the
// orientation, a gap where none locks in, the steady tolerance as the reference line and the
// steady worst orientation marked.
TEST(LockInThresholdPlots, ThresholdAgainstOrientationWithTheSteadyToleranceLine) {
  json orientations = json::array();
  for (int j = 0; j < 6; ++j) {
    const bool found = j != 3;
    orientations.push_back({{"orientation_deg", 60.0 * j},
                            {"threshold_m", found ? json(0.004 + 0.001 * j) : json()},
                            {"below_m", found ? json(0.0039 + 0.001 * j) : json(0.1)}});
  }
  const json r = {{"status", "completed"},
                  {"message", "the lowest dynamic threshold is 4 mm"},
                  {"steady", {{"status", "ok"}, {"tolerance_m", 0.0012}, {"cg_orientation_relative_deg", 10.0}}},
                  {"orientations", orientations}};
  const json s = svg_summary(lock_in_threshold_svg(r));
  ASSERT_EQ(s["plots"].size(), 1u);
  const json& p = s["plots"][0];
  expect_axes_with_units(p);
  EXPECT_EQ(p["y"]["label"], "c.g. offset (mm)");
  ASSERT_EQ(p["series"].size(), 2u);
  EXPECT_EQ(p["series"][0]["circles"].size(), 5u);
  EXPECT_EQ(p["series"][0]["polylines"].size(), 2u);  // the orientation without a threshold is a gap
  ASSERT_EQ(p["reflines"].size(), 1u);
  EXPECT_DOUBLE_EQ(p["reflines"][0]["y"].get<double>(), 1.2);  // 0.0012 m in mm
  ASSERT_EQ(p["markers"].size(), 1u);
  EXPECT_DOUBLE_EQ(p["markers"][0]["x"].get<double>(), 10.0);
}

// FLEXCOR: the three lowest pitch mode shapes (a fourth is not drawn), the deflection in mm
// with both planes, and the tolerance per pass; a result with nothing to draw is a 406.
TEST(FlexPlots, ModeShapesDeflectionAndPasses) {
  json station = json::array(), pitch = json::array(), v = json::array(), w = json::array();
  for (int i = 0; i <= 20; ++i) station.push_back(0.4 * i);
  for (int k = 1; k <= 4; ++k) {
    json u = json::array();
    for (int i = 0; i <= 20; ++i) u.push_back(0.01 * std::cos(k * 3.14159 * i / 20.0));
    pitch.push_back({{"frequency_hz", 8.0 * k * k}, {"deflection", u}});
  }
  for (int i = 0; i <= 20; ++i) {
    v.push_back(1e-3 * std::sin(0.1 * i));
    w.push_back(-2e-3 * std::sin(0.1 * i));
  }
  json passes = json::array();
  for (int p = 0; p <= 3; ++p) passes.push_back({{"pass", p}, {"tolerance", 0.01 * (1.0 + 0.3 / (1 + p))}});
  const json r = {{"status", "ok"},
                  {"message", "elastic corrections at the resonant state"},
                  {"modes", {{"station_m", station}, {"pitch", pitch}}},
                  {"correction",
                   {{"status", "ok"}, {"message", "solved"},
                    {"deflection", {{"station_m", station}, {"v_m", v}, {"w_m", w}}}}},
                  {"iteration", {{"status", "converged"}, {"message", "within 5%"}, {"tolerance", "delcg"},
                                 {"tolerance_units", "m"}, {"passes", passes}}}};
  const json s = svg_summary(flex_svg(r));
  ASSERT_EQ(s["plots"].size(), 3u);
  for (const auto& p : s["plots"]) expect_axes_with_units(p);
  const json& modes = s["plots"][0];
  ASSERT_EQ(modes["series"].size(), 3u);
  EXPECT_EQ(modes["series"][1]["name"], "mode 2: 32 Hz");
  EXPECT_EQ(points_of(modes["series"][0]), 21u);
  EXPECT_EQ(s["plots"][1]["y"]["label"], "deflection (mm)");
  EXPECT_EQ(s["plots"][1]["series"].size(), 2u);
  EXPECT_EQ(s["plots"][2]["y"]["label"], "tolerance (m)");
  EXPECT_EQ(points_of(s["plots"][2]["series"][0]), 2u * 4u);  // a line and a point per pass
  json empty = {{"status", "failed"}, {"message", "no structure"}};
  EXPECT_THROW(flex_svg(empty), ApiError);
  // An axial load is drawn, in kN, after the deflection, when any of it is non-zero.
  json loaded = r;
  loaded["correction"]["axial_load"] = {{"x_m", {0.2, 0.6, 1.0}}, {"compression_n", {500.0, 1500.0, 0.0}}};
  const json sl = svg_summary(flex_svg(loaded));
  ASSERT_EQ(sl["plots"].size(), 4u);
  EXPECT_EQ(sl["plots"][2]["y"]["label"], "compression (kN)");
  EXPECT_EQ(points_of(sl["plots"][2]["series"][0]), 3u);
  loaded["correction"]["axial_load"]["compression_n"] = {0.0, 0.0, 0.0};
  EXPECT_EQ(svg_summary(flex_svg(loaded))["plots"].size(), 3u);
}

// The real FLEXCOR analysis on the Aerobee 150 example: the plots draw the result's modes
// and deflection.
TEST(RealPlots, FlexOnTheAerobeeExample) {
  const auto [r, sum] = json_and_svg("flex", example("aerobee150"));
  ASSERT_FALSE(r.is_null());
  ASSERT_EQ(sum["plots"].size(), 3u);  // modes, deflection, and the axial load under thrust
  for (const auto& p : sum["plots"]) expect_axes_with_units(p);
  ASSERT_EQ(sum["plots"][0]["series"].size(), 3u);
  EXPECT_EQ(points_of(sum["plots"][0]["series"][0]), r["modes"]["station_m"].size());
  EXPECT_EQ(points_of(sum["plots"][1]["series"][0]), r["correction"]["deflection"]["station_m"].size());
  EXPECT_EQ(points_of(sum["plots"][2]["series"][0]), r["correction"]["axial_load"]["x_m"].size());
}

// Fin stiffness: effectiveness and twist against time, the margins with the limit at 0 and
// the least margins marked where the summary puts them.
TEST(FinsPlots, EffectivenessTwistAndMarginsAgainstTime) {
  json s = {{"time_s", json::array()}, {"effectiveness", json::array()}, {"roll_damping_effectiveness", json::array()},
            {"tip_twist_deg", json::array()}, {"tip_twist_at_cant_deg", json::array()},
            {"divergence_margin", json::array()}, {"flutter_margin", json::array()}};
  for (int i = 0; i <= 30; ++i) {
    const double t = 2.0 * i;
    s["time_s"].push_back(t);
    s["effectiveness"].push_back(1.0 - 0.004 * t);
    s["roll_damping_effectiveness"].push_back(1.0 - 0.005 * t);
    s["tip_twist_deg"].push_back(-0.01 * t);
    s["tip_twist_at_cant_deg"].push_back(-0.002 * t);
    s["divergence_margin"].push_back(i < 3 ? json() : json(5.0 - 0.05 * t));  // cannot diverge at first
    s["flutter_margin"].push_back(2.0 + 0.01 * (t - 30) * (t - 30));
  }
  const json r = {{"status", "ok"}, {"message", "no divergence"}, {"series", s},
                  {"summary", {{"min_divergence_margin", 2.0}, {"min_divergence_margin_time_s", 60.0},
                               {"min_flutter_margin", 2.0}, {"min_flutter_margin_time_s", 30.0}}}};
  const json sum = svg_summary(fins_svg(r));
  ASSERT_EQ(sum["plots"].size(), 3u);
  for (const auto& p : sum["plots"]) expect_axes_with_units(p);
  EXPECT_EQ(points_of(sum["plots"][0]["series"][0]), 31u);
  EXPECT_EQ(sum["plots"][1]["y"]["label"], "tip twist θtip (deg)");
  const json& m = sum["plots"][2];
  EXPECT_EQ(points_of(m["series"][0]), 28u);  // the three nulls are a gap
  ASSERT_EQ(m["reflines"].size(), 1u);
  EXPECT_DOUBLE_EQ(m["reflines"][0]["y"].get<double>(), 0.0);
  ASSERT_EQ(m["markers"].size(), 2u);
  EXPECT_DOUBLE_EQ(m["markers"][0]["x"].get<double>(), 60.0);
  EXPECT_DOUBLE_EQ(m["markers"][1]["x"].get<double>(), 30.0);
}

// The real resonance and c.g.-tolerance analyses on the bundled Aerobee 150 example: the SVG
// marks what the JSON result of the same request says.
TEST(RealPlots, ResonanceAndCgToleranceOnTheAerobeeExample) {
  json c = json::parse(example("aerobee150"));
  {
    json rc = c;
    rc["options"]["response_curve"] = {{"time_s", 43.7}};
    const auto [r, sum] = json_and_svg("resonance", rc.dump());
    ASSERT_FALSE(r.is_null());
    ASSERT_EQ(sum["plots"].size(), 3u);
    for (const auto& p : sum["plots"]) expect_axes_with_units(p);
    const json& curve = sum["plots"][2];
    EXPECT_GE(points_of(curve["series"][0]), 50u);
    ASSERT_FALSE(curve["markers"].empty());
    EXPECT_NEAR(curve["markers"][0]["x"].get<double>(), r["response_curve"]["p_res_deg_s"].get<double>(), 1e-9);
    // Every point on the axis (|p_ss|/p_res <= 3) is drawn, as a vertex and a symbol, in the
    // frame; the points off it (p_res -> 0 above the atmosphere) are clipped away.
    std::size_t on_axis = 0, circles = 0, vertices = 0;
    for (const auto& pt : r["points"])
      if (pt["p_over_p_res"].is_number() && std::fabs(pt["p_over_p_res"].get<double>()) <= 3.0) ++on_axis;
    const auto in_frame = [](double y) { return y >= 72 - 0.5 && y <= 372 + 0.5; };  // kTop, kTop + kPlotHeight
    const json& ratio = sum["plots"][0]["series"][0];
    for (const auto& dot : ratio["circles"]) circles += in_frame(dot[1].get<double>());
    for (const auto& l : ratio["polylines"])
      for (const auto& v : l) vertices += in_frame(v[1].get<double>());
    EXPECT_GT(on_axis, 50u);
    EXPECT_EQ(circles, on_axis);
    EXPECT_EQ(vertices, on_axis);
  }
  {
    const auto [r, sum] = json_and_svg("cg-tolerance", c.dump());
    ASSERT_FALSE(r.is_null());
    ASSERT_EQ(sum["plots"].size(), 2u);
    const json& fam = sum["plots"][0];
    expect_axes_with_units(fam);
    EXPECT_EQ(fam["series"].size(), r["history"]["family"].size());
    if (r["tolerance"].is_object()) {
      ASSERT_EQ(fam["reflines"].size(), 1u);
      EXPECT_NEAR(fam["reflines"][0]["y"].get<double>(), 1000.0 * r["tolerance"]["dcg_m"].get<double>(), 1e-9);
    }
    if (r["crossing"]["found"].get<bool>()) {
      EXPECT_NEAR(fam["markers"][0]["x"].get<double>(), r["crossing"]["time_s"].get<double>(), 1e-9);
    }
  }
}

// The trajectory of the Aerobee 150 example: altitude, Mach, q̄ and thrust against time, the
// flight events marked (events at one instant share a marker), the case named on every plot.
TEST(RealPlots, TrajectoryWithItsEventsMarked) {
  const auto [r, sum] = json_and_svg("trajectory", example("aerobee150"));
  ASSERT_FALSE(r.is_null());
  ASSERT_EQ(sum["plots"].size(), 4u);
  std::set<double> event_times;
  for (const auto& e : r["events"]) event_times.insert(e["time_s"].get<double>());
  const std::string name = r["provenance"]["case_name"];
  EXPECT_FALSE(name.empty());
  for (const auto& p : sum["plots"]) {
    expect_axes_with_units(p);
    EXPECT_EQ(p["series"][0]["polylines"][0].size(), r["series"]["time_s"].size()) << p["title"];
    ASSERT_EQ(p["markers"].size(), event_times.size()) << p["title"];
    EXPECT_NE(p["caption"].get<std::string>().find(name), std::string::npos);
    EXPECT_NE(p["caption"].get<std::string>().find("trajectory"), std::string::npos);
  }
  // The altitude axis reaches the apogee, in km.
  const double apogee_km = 1e-3 * r["summary"]["apogee_altitude_m"].get<double>();
  EXPECT_GE(sum["plots"][0]["y"]["ticks"].back()[0].get<double>(), apogee_km);
  EXPECT_LT(sum["plots"][0]["y"]["ticks"].back()[0].get<double>(), 2 * apogee_km);
}

// The aerodynamic estimate of the Aerobee 350: C_Nα, x_cp (total and per component) and the
// roll coefficients against Mach, the transonic blend's edges marked.
TEST(RealPlots, AeroEstimateAgainstMach) {
  const auto [r, sum] = json_and_svg("aero/estimate", example("aerobee350"));
  ASSERT_FALSE(r.is_null());
  ASSERT_EQ(sum["plots"].size(), 3u);
  for (const auto& p : sum["plots"]) expect_axes_with_units(p);
  const std::size_t n = r["aero"]["mach"].size();
  EXPECT_EQ(sum["plots"][0]["y"]["label"], "CNα (1/rad)");
  EXPECT_EQ(sum["plots"][0]["series"].size(), 1 + r["estimates"][0]["components"].size());
  EXPECT_EQ(sum["plots"][0]["series"][0]["circles"].size(), n);
  ASSERT_EQ(sum["plots"][0]["markers"].size(), 2u);
  EXPECT_DOUBLE_EQ(sum["plots"][0]["markers"][0]["x"].get<double>(), r["validity"]["subsonic_max_mach"].get<double>());
  EXPECT_EQ(sum["plots"][2]["series"][1]["name"], "Clp");
}

// The real contour sweep (with the motion verification) on the Aerobee 150 example: one
// curve per variant, its points where the JSON puts them, the verification runs as points.
TEST(RealPlots, ContoursPerVariantWithVerificationPoints) {
  json c = json::parse(example("aerobee150"));
  c["options"] = {{"sweep", {{"parameter", "c_m0"}, {"values", {0.0, 0.001, 0.002}}}},
                  {"verify", {{"enabled", true}, {"output_interval_s", 1.0}}}};
  const auto [r, sum] = json_and_svg("contours", c.dump());
  ASSERT_FALSE(r.is_null());
  ASSERT_EQ(sum["plots"].size(), 1u);
  const json& p = sum["plots"][0];
  expect_axes_with_units(p);
  EXPECT_NE(p["x"]["label"].get<std::string>().find("Cm0"), std::string::npos);
  std::size_t variants = 0, verified = 0;
  for (const auto& [name, points] : r["contours"].items()) {
    ASSERT_LT(variants, p["series"].size());
    EXPECT_EQ(p["series"][variants]["name"], name);
    std::size_t finite = 0;
    for (const auto& pt : points) {
      finite += pt["dcg_allow_m"].is_number();
      if (pt.contains("verification")) verified += pt["verification"].size();
    }
    EXPECT_EQ(p["series"][variants]["circles"].size(), finite) << name;
    ++variants;
  }
  std::size_t drawn = 0;
  for (std::size_t i = variants; i < p["series"].size(); ++i) {
    EXPECT_EQ(p["series"][i]["name"].get<std::string>().rfind("motion run ", 0), 0u);
    drawn += p["series"][i]["circles"].size();
  }
  EXPECT_EQ(drawn, verified);
}

// options.plots embeds the same SVG the Accept header gives, for every analysis with plots;
// without it (or with false) the canonical request, hence its SHA-256, is unchanged.
TEST(EmbeddedPlots, OptionPlotsEmbedsTheSameSvg) {
  json base = json::parse(example("aerobee150"));
  json contours = base;
  contours["options"] = {{"sweep", {{"parameter", "c_m0"}, {"values", {0.0, 0.001}}}}};
  const std::vector<std::pair<std::string, json>> cases = {
      {"motion", base},   {"resonance", base}, {"cg-tolerance", base},
      {"contours", contours}, {"flex", base},  {"fins/stiffness", rollres::testing::with_fin_structure(base)}};
  for (const auto& [analysis, body] : cases) {
    json with = body;
    with["options"]["plots"] = true;
    const Reply j = run(analysis, with.dump(), Format::json);
    ASSERT_EQ(j.status, 200) << analysis << ": " << j.body.substr(0, 300);
    const json r = json::parse(j.body);
    ASSERT_TRUE(r.contains("plots")) << analysis;
    const Reply s = run(analysis, with.dump(), Format::svg);
    EXPECT_EQ(r["plots"]["svg"].get<std::string>(), s.body) << analysis;
    EXPECT_FALSE(svg_summary(s.body)["plots"].empty());
    json off = body;
    off["options"]["plots"] = false;
    EXPECT_EQ(plan(analysis, off.dump()).request_sha256, plan(analysis, body.dump()).request_sha256) << analysis;
    EXPECT_FALSE(json::parse(run(analysis, body.dump(), Format::json).body).contains("plots")) << analysis;
  }
}

// The real motion analysis through the facade, SVG against its own JSON: the same request
// asked for both, so the marked crossings and the peak are the result's.
TEST(MotionPlots, RealRunThroughTheFacadeMarksTheResultsCrossings) {
  json c = rollres::testing::minimal_wire_case();
  c["vehicle"]["fins"]["cant_deg"] = 0.25;  // enough spin to pass through p_res
  const Reply j = run("motion", c.dump(), Format::json);
  ASSERT_EQ(j.status, 200) << j.body.substr(0, 400);
  const json r = json::parse(j.body);
  const Reply s = run("motion", c.dump(), Format::svg);
  ASSERT_EQ(s.status, 200) << s.body.substr(0, 400);
  EXPECT_EQ(s.content_type, "image/svg+xml");
  const json sum = svg_summary(s.body);
  ASSERT_EQ(sum["plots"].size(), 5u);
  for (const auto& p : sum["plots"]) expect_axes_with_units(p);
  const auto crossings = r["summary"]["resonance_crossings_s"].get<std::vector<double>>();
  ASSERT_FALSE(crossings.empty()) << "the case was meant to cross resonance";
  const json& at = sum["plots"][2];
  ASSERT_EQ(at["markers"].size(), crossings.size() + 1);
  for (std::size_t i = 0; i < crossings.size(); ++i)
    EXPECT_NEAR(at["markers"][i]["x"].get<double>(), crossings[i], 1e-9 * std::fabs(crossings[i]));
  EXPECT_NEAR(at["markers"].back()["x"].get<double>(), r["summary"]["peak_alpha_t_time_s"].get<double>(), 1e-6);
  // Every row is drawn (thinning drops only sub-pixel neighbours): at least half remain.
  EXPECT_GE(2 * points_of(at["series"][0]), r["rows"].get<std::size_t>());
}

}  // namespace
}  // namespace rollres::api::plots
