#include "core/flex/aeroelastic.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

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

// One correct() call (docs/physics.md §6 and Appendix A), in named steps: the operators at
// the flight condition (lumps, stiffness entries, [F]), the loads (constant and per unit
// rigid variable), the per-plane factorization of E with the critical values, the slop
// iteration, and the outputs. Complex vectors carry the yaw plane in the real part and the
// pitch plane in the imaginary part.
class FlexModel::CorrectionProblem {
 public:
  CorrectionProblem(const FlexModel& model, const FlightCondition& fc, const Asymmetries& as, const RigidState& g,
                    FlexCorrection& out);

  void build_operators();
  void build_loads(const std::vector<PointLoad>& extra);
  enum class Factored { ok, divergence, cancelled };
  Factored factor();
  bool slop_iterate(bool with_slop);  // false: cancelled
  void influence_columns();           // [F][E]^-1[A] and [F][E]^-1{C}
  void derivatives();
  void deflection();

 private:
  // A stiffness entry: load at `row` per unit displacement at `col` (sparse: one per load point).
  struct Entry {
    int row, col;
    double per_unit;  // aero: per Pa of qbar; thrust: absolute
  };
  struct PlaneSolve {
    const PlaneModes* pm = nullptr;
    Eigen::PartialPivLU<Eigen::MatrixXd> e_lu;
  };

  static Eigen::MatrixXd modal(const std::vector<Entry>& es, const Eigen::MatrixXd& Phi);
  Eigen::VectorXd load_of(const PlaneModes& pm, const Eigen::VectorXd& u) const;
  Eigen::VectorXcd rigid_aero(cplx xi, cplx wc) const;
  Eigen::VectorXcd coning(double pp, cplx wc) const;
  Eigen::VectorXcd unbalance(double pp) const;
  Eigen::VectorXcd solve(const Eigen::VectorXcd& f, const Eigen::VectorXcd& uk) const;
  std::pair<cplx, cplx> increments(const Eigen::VectorXcd& u) const;
  static Eigen::Matrix<double, 6, 1> column(const std::pair<cplx, cplx>& inc);
  Eigen::VectorXcd kink_pattern(const std::vector<cplx>& kk) const;
  std::vector<cplx> joint_moments(const Eigen::VectorXcd& u_el) const;
  void record_critical(int plane, double sq, double sp, double st);

  const FlexModel& m_;
  const FlightCondition& fc_;
  const Asymmetries& as_;
  FlexCorrection& out_;
  const BeamModel& mesh_;  // the two planes share stations and DOF layout
  const int n_;
  const double qA_, d_, V_, x_cg_, p_, T_;
  const cplx xi0_, wc0_;
  std::vector<Lump> lumps_;
  int nozzle_ = 0, trim_ = 0;
  double xi_n_ = 0.0, drag_ = 0.0;
  std::vector<Entry> aero_entries_, thrust_entries_;
  Eigen::MatrixXd fmap_;  // [F]: (lateral force, G about x_cg) per unit displacement
  Eigen::VectorXcd f_const_, f_state_;
  std::array<Eigen::VectorXcd, 5> f_unit_;
  PlaneSolve ps_[2];  // 0: yaw (real part), 1: pitch (imaginary part)
  double crit_q_ = kInf, crit_p_ = kInf, crit_t_ = kInf;  // crit_t: a multiple of the thrust
  std::string crit_plane_q_, crit_plane_p_, crit_plane_t_;
  std::vector<cplx> kinks_;
  Eigen::VectorXcd u_k_, u_total_, u_const_;
  std::vector<cplx> g_joint_;
};

FlexModel::CorrectionProblem::CorrectionProblem(const FlexModel& model, const FlightCondition& fc, const Asymmetries& as,
                                                const RigidState& g, FlexCorrection& out)
    : m_(model), fc_(fc), as_(as), out_(out), mesh_(model.pitch_.beam), n_(mesh_.dofs()),
      qA_(fc.qbar_pa * fc.area_m2), d_(fc.diameter_m), V_(fc.velocity_m_s), x_cg_(fc.x_cg_m), p_(g.p_rad_s),
      T_(fc.thrust_n), xi0_(g.xi()), wc0_(g.w_c()) {}

