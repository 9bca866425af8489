#include "core/motion.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <memory>
#include <stdexcept>

#include "core/format.hpp"
#include "core/linear_trim.hpp"
#include "core/motion_breakpoints.hpp"
#include "core/motion_tolerances.hpp"
#include "core/roots.hpp"
#include "core/units.hpp"

namespace rollres::core {

namespace {
const cplx kI(0.0, 1.0);

std::string num(double v) { return format_number(v, 6); }
}  // namespace

// ---- state ---------------------------------------------------------------------------

void MotionState::pack(double* y) const {
  y[0] = xi.real();
  y[1] = xi.imag();
  y[2] = w_c.real();
  y[3] = w_c.imag();
  y[4] = p;
  y[5] = phi;
  y[6] = attitude_nr.real();
  y[7] = attitude_nr.imag();
}

MotionState MotionState::unpack(const double* y) {
  MotionState s;
  s.xi = cplx(y[0], y[1]);
  s.w_c = cplx(y[2], y[3]);
  s.p = y[4];
  s.phi = y[5];
  s.attitude_nr = cplx(y[6], y[7]);
  return s;
}

// ---- model ---------------------------------------------------------------------------

MotionModel::MotionModel(const FlightModel& flight, const LoadModel& loads, bool hold_spin)
    : flight_(flight), loads_(loads), hold_spin_(hold_spin) {}

Loads MotionModel::loads(const FlightCondition& fc, const MotionState& s) const {
  Loads l = loads_.evaluate(fc, LoadState{s.xi, s.w_c, s.p});
  clamps_ |= fc.clamps | l.clamps;
  return l;
}

void MotionModel::derivatives(double t, const double* y, double* ydot) const {
  derivatives(t, y, ydot, std::polar(1.0, y[5]));
}

void MotionModel::derivatives(double t, const double* y, double* ydot, cplx roll_turn) const {
  const MotionState s = MotionState::unpack(y);
  if (t != last_.time_s) flight_.at(t, Limit::after, &cursor_, &last_);  // corrector iterations repeat the same t
  const FlightCondition& fc = last_;
  const Loads l = loads(fc, s);
  const double mV = fc.mass_kg * fc.velocity_m_s;
  const double k = fc.k();
  MotionState d;
  d.xi = s.w_c - kI * s.p * s.xi + l.force_n / mV - (l.axial_n / mV) * s.xi;
  d.w_c = kI * l.moment_nm / fc.pitch_inertia_kg_m2 - kI * (1.0 - k) * s.p * s.w_c;
  d.p = hold_spin_ ? 0.0 : l.roll.total() / fc.roll_inertia_kg_m2;
  d.phi = s.p;
  d.attitude_nr = (-kI * s.w_c) * roll_turn;  // (q + i r) e^{i phi}
  d.pack(ydot);
}

MotionState steady_resonant_state(const FlightCondition& fc, const Asymmetries& a, bool seed_p_res, double spin_sign,
                                  double pdot) {
  MotionState s;
  const LinearTrimTerms t = linear_trim_terms(fc, a);
  s.p = (spin_sign < 0 ? -1.0 : 1.0) * fc.p_res(seed_p_res);
  s.xi = linear_steady_trim(t, s.p, pdot);
  // d xi/dt = 0 with linear loads: w_c = (i p + a) xi - f.
  s.w_c = (kI * s.p + t.a) * s.xi - t.f;
  return s;
}

// ---- names ---------------------------------------------------------------------------

std::string event_names(unsigned events) {
  std::string out;
  for (const auto& [bit, name] : {std::pair<unsigned, const char*>{MotionSample::peak_alpha_t, "peak_alpha_t"},
                                  {MotionSample::resonance_crossing, "resonance_crossing"},
                                  {MotionSample::stop, "stop"}})
    if (events & bit) out += (out.empty() ? "" : "+") + std::string(name);
  return out;
}

const char* to_string(MotionStatus s) {
  switch (s) {
    case MotionStatus::completed: return "completed";
    case MotionStatus::alpha_limit_exceeded: return "alpha_limit_exceeded";
    case MotionStatus::integrator_failed: return "integrator_failed";
    case MotionStatus::cancelled: return "cancelled";
  }
  return "unknown";
}

// ---- options -------------------------------------------------------------------------

Issues validate(const MotionOptions& o, const FlightModel& flight, const std::string& pre) {
  Issues out;
  auto add = [&](const std::string& p, const std::string& d) { out.push_back({pre + p, d}); };
  const double tb = flight.t_begin(), te = flight.t_end();
  const double t0 = o.t_start_s.value_or(tb), t1 = o.t_end_s.value_or(te);
  check(out, pre + "/t_start_s", t0, TimeSpan{tb, te});
  if (!std::isfinite(t1) || t1 > te)
    add("/t_end_s", "is past the end of the trajectory (" + num(te) + " s): the trajectory is too short for the requested time; is " + num(t1));
  else if (!(t1 > t0))
    add("/t_end_s", "must be after t_start_s (" + num(t0) + " s); is " + num(t1));
  if (t1 - t0 > o.max_simulated_time_s)
    add("/t_end_s", "the simulated time " + num(t1 - t0) + " s exceeds the limit of " + num(o.max_simulated_time_s) + " s");
  if (check(out, pre + "/output_interval_s", o.output_interval_s, Bound::above(0).in("s")) && t1 > t0) {
    const double rows = std::floor((t1 - t0) / o.output_interval_s + 1e-9) + 1.0;
    if (rows > double(o.max_output_rows))
      add("/output_interval_s", "gives " + num(rows) + " output rows over the window; the limit is " +
                                    std::to_string(o.max_output_rows) + ": use a longer interval or a shorter window");
  }
  check(out, pre + "/alpha_t_limit_deg", units::rad_to_deg(o.alpha_t_limit_rad), Bound::above_to(0, 90).in("deg"));
  check(out, pre + "/lock_in_duration_s", o.lock_in_duration_s, Bound::above(0).in("s"));
  check(out, pre + "/lock_in_band", o.lock_in_band, Bound::above_to(0, 0.5));
  check(out, pre + "/accuracy", o.accuracy, Bound::closed(kMinAccuracy, kMaxAccuracy));
  MotionTolerances given;  // the ranges of what is given (the derived ones are in range)
  given.rtol = o.integrator.rtol.value_or(1e-8);
  std::fill(std::begin(given.atol), std::end(given.atol), o.integrator.atol.value_or(1e-10));
  given.atol_given = true;
  for (auto& i : check(integrator_options(o.integrator, given), pre + "/integrator")) out.push_back(std::move(i));
  const InitialState& s = o.initial;
  if (s.start == StartMode::given) {
    if (std::abs(cplx(s.beta_rad, s.alpha_rad)) >= o.alpha_t_limit_rad && o.alpha_t_limit_rad > 0)
      add("/initial/alpha_deg", "the initial alpha_T is at or above alpha_t_limit_deg");
  } else if (std::isfinite(t0) && t0 >= tb && t0 < te && !(flight.at(t0).omega_squared() > 0)) {
    add("/initial/start", "steady_resonant needs a statically stable vehicle at t_start (omega^2 > 0); it is not");
  }
  return out;
}

// ---- simulation ----------------------------------------------------------------------

namespace {

// An event's time within a step: the Illinois method (core/roots.hpp) on [a, b], f(a) = fa
// and f(b) = fb of opposite signs, to 1e-13 s + 1e-13 |t|.
template <class F>
double refine_root(F&& f, double a, double fa, double b, double fb) {
  return roots::illinois(f, a, fa, b, fb).x;
}

constexpr int kN = MotionState::kSize;
// A segment may use the non-rolling coordinates only when |p|/p_res lies this many band
// widths outside 1 at its start (Runner::prefer_nonrolling).
constexpr double kNonrollingBands = 3.0;

// The integrated coordinates of a segment (docs/physics.md §2, "Integration"): the body
// axes' packing, or (xi, w_c) seen from the non-rolling frame, xi_nr = xi e^{i phi} and
// w_nr = w_c e^{i phi}, the rest unchanged. In thin air the body-axis state turns at the
// roll rate p while the non-rolling one moves at the precession rate k p; under dynamic
// pressure the trim is steady in the body axes and turns at p in the non-rolling frame.
// |xi_nr| = |xi|, so alpha_T and its derivative read the same in both.

// y with (xi, w_c) multiplied by e (|e| = 1), into out.
void turn_xi_w(const double* y, cplx e, double* out) {
  const cplx xi = cplx(y[0], y[1]) * e, w = cplx(y[2], y[3]) * e;
  std::copy(y, y + kN, out);
  out[0] = xi.real();
  out[1] = xi.imag();
  out[2] = w.real();
  out[3] = w.imag();
}
cplx roll_turn(const double* y) { return std::polar(1.0, y[5]); }  // e^{i phi}
void to_nonrolling(const double* body, double* nr) { turn_xi_w(body, roll_turn(body), nr); }
void to_body(const double* nr, double* body) { turn_xi_w(nr, std::conj(roll_turn(nr)), body); }

// d/dt of the non-rolling coordinates from the body-axis derivatives at the same state,
// e = e^{i phi}: d xi_nr/dt = (d xi/dt + i p xi) e, and likewise w_nr.
void nonrolling_derivatives(const double* body, const double* body_dot, cplx e, double* nr_dot) {
  double turning[kN];
  std::copy(body_dot, body_dot + kN, turning);
  turning[0] -= body[4] * body[1];  // + Re(i p xi)
  turning[1] += body[4] * body[0];
  turning[2] -= body[4] * body[3];
  turning[3] += body[4] * body[2];
  turn_xi_w(turning, e, nr_dot);
}

class Runner {
 public:
  Runner(const Case& c, AeroModel model, const MotionOptions& o)
      : o_(o), flight_(c), loads_(c.vehicle, c.asymmetries, model), model_(flight_, loads_, o.hold_spin),
        asym_(c.asymmetries) {
    const Issues issues = validate(o, flight_);
    if (!issues.empty()) throw std::invalid_argument("motion options: " + issues.front().pointer + " " + issues.front().detail);
    t0_ = o.t_start_s.value_or(flight_.t_begin());
    t1_ = o.t_end_s.value_or(flight_.t_end());
    limit2_ = o.alpha_t_limit_rad * o.alpha_t_limit_rad;
    breaks_ = plan_breakpoints(c, flight_, t0_, t1_);
  }

