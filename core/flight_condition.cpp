#include "core/flight_condition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/atmosphere.hpp"

namespace rollres::core {

std::vector<std::string> describe_clamps(std::uint32_t bits) {
  static const std::pair<std::uint32_t, const char*> kText[] = {
      {kClampTrajectory, "time left the trajectory table; its end values were held"},
      {kClampMass, "time left the mass-properties table; its end values were held"},
      {kClampPropulsion, "time left the propulsion table; thrust and mass flow at its ends were held"},
      {kClampAeroMach, "Mach left the aerodynamic table; the coefficients at its edge were held"},
      {kClampNonlinearAngle, "an angle left a nonlinear or induced table; the edge value was held"},
      {kClampNonlinearMach, "Mach left a nonlinear or induced table; the edge value was held"},
      {kClampAtmosphere, "altitude above 86 km: US76 was continued as an isothermal layer"},
  };
  std::vector<std::string> out;
  for (const auto& [bit, text] : kText)
    if (bits & bit) out.emplace_back(text);
  return out;
}

double FlightCondition::omega() const {
  const double w2 = omega_squared();
  return w2 > 0 ? std::sqrt(w2) : 0.0;
}

double FlightCondition::p_res(bool seed_form) const {
  const double w = omega();
  return seed_form ? w : w / std::sqrt(1.0 - k());
}

double FlightCondition::p_ss(double cant_rad) const {
  if (c_lp == 0.0) return std::numeric_limits<double>::quiet_NaN();
  return -2.0 * velocity_m_s * c_l_delta * cant_rad / (diameter_m * c_lp);
}

FlightModel::FlightModel(const Case& c) {
  const auto& tr = c.trajectory;
  altitude_form_ = tr.has_altitude();
  static const auto* kAbsent = new std::vector<double>();  // never destroyed (docs/architecture.md)
  trajectory_ = altitude_form_ ? ColumnTable(tr.time_s, {&tr.velocity_m_s, &tr.altitude_m, kAbsent})
                               : ColumnTable(tr.time_s, {&tr.velocity_m_s, &tr.qbar_pa, &tr.mach});
  const auto& m = c.vehicle.mass;
  mass_ = ColumnTable(m.time_s, {&m.mass_kg, &m.pitch_inertia_kg_m2, &m.roll_inertia_kg_m2, &m.x_cg_m});
  const auto& p = c.vehicle.propulsion;
  if (!p.thrust_n.empty()) propulsion_ = ColumnTable(p.time_s, {&p.thrust_n, &p.mass_flow_kg_s});
  nozzle_x_m_ = p.nozzle_x_m;
  const auto& a = c.vehicle.aero;
  aero_ = ColumnTable(a.mach, {&a.c_n_alpha, &a.x_cp_m, &a.c_a, &a.c_mq, &a.c_lp, &a.c_l_delta, &a.c_npa});
  diameter_m_ = c.vehicle.reference_diameter_m;
  area_m2_ = c.vehicle.reference_area();
  t_begin_ = tr.time_s.front();
  t_end_ = tr.time_s.back();
  find_jumps();
}

namespace {
// The narrow segments of a table (docs/physics.md §4 validity: jumps in thrust or mass)
// where any column changes.
std::vector<std::pair<double, double>> narrow_segments(const ColumnTable& tab) {
  std::vector<std::pair<double, double>> out;
  if (tab.empty()) return out;
  const std::vector<double>& x = tab.x();
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const double w = x[i + 1] - x[i];
    const bool narrow = w <= kMaxJumpWidth_s && (i == 0 || w <= kJumpNarrowness * (x[i] - x[i - 1])) &&
                        (i + 2 >= x.size() || w <= kJumpNarrowness * (x[i + 2] - x[i + 1]));
    if (!narrow) continue;
    bool changes = false;
    for (std::size_t j = 0; j < tab.columns(); ++j) changes |= tab.value(i + 1, j) != tab.value(i, j);
    if (changes) out.emplace_back(x[i], x[i + 1]);
  }
  return out;
}
}  // namespace

