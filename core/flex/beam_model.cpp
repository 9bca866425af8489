#include "core/flex/beam_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rollres::core::flex {

Eigen::Matrix4d element_stiffness(double ei, double l) {
  Eigen::Matrix4d k;
  const double l2 = l * l;
  k << 12, 6 * l, -12, 6 * l,      //
      6 * l, 4 * l2, -6 * l, 2 * l2,  //
      -12, -6 * l, 12, -6 * l,     //
      6 * l, 2 * l2, -6 * l, 4 * l2;
  return k * (ei / (l2 * l));
}

Eigen::Matrix4d element_consistent_mass(double mu, double l) {
  Eigen::Matrix4d m;
  const double l2 = l * l;
  m << 156, 22 * l, 54, -13 * l,       //
      22 * l, 4 * l2, 13 * l, -3 * l2,  //
      54, 13 * l, 156, -22 * l,        //
      -13 * l, -3 * l2, -22 * l, 4 * l2;
  return m * (mu * l / 420.0);
}

int BeamModel::station_index(double x) const {
  auto it = std::lower_bound(station_m.begin(), station_m.end(), x);
  if (it == station_m.end()) return static_cast<int>(station_m.size()) - 1;
  int i = static_cast<int>(it - station_m.begin());
  if (i > 0 && std::fabs(station_m[i - 1] - x) < std::fabs(station_m[i] - x)) --i;
  return i;
}

std::vector<double> beam_stations(const Structure& s, const BeamOptions& o, const std::vector<double>& extra) {
  const double L = s.length_m();
  if (!(L > 0) || s.segments.empty()) throw std::invalid_argument("build_beam: the structure has no segments");
  const double tol = 1e-9 * L;
  // Break stations: nose, segment ends, joints, blocks, load points.
  std::vector<double> breaks{0.0, L};
  for (const auto& g : s.segments) breaks.push_back(g.x_end_m);
  for (const auto& j : s.joints) breaks.push_back(j.x_m);
  for (const auto& b : s.blocks) breaks.push_back(std::clamp(b.x_m, 0.0, L));
  for (double x : extra) breaks.push_back(std::clamp(x, 0.0, L));
  std::sort(breaks.begin(), breaks.end());
  std::vector<double> uniq;
  for (double x : breaks)
    if (uniq.empty() || x - uniq.back() > tol) uniq.push_back(x);
  // Subdivide so that no element is longer than L / min_elements.
  const double h_max = L / std::max(1, o.min_elements);
  std::vector<double> stations;
  for (std::size_t i = 0; i + 1 < uniq.size(); ++i) {
    const double a = uniq[i], c = uniq[i + 1];
    const int n = std::max(1, static_cast<int>(std::ceil((c - a) / h_max - 1e-9)));
    for (int k = 0; k < n; ++k) stations.push_back(a + (c - a) * k / n);
  }
  stations.push_back(L);
  return stations;
}

namespace {

// The DOFs per station (deflection, fore and aft slope: two slopes at a joint) and the
// joints' stations.
void number_dofs(const Structure& s, BeamModel& b) {
  const int ns = static_cast<int>(b.station_m.size());
  std::vector<int> joint_at(ns, -1);
  for (std::size_t j = 0; j < s.joints.size(); ++j) {
    const int i = b.station_index(s.joints[j].x_m);
    joint_at[i] = static_cast<int>(j);
    b.joint_station.push_back(i);
  }
  int next = 0;
  b.w_dof.resize(ns);
  b.theta_fore_dof.resize(ns);
  b.theta_aft_dof.resize(ns);
  for (int i = 0; i < ns; ++i) {
    b.w_dof[i] = next++;
    b.theta_fore_dof[i] = next++;
    b.theta_aft_dof[i] = joint_at[i] >= 0 ? next++ : b.theta_fore_dof[i];
  }
  b.stiffness = Eigen::MatrixXd::Zero(next, next);
  b.mass_translational = Eigen::MatrixXd::Zero(next, next);
  b.rotary_roll = Eigen::VectorXd::Zero(next);
}

// The elements' stiffness (none for a rigid segment's) and consistent mass; returns which
// elements are rigid.
std::vector<char> assemble_elements(const Structure& s, Plane plane, BeamModel& b) {
  const int ns = static_cast<int>(b.station_m.size());
  std::size_t seg = 0;
  std::vector<char> rigid_element(ns > 0 ? ns - 1 : 0, 0);
  for (int i = 0; i + 1 < ns; ++i) {
    const double x0 = b.station_m[i], x1 = b.station_m[i + 1], l = x1 - x0;
    const double mid = 0.5 * (x0 + x1);
    while (seg + 1 < s.segments.size() && mid > s.segments[seg].x_end_m) ++seg;
    b.element_segment.push_back(static_cast<int>(seg));
    const BeamSegment& g = s.segments[seg];
    const double ei = plane == Plane::pitch ? g.ei_y_n_m2 : g.ei_z_n_m2;
    const int idx[4] = {b.w_dof[i], b.theta_aft_dof[i], b.w_dof[i + 1], b.theta_fore_dof[i + 1]};
    rigid_element[i] = g.rigid ? 1 : 0;
    const Eigen::Matrix4d ke = g.rigid ? Eigen::Matrix4d::Zero() : element_stiffness(ei, l);
    const Eigen::Matrix4d me = element_consistent_mass(g.mass_per_length_kg_m, l);
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) {
        b.stiffness(idx[r], idx[c]) += ke(r, c);
        b.mass_translational(idx[r], idx[c]) += me(r, c);
      }
  }
  return rigid_element;
}

