// US customary units at the boundary (api/units_us.hpp). The factors against NIST SP 811's
// exact definitions; a US case and its SI twin give the same results to 1e-12 in every
// analysis that takes the bundled cases; a mixed-unit case is a 422 naming the field as
// written; errors point at the US spelling; results and CSV in US units convert back.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

#include "api/dispatch.hpp"
#include "api/units_us.hpp"
#include "tests/support/facade_calls.hpp"

namespace rollres::api {
namespace {

using json = nlohmann::json;
using testing::has_pointer;
using testing::run_json;

json bundled(const std::string& name) { return json::parse(example(name)); }

const units::Rule& rule_of(const std::string& si_name) {
  const units::Rule* r = units::si_rule(si_name);
  EXPECT_NE(r, nullptr) << si_name;
  return *r;
}

// Every number of a and b agrees to rel; see expect_same below.
void expect_same(const json& a, const json& b, double rel, const std::string& at = "");

// NIST SP 811 appendix B: 1 in = 0.0254 m, 1 ft = 0.3048 m, 1 lbm = 0.45359237 kg (exact),
// 1 lbf = 4.4482216152605 N (exact), 1 slug ft^2 = 1.3558179483314004 kg m^2,
// 1 psf = 47.880258980335840 Pa (lbf/ft^2), 1 lbf in^2 = 2.8698684688e-3 N m^2.
TEST(Units, FactorsAreTheExactDefinitions) {
  const struct {
    const char* si;
    const char* us;
    double factor;
  } cases[] = {
      {"reference_diameter_m", "reference_diameter_in", 0.0254},
      {"launch_altitude_m", "launch_altitude_ft", 0.3048},
      {"altitude_m", "altitude_ft", 0.3048},
      {"rail_length_m", "rail_length_ft", 0.3048},
      {"mass_kg", "mass_lbm", 0.45359237},
      {"thrust_n", "thrust_lbf", 4.4482216152605},
      {"pitch_inertia_kg_m2", "pitch_inertia_slug_ft2", 1.3558179483314004},
      {"qbar_pa", "qbar_psf", 47.880258980335840},
      {"velocity_m_s", "velocity_ft_s", 0.3048},
      {"mass_flow_kg_s", "mass_flow_lbm_s", 0.45359237},
      {"ei_y_n_m2", "ei_y_lbf_in2", 4.4482216152605 * 0.0254 * 0.0254},
      {"k_y_n_m_rad", "k_y_in_lbf_rad", 0.1129848290276167},
      {"k2_n_per_m", "k2_lbf_per_in", 175.12683524647636},
      {"mass_per_length_kg_m", "mass_per_length_lbm_in", 17.857967322834646},
      {"cell_area_m2", "cell_area_in2", 0.00064516},
      {"roll_fins_nm", "roll_fins_in_lbf", 0.1129848290276167},
  };
  for (const auto& c : cases) {
    const units::Rule& r = rule_of(c.si);
    EXPECT_EQ(units::us_name(c.si, r), c.us);
    EXPECT_NEAR(r.factor, c.factor, 4e-16 * c.factor) << c.si;
    ASSERT_EQ(units::us_rule(c.us), &r) << c.us;
    EXPECT_EQ(units::si_name(c.us, r), c.si);
  }
  // Coefficients and quantities that are the same in both systems have no rule.
  for (const char* same : {"c_m", "c_n", "time_s", "cant_deg", "p_deg_s", "mach", "c_m0", "d_c_n_alpha_per_rad"}) {
    EXPECT_EQ(units::si_rule(same), nullptr) << same;
    EXPECT_EQ(units::us_rule(same), nullptr) << same;
  }
}

TEST(Units, OneRulePerSpellingBothWays) {
  // A rule's US ending must not be caught by an earlier rule, nor its SI ending.
  for (const units::Rule& r : units::rules()) {
    EXPECT_EQ(units::si_rule("x" + r.si), &r) << r.si;
    EXPECT_EQ(units::us_rule("x" + r.us), &r) << r.us;
  }
}

// The case spelled in US units (the library's outbound conversion, x / f), and its SI
// twin: each US number times its factor, as an engineer converting by hand would write it
// (x / f * f, within an ulp of the bundled file's x).
json us_twin(json si_case) {
  units::result_to_us(si_case);
  si_case["units"] = "us";
  return si_case;
}

void times_factor(json& v, double f) {
  if (v.is_number()) v = v.get<double>() * f;
  else if (v.is_array())
    for (json& e : v) times_factor(e, f);
}

json si_twin(json v) {
  if (v.is_array())
    for (json& e : v) e = si_twin(std::move(e));
  if (!v.is_object()) return v;
  json out = json::object();
  for (auto& [key, value] : v.items()) {
    if (key == "units") continue;
    std::string k = key;
    if (key != "source") {
      if (const units::Rule* r = units::us_rule(key)) {
        times_factor(value, r->factor);
        k = units::si_name(key, *r);
      }
      value = si_twin(std::move(value));
    }
    out[k] = std::move(value);
  }
  return out;
}

// Every number in a and b agrees to rel (relative to the larger magnitude, or absolute
// below 1e-300); strings, keys and structure are equal. Skips provenance.request_sha256.
void expect_same(const json& a, const json& b, double rel, const std::string& at) {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    EXPECT_LE(std::abs(x - y), rel * std::max({std::abs(x), std::abs(y), 1e-300})) << at << ": " << x << " vs " << y;
    return;
  }
  ASSERT_EQ(a.type(), b.type()) << at;
  if (a.is_object()) {
    ASSERT_EQ(a.size(), b.size()) << at;
    for (auto it = a.begin(); it != a.end(); ++it) {
      if (it.key() == "request_sha256") continue;
      ASSERT_TRUE(b.contains(it.key())) << at << "/" << it.key();
      expect_same(it.value(), b.at(it.key()), rel, at + "/" + it.key());
    }
  } else if (a.is_array()) {
    ASSERT_EQ(a.size(), b.size()) << at;
    for (std::size_t i = 0; i < a.size(); ++i) expect_same(a[i], b[i], rel, at + "/" + std::to_string(i));
  } else {
    EXPECT_EQ(a, b) << at;
  }
}

TEST(Units, UsCaseConvertsToItsSiTwin) {
  for (const char* name : {"aerobee150", "aerobee350"}) {
    const json si = bundled(name);
    json us = us_twin(si);
    EXPECT_NEAR(us["vehicle"]["reference_diameter_in"].get<double>() * 0.0254,
                si["vehicle"]["reference_diameter_m"].get<double>(), 1e-15) << name;
    EXPECT_TRUE(us["trajectory"]["generate"].contains("launch_altitude_ft"));
    EXPECT_TRUE(us["trajectory"]["generate"].contains("rail_length_ft"));
    EXPECT_EQ(us["vehicle"]["source"], si["vehicle"]["source"]) << "source members are free text";
    const json twin = si_twin(us);
    const units::Boundary b = units::case_to_si(us);
    EXPECT_EQ(b.input, units::System::us);
    EXPECT_EQ(b.output, units::System::us);
    expect_same(us, twin, 0, name);  // exactly the hand conversion
    expect_same(us, si, 4e-16, name);  // and the bundled file, to the rounding of x / f * f
  }
}

TEST(Units, UsCaseAndSiTwinGiveTheSameResults) {
  for (const char* name : {"aerobee150", "aerobee350"}) {
    json us = us_twin(bundled(name));
    const json si = si_twin(us);
    us["options"]["units"] = "si";  // results in SI, to compare with the twin's
    for (const char* analysis : {"motion", "resonance", "cg-tolerance", "trajectory", "aero/estimate"}) {
      SCOPED_TRACE(std::string(name) + " " + analysis);
      const json a = run_json(analysis, si, 200);
      const json b = run_json(analysis, us, 200);
      expect_same(a, b, 1e-12);
    }
  }
}

TEST(Units, UsResultsAreTheSiResultsConverted) {
  json si = bundled("aerobee150");
  const json a = run_json("trajectory", si, 200);
  si["options"]["units"] = "us";
  const json b = run_json("trajectory", si, 200);
  EXPECT_EQ(b["provenance"]["units"], "us");
  EXPECT_EQ(b["provenance"]["options"]["units"], "us");
  ASSERT_TRUE(b["series"].contains("altitude_ft")) << b["series"].dump().substr(0, 300);
  EXPECT_FALSE(b["series"].contains("altitude_m"));
  const auto& alt_m = a["series"]["altitude_m"];
  const auto& alt_ft = b["series"]["altitude_ft"];
  ASSERT_EQ(alt_m.size(), alt_ft.size());
  for (std::size_t i = 0; i < alt_m.size(); i += 37)
    EXPECT_NEAR(alt_ft[i].get<double>() * 0.3048, alt_m[i].get<double>(), 1e-9 * std::abs(alt_m[i].get<double>()));
  // A US case answers in US units unless options.units says otherwise.
  const json c = run_json("trajectory", us_twin(bundled("aerobee150")), 200);
  EXPECT_EQ(c["provenance"]["units"], "us");
}

TEST(Units, CsvInUsUnits) {
  json si = bundled("aerobee150");
  const Reply a = run("trajectory", si.dump(), Format::csv);
  si["options"]["units"] = "us";
  const Reply b = run("trajectory", si.dump(), Format::csv);
  ASSERT_EQ(a.status, 200);
  ASSERT_EQ(b.status, 200);
  const std::string ha = a.body.substr(0, a.body.find('\n'));
  const std::string hb = b.body.substr(0, b.body.find('\n'));
  EXPECT_NE(ha.find("altitude_m,"), std::string::npos) << ha;
  EXPECT_NE(hb.find("altitude_ft,"), std::string::npos) << hb;
  EXPECT_NE(hb.find("velocity_ft_s,"), std::string::npos) << hb;
  EXPECT_NE(hb.find("thrust_lbf,"), std::string::npos) << hb;
  EXPECT_NE(hb.find("pitch_inertia_slug_ft2,"), std::string::npos) << hb;
  EXPECT_NE(hb.find("time_s,"), std::string::npos) << hb;
}

TEST(Units, MixedUnitCaseIs422NamingTheField) {
  json us = us_twin(bundled("aerobee150"));
  us["vehicle"].erase("reference_diameter_in");
  us["vehicle"]["reference_diameter_m"] = 0.381;
  json p = run_json("motion", us, 422);
  EXPECT_TRUE(has_pointer(p, "/vehicle/reference_diameter_m")) << p.dump();
  EXPECT_NE(p.dump().find("reference_diameter_in"), std::string::npos) << "the detail names the US spelling";

  json si = bundled("aerobee150");
  si["asymmetries"].erase("cg_offset_m");
  si["asymmetries"]["cg_offset_in"] = 0.02;
  p = run_json("resonance", si, 422);
  EXPECT_TRUE(has_pointer(p, "/asymmetries/cg_offset_in")) << p.dump();
  EXPECT_NE(p.dump().find("\\\"units\\\": \\\"us\\\""), std::string::npos) << p.dump();

  // An altitude in inches is not the US spelling (altitudes are in feet).
  us = us_twin(bundled("aerobee150"));
  us["trajectory"]["generate"].erase("launch_altitude_ft");
  us["trajectory"]["generate"]["launch_altitude_in"] = 48000;
  p = run_json("trajectory", us, 422);
  EXPECT_TRUE(has_pointer(p, "/trajectory/generate/launch_altitude_in")) << p.dump();
}

// An SI case is read without the renaming walk unless a key is spelled in US units
// (case_to_si's fast path): one in an array's element still makes it a mixed case, and a
// US-looking key in a `source` note, which the walk never reads, still does not.
TEST(Units, AUsSpellingDeepInAnSiCaseIsFoundAndOneInASourceNoteIsNot) {
  json si = bundled("aerobee150");
  si["vehicle"]["structure"]["blocks"][1].erase("mass_kg");
  si["vehicle"]["structure"]["blocks"][1]["mass_lbm"] = 10;
  json p = run_json("motion", si, 422);
  EXPECT_TRUE(has_pointer(p, "/vehicle/structure/blocks/1/mass_lbm")) << p.dump();
  EXPECT_NE(p.dump().find("a US customary field in an SI case"), std::string::npos) << p.dump();  // not just unknown
  si = bundled("aerobee150");
  si["vehicle"]["source"]["mass_lbm"] = "as weighed";
  si["vehicle"]["source"]["span_in"] = "from the drawing";
  run_json("resonance", si, 200);
}

TEST(Units, ErrorsPointAtTheFieldAsSpelled) {
  json us = us_twin(bundled("aerobee350"));
  us["vehicle"]["reference_diameter_in"] = -15;
  us["vehicle"]["aero"]["x_cp_in"][2] = "aft";
  const json p = run_json("motion", us, 422);
  EXPECT_TRUE(has_pointer(p, "/vehicle/reference_diameter_in")) << p.dump();
  EXPECT_TRUE(has_pointer(p, "/vehicle/aero/x_cp_in/2")) << p.dump();
  EXPECT_FALSE(has_pointer(p, "/vehicle/reference_diameter_m")) << p.dump();
  EXPECT_EQ(p["detail"].get<std::string>().find("_m "), std::string::npos) << p["detail"];
}

TEST(Units, BadUnitsValuesAre422) {
  json c = bundled("aerobee350");
  c["units"] = "imperial";
  EXPECT_TRUE(has_pointer(run_json("motion", c, 422), "/units"));
  c["units"] = 1;
  EXPECT_TRUE(has_pointer(run_json("motion", c, 422), "/units"));
  c = bundled("aerobee350");
  c["options"]["units"] = "cgs";
  EXPECT_TRUE(has_pointer(run_json("motion", c, 422), "/options/units"));
}

TEST(Units, DeeplyNestedInputIsRejectedNotACrash) {
  // 3000 nested arrays under a US field: the conversion stops at its depth limit and the
  // case reader answers 422. (Far deeper nesting, 200000 arrays in 1.2 MB, overflows the
  // stack in nlohmann's recursive copy in the analyses' normalize(), with or without units:
  // the request parser's to bound, noted for the hardening work.)
  json us = us_twin(bundled("aerobee350"));
  std::string body = us.dump();
  const std::string deep = std::string(3000, '[') + std::string(3000, ']');
  const std::string key = "\"reference_diameter_in\":";
  const std::size_t at = body.rfind(key);  // the vehicle's own (geometry's comes first)
  ASSERT_NE(at, std::string::npos);
  const std::size_t end = body.find_first_of(",}", at + key.size());
  body.replace(at + key.size(), end - at - key.size(), deep);
  const Reply r = run("motion", body, Format::json);
  EXPECT_TRUE(r.status == 422 || r.status == 400) << r.status << " " << r.body.substr(0, 300);
}

TEST(Units, AcceptUnitsHeader) {
  EXPECT_EQ(parse_accept_units(""), std::nullopt);
  EXPECT_EQ(parse_accept_units(" US "), Units::us);
  EXPECT_EQ(parse_accept_units("si"), Units::si);
  try {
    (void)parse_accept_units("metric");
    ADD_FAILURE() << "metric accepted";
  } catch (const ApiError& e) {
    EXPECT_EQ(e.status(), 406);
  }
}

TEST(Units, SameCanonicalRequestForAnSiCaseWrittenWithUnitsSi) {
  json c = bundled("aerobee350");
  const Plan a = plan("resonance", c.dump());
  c["units"] = "si";
  const Plan b = plan("resonance", c.dump());
  EXPECT_EQ(a.request_sha256, b.request_sha256);
  EXPECT_EQ(result_units(a), Units::si);
  c["options"]["units"] = "us";
  const Plan u = plan("resonance", c.dump());
  EXPECT_NE(u.request_sha256, a.request_sha256) << "the results' system is part of the request";
  EXPECT_EQ(result_units(u), Units::us);
}

}  // namespace
}  // namespace rollres::api
