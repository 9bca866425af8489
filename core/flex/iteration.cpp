#include "core/flex/iteration.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/cg_tolerance.hpp"
#include "core/format.hpp"
#include "core/linear_trim.hpp"
#include "core/roots.hpp"
#include "core/units.hpp"

namespace rollres::core::flex {
namespace {

const cplx kI(0.0, 1.0);

std::string num(double v) { return format_number(v, 6); }

double p_res_at(const FlightModel& fm, double t, bool seed) { return fm.at(t).p_res(seed); }

// Total roll moment minus Ix pdot_res at the resonant trim of `a`, signed so that the fins'
// drive is positive: > 0 means the spin is driven through resonance (no lock-in).
double roll_surplus(const FlightModel& fm, const Case& c, AeroModel model, const Asymmetries& a, double t, bool seed) {
  Case cc = c;
  cc.asymmetries = a;
  const ResonantState s = linear_resonant_state(fm, cc, model, t, seed);
  const LoadModel lm(cc.vehicle, a, model);
  const Loads l = lm.evaluate(s.condition, {s.xi, s.w_c, s.p_res_rad_s});
  const double drive = l.roll.fins_nm != 0.0 ? (l.roll.fins_nm > 0 ? 1.0 : -1.0) : 1.0;
  return drive * (l.roll.total() - s.condition.roll_inertia_kg_m2 * s.pdot_res_rad_s2);
}

// The searches of the single-point measures (core/roots.hpp): a geometric scan of the
// magnitude range from 0 (120 intervals), bisection to 1e-14 of the root, and the worst
// orientation Gamma by golden section to 1e-8 rad (the offset is flat in Gamma there).
const roots::ScanOptions kScan{120};
const roots::BisectionOptions kRootBisection{{0.0, 1e-14}, 100};
const roots::GoldenOptions kGammaSearch{{1e-8, 0.0}, 60};

// Smallest x in (lo, hi] (geometric scan, then bisection) where f changes sign class from
// f(0); none when it does not, or f is not a number on the way.
std::optional<double> first_root(const std::function<double(double)>& f, double lo, double hi) {
  const roots::Bracket b = roots::scan_geometric(f, 0.0, f(0.0), lo, hi, kScan);
  if (b.status != roots::Status::converged) return std::nullopt;
  const roots::Root r = roots::bisect(f, b.lo, b.f_lo, b.hi, b.f_hi, kRootBisection);
  if (r.status == roots::Status::not_finite) return std::nullopt;
  return r.x;
}

}  // namespace

const char* to_string(ToleranceKind k) {
  switch (k) {
    case ToleranceKind::delcg: return "delcg";
    case ToleranceKind::cg_offset: return "cg_offset";
    case ToleranceKind::c_m0_intercept: return "c_m0_intercept";
    case ToleranceKind::eps_intercept: return "eps_intercept";
  }
  return "unknown";
}

ResonantState linear_resonant_state(const Case& c, AeroModel model, double t, bool seed) {
  return linear_resonant_state(FlightModel(c), c, model, t, seed);
}

ResonantState linear_resonant_state(const FlightModel& fm, const Case& c, AeroModel model, double t, bool seed) {
  ResonantState s;
  s.time_s = t;
  s.condition = fm.at(t);
  // The spin sense is that of the fins' drive (p_ss); p_res is its magnitude.
  const double sigma = s.condition.p_ss(c.vehicle.fins.cant_rad) < 0 ? -1.0 : 1.0;
  s.p_res_rad_s = sigma * s.condition.p_res(seed);
  const double h = 1e-3 * std::max(1.0, fm.t_end() - fm.t_begin());
  const double t0 = std::max(fm.t_begin(), t - h), t1 = std::min(fm.t_end(), t + h);
  s.pdot_res_rad_s2 = t1 > t0 ? sigma * (p_res_at(fm, t1, seed) - p_res_at(fm, t0, seed)) / (t1 - t0) : 0.0;
  s.xi = linear_steady_trim(s.condition, c.asymmetries, s.p_res_rad_s, s.pdot_res_rad_s2);
  // d xi/dt = 0: w_c = i p xi - (F_lat - X xi) / (m V), F_lat and X from the loads.
  const LoadModel lm(c.vehicle, c.asymmetries, model);
  const Loads l = lm.evaluate(s.condition, {s.xi, 0.0, s.p_res_rad_s});
  const double mV = s.condition.mass_kg * s.condition.velocity_m_s;
  s.w_c = kI * s.p_res_rad_s * s.xi - (l.force_n - l.axial_n * s.xi) / mV;
  s.gamma.alpha_rad = s.xi.imag();
  s.gamma.beta_rad = s.xi.real();
  s.gamma.p_rad_s = s.p_res_rad_s;
  s.gamma.q_rad_s = s.w_c.imag();
  s.gamma.r_rad_s = -s.w_c.real();
  return s;
}

const char* to_string(RigidStateSource s) {
  return s == RigidStateSource::resonance ? "resonance" : "linear_trim";
}

ResonanceStateResult resonance_analysis_state(const Case& c, AeroModel model, double t, bool seed) {
  const FlightModel fm(c);
  ResonanceStateResult out;
  ResonantState& s = out.state;
  s.time_s = t;
  s.condition = fm.at(t);
  const double p_res = s.condition.p_res(seed);
  const double h = 1e-3 * std::max(1.0, fm.t_end() - fm.t_begin());
  const double t0 = std::max(fm.t_begin(), t - h), t1 = std::min(fm.t_end(), t + h);
  const double sigma = s.condition.p_ss(c.vehicle.fins.cant_rad) < 0 ? -1.0 : 1.0;
  const double pdot = t1 > t0 ? sigma * (p_res_at(fm, t1, seed) - p_res_at(fm, t0, seed)) / (t1 - t0) : 0.0;
  Asymmetries a = c.asymmetries;
  a.cg_offset_m = 0.0;
  const LoadModel lm(c.vehicle, a, model);
  const core::ResonantState r = core::resonant_state(lm, s.condition, sigma, p_res, pdot);
  if (!r.ok) {
    out.message = r.message;
    return out;
  }
  out.ok = true;
  s.p_res_rad_s = r.p;
  s.pdot_res_rad_s2 = pdot;
  s.xi = r.xi;
  const double mV = s.condition.mass_kg * s.condition.velocity_m_s;
  s.w_c = kI * r.p * r.xi - (r.force_n - r.axial_n * r.xi) / mV;
  s.gamma = {r.xi.imag(), r.xi.real(), r.p, s.w_c.imag(), -s.w_c.real()};
  return out;
}

ResonanceTime nominal_resonance_time(const Case& c, bool seed) {
  const FlightModel fm(c);
  ResonanceTime r;
  const auto& ts = fm.trajectory_times();
  double best = std::numeric_limits<double>::infinity(), prev_t = ts.front(), prev_g = 0.0;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    const FlightCondition f = fm.at(ts[i]);
    const double pr = f.p_res(seed), pss = f.p_ss(c.vehicle.fins.cant_rad);
    const double ratio = pr > 0 ? std::fabs(pss) / pr : 0.0;
    const double g = ratio - 1.0;
    if (i > 0 && prev_g < 0 && g >= 0) {
      r.time_s = prev_t + (ts[i] - prev_t) * (-prev_g) / (g - prev_g);
      r.crossed = true;
      r.closest_ratio = 1.0;
      return r;
    }
    if (std::fabs(g) < best) best = std::fabs(g), r.time_s = ts[i], r.closest_ratio = ratio;
    prev_t = ts[i];
    prev_g = g;
  }
  return r;
}

