#include "core/flex/aeroelastic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "core/flex/five_point_mass.hpp"
#include "core/flex/slop.hpp"
#include "core/format.hpp"

namespace rollres::core::flex {

const char* to_string(FlexStatus s) {
  switch (s) {
    case FlexStatus::ok: return "ok";
    case FlexStatus::divergence: return "divergence";
    case FlexStatus::slop_not_settled: return "slop_not_settled";
    case FlexStatus::cancelled: return "cancelled";
  }
  return "unknown";
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const cplx kI(0.0, 1.0);

std::string num(double v) { return format_number(v, 6); }

// Smallest positive real s with det(B - s C) = 0, i.e. 1 / the largest positive real
// eigenvalue of B^-1 C; +inf when there is none.
double critical_multiplier(const Eigen::MatrixXd& B, const Eigen::MatrixXd& C) {
  if (C.size() == 0 || C.cwiseAbs().maxCoeff() == 0.0) return kInf;
  Eigen::FullPivLU<Eigen::MatrixXd> lu(B);
  if (!lu.isInvertible()) return 0.0;
  const Eigen::MatrixXd X = lu.solve(C);
  Eigen::EigenSolver<Eigen::MatrixXd> es(X, false);
  double mu_max = 0.0;
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) {
    const std::complex<double> mu = es.eigenvalues()(i);
    if (mu.real() > 0 && std::fabs(mu.imag()) <= 1e-9 * std::abs(mu)) mu_max = std::max(mu_max, mu.real());
  }
  return mu_max > 0 ? 1.0 / mu_max : kInf;
}

}  // namespace

bool FlexModel::stop_requested() const { return o_.cancel && o_.cancel->load(std::memory_order_relaxed); }

FlexCorrection FlexModel::cancelled_correction() {
  FlexCorrection out;
  out.status = FlexStatus::cancelled;
  out.message = "the FLEXCOR solution was cancelled before it finished";
  return out;
}

// Per-plane operators at one flight condition.
struct FlexModel::PlaneSolve {
  const PlaneModes* pm = nullptr;
  Eigen::PartialPivLU<Eigen::MatrixXd> e_lu;
};

FlexModel::LoadStations FlexModel::load_stations(const Structure& s, double diameter_m, double nozzle_x_m) {
  const double L = s.length_m();
  LoadStations ls;
  ls.nozzle_x_m = std::clamp(nozzle_x_m, 0.0, L);
  // Reconstructed default distribution: a nose lump at 1.4 d (the c.p. of a 3-calibre
  // ogive, 0.466 of its length) and a fin lump half a calibre from the base; weights
  // follow from C_Na and x_cp at each condition (normal_force_lumps).
  ls.lump_nose_x_m = std::min(1.4 * diameter_m, 0.25 * L);
  ls.lump_aft_x_m = std::max(L - 0.5 * diameter_m, 0.75 * L);
  ls.nodes = {ls.nozzle_x_m, s.trim_station_m};
  if (s.normal_force.x_m.empty()) {
    ls.nodes.push_back(ls.lump_nose_x_m);
    ls.nodes.push_back(ls.lump_aft_x_m);
  } else {
    for (double x : s.normal_force.x_m) ls.nodes.push_back(x);
  }
  return ls;
}

int FlexModel::mesh_elements(const Structure& s, const FlexOptions& o, double diameter_m, double nozzle_x_m) {
  return static_cast<int>(beam_stations(s, o.beam, load_stations(s, diameter_m, nozzle_x_m).nodes).size()) - 1;
}

