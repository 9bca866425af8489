#!/usr/bin/env python3
"""Builds examples/aerobee150.json and examples/aerobee350.json.

Every number is either a public figure (docs/physics.md §10) or synthesized, and the
file says which in its `source` members. Synthesized inertias come from component masses
(uniform cylinders, shells and fin plates, combined by the parallel-axis theorem, below);
x_cp, C_ld, C_lp and C_mq come from the service's own Barrowman estimate
(`rollres run aero/estimate`, core/barrowman.hpp) of the geometry written in the file.

Numbers chosen so that an example reproduces a statement of the seed are solved here, by
running the service, and marked "calibrated to seed section N: <statement>" in the file:
rerun this script after a change to the estimate or the analyses and they are solved again.

Usage: scripts/make_examples.py [path/to/rollres]   (default build/release/rollres)
"""
import json
import math
import os
import subprocess
import sys

IN = 0.0254
LB = 0.45359237
LBF = 4.4482216152605
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ROLLRES = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "release", "rollres")
MACH = [0.0, 0.5, 0.8, 0.9, 1.1, 1.2, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0]
# Synthesized axial-force coefficient against MACH: representative of a slender finned
# sounding rocket (subsonic about 0.45, transonic peak about 0.75, falling to about 0.26
# at M 6); not measured for either vehicle.
C_A = [0.45, 0.45, 0.47, 0.55, 0.75, 0.74, 0.62, 0.50, 0.38, 0.32, 0.28, 0.26]


def component(name, mass_lb, x0_in, x1_in, radius_in, kind, fin=None):
    """Mass properties (SI) of a uniform component about its own c.g."""
    m = mass_lb * LB
    L = (x1_in - x0_in) * IN
    R = radius_in * IN
    x = 0.5 * (x0_in + x1_in) * IN
    if kind == "solid":  # uniform solid cylinder
        i_roll = 0.5 * m * R * R
        i_pitch = m * (L * L / 12 + R * R / 4)
    elif kind == "shell":  # thin cylindrical shell
        i_roll = m * R * R
        i_pitch = m * (L * L / 12 + R * R / 2)
    elif kind == "fins":  # N flat plates from the body radius R to R + s (uniform)
        s = fin["span_in"] * IN
        i_roll = m * (R * R + R * s + s * s / 3)
        c = 0.5 * (fin["root_in"] + fin["tip_in"]) * IN
        i_pitch = 0.5 * i_roll + m * c * c / 12  # axisymmetric set: half the polar moment
        a, b = fin["root_in"], fin["tip_in"]
        x = (fin["le_in"] + fin["sweep_in"] * (a + 2 * b) / (3 * (a + b)) + (a * a + a * b + b * b) / (3 * (a + b))) * IN
    else:
        raise ValueError(kind)
    return {"name": name, "m": m, "x": x, "i": i_pitch, "ix": i_roll}


def combine(parts):
    m = sum(p["m"] for p in parts)
    x = sum(p["m"] * p["x"] for p in parts) / m
    i = sum(p["i"] + p["m"] * (p["x"] - x) ** 2 for p in parts)
    ix = sum(p["ix"] for p in parts)
    return {"mass_kg": m, "pitch_inertia_kg_m2": i, "roll_inertia_kg_m2": ix, "x_cg_m": x}


def rounded(d, n=6):
    if isinstance(d, dict):
        return {k: rounded(v, n) for k, v in d.items()}
    if isinstance(d, list):
        return [rounded(v, n) for v in d]
    if isinstance(d, float):
        return float(f"{d:.{n}g}")
    return d


def service(analysis, request):
    out = subprocess.run([ROLLRES, "run", analysis, "-"], input=json.dumps(request), capture_output=True, text=True)
    try:
        return json.loads(out.stdout)
    except json.JSONDecodeError:
        raise SystemExit("rollres run %s failed: %s %s" % (analysis, out.stdout[:400], out.stderr[:400]))


def estimate(geometry, x_cg_m, mach=None):
    res = service("aero/estimate", {"geometry": geometry, "options": {"mach": mach or MACH, "x_cg_m": x_cg_m}})
    if "aero" not in res:
        raise SystemExit(json.dumps(res)[:400])
    aero = res["aero"]
    aero["components"] = [{c["name"]: c for c in e["components"]} for e in res["estimates"]]
    return aero


