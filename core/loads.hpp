// THE force and moment evaluation (docs/physics.md §1 and §2). Motion, the steady
// solvers, DELCG and FLEXCOR's rigid part all call evaluate_loads, so the physics exists once.
//
// Complex lateral notation: c = c_y + i c_z. Crossflow xi = beta + i alpha, transverse rate
// w_c = -r + i q, moment M_c = M_y + i M_z. Forces and moments are evaluated as vectors at
// their points of application; nothing is a hand-expanded linear coefficient form.
#pragma once

#include <complex>
#include <cstdint>

#include "core/case.hpp"
#include "core/flight_condition.hpp"
#include "core/table.hpp"

namespace rollres::core {

using cplx = std::complex<double>;

enum class AeroModel {
  linear,     // C_Na, x_cp against Mach; nonlinear and induced tables ignored
  nonlinear,  // nonlinear principal and induced tables wherever given
};

// The rigid-body state the loads depend on.
struct LoadState {
  cplx xi;       // beta + i alpha (rad)
  cplx w_c;      // -r + i q (rad/s)
  double p = 0;  // roll rate (rad/s)
};

struct RollMoments {
  double fins_nm = 0;       // qbar A d C_ld delta
  double damping_nm = 0;    // qbar A d C_lp p d / (2V)
  double induced_nm = 0;    // qbar A d C_lI(alpha_T, M) sin(N phi_a)
  double cg_offset_nm = 0;  // -Im(conj(Delta) F) of every lateral force on the axis
  double total() const { return fins_nm + damping_nm + induced_nm + cg_offset_nm; }
};

struct Loads {
  cplx force_n;        // F_lat: every lateral force (aerodynamic and thrust)
  cplx moment_nm;      // M_c about the instantaneous c.g.
  double axial_n = 0;  // X = T - qbar A C_X, on the axis, positive forward
  RollMoments roll;
  std::uint32_t clamps = 0;  // nonlinear-table clamps (ClampBit)
};

// The geometry and tables that do not change along the flight; built once per case.
//
// Thread safety: evaluate() and the accessors are const and touch no mutable state, so one
// LoadModel may be evaluated from several threads at once. set_asymmetries() is not
// thread-safe: call it only while no other thread uses the model.
class LoadModel {
 public:
  LoadModel(const Vehicle& v, const Asymmetries& a, AeroModel model);

  Loads evaluate(const FlightCondition& fc, const LoadState& s) const;

  const Asymmetries& asymmetries() const { return asym_; }
  void set_asymmetries(const Asymmetries& a);
  const Fins& fins() const { return fins_; }
  AeroModel model() const { return model_; }
  // Whether the loads are smooth in the angles: no nonlinear principal or induced table is
  // used (tables linear in angle put a kink at every table angle).
  bool smooth_in_angle() const { return !nonlinear_principal_ && !induced_; }

  // The principal coefficients in one body plane at angle a (rad), odd in a.
  // Exposed for the steady solvers' secant and local-slope forms (docs/physics.md §3).
  struct PlaneCoefficients {
    double c_n = 0, dc_n = 0;  // normal force and its local slope
    double c_m = 0, dc_m = 0;  // moment about reference_x_m and its local slope
    double reference_x_m = 0;  // station where c_n acts and c_m is taken
  };
  PlaneCoefficients plane(const FlightCondition& fc, double angle_rad, std::uint32_t* clamps = nullptr) const;

  // Every nonlinear table located in Mach at one Mach number. Lookups at one flight
  // condition (a time point's many angles) then search only in angle; each table keeps
  // its own Mach axis.
  struct MachBrackets {
    Bracket c_n, c_m, c_xi, c_ni, c_yi, c_mi, c_nyi, c_li;
  };
  MachBrackets mach_brackets(double mach) const;
  // As above, with mb = mach_brackets(fc.mach).
  PlaneCoefficients plane(const FlightCondition& fc, double angle_rad, const MachBrackets& mb,
                          std::uint32_t* clamps = nullptr) const;

  struct InducedCoefficients {
    double c_x = 0, c_n = 0, c_y = 0, c_m = 0, c_n_yaw = 0, c_l = 0;  // already times sin(...)
  };
  InducedCoefficients induced(const FlightCondition& fc, double alpha_t, double phi_a,
                              std::uint32_t* clamps = nullptr) const;
  // sin(N phi_a / 2) and sin(N phi_a): fixed along one trim direction.
  struct InducedPhase {
    double s_half = 0, s_full = 0;
  };
  InducedPhase induced_phase(double phi_a) const;
  // with_roll = false leaves c_l at 0 (for callers that need only the lateral loads).
  InducedCoefficients induced(const FlightCondition& fc, double alpha_t, const InducedPhase& phase,
                              const MachBrackets& mb, std::uint32_t* clamps = nullptr, bool with_roll = true) const;

 private:
  // evaluate() with the Mach searches of the tables done (none for the linear model).
  Loads evaluate(const FlightCondition& fc, const LoadState& s, const MachBrackets& mb) const;
  Fins fins_;
  Asymmetries asym_;
  // The asymmetries as phasors, computed once (docs/physics.md §1): Delta = dcg e^{i Gamma},
  // e^{i theta_m0}, eps e^{i theta_e}, a_n e^{i theta_n}.
  cplx delta_cg_, c_m0_direction_, thrust_misalignment_, nozzle_offset_;
  AeroModel model_;
  Table2D c_n_, c_m_, c_xi_, c_ni_, c_yi_, c_mi_, c_nyi_, c_li_;
  double moment_reference_x_m_ = 0;
  bool nonlinear_principal_ = false;
  bool induced_ = false;  // any induced table given (with fins): else induced() is 0 without a lookup
  // Angle searches shared between tables on equal angle axes (the usual case).
  bool c_m_on_c_n_angles_ = false;
  static constexpr int kInducedTables = 6;
  static constexpr Table2D LoadModel::*kInduced[kInducedTables] = {
      &LoadModel::c_xi_, &LoadModel::c_ni_, &LoadModel::c_mi_, &LoadModel::c_yi_, &LoadModel::c_nyi_, &LoadModel::c_li_};
  int induced_angle_lead_[kInducedTables] = {0, 1, 2, 3, 4, 5};
  // Likewise the Mach searches of mach_brackets(), in MachBrackets' order.
  static constexpr int kTables = 8;
  static constexpr Table2D LoadModel::*kAll[kTables] = {&LoadModel::c_n_,  &LoadModel::c_m_,  &LoadModel::c_xi_,
                                                        &LoadModel::c_ni_, &LoadModel::c_yi_, &LoadModel::c_mi_,
                                                        &LoadModel::c_nyi_, &LoadModel::c_li_};
  int mach_lead_[kTables] = {0, 1, 2, 3, 4, 5, 6, 7};
};

}  // namespace rollres::core
