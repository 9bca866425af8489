#include "core/flex/axial_load.hpp"

#include <stdexcept>

namespace rollres::core::flex {

std::vector<double> AxialLoadShares::compression_n(double thrust_n, double drag_n) const {
  std::vector<double> n(per_thrust.size());
  for (std::size_t e = 0; e < n.size(); ++e) n[e] = thrust_n * per_thrust[e] + drag_n * per_drag[e];
  return n;
}

AxialLoadShares axial_load_shares(const BeamModel& b, double nozzle_x_m) {
  const int ns = static_cast<int>(b.station_m.size());
  std::vector<double> node_mass(ns, 0.0);
  double total = 0.0;
  for (int i = 0; i < ns; ++i) {
    for (int j = 0; j < ns; ++j) node_mass[i] += b.mass_translational(b.w_dof[i], b.w_dof[j]);
    total += node_mass[i];
  }
  if (!(total > 0)) throw std::invalid_argument("axial_load_shares: the beam has no mass");
  AxialLoadShares s;
  double forward = 0.0;
  for (int e = 0; e + 1 < ns; ++e) {
    forward += node_mass[e];
    const double x = 0.5 * (b.station_m[e] + b.station_m[e + 1]);
    const double f = forward / total;
    s.x_mid_m.push_back(x);
    s.per_thrust.push_back(f - (x > nozzle_x_m ? 1.0 : 0.0));
    s.per_drag.push_back(1.0 - f);
  }
  return s;
}

Eigen::Matrix4d element_geometric_stiffness(double l) {
  Eigen::Matrix4d g;
  const double l2 = l * l;
  g << 36, 3 * l, -36, 3 * l,     //
      3 * l, 4 * l2, -3 * l, -l2,  //
      -36, -3 * l, 36, -3 * l,    //
      3 * l, -l2, -3 * l, 4 * l2;
  return g / (30.0 * l);
}

Eigen::MatrixXd geometric_stiffness(const BeamModel& b, const std::vector<double>& compression_n) {
  const int ns = static_cast<int>(b.station_m.size());
  if (static_cast<int>(compression_n.size()) != ns - 1)
    throw std::invalid_argument("geometric_stiffness: one axial load per element is needed");
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(b.dofs(), b.dofs());
  for (int e = 0; e + 1 < ns; ++e) {
    if (compression_n[e] == 0.0) continue;
    const int idx[4] = {b.w_dof[e], b.theta_aft_dof[e], b.w_dof[e + 1], b.theta_fore_dof[e + 1]};
    const Eigen::Matrix4d ge = compression_n[e] * element_geometric_stiffness(b.station_m[e + 1] - b.station_m[e]);
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) g(idx[r], idx[c]) += ge(r, c);
  }
  return g;
}

}  // namespace rollres::core::flex
