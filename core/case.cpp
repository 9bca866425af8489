#include "core/case.hpp"

#include <cmath>

#include "core/format.hpp"
#include "core/units.hpp"

namespace rollres::core {

double Vehicle::reference_area() const {
  if (reference_area_m2) return *reference_area_m2;
  return units::kPi * reference_diameter_m * reference_diameter_m / 4.0;
}

namespace {

std::string num(double v) { return format_number(v, 10); }

class Checker {
 public:
  explicit Checker(Issues& out) : out_(out) {}

  void add(std::string pointer, std::string detail) { out_.push_back({std::move(pointer), std::move(detail)}); }

  // An abscissa: non-empty, finite, strictly increasing.
  bool abscissa(const std::vector<double>& xs, const std::string& p, std::size_t min_points = 1) {
    if (xs.size() < min_points) {
      add(p, "needs at least " + std::to_string(min_points) + " points, has " + std::to_string(xs.size()));
      return false;
    }
    for (std::size_t i = 0; i < xs.size(); ++i) {
      if (!std::isfinite(xs[i])) {
        add(p + "/" + std::to_string(i), "must be a finite number");
        return false;
      }
      if (i > 0 && !(xs[i] > xs[i - 1])) {
        add(p + "/" + std::to_string(i), "must be strictly increasing: " + num(xs[i]) + " follows " + num(xs[i - 1]));
        return false;
      }
    }
    return true;
  }

  // A column that must have the abscissa's length and values the bound admits.
  void column(const std::vector<double>& v, std::size_t n, const std::string& p, const Bound& bound = {}) {
    if (v.size() != n) {
      add(p, "has " + std::to_string(v.size()) + " values but its abscissa has " + std::to_string(n));
      return;
    }
    for (std::size_t i = 0; i < v.size(); ++i)  // the pointer is built only for a value it rejects
      if (!bound.admits(v[i])) check(out_, p + "/" + std::to_string(i), v[i], bound);
  }

  void scalar(double v, const std::string& p, const Bound& bound) { check(out_, p, v, bound); }

  void table2d(const CoefficientTable& t, const std::string& p) {
    if (!t.present()) return;
    if (abscissa(t.angle_rad, p + "/angle_deg") && t.angle_rad.front() < 0)
      add(p + "/angle_deg/0", "must start at 0 or above; the tables are odd in the angle");
    abscissa(t.mach, p + "/mach");
    const std::size_t n = t.angle_rad.size() * t.mach.size();
    if (t.values.size() != n)
      add(p + "/values", "has " + std::to_string(t.values.size()) + " values; len(angle_deg) * len(mach) = " + std::to_string(n));
    for (std::size_t i = 0; i < t.values.size(); ++i)
      if (!std::isfinite(t.values[i])) add(p + "/values/" + std::to_string(i), "must be a finite number");
  }

