#!/usr/bin/python3
"""Reference integration of the RPM dynamic equations (docs/physics.md §2) with scipy's
solve_ivp, for bench/bench_motion.cpp and bench/bench_motion_precision.cpp.

It re-implements, independently of the C++ code, the linear loads (docs/physics.md §1 and §2),
the principal nonlinear tables C_N(alpha, M), C_m(alpha, M) (odd in angle, bilinear), the
trajectory interpolation and US76 below 86 km, and times runs of the same case.

usage: motion_reference.py CASE.json [RUNS]
  LSODA over the whole window at the case's rtol and atol; prints one JSON line:
  {"per_run_s": ..., "runs": N, "nfev": ..., "final": [8 state values], "peak_alpha_t": ...}
usage: motion_reference.py sweep CASE.json
  For each method in CASE["methods"] and tolerance in CASE["tolerances"]: rtol = tol and
  atol = tol * CASE["atol_scale"] per component, integrated segment by segment between
  CASE["breakpoints"] (one-sided limits there, as the C++ driver does); prints one JSON line
  per run: {"method", "tol", "per_run_s", "runs", "nfev", "alpha_t": [on the grid]}.
"""
import json
import math
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

R_AIR, G0, R_EARTH, GAMMA = 287.0531, 9.80665, 6356766.0, 1.4
# US76 layers: geopotential base (m), lapse (K/m); base T and p integrated from sea level.
_LAYERS = [[0.0, -0.0065], [11000.0, 0.0], [20000.0, 0.0010], [32000.0, 0.0028],
           [47000.0, 0.0], [51000.0, -0.0028], [71000.0, -0.0020], [84852.0, 0.0]]


def _layer_p(hb, tb, lapse, pb, h):
    if lapse == 0.0:
        return pb * math.exp(-G0 / R_AIR * (h - hb) / tb)
    return pb * (tb / (tb + lapse * (h - hb))) ** (G0 / R_AIR / lapse)


_BASES = []
_t, _p = 288.15, 101325.0
for _i, (_hb, _lapse) in enumerate(_LAYERS):
    _BASES.append((_hb, _t, _lapse, _p))
    if _i + 1 < len(_LAYERS):
        _hn = _LAYERS[_i + 1][0]
        _p = _layer_p(_hb, _t, _lapse, _p, _hn)
        _t = _t + _lapse * (_hn - _hb)


def us76(z):
    h = R_EARTH * z / (R_EARTH + z)
    layer = _BASES[0]
    for b in _BASES:
        if h >= b[0]:
            layer = b
    hb, tb, lapse, pb = layer
    temp = tb + lapse * (h - hb)
    p = _layer_p(hb, tb, lapse, pb, h)
    return p / (R_AIR * temp), math.sqrt(GAMMA * R_AIR * temp)


def make_rhs(c):
    d = c["diameter_m"]
    area = math.pi * d * d / 4.0
    interp = np.interp
    tt, alt, vel = c["time_s"], c["altitude_m"], c["velocity_m_s"]
    mt = c["mass_time_s"]
    mass, inertia, roll_inertia, xcg = c["mass_kg"], c["pitch_inertia_kg_m2"], c["roll_inertia_kg_m2"], c["x_cg_m"]
    pt, thrust, mflow, x_noz = c["prop_time_s"], c["thrust_n"], c["mass_flow_kg_s"], c["nozzle_x_m"]
    mach_t = c["aero_mach"]
    cna_t, xcp_t, ca_t, cmq_t = c["c_n_alpha"], c["x_cp_m"], c["c_a"], c["c_mq"]
    clp_t, cld_t, cnpa_t = c["c_lp"], c["c_l_delta"], c["c_npa"]
    cant = c["cant_rad"]
    nonlinear = c.get("nonlinear")
    if nonlinear:
        nl_angles = np.array(nonlinear["angle_rad"])
        nl_mach = np.array(nonlinear["mach"])
        nl_cn = np.array(nonlinear["c_n"]).reshape(len(nl_angles), len(nl_mach))
        nl_cm = np.array(nonlinear["c_m"]).reshape(len(nl_angles), len(nl_mach))
        x_ref = nonlinear["moment_reference_x_m"]

    def table2(values, a, mach):
        """Bilinear in (|a|, Mach), clamped at the ends, odd in a."""
        x = min(max(abs(a), nl_angles[0]), nl_angles[-1])
        m = min(max(mach, nl_mach[0]), nl_mach[-1])
        i = min(max(int(np.searchsorted(nl_angles, x, side="right")) - 1, 0), len(nl_angles) - 2)
        j = min(max(int(np.searchsorted(nl_mach, m, side="right")) - 1, 0), len(nl_mach) - 2)
        u = (x - nl_angles[i]) / (nl_angles[i + 1] - nl_angles[i])
        w = (m - nl_mach[j]) / (nl_mach[j + 1] - nl_mach[j])
        v = ((1 - u) * (1 - w) * values[i, j] + u * (1 - w) * values[i + 1, j]
             + (1 - u) * w * values[i, j + 1] + u * w * values[i + 1, j + 1])
        return -v if a < 0 else v
    a = c["asym"]
    delta_cg = a["cg_offset_m"] * complex(math.cos(a["cg_offset_angle_rad"]), math.sin(a["cg_offset_angle_rad"]))
    cm0_dir = a["c_m0"] * complex(math.cos(a["c_m0_angle_rad"]), math.sin(a["c_m0_angle_rad"]))
    eps = a["thrust_misalignment_rad"] * complex(math.cos(a["thrust_misalignment_angle_rad"]),
                                                 math.sin(a["thrust_misalignment_angle_rad"]))
    noz = a["nozzle_offset_m"] * complex(math.cos(a["nozzle_offset_angle_rad"]), math.sin(a["nozzle_offset_angle_rad"]))
    I1 = 1j

    window = [-math.inf, math.inf]  # one-sided limits at the segment's breakpoints

    def rhs(t, y):
        t = min(max(t, window[0]), window[1])
        xi = complex(y[0], y[1])
        w = complex(y[2], y[3])
        p, phi = y[4], y[5]
        V = interp(t, tt, vel)
        rho, sound = us76(interp(t, tt, alt))
        qbar = 0.5 * rho * V * V
        M = V / sound
        m = interp(t, mt, mass)
        Ip = interp(t, mt, inertia)
        Ix = interp(t, mt, roll_inertia)
        x_cg = interp(t, mt, xcg)
        if pt[0] <= t <= pt[-1]:
            T, mdot = interp(t, pt, thrust), interp(t, pt, mflow)
        else:
            T, mdot = 0.0, 0.0
        r_e = x_noz - x_cg
        cna, xcp, ca = interp(M, mach_t, cna_t), interp(M, mach_t, xcp_t), interp(M, mach_t, ca_t)
        cmq, clp, cld, cnpa = interp(M, mach_t, cmq_t), interp(M, mach_t, clp_t), interp(M, mach_t, cld_t), interp(M, mach_t, cnpa_t)
        qA = qbar * area
        q_ir = -I1 * w
        # Forces on the axis and moments r x F about the c.g. (docs/physics.md §1).
        if nonlinear:
            a_, b_ = xi.imag, xi.real
            f_aero = -qA * complex(table2(nl_cn, b_, M), table2(nl_cn, a_, M))
            mom = I1 * (x_cg - x_ref) * f_aero + qA * d * complex(table2(nl_cm, a_, M), -table2(nl_cm, b_, M))
        else:
            f_aero = -qA * cna * xi
            mom = I1 * (x_cg - xcp) * f_aero
        mom += qA * d * d * cmq * q_ir / V + qA * d * cnpa * (p * d / V) * xi
        mom += -mdot * (r_e * r_e - Ip / m) * q_ir
        mom += -I1 * qA * d * cm0_dir
        mom += -I1 * T * (r_e * eps + noz)
        X = T - qA * ca
        mom += I1 * X * delta_cg
        F = f_aero + T * eps
        L = qA * d * (cld * cant + clp * p * d / (2 * V)) - (delta_cg.conjugate() * F).imag
        dxi = w - I1 * p * xi + F / (m * V) - (X / (m * V)) * xi
        dw = I1 * mom / Ip - I1 * (1 - Ix / Ip) * p * w
        datt = q_ir * complex(math.cos(phi), math.sin(phi))
        return [dxi.real, dxi.imag, dw.real, dw.imag, L / Ix, p, datt.real, datt.imag]

    return rhs, window