def fin_json(fin):
    return {"count": 4, "root_chord_m": fin["root_in"] * IN, "tip_chord_m": fin["tip_in"] * IN,
            "span_m": fin["span_in"] * IN, "sweep_m": fin["sweep_in"] * IN, "root_le_x_m": fin["le_in"] * IN}


def geometry(d_in, nose_in, *fins):
    return {
        "reference_diameter_m": d_in * IN,
        "nose": {"shape": "ogive", "length_m": nose_in * IN},
        "fins": [fin_json(f) for f in fins],
    }


def bisect(f, lo, hi, n=40):
    """The root of f on [lo, hi] (f(lo), f(hi) of opposite signs) by n bisections."""
    f_lo = f(lo)
    for _ in range(n):
        m = 0.5 * (lo + hi)
        if (f(m) > 0) == (f_lo > 0):
            lo = m
        else:
            hi = m
    return 0.5 * (lo + hi)


def crossing(case):
    """The nominal resonance crossing (cg-tolerance, linear model) and its altitude (trajectory)."""
    cg = service("cg-tolerance", dict(case, options={"aero_model": "linear", "gamma_family_deg": [0]}))
    t = cg["crossing"]["time_s"]
    if t is None:
        return None, None
    s = service("trajectory", case)["series"]
    return t, interp(t, s["time_s"], s["altitude_m"])


def event(case, kind):
    for e in service("trajectory", case)["events"]:
        if e["kind"] == kind:
            return e
    raise SystemExit("no %s event" % kind)


def induced_tables(alpha_star_deg, c_li_peak, c_yi_per_rad2, c_nyi_per_rad2, top_deg=30.0):
    """Induced roll in the seed's form, C_lI(alpha_T, M) sin(N phi_a), changing sign at alpha*:
    C_lI = 4 c_li_peak (a/a*)(1 - a/a*), peak c_li_peak at a*/2; an induced side force
    C_YI = c_yi a^2 and yaw moment C_nI = c_nyi a^2 (also * sin(N phi_a)); one column per Mach
    end (no Mach dependence). All synthesized."""
    angles = [0.5 * k for k in range(int(2 * top_deg) + 1)]
    a_star = math.radians(alpha_star_deg)
    def table(fn):
        return {"angle_deg": angles, "mach": [0.0, 6.0], "values": [[fn(math.radians(a))] * 2 for a in angles]}
    return {
        "c_li": table(lambda a: 4.0 * c_li_peak * (a / a_star) * (1.0 - a / a_star)),
        "c_yi": table(lambda a: c_yi_per_rad2 * a * a),
        "c_nyi": table(lambda a: c_nyi_per_rad2 * a * a),
    }


def interp(x, xs, ys):
    for k in range(1, len(xs)):
        if x <= xs[k]:
            f = (x - xs[k - 1]) / (xs[k] - xs[k - 1])
            return ys[k - 1] + f * (ys[k] - ys[k - 1])
    return ys[-1]


def stage_json(name, ignition, thrust_lbf, burn_s, isp, loaded, burnt, nozzle_in, separation=None):
    st = {"name": name, "ignition_s": ignition, "thrust_n": thrust_lbf * LBF, "burn_time_s": burn_s,
          "specific_impulse_s": isp, "loaded": loaded, "burnt_out": burnt, "nozzle_x_m": nozzle_in * IN}
    if separation is not None:
        st["separation_s"] = separation
    return st


def structure150(parts_at_40s, length_in, joints_in, radius_in):
    """A FLEXCOR structure (core/flex/structure.hpp wire names): one point block per bay
    between joints, holding the share of each uniform component that lies in the bay;
    one beam segment per bay; the 12 joints. All stiffness and slop figures synthesized."""
    cuts = [0.0] + joints_in + [length_in]
    R = radius_in * IN
    # Airframe: aluminium shell, E = 70 GPa, 15 in diameter, 0.05 in wall: EI = E pi R^3 t.
    ei = 70e9 * math.pi * R ** 3 * (0.05 * IN)
    gj = ei / 1.3  # G = E / 2.6 and J = 2 I for a thin tube
    blocks, segments = [], []
    for k in range(len(cuts) - 1):
        a, b = cuts[k], cuts[k + 1]
        m = mx = 0.0
        for (m_lb, x0, x1) in parts_at_40s:
            lo, hi = max(a, x0), min(b, x1)
            if hi > lo:
                share = m_lb * LB * (hi - lo) / (x1 - x0)
                m += share
                mx += share * 0.5 * (lo + hi) * IN
        L = (b - a) * IN
        blocks.append({"mass_kg": m, "x_m": mx / m, "length_m": 0.0,
                       "pitch_inertia_kg_m2": m * (L * L / 12 + R * R / 4), "roll_inertia_kg_m2": 0.5 * m * R * R})
        segments.append({"x_start_m": a * IN, "x_end_m": b * IN, "ei_y_n_m2": ei, "ei_z_n_m2": ei, "gj_n_m2": gj})
    # Joint compliance equal to about 1 m of airframe (k = EI / 1 m); slop 0.005 deg.
    joints = [{"name": "J%d" % (k + 1), "x_m": x * IN, "k_y_n_m_rad": ei / 1.0, "k_z_n_m_rad": ei / 1.0, "slop_deg": 0.005}
              for k, x in enumerate(joints_in)]
    return {"blocks": blocks, "segments": segments, "joints": joints}