  MotionResult run();

 private:
  MotionSample sample(double t, const double* y, unsigned events) const {
    MotionSample s;
    s.time_s = t;
    double body[kN];
    to_body_frame(y, body);
    s.state = MotionState::unpack(body);
    const FlightCondition fc = model_.condition(t);
    s.roll = model_.loads(fc, s.state).roll;
    s.alpha_t = std::abs(s.state.xi);
    s.omega = fc.omega();
    s.p_res = fc.p_res(o_.seed_p_res);
    s.p_over_p_res = s.p_res > 0 ? s.state.p / s.p_res : std::numeric_limits<double>::quiet_NaN();
    s.events = events;
    return s;
  }
  // |p| / p_res(t) - 1, NaN when there is no resonance at t.
  double resonance_offset(double t, double p) const {
    const FlightCondition* cached = model_.last_condition(t);
    const double pr = cached ? cached->p_res(o_.seed_p_res) : model_.condition(t).p_res(o_.seed_p_res);
    return pr > 0 ? std::fabs(p) / pr - 1.0 : std::numeric_limits<double>::quiet_NaN();
  }
  void to_body_frame(const double* y, double* body) const {
    if (nonrolling_) to_body(y, body);
    else std::copy(y, y + kN, body);
  }
  bool prefer_nonrolling(double t, const double* body) const;
  bool choose_frame(double t, double* y, double* y_prev);
  MotionState initial_state() const;
  void make_integrator_for(const MotionState& s0);
  void enter_segment(std::size_t i);
  bool start(MotionResult& r, const double* y);
  bool limit_within_step(double t_prev, double* t, double* y);
  void on_step(double t_prev, double t, const double* y);
  void on_peak_candidate(double t_prev, double t, double s2);
  void on_resonance(double t_prev, double t, double f);
  void emit_grid(double t_upto);
  void fail(MotionResult& r, double t_prev, const double* y_prev, bool too_many);
  bool beyond_budget(MotionResult& r, double t, const double* y);
  void finish(MotionResult& r, double t_stop, const double* y_stop);