ToleranceMeasure delcg_tolerance(const Case& c, AeroModel model, bool seed, DcgForm form,
                                 const std::vector<double>& gamma_family_rad, const std::atomic<bool>* cancel) {
  CgToleranceOptions o;
  o.seed_p_res = seed;
  o.dcg_form = form;
  o.gamma_family_rad = gamma_family_rad;
  o.cancel = cancel;
  ToleranceMeasure m;
  CgToleranceResult r;
  try {
    r = cg_tolerance(c, model, o);
  } catch (const std::invalid_argument& e) {
    m.status = "no_tolerance";
    m.message = std::string("the c.g.-tolerance analysis did not run: ") + e.what();
    return m;
  }
  m.status = to_string(r.status);
  m.message = r.message;
  if (r.status == CgStatus::ok) {
    m.value = r.tolerance_m;
    m.time_s = r.tolerance_time_s;
    m.gamma_rad = r.tolerance_cg_angle_rad;
  } else if (r.crossing_found) {
    m.time_s = r.crossing_time_s;
  }
  return m;
}

ToleranceMeasure single_point_tolerance(const Case& c, AeroModel model, ToleranceKind kind, double t, bool seed,
                                        int family) {
  ToleranceMeasure m;
  if (kind == ToleranceKind::delcg)
    throw std::invalid_argument("single_point_tolerance: delcg is measured over the trajectory (delcg_tolerance)");
  const Asymmetries& a0 = c.asymmetries;
  if (kind == ToleranceKind::cg_offset) {
    const FlightModel fm(c);
    if (roll_surplus(fm, c, model, a0, t, seed) <= 0) {
      m.status = "no_offset_needed";
      m.value = 0.0;
      m.message = "the roll balance holds resonance without a c.g. offset";
      return m;
    }
    auto required = [&](double gam) {
      auto f = [&](double dcg) {
        Asymmetries a = a0;
        a.cg_offset_m = dcg;
        a.cg_offset_angle_rad = gam;
        return roll_surplus(fm, c, model, a, t, seed);
      };
      return first_root(f, 1e-7, c.vehicle.reference_diameter_m);
    };
    // The family of orientations, then a golden-section refinement around the worst one.
    const int nf = std::max(1, family);
    const double step = 2.0 * units::kPi / nf;
    std::optional<double> best;
    for (int k = 0; k < nf; ++k) {
      const double gam = a0.c_m0_angle_rad + step * k;
      const auto r = required(gam);
      if (r && (!best || *r < *best)) best = r, m.gamma_rad = gam;
    }
    if (!best) {
      m.status = "no_root";
      m.message = "no c.g. offset up to one calibre holds resonance at t = " + num(t) + " s";
      return m;
    }
    const double big = std::numeric_limits<double>::max();
    auto cost = [&](double gam) { const auto r = required(gam); return r ? *r : big; };
    const roots::Extremum e = roots::golden_minimize(cost, m.gamma_rad - step, m.gamma_rad + step, kGammaSearch);
    const double g_best = e.x, v_best = cost(g_best);
    if (v_best < *best) best = v_best, m.gamma_rad = g_best;
    m.status = "ok";
    m.value = best;
    m.message = "smallest c.g. offset that holds resonance at t = " + num(t) + " s";
    return m;
  }
  const bool cm0 = kind == ToleranceKind::c_m0_intercept;
  return magnitude_intercept(
      [&](double mag) {
        Case cc = c;
        cc.asymmetries.cg_offset_m = 0.0;
        if (cm0) cc.asymmetries.c_m0 = mag;
        else cc.asymmetries.thrust_misalignment_rad = mag;
        return cc;
      },
      model, kind, t, seed);
}

