// The OpenRocket importer on the shared design files (../shared/data/openrocket, see its
// README), and /v1/aero/estimate's physics (core/barrowman) against OpenRocket's own stored
// results on the imported geometry: C_N, CP and roll rate per time step (issues 18, 22).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/barrowman.hpp"
#include "core/units.hpp"
#include "import/openrocket.hpp"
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
  EXPECT_NEAR(median[1], 1.0, 0.15);           // openrocket_like reproduces it
}

}  // namespace
}  // namespace rollres::importer