def representative_asymmetries(source):
    """The small manufacturing asymmetries both examples carry (synthesized, not data)."""
    return {
        "source": source,
        "cg_offset_m": 0.0005,
        "cg_offset_angle_deg": 0.0,
        "c_m0": 0.0005,
        "c_m0_angle_deg": 0.0,
        "thrust_misalignment_deg": 0.05,
        "thrust_misalignment_angle_deg": 90.0,
        "nozzle_offset_m": 0.0,
        "nozzle_offset_angle_deg": 0.0,
    }


# Synthesized layout of the sustainer (component, weight lb, stations in): the public dry mass of
# about 278 lb split between the tanks and airframe, the engine and tail, and the fins.
A150_LAYOUT = {"payload": (150, 0, 60), "airframe": (60, 60, 270), "engine": (170, 270, 303), "fins": 48,
               "propellant": (1074, 62, 232)}
A150_BOOSTER_FIN = {"root_in": 36.0, "tip_in": 18.0, "span_in": 18.0, "sweep_in": 18.0, "le_in": 347.0}
SEED_RESONANCE_FT = 58000.0  # seed 2.4 (docs/physics.md §10): roll resonance near 58,000 ft
A150_ALPHA_STAR_DEG = 8.0    # where the synthesized C_lI changes sign
A150_C_LI_PEAK = 0.0005      # its peak, at alpha*/2


def aerobee150_parts(span_in):
    R = 7.5
    fin = {"root_in": 39.0, "tip_in": 27.0, "span_in": span_in, "sweep_in": 12.0, "le_in": 264.0}
    L = A150_LAYOUT
    payload = component("payload and nose", L["payload"][0], L["payload"][1], L["payload"][2], R, "solid")
    airframe = component("tanks and airframe", L["airframe"][0], L["airframe"][1], L["airframe"][2], R, "shell")
    engine = component("engine and tail", L["engine"][0], L["engine"][1], L["engine"][2], R, "solid")
    fins = component("fins", L["fins"], 0, 0, R, "fins", fin)
    prop = component("propellant", L["propellant"][0], L["propellant"][1], L["propellant"][2], R, "solid")
    return fin, [payload, airframe, engine, fins], prop


def aerobee150_aero(fin, x_cg_ref, mach_sep):
    """The aero table: boost rows (the stack with the booster and its fins) up to the Mach at
    separation, the sustainer's after it (the sustainer flies only faster than that)."""
    lo = round(mach_sep, 3)
    mach = [0.0, 0.3, lo, lo + 0.01] + [m for m in MACH if m > lo + 0.01]
    est = estimate(geometry(15.0, 45.0, fin), x_cg_ref, mach)
    cna = [180.0 / math.pi * interp(m, [0.0, 0.8, 1.5, 4.0, 6.0], [0.30, 0.33, 0.42, 0.26, 0.22]) for m in mach]
    aero = {"mach": mach, "c_n_alpha_per_rad": cna, "x_cp_m": list(est["x_cp_m"]), "c_a": [interp(m, MACH, C_A) for m in mach],
            "c_mq": list(est["c_mq"]), "c_lp": list(est["c_lp"]), "c_l_delta_per_rad": list(est["c_l_delta_per_rad"]),
            "c_npa": [0.0] * len(mach)}
    boost = estimate(geometry(15.0, 45.0, fin, A150_BOOSTER_FIN), x_cg_ref, mach)
    for i, m in enumerate(mach):
        if m > lo:
            break
        bf = boost["components"][i]["fins 2"]
        total = cna[i] + bf["c_n_alpha_per_rad"]
        aero["x_cp_m"][i] = (cna[i] * est["x_cp_m"][i] + bf["c_n_alpha_per_rad"] * bf["x_cp_m"]) / total
        aero["c_n_alpha_per_rad"][i] = total
        aero["c_lp"][i] = boost["c_lp"][i]  # both fin sets damp; only the sustainer's fins are canted
        aero["c_mq"][i] = boost["c_mq"][i]
    return aero, est


