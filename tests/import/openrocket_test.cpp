// The OpenRocket importer on the shared design files (../shared/data/openrocket, see its
// README), and /v1/aero/estimate's physics (core/barrowman) against OpenRocket's own stored
// results on the imported geometry: C_N, CP and roll rate per time step (issues 18, 22).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/barrowman.hpp"
#include "core/barrowman_drag.hpp"
#include "core/units.hpp"
#include "import/openrocket.hpp"
#include "import/openrocket_mass.hpp"
#include "tests/support/shared_data.hpp"

namespace rollres::importer {
namespace {

std::string shared_file(const std::string& name) { return testing::shared_openrocket_file(name); }

bool has_warning(const Design& d, const std::string& code) {
  for (const auto& w : d.warnings)
    if (w.code == code) return true;
  return false;
}

TEST(OpenRocketImport, SimpleModelRocketGeometry) {
  const Design d = read_ork(shared_file("A_simple_model_rocket.ork"));
  EXPECT_EQ(d.name, "A simple model rocket");
  EXPECT_NEAR(d.geometry.reference_diameter_m, 0.025, 1e-12);
  EXPECT_NEAR(d.geometry.length_m, 0.4, 1e-12);
  EXPECT_EQ(d.geometry.nose.shape, core::NoseCone::Shape::ogive);
  ASSERT_EQ(d.geometry.fin_sets.size(), 1u);
  const auto& f = d.geometry.fin_sets[0];
  EXPECT_EQ(f.count, 3);
  EXPECT_NEAR(f.root_le_x_m, 0.4 - 0.0508, 1e-12);  // method bottom, offset 0
  EXPECT_NEAR(f.span_m, 0.03, 1e-12);
  EXPECT_EQ(d.simulations.size(), 5u);
  ASSERT_FALSE(d.simulations[0].branches.empty());
  EXPECT_NE(d.simulations[0].branches[0].column("CP location"), nullptr);
  EXPECT_FALSE(d.masses.empty());
  ASSERT_FALSE(d.motors.empty());
  EXPECT_EQ(d.motors[0].designation, "C6");  // the default configuration
}

TEST(OpenRocketImport, UnrepresentableComponentsAreNamedWarnings) {
  EXPECT_TRUE(has_warning(read_ork(shared_file("Tube_fin_rocket.ork")), "tube_fins"));
  const Design c = read_ork(shared_file("Clustered_motors.ork"));
  EXPECT_TRUE(has_warning(c, "cluster"));
  EXPECT_TRUE(has_warning(c, "elliptical_fins_as_trapezoid"));
  const Design t = read_ork(shared_file("Three_stage_low_power_rocket.ork"));
  EXPECT_TRUE(has_warning(t, "freeform_fins"));
  EXPECT_TRUE(has_warning(t, "stages"));
  EXPECT_EQ(t.stages.size(), 3u);
  const Design s = read_ork(shared_file("Simulation_scripting.ork"));
  EXPECT_TRUE(has_warning(s, "fin_sets_merged"));  // three single fins are one 3-fin set
  EXPECT_EQ(s.fins.count, 3);
  EXPECT_NEAR(units::rad_to_deg(s.fins.cant_rad), 1.0, 1e-12);
}

TEST(OpenRocketImport, HostileInputsAreErrorsNotCrashes) {
  auto status_of = [](const std::string& bytes, const ImportLimits& limits = {}) {
    try {
      read_ork(bytes, limits);
    } catch (const ImportError& e) {
      EXPECT_FALSE(std::string(e.what()).empty());
      EXPECT_EQ(e.pointer(), "/design");
      return e.status();
    }
    return 200;
  };
  EXPECT_EQ(status_of("not a zip"), 422);
  EXPECT_EQ(status_of(std::string("PK\x03\x04garbage", 11)), 422);
  EXPECT_EQ(status_of("<openrocket><rocket></rocket></openrocket>"), 422);
  EXPECT_EQ(status_of("<a><b>"), 422);
  std::string deep;
  for (int i = 0; i < 100000; ++i) deep += "<a>";
  EXPECT_EQ(status_of(deep), 422);
  ImportLimits small;
  small.max_xml_bytes = 1000;  // the real file expands far beyond: a zip bomb's symptom
  EXPECT_EQ(status_of(shared_file("A_simple_model_rocket.ork"), small), 413);
  small = {};
  small.max_archive_bytes = 1000;
  EXPECT_EQ(status_of(shared_file("A_simple_model_rocket.ork"), small), 413);
}

// A count far beyond int's range (found by fuzz_import under UBSan: converting 1e300 to int
// is undefined) is clamped before the conversion: the fin set is refused as unusable, the
// launch lug's instances are clamped to the [1, 64] the importer keeps.
TEST(OpenRocketImport, CountsBeyondAnIntAreClampedBeforeTheyAreConverted) {
  auto with = [](std::string xml, const std::string& from, const std::string& to) {
    for (std::size_t at = xml.find(from); at != std::string::npos; at = xml.find(from, at + to.size()))
      xml.replace(at, from.size(), to);
    return xml;
  };
  const std::string xml = ork_xml(shared_file("A_simple_model_rocket.ork"));
  ASSERT_NE(xml.find("<fincount>3</fincount>"), std::string::npos);
  const std::string huge = with(with(xml, "<fincount>3</fincount>", "<fincount>1e300</fincount>"),
                                "<instancecount>1</instancecount>", "<instancecount>1e300</instancecount>");
  const Design d = read_ork(huge);
  EXPECT_TRUE(d.geometry.fin_sets.empty());
  EXPECT_TRUE(has_warning(d, "invalid_fins"));
  ASSERT_EQ(d.geometry.launch_guides.size(), 1u);
  EXPECT_EQ(d.geometry.launch_guides[0].count, 64);
  const Design n = read_ork(with(xml, "<instancecount>1</instancecount>", "<instancecount>-1e300</instancecount>"));
  ASSERT_EQ(n.geometry.launch_guides.size(), 1u);
  EXPECT_EQ(n.geometry.launch_guides[0].count, 1);
  EXPECT_EQ(n.geometry.fin_sets.size(), 1u);
}

// ---- the estimate against OpenRocket's stored values ----------------------------------------

struct Point {
  double mach, alpha, c_n, x_cp, ref_area, roll_rate, velocity, time;
};
// The finite points of a branch before its first stage separation (the full stack, which
// is the imported geometry).
std::vector<Point> points(const FlightBranch& b) {
  std::vector<Point> out;
  const char* names[] = {"Mach number", "Angle of attack", "Normal force coefficient", "CP location",
                         "Reference area", "Roll rate", "Total velocity", "Time"};
  std::vector<const std::vector<double>*> cols;
  for (const char* n : names) {
    cols.push_back(b.column(n));
    if (!cols.back()) return out;
  }
  for (std::size_t i = 0; i < cols[0]->size(); ++i) {
    Point p{(*cols[0])[i], (*cols[1])[i], (*cols[2])[i], (*cols[3])[i], (*cols[4])[i], (*cols[5])[i], (*cols[6])[i], (*cols[7])[i]};
    auto sep = b.events.find("stageseparation");
    if (sep != b.events.end() && !sep->second.empty() && p.time >= sep->second.front()) break;
    bool finite = true;
    for (double v : {p.mach, p.alpha, p.c_n, p.x_cp, p.ref_area, p.roll_rate, p.velocity}) finite = finite && std::isfinite(v);
    if (finite) out.push_back(p);
  }
  return out;
}

struct Agreement {
  int n = 0;
  double worst_cna = 0, worst_xcp = 0;
};

// Single-stage designs with evenly spaced 3- or 4-fin sets (the others carry warnings).
const char* kCleanDesigns[] = {"A_simple_model_rocket.ork", "Two_stage_high_power_rocket.ork"};

TEST(OpenRocketAgainstEstimate, LinearLimit) {
  int total_resolved = 0;
  for (const char* file : kCleanDesigns) {
    const Design d = read_ork(shared_file(file));
    Agreement a;
    int resolved = 0;
    const double area = units::kPi * std::pow(d.geometry.reference_diameter_m, 2) / 4;
    for (const auto& sim : d.simulations) {
      if (sim.branches.empty()) continue;
      for (const Point& p : points(sim.branches[0])) {  // the first branch: the full stack before separation
        if (!(p.alpha > 0 && p.alpha < 1e-3 && p.mach <= 0.7 && p.velocity > 10)) continue;
        const core::AeroEstimate e = core::estimate_aero(d.geometry, p.mach);
        EXPECT_NEAR(p.ref_area, area, 0.02 * area);  // stored to 3 significant figures
        a.worst_xcp = std::max(a.worst_xcp, std::fabs(p.x_cp - e.x_cp_m));
        ++a.n;
        // C_N is stored to 4 significant figures only below 1e-3 (0.016 above): C_N/alpha
        // is resolved to 0.5% there.
        if (p.c_n > 0 && p.c_n < 1e-3) {
          a.worst_cna = std::max(a.worst_cna, std::fabs(p.c_n / p.alpha / e.c_n_alpha - 1));
          ++resolved;
        }
      }
    }
    std::printf("%s: %d points at alpha -> 0 (%d with C_N resolved), worst C_Na %.3f%%, worst x_cp %.2f mm\n", file, a.n,
                resolved, 100 * a.worst_cna, 1000 * a.worst_xcp);
    total_resolved += resolved;
    EXPECT_GT(a.n, 0) << file;
    EXPECT_LT(a.worst_cna, 0.005) << file;
    EXPECT_LT(a.worst_xcp, 0.003) << file;
  }
  EXPECT_GE(total_resolved, 10);
}

TEST(OpenRocketAgainstEstimate, BodyLiftAtOneToFiveDegrees) {
  for (const char* file : kCleanDesigns) {
    const Design d = read_ork(shared_file(file));
    const double area = units::kPi * std::pow(d.geometry.reference_diameter_m, 2) / 4;
    const core::BodyPlanform body = core::body_planform(d.geometry);
    Agreement a, linear;
    for (const auto& sim : d.simulations) {
      if (sim.branches.empty()) continue;
      for (const Point& p : points(sim.branches[0])) {
        const double deg = units::rad_to_deg(p.alpha);
        if (!(deg >= 1 && deg <= 5 && p.mach <= 0.7 && p.velocity > 10)) continue;
        const core::AeroEstimate e = core::estimate_aero(d.geometry, p.mach);
        const core::NormalForce n = core::normal_force(e, body, area, p.alpha);
        a.worst_cna = std::max(a.worst_cna, std::fabs(p.c_n / n.c_n - 1));
        a.worst_xcp = std::max(a.worst_xcp, std::fabs(p.x_cp - n.x_cp_m) / d.geometry.length_m);
        linear.worst_cna = std::max(linear.worst_cna, std::fabs(p.c_n / (e.c_n_alpha * p.alpha) - 1));
        linear.worst_xcp = std::max(linear.worst_xcp, std::fabs(p.x_cp - e.x_cp_m) / d.geometry.length_m);
        ++a.n;
      }
    }
    std::printf("%s: %d points at 1-5 deg: with body lift worst C_N/alpha %.2f%%, x_cp %.2f%% of the length; "
                "linear %.2f%%, %.2f%%\n", file, a.n, 100 * a.worst_cna, 100 * a.worst_xcp, 100 * linear.worst_cna,
                100 * linear.worst_xcp);
    EXPECT_GT(a.n, 0) << file;
    EXPECT_LT(a.worst_cna, 0.03) << file;
    EXPECT_LT(a.worst_xcp, 0.01) << file;
  }
}

// Roll: OpenRocket's stored roll rate on the canted-fin design (1 deg cant, three fins),
// simulation "No controlling", against p_ss = -2 V C_ld delta / (d C_lp) of each roll
// model, as the median of p / p_ss over the boost and coast above 30 m/s (the roll
// rate lags the steady value where V changes fast; the median is robust to that).
TEST(OpenRocketAgainstEstimate, RollRate) {
  const Design d = read_ork(shared_file("Simulation_scripting.ork"));
  const Simulation* sim = nullptr;
  for (const auto& s : d.simulations)
    if (s.name == "No controlling") sim = &s;
  ASSERT_NE(sim, nullptr);
  const double dref = d.geometry.reference_diameter_m, delta = d.fins.cant_rad;
  const double apogee = sim->branches[0].events.at("apogee").front();
  double median[2] = {0, 0};
  for (int model = 0; model < 2; ++model) {
    core::EstimateOptions o;
    o.roll_model = model == 0 ? core::RollModel::strip_theory : core::RollModel::openrocket_like;
    std::vector<double> ratios;
    for (const Point& p : points(sim->branches[0])) {
      if (!(p.velocity > 30 && p.time < apogee && p.time > 2.0)) continue;
      const core::AeroEstimate e = core::estimate_aero(d.geometry, p.mach, o);
      const double p_ss = -2 * p.velocity * e.c_l_delta * delta / (dref * e.c_lp);
      ratios.push_back(p.roll_rate / p_ss);
    }
    ASSERT_GT(ratios.size(), 50u);
    std::sort(ratios.begin(), ratios.end());
    median[model] = ratios[ratios.size() / 2];
  }
  std::printf("Simulation_scripting.ork: OpenRocket's roll rate / p_ss: strip_theory %.3f, openrocket_like %.3f\n", median[0],
              median[1]);
  EXPECT_LT(median[0], 0.5);                   // strip theory spins 2x or more faster than OpenRocket
  // The default model's figure, as the README reports it (0.29): held to +-10%, so that a
  // change of the model changes the README too.
  EXPECT_NEAR(median[0], 0.29, 0.029);
  EXPECT_NEAR(median[1], 1.0, 0.15);           // openrocket_like reproduces it
}

}  // namespace
}  // namespace rollres::importer

