// The c.g.-tolerance request (case + options) on the wire, shared by /v1/cg-tolerance and
// the contour sweep. Degrees on the wire, radians in core (units.hpp).
#include "api/json_cg_tolerance.hpp"

#include <cmath>

#include "api/trajectory_span.hpp"
#include "core/units.hpp"

namespace rollres::api {
namespace {

using units::deg_to_rad;

constexpr std::size_t kMaxFamily = 64;

// Default family: five orientations evenly over one fin period 360/N (just 0 without fins).
std::vector<double> default_family_deg(int fins) {
  if (fins <= 0) return {0.0};
  std::vector<double> g;
  for (int j = 0; j < 5; ++j) g.push_back(360.0 / fins * j / 5.0);
  return g;
}

}  // namespace

namespace {
// The validity guards and the refinement (docs/physics.md §4, step 3; core/cg_tolerance.hpp).
void read_validity_options(Reader& o, core::CgToleranceOptions& g, json& echo) {
  g.validity_guards = o.boolean("validity_guards", g.validity_guards);
  const double max_trim_deg = o.number("max_trim_deg", units::rad_to_deg(g.max_trim_rad), {0.0, 90.0, true});
  g.max_trim_rad = deg_to_rad(max_trim_deg);
  g.near_singular_fraction = o.number("near_singular_fraction", g.near_singular_fraction, Range::closed(0.0, 1.0));
  g.discontinuity_guard_s = o.number("discontinuity_guard_s", g.discontinuity_guard_s, Range::closed(0.0, 100.0));
  g.refine = o.boolean("refine", g.refine);
  g.refine_change = o.number("refine_change", g.refine_change, {0.0, 1.0, true});
  echo["validity_guards"] = g.validity_guards;
  echo["max_trim_deg"] = max_trim_deg;
  echo["near_singular_fraction"] = g.near_singular_fraction;
  echo["discontinuity_guard_s"] = g.discontinuity_guard_s;
  echo["refine"] = g.refine;
  echo["refine_change"] = g.refine_change;
}
}  // namespace

core::DcgForm read_dcg_form(Reader& o, json& echo) {
  const std::string form = o.string("dcg_form", "self_trim", {"self_trim", "seed_linear"});
  echo["dcg_form"] = form;
  return form == "seed_linear" ? core::DcgForm::seed_linear : core::DcgForm::self_trim;
}

std::vector<double> read_gamma_family(Reader& o, const core::Case& c, json& echo) {
  std::vector<double> family_deg;
  if (o.has("gamma_family_deg")) {
    family_deg = o.numbers("gamma_family_deg", 1, Range::closed(-360.0, 360.0), kMaxFamily);
  } else {
    o.raw("gamma_family_deg");
    family_deg = default_family_deg(c.vehicle.fins.count);
  }
  std::vector<double> out;
  for (double d : family_deg) out.push_back(deg_to_rad(d));
  echo["gamma_family_deg"] = family_deg;
  return out;
}

core::CgToleranceOptions read_cg_tolerance_options(Reader& o, const core::Case& c, bool case_ok,
                                                   const CommonOptions& common, json& echo) {
  Errors& errors = o.errors();
  core::CgToleranceOptions g;
  g.seed_p_res = common.seed_p_res;

  g.times_s = o.numbers("times_s", 0);
  if (case_ok) check_within_trajectory(errors, o.child("times_s"), g.times_s, c);
  echo["times_s"] = g.times_s.empty() ? json() : json(g.times_s);

  g.gamma_family_rad = read_gamma_family(o, c, echo);

  const std::string criterion = o.string("criterion", "minimum", {"minimum", "gamma_intersection"});
  g.criterion = criterion == "gamma_intersection" ? core::CgCriterion::gamma_intersection : core::CgCriterion::minimum;
  echo["criterion"] = criterion;
  g.dcg_form = read_dcg_form(o, echo);
  {
    Reader w = o.object("window");
    g.window_start_s = w.optional_number("start_s");
    g.window_end_s = w.optional_number("end_s");
    if (case_ok && g.window_start_s) check_within_trajectory(errors, w.child("start_s"), *g.window_start_s, c);
    if (case_ok && g.window_end_s) check_within_trajectory(errors, w.child("end_s"), *g.window_end_s, c);
    if (g.window_start_s && g.window_end_s && *g.window_end_s < *g.window_start_s)
      errors.add(w.child("end_s"), "must not be before start_s");
    // null: the nominal resonance crossing / the end of the trajectory.
    echo["window"] = {{"start_s", g.window_start_s ? json(*g.window_start_s) : json()},
                      {"end_s", g.window_end_s ? json(*g.window_end_s) : json()}};
  }
  const std::string crossing = o.string("crossing_from", "quasi_steady", {"quasi_steady", "motion"});
  g.crossing_from_motion = crossing == "motion";
  echo["crossing_from"] = crossing;
  g.derivative_step_s = o.number("derivative_step_s", g.derivative_step_s, {0.0, 100.0, true});
  echo["derivative_step_s"] = g.derivative_step_s;
  g.orientation_samples = static_cast<int>(o.integer("orientation_samples", g.orientation_samples, 3, 3600));
  echo["orientation_samples"] = g.orientation_samples;
  read_validity_options(o, g, echo);
  return g;
}

CgRequest read_cg_request(const json& request, json* echo_out) {
  CgRequest out;
  json echo = json::object();
  read_case_request(request, echo, out.c,
                    [&](Reader& o, [[maybe_unused]] bool case_ok, [[maybe_unused]] const CommonOptions& common) {
    [[maybe_unused]] Errors& errors = o.errors();
    out.model = common.aero_model;
    out.options = read_cg_tolerance_options(o, out.c, case_ok, common, echo);
  });
  if (echo_out) *echo_out = std::move(echo);
  return out;
}

}  // namespace rollres::api
