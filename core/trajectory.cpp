#include "core/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "core/atmosphere.hpp"
#include "core/table.hpp"
#include "core/units.hpp"

namespace rollres::core {

const char* to_string(TrajectoryEvent::Kind k) {
  switch (k) {
    case TrajectoryEvent::Kind::ignition: return "ignition";
    case TrajectoryEvent::Kind::burnout: return "burnout";
    case TrajectoryEvent::Kind::separation: return "separation";
    case TrajectoryEvent::Kind::rail_exit: return "rail_exit";
    case TrajectoryEvent::Kind::apogee: return "apogee";
    case TrajectoryEvent::Kind::impact: return "impact";
  }
  return "?";
}

const char* to_string(TrajectoryResult::Status s) {
  switch (s) {
    case TrajectoryResult::Status::completed: return "completed";
    case TrajectoryResult::Status::time_limit: return "time_limit";
    case TrajectoryResult::Status::no_liftoff: return "no_liftoff";
    case TrajectoryResult::Status::integrator_failed: return "integrator_failed";
    case TrajectoryResult::Status::cancelled: return "cancelled";
  }
  return "?";
}

Issues validate(const TrajectorySpec& s, const std::string& pre) {
  Issues out;
  auto bad = [&](const std::string& key, const std::string& detail) { out.push_back({pre + "/" + key, detail}); };
  check(out, pre + "/launch_elevation_deg", units::rad_to_deg(s.launch_elevation_rad), Bound::above_to(0, 90).in("deg"));
  check(out, pre + "/rail_length_m", s.rail_length_m, Bound::above_to(0, 1000).in("m"));
  check(out, pre + "/launch_altitude_m", s.launch_altitude_m, Bound::closed(-500, 10000).in("m"));
  check(out, pre + "/max_time_s", s.max_time_s, Bound::above_to(0, 20000).in("s"));
  if (check(out, pre + "/output_interval_s", s.output_interval_s, Bound::closed(1e-3, 100).in("s")) &&
      s.max_time_s / s.output_interval_s > 20000)
    bad("output_interval_s", "gives more than 20000 samples over max_time_s");
  for (auto& i : validate(s.stages, pre + "/stages")) out.push_back(std::move(i));
  for (auto& i : check(s.integrator, pre)) out.push_back(std::move(i));  // rtol, atol sit in the spec itself
  return out;
}

namespace {

constexpr int kV = 0, kGamma = 1, kH = 2, kS = 3;

class Flight {
 public:
  Flight(const TrajectorySpec& spec, const Vehicle& v, const StageModel& stages)
      : spec_(spec), stages_(stages), area_(v.reference_area()) {
    std::vector<double> ca = v.aero.c_a;
    if (ca.size() != v.aero.mach.size()) ca.assign(v.aero.mach.size(), 0.0);
    if (!v.aero.mach.empty()) c_a_ = Table1D(v.aero.mach, ca);
  }

  bool on_rail = true;
  bool after_apogee = false;
  double segment_end = 0;  // stack discontinuities at the end are taken from the left
  bool mach_clamped = false, above_us76 = false;

  TrajectorySample sample(double t, const double* y, bool right) {
    TrajectorySample s;
    s.time_s = t;
    s.velocity_m_s = y[kV];
    s.flight_path_rad = y[kGamma];
    s.altitude_m = y[kH];
    s.downrange_m = y[kS];
    s.stack = stages_.at(t, right);
    const double r = units::kEarthRadius + y[kH];
    switch (spec_.gravity) {
      case TrajectorySpec::Gravity::inverse_square: s.gravity_m_s2 = units::kG0 * std::pow(units::kEarthRadius / r, 2); break;
      case TrajectorySpec::Gravity::constant: s.gravity_m_s2 = units::kG0; break;
      case TrajectorySpec::Gravity::none: s.gravity_m_s2 = 0; break;
    }
    if (!spec_.vacuum) {
      const AtmosphereState atm = us76(y[kH]);
      above_us76 = above_us76 || atm.above_us76;
      s.mach = std::abs(y[kV]) / atm.speed_of_sound_m_s;
      s.qbar_pa = 0.5 * atm.density_kg_m3 * y[kV] * y[kV];
      double ca = 0;
      if (!c_a_.empty()) {
        const Sample1D c = c_a_.at(s.mach);
        mach_clamped = mach_clamped || c.clamped;
        ca = c.value;
      }
      s.drag_n = s.qbar_pa * area_ * ca;
    }
    return s;
  }

