// The seed's induced-roll shape from its vortex parameters (options.induced_roll of
// /v1/aero/estimate and aero.estimate.induced_roll of a case; core::induced_roll_table):
// its closed form (zero at 0 and alpha*, the peak at alpha*/2), the bundled Aerobee 150's own
// induced-roll table (written by scripts/make_examples.py in that form) reproduced from two
// numbers read off it, and the in-case option against the pasted table.
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "api/dispatch.hpp"
#include "core/barrowman.hpp"
#include "core/units.hpp"
#include "tests/support/facade_calls.hpp"

namespace rollres::api {
namespace {

using json = nlohmann::json;
using testing::has_pointer;
using testing::run_json;

TEST(InducedRoll, ClosedFormZerosAndPeakAreKnots) {
  const core::InducedRollShape s{units::deg_to_rad(7.0), -0.002};
  EXPECT_EQ(core::induced_roll(s, 0.0), 0.0);
  EXPECT_NEAR(core::induced_roll(s, s.alpha_star_rad), 0.0, 1e-18);
  EXPECT_DOUBLE_EQ(core::induced_roll(s, 0.5 * s.alpha_star_rad), -0.002);
  EXPECT_GT(core::induced_roll(s, 1.2 * s.alpha_star_rad), 0.0);  // the sign changes at alpha*
  // On the default angles (0,1,..6,8,..30 deg) alpha*/2 = 3.5 and alpha* = 7 are added, so
  // linear interpolation between knots keeps the zero and the peak.
  const core::CoefficientTable t = core::induced_roll_table(s, {0.5, 2.0}, core::default_nonlinear_angles_rad());
  ASSERT_EQ(t.angle_rad.size(), core::default_nonlinear_angles_rad().size() + 2);
  ASSERT_EQ(t.values.size(), t.angle_rad.size() * 2);
  for (std::size_t i = 0; i < t.angle_rad.size(); ++i) {
    if (i > 0) {
      EXPECT_GT(t.angle_rad[i], t.angle_rad[i - 1]);
    }
    EXPECT_DOUBLE_EQ(t.values[2 * i], core::induced_roll(s, t.angle_rad[i]));
    EXPECT_EQ(t.values[2 * i], t.values[2 * i + 1]);  // no Mach dependence
  }
  // A knot already on the grid is not repeated.
  const core::CoefficientTable u = core::induced_roll_table({units::deg_to_rad(8.0), 0.001}, {0.0}, core::default_nonlinear_angles_rad());
  EXPECT_EQ(u.angle_rad.size(), core::default_nonlinear_angles_rad().size());
}

// The Aerobee 150 example carries induced roll in the seed's form, tabulated every 0.5 deg and
// written to 6 significant figures. alpha* is read off it as the zero crossing and the peak as
// its largest value below alpha*; the estimate's table from those two numbers must give every one of its
// values (relative 1e-5: the example's rounding).
TEST(InducedRoll, ReproducesTheBundledAerobee150Table) {
  const json ex = json::parse(example("aerobee150"));
  const json& table = ex.at("vehicle").at("nonlinear").at("c_li");
  const std::vector<double> angles = table.at("angle_deg");
  std::vector<double> values;
  for (const auto& row : table.at("values")) values.push_back(row.at(0).get<double>());
  double alpha_star = 0, peak = 0;
  for (std::size_t i = 1; i < values.size() && alpha_star == 0; ++i)
    if (values[i] == 0.0) alpha_star = angles[i];
  ASSERT_GT(alpha_star, 0.0) << "the example's table has no zero crossing on its grid";
  for (std::size_t i = 0; i < values.size() && angles[i] < alpha_star; ++i)
    if (std::fabs(values[i]) > std::fabs(peak)) peak = values[i];
  json request = ex;
  request["options"] = {{"mach", {0.5, 2.0}}, {"angles_deg", angles},
                        {"induced_roll", {{"alpha_star_deg", alpha_star}, {"c_li_peak", peak}}}};
  const json r = run_json("aero/estimate", request, 200);
  const json& c_li = r.at("nonlinear").at("c_li");
  ASSERT_EQ(c_li.at("angle_deg").size(), angles.size());
  for (std::size_t i = 0; i < angles.size(); ++i) {
    EXPECT_NEAR(c_li.at("angle_deg")[i].get<double>(), angles[i], 1e-12);
    for (std::size_t j = 0; j < 2; ++j)
      EXPECT_NEAR(c_li.at("values")[i][j].get<double>(), values[i], 1e-5 * std::fabs(values[i]) + 1e-12)
          << "at " << angles[i] << " deg";
  }
  // The echo; body-lift tables beside it only with the geometry's length_m.
  EXPECT_EQ(r.at("provenance").at("options").at("induced_roll").at("c_li_peak"), peak);
  EXPECT_EQ(r.at("nonlinear").contains("c_n"), ex.at("vehicle").at("geometry").contains("length_m"));
}

json estimated_case() {
  json c = json::parse(example("aerobee150"));
  json& v = c["vehicle"];
  const json mach = v["aero"]["mach"], c_a = v["aero"]["c_a"];
  v["aero"] = {{"estimate", {{"x_cg_m", 4.2}, {"nonlinear", "off"}}}, {"mach", mach}, {"c_a", c_a}};
  v.erase("nonlinear");
  return c;
}

TEST(InducedRoll, InACaseItIsThePastedTable) {
  const json shape = {{"alpha_star_deg", 8.0}, {"c_li_peak", 0.0005}};
  json option = estimated_case();
  option["vehicle"]["aero"]["estimate"]["induced_roll"] = shape;
  json pasted = estimated_case();
  json request = pasted;  // a whole case: aero/estimate checks all of it (api/analysis_aero_estimate.cpp)
  request["options"] = {{"mach", pasted["vehicle"]["aero"]["mach"]}, {"induced_roll", shape}};
  const json e = run_json("aero/estimate", request, 200);
  pasted["vehicle"]["nonlinear"] = {{"c_li", e.at("nonlinear").at("c_li")}};
  json a = run_json("motion", option, 200);
  json b = run_json("motion", pasted, 200);
  a.erase("provenance"), b.erase("provenance");
  EXPECT_EQ(a, b);
  // The induced roll acts: without it the motion differs.
  json none = run_json("motion", estimated_case(), 200);
  none.erase("provenance");
  EXPECT_NE(a, none);
  // One source per table; the other induced tables may go beside it.
  json both = option;
  both["vehicle"]["nonlinear"] = {{"c_li", e.at("nonlinear").at("c_li")}};
  EXPECT_TRUE(has_pointer(run_json("motion", both, 422), "/vehicle/nonlinear/c_li"));
  json side = option;
  side["vehicle"]["nonlinear"] = {{"c_yi", {{"angle_deg", {0, 10}}, {"mach", {0, 6}}, {"values", {{0, 0}, {0.001, 0.001}}}}}};
  run_json("motion", side, 200);
  json bad = option;
  bad["vehicle"]["aero"]["estimate"]["induced_roll"] = {{"alpha_star_deg", 0.0}, {"c_li_peak", 0.0005}};
  EXPECT_TRUE(has_pointer(run_json("motion", bad, 422), "/vehicle/aero/estimate/induced_roll/alpha_star_deg"));
  json missing = option;
  missing["vehicle"]["aero"]["estimate"]["induced_roll"].erase("c_li_peak");
  EXPECT_TRUE(has_pointer(run_json("motion", missing, 422), "/vehicle/aero/estimate/induced_roll/c_li_peak"));
}

}  // namespace
}  // namespace rollres::api