ToleranceMeasure magnitude_intercept(const std::function<Case(double)>& at_magnitude, AeroModel model, ToleranceKind kind,
                                     double t, bool seed) {
  ToleranceMeasure m;
  const bool cm0 = kind == ToleranceKind::c_m0_intercept;
  auto f = [&](double mag) {
    const Case cc = at_magnitude(mag);
    return roll_surplus(FlightModel(cc), cc, model, cc.asymmetries, t, seed);
  };
  const auto r = first_root(f, cm0 ? 1e-7 : 1e-8, cm0 ? 0.2 : 0.05);
  if (!r) {
    m.status = "no_intercept";
    m.message = std::string("no ") + (cm0 ? "C_m0" : "eps") +
                " magnitude locks the spin in without a c.g. offset (an intercept needs induced roll)";
    return m;
  }
  m.status = "ok";
  m.value = r;
  m.message = std::string(cm0 ? "C_m0" : "eps") + " magnitude at which resonance holds with dcg = 0 at t = " + num(t) + " s";
  return m;
}

Case apply_correction(const Case& rigid, const FlexCorrection& k, const FlightCondition& at) {
  Case c = rigid;
  auto& a = c.vehicle.aero;
  const double d = at.diameter_m;
  const double cna_new = at.c_n_alpha + k.d_c_n_alpha;
  const double cma_new = at.c_m_alpha_cg() + k.d_c_m_alpha;
  const double x_cp_new = at.x_cg_m - cma_new * d / cna_new;
  const double dx_cp = x_cp_new - at.x_cp_m;
  for (std::size_t i = 0; i < a.mach.size(); ++i) {
    a.c_n_alpha[i] += k.d_c_n_alpha;
    a.x_cp_m[i] += dx_cp;
    if (i < a.c_mq.size()) a.c_mq[i] += k.d_c_mq;
    if (i < a.c_a.size()) a.c_a[i] += k.d_c_a;
    if (i < a.c_l_delta.size()) a.c_l_delta[i] += k.d_c_l_delta;
    if (i < a.c_lp.size()) a.c_lp[i] += k.d_c_lp;
  }
  Asymmetries& s = c.asymmetries;
  const cplx m0 = std::polar(s.c_m0, s.c_m0_angle_rad) + k.d_c_m0;
  s.c_m0 = std::abs(m0);
  s.c_m0_angle_rad = std::arg(m0);
  const cplx eps = std::polar(s.thrust_misalignment_rad, s.thrust_misalignment_angle_rad) + k.d_eps;
  s.thrust_misalignment_rad = std::abs(eps);
  s.thrust_misalignment_angle_rad = std::arg(eps);
  const cplx an = std::polar(s.nozzle_offset_m, s.nozzle_offset_angle_rad) + k.d_nozzle_offset_m;
  s.nozzle_offset_m = std::abs(an);
  s.nozzle_offset_angle_rad = std::arg(an);
  return c;
}

