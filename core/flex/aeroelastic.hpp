// The FLEXCOR steady aeroelastic equation at resonance (docs/physics.md §6 and
// Appendix A), one lateral plane at a time, in modal coordinates lambda:
//   [E] lambda = [A] gamma + {C},
//   E_ik = m_i Omega_i^2 delta_ik - phi_i^T [ qbar A c phi'_k + p^2 M phi_k + T phi'_k,n e_n ]
// with gamma = (alpha, -beta, p, q, r). The modes are free-free and mass-orthogonal to the
// rigid modes (mean axes), so the net loads are balanced by the rigid modes (inertia relief).
//
// Conventions inside: x from the nose, positive aft; slope theta = du/dx; complex lateral
// quantities c = c_y + i c_z (yaw plane = real part, pitch plane = imaginary part); the
// beam "moment" conjugate to theta is G = i M_c, so a lateral force F at x gives
// G = (x - x_cg) F. The local crossflow at node j is xi_j = xi + w_c (x_j - x_cg)/V + theta_j
// (Appendix A's alpha_j = alpha - q s_j / V - w'_j with s = x_cg - x and w' = dw/ds).
//
// Reconstructed (the seed gives the structure and the result, not the interior): the
// default normal-force distribution (two lumps, see normal_force_lumps), the thrust-offset
// moment T u_n in [F], dC_A as the axial component of the local normal loads on the
// deflected axis (second order, at the solved state), and the slop iteration's rules.
#pragma once

#include <atomic>
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/case.hpp"
#include "core/flex/axial_load.hpp"
#include "core/flex/beam_model.hpp"
#include "core/flex/fin_coupling.hpp"
#include "core/flex/modes.hpp"
#include "core/flex/structure.hpp"
#include "core/flight_condition.hpp"

namespace rollres::core::flex {

using cplx = std::complex<double>;

// gamma = (alpha, -beta, p, q, r), the rigid-body variables at resonance.
struct RigidState {
  double alpha_rad = 0.0;
  double beta_rad = 0.0;
  double p_rad_s = 0.0;
  double q_rad_s = 0.0;
  double r_rad_s = 0.0;
  cplx xi() const { return {beta_rad, alpha_rad}; }
  cplx w_c() const { return {-r_rad_s, q_rad_s}; }
};

// A user load on the axis at a station (test hook and "a local load at a station").
struct PointLoad {
  double x_m = 0.0;
  cplx force_n;      // F_y + i F_z
  cplx moment_nm;    // M_c = M_y + i M_z
};

struct FlexOptions {
  BeamOptions beam;
  int elastic_modes = 40;            // per plane; -1 keeps every finite-frequency mode
  bool centrifugal = true;           // p^2 M
  bool aero_stiffness = true;        // qbar A c phi'
  bool follower_thrust = true;       // T phi'_n
  bool geometric_stiffness = false;  // K_G of the axial load (core/flex/axial_load.hpp); spec: optional
  std::optional<FinCoupling> fins;   // flexible fins at the fin lump (core/flex/fin_coupling.hpp)
  bool slop = true;                  // joint slop kinks
  int max_slop_iterations = 50;
  double slop_direction_tolerance_rad = 1e-6;  // the pattern has settled when no kink turns more
  // Set by another thread to stop soon: read between the modes' eigensolutions, at each
  // correct(), between its planes and at every slop iteration, which then return
  // FlexStatus::cancelled. Not owned. The eigensolutions themselves (dense, n^3 in the
  // mesh's DOFs) are not interrupted: the API bounds the mesh (api/json_flex_options.hpp).
  const std::atomic<bool>* cancel = nullptr;
};

enum class FlexStatus {
  ok,
  divergence,          // E lost positive definiteness: qbar or p is past its critical value
  slop_not_settled,    // the kink pattern still changed after max_slop_iterations
  cancelled,           // FlexOptions::cancel was set; no corrections
};
const char* to_string(FlexStatus s);

// Rows of [F]: X, Y, Z, L, M, N (force along body x, y, z; moment about x, y, z).
// Columns of [A]: alpha, -beta, p, q, r.
struct FlexCorrection {
  FlexStatus status = FlexStatus::ok;
  std::string message;
  Eigen::Matrix<double, 6, 5> fea = Eigen::Matrix<double, 6, 5>::Zero();  // [F][E]^-1[A]
  Eigen::Matrix<double, 6, 1> fec = Eigen::Matrix<double, 6, 1>::Zero();  // [F][E]^-1{C}
  // Corrected derivatives (increments) and equivalent asymmetries.
  double d_c_n_alpha = 0, d_c_m_alpha = 0, d_c_mq = 0, d_c_a = 0, d_c_l_delta = 0, d_c_lp = 0;
  cplx d_c_m0;           // complex C_m0 e^{i theta_m} increment
  cplx d_eps;            // complex eps e^{i theta_e} increment (thrust turned by the nozzle slope)
  cplx d_nozzle_offset_m;  // complex a_n e^{i theta_n} increment (nozzle displaced)
  // Critical values (divergence or spin instability); +inf when none.
  double critical_qbar_pa = 0, critical_p_rad_s = 0;
  // The thrust at which E loses positive definiteness at this qbar and spin (the follower
  // and K_G thrust terms scaled together); +inf when none, or with no thrust.
  double critical_thrust_n = 0;
  // Slop.
  int slop_iterations = 0;
  std::vector<cplx> joint_moment_nm;  // bending moment at each joint, M_c form (M_y + i M_z)
  std::vector<cplx> kink_rad;         // slop kink at each joint (aft minus fore slope), complex
  // The solved deflection at the nodes (complex u = v + i w, slope theta).
  std::vector<double> station_m;
  std::vector<cplx> deflection_m, slope_rad;
  // Fin coupling (FlexOptions::fins): the effectiveness used, the fin lump's station and
  // rigid share of C_Na. Its direct losses are in d_c_n_alpha, d_c_m_alpha, d_c_l_delta
  // and d_c_lp.
  std::optional<FinEffect> fins;
  double fin_x_m = 0.0, fin_c_n_alpha = 0.0;
  // The axial load at the element midpoints, compression positive (whether or not K_G is
  // on): thrust against axial inertia and drag.
  std::vector<double> axial_x_m, axial_compression_n;
};

struct PlaneModes {
  BeamModel beam;
  ModeSet modes;
  Eigen::MatrixXd centrifugal;        // load per unit displacement per (rad/s)^2: M - diag(roll inertia)
  Eigen::MatrixXd centrifugal_modal;  // Phi^T centrifugal Phi
  Eigen::MatrixXd rigid_projector;    // R (R^T M R)^-1 R^T M (mean axes)
  // K_G per newton of thrust and of drag (empty when K_G is off), and their modal forms
  // (zero when it is off).
  Eigen::MatrixXd geometric_thrust, geometric_drag;
  Eigen::MatrixXd geometric_thrust_modal, geometric_drag_modal;
};

// The structure's beams and modes (independent of the flight condition), built once.
//
// Thread safety: immutable after construction. correct() and the accessors are const and
// write nothing but their result, so one FlexModel may serve several threads at once (each
// correct() then reads the same FlexOptions::cancel flag). The constructor and correct()
// do their dense eigensolutions and factorizations on the calling thread (Eigen without
// OpenMP: no threads of their own).
class FlexModel {
 public:
  // `nozzle_x_m`: thrust application station (clamped to the body); `diameter_m`: the
  // reference diameter (default lumps and five-point radius).
  FlexModel(const Structure& s, const FlexOptions& o, double diameter_m, double nozzle_x_m);

