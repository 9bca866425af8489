#include "core/response_curve.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "core/roots.hpp"

namespace rollres::core {
namespace {

// The peak on a branch: golden section on alpha_T(p) until the bracket is within
// 1e-13 max(1, |p|) rad/s, at most 60 iterations.
constexpr roots::GoldenOptions kPeakSearch{{0.0, 1e-13, 1.0}, 60};

using Vec5 = Eigen::Matrix<double, 5, 1>;
using Mat5 = Eigen::Matrix<double, 5, 5>;

// Continuation space z = (u / s_a, p / w_ref); G(z) = R(u, p) / s_a.
struct Space {
  const SteadyEquations& eq;
  double pdot, s_a, w;

  Vec4 u_of(const Vec5& z) const { return {z(0) * s_a, z(1) * s_a, z(2) * s_a, z(3) * s_a}; }
  double p_of(const Vec5& z) const { return z(4) * w; }
  Vec5 z_of(const Vec4& u, double p) const {
    Vec5 z;
    z << u[0] / s_a, u[1] / s_a, u[2] / s_a, u[3] / s_a, p / w;
    return z;
  }
  Eigen::Vector4d g(const Vec5& z, std::uint32_t* clamps = nullptr) const {
    const Vec4 r = eq.scaled_residual(u_of(z), p_of(z), pdot, clamps);
    return Eigen::Vector4d(r[0], r[1], r[2], r[3]) / s_a;
  }
  Eigen::Matrix<double, 4, 5> jac(const Vec5& z, const Eigen::Vector4d& g0) const {
    const Vec4 r0{g0(0) * s_a, g0(1) * s_a, g0(2) * s_a, g0(3) * s_a};
    const Jacobian45 j = steady_jacobian(eq, u_of(z), r0, p_of(z), pdot);
    Eigen::Matrix<double, 4, 5> m;
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) m(r, c) = j[r][c];
      m(r, 4) = j[r][4] / s_a;
    }
    return m;
  }
  Vec5 tangent(const Eigen::Matrix<double, 4, 5>& j, const Vec5& t_old) const {
    Mat5 a;
    a.topRows<4>() = j;
    a.row(4) = t_old.transpose();
    Vec5 rhs = Vec5::Zero();
    rhs(4) = 1.0;
    Vec5 t = a.fullPivLu().solve(rhs);
    return t / t.norm();
  }
};

double alpha_t(const SteadyPoint& s) { return std::abs(s.xi); }

}  // namespace

const char* to_string(CurveStatus s) {
  switch (s) {
    case CurveStatus::complete: return "complete";
    case CurveStatus::start_failed: return "start_failed";
    case CurveStatus::step_too_small: return "step_too_small";
    case CurveStatus::max_steps: return "max_steps";
    case CurveStatus::alpha_limit: return "alpha_limit";
  }
  return "unknown";
}