FlexModel::FlexModel(const Structure& s, const FlexOptions& o, double diameter_m, double nozzle_x_m)
    : s_(s), o_(o), diameter_m_(diameter_m) {
  const LoadStations ls = load_stations(s_, diameter_m, nozzle_x_m);
  nozzle_x_m_ = ls.nozzle_x_m;
  lump_nose_x_m_ = ls.lump_nose_x_m;
  lump_aft_x_m_ = ls.lump_aft_x_m;
  const std::vector<double>& extra = ls.nodes;
  auto stop = [&] { return cancelled_ = o_.cancel && o_.cancel->load(std::memory_order_relaxed); };
  pitch_.beam = build_beam(s_, Plane::pitch, o_.beam, extra);
  if (stop()) return;
  pitch_.modes = free_free_modes(pitch_.beam, o_.elastic_modes);
  yaw_.beam = build_beam(s_, Plane::yaw, o_.beam, extra);
  // An axisymmetric structure has the same modes in both planes: solve once.
  if (yaw_.beam.stiffness == pitch_.beam.stiffness) yaw_.modes = pitch_.modes;
  else if (stop()) return;
  else yaw_.modes = free_free_modes(yaw_.beam, o_.elastic_modes);
  for (PlaneModes* pm : {&pitch_, &yaw_}) {
    pm->centrifugal = pm->beam.mass;
    pm->centrifugal.diagonal() -= pm->beam.rotary_roll;  // p^2 (M - gyroscopic roll inertia)
    if (!o_.centrifugal) pm->centrifugal.setZero();
    const Eigen::MatrixXd& Phi = pm->modes.shapes;
    pm->centrifugal_modal = Phi.transpose() * pm->centrifugal * Phi;
    const Eigen::MatrixXd& R = pm->modes.rigid.shapes;
    const Eigen::MatrixXd MR = pm->beam.mass * R;
    pm->rigid_projector = R * (R.transpose() * MR).ldlt().solve(MR.transpose());
  }
  // The axial load depends on the mass along the axis only: the same in both planes.
  axial_ = axial_load_shares(pitch_.beam, nozzle_x_m_);
  for (PlaneModes* pm : {&pitch_, &yaw_}) {
    const Eigen::MatrixXd& Phi = pm->modes.shapes;
    if (!o_.geometric_stiffness) {
      pm->geometric_thrust_modal = pm->geometric_drag_modal = Eigen::MatrixXd::Zero(Phi.cols(), Phi.cols());
      continue;
    }
    pm->geometric_thrust = geometric_stiffness(pm->beam, axial_.per_thrust);
    pm->geometric_drag = geometric_stiffness(pm->beam, axial_.per_drag);
    pm->geometric_thrust_modal = Phi.transpose() * pm->geometric_thrust * Phi;
    pm->geometric_drag_modal = Phi.transpose() * pm->geometric_drag * Phi;
  }
}

std::vector<FlexModel::Lump> FlexModel::normal_force_lumps(const FlightCondition& fc) const {
  std::vector<Lump> out;
  if (!default_distribution()) {
    double w = 0.0;
    for (double x : s_.normal_force.weight) w += x;
    for (std::size_t i = 0; i < s_.normal_force.x_m.size(); ++i)
      out.push_back({s_.normal_force.x_m[i], fc.c_n_alpha * s_.normal_force.weight[i] / w});
    return out;
  }
  const double xn = lump_nose_x_m_, xa = lump_aft_x_m_;
  const double xcp = std::clamp(fc.x_cp_m, xn, xa);
  const double c_aft = fc.c_n_alpha * (xcp - xn) / (xa - xn);
  out.push_back({xn, fc.c_n_alpha - c_aft});
  out.push_back({xa, c_aft});
  return out;
}