// The lumps (with the fins' effectiveness), the stiffness entries and [F].
void FlexModel::CorrectionProblem::build_operators() {
  lumps_ = m_.normal_force_lumps(fc_);
  // Flexible fins: the fin lump's lift per unit root incidence is e times the rigid fin's.
  if (m_.o_.fins && !lumps_.empty()) {
    out_.fins = fin_effect(*m_.o_.fins, fc_.mach, fc_.qbar_pa);
    Lump& fin = *std::max_element(lumps_.begin(), lumps_.end(), [](const Lump& a, const Lump& b) { return a.x_m < b.x_m; });
    out_.fin_x_m = fin.x_m;
    out_.fin_c_n_alpha = fin.c_n_alpha;
    if (out_.fins->applied) fin.c_n_alpha *= out_.fins->lift;
  }
  nozzle_ = mesh_.station_index(m_.nozzle_x_m_);
  trim_ = mesh_.station_index(m_.s_.trim_station_m);
  xi_n_ = mesh_.station_m[nozzle_] - x_cg_;
  fmap_ = Eigen::MatrixXd::Zero(2, n_);
  for (const Lump& l : lumps_) {
    const int j = mesh_.station_index(l.x_m);
    if (m_.o_.aero_stiffness) aero_entries_.push_back({mesh_.w_dof[j], mesh_.theta_dof(j), -fc_.area_m2 * l.c_n_alpha});
    fmap_(0, mesh_.theta_dof(j)) -= qA_ * l.c_n_alpha;
    fmap_(1, mesh_.theta_dof(j)) -= qA_ * l.c_n_alpha * (mesh_.station_m[j] - x_cg_);
  }
  if (m_.o_.follower_thrust && T_ != 0.0) {
    thrust_entries_.push_back({mesh_.w_dof[nozzle_], mesh_.theta_dof(nozzle_), -T_});
    fmap_(0, mesh_.theta_dof(nozzle_)) -= T_;
    fmap_(1, mesh_.theta_dof(nozzle_)) -= T_ * xi_n_;
    fmap_(1, mesh_.w_dof[nozzle_]) += T_;  // thrust line displaced by u_n: G = T u_n
  }
  drag_ = fc_.c_a * qA_;  // axial aerodynamic force, at the nose (axial_load.hpp)
  out_.axial_x_m = m_.axial_.x_mid_m;
  out_.axial_compression_n = m_.axial_.compression_n(T_, drag_);
}

Eigen::MatrixXd FlexModel::CorrectionProblem::modal(const std::vector<Entry>& es, const Eigen::MatrixXd& Phi) {
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(Phi.cols(), Phi.cols());
  for (const Entry& e : es) G.noalias() += e.per_unit * Phi.row(e.row).transpose() * Phi.row(e.col);
  return G;
}

// The loads of a displacement u in one plane:
// (qbar G_aero + p^2 G_cent + G_thrust + T K_G,T + D K_G,D) u.
Eigen::VectorXd FlexModel::CorrectionProblem::load_of(const PlaneModes& pm, const Eigen::VectorXd& u) const {
  Eigen::VectorXd f = (p_ * p_) * (pm.centrifugal * u);
  for (const Entry& e : aero_entries_) f(e.row) += fc_.qbar_pa * e.per_unit * u(e.col);
  for (const Entry& e : thrust_entries_) f(e.row) += e.per_unit * u(e.col);
  if (m_.o_.geometric_stiffness) f += T_ * (pm.geometric_thrust * u) + drag_ * (pm.geometric_drag * u);
  return f;
}

// Constant and per-unit-gamma loads (complex: y + i z; forces on u, G on theta).
Eigen::VectorXcd FlexModel::CorrectionProblem::rigid_aero(cplx xi, cplx wc) const {
  Eigen::VectorXcd f = Eigen::VectorXcd::Zero(n_);
  for (const Lump& l : lumps_) {
    const int j = mesh_.station_index(l.x_m);
    const double arm = mesh_.station_m[j] - x_cg_;
    f(mesh_.w_dof[j]) += -qA_ * l.c_n_alpha * (xi + (V_ > 0 ? wc * arm / V_ : cplx(0.0)));
  }
  return f;
}