namespace {

// The pseudo-arclength corrector from the predictor z + ds t: Newton on [G(z); t.(z - z_pred)]
// = 0, at most 10 iterations. ok when it converged with |G| <= 1e-9.
struct Corrected {
  bool ok = false;
  int iters = 0;
  std::uint32_t clamps = 0;
  Vec5 z;
  Eigen::Vector4d g;
};

Corrected correct(const Space& sp, const Vec5& z, const Vec5& t, double ds) {
  constexpr double kCorrectorTol = 1e-10;
  const Vec5 z_pred = z + ds * t;
  Corrected c;
  c.z = z_pred;
  for (; c.iters < 10; ++c.iters) {
    c.clamps = 0;
    c.g = sp.g(c.z, &c.clamps);
    const double arc = t.dot(c.z - z_pred);
    const Eigen::Matrix<double, 4, 5> jc = sp.jac(c.z, c.g);
    Mat5 a;
    a.topRows<4>() = jc;
    a.row(4) = t.transpose();
    Vec5 rhs;
    rhs << -c.g, -arc;
    const Vec5 dz = a.fullPivLu().solve(rhs);
    if (!dz.allFinite()) break;
    c.z += dz;
    if (dz.norm() <= kCorrectorTol * std::max(1.0, c.z.norm())) {
      c.clamps = 0;
      c.g = sp.g(c.z, &c.clamps);
      c.ok = c.g.norm() <= 1e-9;
      ++c.iters;
      break;
    }
  }
  return c;
}

// The continuation state between steps.
struct Walk {
  Vec5 z, t;
  double ds = 0, s = 0;
  int branch = 0;
};

// One accepted step: a fold where dp/ds changes sign, the new point, the step size adapted to
// the corrector's work. Returns the curve's status when the step ends the sweep, else max_steps.
CurveStatus accept_step(const SteadyEquations& eq, const Space& sp, const ContinuationOptions& o, const Corrected& c,
                        const Vec5& t_new, double dir, Walk& w, ResponseCurve& out) {
  const double lambda_end = o.p_end / sp.w, lambda_start = o.p_start / sp.w;
  if (t_new(4) * w.t(4) < 0) {
    const double f = w.t(4) / (w.t(4) - t_new(4));
    const double lam = w.z(4) + f * (c.z(4) - w.z(4));
    const SteadyPoint a = eq.unpack(sp.u_of(w.z)), b = eq.unpack(sp.u_of(c.z));
    out.folds.push_back({lam * sp.w, alpha_t(a) + f * (alpha_t(b) - alpha_t(a))});
    ++w.branch;
  }
  w.s += (c.z - w.z).norm();
  w.z = c.z;
  w.t = t_new;
  out.clamps |= c.clamps;
  const SteadyPoint st = eq.unpack(sp.u_of(w.z));
  out.points.push_back({sp.p_of(w.z), st, w.branch, w.s});
  if (c.iters <= 3) w.ds = std::min(w.ds * 1.5, o.step_max);
  else if (c.iters >= 6) w.ds *= 0.7;
  if ((w.z(4) - lambda_end) * dir >= 0) return CurveStatus::complete;
  if ((w.z(4) - lambda_start) * dir < -0.05) {
    out.message = "the curve turned back past the start of the sweep";
    return CurveStatus::complete;
  }
  if (alpha_t(st) > o.alpha_max_rad) {
    out.message = "alpha_T exceeded the limit of the sweep";
    return CurveStatus::alpha_limit;
  }
  return CurveStatus::max_steps;
}

// The peak between three points of one branch: golden section on alpha_T(p), warm-started
// Newton at each p.
void peak_on_branch(const SteadyEquations& eq, double pdot, const ContinuationOptions& o, const CurvePoint& a,
                    const CurvePoint& m, const CurvePoint& b, ResponseCurve& out) {
  SteadyPoint warm = m.state;
  auto f = [&](double p) {
    const SteadySolution r = solve_steady(eq, p, pdot, warm, o.newton);
    if (r.status != SteadyStatus::converged) return -1.0;
    warm = r.state;
    return alpha_t(r.state);
  };
  const double pp = roots::golden_maximize(f, std::min(a.p, b.p), std::max(a.p, b.p), kPeakSearch).x;
  const SteadySolution r = solve_steady(eq, pp, pdot, m.state, o.newton);
  if (r.status == SteadyStatus::converged && alpha_t(r.state) >= alpha_t(m.state)) {
    out.peak_p = pp;
    out.peak_state = r.state;
  }
}

// The peak next to a fold: a parabola in arclength through the three points, then Newton.
void peak_at_fold(const SteadyEquations& eq, double pdot, const ContinuationOptions& o, const CurvePoint& a,
                  const CurvePoint& m, const CurvePoint& b, ResponseCurve& out) {
  const double s0 = a.arclength, s1 = m.arclength, s2 = b.arclength;
  const double y0 = alpha_t(a.state), y1 = alpha_t(m.state), y2 = alpha_t(b.state);
  const double den = (s0 - s1) * (s0 - s2) * (s1 - s2);
  const double A = (s2 * (y1 - y0) + s1 * (y0 - y2) + s0 * (y2 - y1)) / den;
  const double B = (s2 * s2 * (y0 - y1) + s1 * s1 * (y2 - y0) + s0 * s0 * (y1 - y2)) / den;
  if (!(A < 0)) return;
  const double sx = std::clamp(-B / (2 * A), s0, s2);
  auto lag = [&](double v0, double v1, double v2) {
    return v0 * (sx - s1) * (sx - s2) / ((s0 - s1) * (s0 - s2)) + v1 * (sx - s0) * (sx - s2) / ((s1 - s0) * (s1 - s2)) +
           v2 * (sx - s0) * (sx - s1) / ((s2 - s0) * (s2 - s1));
  };
  const double pp = lag(a.p, m.p, b.p);
  const SteadyPoint guess_peak{cplx(lag(a.state.xi.real(), m.state.xi.real(), b.state.xi.real()),
                                    lag(a.state.xi.imag(), m.state.xi.imag(), b.state.xi.imag())),
                               m.state.w_c};
  const SteadySolution r = solve_steady(eq, pp, pdot, guess_peak, o.newton);
  if (r.status == SteadyStatus::converged && alpha_t(r.state) >= alpha_t(m.state)) {
    out.peak_p = pp;
    out.peak_state = r.state;
  }
}

// The peak: the largest alpha_T on the curve, refined when interior.
void find_peak(const SteadyEquations& eq, double pdot, const ContinuationOptions& o, ResponseCurve& out) {
  const auto& pts = out.points;
  std::size_t imax = 0;
  for (std::size_t i = 1; i < pts.size(); ++i)
    if (alpha_t(pts[i].state) > alpha_t(pts[imax].state)) imax = i;
  if (!(imax > 0 && imax + 1 < pts.size())) return;
  const CurvePoint &a = pts[imax - 1], &m = pts[imax], &b = pts[imax + 1];
  out.has_peak = true;
  out.peak_p = m.p;
  out.peak_state = m.state;
  out.peak_branch = m.branch;
  if (a.branch == m.branch && b.branch == m.branch) peak_on_branch(eq, pdot, o, a, m, b, out);
  else peak_at_fold(eq, pdot, o, a, m, b, out);
}

}  // namespace

