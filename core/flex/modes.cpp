#include "core/flex/modes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace rollres::core::flex {
namespace {

// A shift of the order of the fundamental elastic frequency keeps Omega^2 = 1/mu - sigma
// accurate to ~eps * (Omega^2 + sigma)^2 / (sigma Omega^2) over many decades.
double stiffness_scale(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M) {
  const double tk = K.diagonal().cwiseAbs().maxCoeff();
  const double tm = M.diagonal().cwiseAbs().maxCoeff();
  return tm > 0 ? tk / tm : 1.0;
}

}  // namespace

Eigenpairs generalized_eigen(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M, double sigma) {
  const Eigen::MatrixXd B = K + sigma * M;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(M, B, Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
  if (es.info() != Eigen::Success) throw std::runtime_error("generalized eigen-solve failed (K + sigma M not positive definite)");
  const Eigen::VectorXd& mu = es.eigenvalues();  // ascending
  const double mu_max = mu.cwiseAbs().maxCoeff();
  std::vector<int> keep;
  for (int i = static_cast<int>(mu.size()) - 1; i >= 0; --i)
    // Keep Omega^2 + sigma < 1e11 (Omega_rigid^2 + sigma): the rest are the massless
    // (infinite-frequency) directions, or beyond round-off.
    if (mu(i) > 1e-11 * mu_max) keep.push_back(i);  // descending mu = ascending Omega^2
  Eigenpairs out;
  out.omega_squared.resize(static_cast<Eigen::Index>(keep.size()));
  out.vectors.resize(K.rows(), static_cast<Eigen::Index>(keep.size()));
  for (std::size_t k = 0; k < keep.size(); ++k) {
    const Eigen::Index c = static_cast<Eigen::Index>(k);
    out.omega_squared(c) = 1.0 / mu(keep[k]) - sigma;
    Eigen::VectorXd v = es.eigenvectors().col(keep[k]);
    const double gm = v.dot(M * v);
    out.vectors.col(c) = v / std::sqrt(gm);
  }
  return out;
}

ModeSet free_free_modes(const BeamModel& b, int max_elastic) {
  ModeSet ms;
  ms.rigid = rigid_properties(b);
  if (!(ms.rigid.mass_kg > 0) || !(ms.rigid.pitch_inertia_kg_m2 > 0))
    throw std::runtime_error("free_free_modes: the structure needs mass at two stations at least");
  // With rigid segments the eigen-problem is posed on the independent DOFs, u = T u_r:
  // K_r = T^T K T, M_r = T^T M T, and the rigid shapes R = T R_r (R lies in T's range).
  const bool reduced = b.rigid_map.size() > 0;
  const Eigen::MatrixXd& T = b.rigid_map;
  Eigen::MatrixXd K_r, M_r;
  if (reduced) {
    K_r = T.transpose() * b.stiffness * T;
    M_r = T.transpose() * b.mass * T;
  }
  const Eigen::MatrixXd& K = reduced ? K_r : b.stiffness;
  const Eigen::MatrixXd& M = reduced ? M_r : b.mass;
  // The shift: the fundamental elastic Omega^2, estimated by a few steps of inverse
  // iteration on the mean-axis (bordered) static problem [K  MR; (MR)^T 0], which is
  // regular although K is singular; one generalized solve with that shift is then accurate
  // over many decades of Omega^2 about sigma.
  const Eigen::MatrixXd R = reduced ? Eigen::MatrixXd((T.transpose() * T).ldlt().solve(T.transpose() * ms.rigid.shapes))
                                    : ms.rigid.shapes;
  const Eigen::MatrixXd MR = M * R;
  const Eigen::MatrixXd RtMR = R.transpose() * MR;
  auto project = [&](Eigen::VectorXd& v) { v -= R * RtMR.ldlt().solve(MR.transpose() * v); };
  const Eigen::Index n = K.rows();
  double sigma = 1e-3 * stiffness_scale(K, M);
  {
    Eigen::MatrixXd bordered = Eigen::MatrixXd::Zero(n + 2, n + 2);
    bordered.topLeftCorner(n, n) = K;
    bordered.topRightCorner(n, 2) = MR;
    bordered.bottomLeftCorner(2, n) = MR.transpose();
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(bordered);
    Eigen::VectorXd x(n);
    for (Eigen::Index i = 0; i < n; ++i) x(i) = static_cast<double>((i * 7919) % 13) - 6.0;  // deterministic start
    project(x);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + 2);
    for (int it = 0; it < 6; ++it) {
      rhs.head(n) = M * x;
      x = lu.solve(rhs).head(n);
      const double nx = x.norm();
      if (!(nx > 0) || !std::isfinite(nx)) break;
      x /= nx;
    }
    const double mass = x.dot(M * x), stiff = x.dot(K * x);
    if (mass > 0 && stiff > 0 && std::isfinite(stiff / mass)) sigma = stiff / mass;
  }
  Eigenpairs ep = generalized_eigen(K, M, sigma);
  if (ep.omega_squared.size() < 3) throw std::runtime_error("free_free_modes: fewer than one elastic mode");
  const Eigen::Index total = ep.omega_squared.size();
  const Eigen::Index n_el = max_elastic < 0 ? total - 2 : std::min<Eigen::Index>(max_elastic, total - 2);
  ms.shapes.resize(b.dofs(), n_el);
  const int ns = static_cast<int>(b.station_m.size());
  for (Eigen::Index k = 0; k < n_el; ++k) {
    Eigen::VectorXd vr = ep.vectors.col(k + 2);
    // Remove any rigid content left by round-off (mean axes: R^T M phi = 0).
    project(vr);
    Eigen::VectorXd v = reduced ? Eigen::VectorXd(T * vr) : vr;
    double umax = 0.0, nose = v(b.w_dof[0]);
    for (int i = 0; i < ns; ++i) umax = std::max(umax, std::fabs(v(b.w_dof[i])));
    if (umax == 0) umax = v.cwiseAbs().maxCoeff();
    v /= (nose < 0 ? -umax : umax);
    ms.shapes.col(k) = v;
    ms.omega_rad_s.push_back(std::sqrt(std::max(0.0, ep.omega_squared(k + 2))));
    ms.generalized_mass.push_back(v.dot(b.mass * v));
  }
  return ms;
}

