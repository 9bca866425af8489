#include "core/motion_tolerances.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/linear_trim.hpp"

namespace rollres::core {

double tolerance_factor(IntegratorOptions::Method m, IntegratorOptions::ErkTable t) {
  using M = IntegratorOptions::Method;
  using T = IntegratorOptions::ErkTable;
  switch (m) {
    case M::adams: return 1e-3;
    case M::bdf: return 1.5e-4;
    case M::erk:
      switch (t) {
        case T::dormand_prince_5: return 3e-3;
        case T::verner_6: return 4e-6;
        case T::fehlberg_8: return 5e-4;
      }
  }
  return 1;
}

double alpha_t_scale(const FlightCondition& fc0, const Asymmetries& a, const MotionState& s0) {
  double scale = std::max(kAlphaTScaleFloorRad, std::abs(s0.xi));
  const double trim = std::abs(linear_steady_trim(fc0, a, s0.p));
  if (std::isfinite(trim)) scale = std::max(scale, trim);
  const double omega = fc0.omega();
  if (omega > 0) scale = std::max(scale, std::abs(s0.w_c) / omega);
  return scale;
}

double quasi_steady_trim_peak(const FlightModel& flight, double t0, double t1, const Asymmetries& a, double cant_rad,
                              const MotionState& s0, bool hold_spin) {
  std::vector<double> ts;
  std::vector<FlightCondition> fcs;
  FlightModel::Cursor cursor;
  for (const double t : flight.trajectory_times())
    if (t >= t0 && t <= t1) ts.push_back(t), fcs.push_back(flight.at(t, Limit::after, &cursor));
  std::vector<double> ps(ts.size());
  for (std::size_t i = 0; i < ts.size(); ++i) {
    const double p = hold_spin ? s0.p : fcs[i].p_ss(cant_rad);
    ps[i] = std::isfinite(p) ? p : s0.p;
  }
  double peak = 0;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    const std::size_t lo = i > 0 ? i - 1 : i, hi = i + 1 < ts.size() ? i + 1 : i;
    const double pdot = hi > lo ? (ps[hi] - ps[lo]) / (ts[hi] - ts[lo]) : 0.0;
    const double trim = std::abs(linear_steady_trim(fcs[i], a, ps[i], pdot));
    if (std::isfinite(trim)) peak = std::max(peak, trim);
  }
  return peak;
}

MotionTolerances derive_tolerances(double accuracy, const MotionIntegratorOptions& o, const FlightCondition& fc0,
                                   const Asymmetries& a, const MotionState& s0, double quasi_steady_peak_rad) {
  MotionTolerances t;
  t.accuracy = accuracy;
  const double start = alpha_t_scale(fc0, a, s0);
  t.alpha_t_scale_rad = std::max(start, quasi_steady_peak_rad);
  t.alpha_t_scale_from = quasi_steady_peak_rad > start ? "quasi_steady_peak" : "start";
  t.rate_scale_rad_s = fc0.omega() > 0 ? fc0.omega() : 1.0;
  const double c = tolerance_factor(o.method, o.erk_table);
  t.rtol_given = o.rtol.has_value();
  t.atol_given = o.atol.has_value();
  t.rtol = o.rtol ? *o.rtol : kDerivedRtol;
  const double alpha = t.alpha_t_scale_rad, w = t.rate_scale_rad_s;
  const double scale[MotionState::kSize] = {alpha, alpha, alpha * w, alpha * w, 1.0, 1.0, alpha, alpha};
  for (int i = 0; i < MotionState::kSize; ++i)
    t.atol[i] = o.atol ? *o.atol : std::clamp(c * accuracy * scale[i], 1e-300, 1.0);
  return t;
}

IntegratorOptions integrator_options(const MotionIntegratorOptions& o, const MotionTolerances& t) {
  IntegratorOptions g;
  g.method = o.method;
  g.erk_table = o.erk_table;
  g.rtol = t.rtol;
  g.atol = t.atol[0];
  if (!t.atol_given) g.atol_components.assign(t.atol, t.atol + MotionState::kSize);
  g.min_step_s = o.min_step_s;
  g.max_step_s = o.max_step_s;
  g.max_steps = o.max_steps;
  g.max_order = o.max_order;
  g.short_vector_kernels = o.short_vector_kernels;
  return g;
}

}  // namespace rollres::core
