// The steady trim of the section-2 equations at a held spin (docs/physics.md §3),
// solved by Newton iteration on LoadModel::evaluate, so that the linear, nonlinear and
// induced models share one set of equations with the motion option.
//
// At fixed p and pdot, with d xi/dt = 0 in the body frame:
//   R_xi = w_c - i p xi + F_lat/(m V) - (X/(m V)) xi                 = 0   (d xi/dt = 0)
//   R_w  = i M_c/I - i (1-k) p w_c - i pdot xi                        = 0   (d w_c/dt = i pdot xi)
// The second line: with xi steady, the first gives w_c = i p xi + ..., so w_c turns at the
// rate i pdot xi while the spin changes. This is where pdot enters the closed form's
// denominator -i (p b + pdot); for linear loads the two lines reduce exactly to
// core/linear_trim.hpp (tested).
//
// Unknowns: 4 reals (xi, w_c). Internally w_c is scaled by a reference rate and the
// residuals by that rate and its square, so all four are angles.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "core/flight_condition.hpp"
#include "core/loads.hpp"

namespace rollres::core {

struct SteadyPoint {
  cplx xi;   // beta + i alpha (rad)
  cplx w_c;  // -r + i q (rad/s)
};

using Vec4 = std::array<double, 4>;

// Thread safety: immutable after construction and const throughout, so it may be shared by
// threads; it holds a reference to `loads`, which must outlive it.
class SteadyEquations {
 public:
  // Throws std::invalid_argument when V, m or I is not positive (no steady trim exists).
  SteadyEquations(const LoadModel& loads, const FlightCondition& fc);

  // Unscaled residuals (rad/s and rad/s^2) and the loads' clamp bits.
  void residual(const SteadyPoint& s, double p, double pdot, cplx& r_xi, cplx& r_w,
                std::uint32_t* clamps = nullptr) const;
  // Scaled form on u = (Re xi, Im xi, Re w_c / w_ref, Im w_c / w_ref):
  // (R_xi / w_ref, R_w / w_ref^2), all in radians.
  Vec4 scaled_residual(const Vec4& u, double p, double pdot, std::uint32_t* clamps = nullptr) const;
  Vec4 pack(const SteadyPoint& s) const;
  SteadyPoint unpack(const Vec4& u) const;
  // w_c from R_xi = 0 at a given xi (forces do not depend on w_c): a starting guess.
  cplx transverse_rate_for(cplx xi, double p) const;

  double rate_scale() const { return w_ref_; }  // max(omega, 1 rad/s)
  const FlightCondition& condition() const { return fc_; }
  const LoadModel& loads() const { return loads_; }

 private:
  const LoadModel& loads_;
  FlightCondition fc_;
  double mv_ = 0, pitch_inertia_ = 0, k_ = 0, w_ref_ = 1;
};

enum class SteadyStatus {
  converged,
  not_converged,      // iteration limit reached with the residual above tolerance
  singular_jacobian,  // Newton's linear system had no usable solution
};
const char* to_string(SteadyStatus s);

struct NewtonOptions {
  double tolerance = 1e-12;  // on the scaled residual, relative to the forcing and |xi|
  int max_iterations = 60;
};

struct SteadySolution {
  SteadyStatus status = SteadyStatus::not_converged;
  SteadyPoint state;
  int iterations = 0;
  double residual = 0;  // scaled residual norm (rad) at the end
  std::uint32_t clamps = 0;
  std::string message;
};

// Newton with a backtracking line search; forward-difference Jacobian.
SteadySolution solve_steady(const SteadyEquations& eq, double p, double pdot, const SteadyPoint& guess,
                            const NewtonOptions& options = {});

// Forward-difference Jacobian of the scaled residual at u (r0 = residual at u): columns
// 0..3 by u, column 4 by p / rate_scale().
using Jacobian45 = std::array<std::array<double, 5>, 4>;
Jacobian45 steady_jacobian(const SteadyEquations& eq, const Vec4& u, const Vec4& r0, double p, double pdot);

// Scale of the forcing: |R(0)| (scaled), the residual of the untrimmed state.
double forcing_scale(const SteadyEquations& eq, double p, double pdot);

}  // namespace rollres::core
