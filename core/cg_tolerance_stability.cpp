// The stability of the locked state at the minimizing time (core/cg_tolerance_stability.hpp,
// docs/physics.md §4).
#include "core/cg_tolerance_stability.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/format.hpp"
#include "core/motion.hpp"
#include "core/roots.hpp"

namespace rollres::core {

namespace {

using Vec4 = Eigen::Vector4d;
using Vec5 = Eigen::Matrix<double, 5, 1>;
using Mat5 = Eigen::Matrix<double, 5, 5>;

constexpr int kTrimNewtonIterations = 30;
constexpr double kTrimTolerance = 1e-12;  // relative step of the trim's Newton iteration
// A locked state between two steps of the continuation: 60 halvings of the step in p/p_res
// (the bracket reaches two adjacent doubles first), the state of the last trim solved.
constexpr int kBisections = 60;

bool stop(const CgToleranceOptions& o) { return o.cancel && o.cancel->load(std::memory_order_relaxed); }

// The motion equations at fixed t on the reduced state y = (Re xi, Im xi, Re w_c, Im w_c, p):
// r = (d xi/dt, d w_c/dt, dp/dt - pdot).
class LockedFlight {
 public:
  LockedFlight(const Case& c, const Asymmetries& a, AeroModel model, double t, double pdot)
      : flight_(c), loads_(c.vehicle, a, model), motion_(flight_, loads_, false), t_(t), pdot_(pdot) {}

  FlightCondition condition() const { return flight_.at(t_); }

  Vec5 residual(const Vec5& y) const {
    std::array<double, MotionState::kSize> full{}, dot{};
    for (int i = 0; i < 5; ++i) full[static_cast<std::size_t>(i)] = y[i];
    motion_.derivatives(t_, full.data(), dot.data());
    Vec5 r;
    for (int i = 0; i < 5; ++i) r[i] = dot[static_cast<std::size_t>(i)];
    r[4] -= pdot_;
    return r;
  }
  // Steps of the central differences: relative to the state, floored by the scales.
  Vec5 steps(const Vec5& y, double p_res) const {
    Vec5 h;
    const double angle = 1e-7, rate = 1e-7 * std::fabs(p_res);
    for (int i = 0; i < 4; ++i) h[i] = std::max(1e-6 * std::fabs(y[i]), i < 2 ? angle : rate);
    h[4] = 1e-7 * std::fabs(p_res);
    return h;
  }
  Mat5 jacobian(const Vec5& y, double p_res) const {
    Mat5 j;
    const Vec5 h = steps(y, p_res);
    for (int k = 0; k < 5; ++k) {
      Vec5 a = y, b = y;
      a[k] += h[k];
      b[k] -= h[k];
      j.col(k) = (residual(a) - residual(b)) / (2 * h[k]);
    }
    return j;
  }
  // The trim at spin p (d xi/dt = d w_c/dt = 0) by Newton from y's first four components.
  bool trim_at(Vec5& y, double p, double p_res) const {
    y[4] = p;
    for (int it = 0; it < kTrimNewtonIterations; ++it) {
      const Mat5 j = jacobian(y, p_res);
      const Vec4 r = residual(y).head<4>();
      const Vec4 step = j.topLeftCorner<4, 4>().partialPivLu().solve(-r);
      if (!step.allFinite()) return false;
      y.head<4>() += step;
      if (step.norm() <= kTrimTolerance * (y.head<4>().norm() + 1e-12)) return residual(y).allFinite();
    }
    return false;
  }
  // The roll acceleration left at the trim of spin p (dp/dt - pdot).
  double roll_residual(Vec5& y, double p, double p_res, bool& ok) const {
    ok = trim_at(y, p, p_res);
    return ok ? residual(y)[4] : std::numeric_limits<double>::quiet_NaN();
  }

