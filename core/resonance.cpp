#include "core/resonance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/linear_trim.hpp"

namespace rollres::core {

const char* to_string(PointStatus s) {
  switch (s) {
    case PointStatus::ok: return "ok";
    case PointStatus::no_aerodynamics: return "no_aerodynamics";
    case PointStatus::statically_unstable: return "statically_unstable";
    case PointStatus::not_converged: return "not_converged";
  }
  return "unknown";
}

ResonanceModel::ResonanceModel(const Case& c, AeroModel model)
    : flight_(c), loads_(c.vehicle, c.asymmetries, model), cant_(c.vehicle.fins.cant_rad) {}

double ResonanceModel::spin_sign(const FlightCondition& fc) const {
  const double p = fc.p_ss(cant_);
  return (std::isfinite(p) && p < 0) ? -1.0 : 1.0;
}

void ResonanceModel::spin_at(double t, const ResonanceOptions& o, double& p, double& pdot) const {
  auto value = [&](double tt) {
    const FlightCondition fc = flight_.at(tt);
    if (o.spin == SpinSchedule::steady_roll) return fc.p_ss(cant_);
    return spin_sign(fc) * fc.p_res(o.seed_p_res);
  };
  // Central difference along the trajectory, one-sided at its ends.
  const double h = o.derivative_step_s;
  const double ta = std::max(t - h, flight_.t_begin()), tb = std::min(t + h, flight_.t_end());
  p = value(t);
  pdot = tb > ta ? (value(tb) - value(ta)) / (tb - ta) : 0.0;
}

namespace {

cplx static_trim_or_zero_spin(const FlightCondition& fc, const Asymmetries& a) {
  if (a.c_m0 != 0.0) return static_trim(fc, a);
  return linear_steady_trim(fc, a, 0.0, 0.0);  // other asymmetries only: the trim without spin
}

void finish(ResonancePoint& r) {
  r.alpha_st = std::abs(r.xi_st);
  if (r.alpha_st > 0) {
    r.phase = std::arg(r.xi_ss / r.xi_st);
    r.amplification = std::abs(r.xi_ss) / r.alpha_st;
  } else {
    r.phase = std::numeric_limits<double>::quiet_NaN();
    r.amplification = std::numeric_limits<double>::quiet_NaN();
  }
}

ContinuationOptions sweep(const ResonanceOptions& o, const FlightCondition& fc, const Asymmetries& a, double p_end) {
  ContinuationOptions c = o.continuation;
  c.p_start = 0.0;
  c.p_end = p_end;
  c.newton = o.newton;
  if (c.amplitude_scale_rad <= 0) {
    // The linear peak estimate |xi_ss(p_res)| sets the scale of alpha_T on the curve.
    const double est = std::abs(linear_steady_trim(fc, a, fc.p_res(), 0.0));
    c.amplitude_scale_rad = est > 0 ? est : 0.0;
  }
  return c;
}

}  // namespace

namespace {

// The flight condition's figures and the checks before any trim: false when there is none
// (r.status says why).
bool condition_allows_trim(const ResonanceModel& m, const FlightCondition& fc, const ResonanceOptions& o,
                           ResonancePoint& r) {
  r.clamps = fc.clamps;
  r.omega = fc.omega();
  r.p_res = fc.p_res(o.seed_p_res);
  r.p_ss = fc.p_ss(m.cant_rad());
  r.p_ratio = r.p_res > 0 ? std::fabs(r.p_ss) / r.p_res : std::numeric_limits<double>::quiet_NaN();
  if (!(fc.qbar_pa > 0) || !(fc.velocity_m_s > 0)) {
    r.status = PointStatus::no_aerodynamics;
    r.message = "no dynamic pressure at this time: no aerodynamic trim";
    return false;
  }
  if (!(fc.omega_squared() > 0)) {
    r.status = PointStatus::statically_unstable;
    r.message = "statically unstable at this time (C_ma about the c.g. is not negative): no resonance";
    return false;
  }
  m.spin_at(r.time_s, o, r.p, r.pdot);
  if (!std::isfinite(r.p)) {
    r.status = PointStatus::no_aerodynamics;
    r.message = "the steady roll rate is undefined without roll damping (C_lp = 0)";
    return false;
  }
  return true;
}

// The curve from p = 0 did not reach the end of the sweep (it turned back, or a step failed):
// trace from the end of the sweep back towards p = 0 as well, so that a branch not connected
// to p = 0 is found too; its folds, new roots and a higher peak join r's.
void trace_back_from_the_end(const SteadyEquations& eq, const FlightCondition& fc, const Asymmetries& as,
                             const ContinuationOptions& up, double p_end, const ResonanceOptions& o, ResonancePoint& r) {
  ContinuationOptions down = up;
  down.p_start = p_end;
  down.p_end = 0.0;
  const cplx xi_end = linear_steady_trim(fc, as, p_end, r.pdot);
  const ResponseCurve back = trace_response_curve(eq, r.pdot, {xi_end, eq.transverse_rate_for(xi_end, p_end)}, down);
  r.clamps |= back.clamps;
  for (const Fold& f : back.folds) r.folds.push_back(f);
  for (const SteadyRoot& x : roots_at(eq, back, r.p, r.pdot, o.newton)) {
    const bool dup = std::any_of(r.roots.begin(), r.roots.end(), [&](const SteadyRoot& q) {
      return std::abs(q.state.xi - x.state.xi) <= 1e-7 * std::max(std::abs(x.state.xi), 1e-12);
    });
    if (!dup) r.roots.push_back({x.state, -1 - x.branch});  // negative: traced from the end
  }
  if (back.has_peak && (!r.has_peak || std::abs(back.peak_state.xi) > std::abs(r.peak_xi))) {
    r.has_peak = true;
    r.peak_p = back.peak_p;
    r.peak_xi = back.peak_state.xi;
  }
}

// Nonlinear, exact: Newton on the steady equations continued in p from p = 0 (and back from
// the end of the sweep when needed); every root at the held spin. False when there is none.
bool exact_trim(const ResonanceModel& m, const FlightCondition& fc, const ResonanceOptions& o, double sigma,
                ResonancePoint& r) {
  const Asymmetries& as = m.loads().asymmetries();
  const SteadyEquations eq(m.loads(), fc);
  const double p_end = sigma * o.sweep_end_ratio * std::max(std::fabs(r.p), r.p_res);
  const cplx xi0 = linear_steady_trim(fc, as, 0.0, r.pdot);
  const SteadyPoint guess{xi0, eq.transverse_rate_for(xi0, 0.0)};
  const ContinuationOptions up = sweep(o, fc, as, p_end);
  const ResponseCurve curve = trace_response_curve(eq, r.pdot, guess, up);
  r.clamps |= curve.clamps;
  r.curve_status = curve.status;
  r.folds = curve.folds;
  r.has_peak = curve.has_peak;
  r.peak_p = curve.peak_p;
  r.peak_xi = curve.peak_state.xi;
  r.roots = roots_at(eq, curve, r.p, r.pdot, o.newton);
  const bool reached_end = curve.status == CurveStatus::complete && !curve.points.empty() &&
                           (curve.points.back().p - p_end) * sigma >= 0;
  if (!reached_end) trace_back_from_the_end(eq, fc, as, up, p_end, o, r);
  if (r.roots.empty()) {
    r.status = PointStatus::not_converged;
    r.message = "no steady trim found at this spin: " + curve.message;
    return false;
  }
  r.xi_ss = r.roots.front().state.xi;
  r.message = r.roots.size() > 1 ? "several steady trims at this spin (a fold of the response curve)"
                                 : "Newton on the steady equations, continued in p";
  return true;
}

}  // namespace

ResonancePoint resonance_at(const ResonanceModel& m, double t, const ResonanceOptions& o) {
  ResonancePoint r;
  r.time_s = t;
  const FlightCondition fc = m.flight().at(t);
  if (!condition_allows_trim(m, fc, o, r)) return r;
  const Asymmetries& as = m.loads().asymmetries();
  r.xi_st = static_trim_or_zero_spin(fc, as);
  const double sigma = m.spin_sign(fc);

  if (m.loads().model() == AeroModel::linear) {
    r.xi_ss = linear_steady_trim(fc, as, r.p, r.pdot);
    r.message = "closed-form linear steady trim";
    finish(r);
    return r;
  }

  r.nonlinear = true;
  if (o.seed_method) {
    r.has_seed = true;
    r.seed = seed_resonance(m.loads(), fc, r.pdot, sigma, o.seed);
    r.clamps |= r.seed.clamps;
  }
  if (o.exact) {
    if (!exact_trim(m, fc, o, sigma, r)) return r;
  } else if (r.has_seed) {
    if (r.seed.status != SeedStatus::ok) {
      r.status = PointStatus::not_converged;
      r.message = r.seed.message;
      return r;
    }
    r.xi_ss = r.seed.xi;
    r.message = "the seed's p1/p2 point B";
  }
  finish(r);
  return r;
}

ResponseCurveAt response_curve_at(const ResonanceModel& m, double t, double p_end_ratio, const ResonanceOptions& o) {
  ResponseCurveAt out;
  out.time_s = t;
  const FlightCondition fc = m.flight().at(t);
  out.omega = fc.omega();
  out.p_res = fc.p_res(o.seed_p_res);
  if (!(fc.qbar_pa > 0) || !(fc.velocity_m_s > 0) || !(fc.omega_squared() > 0)) {
    out.status = fc.qbar_pa > 0 ? PointStatus::statically_unstable : PointStatus::no_aerodynamics;
    out.message = "no aerodynamic resonance at this time";
    return out;
  }
  const Asymmetries& as = m.loads().asymmetries();
  out.xi_st = static_trim_or_zero_spin(fc, as);
  double p = 0, pdot = 0;
  m.spin_at(t, o, p, pdot);
  out.p_end = m.spin_sign(fc) * p_end_ratio * out.p_res;
  const SteadyEquations eq(m.loads(), fc);
  const cplx xi0 = linear_steady_trim(fc, as, 0.0, pdot);
  out.curve = trace_response_curve(eq, pdot, {xi0, eq.transverse_rate_for(xi0, 0.0)}, sweep(o, fc, as, out.p_end));
  if (out.curve.status != CurveStatus::complete) {
    out.status = PointStatus::not_converged;
    out.message = out.curve.message;
  }
  return out;
}

}  // namespace rollres::core
