#include "core/loads.hpp"

#include <cmath>

namespace rollres::core {
namespace {

Table2D make(const CoefficientTable& t) {
  if (!t.present()) return {};
  return Table2D(t.angle_rad, t.mach, t.values);
}

// Odd extension of a table given for angles >= 0: look up at |angle| (located on the
// table's angle axis), negate the value for angle < 0; the slope of an odd function is even.
Sample1D odd_lookup(const Table2D& t, double angle, const Bracket& abs_angle, const Bracket& mach) {
  Sample1D s = t.along_x(abs_angle, mach);
  if (angle < 0) s.value = -s.value;
  return s;
}

// Which of a table's axes a clamped lookup left.
void note(std::uint32_t* clamps, const Table2D& t, double angle, double mach) {
  const auto& a = t.x();
  const auto& m = t.y();
  if (std::fabs(angle) > a.back() || std::fabs(angle) < a.front()) *clamps |= kClampNonlinearAngle;
  if (mach < m.front() || mach > m.back()) *clamps |= kClampNonlinearMach;
}

}  // namespace

LoadModel::LoadModel(const Vehicle& v, const Asymmetries& a, AeroModel model) : fins_(v.fins), model_(model) {
  set_asymmetries(a);
  if (model_ == AeroModel::nonlinear) {
    const auto& nl = v.nonlinear;
    c_n_ = make(nl.c_n);
    c_m_ = make(nl.c_m);
    c_xi_ = make(nl.c_xi);
    c_ni_ = make(nl.c_ni);
    c_yi_ = make(nl.c_yi);
    c_mi_ = make(nl.c_mi);
    c_nyi_ = make(nl.c_nyi);
    c_li_ = make(nl.c_li);
    moment_reference_x_m_ = nl.moment_reference_x_m;
    nonlinear_principal_ = !c_n_.empty();
    for (Table2D LoadModel::*const t : kInduced) induced_ = induced_ || !(this->*t).empty();
    induced_ = induced_ && fins_.count > 0;
    c_m_on_c_n_angles_ = nonlinear_principal_ && !c_m_.empty() && c_m_.same_x(c_n_);
    // Each table shares the Mach search of the first earlier one on an equal Mach axis, and
    // each induced table the angle search of the first earlier one on equal angles.
    using Same = bool (Table2D::*)(const Table2D&) const;
    using Member = Table2D LoadModel::*;
    auto first_equal = [this](const Member* tables, int k, Same same) {
      for (int j = 0; j < k; ++j)
        if (!(this->*tables[j]).empty() && ((this->*tables[j]).*same)(this->*tables[k])) return j;
      return k;
    };
    for (int k = 0; k < kTables; ++k) mach_lead_[k] = first_equal(kAll, k, &Table2D::same_y);
    for (int k = 0; k < kInducedTables; ++k) induced_angle_lead_[k] = first_equal(kInduced, k, &Table2D::same_x);
  }
}

void LoadModel::set_asymmetries(const Asymmetries& a) {
  asym_ = a;
  delta_cg_ = std::polar(a.cg_offset_m, a.cg_offset_angle_rad);
  c_m0_direction_ = std::polar(1.0, a.c_m0_angle_rad);
  thrust_misalignment_ = std::polar(a.thrust_misalignment_rad, a.thrust_misalignment_angle_rad);
  nozzle_offset_ = std::polar(a.nozzle_offset_m, a.nozzle_offset_angle_rad);
}

LoadModel::MachBrackets LoadModel::mach_brackets(double mach) const {
  MachBrackets mb;
  if (model_ != AeroModel::nonlinear) return mb;
  Bracket* out[kTables] = {&mb.c_n, &mb.c_m, &mb.c_xi, &mb.c_ni, &mb.c_yi, &mb.c_mi, &mb.c_nyi, &mb.c_li};
  for (int k = 0; k < kTables; ++k) {
    if ((this->*kAll[k]).empty()) continue;  // never looked up
    const int lead = mach_lead_[k];
    *out[k] = lead == k ? (this->*kAll[k]).locate_y(mach) : *out[lead];
  }
  return mb;
}

LoadModel::PlaneCoefficients LoadModel::plane(const FlightCondition& fc, double a, std::uint32_t* clamps) const {
  if (!nonlinear_principal_) return plane(fc, a, MachBrackets{}, clamps);
  MachBrackets mb;
  mb.c_n = c_n_.locate_y(fc.mach);
  mb.c_m = c_m_.locate_y(fc.mach);
  return plane(fc, a, mb, clamps);
}

LoadModel::PlaneCoefficients LoadModel::plane(const FlightCondition& fc, double a, const MachBrackets& mb,
                                              std::uint32_t* clamps) const {
  PlaneCoefficients pc;
  if (!nonlinear_principal_) {
    // Linear: C_N = C_Na a acting at x_cp, no pure moment there.
    pc.c_n = fc.c_n_alpha * a;
    pc.dc_n = fc.c_n_alpha;
    pc.reference_x_m = fc.x_cp_m;
    return pc;
  }
  const Bracket abs_a = c_n_.locate_x(std::fabs(a));
  const Sample1D n = odd_lookup(c_n_, a, abs_a, mb.c_n);
  if (clamps && n.clamped) note(clamps, c_n_, a, fc.mach);
  pc.c_n = n.value;
  pc.dc_n = n.slope;
  if (c_m_.empty()) {
    pc.reference_x_m = fc.x_cp_m;  // C_N(alpha) acting at the linear centre of pressure
  } else {
    const Sample1D m = odd_lookup(c_m_, a, c_m_on_c_n_angles_ ? abs_a : c_m_.locate_x(std::fabs(a)), mb.c_m);
    if (clamps && m.clamped) note(clamps, c_m_, a, fc.mach);
    pc.c_m = m.value;
    pc.dc_m = m.slope;
    pc.reference_x_m = moment_reference_x_m_;
  }
  return pc;
}

LoadModel::InducedCoefficients LoadModel::induced(const FlightCondition& fc, double alpha_t, double phi_a,
                                                  std::uint32_t* clamps) const {
  if (!induced_) return {};
  return induced(fc, alpha_t, induced_phase(phi_a), mach_brackets(fc.mach), clamps);
}

LoadModel::InducedPhase LoadModel::induced_phase(double phi_a) const {
  const double n = fins_.count;
  return {std::sin(n * phi_a / 2.0), std::sin(n * phi_a)};
}

LoadModel::InducedCoefficients LoadModel::induced(const FlightCondition& fc, double alpha_t, const InducedPhase& phase,
                                                  const MachBrackets& mb, std::uint32_t* clamps,
                                                  bool with_roll) const {
  InducedCoefficients ic;
  if (!induced_) return ic;
  const double s_half = phase.s_half, s_full = phase.s_full;
  const Bracket* mach[kInducedTables] = {&mb.c_xi, &mb.c_ni, &mb.c_mi, &mb.c_yi, &mb.c_nyi, &mb.c_li};
  double value[kInducedTables] = {};
  Bracket angle[kInducedTables];
  for (int k = 0; k < (with_roll ? kInducedTables : kInducedTables - 1); ++k) {  // c_l is last
    const Table2D& t = this->*kInduced[k];
    if (t.empty()) continue;
    const int lead = induced_angle_lead_[k];
    angle[k] = lead == k ? t.locate_x(alpha_t) : angle[lead];
    if (clamps && (angle[k].clamped || mach[k]->clamped)) note(clamps, t, alpha_t, fc.mach);
    value[k] = t.value_at(angle[k], *mach[k]);
  }
  ic.c_x = value[0] * s_half;
  ic.c_n = value[1] * s_half;
  ic.c_m = value[2] * s_half;
  ic.c_y = value[3] * s_full;
  ic.c_n_yaw = value[4] * s_full;
  ic.c_l = value[5] * s_full;
  return ic;
}

Loads LoadModel::evaluate(const FlightCondition& fc, const LoadState& s) const {
  static const MachBrackets kNoTables;  // the linear model searches no table
  return model_ == AeroModel::nonlinear ? evaluate(fc, s, mach_brackets(fc.mach)) : evaluate(fc, s, kNoTables);
}

Loads LoadModel::evaluate(const FlightCondition& fc, const LoadState& s, const MachBrackets& mb) const {
  Loads out;
  const double qA = fc.qbar_pa * fc.area_m2;
  const double d = fc.diameter_m;
  const double V = fc.velocity_m_s;
  const double alpha = s.xi.imag(), beta = s.xi.real();
  const cplx I(0.0, 1.0);
  const cplx q_ir = -I * s.w_c;  // q + i r

  // Principal aerodynamics per body plane: F = -qA (C_N(beta) + i C_N(alpha)) at the
  // reference station; pure moment qA d (C_m(alpha) - i C_m(beta)) about it.
  const PlaneCoefficients pa = plane(fc, alpha, mb, &out.clamps);
  const PlaneCoefficients pb = plane(fc, beta, mb, &out.clamps);
  const cplx f_aero = -qA * cplx(pb.c_n, pa.c_n);
  const double arm_aero = fc.x_cg_m - pa.reference_x_m;  // station forward of the c.g.
  cplx m = I * arm_aero * f_aero + qA * d * cplx(pa.c_m, -pb.c_m);

  // Induced aerodynamics in the crossflow plane (unit u along xi): in the aeroballistic
  // frame F = qA (C_Y - i C_N), M = qA d (C_m + i C_n); rotated to the body by -i u.
  cplx f_induced = 0.0;
  double c_x_induced = 0.0;
  const double alpha_t = induced_ ? std::abs(s.xi) : 0.0;
  if (alpha_t > 0.0) {  // no induced table: all 0, and neither the phase nor |xi| is needed
    const cplx u = s.xi / alpha_t;
    const double phi_a = std::arg(s.xi) - fins_.fin1_roll_rad;
    const InducedCoefficients ic = induced(fc, alpha_t, induced_phase(phi_a), mb, &out.clamps);
    f_induced = -qA * cplx(ic.c_n, ic.c_y) * u;
    m += I * (fc.x_cg_m - moment_reference_x_m_) * f_induced + qA * d * cplx(ic.c_m, ic.c_n_yaw) * (-I * u);
    c_x_induced = ic.c_x;
    out.roll.induced_nm = qA * d * ic.c_l;
  }

  // Damping: pitch damping, Magnus, jet damping (docs/physics.md §2).
  if (V > 0) {
    m += qA * d * d * fc.c_mq * q_ir / V;
    m += qA * d * fc.c_npa * (s.p * d / V) * s.xi;
  }
  m += -fc.mass_flow_kg_s * fc.jet_radius_squared() * q_ir;

  // Asymmetries (docs/physics.md §1).
  m += -I * qA * d * asym_.c_m0 * c_m0_direction_;  // trim moment M_c0
  const cplx thrust_lateral = fc.thrust_n * thrust_misalignment_;
  m += -I * fc.thrust_n * (fc.nozzle_arm_m * thrust_misalignment_ + nozzle_offset_);

  // Axial force on the axis, acting off the offset c.g.: M_c = i X Delta.
  out.axial_n = fc.thrust_n - qA * (fc.c_a + c_x_induced);
  m += I * out.axial_n * delta_cg_;

  out.force_n = f_aero + f_induced + thrust_lateral;
  out.moment_nm = m;

  // Roll: fins, damping, and the roll moment about the offset c.g. of the lateral forces
  // on the axis, L = -Im(conj(Delta) F). (The nozzle offset's own lateral displacement of
  // the side thrust is second order and neglected.)
  out.roll.fins_nm = qA * d * fc.c_l_delta * fins_.cant_rad;
  if (V > 0) out.roll.damping_nm = qA * d * fc.c_lp * s.p * d / (2.0 * V);
  out.roll.cg_offset_nm = -std::imag(std::conj(delta_cg_) * out.force_n);
  return out;
}

}  // namespace rollres::core