// u = T u_r with rigid elements: a sweep from the nose, where each DOF is a new independent
// one or (across a rigid element) the rigid-body continuation of the node before it.
void rigid_map(const std::vector<char>& rigid_element, BeamModel& b) {
  if (std::find(rigid_element.begin(), rigid_element.end(), 1) == rigid_element.end()) return;
  const int n = b.dofs(), ns = static_cast<int>(b.station_m.size());
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(n, n);
  int r = 0;
  auto fresh = [&](int dof) { T(dof, r++) = 1.0; };
  fresh(b.w_dof[0]);
  fresh(b.theta_fore_dof[0]);
  if (b.theta_aft_dof[0] != b.theta_fore_dof[0]) fresh(b.theta_aft_dof[0]);
  for (int i = 0; i + 1 < ns; ++i) {
    const int w0 = b.w_dof[i], t0 = b.theta_aft_dof[i], w1 = b.w_dof[i + 1], t1 = b.theta_fore_dof[i + 1];
    if (rigid_element[i]) {
      T.row(w1) = T.row(w0) + (b.station_m[i + 1] - b.station_m[i]) * T.row(t0);
      T.row(t1) = T.row(t0);
    } else {
      fresh(w1);
      fresh(t1);
    }
    if (b.theta_aft_dof[i + 1] != t1) fresh(b.theta_aft_dof[i + 1]);  // a joint: its own rotation
  }
  b.rigid_map = T.leftCols(r);
}

// The joint springs between the fore and aft slopes, and the blocks lumped at their nodes.
void joints_and_blocks(const Structure& s, Plane plane, BeamModel& b) {
  for (std::size_t j = 0; j < s.joints.size(); ++j) {
    const int i = b.joint_station[j];
    const double k = plane == Plane::pitch ? s.joints[j].k_y_n_m_rad : s.joints[j].k_z_n_m_rad;
    const int f = b.theta_fore_dof[i], a = b.theta_aft_dof[i];
    b.stiffness(f, f) += k;
    b.stiffness(a, a) += k;
    b.stiffness(f, a) -= k;
    b.stiffness(a, f) -= k;
  }
  b.mass = b.mass_translational;
  for (const auto& blk : s.blocks) {
    const int i = b.station_index(blk.x_m);
    b.block_station.push_back(i);
    b.mass_translational(b.w_dof[i], b.w_dof[i]) += blk.mass_kg;
    b.mass(b.w_dof[i], b.w_dof[i]) += blk.mass_kg;
    b.mass(b.theta_dof(i), b.theta_dof(i)) += blk.pitch_inertia_kg_m2;
    b.rotary_roll(b.theta_dof(i)) += blk.roll_inertia_kg_m2;
  }
}

}  // namespace

BeamModel build_beam(const Structure& s, Plane plane, const BeamOptions& o, const std::vector<double>& extra) {
  BeamModel b;
  b.station_m = beam_stations(s, o, extra);
  number_dofs(s, b);
  rigid_map(assemble_elements(s, plane, b), b);
  joints_and_blocks(s, plane, b);
  return b;
}

double stiffness_contrast(const Structure& s, const BeamModel& b) {
  if (s.joints.empty()) return 0.0;
  double k_min = std::numeric_limits<double>::infinity();
  for (const auto& j : s.joints) k_min = std::min({k_min, j.k_y_n_m_rad, j.k_z_n_m_rad});
  double element_max = 0.0;
  for (std::size_t i = 0; i + 1 < b.station_m.size(); ++i) {
    const double l = b.station_m[i + 1] - b.station_m[i];
    const BeamSegment& g = s.segments[b.element_segment[i]];
    if (!g.rigid) element_max = std::max(element_max, std::max(g.ei_y_n_m2, g.ei_z_n_m2) / l);
  }
  return element_max / k_min;
}

RigidProperties rigid_properties(const BeamModel& b) {
  const int n = b.dofs();
  const int ns = static_cast<int>(b.station_m.size());
  Eigen::VectorXd t = Eigen::VectorXd::Zero(n), r = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < ns; ++i) {
    t(b.w_dof[i]) = 1.0;
    r(b.w_dof[i]) = b.station_m[i];
    r(b.theta_fore_dof[i]) = 1.0;
    r(b.theta_aft_dof[i]) = 1.0;
  }
  RigidProperties p;
  p.mass_kg = t.dot(b.mass * t);
  p.x_cg_m = t.dot(b.mass * r) / p.mass_kg;
  r -= p.x_cg_m * t;
  p.pitch_inertia_kg_m2 = r.dot(b.mass * r);
  p.shapes.resize(n, 2);
  p.shapes.col(0) = t;
  p.shapes.col(1) = r;
  return p;
}

}  // namespace rollres::core::flex