def aerobee150_case(span_in, mach_sep=0.6, asym=None):
    R = 7.5
    fin, dry, prop = aerobee150_parts(span_in)
    sus_loaded = combine(dry + [prop])
    sus_burnt = combine(dry)
    boost_loaded = combine([component("booster loaded", 540, 303, 383, R, "solid")])
    boost_burnt = combine([component("booster burnt out", 315, 303, 383, R, "solid")])
    # C_mq about the c.g. at 40 s (sustainer 72% burnt), where the resonance is studied.
    f = (40.0 - 2.5) / 52.0
    x_cg_40 = (sus_loaded["x_cg_m"] * sus_loaded["mass_kg"] * (1 - f) + sus_burnt["x_cg_m"] * sus_burnt["mass_kg"] * f) / (
        sus_loaded["mass_kg"] * (1 - f) + sus_burnt["mass_kg"] * f)
    aero, est = aerobee150_aero(fin, x_cg_40, mach_sep)
    L = A150_LAYOUT
    prop_left = L["propellant"][0] * (1 - f)
    parts_40 = [(L["payload"][0], L["payload"][1], L["payload"][2]), (L["airframe"][0], L["airframe"][1], L["airframe"][2]),
                (L["engine"][0], L["engine"][1], L["engine"][2]), (L["fins"], 264, 303),
                (prop_left, L["propellant"][1], L["propellant"][2])]
    joints_in = [30.0, 60.0, 90.0, 115.0, 140.0, 165.0, 190.0, 215.0, 240.0, 262.0, 280.0, 295.0]
    stages = [stage_json("boost", 0.0, 18000.0, 2.5, 200.0, boost_loaded, boost_burnt, 383.0, separation=2.5),
              stage_json("sustainer", 2.5, 4100.0, 52.0, 198.0, sus_loaded, sus_burnt, 303.0)]
    case = {
        "vehicle": {"name": "Aerobee 150 (flight 4.81 class)", "reference_diameter_m": 15.0 * IN,
                    "fins": {"count": 4, "cant_deg": 0.15, "fin1_roll_deg": 0.0}, "aero": aero,
                    "geometry": geometry(15.0, 45.0, fin), "structure": structure150(parts_40, 303.0, joints_in, R)},
        "asymmetries": dict(A150_ASYMMETRIES, **(asym or {})),
        "trajectory": {"generate": {"launch_elevation_deg": 87.0, "rail_length_m": 43.0, "launch_altitude_m": 0.0,
                                    "end": "apogee", "output_interval_s": 0.5, "stages": stages}},
        "options": {"aero_model": "auto", "p_res_form": "exact"},
    }
    return case, x_cg_40


# Synthesized asymmetries of the Aerobee 150 example, calibrated to seed section 2.4 (for the rigid
# run, lock-in around 40 s and breakout near 43 s): a thrust misalignment large enough that an offset
# can hold resonance under thrust (K1^2 >= 4 K2 D_t, docs/physics.md §4) and that a passage from rest
# is captured, and the c.g. offset at which the capture lasts longest with a clean breakout (upward,
# to p_ss). Found by motion runs from launch (notes in aerobee150()): at 0.25 deg no offset of 4-32 mm
# at any orientation stays in the +-5% band longer than 1.6 s; at 0.30 deg the band's exit rises with
# the offset to 42.0-42.3 s at 9-12 mm and orientations 95-125 deg, and stays there (the offset at
# 108 deg, inside that plateau); at 0.325 deg and more, offsets above 7 mm drag the spin down below
# p_res (no breakout, the alpha limit later); near 90 deg, 9-10 mm do the same.
A150_CAPTURE_WINDOW_S = ((39.0, 41.0), (42.0, 44.0))  # the seed's ~40 s and ~43 s, +-1 s
A150_ASYMMETRIES = {"cg_offset_m": 0.010, "cg_offset_angle_deg": 108.0, "c_m0": 0.0005, "c_m0_angle_deg": 0.0,
                    "thrust_misalignment_deg": 0.30, "thrust_misalignment_angle_deg": 90.0,
                    "nozzle_offset_m": 0.0, "nozzle_offset_angle_deg": 0.0}


