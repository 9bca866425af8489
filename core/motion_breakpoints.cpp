#include "core/motion_breakpoints.hpp"

#include <algorithm>
#include <cmath>

#include "core/atmosphere.hpp"
#include "core/roots.hpp"

namespace rollres::core {

namespace {

// The times strictly inside (t0, t1) where the linear interpolant (ts, zs) crosses one of
// the levels: exact on each segment (a level reached at a table point is that point, a
// breakpoint already).
void linear_crossings(const std::vector<double>& ts, const std::vector<double>& zs, const std::vector<double>& levels,
                      double t0, double t1, std::vector<double>* out) {
  for (std::size_t i = 0; i + 1 < ts.size() && i + 1 < zs.size(); ++i) {
    if (!(ts[i + 1] > t0) || !(ts[i] < t1)) continue;
    for (const double z : levels) {
      const double a = zs[i] - z, b = zs[i + 1] - z;
      if (a == 0.0 || b == 0.0 || (a < 0) == (b < 0)) continue;
      const double t = ts[i] + (ts[i + 1] - ts[i]) * a / (a - b);
      if (t > t0 && t < t1) out->push_back(t);
    }
  }
}

// The times where Mach crosses one of the levels, on the pieces between consecutive knots
// (sorted), on each of which Mach is smooth: a sign change at a piece's ends, refined.
void mach_crossings(const FlightModel& flight, const std::vector<double>& knots, const std::vector<double>& levels,
                    std::vector<double>* out) {
  if (knots.size() < 2 || levels.empty()) return;
  std::vector<double> mach(knots.size());
  FlightModel::Cursor cursor;  // the knots are sorted, and each root lies between two
  auto mach_at = [&](double t) { return flight.at(t, Limit::after, &cursor).mach; };
  for (std::size_t i = 0; i < knots.size(); ++i) mach[i] = mach_at(knots[i]);
  for (std::size_t i = 0; i + 1 < knots.size(); ++i)
    for (const double m : levels) {
      const double a = mach[i] - m, b = mach[i + 1] - m;
      if (!std::isfinite(a) || !std::isfinite(b) || a == 0.0 || b == 0.0 || (a < 0) == (b < 0)) continue;
      auto offset = [&](double t) { return mach_at(t) - m; };
      const double t = roots::illinois(offset, knots[i], a, knots[i + 1], b).x;
      if (t > knots[i] && t < knots[i + 1]) out->push_back(t);
    }
}

// The Mach points of every coefficient table in the case: the linear aero's and those of
// the nonlinear tables present.
std::vector<double> mach_points(const Vehicle& v) {
  std::vector<double> m = v.aero.mach;
  const NonlinearAero& nl = v.nonlinear;
  for (const CoefficientTable* t : {&nl.c_n, &nl.c_m, &nl.c_xi, &nl.c_ni, &nl.c_yi, &nl.c_mi, &nl.c_nyi, &nl.c_li})
    if (t->present()) m.insert(m.end(), t->mach.begin(), t->mach.end());
  std::sort(m.begin(), m.end());
  m.erase(std::unique(m.begin(), m.end()), m.end());
  return m;
}

}  // namespace

std::vector<Breakpoint> plan_breakpoints(const Case& c, const FlightModel& flight, double t0, double t1) {
  std::vector<double> kinks;
  for (const std::vector<double>* ts : {&c.trajectory.time_s, &c.vehicle.mass.time_s, &c.vehicle.propulsion.time_s})
    for (const double t : *ts)
      if (t > t0 && t < t1) kinks.push_back(t);
  if (c.trajectory.has_altitude())
    linear_crossings(c.trajectory.time_s, c.trajectory.altitude_m, us76_kink_altitudes_m(), t0, t1, &kinks);
  std::vector<double> knots = kinks;  // the pieces on which Mach is smooth
  knots.push_back(t0);
  knots.push_back(t1);
  std::sort(knots.begin(), knots.end());
  knots.erase(std::unique(knots.begin(), knots.end()), knots.end());
  mach_crossings(flight, knots, mach_points(c.vehicle), &kinks);

  std::vector<Breakpoint> b;
  for (const double t : kinks) b.push_back({t, false});
  for (const double t : flight.jumps())
    if (t > t0 && t < t1) b.push_back({t, true});
  std::sort(b.begin(), b.end(), [](const Breakpoint& x, const Breakpoint& y) { return x.t < y.t; });
  std::vector<Breakpoint> merged;
  for (const Breakpoint& x : b) {
    if (!merged.empty() && merged.back().t == x.t) merged.back().discontinuous |= x.discontinuous;
    else merged.push_back(x);
  }
  return merged;
}

}  // namespace rollres::core