namespace rollres::importer {
namespace {

// The mass model (import/openrocket_mass.hpp) against OpenRocket's own mass properties at
// t = 0 of each design's first simulation: the dry mass against Mass - Motor mass, and the
// c.g. and both inertias of the dry stack plus the motor (OpenRocket's motor mass, as a solid
// cylinder of the design's motor size at its mount). Bounds stated before the comparison,
// from the models' differences (the same materials and shapes; our walls by slices, the
// "auto" radii of rings by the inner tube beside them, no fillets or fin tabs, the canopy as
// a disk) and the file's rounding (3 decimals, 4 significant figures below 1e-3): mass
// within 3% + 1 g, c.g. within 1% of the length + 1 mm, inertias within 10% + the rounding.
TEST(OpenRocketImport, MassModelAgainstOpenRocketsOwnMassProperties) {
  const char* files[] = {"A_simple_model_rocket.ork", "Two_stage_high_power_rocket.ork", "Simulation_scripting.ork",
                         "Three_stage_low_power_rocket.ork", "Clustered_motors.ork", "Tube_fin_rocket.ork"};
  for (const char* file : files) {
    SCOPED_TRACE(file);
    const Design d = read_ork(shared_file(file));
    const Simulation* sim = nullptr;
    for (const auto& s : d.simulations)
      if (s.motor_config_id == d.default_config_id && !s.branches.empty()) sim = &s;
    ASSERT_NE(sim, nullptr);
    const FlightBranch& b = sim->branches.front();
    auto at0 = [&](const char* c) { return b.column(c)->front(); };
    const double motor_kg = at0("Motor mass");
    const core::StageMass dry = stack_dry_mass(d, d.stages.size());
    detail::MassPart stack{dry.mass_kg, dry.x_cg_m, dry.pitch_inertia_kg_m2, dry.roll_inertia_kg_m2};
    double motors = 0;
    for (const auto& m : d.motors) motors += m.count;
    for (const auto& m : d.motors) {  // OpenRocket's motor mass shared among the configuration's motors
      const detail::MassPart one = detail::cylinder(motor_kg / motors, m.mount_aft_x_m, m.length_m, 0.5 * m.diameter_m);
      detail::MassPart all;
      for (int k = 0; k < m.count; ++k) all += one;
      stack += detail::off_axis(all, m.offset_m);
    }
    auto rounding = [](double v) { return v >= 1e-3 ? 0.0005 : 5e-4 * v; };
    const double or_dry = at0("Mass") - motor_kg, length = d.geometry.length_m;
    std::printf("%s: dry mass %.4f kg (OpenRocket %.4f), c.g. %.4f m (%.4f), pitch inertia %.5g (%.5g), roll %.5g (%.5g)\n", file,
                dry.mass_kg, or_dry, stack.x_cg_m, at0("CG location"), stack.pitch_kg_m2, at0("Longitudinal moment of inertia"),
                stack.roll_kg_m2, at0("Rotational moment of inertia"));
    EXPECT_NEAR(dry.mass_kg, or_dry, 0.03 * or_dry + 0.001);
    EXPECT_NEAR(stack.x_cg_m, at0("CG location"), 0.01 * length + 0.001);
    const double pitch = at0("Longitudinal moment of inertia"), roll = at0("Rotational moment of inertia");
    EXPECT_NEAR(stack.pitch_kg_m2, pitch, 0.10 * pitch + rounding(pitch));
    // OpenRocket's stored rotational inertia of the tube-fin design, 7.96e-4 kg m^2, is 60
    // times what its parts can hold (six 1.8 g tubes 25 mm off the axis give 7e-6, the body
    // and the motor 4e-6): not a reference there.
    if (std::string(file) != "Tube_fin_rocket.ork") {
      EXPECT_NEAR(stack.roll_kg_m2, roll, 0.10 * roll + rounding(roll));
    }
  }
}

}  // namespace
}  // namespace rollres::importer