// The coning load -m i p w_c (x - x_cg) is M times the rigid rotation: orthogonal to the
// elastic modes (it is carried by inertia relief); kept for completeness.
Eigen::VectorXcd FlexModel::CorrectionProblem::coning(double pp, cplx wc) const {
  const Eigen::VectorXd rot = m_.pitch_.modes.rigid.shapes.col(1);
  return (-kI * pp * wc) * (mesh_.mass * rot).cast<cplx>();
}

// omega x (omega x r) of the five points at spin pp: pp^2 (y, z) m each.
Eigen::VectorXcd FlexModel::CorrectionProblem::unbalance(double pp) const {
  Eigen::VectorXcd f = Eigen::VectorXcd::Zero(n_);
  const Structure& s = m_.s_;
  const double r5 = s.five_point_radius_m > 0 ? s.five_point_radius_m : 0.5 * m_.diameter_m_;
  for (std::size_t k = 0; k < s.blocks.size(); ++k) {
    const MassBlock& b = s.blocks[k];
    const FivePointMass fp = five_point_mass(b.mass_kg, b.sigma_y_kg_m, b.sigma_z_kg_m, 0.5 * b.roll_inertia_kg_m2,
                                             0.5 * b.roll_inertia_kg_m2, r5);
    cplx sum = 0.0;
    for (const PointMass& pt : fp.points) sum += pt.mass_kg * cplx(pt.y_m, pt.z_m);
    f(mesh_.w_dof[mesh_.block_station[k]]) += pp * pp * sum;
  }
  return f;
}

void FlexModel::CorrectionProblem::build_loads(const std::vector<PointLoad>& extra) {
  f_const_ = unbalance(p_);
  const cplx eps = std::polar(as_.thrust_misalignment_rad, as_.thrust_misalignment_angle_rad);
  f_const_(mesh_.w_dof[nozzle_]) += T_ * eps;
  f_const_(mesh_.theta_dof(nozzle_)) += T_ * std::polar(as_.nozzle_offset_m, as_.nozzle_offset_angle_rad);
  f_const_(mesh_.theta_dof(trim_)) += qA_ * d_ * as_.c_m0 * std::polar(1.0, as_.c_m0_angle_rad);  // G0 = i M_c0
  for (const PointLoad& pl : extra) {
    const int j = mesh_.station_index(pl.x_m);
    f_const_(mesh_.w_dof[j]) += pl.force_n;
    f_const_(mesh_.theta_dof(j)) += kI * pl.moment_nm;
  }
  f_state_ = rigid_aero(xi0_, wc0_) + coning(p_, wc0_);
  f_unit_ = {
      rigid_aero(kI, 0.0),                              // alpha
      rigid_aero(-1.0, 0.0),                            // -beta
      coning(1.0, wc0_) + 2.0 * p_ * unbalance(1.0),    // p: d/dp of the coning and p^2 sigma loads
      rigid_aero(0.0, kI) + coning(p_, kI),             // q
      rigid_aero(0.0, -1.0) + coning(p_, -1.0)          // r
  };
}

void FlexModel::CorrectionProblem::record_critical(int plane, double sq, double sp, double st) {
  const char* name = plane == 0 ? "yaw" : "pitch";
  if (sq < crit_q_) crit_q_ = sq, crit_plane_q_ = name;
  if (sp < crit_p_ * crit_p_) crit_p_ = std::sqrt(sp), crit_plane_p_ = name;
  if (st < crit_t_) crit_t_ = st, crit_plane_t_ = name;
}

