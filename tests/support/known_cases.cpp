#include "tests/support/known_cases.hpp"

#include <cmath>

#include "core/units.hpp"

namespace rollres::testing {

core::Case constant_case(const ConstantConditions& c) {
  core::Case cs;
  auto& v = cs.vehicle;
  v.name = "constant-conditions test vehicle";
  v.reference_diameter_m = c.diameter_m;
  v.fins.count = c.fins;
  v.fins.cant_rad = units::deg_to_rad(c.cant_deg);
  const std::vector<double> t{0.0, c.time_span_s};
  v.mass = {t, {c.mass_kg, c.mass_kg}, {c.pitch_inertia_kg_m2, c.pitch_inertia_kg_m2},
            {c.roll_inertia_kg_m2, c.roll_inertia_kg_m2}, {c.x_cg_m, c.x_cg_m}};
  if (c.thrust_n > 0 || c.mass_flow_kg_s > 0)
    v.propulsion = {t, {c.thrust_n, c.thrust_n}, {c.mass_flow_kg_s, c.mass_flow_kg_s}, c.nozzle_x_m};
  else
    v.propulsion.nozzle_x_m = c.nozzle_x_m;
  v.aero.mach = {0.5, 3.0};
  auto flat = [](double x) { return std::vector<double>{x, x}; };
  v.aero.c_n_alpha = flat(c.c_n_alpha);
  v.aero.x_cp_m = flat(c.x_cp_m);
  v.aero.c_a = flat(c.c_a);
  v.aero.c_mq = flat(c.c_mq);
  v.aero.c_lp = flat(c.c_lp);
  v.aero.c_l_delta = flat(c.c_l_delta);
  v.aero.c_npa = flat(c.c_npa);
  cs.trajectory.time_s = t;
  cs.trajectory.velocity_m_s = flat(c.velocity_m_s);
  cs.trajectory.qbar_pa = flat(c.qbar_pa);
  cs.trajectory.mach = flat(c.mach);
  cs.asymmetries = c.asymmetries;
  return cs;
}

core::Asymmetries trim_asymmetry(double c_m0, double c_m0_angle_rad) {
  core::Asymmetries a;
  a.c_m0 = c_m0;
  a.c_m0_angle_rad = c_m0_angle_rad;
  return a;
}

ConstantConditions thrust_far_above_drag() {
  ConstantConditions cc;
  cc.cant_deg = 2.0;
  cc.thrust_n = 20000.0;
  cc.c_mq = -2000.0;
  cc.asymmetries = trim_asymmetry(0.002, 0.8);
  return cc;
}

namespace {
core::CoefficientTable table_of(const std::vector<double>& angles_rad, double (*f)(double, const void*),
                                const void* ctx) {
  core::CoefficientTable t;
  t.angle_rad = angles_rad;
  t.mach = {0.5, 3.0};
  for (double a : angles_rad) {
    const double v = f(a, ctx);
    t.values.push_back(v);
    t.values.push_back(v);
  }
  return t;
}
std::vector<double> angle_grid(double max_deg, double step_deg) {
  std::vector<double> a;
  const int n = static_cast<int>(std::lround(max_deg / step_deg));
  for (int i = 0; i <= n; ++i) a.push_back(units::deg_to_rad(step_deg * i));
  return a;
}
}  // namespace

void add_linear_tables_as_nonlinear(core::Case& cs, const ConstantConditions& c, double max_angle_deg) {
  auto& nl = cs.vehicle.nonlinear;
  const std::vector<double> a{0.0, units::deg_to_rad(max_angle_deg)};
  nl.moment_reference_x_m = 0.0;  // the nose: C_m,nose = -C_N x_cp / d
  nl.c_n = table_of(a, [](double x, const void* p) { return static_cast<const ConstantConditions*>(p)->c_n_alpha * x; }, &c);
  nl.c_m = table_of(a, [](double x, const void* p) {
    const auto* k = static_cast<const ConstantConditions*>(p);
    return -k->c_n_alpha * x * k->x_cp_m / k->diameter_m;
  }, &c);
}

void add_softening_moment(core::Case& cs, const ConstantConditions& c, double alpha_s_rad, double w,
                          double max_angle_deg, double step_deg) {
  struct Ctx {
    const ConstantConditions* c;
    double alpha_s, w;
  } ctx{&c, alpha_s_rad, w};
  auto& nl = cs.vehicle.nonlinear;
  const std::vector<double> a = angle_grid(max_angle_deg, step_deg);
  nl.moment_reference_x_m = c.x_cg_m;  // C_m given about the c.g.
  nl.c_n = table_of(a, [](double x, const void* p) { return static_cast<const Ctx*>(p)->c->c_n_alpha * x; }, &ctx);
  nl.c_m = table_of(a, [](double x, const void* p) {
    const auto* k = static_cast<const Ctx*>(p);
    const double c_ma = -k->c->c_n_alpha * (k->c->x_cp_m - k->c->x_cg_m) / k->c->diameter_m;
    return c_ma * ((1.0 - k->w) * x + k->w * k->alpha_s * std::tanh(x / k->alpha_s));
  }, &ctx);
}

core::Case lock_in_case() {
  ConstantConditions cc;
  cc.cant_deg = 0.5;
  cc.asymmetries = trim_asymmetry(0.02, units::deg_to_rad(30.0));
  return constant_case(cc);
}

}  // namespace rollres::testing