namespace {

// Why passes may not settle: the point that sets a trajectory-wide tolerance moved between
// passes. The minimum over the window is discontinuous in the corrected vehicle where that
// point drops out (e.g. its offset quadratic loses its real root), and the passes can
// alternate between branches. Empty when the time stayed put.
std::string branch_diagnosis(const std::vector<FlexPass>& passes) {
  std::vector<double> times;
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (const FlexPass& p : passes) {
    if (p.pass == 0 || !p.tolerance.value || !p.tolerance.time_s) continue;
    lo = std::min(lo, *p.tolerance.value);
    hi = std::max(hi, *p.tolerance.value);
    const double t = *p.tolerance.time_s;
    if (std::none_of(times.begin(), times.end(), [&](double u) { return std::fabs(u - t) <= 1e-9 * (1.0 + std::fabs(t)); }))
      times.push_back(t);
  }
  if (times.size() < 2) return {};
  std::sort(times.begin(), times.end());
  std::string list;
  for (std::size_t i = 0; i < times.size() && i < 4; ++i) list += (i ? ", " : "") + num(times[i]) + " s";
  if (times.size() > 4) list += ", ...";
  return "; the time that set the tolerance moved between passes (" + list + ") and the tolerance ranged from " +
         num(lo) + " to " + num(hi) +
         ": the minimum over the window jumps when the point that set it drops out (for example when its offset "
         "quadratic loses its real root), so the passes can alternate between branches; options.relaxation below 1 "
         "damps the steps but not the jump";
}

}  // namespace