namespace rollres::importer {
namespace {

// The zero-lift drag estimate (core/barrowman_drag.hpp) against OpenRocket's stored drag
// coefficient in coast (no thrust: OpenRocket takes the motor's area out of the base under
// thrust), at alpha < 0.5 deg, 20 m/s < V, Mach <= 0.7, on the geometry of the stages still
// flying, for the designs whose parts the estimate represents. Bound stated before the comparison: 10%, for the
// protrusions it leaves out (launch lugs, rail buttons: a few per cent in OpenRocket) and
// the per-component finishes it reduces to one roughness.
TEST(OpenRocketAgainstEstimate, ZeroLiftDragInCoast) {
  for (const char* file : {"A_simple_model_rocket.ork", "Two_stage_high_power_rocket.ork", "Simulation_scripting.ork"}) {
    SCOPED_TRACE(file);
    const Design d = read_ork(shared_file(file));
    double worst = 0, sum_ratio = 0;
    int n = 0;
    double parts[3] = {0, 0, 0}, or_parts[3] = {0, 0, 0};
    for (const auto& sim : d.simulations) {
      if (sim.branches.empty()) continue;
      const FlightBranch& b = sim.branches.front();
      const auto* t = b.column("Time");
      const auto sep = b.events.find("stageseparation");
      for (std::size_t i = 0; i < t->size(); ++i) {
        auto v = [&](const char* c) { return (*b.column(c))[i]; };
        if (!(v("Thrust") == 0 && v("Total velocity") > 20 && v("Mach number") <= 0.7 &&
              v("Angle of attack") < units::deg_to_rad(0.5) && std::isfinite(v("Drag coefficient"))))
          continue;
        std::size_t dropped = 0;
        if (sep != b.events.end())
          for (double ts : sep->second) dropped += ts <= (*t)[i] ? 1 : 0;
        const core::AeroGeometry g = stack_geometry(d, d.stages.size() - std::min(dropped, d.stages.size() - 1)).geometry;
        const core::DragEstimate e = core::estimate_drag(g, v("Mach number"), v("Altitude") + sim.launch_altitude_m);
        const double ratio = e.c_a / v("Drag coefficient");
        worst = std::max(worst, std::fabs(ratio - 1));
        sum_ratio += ratio;
        parts[0] += e.friction, parts[1] += e.pressure, parts[2] += e.base;
        or_parts[0] += v("Friction drag coefficient"), or_parts[1] += v("Pressure drag coefficient"), or_parts[2] += v("Base drag coefficient");
        ++n;
      }
    }
    ASSERT_GT(n, 10);
    std::printf("%s: %d coast points: C_D ratio mean %.3f, worst %.1f%%; friction %.3f (OpenRocket %.3f), pressure %.3f (%.3f), "
                "base %.3f (%.3f)\n", file, n, sum_ratio / n, 100 * worst, parts[0] / n, or_parts[0] / n, parts[1] / n,
                or_parts[1] / n, parts[2] / n, or_parts[2] / n);
    EXPECT_LT(worst, 0.10);
  }
}

}  // namespace
}  // namespace rollres::importer