def aerobee150():
    # Calibrated to seed section 2.4: resonance near 58,000 ft. The fin span is solved so that
    # |p_ss|/p_res first reaches 1 at 58,000 ft (the boost-phase rows do not depend on it much).
    sep = event(aerobee150_case(16.0)[0], "separation")["mach"]
    def miss(span):
        t, alt = crossing(aerobee150_case(span, sep)[0])
        return (alt if t is not None else 1e6) - SEED_RESONANCE_FT * 0.3048
    span = round(bisect(miss, 6.0, 16.0, 30), 3)
    case, x_cg_40 = aerobee150_case(span, sep)
    t_cross, alt_cross = crossing(case)
    # Induced roll in the seed's form (synthesized, scaled by 1/10 as the seed scaled flight 4.81's).
    case["vehicle"]["nonlinear"] = induced_tables(A150_ALPHA_STAR_DEG, A150_C_LI_PEAK, 0.05, -0.1)
    cg = service("cg-tolerance", case)
    worst = cg["tolerance"]["cg_orientation_deg"] if cg["tolerance"] else float("nan")
    # The worst orientations of the vehicle as flown (the family member gamma 0) over the run of valid
    # samples its minimum rests on.
    j = next(j for j, f in enumerate(cg["history"]["family"]) if f["gamma_deg"] == 0.0)
    run = next(s for s in cg["support"] if s["gamma_deg"] == 0.0)["run"]
    flown_deg = [a for t, a in zip(cg["history"]["time_s"], cg["history"]["family"][j]["cg_orientation_deg"])
                 if run["start_s"] <= t <= run["end_s"]]
    motion = service("motion", dict(case, options={"output_interval_s": 0.5}))["summary"]
    band = motion["near_resonance_intervals"][0] if motion["near_resonance_intervals"] else None
    (enter_lo, enter_hi), (exit_lo, exit_hi) = A150_CAPTURE_WINDOW_S
    if not band or not enter_lo <= band["enter_s"] <= enter_hi or not exit_lo <= band["exit_s"] <= exit_hi \
            or motion["verdict"] != "passes_through":
        raise SystemExit("aerobee150: the rigid run no longer reproduces seed 2.4's capture: %s" % json.dumps(motion)[:600])
    capture = ("the rigid run from launch enters the +-5%% band at %.1f s and breaks out at %.1f s, upward to p_ss (%s)"
               % (band["enter_s"], band["exit_s"], motion["verdict"]))
    case["vehicle"]["source"] = {
        "reference_diameter_m": "15 in: docs/physics.md §10 (Aerobee 150/150A, secondary sources, representative)",
        "length": "about 303 in (docs/physics.md §10); the sustainer and payload, the booster adds a synthesized 80 in aft",
        "fins": "four fins (150A, docs/physics.md §10); cant 0.15 deg: seed, flight 4.81 (docs/physics.md §10); fin 1 on +y (convention)",
        "geometry": "fin root 39 in and tip 27 in: docs/physics.md §10 (150A). Calibrated to seed section 2.4: resonance near 58,000 ft, the fin span %.2f in (the 150A's is about 16 in; flight 4.81 flew an Aerobee 150), solved by scripts/make_examples.py so that |p_ss|/p_res reaches 1 at 58,000 ft (%.0f ft at %.2f s). Synthesized: leading-edge sweep 12 in (unswept trailing edge), root leading edge at 264 in (trailing edge at the tail, 303 in), tangent-ogive nose of 45 in (3 calibres)" % (span, alt_cross / 0.3048, t_cross),
        "aero.c_n_alpha_per_rad": "measured C_Na (docs/physics.md §10): 0.30-0.33 /deg subsonic (0.30 assigned to M 0 and 0.33 to M 0.8: synthesized assignment), 0.42 at M 1.5, 0.26 at M 4, 0.22 at M 6; linear in Mach between, converted to per rad. Up to M %.3f (the boost, flown with the booster attached) the booster fins' Barrowman C_Na is added" % round(sep, 3),
        "aero.x_cp_m": "synthesized: Barrowman estimate of `geometry` (rollres aero/estimate). Up to the separation Mach, the boost configuration: the sustainer's measured C_Na at its Barrowman x_cp and the booster's four uncanted fins (synthesized: root 36 in, tip 18 in, span 18 in, sweep 18 in, root leading edge at 347 in) at theirs",
        "aero.c_l_delta_per_rad, aero.c_lp": "synthesized: strip theory on `geometry` (rollres aero/estimate, core/barrowman.hpp); C_lp of the boost rows includes the booster fins (uncanted, so C_ld does not)",
        "aero.c_mq": "synthesized: quasi-steady Barrowman component sum (rollres aero/estimate) about the c.g. at 40 s, x_cg = %.3f m (boost rows: with the booster fins)" % x_cg_40,
        "aero.c_a": "synthesized: representative slender finned rocket values, not measured for this vehicle",
        "aero.c_npa": "not estimated (0)",
        "nonlinear": "synthesized induced roll in the seed's form (docs/physics.md §2): C_lI(alpha_T) sin(4 phi_a) = 0.002 (a/a*)(1 - a/a*) sin(4 phi_a), changing sign at alpha* = 8 deg (peak 0.0005 at 4 deg: the seed scaled flight 4.81's induced roll data by 1/10), an induced side force C_YI = 0.05 a^2 sin(4 phi_a) and yaw moment C_nI = -0.1 a^2 sin(4 phi_a) (a in rad); tabulated every 0.5 deg to 30 deg; no Mach dependence; principal C_N, C_m linear (aero)",
        "mass, propulsion": "filled by the service from trajectory.generate.stages",
        "structure": "12 joints (seed, flight 4.81, docs/physics.md §10). Synthesized: joint stations 30, 60, 90, 115, 140, 165, 190, 215, 240, 262, 280, 295 in; one point mass block per bay holding the bay's share of the component masses at 40 s (sustainer 72% burnt; fins lumped over 264-303 in); airframe EI = E pi R^3 t with E = 70 GPa and a 0.05 in wall, GJ = EI/1.3; joint stiffness EI / 1 m; slop 0.005 deg",
    }
    case["asymmetries"]["source"] = (
        "synthesized (not from flight 4.81). Calibrated to seed section 2.4, for the rigid run lock-in around 40 s and "
        "breakout near 43 s: thrust misalignment 0.30 deg at 90 deg, large enough that an offset can hold resonance "
        "under thrust (K1^2 >= 4 K2 D_t, docs/physics.md §4) and that the passage from rest is captured (at 0.25 deg "
        "no offset of 4-32 mm at any orientation stays in the +-5%% band longer than 1.6 s); the c.g. offset of 10 mm "
        "at 108 deg, inside the plateau where the capture lasts longest with a clean breakout (9-12 mm at 95-125 deg "
        "give the same exit within 0.3 s; from 0.325 deg, offsets above 7 mm drag the spin below p_res instead). "
        "The offset sits 18 deg from the worst orientation of the vehicle as flown (%.1f-%.1f deg over the run) on "
        "purpose: there 10 mm drags the spin below p_res (then the alpha limit) and 8 mm breaks out at 41.6 s. The "
        "tolerance's own worst orientation is %.1f deg, for another member of the trim-plane family: "
        "%s. C_m0 0.0005 (representative)" % (min(flown_deg), max(flown_deg), worst, capture))
    case["trajectory"]["source"] = {
        "boost": "about 18,000 lbf for 2.5 s (docs/physics.md §10). Synthesized: booster 540 lb loaded, 315 lb burnt out (Isp 200 s gives the 225 lb of propellant from the 45,000 lbf s impulse), 80 in long aft of the sustainer, four fins; separation at burnout",
        "sustainer": "about 4,100 lbf for about 52 s, Isp about 198 s, propellant about 1,074 lb, dry mass about 278 lb (docs/physics.md §10). Ignition at boost burnout: docs/physics.md §10 says a boost of about 2.5 s, then a sustainer",
        "payload": "synthesized: 150 lb (the vehicle class), uniform over the first 60 in",
        "inertias": "synthesized from component masses (scripts/make_examples.py): payload 150 lb solid 0-60 in; propellant 1,074 lb solid 62-232 in (the tanks behind the payload); tanks and airframe 60 lb shell 60-270 in; engine and tail 170 lb solid 270-303 in (engine, thrust structure, pressurization: the dry mass's split is synthesized, so that the c.g. moves aft as the propellant burns); fins 4 x 12 lb plates; booster solid 303-383 in; all 15 in diameter",
        "launch": "synthesized: elevation 87 deg, rail (tower) 43 m, launch at sea level (flight 4.81's range is not given in the spec)",
        "nozzle_x_m": "synthesized: at the aft end of each stage (sustainer 303 in, booster 383 in)",
        "end, output_interval_s": "choices, not data: to apogee, sampled every 0.5 s",
    }
    return rounded(case)


