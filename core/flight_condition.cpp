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

namespace {
Table1D column(const std::vector<double>& t, const std::vector<double>& v) {
  if (v.empty()) return {};
  return Table1D(t, v);
}
}  // namespace

FlightModel::FlightModel(const Case& c) {
  const auto& tr = c.trajectory;
  velocity_ = Table1D(tr.time_s, tr.velocity_m_s);
  altitude_form_ = tr.has_altitude();
  if (altitude_form_) {
    altitude_ = Table1D(tr.time_s, tr.altitude_m);
  } else {
    qbar_ = Table1D(tr.time_s, tr.qbar_pa);
    mach_ = Table1D(tr.time_s, tr.mach);
  }
  const auto& m = c.vehicle.mass;
  mass_ = Table1D(m.time_s, m.mass_kg);
  pitch_inertia_ = Table1D(m.time_s, m.pitch_inertia_kg_m2);
  roll_inertia_ = Table1D(m.time_s, m.roll_inertia_kg_m2);
  x_cg_ = Table1D(m.time_s, m.x_cg_m);
  const auto& p = c.vehicle.propulsion;
  thrust_ = column(p.time_s, p.thrust_n);
  mass_flow_ = column(p.time_s, p.mass_flow_kg_s);
  nozzle_x_m_ = p.nozzle_x_m;
  const auto& a = c.vehicle.aero;
  c_n_alpha_ = Table1D(a.mach, a.c_n_alpha);
  x_cp_ = Table1D(a.mach, a.x_cp_m);
  c_a_ = column(a.mach, a.c_a);
  c_mq_ = column(a.mach, a.c_mq);
  c_lp_ = column(a.mach, a.c_lp);
  c_l_delta_ = column(a.mach, a.c_l_delta);
  c_npa_ = column(a.mach, a.c_npa);
  diameter_m_ = c.vehicle.reference_diameter_m;
  area_m2_ = c.vehicle.reference_area();
  t_begin_ = tr.time_s.front();
  t_end_ = tr.time_s.back();
  find_jumps();
}

namespace {
// The narrow segments of a table group (docs/physics.md §4 validity: jumps in thrust or mass)
// where any column changes.
std::vector<std::pair<double, double>> narrow_segments(const std::vector<const Table1D*>& cols) {
  std::vector<std::pair<double, double>> out;
  if (cols.empty() || cols.front()->empty()) return out;
  const std::vector<double>& x = cols.front()->x();
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const double w = x[i + 1] - x[i];
    const bool narrow = w <= kMaxJumpWidth_s && (i == 0 || w <= kJumpNarrowness * (x[i] - x[i - 1])) &&
                        (i + 2 >= x.size() || w <= kJumpNarrowness * (x[i + 2] - x[i + 1]));
    if (!narrow) continue;
    bool changes = false;
    for (const Table1D* c : cols) changes |= !c->empty() && c->y()[i + 1] != c->y()[i];
    if (changes) out.emplace_back(x[i], x[i + 1]);
  }
  return out;
}
}  // namespace

void FlightModel::find_jumps() {
  mass_jumps_ = narrow_segments({&mass_, &pitch_inertia_, &roll_inertia_, &x_cg_});
  propulsion_jumps_ = narrow_segments({&thrust_, &mass_flow_});
  if (!thrust_.empty()) {
    auto on = [&](std::size_t i) { return thrust_.y()[i] != 0.0 || (!mass_flow_.empty() && mass_flow_.y()[i] != 0.0); };
    off_before_front_ = thrust_.front_x() > t_begin_ && on(0);
    off_after_back_ = thrust_.back_x() < t_end_ && on(thrust_.size() - 1);
    if (off_before_front_) jump_times_.push_back(thrust_.front_x());
    if (off_after_back_) jump_times_.push_back(thrust_.back_x());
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

// The tables of one input table share its abscissa (the constructor builds them from the
// same vector), so each group is searched once; from the cursor's cells when there is one
// (nullptr: a search of each group).
FlightCondition FlightModel::at(double t, Limit side, Cursor* cursor) const {
  FlightCondition fc;
  fc.time_s = t;
  std::uint32_t cl = 0;
  auto locate = [&cl](const Table1D& lead, double x, std::size_t* hint, std::uint32_t bit = 0) {
    const Bracket b = hint ? lead.locate(x, hint) : lead.locate(x);
    if (b.clamped) cl |= bit;
    return b;
  };
  auto hint = [cursor](std::size_t Cursor::*cell) { return cursor ? &(cursor->*cell) : nullptr; };
  auto take = [](const Table1D& tab, const Bracket& b) { return tab.empty() ? 0.0 : tab.value_at(b); };

  const Bracket bt = locate(velocity_, t, hint(&Cursor::trajectory), kClampTrajectory);
  fc.velocity_m_s = velocity_.value_at(bt);
  if (altitude_form_) {
    fc.altitude_m = altitude_.value_at(bt);
    const AtmosphereState atm = us76(fc.altitude_m);
    if (atm.above_us76) cl |= kClampAtmosphere;
    fc.qbar_pa = 0.5 * atm.density_kg_m3 * fc.velocity_m_s * fc.velocity_m_s;
    fc.mach = fc.velocity_m_s / atm.speed_of_sound_m_s;
  } else {
    fc.altitude_m = std::numeric_limits<double>::quiet_NaN();
    fc.qbar_pa = qbar_.value_at(bt);
    fc.mach = mach_.value_at(bt);
  }
  const Bracket bm = locate(mass_, mass_jumps_.empty() ? t : table_time(mass_jumps_, t, side), hint(&Cursor::mass), kClampMass);
  fc.mass_kg = mass_.value_at(bm);
  fc.pitch_inertia_kg_m2 = pitch_inertia_.value_at(bm);
  fc.roll_inertia_kg_m2 = roll_inertia_.value_at(bm);
  fc.x_cg_m = x_cg_.value_at(bm);
  // Propulsion tables end at burnout: past their ends the motor is off, which is not a clamp.
  // An end inside the trajectory is a jump: at its time, `side` says which limit.
  const bool after = side == Limit::after;
  if (!thrust_.empty() && (off_before_front_ && !after ? t > thrust_.front_x() : t >= thrust_.front_x()) &&
      (off_after_back_ && after ? t < thrust_.back_x() : t <= thrust_.back_x())) {
    const Bracket bp =
        locate(thrust_, propulsion_jumps_.empty() ? t : table_time(propulsion_jumps_, t, side), hint(&Cursor::propulsion));
    fc.thrust_n = thrust_.value_at(bp);
    fc.mass_flow_kg_s = take(mass_flow_, bp);
  }
  fc.nozzle_arm_m = nozzle_x_m_ - fc.x_cg_m;
  const Bracket ba = locate(c_n_alpha_, fc.mach, hint(&Cursor::mach), kClampAeroMach);
  fc.c_n_alpha = c_n_alpha_.value_at(ba);
  fc.x_cp_m = x_cp_.value_at(ba);
  fc.c_a = take(c_a_, ba);
  fc.c_mq = take(c_mq_, ba);
  fc.c_lp = take(c_lp_, ba);
  fc.c_l_delta = take(c_l_delta_, ba);
  fc.c_npa = take(c_npa_, ba);
  fc.diameter_m = diameter_m_;
  fc.area_m2 = area_m2_;
  fc.clamps = cl;
  return fc;
}

}  // namespace rollres::core