// Per plane: E, its critical multipliers of qbar, p^2 and thrust, and its factorization.
FlexModel::CorrectionProblem::Factored FlexModel::CorrectionProblem::factor() {
  const double T = T_, p = p_, qbar = fc_.qbar_pa;
  for (int k = 0; k < 2; ++k) {
    if (m_.stop_requested()) return Factored::cancelled;
    const PlaneModes& pm = k == 0 ? m_.yaw_ : m_.pitch_;
    const Eigen::MatrixXd& Phi = pm.modes.shapes;
    const Eigen::Index m = Phi.cols();
    Eigen::VectorXd kd(m);
    for (Eigen::Index i = 0; i < m; ++i) kd(i) = pm.modes.generalized_stiffness(static_cast<int>(i));
    const Eigen::MatrixXd Ga = modal(aero_entries_, Phi);
    const Eigen::MatrixXd& Gc = pm.centrifugal_modal;
    const Eigen::MatrixXd Gt = modal(thrust_entries_, Phi);
    const Eigen::MatrixXd Kd = kd.asDiagonal();
    // K_G: the thrust part is constant, the drag part scales with qbar like the aero stiffness.
    const Eigen::MatrixXd& GgT = pm.geometric_thrust_modal;
    const Eigen::MatrixXd& GgD = pm.geometric_drag_modal;
    const Eigen::MatrixXd Gq = Ga + (fc_.c_a * fc_.area_m2) * GgD;  // per Pa of qbar
    const double sq = critical_multiplier(Kd - p * p * Gc - Gt - T * GgT, Gq);  // critical qbar
    const double sp = critical_multiplier(Kd - qbar * Gq - Gt - T * GgT, Gc);   // critical p^2
    // The thrust terms scale together with T: the multiple of T at which E turns singular.
    const double st = T != 0.0 ? critical_multiplier(Kd - qbar * Gq - p * p * Gc, Gt + T * GgT) : kInf;
    record_critical(k, sq, sp, st);
    ps_[k].pm = &pm;
    ps_[k].e_lu.compute(Kd - qbar * Gq - p * p * Gc - Gt - T * GgT);
  }
  out_.critical_qbar_pa = crit_q_;
  out_.critical_p_rad_s = crit_p_;
  out_.critical_thrust_n = crit_t_ * std::fabs(T);
  if (crit_t_ <= 1.0) {
    out_.status = FlexStatus::divergence;
    out_.message = "E lost positive definiteness: thrust " + num(std::fabs(T)) + " N is past the critical thrust " +
                   num(out_.critical_thrust_n) + " N (" + crit_plane_t_ + " plane); no corrections are returned past it";
    return Factored::divergence;
  }
  if (qbar >= crit_q_ || std::fabs(p) >= crit_p_) {
    out_.status = FlexStatus::divergence;
    out_.message = qbar >= crit_q_
                       ? "E lost positive definiteness: qbar " + num(qbar) + " Pa is past the divergence dynamic pressure " +
                             num(crit_q_) + " Pa (" + crit_plane_q_ + " plane); no corrections are returned past it"
                       : "E lost positive definiteness: spin " + num(std::fabs(p)) + " rad/s is past the critical spin " +
                             num(crit_p_) + " rad/s (" + crit_plane_p_ + " plane); no corrections are returned past it";
    return Factored::divergence;
  }
  return Factored::ok;
}

// One complex load set: u = Phi E^-1 Phi^T (f + G u_k) + u_k, per plane.
Eigen::VectorXcd FlexModel::CorrectionProblem::solve(const Eigen::VectorXcd& f, const Eigen::VectorXcd& uk) const {
  Eigen::VectorXcd u(n_);
  for (int k = 0; k < 2; ++k) {
    const Eigen::MatrixXd& Phi = ps_[k].pm->modes.shapes;
    const Eigen::VectorXd fk = k == 0 ? Eigen::VectorXd(f.real()) : Eigen::VectorXd(f.imag());
    const Eigen::VectorXd ukk = k == 0 ? Eigen::VectorXd(uk.real()) : Eigen::VectorXd(uk.imag());
    const Eigen::VectorXd lam = ps_[k].e_lu.solve(Phi.transpose() * (fk + load_of(*ps_[k].pm, ukk)));
    const Eigen::VectorXd uu = Phi * lam + ukk;
    if (k == 0) u.real() = uu;
    else u.imag() = uu;
  }
  return u;
}