  void rhs(double t, const double* y, double* yd) {
    const TrajectorySample s = sample(t, y, t < segment_end);
    const double V = y[kV], gam = y[kGamma];
    const double r = units::kEarthRadius + y[kH];
    const double drag = V >= 0 ? s.drag_n : -s.drag_n;
    yd[kV] = (s.stack.thrust_n - drag) / s.stack.mass_kg - s.gravity_m_s2 * std::sin(gam);
    if (on_rail) {
      if (V <= 0 && yd[kV] < 0) yd[kV] = 0;  // resting on the rail
      yd[kGamma] = 0;
    } else if (std::abs(V) < 1e-9) {
      yd[kGamma] = 0;  // vertical flight through V = 0 (cos gamma = 0 there)
    } else {
      const double curvature = spec_.flat_earth ? 0.0 : V / r;
      yd[kGamma] = -(s.gravity_m_s2 / V - curvature) * std::cos(gam);
    }
    yd[kH] = V * std::sin(gam);
    yd[kS] = V * std::cos(gam) * (spec_.flat_earth ? 1.0 : units::kEarthRadius / r);
  }

  // g0: rail exit; g1: dh/dt (apogee, downward); g2: h - h0 after apogee (impact).
  void roots(double /*t*/, const double* y, double* g) const {
    g[0] = on_rail ? (y[kH] - spec_.launch_altitude_m) / std::sin(spec_.launch_elevation_rad) - spec_.rail_length_m : 1.0;
    g[1] = on_rail ? 1.0 : y[kV] * std::sin(y[kGamma]);
    g[2] = after_apogee ? y[kH] - spec_.launch_altitude_m : 1.0;
  }

 private:
  const TrajectorySpec& spec_;
  const StageModel& stages_;
  double area_;
  Table1D c_a_;
};

struct PendingEvent {
  double t;
  TrajectoryEvent::Kind kind;
  std::string stage;
};

// generate_trajectory's steps: the stage events and the integration segments between the
// known discontinuities, one CVODE step at a time with the output grid, the root events
// (rail exit, apogee, impact), and the segment ends.
class Generator {
 public:
  Generator(const TrajectorySpec& spec, const Vehicle& vehicle)
      : spec_(spec), stages_(spec.stages), flight_(spec, vehicle, stages_),
        cv_(
            4, [this](double t, const double* y, double* yd) { flight_.rhs(t, y, yd); }, spec.integrator, 3,
            [this](double t, const double* y, double* g) { flight_.roots(t, y, g); }) {}

  TrajectoryResult run();

 private:
  enum class Step { more, segment_end, done };
  void plan_events();
  void record_events_at(double te, const double* ye);
  void push_sample(const TrajectorySample& s);
  void restart(double t0, const double* y0);
  Step step();
  void sample_grid(double tr);
  Step on_root();
  bool end_segment(std::size_t seg);
  Step stop(TrajectoryResult::Status status, std::string message);