FlexCorrection FlexModel::correct(const FlightCondition& fc, const Asymmetries& as, const RigidState& g,
                                  const std::vector<PointLoad>& extra, bool with_slop) const {
  FlexCorrection out;
  if (cancelled_ || stop_requested()) return cancelled_correction();
  const BeamModel& mesh = pitch_.beam;  // the two planes share stations and DOF layout
  const int n = mesh.dofs();
  const int ns = static_cast<int>(mesh.station_m.size());
  const double qA = fc.qbar_pa * fc.area_m2, d = fc.diameter_m, V = fc.velocity_m_s;
  const double x_cg = fc.x_cg_m, p = g.p_rad_s, T = fc.thrust_n;
  std::vector<Lump> lumps = normal_force_lumps(fc);
  // Flexible fins: the fin lump's lift per unit root incidence is e times the rigid fin's.
  if (o_.fins && !lumps.empty()) {
    out.fins = fin_effect(*o_.fins, fc.mach, fc.qbar_pa);
    Lump& fin = *std::max_element(lumps.begin(), lumps.end(), [](const Lump& a, const Lump& b) { return a.x_m < b.x_m; });
    out.fin_x_m = fin.x_m;
    out.fin_c_n_alpha = fin.c_n_alpha;
    if (out.fins->applied) fin.c_n_alpha *= out.fins->lift;
  }
  const int nozzle = mesh.station_index(nozzle_x_m_);
  const int trim = mesh.station_index(s_.trim_station_m);
  const double xi_n = mesh.station_m[nozzle] - x_cg;

  // Stiffness operators (real, identical layout in both planes; sparse: one entry per load
  // point) and [F]: (lateral force, G about x_cg) per unit displacement.
  struct Entry {
    int row, col;
    double per_unit;  // aero: per Pa of qbar; thrust: absolute
  };
  std::vector<Entry> aero_entries, thrust_entries;
  Eigen::MatrixXd fmap = Eigen::MatrixXd::Zero(2, n);
  for (const Lump& l : lumps) {
    const int j = mesh.station_index(l.x_m);
    if (o_.aero_stiffness) aero_entries.push_back({mesh.w_dof[j], mesh.theta_dof(j), -fc.area_m2 * l.c_n_alpha});
    fmap(0, mesh.theta_dof(j)) -= qA * l.c_n_alpha;
    fmap(1, mesh.theta_dof(j)) -= qA * l.c_n_alpha * (mesh.station_m[j] - x_cg);
  }
  if (o_.follower_thrust && T != 0.0) {
    thrust_entries.push_back({mesh.w_dof[nozzle], mesh.theta_dof(nozzle), -T});
    fmap(0, mesh.theta_dof(nozzle)) -= T;
    fmap(1, mesh.theta_dof(nozzle)) -= T * xi_n;
    fmap(1, mesh.w_dof[nozzle]) += T;  // thrust line displaced by u_n: G = T u_n
  }
  auto modal = [](const std::vector<Entry>& es, const Eigen::MatrixXd& Phi) {
    Eigen::MatrixXd G = Eigen::MatrixXd::Zero(Phi.cols(), Phi.cols());
    for (const Entry& e : es) G.noalias() += e.per_unit * Phi.row(e.row).transpose() * Phi.row(e.col);
    return G;
  };
  const double drag = fc.c_a * qA;  // axial aerodynamic force, at the nose (axial_load.hpp)
  const bool geometric = o_.geometric_stiffness;
  out.axial_x_m = axial_.x_mid_m;
  out.axial_compression_n = axial_.compression_n(T, drag);
  // The loads of a displacement u in one plane:
  // (qbar G_aero + p^2 G_cent + G_thrust + T K_G,T + D K_G,D) u.
  auto load_of = [&](const PlaneModes& pm, const Eigen::VectorXd& u) {
    Eigen::VectorXd f = (p * p) * (pm.centrifugal * u);
    for (const Entry& e : aero_entries) f(e.row) += fc.qbar_pa * e.per_unit * u(e.col);
    for (const Entry& e : thrust_entries) f(e.row) += e.per_unit * u(e.col);
    if (geometric) f += T * (pm.geometric_thrust * u) + drag * (pm.geometric_drag * u);
    return f;
  };

  // Constant and per-unit-gamma loads (complex: y + i z; forces on u, G on theta).
  auto rigid_aero = [&](cplx xi, cplx wc) {
    Eigen::VectorXcd f = Eigen::VectorXcd::Zero(n);
    for (const Lump& l : lumps) {
      const int j = mesh.station_index(l.x_m);
      const double arm = mesh.station_m[j] - x_cg;
      f(mesh.w_dof[j]) += -qA * l.c_n_alpha * (xi + (V > 0 ? wc * arm / V : cplx(0.0)));
    }
    return f;
  };
  const Eigen::VectorXd rot = pitch_.modes.rigid.shapes.col(1);
  // The coning load -m i p w_c (x - x_cg) is M times the rigid rotation: orthogonal to the
  // elastic modes (it is carried by inertia relief); kept for completeness.
  auto coning = [&](double pp, cplx wc) -> Eigen::VectorXcd {
    return (-kI * pp * wc) * (mesh.mass * rot).cast<cplx>();
  };
  auto unbalance = [&](double pp) {
    Eigen::VectorXcd f = Eigen::VectorXcd::Zero(n);
    const double r5 = s_.five_point_radius_m > 0 ? s_.five_point_radius_m : 0.5 * diameter_m_;
    for (std::size_t k = 0; k < s_.blocks.size(); ++k) {
      const MassBlock& b = s_.blocks[k];
      // omega x (omega x r) of the five points at spin p: p^2 (y, z) m each.
      const FivePointMass fp = five_point_mass(b.mass_kg, b.sigma_y_kg_m, b.sigma_z_kg_m, 0.5 * b.roll_inertia_kg_m2,
                                               0.5 * b.roll_inertia_kg_m2, r5);
      cplx sum = 0.0;
      for (const PointMass& pt : fp.points) sum += pt.mass_kg * cplx(pt.y_m, pt.z_m);
      f(mesh.w_dof[mesh.block_station[k]]) += pp * pp * sum;
    }
    return f;
  };
  Eigen::VectorXcd f_const = unbalance(p);
  {
    const cplx eps = std::polar(as.thrust_misalignment_rad, as.thrust_misalignment_angle_rad);
    f_const(mesh.w_dof[nozzle]) += T * eps;
    f_const(mesh.theta_dof(nozzle)) += T * std::polar(as.nozzle_offset_m, as.nozzle_offset_angle_rad);
    f_const(mesh.theta_dof(trim)) += qA * d * as.c_m0 * std::polar(1.0, as.c_m0_angle_rad);  // G0 = i M_c0
    for (const PointLoad& pl : extra) {
      const int j = mesh.station_index(pl.x_m);
      f_const(mesh.w_dof[j]) += pl.force_n;
      f_const(mesh.theta_dof(j)) += kI * pl.moment_nm;
    }
  }
  const cplx xi0 = g.xi(), wc0 = g.w_c();
  const Eigen::VectorXcd f_state = rigid_aero(xi0, wc0) + coning(p, wc0);
  std::array<Eigen::VectorXcd, 5> f_unit = {
      rigid_aero(kI, 0.0),           // alpha
      rigid_aero(-1.0, 0.0),         // -beta
      coning(1.0, wc0) + 2.0 * p * unbalance(1.0),  // p: d/dp of the coning and p^2 sigma loads
      rigid_aero(0.0, kI) + coning(p, kI),    // q
      rigid_aero(0.0, -1.0) + coning(p, -1.0)  // r
  };

  // Per-plane factorization.
  PlaneSolve ps[2];  // 0: yaw (real part), 1: pitch (imaginary part)
  double crit_q = kInf, crit_p = kInf, crit_t = kInf;  // crit_t: a multiple of the thrust
  std::string crit_plane_q, crit_plane_p, crit_plane_t;
  for (int k = 0; k < 2; ++k) {
    if (stop_requested()) return cancelled_correction();
    const PlaneModes& pm = k == 0 ? yaw_ : pitch_;
    const Eigen::MatrixXd& Phi = pm.modes.shapes;
    const Eigen::Index m = Phi.cols();
    Eigen::VectorXd kd(m);
    for (Eigen::Index i = 0; i < m; ++i) kd(i) = pm.modes.generalized_stiffness(static_cast<int>(i));
    const Eigen::MatrixXd Ga = modal(aero_entries, Phi);
    const Eigen::MatrixXd& Gc = pm.centrifugal_modal;
    const Eigen::MatrixXd Gt = modal(thrust_entries, Phi);
    const Eigen::MatrixXd Kd = kd.asDiagonal();
    // K_G: the thrust part is constant, the drag part scales with qbar like the aero stiffness.
    const Eigen::MatrixXd& GgT = pm.geometric_thrust_modal;
    const Eigen::MatrixXd& GgD = pm.geometric_drag_modal;
    const Eigen::MatrixXd Gq = Ga + (fc.c_a * fc.area_m2) * GgD;  // per Pa of qbar
    const double sq = critical_multiplier(Kd - p * p * Gc - Gt - T * GgT, Gq);  // critical qbar
    const double sp = critical_multiplier(Kd - fc.qbar_pa * Gq - Gt - T * GgT, Gc);  // critical p^2
    // The thrust terms scale together with T: the multiple of T at which E turns singular.
    const double st = T != 0.0 ? critical_multiplier(Kd - fc.qbar_pa * Gq - p * p * Gc, Gt + T * GgT) : kInf;
    const char* name = k == 0 ? "yaw" : "pitch";
    if (sq < crit_q) crit_q = sq, crit_plane_q = name;
    if (sp < crit_p * crit_p) crit_p = std::sqrt(sp), crit_plane_p = name;
    if (st < crit_t) crit_t = st, crit_plane_t = name;
    ps[k].pm = &pm;
    ps[k].e_lu.compute(Kd - fc.qbar_pa * Gq - p * p * Gc - Gt - T * GgT);
  }
  out.critical_qbar_pa = crit_q;
  out.critical_p_rad_s = crit_p;
  out.critical_thrust_n = crit_t * std::fabs(T);
  if (crit_t <= 1.0) {
    out.status = FlexStatus::divergence;
    out.message = "E lost positive definiteness: thrust " + num(std::fabs(T)) + " N is past the critical thrust " +
                  num(out.critical_thrust_n) + " N (" + crit_plane_t + " plane); no corrections are returned past it";
    return out;
  }
  if (fc.qbar_pa >= crit_q || std::fabs(p) >= crit_p) {
    out.status = FlexStatus::divergence;
    out.message = fc.qbar_pa >= crit_q
                      ? "E lost positive definiteness: qbar " + num(fc.qbar_pa) + " Pa is past the divergence dynamic pressure " +
                            num(crit_q) + " Pa (" + crit_plane_q + " plane); no corrections are returned past it"
                      : "E lost positive definiteness: spin " + num(std::fabs(p)) + " rad/s is past the critical spin " +
                            num(crit_p) + " rad/s (" + crit_plane_p + " plane); no corrections are returned past it";
    return out;
  }

  // Solve one complex load set: u = Phi E^-1 Phi^T (f + G u_k) + u_k, per plane.
  auto solve = [&](const Eigen::VectorXcd& f, const Eigen::VectorXcd& uk) {
    Eigen::VectorXcd u(n);
    for (int k = 0; k < 2; ++k) {
      const Eigen::MatrixXd& Phi = ps[k].pm->modes.shapes;
      const Eigen::VectorXd fk = k == 0 ? Eigen::VectorXd(f.real()) : Eigen::VectorXd(f.imag());
      const Eigen::VectorXd ukk = k == 0 ? Eigen::VectorXd(uk.real()) : Eigen::VectorXd(uk.imag());
      const Eigen::VectorXd lam = ps[k].e_lu.solve(Phi.transpose() * (fk + load_of(*ps[k].pm, ukk)));
      const Eigen::VectorXd uu = Phi * lam + ukk;
      if (k == 0) u.real() = uu;
      else u.imag() = uu;
    }
    return u;
  };
  // (force, G) increments, complex.
  auto increments = [&](const Eigen::VectorXcd& u) {
    const cplx dF(fmap.row(0).dot(u.real()), fmap.row(0).dot(u.imag()));
    const cplx dG(fmap.row(1).dot(u.real()), fmap.row(1).dot(u.imag()));
    return std::pair<cplx, cplx>{dF, dG};
  };
  auto column = [&](const std::pair<cplx, cplx>& inc) {
    Eigen::Matrix<double, 6, 1> c = Eigen::Matrix<double, 6, 1>::Zero();
    const cplx dM = -kI * inc.second;  // M_c = -i G
    c(1) = inc.first.real();
    c(2) = inc.first.imag();
    c(4) = dM.real();
    c(5) = dM.imag();
    return c;
  };

  // Slop: kinks in the plane of each joint's bending moment, iterated.
  const std::size_t nj = s_.joints.size();
  std::vector<cplx> kinks(nj, 0.0);
  auto kink_pattern = [&](const std::vector<cplx>& kk) {
    const Eigen::VectorXcd uk = kink_shape(mesh, kk);
    // Mean axes: remove the kink pattern's rigid part (same M in both planes).
    const Eigen::MatrixXd& P = pitch_.rigid_projector;
    Eigen::VectorXcd rigid(n);
    rigid.real() = P * uk.real();
    rigid.imag() = P * uk.imag();
    return Eigen::VectorXcd(uk - rigid);
  };
  auto joint_moments = [&](const Eigen::VectorXcd& u_el) {
    std::vector<cplx> gm(nj);
    for (std::size_t j = 0; j < nj; ++j) {
      const int sj = mesh.joint_station[j];
      const int f = mesh.theta_fore_dof[sj], a = mesh.theta_aft_dof[sj];
      const cplx dth = u_el(a) - u_el(f);
      gm[j] = cplx(s_.joints[j].k_z_n_m_rad * dth.real(), s_.joints[j].k_y_n_m_rad * dth.imag());  // G form
    }
    return gm;
  };
  const Eigen::VectorXcd f_total = f_state + f_const;
  Eigen::VectorXcd u_k = Eigen::VectorXcd::Zero(n), u_total = solve(f_total, u_k);
  bool any_slop = false;
  for (const auto& j : s_.joints) any_slop = any_slop || j.slop_rad > 0;
  std::vector<cplx> g_joint = joint_moments(u_total - u_k);
  if (o_.slop && with_slop && any_slop) {
    bool settled = false;
    for (int it = 1; it <= o_.max_slop_iterations; ++it) {
      if (stop_requested()) return cancelled_correction();
      const SlopUpdate up = next_kinks(s_, g_joint, kinks);
      const double turn = up.max_turn_rad;
      const std::vector<cplx>& next = up.kinks;
      kinks = next;
      u_k = kink_pattern(kinks);
      u_total = solve(f_total, u_k);
      g_joint = joint_moments(u_total - u_k);
      out.slop_iterations = it;
      if (turn <= o_.slop_direction_tolerance_rad) {
        settled = true;
        break;
      }
    }
    if (!settled) {
      out.status = FlexStatus::slop_not_settled;
      out.message = "the slop kink pattern still changed after " + std::to_string(o_.max_slop_iterations) +
                    " iterations; the last pattern is reported";
    }
  }
  out.kink_rad = kinks;
  for (const cplx& gj : g_joint) out.joint_moment_nm.push_back(-kI * gj);

  // [F][E]^-1[A]: per unit rigid variable, at the operating point, without constants.
  for (int c = 0; c < 5; ++c) out.fea.col(c) = column(increments(solve(f_unit[c], Eigen::VectorXcd::Zero(n))));
  // [F][E]^-1{C}: the constants (asymmetries, unbalance, user loads) and the slop kinks.
  const Eigen::VectorXcd u_const = solve(f_const, u_k);
  const auto inc_const = increments(u_const);
  out.fec = column(inc_const);

  // Corrected derivatives and equivalent asymmetries.
  if (qA > 0) {
    out.d_c_n_alpha = -out.fea(2, 0) / qA;
    out.d_c_m_alpha = out.fea(4, 0) / (qA * d);
    out.d_c_mq = out.fea(4, 3) * V / (qA * d * d);
    // The aero part of the constant G (without the thrust terms) is the equivalent C_m0.
    const cplx g_thrust_const(T * (u_const(mesh.w_dof[nozzle]).real() - xi_n * u_const(mesh.theta_dof(nozzle)).real()),
                              T * (u_const(mesh.w_dof[nozzle]).imag() - xi_n * u_const(mesh.theta_dof(nozzle)).imag()));
    const cplx g_aero_const = o_.follower_thrust ? inc_const.second - g_thrust_const : inc_const.second;
    out.d_c_m0 = g_aero_const / (qA * d);
    // dC_A: the local normal loads tilted by the deflected axis, at the solved state.
    double dX = 0.0;
    for (const Lump& l : lumps) {
      const int j = mesh.station_index(l.x_m);
      const cplx th = u_total(mesh.theta_dof(j));
      const cplx F = -qA * l.c_n_alpha * (xi0 + (V > 0 ? wc0 * (mesh.station_m[j] - x_cg) / V : cplx(0.0)) + th);
      dX += (std::conj(F) * th).real();
    }
    out.d_c_a = -dX / qA;
    // The fins' own loss (the body's response to the reduced fin load is in fea above).
    if (out.fins && out.fins->applied) {
      const double loss = (out.fins->lift - 1.0) * out.fin_c_n_alpha;
      out.d_c_n_alpha += loss;
      out.d_c_m_alpha -= loss * (out.fin_x_m - x_cg) / d;  // C_ma = -C_Na (x - x_cg) / d per lump
      out.d_c_l_delta = (out.fins->lift - 1.0) * fc.c_l_delta;
      out.d_c_lp = (out.fins->roll - 1.0) * fc.c_lp;
    }
  }
  if (o_.follower_thrust && T != 0.0) {
    out.d_eps = -u_const(mesh.theta_dof(nozzle));
    out.d_nozzle_offset_m = u_const(mesh.w_dof[nozzle]);
  }
  for (int i = 0; i < ns; ++i) {
    out.station_m.push_back(mesh.station_m[i]);
    out.deflection_m.push_back(u_total(mesh.w_dof[i]));
    out.slope_rad.push_back(u_total(mesh.theta_dof(i)));
  }
  return out;
}

}  // namespace rollres::core::flex
