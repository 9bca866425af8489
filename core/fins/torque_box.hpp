// Fin torque-box generalized stiffnesses with taper (docs/physics.md §7).
// Assumed modes with eta = Y/S: twist tau = eta - eta^2/2, bending
// delta_b = eta^2 - (2/3) eta^3 + (1/6) eta^4; stiffness taper
// I, J ~ f(eta) = (1 - R_b eta)(1 - R_h eta)^2, R_b = 1 - b_t/b_r, R_h = 1 - h_t/h_r.
//   K_tt = int_0^S GJ (d tau/dY)^2 dY = (1/3)(1 - P/4 + Q/10 - R/20) G J_r / S
//   K_bb = int_0^S EI (d^2 delta_b/dY^2)^2 dY = (4/5)(1 - P/6 + Q/21 - R/56) E I_r / S^3
//   P = R_b + 2 R_h, Q = 2 R_b R_h + R_h^2, R = R_b R_h^2.
// The coupling sets the elastic axis: K_tb = K_bt = K_bb X_EA,tip, and
// X_EA(eta) = [delta_b(eta)/tau(eta)] K_tb / K_bb.
#pragma once

namespace rollres::core::fins {

struct TorqueBox {
  double span_m = 0.0;            // S
  double root_width_m = 0.0;      // b_r (box chordwise width at the root)
  double tip_width_m = 0.0;       // b_t
  double root_depth_m = 0.0;      // h_r (box depth, i.e. thickness)
  double tip_depth_m = 0.0;       // h_t
  double gj_root_n_m2 = 0.0;      // G J_r
  double ei_root_n_m2 = 0.0;      // E I_r (bending out of the fin plane)
  double elastic_axis_tip_m = 0.0;  // X_EA,tip: shift of the elastic axis at the tip, positive aft
};

struct TaperFactors {
  double r_b = 0, r_h = 0, p = 0, q = 0, r = 0;
};
TaperFactors taper_factors(const TorqueBox& b);

struct GeneralizedStiffness {
  double k_tt_n_m = 0.0;    // per unit generalized twist coordinate (rad)
  double k_bb_n_m = 0.0;    // N/m per unit generalized bending coordinate (m)
  double k_tb_n = 0.0;      // coupling
  double x_ea_tip_m = 0.0;  // K_tb / K_bb
};
GeneralizedStiffness generalized_stiffness(const TorqueBox& b);

// The assumed modes (for the aeroelastic model and the elastic axis).
double twist_shape(double eta);    // tau
double bending_shape(double eta);  // delta_b
// X_EA(eta) for the coupling of b (eta in (0, 1]).
double elastic_axis_m(const GeneralizedStiffness& k, double eta);

}  // namespace rollres::core::fins