ResponseCurve trace_response_curve(const SteadyEquations& eq, double pdot, const SteadyPoint& guess,
                                   const ContinuationOptions& o) {
  ResponseCurve out;
  const SteadySolution start = solve_steady(eq, o.p_start, pdot, guess, o.newton);
  if (start.status != SteadyStatus::converged) {
    out.status = CurveStatus::start_failed;
    out.message = "no steady trim at the start of the sweep: " + start.message;
    return out;
  }
  const double dir = o.p_end >= o.p_start ? 1.0 : -1.0;
  const double s_a = o.amplitude_scale_rad > 0 ? o.amplitude_scale_rad : std::max(10.0 * alpha_t(start.state), 1e-9);
  const Space sp{eq, pdot, s_a, eq.rate_scale()};
  Walk w;
  w.z = sp.z_of(eq.pack(start.state), o.p_start);
  out.clamps |= start.clamps;
  out.points.push_back({o.p_start, start.state, 0, 0.0});
  {  // Initial tangent: J_u t_u = -J_p dir.
    const Eigen::Matrix<double, 4, 5> j = sp.jac(w.z, sp.g(w.z));
    const Eigen::Vector4d tu = j.leftCols<4>().fullPivLu().solve(-j.col(4) * dir);
    w.t << tu, dir;
    w.t /= w.t.norm();
  }
  w.ds = o.step_initial;
  out.status = CurveStatus::max_steps;
  for (int step = 0; step < o.max_steps; ++step) {
    const Corrected c = correct(sp, w.z, w.t, w.ds);
    bool ok = c.ok;
    Vec5 t_new;
    if (ok) {
      t_new = sp.tangent(sp.jac(c.z, c.g), w.t);
      // Refuse steps that turn the tangent sharply: they can jump between branches.
      if (t_new.dot(w.t) < 0.95 && w.ds > 4.0 * o.step_min) ok = false;
    }
    if (!ok) {
      w.ds *= 0.5;
      if (w.ds < o.step_min) {
        out.status = CurveStatus::step_too_small;
        out.message = "the continuation step fell below its minimum at p = " + std::to_string(sp.p_of(w.z)) + " rad/s";
        break;
      }
      continue;
    }
    out.status = accept_step(eq, sp, o, c, t_new, dir, w, out);
    if (out.status != CurveStatus::max_steps) break;
  }
  if (out.status == CurveStatus::complete && out.message.empty()) out.message = "the response curve reached the end of the sweep";
  if (out.status == CurveStatus::max_steps) out.message = "the continuation used its step budget";
  find_peak(eq, pdot, o, out);
  return out;
}

std::vector<SteadyRoot> roots_at(const SteadyEquations& eq, const ResponseCurve& curve, double p, double pdot,
                                 const NewtonOptions& o) {
  std::vector<SteadyRoot> roots;
  const auto& pts = curve.points;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const double pa = pts[i].p, pb = pts[i + 1].p;
    if ((pa - p) * (pb - p) > 0 || pa == pb) continue;
    const double f = (p - pa) / (pb - pa);
    const SteadyPoint g{pts[i].state.xi + f * (pts[i + 1].state.xi - pts[i].state.xi),
                        pts[i].state.w_c + f * (pts[i + 1].state.w_c - pts[i].state.w_c)};
    const SteadySolution r = solve_steady(eq, p, pdot, g, o);
    if (r.status != SteadyStatus::converged) continue;
    const bool dup = std::any_of(roots.begin(), roots.end(), [&](const SteadyRoot& q) {
      return std::abs(q.state.xi - r.state.xi) <= 1e-7 * std::max(std::abs(r.state.xi), 1e-12);
    });
    if (!dup) roots.push_back({r.state, pts[i].branch});
  }
  return roots;
}

}  // namespace rollres::core