void FlightModel::find_jumps() {
  mass_jumps_ = narrow_segments(mass_);
  propulsion_jumps_ = narrow_segments(propulsion_);
  if (!propulsion_.empty()) {
    auto on = [&](std::size_t i) { return propulsion_.value(i, 0) != 0.0 || propulsion_.value(i, 1) != 0.0; };
    off_before_front_ = propulsion_.front_x() > t_begin_ && on(0);
    off_after_back_ = propulsion_.back_x() < t_end_ && on(propulsion_.size() - 1);
    if (off_before_front_) jump_times_.push_back(propulsion_.front_x());
    if (off_after_back_) jump_times_.push_back(propulsion_.back_x());
  }
  for (const auto* list : {&mass_jumps_, &propulsion_jumps_})
    for (const auto& [l, r] : *list) jump_times_.push_back(l);
  std::sort(jump_times_.begin(), jump_times_.end());
  jump_times_.erase(std::unique(jump_times_.begin(), jump_times_.end()), jump_times_.end());
  jump_times_.erase(std::remove_if(jump_times_.begin(), jump_times_.end(),
                                   [&](double t) { return !(t > t_begin_ && t < t_end_); }),
                    jump_times_.end());
}

namespace {
// The time at which to read a table group at t: inside a jump segment, its left or right row.
double table_time(const std::vector<std::pair<double, double>>& jumps, double t, Limit side) {
  for (const auto& [l, r] : jumps)
    if (t >= l && t <= r) return side == Limit::before ? l : r;
  return t;
}
}  // namespace

FlightCondition FlightModel::at(double t, Limit side) const { return at(t, side, nullptr); }

FlightCondition FlightModel::at(double t, Limit side, Cursor* cursor) const {
  FlightCondition fc;
  at(t, side, cursor, &fc);
  return fc;
}

// Each table is searched once, from the cursor's cell when there is one (nullptr: a search).
void FlightModel::at(double t, Limit side, Cursor* cursor, FlightCondition* out) const {
  FlightCondition& fc = *out;
  fc.time_s = t;
  std::uint32_t cl = 0;
  auto locate = [&cl](const ColumnTable& tab, double x, std::size_t* hint, std::uint32_t bit) {
    const Bracket b = hint ? tab.locate(x, hint) : tab.locate(x);
    if (b.clamped) cl |= bit;
    return b;
  };
  auto hint = [cursor](std::size_t Cursor::*cell) { return cursor ? &(cursor->*cell) : nullptr; };
  double v[3];
  trajectory_.values_at(locate(trajectory_, t, hint(&Cursor::trajectory), kClampTrajectory), v);
  fc.velocity_m_s = v[0];
  if (altitude_form_) {
    fc.altitude_m = v[1];
    const AtmosphereState atm = us76(fc.altitude_m);
    if (atm.above_us76) cl |= kClampAtmosphere;
    fc.qbar_pa = 0.5 * atm.density_kg_m3 * fc.velocity_m_s * fc.velocity_m_s;
    fc.mach = fc.velocity_m_s / atm.speed_of_sound_m_s;
  } else {
    fc.altitude_m = std::numeric_limits<double>::quiet_NaN();
    fc.qbar_pa = v[1];
    fc.mach = v[2];
  }
  const double t_mass = mass_jumps_.empty() ? t : table_time(mass_jumps_, t, side);
  double m[4];
  mass_.values_at(locate(mass_, t_mass, hint(&Cursor::mass), kClampMass), m);
  fc.mass_kg = m[0];
  fc.pitch_inertia_kg_m2 = m[1];
  fc.roll_inertia_kg_m2 = m[2];
  fc.x_cg_m = m[3];
  // Propulsion tables end at burnout: past their ends the motor is off, which is not a clamp.
  // An end inside the trajectory is a jump: at its time, `side` says which limit.
  const bool after = side == Limit::after;
  fc.thrust_n = fc.mass_flow_kg_s = 0.0;
  if (!propulsion_.empty() && (off_before_front_ && !after ? t > propulsion_.front_x() : t >= propulsion_.front_x()) &&
      (off_after_back_ && after ? t < propulsion_.back_x() : t <= propulsion_.back_x())) {
    const double t_propulsion = propulsion_jumps_.empty() ? t : table_time(propulsion_jumps_, t, side);
    double p[2];
    propulsion_.values_at(locate(propulsion_, t_propulsion, hint(&Cursor::propulsion), 0), p);
    fc.thrust_n = p[0];
    fc.mass_flow_kg_s = p[1];
  }
  fc.nozzle_arm_m = nozzle_x_m_ - fc.x_cg_m;
  double a[7];
  aero_.values_at(locate(aero_, fc.mach, hint(&Cursor::mach), kClampAeroMach), a);
  fc.c_n_alpha = a[0];
  fc.x_cp_m = a[1];
  fc.c_a = a[2];
  fc.c_mq = a[3];
  fc.c_lp = a[4];
  fc.c_l_delta = a[5];
  fc.c_npa = a[6];
  fc.diameter_m = diameter_m_;
  fc.area_m2 = area_m2_;
  fc.clamps = cl;
}

}  // namespace rollres::core