def nonlinear_normal_force(aero, crossflow_x_m, d_m, k_cross=1.5, top_deg=30.0):
    """Synthesized nonlinear C_N, C_m tables from the linear aero table: the body's crossflow
    lift C_N = C_Na a + k_cross a^2 (a >= 0; odd by symmetry) acting at crossflow_x_m, with C_m
    about the nose (moment_reference_x_m = 0): -(C_Na a x_cp + k_cross a^2 x_cross) / d."""
    angles = [1.0 * k for k in range(int(top_deg) + 1)]
    mach = aero["mach"]
    c_n, c_m = [], []
    for a_deg in angles:
        a = math.radians(a_deg)
        c_n.append([aero["c_n_alpha_per_rad"][j] * a + k_cross * a * a for j in range(len(mach))])
        c_m.append([-(aero["c_n_alpha_per_rad"][j] * a * aero["x_cp_m"][j] + k_cross * a * a * crossflow_x_m) / d_m
                    for j in range(len(mach))])
    return {"moment_reference_x_m": 0.0,
            "c_n": {"angle_deg": angles, "mach": mach, "values": c_n},
            "c_m": {"angle_deg": angles, "mach": mach, "values": c_m}}


A350_ALPHA_STAR_DEG = 8.0
A350_C_LI_PEAK = 0.0005