// (force, G) increments of a displacement, complex.
std::pair<cplx, cplx> FlexModel::CorrectionProblem::increments(const Eigen::VectorXcd& u) const {
  const cplx dF(fmap_.row(0).dot(u.real()), fmap_.row(0).dot(u.imag()));
  const cplx dG(fmap_.row(1).dot(u.real()), fmap_.row(1).dot(u.imag()));
  return {dF, dG};
}

// A column of [F][E]^-1: rows X, Y, Z, L, M, N.
Eigen::Matrix<double, 6, 1> FlexModel::CorrectionProblem::column(const std::pair<cplx, cplx>& inc) {
  Eigen::Matrix<double, 6, 1> c = Eigen::Matrix<double, 6, 1>::Zero();
  const cplx dM = -kI * inc.second;  // M_c = -i G
  c(1) = inc.first.real();
  c(2) = inc.first.imag();
  c(4) = dM.real();
  c(5) = dM.imag();
  return c;
}

// The kinks' displacement pattern with its rigid part removed (mean axes; same M in both planes).
Eigen::VectorXcd FlexModel::CorrectionProblem::kink_pattern(const std::vector<cplx>& kk) const {
  const Eigen::VectorXcd uk = kink_shape(mesh_, kk);
  const Eigen::MatrixXd& P = m_.pitch_.rigid_projector;
  Eigen::VectorXcd rigid(n_);
  rigid.real() = P * uk.real();
  rigid.imag() = P * uk.imag();
  return Eigen::VectorXcd(uk - rigid);
}

// The bending moment at each joint (G form) of the elastic displacement.
std::vector<cplx> FlexModel::CorrectionProblem::joint_moments(const Eigen::VectorXcd& u_el) const {
  const auto& joints = m_.s_.joints;
  std::vector<cplx> gm(joints.size());
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const int sj = mesh_.joint_station[j];
    const int f = mesh_.theta_fore_dof[sj], a = mesh_.theta_aft_dof[sj];
    const cplx dth = u_el(a) - u_el(f);
    gm[j] = cplx(joints[j].k_z_n_m_rad * dth.real(), joints[j].k_y_n_m_rad * dth.imag());
  }
  return gm;
}

// Slop: kinks in the plane of each joint's bending moment, iterated until no kink turns by
// more than the tolerance.
bool FlexModel::CorrectionProblem::slop_iterate(bool with_slop) {
  const Structure& s = m_.s_;
  kinks_.assign(s.joints.size(), 0.0);
  const Eigen::VectorXcd f_total = f_state_ + f_const_;
  u_k_ = Eigen::VectorXcd::Zero(n_);
  u_total_ = solve(f_total, u_k_);
  bool any_slop = false;
  for (const auto& j : s.joints) any_slop = any_slop || j.slop_rad > 0;
  g_joint_ = joint_moments(u_total_ - u_k_);
  if (m_.o_.slop && with_slop && any_slop) {
    bool settled = false;
    for (int it = 1; it <= m_.o_.max_slop_iterations; ++it) {
      if (m_.stop_requested()) return false;
      const SlopUpdate up = next_kinks(s, g_joint_, kinks_);
      const double turn = up.max_turn_rad;
      kinks_ = up.kinks;
      u_k_ = kink_pattern(kinks_);
      u_total_ = solve(f_total, u_k_);
      g_joint_ = joint_moments(u_total_ - u_k_);
      out_.slop_iterations = it;
      if (turn <= m_.o_.slop_direction_tolerance_rad) {
        settled = true;
        break;
      }
    }
    if (!settled) {
      out_.status = FlexStatus::slop_not_settled;
      out_.message = "the slop kink pattern still changed after " + std::to_string(m_.o_.max_slop_iterations) +
                     " iterations; the last pattern is reported";
    }
  }
  out_.kink_rad = kinks_;
  for (const cplx& gj : g_joint_) out_.joint_moment_nm.push_back(-kI * gj);
  return true;
}

