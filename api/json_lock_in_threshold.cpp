#include "api/json_lock_in_threshold.hpp"

#include <cmath>

#include "api/json_cg_tolerance.hpp"
#include "api/json_motion_options.hpp"
#include "core/units.hpp"

namespace rollres::api {
namespace {

using units::deg_to_rad;

constexpr long kMaxOrientations = 72;
constexpr long kDefaultOrientations = 12;

// options.orientations (a count, evenly over 360 deg from the trim direction) or
// options.orientations_deg (a list relative to it), not both.
std::vector<double> read_orientations(Reader& o, json& echo) {
  std::vector<double> deg;
  if (o.has("orientations_deg")) {
    if (o.raw("orientations")) o.errors().add(o.child("orientations"), "give orientations or orientations_deg, not both");
    deg = o.numbers("orientations_deg", 1, Range::closed(-360.0, 360.0), kMaxOrientations);
  } else {
    o.raw("orientations_deg");
    const long n = o.integer("orientations", kDefaultOrientations, 1, kMaxOrientations);
    for (long j = 0; j < n; ++j) deg.push_back(360.0 * static_cast<double>(j) / static_cast<double>(n));
  }
  echo["orientations_deg"] = deg;
  std::vector<double> rad;
  for (double d : deg) rad.push_back(deg_to_rad(d));
  return rad;
}

}  // namespace

void read_threshold_search(Reader& o, const core::Case& c, bool case_ok, const CommonOptions& common,
                           ThresholdRequest& out, json& echo) {
  Errors& errors = o.errors();
  core::ThresholdOptions& s = out.search;
  s.relative_tolerance = o.number("relative_tolerance", s.relative_tolerance, Range::closed(1e-4, 0.5));
  s.growth = o.number("growth", s.growth, {1.0, 100.0, true});
  const double d = c.vehicle.reference_diameter_m;
  const double default_max = std::isfinite(d) && d > 0 ? std::fmin(1.0, 0.25 * d) : 0.1;
  s.max_offset_m = o.number("max_offset_m", default_max, {0.0, 1.0, true});
  s.min_offset_m = o.number("min_offset_m", 1e-4 * s.max_offset_m, {0.0, 1.0, true});
  if (s.min_offset_m > s.max_offset_m) errors.add(o.child("min_offset_m"), "must not exceed max_offset_m");
  out.start_offset_m = o.optional_number("start_offset_m", {0.0, 1.0, true});
  const std::optional<double> limit_deg = o.optional_number("alpha_t_limit_deg", {0.0, 90.0, true});
  if (limit_deg) out.alpha_t_limit_rad = deg_to_rad(*limit_deg);
  echo["relative_tolerance"] = s.relative_tolerance;
  echo["growth"] = s.growth;
  echo["max_offset_m"] = s.max_offset_m;
  echo["min_offset_m"] = s.min_offset_m;
  echo["start_offset_m"] = out.start_offset_m ? json(*out.start_offset_m) : json();
  echo["alpha_t_limit_deg"] = limit_deg ? json(*limit_deg) : json();
  Reader m = o.object("motion");
  MotionOptionRules rules;
  rules.whole_window_output = true;
  rules.allow_hold_spin = false;
  rules.read_alpha_t_limit = false;
  if (limit_deg) rules.alpha_t_limit_deg = *limit_deg;
  if (m.raw("alpha_t_limit_deg"))
    errors.add(m.child("alpha_t_limit_deg"), "is set once for the search and its runs: use options.alpha_t_limit_deg");
  json m_echo = json::object();
  s.motion = read_motion_options(m, c, case_ok, common, m_echo, rules);
  echo["motion"] = std::move(m_echo);
}

ThresholdRequest read_threshold_request(const json& request, json* echo_out) {
  ThresholdRequest out;
  json echo = json::object();
  read_case_request(request, echo, out.c, [&](Reader& o, bool case_ok, const CommonOptions& common) {
    out.model = common.aero_model;
    out.orientations_rad = read_orientations(o, echo);
    read_threshold_search(o, out.c, case_ok, common, out, echo);
    Reader cg = o.object("cg_tolerance");
    json cg_echo = json::object();
    out.steady = read_cg_tolerance_options(cg, out.c, case_ok, common, cg_echo);
    echo["cg_tolerance"] = std::move(cg_echo);
  });
  out.c.asymmetries.cg_offset_m = 0.0;
  if (echo_out) *echo_out = std::move(echo);
  return out;
}

}  // namespace rollres::api