def aerobee350():
    R = 11.0
    fin = {"root_in": 50.0, "tip_in": 25.0, "span_in": 34.2, "sweep_in": 34.2, "le_in": 400.45}
    payload = component("payload and nose", 400, 0, 140, R, "solid")
    structure = component("tanks and airframe", 600, 140, 400, R, "shell")
    engine = component("engines and tail", 350, 400, 450.45, R, "solid")
    fins = component("fins", 160, 0, 0, R, "fins", fin)
    prop = component("propellant", 4296, 145, 395, R, "solid")
    sus_loaded = combine([payload, structure, engine, fins, prop])
    sus_burnt = combine([payload, structure, engine, fins])
    nike_loaded = combine([component("Nike loaded", 1300, 450.45, 585.45, 8.25, "solid")])
    nike_burnt = combine([component("Nike burnt out", 550, 450.45, 585.45, 8.25, "solid")])
    f = 0.5
    x_cg_mid = (sus_loaded["x_cg_m"] * sus_loaded["mass_kg"] * (1 - f) + sus_burnt["x_cg_m"] * sus_burnt["mass_kg"] * f) / (
        sus_loaded["mass_kg"] * (1 - f) + sus_burnt["mass_kg"] * f)
    geo = geometry(22.0, 110.0, fin)
    est = estimate(geo, x_cg_mid)
    case = {
        "vehicle": {
            "name": "Aerobee 350",
            "source": {
                "reference_diameter_m": "22 in: docs/physics.md §10",
                "geometry": "Barrowman's Aerobee 350 geometry (spec 9.7): 110 in ogive nose, four fins root 50 in, tip 25 in, span 34.2 in, sweep distance 34.2 in, root leading edge at 400.45 in; body length 450.45 in synthesized (fin trailing edge at the tail)",
                "aero.c_n_alpha_per_rad, aero.x_cp_m": "synthesized: Barrowman estimate of `geometry` (rollres aero/estimate); 21.45 /rad and 390.5 in subsonic against Barrowman's 21.5 /rad and 391 in (spec 9.7)",
                "aero.c_l_delta_per_rad, aero.c_lp": "synthesized: strip theory on `geometry` (rollres aero/estimate)",
                "aero.c_mq": "synthesized: quasi-steady Barrowman component sum about the c.g. at half sustainer burn, x_cg = %.3f m" % x_cg_mid,
                "aero.c_a": "synthesized: representative slender finned rocket values",
                "fins.cant_deg": "synthesized: 0.15 deg, as the Aerobee 150 of flight 4.81 (no public figure for the 350); four fins (spec 9.7), fin 1 on +y (convention)",
                "aero.c_npa": "not estimated (0)",
                "mass, propulsion": "filled by the service from trajectory.generate.stages",
            },
            "reference_diameter_m": 22.0 * IN,
            "fins": {"count": 4, "cant_deg": 0.15, "fin1_roll_deg": 0.0},
            "aero": {
                "mach": MACH,
                "c_n_alpha_per_rad": est["c_n_alpha_per_rad"],
                "x_cp_m": est["x_cp_m"],
                "c_a": C_A,
                "c_mq": est["c_mq"],
                "c_lp": est["c_lp"],
                "c_l_delta_per_rad": est["c_l_delta_per_rad"],
                "c_npa": [0.0] * len(MACH),
            },
            "geometry": geo,
        },
        "asymmetries": representative_asymmetries("synthesized: small representative manufacturing asymmetries"),
        "trajectory": {
            "source": {
                "boost": "Nike boost (docs/physics.md §10). Synthesized: 48,700 lbf for 3.5 s, 1,300 lb loaded and 550 lb burnt out (the flow follows the thrust; the 750 lb of propellant and the impulse imply Isp 227 s), 16.5 in diameter and 135 in long (representative of the Nike M5 booster); separation at burnout",
                "sustainer": "synthesized: four Aerobee 150 sustainer engines (4 x 4,100 lbf for 52 s, Isp 198 s, docs/physics.md §10) with four Aerobee 150 propellant loads (4,296 lb); ignition at boost burnout",
                "inertias": "synthesized from component masses (scripts/make_examples.py): payload 400 lb solid 0-140 in; tanks and airframe 600 lb shell 140-400 in; engines and tail 350 lb solid 400-450 in; fins 4 x 40 lb plates; propellant 4,296 lb solid 145-395 in; Nike solid 450-585 in",
                "launch": "synthesized: elevation 87 deg, rail 43 m, launch altitude 0 m (sea-level site)",
                "nozzle_x_m": "synthesized: at the aft end of each stage (sustainer 450.45 in, Nike 585.45 in)",
                "end, output_interval_s": "choices, not data: to apogee, sampled every 0.5 s",
            },
            "generate": {
                "launch_elevation_deg": 87.0,
                "rail_length_m": 43.0,
                "launch_altitude_m": 0.0,
                "end": "apogee",
                "output_interval_s": 0.5,
                "stages": [
                    stage_json("Nike boost", 0.0, 48700.0, 3.5, None, nike_loaded, nike_burnt, 585.45, separation=3.5),
                    stage_json("sustainer", 3.5, 16400.0, 52.0, 198.0, sus_loaded, sus_burnt, 450.45),
                ],
            },
        },
        "options": {"aero_model": "auto", "p_res_form": "exact"},
    }
    del case["trajectory"]["generate"]["stages"][0]["specific_impulse_s"]  # the flow follows the thrust
    # Nonlinear C_N, C_m (the body's crossflow lift at half the body length) and induced roll in
    # the seed's form, all synthesized: the seed's 4.5 runs the Aerobee 350 with both.
    nl = nonlinear_normal_force(case["vehicle"]["aero"], 0.5 * 450.45 * IN, 22.0 * IN)
    nl.update(induced_tables(A350_ALPHA_STAR_DEG, A350_C_LI_PEAK, 0.05, -0.1))
    case["vehicle"]["nonlinear"] = nl
    case["vehicle"]["source"]["nonlinear"] = (
        "synthesized: C_N = C_Na a + 1.5 a^2 (a in rad; the body's crossflow lift, odd by symmetry) with the crossflow "
        "part at half the body length (225.2 in), C_m about the nose from the linear x_cp and that station, every 1 deg "
        "to 30 deg at the aero table's Mach numbers; induced roll in the seed's form, C_lI = %.4g (a/a*)(1 - a/a*) "
        "sin(4 phi_a) changing sign at alpha* = %g deg, induced side force C_YI = 0.05 a^2 sin(4 phi_a) and yaw "
        "moment C_nI = -0.1 a^2 sin(4 phi_a), every 0.5 deg to 30 deg, no Mach dependence"
        % (4 * A350_C_LI_PEAK, A350_ALPHA_STAR_DEG))
    return rounded(case)


def main():
    for name, build in (("aerobee150", aerobee150), ("aerobee350", aerobee350)):
        path = os.path.join(ROOT, "examples", name + ".json")
        case = build()  # before opening: a failed calibration leaves the file as it was
        with open(path, "w") as f:
            json.dump(case, f, indent=2)
            f.write("\n")
        print("wrote", path)


if __name__ == "__main__":
    main()