void FlexModel::CorrectionProblem::influence_columns() {
  // [F][E]^-1[A]: per unit rigid variable, at the operating point, without constants.
  for (int c = 0; c < 5; ++c) out_.fea.col(c) = column(increments(solve(f_unit_[c], Eigen::VectorXcd::Zero(n_))));
  // [F][E]^-1{C}: the constants (asymmetries, unbalance, user loads) and the slop kinks.
  u_const_ = solve(f_const_, u_k_);
  out_.fec = column(increments(u_const_));
}

// Corrected derivatives and equivalent asymmetries.
void FlexModel::CorrectionProblem::derivatives() {
  const double qA = qA_, d = d_, V = V_, T = T_, x_cg = x_cg_;
  if (qA > 0) {
    out_.d_c_n_alpha = -out_.fea(2, 0) / qA;
    out_.d_c_m_alpha = out_.fea(4, 0) / (qA * d);
    out_.d_c_mq = out_.fea(4, 3) * V / (qA * d * d);
    // The aero part of the constant G (without the thrust terms) is the equivalent C_m0.
    const int w = mesh_.w_dof[nozzle_], th = mesh_.theta_dof(nozzle_);
    const cplx g_thrust_const(T * (u_const_(w).real() - xi_n_ * u_const_(th).real()),
                              T * (u_const_(w).imag() - xi_n_ * u_const_(th).imag()));
    const cplx g_const = increments(u_const_).second;
    const cplx g_aero_const = m_.o_.follower_thrust ? g_const - g_thrust_const : g_const;
    out_.d_c_m0 = g_aero_const / (qA * d);
    // dC_A: the local normal loads tilted by the deflected axis, at the solved state.
    double dX = 0.0;
    for (const Lump& l : lumps_) {
      const int j = mesh_.station_index(l.x_m);
      const cplx t = u_total_(mesh_.theta_dof(j));
      const cplx F = -qA * l.c_n_alpha * (xi0_ + (V > 0 ? wc0_ * (mesh_.station_m[j] - x_cg) / V : cplx(0.0)) + t);
      dX += (std::conj(F) * t).real();
    }
    out_.d_c_a = -dX / qA;
    // The fins' own loss (the body's response to the reduced fin load is in fea above).
    if (out_.fins && out_.fins->applied) {
      const double loss = (out_.fins->lift - 1.0) * out_.fin_c_n_alpha;
      out_.d_c_n_alpha += loss;
      out_.d_c_m_alpha -= loss * (out_.fin_x_m - x_cg) / d;  // C_ma = -C_Na (x - x_cg) / d per lump
      out_.d_c_l_delta = (out_.fins->lift - 1.0) * fc_.c_l_delta;
      out_.d_c_lp = (out_.fins->roll - 1.0) * fc_.c_lp;
    }
  }
  if (m_.o_.follower_thrust && T != 0.0) {
    out_.d_eps = -u_const_(mesh_.theta_dof(nozzle_));
    out_.d_nozzle_offset_m = u_const_(mesh_.w_dof[nozzle_]);
  }
}

// The solved deflection and slope at every node.
void FlexModel::CorrectionProblem::deflection() {
  for (std::size_t i = 0; i < mesh_.station_m.size(); ++i) {
    const int k = static_cast<int>(i);
    out_.station_m.push_back(mesh_.station_m[i]);
    out_.deflection_m.push_back(u_total_(mesh_.w_dof[k]));
    out_.slope_rad.push_back(u_total_(mesh_.theta_dof(k)));
  }
}

FlexCorrection FlexModel::correct(const FlightCondition& fc, const Asymmetries& as, const RigidState& g,
                                  const std::vector<PointLoad>& extra, bool with_slop) const {
  FlexCorrection out;
  if (cancelled_ || stop_requested()) return cancelled_correction();
  CorrectionProblem problem(*this, fc, as, g, out);
  problem.build_operators();
  problem.build_loads(extra);
  const CorrectionProblem::Factored f = problem.factor();
  if (f == CorrectionProblem::Factored::cancelled) return cancelled_correction();
  if (f == CorrectionProblem::Factored::divergence) return out;
  if (!problem.slop_iterate(with_slop)) return cancelled_correction();
  problem.influence_columns();
  problem.derivatives();
  problem.deflection();
  return out;
}

}  // namespace rollres::core::flex