 private:
  FlightModel flight_;
  LoadModel loads_;
  MotionModel motion_;
  double t_, pdot_;
};

struct Locked {
  Vec5 y;
  double growth = 0;
};

double largest_real_part(const Mat5& j) {
  const Eigen::EigenSolver<Mat5> es(j, false);
  double g = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < 5; ++i) g = std::max(g, es.eigenvalues()[i].real());
  return g;
}

// The locked states over the band: a continuation of the trim in p from p_res outward each
// way, the roll residual's sign changes bisected.
struct Scan {
  std::vector<Locked> locked;
  double searched_min = 1, searched_max = 1;  // x p_res: where the trim was found
  bool trim_at_p_res = false;
  bool cancelled = false;
};
Scan locked_states(const LockedFlight& f, const Vec5& start, double p_res, const LockStabilityOptions& o,
                   const std::atomic<bool>* cancel) {
  Scan scan;
  std::vector<Locked>& out = scan.locked;
  const double step = (o.p_max - o.p_min) / o.p_steps;
  for (int dir : {-1, 1}) {
    Vec5 y = start;
    bool ok = false;
    double ratio = 1.0, r = f.roll_residual(y, p_res, p_res, ok);
    if (!ok) continue;
    scan.trim_at_p_res = true;
    while (true) {
      if (cancel && cancel->load(std::memory_order_relaxed)) {
        scan.cancelled = true;
        return scan;
      }
      const double next = ratio + dir * step;
      if (next < o.p_min - 1e-12 || next > o.p_max + 1e-12) break;
      Vec5 y_next = y;
      const double r_next = f.roll_residual(y_next, next * p_res, p_res, ok);
      if (!ok) break;
      if (r_next == 0 && (r > 0) == (r_next > 0)) {  // the residual vanishes at this step
        out.push_back({y_next, largest_real_part(f.jacobian(y_next, p_res))});
      } else if ((r > 0) != (r_next > 0)) {
        Vec5 y_mid = y;  // warm start: each trim from the one before
        auto residual_at = [&](double q) {
          bool solved = false;
          return f.roll_residual(y_mid, q * p_res, p_res, solved);  // NaN when no trim: stops
        };
        const roots::Root b = roots::bisect(residual_at, std::min(ratio, next), dir < 0 ? r_next : r,
                                            std::max(ratio, next), dir < 0 ? r : r_next, {{0.0, 0.0}, kBisections});
        if (b.status != roots::Status::not_finite)
          out.push_back({y_mid, largest_real_part(f.jacobian(y_mid, p_res))});
      }
      ratio = next, r = r_next, y = y_next;
      (dir < 0 ? scan.searched_min : scan.searched_max) = ratio;
    }
  }
  return scan;
}

}  // namespace

const char* to_string(LockStability s) {
  switch (s) {
    case LockStability::attractor: return "attractor";
    case LockStability::not_attractor: return "not_attractor";
    case LockStability::no_locked_state: return "no_locked_state";
    case LockStability::unavailable: return "unavailable";
  }
  return "unknown";
}