namespace {

// The passes of the RPM-FLEXCOR iteration (docs/physics.md §6, "Iterating with RPM"), one
// named step each: the rigid pass, a FLEXCOR pass (state, correction, relaxation, corrected
// vehicle, tolerance), the convergence test, and the closing messages.
class Passes {
 public:
  Passes(const Case& rigid, AeroModel model, const FlexModel& flex, const IterationOptions& o, ToleranceFunction tol,
         IterationResult& out)
      : rigid_(rigid), model_(model), flex_(flex), o_(o), tol_(std::move(tol)), out_(out), rigid_flight_(rigid) {
    if (!tol_) tol_ = [this](const Case& c, double tt) {
      if (o_.tolerance == ToleranceKind::delcg)
        return delcg_tolerance(c, model_, o_.seed_p_res, o_.dcg_form, o_.gamma_family_rad, o_.cancel);
      return single_point_tolerance(c, model_, o_.tolerance, tt, o_.seed_p_res, 24);
    };
  }

  void rigid_pass();
  // Pass n; true when the iteration ends with it (out holds the outcome).
  bool pass(int n);
  void not_converged();

 private:
  bool intercept() const { return o_.tolerance == ToleranceKind::c_m0_intercept || o_.tolerance == ToleranceKind::eps_intercept; }
  bool cm0() const { return o_.tolerance == ToleranceKind::c_m0_intercept; }
  bool cancelled(const std::string& when);
  ResonantState rpm_state(const Case& c, double tt);
  Asymmetries physical_asymmetries(const FlexPass& prev) const;
  Case state_case(const FlexPass& prev, const Asymmetries& phys, int n) const;
  void relax(const FlexPass& prev, FlexPass& pn) const;
  bool intercept_tolerance(const FlexPass& prev, FlexPass& pn, const Asymmetries& phys, double tn);
  bool judge(const FlexPass& prev, FlexPass& pn, int n);

