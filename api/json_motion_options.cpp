#include "api/json_motion_options.hpp"

#include "core/units.hpp"

namespace rollres::api {
namespace {

using units::deg_to_rad;

// options.integrator: the method (and ERK table), the limits, and rtol/atol when given
// (otherwise they follow from options.accuracy, and the echo says null).
void read_integrator(Reader& options, core::MotionIntegratorOptions& g, json& echo) {
  using Method = core::IntegratorOptions::Method;
  using Table = core::IntegratorOptions::ErkTable;
  Reader in = options.object("integrator");
  const std::string method = in.string("method", core::to_string(g.method), {"adams", "bdf", "erk"});
  g.method = method == "bdf" ? Method::bdf : method == "erk" ? Method::erk : Method::adams;
  const std::string table =
      in.string("erk_table", core::to_string(g.erk_table), {"dormand_prince_5", "verner_6", "fehlberg_8"});
  g.erk_table = table == "verner_6" ? Table::verner_6 : table == "fehlberg_8" ? Table::fehlberg_8 : Table::dormand_prince_5;
  g.rtol = in.optional_number("rtol");
  g.atol = in.optional_number("atol");
  g.min_step_s = in.number("min_step_s", g.min_step_s);
  g.max_step_s = in.number("max_step_s", g.max_step_s);
  g.max_steps = in.integer("max_steps", g.max_steps, 1, 100'000'000);
  g.max_order = static_cast<int>(in.integer("max_order", g.max_order, 0, 12));
  echo = {{"method", core::to_string(g.method)},
          {"erk_table", core::to_string(g.erk_table)},
          {"rtol", g.rtol ? json(*g.rtol) : json()},
          {"atol", g.atol ? json(*g.atol) : json()},
          {"min_step_s", g.min_step_s},
          {"max_step_s", g.max_step_s},
          {"max_steps", g.max_steps},
          {"max_order", g.max_order}};
}

// options.initial: a given state or the steady resonant one. The echo keeps the wire values
// (degrees) as given, so that the canonical request round-trips.
void read_initial(Reader& options, core::InitialState& s, json& e) {
  Reader in = options.object("initial");
  s.start = in.string("start", "given", {"given", "steady_resonant"}) == "steady_resonant"
                ? core::StartMode::steady_resonant
                : core::StartMode::given;
  const Range angle = Range::closed(-90.0, 90.0);
  const Range rate = Range::closed(-1e5, 1e5);
  e["start"] = s.start == core::StartMode::steady_resonant ? "steady_resonant" : "given";
  auto read = [&](const char* key, Range r) {
    const double v = in.number(key, 0.0, r);
    e[key] = v;
    return v;
  };
  s.alpha_rad = deg_to_rad(read("alpha_deg", angle));
  s.beta_rad = deg_to_rad(read("beta_deg", angle));
  s.q_rad_s = units::deg_s_to_rad_s(read("q_deg_s", rate));
  s.r_rad_s = units::deg_s_to_rad_s(read("r_deg_s", rate));
  s.p_rad_s = units::deg_s_to_rad_s(read("p_deg_s", rate));
  s.phi_rad = deg_to_rad(read("phi_deg", Range::closed(-360.0, 360.0)));
}

}  // namespace

core::MotionOptions read_motion_options(Reader& o, const core::Case& c, bool case_ok, const CommonOptions& common,
                                        json& echo, const MotionOptionRules& rules) {
  Errors& errors = o.errors();
  core::MotionOptions m;
  m.seed_p_res = common.seed_p_res;
  m.t_start_s = o.optional_number("t_start_s");
  m.t_end_s = o.optional_number("t_end_s");
  const std::optional<double> interval = o.optional_number("output_interval_s");
  if (interval) m.output_interval_s = *interval;
  if (rules.allow_hold_spin) {
    m.hold_spin = o.boolean("hold_spin", m.hold_spin);
  } else if (o.raw("hold_spin")) {
    errors.add(o.child("hold_spin"), "is not an option here: with the spin held, no run can lock in");
  }
  const double alpha_t_limit_deg =
      rules.read_alpha_t_limit ? o.number("alpha_t_limit_deg", core::kDefaultAlphaTLimitDeg) : rules.alpha_t_limit_deg;
  m.alpha_t_limit_rad = deg_to_rad(alpha_t_limit_deg);
  m.lock_in_duration_s = o.number("lock_in_duration_s", m.lock_in_duration_s);
  m.lock_in_band = o.number("lock_in_band", m.lock_in_band);
  read_initial(o, m.initial, echo["initial"]);
  m.accuracy = o.number("accuracy", m.accuracy);
  read_integrator(o, m.integrator, echo["integrator"]);
  // The rules that need the flight (its span, a resonant state at t_start) and the ranges of
  // the options: core::validate, once the case itself is sound.
  if (case_ok) {
    const core::FlightModel flight(c);
    if (!m.t_start_s) m.t_start_s = flight.t_begin();
    if (!m.t_end_s) m.t_end_s = flight.t_end();
    if (!interval && rules.whole_window_output && *m.t_end_s > *m.t_start_s) m.output_interval_s = *m.t_end_s - *m.t_start_s;
    add_issues(errors, core::validate(m, flight, o.pointer()));
  }
  echo["t_start_s"] = m.t_start_s ? json(*m.t_start_s) : json();
  echo["t_end_s"] = m.t_end_s ? json(*m.t_end_s) : json();
  echo["output_interval_s"] = m.output_interval_s;
  if (rules.allow_hold_spin) echo["hold_spin"] = m.hold_spin;
  if (rules.read_alpha_t_limit) echo["alpha_t_limit_deg"] = alpha_t_limit_deg;
  echo["lock_in_duration_s"] = m.lock_in_duration_s;
  echo["lock_in_band"] = m.lock_in_band;
  echo["accuracy"] = m.accuracy;
  return m;
}

}  // namespace rollres::api
