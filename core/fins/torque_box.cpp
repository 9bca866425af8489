#include "core/fins/torque_box.hpp"

#include <stdexcept>

namespace rollres::core::fins {

TaperFactors taper_factors(const TorqueBox& b) {
  if (!(b.root_width_m > 0) || !(b.root_depth_m > 0)) throw std::invalid_argument("torque box: root width and depth must be > 0");
  TaperFactors t;
  t.r_b = 1.0 - b.tip_width_m / b.root_width_m;
  t.r_h = 1.0 - b.tip_depth_m / b.root_depth_m;
  t.p = t.r_b + 2.0 * t.r_h;
  t.q = 2.0 * t.r_b * t.r_h + t.r_h * t.r_h;
  t.r = t.r_b * t.r_h * t.r_h;
  return t;
}

GeneralizedStiffness generalized_stiffness(const TorqueBox& b) {
  if (!(b.span_m > 0)) throw std::invalid_argument("torque box: span must be > 0");
  const TaperFactors t = taper_factors(b);
  const double S = b.span_m;
  GeneralizedStiffness k;
  k.k_tt_n_m = (1.0 / 3.0) * (1.0 - t.p / 4.0 + t.q / 10.0 - t.r / 20.0) * b.gj_root_n_m2 / S;
  k.k_bb_n_m = (4.0 / 5.0) * (1.0 - t.p / 6.0 + t.q / 21.0 - t.r / 56.0) * b.ei_root_n_m2 / (S * S * S);
  k.x_ea_tip_m = b.elastic_axis_tip_m;
  k.k_tb_n = k.k_bb_n_m * b.elastic_axis_tip_m;
  return k;
}

double twist_shape(double eta) { return eta - 0.5 * eta * eta; }
double bending_shape(double eta) { return eta * eta - (2.0 / 3.0) * eta * eta * eta + eta * eta * eta * eta / 6.0; }
double elastic_axis_m(const GeneralizedStiffness& k, double eta) {
  return bending_shape(eta) / twist_shape(eta) * k.k_tb_n / k.k_bb_n_m;
}

}  // namespace rollres::core::fins