TwistModes twist_modes(const Structure& s, const BeamOptions& o, int max_modes) {
  // Reuse the bending mesh (same stations); one twist DOF per station.
  const BeamModel mesh = build_beam(s, Plane::pitch, o);
  const int ns = static_cast<int>(mesh.station_m.size());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(ns, ns), J = Eigen::MatrixXd::Zero(ns, ns);
  for (int i = 0; i + 1 < ns; ++i) {
    const double l = mesh.station_m[i + 1] - mesh.station_m[i];
    const BeamSegment& g = s.segments[mesh.element_segment[i]];
    const double k = g.gj_n_m2 / l, jm = g.roll_inertia_per_length_kg_m * l / 6.0;
    K(i, i) += k; K(i + 1, i + 1) += k; K(i, i + 1) -= k; K(i + 1, i) -= k;
    J(i, i) += 2 * jm; J(i + 1, i + 1) += 2 * jm; J(i, i + 1) += jm; J(i + 1, i) += jm;
  }
  for (std::size_t k = 0; k < s.blocks.size(); ++k) J(mesh.block_station[k], mesh.block_station[k]) += s.blocks[k].roll_inertia_kg_m2;
  TwistModes tm;
  tm.station_m = mesh.station_m;
  if (!(J.diagonal().sum() > 0)) return tm;  // no roll inertia given: no twist modes
  const double sigma = 1e-3 * stiffness_scale(K, J);
  const Eigenpairs ep = generalized_eigen(K, J, sigma);
  const Eigen::Index total = ep.omega_squared.size();
  const Eigen::Index n = max_modes < 0 ? total - 1 : std::min<Eigen::Index>(max_modes, total - 1);
  if (n <= 0) return tm;
  tm.shapes.resize(ns, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    Eigen::VectorXd v = ep.vectors.col(k + 1);
    const double m = v.cwiseAbs().maxCoeff();
    v /= (v(0) < 0 ? -m : m);
    tm.shapes.col(k) = v;
    tm.omega_rad_s.push_back(std::sqrt(std::max(0.0, ep.omega_squared(k + 1))));
    tm.generalized_inertia.push_back(v.dot(J * v));
  }
  return tm;
}

}  // namespace rollres::core::flex
