// Whether the c.g. tolerance is a threshold or only a bound (docs/physics.md §4, "What the
// criterion means dynamically"): the stability of the locked state at the minimizing time.
//
// dcg_req says where a steady lock EXISTS (the roll balance has a root). Whether the spin
// stays there is a second question: a lock that exists but is not an attractor is left by the
// smallest disturbance, so an offset above dcg_req does not hold the spin, and the tolerance is
// only a lower bound of the dynamic lock-in threshold. The criterion, at the flight condition
// of time t (the motion equations of docs/physics.md §2 at fixed t, MotionModel::derivatives):
// 1. the offset factor x dcg_req at the orientation that sets it (above the root, where the
//    locked state and its twin above the amplitude peak have separated; at the root itself
//    they merge and one eigenvalue is zero);
// 2. the locked states: y = (xi, w_c, p) with d xi/dt = d w_c/dt = 0 and dp/dt = pdot_res (the
//    spin following p_res, as the roll balance of §4 takes it; 0 in a frozen flight), searched
//    over p in [p_min, p_max] x p_res: the trim solved by Newton at each p (continued from its
//    neighbour), the roots of the remaining roll acceleration bracketed and bisected;
// 3. the one a spin released at p_res meets: the nearest below p_res when the roll
//    acceleration at p_res (with the trim steady) is retarding, else the nearest above;
// 4. its linear stability: the eigenvalues of the 5 x 5 Jacobian (central differences) of
//    (xi, w_c, p); an attractor when every real part is negative.
// The tolerance is a threshold when that locked state is an attractor, only a bound when it is
// not or when there is none. Checked against the second method (tests/core/
// cg_tolerance_stability_test.cpp, tests/api/example_tolerance_test.cpp): released from the
// steady resonant state, 1.1 x the requirement locks in where this says attractor (constant
// conditions under drag; the Aerobee 150 frozen at 42.5 s) and breaks out where it says bound
// (the Aerobee 150's minimum, 46.4 s). Limit: linear stability is local. Frozen at 46.375 s it
// finds a weakly stable locked state (growth -0.042 /s), but the released spin leaves it after
// 6 s: the basin does not reach the start. The tolerance's own check (along the trajectory,
// pdot_res < 0) finds no locked state there.
#pragma once

#include <atomic>
#include <string>

#include "core/case.hpp"
#include "core/cg_tolerance.hpp"

namespace rollres::core {

// The locked state of family member j (every asymmetry rotated by its gamma, the offset at
// cg_angle_rad) at time t, for the offset factor x dcg_m, spin target p_res (signed) and
// pdot (the trajectory's pdot_res at t). `cancel`, when set and raised, is seen at every step
// of the continuation: the result is then unavailable ("cancelled").
CgLockStability lock_stability(const Case& c, AeroModel model, double gamma_rad, double t, Side side, double dcg_m,
                               double cg_angle_rad, double p_res, double pdot, const LockStabilityOptions& o = {},
                               const std::atomic<bool>* cancel = nullptr);

// Per family member, at its own minimum over the history (the tolerance's member at the refined
// tolerance point). unavailable where the minimum is none_needed or no point holds an offset.
std::vector<CgLockStability> lock_stability_per_member(const Case& c, AeroModel model, const CgHistory& hist,
                                                       const CgToleranceResult& res, const LockStabilityOptions& o = {});

}  // namespace rollres::core