 private:
  Issues& out_;
};

}  // namespace

Issues validate(const Vehicle& v, const std::string& pre) {
  Issues out;
  Checker c(out);
  c.scalar(v.reference_diameter_m, pre + "/reference_diameter_m", Bound::above_to(0, 100).in("m"));
  if (v.reference_area_m2) c.scalar(*v.reference_area_m2, pre + "/reference_area_m2", Bound::above_to(0, 1e4).in("m^2"));
  c.scalar(v.fins.count, pre + "/fins/count", Bound::closed(0, 16));
  c.scalar(units::rad_to_deg(v.fins.cant_rad), pre + "/fins/cant_deg", Bound::closed(-10, 10).in("deg"));
  if (v.fins.count == 0 && v.fins.cant_rad != 0.0) c.add(pre + "/fins/cant_deg", "must be 0 for a vehicle with no fins");
  c.scalar(units::rad_to_deg(v.fins.fin1_roll_rad), pre + "/fins/fin1_roll_deg", Bound::closed(-360, 360).in("deg"));

  const auto& m = v.mass;
  const std::string mp = pre + "/mass";
  if (c.abscissa(m.time_s, mp + "/time_s")) {
    const std::size_t n = m.time_s.size();
    c.column(m.mass_kg, n, mp + "/mass_kg", Bound::above(0));
    c.column(m.pitch_inertia_kg_m2, n, mp + "/pitch_inertia_kg_m2", Bound::above(0));
    c.column(m.roll_inertia_kg_m2, n, mp + "/roll_inertia_kg_m2", Bound::above(0));
    c.column(m.x_cg_m, n, mp + "/x_cg_m", Bound::at_least(0));
    if (m.roll_inertia_kg_m2.size() == n && m.pitch_inertia_kg_m2.size() == n)
      for (std::size_t i = 0; i < n; ++i)
        if (m.roll_inertia_kg_m2[i] >= m.pitch_inertia_kg_m2[i] && m.pitch_inertia_kg_m2[i] > 0) {
          c.add(mp + "/roll_inertia_kg_m2/" + std::to_string(i),
                "must be below pitch_inertia_kg_m2 (k = Ix/I < 1 for a slender body), is " + num(m.roll_inertia_kg_m2[i]) +
                    " against " + num(m.pitch_inertia_kg_m2[i]));
          break;
        }
  }

  const auto& pr = v.propulsion;
  const std::string pp = pre + "/propulsion";
  if (!pr.time_s.empty() || !pr.thrust_n.empty() || !pr.mass_flow_kg_s.empty()) {
    if (c.abscissa(pr.time_s, pp + "/time_s", 2)) {  // the motor burns between its first and last time
      c.column(pr.thrust_n, pr.time_s.size(), pp + "/thrust_n", Bound::at_least(0));
      c.column(pr.mass_flow_kg_s, pr.time_s.size(), pp + "/mass_flow_kg_s", Bound::at_least(0));
    }
    c.scalar(pr.nozzle_x_m, pp + "/nozzle_x_m", Bound::closed(0, 1000).in("m"));
  }

  const auto& a = v.aero;
  const std::string ap = pre + "/aero";
  if (c.abscissa(a.mach, ap + "/mach")) {
    const std::size_t n = a.mach.size();
    c.scalar(a.mach.front(), ap + "/mach/0", Bound::at_least(0));
    c.column(a.c_n_alpha, n, ap + "/c_n_alpha_per_rad", Bound::above(0));
    c.column(a.x_cp_m, n, ap + "/x_cp_m", Bound::at_least(0));
    c.column(a.c_a, n, ap + "/c_a");
    c.column(a.c_mq, n, ap + "/c_mq");
    c.column(a.c_lp, n, ap + "/c_lp");
    c.column(a.c_l_delta, n, ap + "/c_l_delta_per_rad");
    c.column(a.c_npa, n, ap + "/c_npa");
  }

  const auto& nl = v.nonlinear;
  const std::string np = pre + "/nonlinear";
  c.table2d(nl.c_n, np + "/c_n");
  c.table2d(nl.c_m, np + "/c_m");
  c.table2d(nl.c_xi, np + "/c_xi");
  c.table2d(nl.c_ni, np + "/c_ni");
  c.table2d(nl.c_yi, np + "/c_yi");
  c.table2d(nl.c_mi, np + "/c_mi");
  c.table2d(nl.c_nyi, np + "/c_nyi");
  c.table2d(nl.c_li, np + "/c_li");
  if (nl.c_m.present() && !nl.c_n.present())
    c.add(np + "/c_m", "needs c_n as well: the moment table is about moment_reference_x_m and the normal force is transferred from there");
  c.scalar(nl.moment_reference_x_m, np + "/moment_reference_x_m", Bound::closed(0, 1000).in("m"));
  return out;
}

Issues validate(const Asymmetries& a, const std::string& pre) {
  Issues out;
  Checker c(out);
  c.scalar(a.cg_offset_m, pre + "/cg_offset_m", Bound::closed(0, 1).in("m"));
  c.scalar(a.c_m0, pre + "/c_m0", Bound::closed(-1, 1));
  c.scalar(units::rad_to_deg(a.thrust_misalignment_rad), pre + "/thrust_misalignment_deg", Bound::closed(0, 10).in("deg"));
  c.scalar(a.nozzle_offset_m, pre + "/nozzle_offset_m", Bound::closed(0, 1).in("m"));
  const Bound angle = Bound::closed(-720, 720).in("deg");
  c.scalar(units::rad_to_deg(a.cg_offset_angle_rad), pre + "/cg_offset_angle_deg", angle);
  c.scalar(units::rad_to_deg(a.c_m0_angle_rad), pre + "/c_m0_angle_deg", angle);
  c.scalar(units::rad_to_deg(a.thrust_misalignment_angle_rad), pre + "/thrust_misalignment_angle_deg", angle);
  c.scalar(units::rad_to_deg(a.nozzle_offset_angle_rad), pre + "/nozzle_offset_angle_deg", angle);
  return out;
}

Issues validate(const Trajectory& t, const std::string& pre) {
  Issues out;
  Checker c(out);
  if (!c.abscissa(t.time_s, pre + "/time_s", 2)) return out;
  const std::size_t n = t.time_s.size();
  c.column(t.velocity_m_s, n, pre + "/velocity_m_s", Bound::above(0));
  const bool form_a = !t.altitude_m.empty();
  const bool form_b = !t.qbar_pa.empty() || !t.mach.empty();
  if (form_a && form_b) {
    c.add(pre, "give either altitude_m, or qbar_pa with mach, not both");
  } else if (form_a) {
    c.column(t.altitude_m, n, pre + "/altitude_m", Bound::closed(-5000, 1e6).in("m"));
  } else if (form_b) {
    c.column(t.qbar_pa, n, pre + "/qbar_pa", Bound::at_least(0));
    c.column(t.mach, n, pre + "/mach", Bound::above(0));
  } else {
    c.add(pre, "needs altitude_m, or qbar_pa with mach, against time_s");
  }
  return out;
}

Issues validate(const Case& cs) {
  Issues out = validate(cs.vehicle);
  for (auto& i : validate(cs.asymmetries)) out.push_back(std::move(i));
  for (auto& i : validate(cs.trajectory)) out.push_back(std::move(i));
  return out;
}

}  // namespace rollres::core