  const MotionOptions& o_;
  FlightModel flight_;
  LoadModel loads_;
  MotionModel model_;
  Asymmetries asym_;
  double t0_ = 0, t1_ = 0, limit2_ = 0;
  std::vector<Breakpoint> breaks_;
  std::size_t next_break_ = 0;  // the breakpoint that ends the current segment
  long next_projection_ = 0;    // the step count of beyond_budget's next look
  // The right-hand side is evaluated within the current segment's open interval (lo, hi):
  // one-sided limits at its breakpoints.
  double lo_ = -std::numeric_limits<double>::infinity(), hi_ = std::numeric_limits<double>::infinity();
  MotionTolerances tol_;
  std::unique_ptr<OdeIntegrator> ode_;
  bool nonrolling_ = false;  // the current segment's integrated coordinates (see to_nonrolling)

  // Running state of the sweep over internal steps.
  std::vector<MotionSample> grid_, events_;
  std::size_t next_grid_ = 0;
  double s2_prev_ = 0, ds2_prev_ = 0, f_prev_ = 0;  // |xi|^2, d|xi|^2/dt, |p|/p_res - 1
  double peak_s2_ = -1;
  MotionSample peak_;
  LockInInput trace_;
  double yd_[kN] = {};
  double yt_[kN] = {};
};

MotionState Runner::initial_state() const {
  const InitialState& in = o_.initial;
  MotionState s;
  if (in.start == StartMode::steady_resonant) {
    // The spin's direction is that of p_ss; a released spin follows p_res(t) (docs/physics.md §4).
    const FlightCondition fc = flight_.at(t0_);
    const double p_ss = fc.p_ss(loads_.fins().cant_rad), sigma = std::isfinite(p_ss) && p_ss < 0 ? -1.0 : 1.0;
    const double h = 0.01, t1 = std::min(t0_ + h, flight_.t_end());
    const double pdot =
        o_.hold_spin || !(t1 > t0_) ? 0.0 : sigma * (flight_.at(t1).p_res(o_.seed_p_res) - fc.p_res(o_.seed_p_res)) / (t1 - t0_);
    s = steady_resonant_state(fc, asym_, o_.seed_p_res, sigma, pdot);
  } else {
    s.xi = cplx(in.beta_rad, in.alpha_rad);
    s.w_c = cplx(-in.r_rad_s, in.q_rad_s);
    s.p = in.p_rad_s;
  }
  s.phi = in.phi_rad;
  return s;
}

void Runner::make_integrator_for(const MotionState& s0) {
  const double peak = quasi_steady_trim_peak(flight_, t0_, t1_, asym_, loads_.fins().cant_rad, s0, o_.hold_spin);
  tol_ = derive_tolerances(o_.accuracy, o_.integrator, flight_.at(t0_), asym_, s0, peak);
  ode_ = make_integrator(
      kN,
      [this](double t, const double* y, double* yd) {
        if (!nonrolling_) return model_.derivatives(std::clamp(t, lo_, hi_), y, yd);
        const cplx e = roll_turn(y);
        double body[kN], body_dot[kN];
        turn_xi_w(y, std::conj(e), body);
        model_.derivatives(std::clamp(t, lo_, hi_), body, body_dot, e);
        nonrolling_derivatives(body, body_dot, e, yd);
      },
      integrator_options(o_.integrator, tol_));
}

// Whether the non-rolling coordinates move slower than the body's at (t, body): the rate of
// (xi, w_c) in each, weighed as the error test weighs it (rtol |y| + atol), the current
// frame kept unless the other is twice as slow (a change restarts the integrator).
bool Runner::prefer_nonrolling(double t, const double* body) const {
  // Near resonance the body axes' shorter steps keep the band's short visits in the trace.
  const double offset = resonance_offset(std::clamp(t, lo_, hi_), body[4]);
  if (!(std::fabs(offset) > kNonrollingBands * o_.lock_in_band)) return false;
  double body_dot[kN], nr_dot[kN];
  model_.derivatives(std::clamp(t, lo_, hi_), body, body_dot);
  nonrolling_derivatives(body, body_dot, roll_turn(body), nr_dot);
  auto rate = [&](const double* d) {
    double sum = 0;
    for (int i = 0; i < 4; i += 2) {
      const double w = tol_.rtol * std::hypot(body[i], body[i + 1]) + tol_.atol[i];
      sum += std::hypot(d[i], d[i + 1]) / w;
    }
    return sum;
  };
  const double b = rate(body_dot), n = rate(nr_dot);
  return nonrolling_ ? !(b < 0.5 * n) : n < 0.5 * b;
}

// The frame of the segment starting at t; converts y and y_prev if it changes. Returns
// whether it changed.
bool Runner::choose_frame(double t, double* y, double* y_prev) {
  double body[kN], body_prev[kN];
  to_body_frame(y, body);
  const bool nr = o_.integrator.nonrolling_segments && loads_.smooth_in_angle() && prefer_nonrolling(t, body);
  if (nr == nonrolling_) return false;
  to_body_frame(y_prev, body_prev);
  nonrolling_ = nr;
  if (nr) to_nonrolling(body, y), to_nonrolling(body_prev, y_prev);
  else std::copy(body, body + kN, y), std::copy(body_prev, body_prev + kN, y_prev);
  return true;
}

// Segment i runs from breakpoint i - 1 (or t0) to breakpoint i (or t1).
void Runner::enter_segment(std::size_t i) {
  const double inf = std::numeric_limits<double>::infinity();
  lo_ = i == 0 ? -inf : std::nextafter(breaks_[i - 1].t, inf);
  hi_ = i < breaks_.size() ? std::nextafter(breaks_[i].t, -inf) : inf;
  next_break_ = i;
}

void Runner::emit_grid(double t_upto) {
  const double eps = 1e-12 * (1.0 + std::fabs(t_upto));
  for (;; ++next_grid_) {
    const double tg = t0_ + double(next_grid_) * o_.output_interval_s;
    if (tg > t_upto + eps || tg > t1_ + eps) break;
    ode_->dky(std::min(tg, t_upto), 0, yt_);
    grid_.push_back(sample(tg, yt_, MotionSample::none));
    grid_.back().on_grid = true;
  }
}

// Whether alpha_T reached its limit within the last step (|xi|^2 - limit^2 through 0
// between the step's ends); if so, t and y become the refined crossing.
bool Runner::limit_within_step(double t_prev, double* t, double* y) {
  const double g = std::norm(cplx(y[0], y[1])) - limit2_;
  if (g < 0) return false;
  auto excess = [&](double tt) {
    ode_->dky(tt, 0, yt_);
    return std::norm(cplx(yt_[0], yt_[1])) - limit2_;
  };
  const double tc = g == 0 ? *t : refine_root(excess, t_prev, s2_prev_ - limit2_, *t, g);
  ode_->dky(tc, 0, y);
  *t = tc;
  return true;
}

// A local maximum of |xi|^2 within [t_prev, t] (d|xi|^2/dt from + to -), refined on the
// step's dense output if it can beat the running peak.
void Runner::on_peak_candidate(double t_prev, double t, double s2) {
  const double bound = std::max(s2_prev_, s2) + (t - t_prev) * std::max(std::fabs(ds2_prev_), std::fabs(yd_[0]));
  if (!(bound > peak_s2_)) return;
  auto dnorm = [&](double tt) {
    ode_->dky(tt, 0, yt_);
    ode_->dky(tt, 1, yd_);
    return 2.0 * std::real(std::conj(cplx(yt_[0], yt_[1])) * cplx(yd_[0], yd_[1]));
  };
  // On the step's own interpolant: a root of d|xi|^2/dt if it brackets one, else the
  // larger end (the maximum then lies within the tolerance of that end).
  const double fa = dnorm(t_prev), fb = dnorm(t);
  const double tm = fa >= 0 && fb <= 0 ? (fb == 0 ? t : fa == 0 ? t_prev : refine_root(dnorm, t_prev, fa, t, fb))
                                       : (s2_prev_ > s2 ? t_prev : t);
  ode_->dky(tm, 0, yt_);
  const double sm = std::norm(cplx(yt_[0], yt_[1]));
  if (sm > peak_s2_) {
    peak_s2_ = sm;
    peak_ = sample(tm, yt_, MotionSample::peak_alpha_t);
  }
}

// |p|/p_res through 1 (a crossing event) and through the band edges 1 +- band (refined
// points of the ratio trace, so that the time near resonance is exact to the tolerance).
void Runner::on_resonance(double t_prev, double t, double f) {
  struct Hit {
    double t;
    double level;
  };
  Hit hits[3];
  int n_hits = 0;
  for (const double level : {0.0, -o_.lock_in_band, o_.lock_in_band}) {
    const double a = f_prev_ - level, b = f - level;
    if (a == 0.0 || (a < 0) == (b < 0)) continue;
    auto offset = [&](double tt) {
      ode_->dky(tt, 0, yt_);
      return resonance_offset(tt, yt_[4]) - level;
    };
    const double tc = b == 0 ? t : refine_root(offset, t_prev, a, t, b);
    hits[n_hits++] = {tc, level};
    if (level == 0.0) {
      ode_->dky(tc, 0, yt_);
      events_.push_back(sample(tc, yt_, MotionSample::resonance_crossing));
      trace_.crossings_s.push_back(tc);
    }
  }
  for (int i = 1; i < n_hits; ++i)  // at most three: insertion sort by time
    for (int j = i; j > 0 && hits[j].t < hits[j - 1].t; --j) std::swap(hits[j], hits[j - 1]);
  for (int i = 0; i < n_hits; ++i)
    if (hits[i].level != 0.0 && hits[i].t < t) {
      trace_.time_s.push_back(hits[i].t);
      trace_.ratio.push_back(1.0 + hits[i].level);
    }
}

// Events within the last internal step [t_prev, t], y the state at t.
void Runner::on_step(double t_prev, double t, const double* y) {
  ode_->dky(t, 1, yd_);
  const cplx xi(y[0], y[1]), dxi(yd_[0], yd_[1]);
  const double s2 = std::norm(xi);
  const double ds2 = 2.0 * std::real(std::conj(xi) * dxi);
  if (ds2_prev_ > 0 && ds2 <= 0) {
    yd_[0] = ds2;  // on_peak_candidate's bound reads it before refining
    on_peak_candidate(t_prev, t, s2);
  }
  s2_prev_ = s2;
  ds2_prev_ = ds2;
  const double f = resonance_offset(t, y[4]);
  if (std::isfinite(f) && std::isfinite(f_prev_)) on_resonance(t_prev, t, f);
  f_prev_ = f;
  trace_.time_s.push_back(t);
  trace_.ratio.push_back(f + 1.0);
}

void Runner::finish(MotionResult& r, double t_stop, const double* y_stop) {
  r.t_start_s = t0_;
  r.t_stop_s = t_stop;
  r.t_end_s = t1_;
  r.steps = ode_->steps();
  r.rhs_evaluations = ode_->rhs_evaluations();
  r.tolerances = tol_;
  r.segments = int(next_break_) + 1;
  MotionSample stop = sample(t_stop, y_stop, MotionSample::stop);
  if (stop.alpha_t * stop.alpha_t > peak_s2_) {
    peak_s2_ = stop.alpha_t * stop.alpha_t;
    peak_ = stop;
    peak_.events = MotionSample::peak_alpha_t;
    peak_.on_grid = false;
  }
  r.peak_alpha_t = std::sqrt(peak_s2_);
  r.peak_alpha_t_time_s = peak_.time_s;
  events_.push_back(peak_);
  events_.push_back(stop);
  // Merge the events into the grid: an event at a row's time marks that row.
  std::vector<MotionSample>& out = r.samples;
  out = std::move(grid_);
  for (const MotionSample& e : events_) {
    auto it = std::lower_bound(out.begin(), out.end(), e.time_s,
                               [](const MotionSample& s, double t) { return s.time_s < t; });
    const double tol = 1e-9 * (1.0 + std::fabs(e.time_s));
    auto near = [&](std::vector<MotionSample>::iterator i) {
      return i != out.end() && std::fabs(i->time_s - e.time_s) <= tol;
    };
    if (near(it)) it->events |= e.events;
    else if (it != out.begin() && near(it - 1)) (it - 1)->events |= e.events;
    else out.insert(it, e);
  }
  trace_.band = o_.lock_in_band;
  trace_.lock_in_duration_s = o_.lock_in_duration_s;
  trace_.reached_window_end = r.status == MotionStatus::completed;
  trace_.limit_exceeded = r.status == MotionStatus::alpha_limit_exceeded;
  if (!o_.hold_spin)
    trace_.steady_ratio_at = [this](double t) { return steady_spin_ratio(flight_.at(t), loads_.fins().cant_rad, o_.seed_p_res); };
  r.lock_in = diagnose_lock_in(trace_);
  r.clamps = model_.clamps();
}

// The start's row and the running state; false when the start is already at the limit.
bool Runner::start(MotionResult& r, const double* y) {
  grid_.push_back(sample(t0_, y, MotionSample::none));
  grid_.back().on_grid = true;
  next_grid_ = 1;
  s2_prev_ = peak_s2_ = std::norm(cplx(y[0], y[1]));
  peak_ = grid_.front();
  peak_.events = MotionSample::peak_alpha_t;
  peak_.on_grid = false;
  ds2_prev_ = 0;  // a maximum at the start is the start itself
  f_prev_ = resonance_offset(t0_, y[4]);
  if (std::fabs(f_prev_) < 1e-9) f_prev_ = 0.0;  // a start at resonance is not a crossing
  trace_.time_s.push_back(t0_);
  trace_.ratio.push_back(f_prev_ + 1.0);
  if (std::norm(cplx(y[0], y[1])) < limit2_) return true;
  r.status = MotionStatus::alpha_limit_exceeded;
  r.message = "alpha_T at the start is already at the limit.";
  finish(r, t0_, y);
  return false;
}

void Runner::fail(MotionResult& r, double t_prev, const double* y_prev, bool too_many) {
  r.status = MotionStatus::integrator_failed;
  r.message = "The integrator stopped at t = " + num(t_prev) + " s: " +
              (too_many ? "it took max_steps = " + std::to_string(o_.integrator.max_steps) +
                              " steps without reaching the end of the window (raise max_steps, or ask for less accuracy)."
                        : ode_->error());
  finish(r, t_prev, y_prev);
}

// The step budget's early stop. A step size that collapses (stiff roll damping, a pitch
// frequency far beyond any flight's) would spend all of max_steps before failing. Looking at
// 1%, 2%, 4%, ... of max_steps, the run stops as soon as the pace so far would need more
// than kBudgetMargin times max_steps for the whole window; the margin leaves room for steps
// that grow later (the pace of a run is not uniform), so a run this stops would have failed
// at max_steps.
bool Runner::beyond_budget(MotionResult& r, double t, const double* y) {
  constexpr double kBudgetMargin = 10.0;
  const long steps = ode_->steps(), max_steps = o_.integrator.max_steps;
  if (next_projection_ == 0) next_projection_ = std::max(1000L, max_steps / 100);
  if (steps < next_projection_) return false;
  next_projection_ = 2 * steps;
  const double covered = (t - t0_) / (t1_ - t0_);
  const double needed = covered > 0 ? static_cast<double>(steps) / covered : std::numeric_limits<double>::infinity();
  if (needed <= kBudgetMargin * static_cast<double>(max_steps)) return false;
  r.status = MotionStatus::integrator_failed;
  r.message = "The integrator stopped at t = " + num(t) + " s: " + std::to_string(steps) + " steps covered " +
              num(100.0 * covered) + "% of the window, a pace that needs about " + num(needed) +
              " steps for all of it, over " + num(kBudgetMargin) + " times max_steps = " + std::to_string(max_steps) +
              " (the step size collapsed: the motion is stiff or very fast; check the magnitudes of the inputs, "
              "or use integrator.method bdf for stiff roll damping).";
  finish(r, t, y);
  return true;
}

MotionResult Runner::run() {
  MotionResult r;
  double y[kN], y_prev[kN];
  const MotionState s0 = initial_state();
  s0.pack(y);
  std::copy(y, y + kN, y_prev);
  make_integrator_for(s0);
  enter_segment(0);
  choose_frame(t0_, y, y_prev);
  ode_->reset(t0_, y);
  if (!start(r, y)) return r;

  double t_prev = t0_, t = t0_;
  for (;;) {
    // One internal step at a time, never past the segment's end; max_steps is enforced
    // here over the whole run.
    const bool too_many = ode_->steps() >= o_.integrator.max_steps;
    const double t_out = next_break_ < breaks_.size() ? breaks_[next_break_].t : t1_;
    if (too_many || ode_->advance(t_out, true, &t) == OdeIntegrator::Outcome::failed) {
      fail(r, t_prev, y_prev, too_many);
      return r;
    }
    std::copy(ode_->y(), ode_->y() + kN, y);
    const bool limit = limit_within_step(t_prev, &t, y);
    emit_grid(t);
    on_step(t_prev, t, y);
    std::copy(y, y + kN, y_prev);
    t_prev = t;
    if (limit) {
      r.status = MotionStatus::alpha_limit_exceeded;
      r.message = "alpha_T reached the limit of " + num(units::rad_to_deg(o_.alpha_t_limit_rad)) + " deg at t = " +
                  num(t) + " s, which stopped the run.";
      break;
    }
    if (o_.cancel && o_.cancel->load(std::memory_order_relaxed)) {
      r.status = MotionStatus::cancelled;
      r.message = "The run was cancelled at t = " + num(t) + " s; the result so far is kept.";
      break;
    }
    if (beyond_budget(r, t, y_prev)) return r;
    if (t >= t1_) {
      r.status = MotionStatus::completed;
      r.message = "The run reached the end of the window at t = " + num(t) + " s" +
                  (t1_ >= flight_.t_end() ? " (the end of the trajectory table)." : ".");
      break;
    }
    if (t >= t_out) {  // a breakpoint: the next segment, on the far side of it
      const bool jump = breaks_[next_break_].discontinuous;
      enter_segment(next_break_ + 1);
      const bool frame_changed = choose_frame(t, y, y_prev);
      ode_->breakpoint(t, y, jump || frame_changed);
    }
  }
  finish(r, t, y_prev);
  return r;
}

}  // namespace

MotionResult simulate_motion(const Case& c, AeroModel model, const MotionOptions& options) {
  Runner runner(c, model, options);
  return runner.run();
}

}  // namespace rollres::core