  const TrajectorySpec& spec_;
  const StageModel stages_;
  Flight flight_;
  Cvode cv_;
  TrajectoryResult out_;
  std::vector<PendingEvent> pending_;
  std::size_t next_event_ = 0;
  double last_burnout_ = 0;
  std::vector<double> seg_ends_;
  double y_[4] = {0.0, 0.0, 0.0, 0.0};
  double t_ = 0;
  long next_out_ = 1;      // the next grid sample is next_out_ * output_interval_s
  long steps_before_ = 0;  // steps of the integrations before the last reset
  double dky_[4] = {0.0, 0.0, 0.0, 0.0};
};

// Ignition, burnout and separation of every stage, in time order; the segments end at the
// stack's discontinuities and at max_time_s.
void Generator::plan_events() {
  for (std::size_t i = 0; i < stages_.stages().size(); ++i) {
    const Stage& st = stages_.stages()[i];
    const std::string name = st.name.empty() ? "stage " + std::to_string(i + 1) : st.name;
    pending_.push_back({st.ignition_s, TrajectoryEvent::Kind::ignition, name});
    pending_.push_back({stages_.burnout_s(i), TrajectoryEvent::Kind::burnout, name});
    if (st.separation_s) pending_.push_back({*st.separation_s, TrajectoryEvent::Kind::separation, name});
  }
  std::stable_sort(pending_.begin(), pending_.end(), [](const PendingEvent& a, const PendingEvent& b) { return a.t < b.t; });
  for (std::size_t i = 0; i < stages_.stages().size(); ++i) last_burnout_ = std::max(last_burnout_, stages_.burnout_s(i));
  for (double b : stages_.discontinuities())
    if (b > 0 && b < spec_.max_time_s) seg_ends_.push_back(b);
  seg_ends_.push_back(spec_.max_time_s);
}

void Generator::record_events_at(double te, const double* ye) {
  while (next_event_ < pending_.size() && pending_[next_event_].t <= te) {
    TrajectoryEvent e{pending_[next_event_].kind, pending_[next_event_].stage, flight_.sample(te, ye, true)};
    out_.events.push_back(std::move(e));
    ++next_event_;
  }
}

void Generator::push_sample(const TrajectorySample& s) {
  if (!out_.samples.empty() && s.time_s <= out_.samples.back().time_s) out_.samples.back() = s;
  else out_.samples.push_back(s);
}

void Generator::restart(double t0, const double* y0) {
  steps_before_ += cv_.steps();
  cv_.reset(t0, y0);
}

Generator::Step Generator::stop(TrajectoryResult::Status status, std::string message) {
  out_.status = status;
  out_.message = std::move(message);
  return Step::done;
}

// Samples on the output grid inside the step just taken, [t, tr). A grid time within
// round-off below t (left by the step before, or by a restart at t) is taken at t, where the
// interpolant is valid.
void Generator::sample_grid(double tr) {
  const double eps = 1e-12 * (1.0 + std::fabs(tr));
  for (double tk = double(next_out_) * spec_.output_interval_s; tk < tr - eps;
       tk = double(++next_out_) * spec_.output_interval_s) {
    const double te = std::max(tk, t_);
    cv_.dky(te, 0, dky_);
    push_sample(flight_.sample(te, dky_, true));
  }
}

// A root at t_: rail exit (the right-hand side changes: restart), apogee, impact.
Generator::Step Generator::on_root() {
  int dir[3] = {0, 0, 0};
  cv_.root_info(dir);
  if (dir[0] != 0 && flight_.on_rail) {
    flight_.on_rail = false;
    out_.events.push_back({TrajectoryEvent::Kind::rail_exit, "", flight_.sample(t_, y_, true)});
    push_sample(out_.events.back().at);
    restart(t_, y_);  // gamma is free from here: the right-hand side changes
    return Step::more;
  }
  if (dir[1] < 0 && !flight_.after_apogee) {
    flight_.after_apogee = true;
    out_.events.push_back({TrajectoryEvent::Kind::apogee, "", flight_.sample(t_, y_, true)});
    push_sample(out_.events.back().at);
    return spec_.end == TrajectorySpec::End::apogee ? Step::done : Step::more;
  }
  if (dir[2] < 0 && flight_.after_apogee) {
    out_.events.push_back({TrajectoryEvent::Kind::impact, "", flight_.sample(t_, y_, true)});
    push_sample(out_.events.back().at);
    return Step::done;
  }
  return Step::more;
}

// One CVODE step (one-step mode) with its grid samples and root events.
Generator::Step Generator::step() {
  if (spec_.cancel && spec_.cancel->load(std::memory_order_relaxed))
    return stop(TrajectoryResult::Status::cancelled, "the generation was cancelled at t = " + std::to_string(t_) + " s");
  double tr = 0;
  const Cvode::Outcome o = cv_.advance(flight_.segment_end, true, &tr);
  if (o == Cvode::Outcome::failed)
    return stop(TrajectoryResult::Status::integrator_failed,
                "the integrator failed at t = " + std::to_string(t_) + " s: " + cv_.error());
  // One-step mode: CVODE's own step limit counts per call, so the flight's is kept here.
  if (steps_before_ + cv_.steps() > spec_.integrator.max_steps)
    return stop(TrajectoryResult::Status::integrator_failed,
                "the integration took more than max_steps = " + std::to_string(spec_.integrator.max_steps) +
                    " steps and stopped at t = " + std::to_string(tr) + " s");
  sample_grid(tr);
  t_ = tr;
  std::copy(cv_.y(), cv_.y() + 4, y_);
  if (o == Cvode::Outcome::root) return on_root();
  return tr >= flight_.segment_end ? Step::segment_end : Step::more;
}

// Segment end: a stage event (or max_time_s). True when the run ends there.
bool Generator::end_segment(std::size_t seg) {
  record_events_at(t_, y_);
  push_sample(flight_.sample(t_, y_, true));
  bool done = false;
  if (flight_.on_rail && y_[kV] <= 0 && t_ >= last_burnout_) {
    stop(TrajectoryResult::Status::no_liftoff,
         "the vehicle never left the rail: thrust did not exceed the weight component along the rail");
    done = true;
  }
  if (seg + 1 == seg_ends_.size() && !done) {
    stop(TrajectoryResult::Status::time_limit, "max_time_s reached before the end event");
    done = true;
  }
  return done;
}

TrajectoryResult Generator::run() {
  plan_events();
  y_[kGamma] = spec_.launch_elevation_rad;
  y_[kH] = spec_.launch_altitude_m;
  record_events_at(0.0, y_);
  push_sample(flight_.sample(0.0, y_, true));
  bool done = false;
  for (std::size_t seg = 0; seg < seg_ends_.size() && !done; ++seg) {
    flight_.segment_end = seg_ends_[seg];
    restart(t_, y_);
    Step s = Step::more;
    while (s == Step::more) s = step();
    if (s == Step::done) break;
    done = end_segment(seg);
  }
  if (out_.status == TrajectoryResult::Status::completed)
    out_.message = spec_.end == TrajectorySpec::End::apogee ? "integrated from launch to apogee"
                                                            : "integrated from launch to impact";
  std::stable_sort(out_.events.begin(), out_.events.end(),
                   [](const TrajectoryEvent& a, const TrajectoryEvent& b) { return a.at.time_s < b.at.time_s; });
  out_.steps = steps_before_ + cv_.steps();
  out_.mach_clamped = flight_.mach_clamped;
  out_.above_us76 = flight_.above_us76;
  return std::move(out_);
}

}  // namespace

TrajectoryResult generate_trajectory(const TrajectorySpec& spec, const Vehicle& vehicle) {
  if (auto issues = validate(spec, ""); !issues.empty())
    throw std::invalid_argument("generate_trajectory: " + issues.front().pointer + " " + issues.front().detail);
  return Generator(spec, vehicle).run();
}

Trajectory case_trajectory(const TrajectoryResult& r) {
  double t_exit = -1;
  for (const auto& e : r.events)
    if (e.kind == TrajectoryEvent::Kind::rail_exit) t_exit = e.at.time_s;
  Trajectory t;
  if (t_exit < 0) return t;
  for (const auto& s : r.samples) {
    if (s.time_s < t_exit || std::abs(s.velocity_m_s) < 0.1) continue;
    if (!t.time_s.empty() && s.time_s <= t.time_s.back()) continue;
    t.time_s.push_back(s.time_s);
    t.altitude_m.push_back(s.altitude_m);
    t.velocity_m_s.push_back(std::abs(s.velocity_m_s));  // the speed
  }
  return t;
}

namespace {
// Evaluation points for the stack tables: every sample time, and each discontinuity as
// (t, left limit) followed by (t + kJumpWidth_s, right limit).
struct Row {
  double eval_t;
  bool right;
};
std::map<double, Row> stack_grid(const StageModel& m, const TrajectoryResult& r) {
  std::map<double, Row> grid;
  grid[0.0] = {0.0, true};
  for (const auto& s : r.samples) grid[s.time_s] = {s.time_s, true};
  const double t_end = r.samples.empty() ? 0.0 : r.samples.back().time_s;
  for (double b : m.discontinuities()) {
    if (b <= 0 || b > t_end) continue;
    grid.erase(grid.upper_bound(b - kJumpWidth_s), grid.upper_bound(b + kJumpWidth_s));
    grid[b] = {b, false};
    grid[b + kJumpWidth_s] = {b, true};
  }
  return grid;
}
}  // namespace

MassProperties case_mass(const TrajectorySpec& spec, const TrajectoryResult& r) {
  const StageModel m(spec.stages);
  MassProperties out;
  for (const auto& [time, row] : stack_grid(m, r)) {
    const StageModel::Point p = m.at(row.eval_t, row.right);
    out.time_s.push_back(time);
    out.mass_kg.push_back(p.mass_kg);
    out.pitch_inertia_kg_m2.push_back(p.pitch_inertia_kg_m2);
    out.roll_inertia_kg_m2.push_back(p.roll_inertia_kg_m2);
    out.x_cg_m.push_back(p.x_cg_m);
  }
  return out;
}

Propulsion case_propulsion(const TrajectorySpec& spec, const TrajectoryResult& r) {
  const StageModel m(spec.stages);
  Propulsion out;
  out.nozzle_x_m = m.sustainer_nozzle_x_m();
  for (const auto& [time, row] : stack_grid(m, r)) {
    const StageModel::Point p = m.at(row.eval_t, row.right);
    out.time_s.push_back(time);
    out.thrust_n.push_back(p.thrust_n);
    out.mass_flow_kg_s.push_back(p.mass_flow_kg_s);
  }
  return out;
}

}  // namespace rollres::core
