#!/usr/bin/env python3
"""The seed's contour figures beside ours (README, "Against the seed"): C_m0 and thrust
misalignment sweeps of the bundled examples through `rollres run contours`, the intercepts
and their changes between variants.

Usage: scripts/seed_figures.py [path/to/rollres]   (default build/release/rollres)
"""
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ROLLRES = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "release", "rollres")

RUNS = [  # (label, example, sweep, variants, options.flexcor)
    ("2.4 C_m0 with slop", "aerobee150", {"parameter": "c_m0", "from": 0.0, "to": 0.02, "count": 11},
     ["rigid_nonlinear", "elastic"], {"slop": True}),
    ("2.4 eps with bending", "aerobee150", {"parameter": "thrust_misalignment_deg", "from": 0.0, "to": 1.0, "count": 11},
     ["rigid_nonlinear", "elastic"], {"slop": False}),
    ("2.4 eps with slop", "aerobee150", {"parameter": "thrust_misalignment_deg", "from": 0.0, "to": 1.0, "count": 11},
     ["rigid_nonlinear", "elastic"], {"slop": True}),
    ("4.5 eps, induced and nonlinear", "aerobee350", {"parameter": "thrust_misalignment_deg", "from": 0.0, "to": 2.0, "count": 11},
     ["rigid_linear", "rigid_nonlinear"], None),
]


def main():
    for label, example, sweep, variants, flexcor in RUNS:
        with open(os.path.join(ROOT, "examples", example + ".json")) as f:
            case = json.load(f)
        case["options"] = {"sweep": sweep, "variants": variants, "cg_tolerance": {"gamma_family_deg": [0]}}
        if flexcor is not None:
            case["options"]["flexcor"] = flexcor
        out = subprocess.run([ROLLRES, "run", "contours", "-"], input=json.dumps(case), capture_output=True, text=True)
        r = json.loads(out.stdout)
        print(label, "intercepts:", json.dumps(r.get("intercepts")), "changes:", json.dumps(r.get("intercept_changes")))
        for v, pts in r.get("contours", {}).items():
            print("   ", v, [(p["magnitude"], p["dcg_allow_m"]) for p in pts])


if __name__ == "__main__":
    main()