CgLockStability lock_stability(const Case& c, AeroModel model, double gamma_rad, double t, Side side, double dcg_m,
                               double cg_angle_rad, double p_res, double pdot, const LockStabilityOptions& o,
                               const std::atomic<bool>* cancel) {
  CgLockStability s;
  s.time_s = t, s.side = side, s.offset_m = o.offset_factor * dcg_m, s.cg_angle_rad = cg_angle_rad;
  Asymmetries a = c.asymmetries;
  a.c_m0_angle_rad += gamma_rad;
  a.thrust_misalignment_angle_rad += gamma_rad;
  a.nozzle_offset_angle_rad += gamma_rad;
  a.cg_offset_m = s.offset_m;
  a.cg_offset_angle_rad = cg_angle_rad;
  // One side of a jump: the condition just before it (FlightModel::at takes the state after).
  const double at = side == Side::before ? t - 1e-9 * std::max(1.0, std::fabs(t)) : t;
  const LockedFlight f(c, a, model, at, pdot);
  const MotionState guess = steady_resonant_state(f.condition(), a, false, p_res < 0 ? -1.0 : 1.0, pdot);
  Vec5 start;
  start << guess.xi.real(), guess.xi.imag(), guess.w_c.real(), guess.w_c.imag(), p_res;
  const Scan scan = locked_states(f, start, p_res, o, cancel);
  if (scan.cancelled) {
    s.message = "cancelled: not checked";
    return s;
  }
  const std::vector<Locked>& found = scan.locked;
  s.locked_states = static_cast<int>(found.size());
  s.searched_min = scan.searched_min, s.searched_max = scan.searched_max;
  if (!scan.trim_at_p_res) {
    s.message = "the motion equations have no steady trim at p_res (Newton did not converge): not checked";
    return s;
  }
  if (found.empty()) {
    s.status = LockStability::no_locked_state;
    s.message = "no locked state at " + format_number(o.offset_factor, 3) + " x dcg_req for p/p_res in [" +
                format_number(scan.searched_min, 3) + ", " + format_number(scan.searched_max, 3) + "]";
    return s;
  }
  // The spin released at p_res reaches the locked state nearest it on either side (no other
  // between them: the roll acceleration at the trim keeps its sign up to it); it holds the
  // spin when it is stable.
  auto ratio = [&](const Locked& l) { return l.y[4] / p_res; };
  const Locked* below = nullptr;
  const Locked* above = nullptr;
  for (const Locked& l : found) {
    if (ratio(l) <= 1.0 && (!below || ratio(l) > ratio(*below))) below = &l;
    if (ratio(l) > 1.0 && (!above || ratio(l) < ratio(*above))) above = &l;
  }
  // The roll acceleration at p_res says which way the released spin goes.
  Vec5 y = start;
  bool ok = false;
  const double r = f.roll_residual(y, p_res, p_res, ok);
  const Locked* reached = (r * p_res < 0) ? below : above;
  if (!reached) reached = below ? below : above;
  s.p_over_p_res = ratio(*reached);
  s.alpha_t_rad = std::hypot(reached->y[0], reached->y[1]);
  s.growth_rate_per_s = reached->growth;
  if (!ok || !std::isfinite(reached->growth)) {
    s.message = "the locked state's linear stability could not be evaluated (non-finite Jacobian): not checked";
    return s;
  }
  s.status = reached->growth < 0 ? LockStability::attractor : LockStability::not_attractor;
  s.message = s.status == LockStability::attractor
                  ? "the locked state next to p_res, on the released spin's way, is stable (linear stability of the "
                    "motion equations at this time): the tolerance is a threshold near it"
                  : "the locked state next to p_res, on the released spin's way, is unstable: the tolerance is only a "
                    "bound";
  return s;
}

std::vector<CgLockStability> lock_stability_per_member(const Case& c, AeroModel model, const CgHistory& hist,
                                                       const CgToleranceResult& res, const LockStabilityOptions& o) {
  std::vector<CgLockStability> out;
  for (std::size_t j = 0; j < res.support.size(); ++j) {
    CgLockStability s;
    const CgSupport& sup = res.support[j];
    const bool tolerance_member = res.status == CgStatus::ok && j == res.tolerance_gamma_index;
    const double t = tolerance_member ? res.tolerance_time_s : sup.min_time_s;
    const Side side = tolerance_member ? res.tolerance_side : sup.min_side;
    if (stop(hist.options()) || !std::isfinite(sup.min_dcg_m) || sup.min_dcg_m <= 0) {
      s.message = std::isfinite(sup.min_dcg_m) ? "no offset is needed at the minimum" : "no point holds an offset";
      out.push_back(s);
      continue;
    }
    const CgTimePoint pt = hist.at(t, nullptr, nullptr, side);
    const CgFamilyValue& v = pt.family[std::min(j, pt.family.size() - 1)];
    const double dcg = tolerance_member ? res.tolerance_m : v.offset.dcg_m;
    const double angle = tolerance_member ? res.tolerance_cg_angle_rad : v.offset.cg_angle_rad;
    const double gamma = hist.options().gamma_family_rad.empty() ? 0.0 : hist.options().gamma_family_rad[j];
    if (v.offset.status != CgPointStatus::offset_required || !(dcg > 0)) {
      s.message = "the minimum's point does not require an offset when evaluated again";
      out.push_back(s);
      continue;
    }
    out.push_back(lock_stability(c, model, gamma, t, side, dcg, angle, v.p_res, pt.pdot_res, o, hist.options().cancel));
  }
  return out;
}

}  // namespace rollres::core