def sweep(c):
    """Work-precision runs: every method and tolerance, segment by segment (CPU time)."""
    rhs, window = make_rhs(c)
    t0, t1, dt = c["t_start_s"], c["t_end_s"], c["output_interval_s"]
    grid = np.arange(t0, t1 + 0.5 * dt, dt)
    grid[-1] = min(grid[-1], t1)
    ends = [b for b in c["breakpoints"] if t0 < b < t1] + [t1]
    scale = np.array(c["atol_scale"])
    for method in c["methods"]:
        for tol in c["tolerances"]:
            best, runs, out = float("inf"), 0, None
            while runs < 3 and (runs == 0 or best < 2.0):
                start = time.process_time()
                y, lo, nfev, alpha_t = [0.0] * 8, t0, 0, [0.0]
                for hi in ends:
                    window[0] = np.nextafter(lo, math.inf) if lo > t0 else -math.inf
                    window[1] = np.nextafter(hi, -math.inf) if hi < t1 else math.inf
                    pts = grid[(grid > lo) & (grid <= hi)]
                    on_grid = pts.size > 0 and pts[-1] == hi
                    if not on_grid:
                        pts = np.append(pts, hi)
                    sol = solve_ivp(rhs, (lo, hi), y, method=method, t_eval=pts, rtol=tol, atol=tol * scale)
                    nfev += int(sol.nfev)
                    a_t = [float(v) for v in np.hypot(sol.y[0], sol.y[1])]
                    alpha_t += a_t if on_grid else a_t[:-1]
                    y = list(sol.y[:, -1])
                    lo = hi
                best = min(best, time.process_time() - start)
                runs += 1
                out = {"method": method, "tol": tol, "per_run_s": best, "runs": runs, "nfev": nfev, "alpha_t": alpha_t}
            print(json.dumps(out), flush=True)


def main():
    if sys.argv[1] == "sweep":
        sweep(json.load(open(sys.argv[2])))
        return
    c = json.load(open(sys.argv[1]))
    runs = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    rhs, _ = make_rhs(c)
    t0, t1, dt = c["t_start_s"], c["t_end_s"], c["output_interval_s"]
    grid = np.arange(t0, t1 + 0.5 * dt, dt)
    grid[-1] = min(grid[-1], t1)
    y0 = [0.0] * 8
    best = float("inf")
    for _ in range(runs):
        start = time.perf_counter()
        sol = solve_ivp(rhs, (t0, t1), y0, method="LSODA", t_eval=grid, rtol=c["rtol"], atol=c["atol"])
        best = min(best, time.perf_counter() - start)
    alpha_t = np.hypot(sol.y[0], sol.y[1])
    print(json.dumps({"per_run_s": best, "runs": runs, "nfev": int(sol.nfev), "status": int(sol.status),
                      "final": [float(v) for v in sol.y[:, -1]], "peak_alpha_t_grid": float(alpha_t.max())}))


if __name__ == "__main__":
    main()