namespace rollres::importer {
namespace {

// The two terms of the roll moment, each against OpenRocket's own stored coefficient at every
// step of "No controlling" (Simulation_scripting.ork, 1 deg cant): the forcing C_ld delta,
// and the damping -C_lp p d / (2V) at OpenRocket's own roll rate and speed. Both are stored
// to 3 significant figures (about 0.42: 0.1%). The steady roll rate of the test above is
// their ratio; here each model's distance from OpenRocket lies in the term that makes it.
struct RollTerms {
  double forcing = 0, damping = 0;  // medians of ours / OpenRocket's
};

RollTerms roll_terms_against_openrocket(const Design& d, const FlightBranch& b, core::RollModel model) {
  const std::vector<double>* forcing = b.column("Roll forcing coefficient");
  const std::vector<double>* damping = b.column("Roll damping coefficient");
  const std::vector<double>* time = b.column("Time");
  EXPECT_TRUE(forcing && damping && time);
  if (!forcing || !damping || !time) return {};
  const double dref = d.geometry.reference_diameter_m, delta = d.fins.cant_rad;
  const double apogee = b.events.at("apogee").front();
  core::EstimateOptions o;
  o.roll_model = model;
  std::vector<double> f_ratio, d_ratio;
  std::size_t row = 0;
  for (const Point& p : points(b)) {
    while ((*time)[row] != p.time) ++row;  // points() keeps the rows' order, dropping NaN rows
    if (!(p.velocity > 30 && p.time < apogee)) continue;
    const core::AeroEstimate e = core::estimate_aero(d.geometry, p.mach, o);
    f_ratio.push_back(e.c_l_delta * delta / (*forcing)[row]);
    d_ratio.push_back(-e.c_lp * p.roll_rate * dref / (2 * p.velocity) / (*damping)[row]);
  }
  EXPECT_GT(f_ratio.size(), 50u);
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
  };
  return {median(f_ratio), median(d_ratio)};
}

TEST(OpenRocketAgainstEstimate, RollForcingAndDampingAgainstOpenRocketsCoefficients) {
  const Design d = read_ork(shared_file("Simulation_scripting.ork"));
  const Simulation* sim = nullptr;
  for (const auto& s : d.simulations)
    if (s.name == "No controlling") sim = &s;
  ASSERT_NE(sim, nullptr);
  const RollTerms strip = roll_terms_against_openrocket(d, sim->branches[0], core::RollModel::strip_theory);
  const RollTerms peer = roll_terms_against_openrocket(d, sim->branches[0], core::RollModel::openrocket_like);
  std::printf("Simulation_scripting.ork, ours / OpenRocket's: forcing strip_theory %.3f, openrocket_like %.3f; "
              "damping strip_theory %.3f, openrocket_like %.3f\n",
              strip.forcing, peer.forcing, strip.damping, peer.damping);
  // Bounds fixed before the first run (notes): openrocket_like, each term within 20%;
  // strip_theory, the forcing within 20% and the damping under half of OpenRocket's (the
  // 2-D section slope that OpenRocket damps with is about 4x the fin's 3-D slope here).
  EXPECT_NEAR(peer.forcing, 1.0, 0.20);
  EXPECT_NEAR(peer.damping, 1.0, 0.20);
  EXPECT_NEAR(strip.forcing, 1.0, 0.20);
  EXPECT_LT(strip.damping, 0.5);
}

}  // namespace
}  // namespace rollres::importer