  const Structure& structure() const { return s_; }
  const PlaneModes& plane(Plane p) const { return p == Plane::pitch ? pitch_ : yaw_; }
  const FlexOptions& options() const { return o_; }
  const AxialLoadShares& axial_load() const { return axial_; }

  // Normal-force derivative shares c_j (sum C_Na) at their stations for this condition.
  struct Lump {
    double x_m;
    double c_n_alpha;
  };
  std::vector<Lump> normal_force_lumps(const FlightCondition& fc) const;
  bool default_distribution() const { return s_.normal_force.x_m.empty(); }

  // The steady solution at the rigid state gamma, with the slop iterated.
  FlexCorrection correct(const FlightCondition& fc, const Asymmetries& a, const RigidState& gamma,
                         const std::vector<PointLoad>& extra = {}, bool with_slop = true) const;

  // True when FlexOptions::cancel stopped the construction: the modes are incomplete and
  // correct() returns FlexStatus::cancelled.
  bool cancelled() const { return cancelled_; }

  // The stations the load points need as nodes (nozzle, trim station, normal-force lumps),
  // and the mesh size they give with the structure's own breaks (build_beam), without
  // building anything: for bounding the work before it starts.
  struct LoadStations {
    double nozzle_x_m = 0, lump_nose_x_m = 0, lump_aft_x_m = 0;
    std::vector<double> nodes;
  };
  static LoadStations load_stations(const Structure& s, double diameter_m, double nozzle_x_m);
  static int mesh_elements(const Structure& s, const FlexOptions& o, double diameter_m, double nozzle_x_m);

 private:
  class CorrectionProblem;
  bool stop_requested() const;
  static FlexCorrection cancelled_correction();
  Structure s_;
  FlexOptions o_;
  double diameter_m_, nozzle_x_m_;
  double lump_nose_x_m_ = 0, lump_aft_x_m_ = 0;
  PlaneModes pitch_, yaw_;
  AxialLoadShares axial_;
  bool cancelled_ = false;
};

}  // namespace rollres::core::flex