  const Case& rigid_;
  const AeroModel model_;
  const FlexModel& flex_;
  const IterationOptions& o_;
  ToleranceFunction tol_;
  IterationResult& out_;
  const FlightModel rigid_flight_;
};

// RPM's resonant state, from the chosen source (the linear trim when the resonance analysis
// finds no trim, with a warning).
ResonantState Passes::rpm_state(const Case& c, double tt) {
  if (o_.rigid_state == RigidStateSource::resonance) {
    const ResonanceStateResult r = resonance_analysis_state(c, model_, tt, o_.seed_p_res);
    if (r.ok) return r.state;
    out_.warnings.push_back("t = " + num(tt) + " s: " + r.message + "; the linear trim was used");
  }
  return linear_resonant_state(c, model_, tt, o_.seed_p_res);
}

bool Passes::cancelled(const std::string& when) {
  out_.status = "cancelled";
  out_.message = "the iteration was cancelled " + when + "; the passes so far are reported";
  return true;
}

void Passes::rigid_pass() {
  out_.resonance = nominal_resonance_time(rigid_, o_.seed_p_res);
  out_.time_s = o_.time_s ? *o_.time_s : out_.resonance.time_s;
  FlexPass p0;
  p0.corrected = rigid_;
  p0.state = rpm_state(rigid_, out_.time_s);
  p0.tolerance = tol_(rigid_, out_.time_s);
  p0.rpm_alpha_t_rad = std::abs(p0.state.xi);
  out_.passes.push_back(p0);
  out_.status = "not_converged";
}

// The physical asymmetries FLEXCOR loads the structure with: the rigid ones, with the
// searched magnitude at the previous pass's intercept.
Asymmetries Passes::physical_asymmetries(const FlexPass& prev) const {
  Asymmetries phys = rigid_.asymmetries;
  if (intercept() && prev.tolerance.value) {
    phys.cg_offset_m = 0.0;
    (cm0() ? phys.c_m0 : phys.thrust_misalignment_rad) = *prev.tolerance.value;
  }
  return phys;
}

// The vehicle RPM's resonant state is taken on: the previous pass's corrected vehicle at
// the physical asymmetries.
Case Passes::state_case(const FlexPass& prev, const Asymmetries& phys, int n) const {
  if (!intercept()) return prev.corrected;
  Case tmp = rigid_;
  tmp.asymmetries = phys;
  return n == 1 ? tmp : apply_correction(tmp, prev.correction, prev.flex_condition);
}

// Under-relaxation of the constant (slop-driven) increments between passes.
void Passes::relax(const FlexPass& prev, FlexPass& pn) const {
  if (pn.pass < 2 || !(o_.relaxation < 1.0)) return;
  const double w = o_.relaxation;
  pn.correction.d_c_m0 = w * pn.correction.d_c_m0 + (1 - w) * prev.correction.d_c_m0;
  pn.correction.d_eps = w * pn.correction.d_eps + (1 - w) * prev.correction.d_eps;
  pn.correction.d_nozzle_offset_m = w * pn.correction.d_nozzle_offset_m + (1 - w) * prev.correction.d_nozzle_offset_m;
}

// The intercept of a corrected vehicle. The constant increments are linear in the searched
// asymmetry except for the slop: carry the pass's increments and scale their linear part with
// the magnitude. False when cancelled.
bool Passes::intercept_tolerance(const FlexPass& prev, FlexPass& pn, const Asymmetries& phys, double tn) {
  const bool c = cm0();
  Asymmetries unit;
  (c ? unit.c_m0 : unit.thrust_misalignment_rad) = 1.0;
  (c ? unit.c_m0_angle_rad : unit.thrust_misalignment_angle_rad) =
      c ? rigid_.asymmetries.c_m0_angle_rad : rigid_.asymmetries.thrust_misalignment_angle_rad;
  const FlightCondition& rigid_fc = pn.flex_condition;
  const FlexCorrection per_unit = flex_.correct(rigid_fc, unit, {}, {}, /*with_slop=*/false);
  if (per_unit.status == FlexStatus::cancelled) return false;
  const double at = *prev.tolerance.value;
  const FlexCorrection fixed = pn.correction;
  pn.tolerance = magnitude_intercept(
      [&](double mag) {
        FlexCorrection k = fixed;
        k.d_c_m0 += (mag - at) * per_unit.d_c_m0;
        k.d_eps += (mag - at) * per_unit.d_eps;
        k.d_nozzle_offset_m += (mag - at) * per_unit.d_nozzle_offset_m;
        Case cc = rigid_;
        cc.asymmetries = phys;
        (c ? cc.asymmetries.c_m0 : cc.asymmetries.thrust_misalignment_rad) = mag;
        return apply_correction(cc, k, rigid_fc);
      },
      model_, o_.tolerance, tn, o_.seed_p_res);
  return true;
}

// The change against the previous pass (the tolerance, or the resonant amplitude when a pass
// has no tolerance); true when it is within convergence_fraction.
bool Passes::judge(const FlexPass& prev, FlexPass& pn, int n) {
  const bool on_tolerance = pn.tolerance.value && prev.tolerance.value && *prev.tolerance.value != 0.0;
  if (on_tolerance) {
    pn.change_fraction = (*pn.tolerance.value - *prev.tolerance.value) / std::fabs(*prev.tolerance.value);
    out_.converged_on = "tolerance";
  } else if (prev.rpm_alpha_t_rad > 0) {
    // No tolerance exists on one of the passes: converge on the resonant amplitude instead.
    pn.change_fraction = (pn.rpm_alpha_t_rad - prev.rpm_alpha_t_rad) / prev.rpm_alpha_t_rad;
    out_.converged_on = "resonant_alpha_t";
  }
  if (!(pn.change_fraction && std::fabs(*pn.change_fraction) <= o_.convergence_fraction)) return false;
  out_.status = on_tolerance ? "converged" : "converged_without_tolerance";
  out_.message = std::string(on_tolerance ? "the tolerance" : "the resonant trim amplitude") + " changed by " +
                 num(100 * *pn.change_fraction) + "% on pass " + std::to_string(n) + ", within " +
                 num(100 * o_.convergence_fraction) + "%" + (on_tolerance ? "" : "; no tolerance: " + pn.tolerance.message);
  return true;
}

bool Passes::pass(int n) {
  if (o_.cancel && o_.cancel->load(std::memory_order_relaxed)) return cancelled("before pass " + std::to_string(n));
  const FlexPass& prev = out_.passes.back();
  FlexPass pn;
  pn.pass = n;
  // The time the previous tolerance was set at (a trajectory-wide tolerance names it), else t.
  const double tn = prev.tolerance.time_s.value_or(out_.time_s);
  const Asymmetries phys = physical_asymmetries(prev);
  pn.state = rpm_state(state_case(prev, phys, n), tn);
  // FLEXCOR on the physical (rigid) aerodynamics, at the resonant state.
  pn.flex_condition = rigid_flight_.at(tn);
  pn.correction = flex_.correct(pn.flex_condition, phys, pn.state.gamma);
  if (pn.correction.status == FlexStatus::cancelled) return cancelled("in pass " + std::to_string(n));
  if (pn.correction.status == FlexStatus::divergence) {
    out_.passes.push_back(pn);
    out_.status = "divergence";
    out_.message = pn.correction.message;
    return true;
  }
  relax(prev, pn);
  Case base = rigid_;
  base.asymmetries = phys;
  pn.corrected = apply_correction(base, pn.correction, pn.flex_condition);
  if (intercept() && prev.tolerance.value) {
    if (!intercept_tolerance(prev, pn, phys, tn)) return cancelled("in pass " + std::to_string(n));
  } else {
    pn.tolerance = tol_(pn.corrected, tn);
  }
  // RPM on the corrected vehicle: its resonant trim amplitude (the fallback measure).
  pn.rpm_alpha_t_rad = std::abs(rpm_state(pn.corrected, tn).xi);
  const bool done = judge(prev, pn, n);
  out_.passes.push_back(pn);
  return done;
}

void Passes::not_converged() {
  if (!out_.passes.back().tolerance.value) {
    out_.status = "no_tolerance";
    out_.message = "pass " + std::to_string(o_.max_passes) + ": " + out_.passes.back().tolerance.message +
                   "; the resonant trim amplitude still changed by more than " + num(100 * o_.convergence_fraction) + "%";
    return;
  }
  out_.message = "the tolerance still changed by more than " + num(100 * o_.convergence_fraction) + "% after " +
                 std::to_string(o_.max_passes) + " passes" + branch_diagnosis(out_.passes);
}

}  // namespace

IterationResult iterate_rpm_flexcor(const Case& rigid, AeroModel model, const FlexModel& flex, const IterationOptions& o,
                                    ToleranceFunction tol) {
  IterationResult out;
  Passes passes(rigid, model, flex, o, std::move(tol), out);
  passes.rigid_pass();
  for (int n = 1; n <= o.max_passes; ++n)
    if (passes.pass(n)) return out;
  passes.not_converged();
  return out;
}

ElasticCase elastic_case(const Case& rigid, AeroModel model, const Structure& s, const FlexOptions& fo,
                         const IterationOptions& io) {
  const FlexModel fm(s, fo, rigid.vehicle.reference_diameter_m, rigid.vehicle.propulsion.nozzle_x_m);
  ElasticCase out;
  out.iteration = iterate_rpm_flexcor(rigid, model, fm, io);
  out.corrected = rigid;
  for (auto it = out.iteration.passes.rbegin(); it != out.iteration.passes.rend(); ++it)
    if (it->pass > 0 && it->correction.status != FlexStatus::divergence && it->correction.status != FlexStatus::cancelled) {
      out.corrected = it->corrected;
      break;
    }
  return out;
}

}  // namespace rollres::core::flex
