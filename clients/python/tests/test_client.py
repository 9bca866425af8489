"""The Python client against a real `rollres serve` (started here, on a free port).

Run by ctest (test `python_client`) with Debian's /usr/bin/python3:
    ROLLRES_BINARY=build/release/rollres PYTHONPATH=clients/python/src \
        /usr/bin/python3 -m unittest discover -s clients/python/tests -v
"""
from __future__ import annotations

import copy
import json
import math
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import unittest
from pathlib import Path
from typing import Any, Dict

import rollres

ROOT = Path(__file__).resolve().parents[3]
BINARY = os.environ.get("ROLLRES_BINARY", str(ROOT / "build" / "release" / "rollres"))


class Server:
    """One `rollres serve` process on a free port, with its own data directory."""

    def __init__(self, *args: str, env: Dict[str, str] | None = None) -> None:
        if not os.access(BINARY, os.X_OK):
            raise RuntimeError(f"rollres binary not found at {BINARY} (set ROLLRES_BINARY)")
        self.dir = tempfile.mkdtemp(prefix="rollres-pyclient-")
        port_file = os.path.join(self.dir, "port")
        e = dict(os.environ, ROLLRES_ENABLE_SELFTEST="1", **(env or {}))
        self.log = open(os.path.join(self.dir, "server.log"), "wb")
        self.proc = subprocess.Popen(
            [BINARY, "serve", "--port", "0", "--port-file", port_file, "--data-dir", os.path.join(self.dir, "data"),
             "--workers", "2", *args],
            stdout=self.log, stderr=subprocess.STDOUT, env=e)
        deadline = time.monotonic() + 60
        while not (os.path.exists(port_file) and Path(port_file).read_text().strip()):
            if self.proc.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError("rollres serve did not start: " + Path(self.log.name).read_text()[-2000:])
            time.sleep(0.05)
        self.url = f"http://127.0.0.1:{int(Path(port_file).read_text())}"
        client = rollres.Client(self.url, timeout=30)
        while not client.ready():
            if time.monotonic() > deadline:
                raise RuntimeError("rollres serve is not ready")
            time.sleep(0.05)

    def stop(self) -> None:
        self.proc.terminate()
        try:
            self.proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        self.log.close()
        shutil.rmtree(self.dir, ignore_errors=True)


def setUpModule() -> None:
    global SERVER
    SERVER = Server()


def tearDownModule() -> None:
    SERVER.stop()


def client(**kw: Any) -> rollres.Client:
    return rollres.Client(SERVER.url, timeout=300, **kw)


def request_examples() -> Dict[str, Any]:
    return json.loads((ROOT / "tools" / "openapi" / "request_examples.json").read_text())["operations"]


def merge(target: Any, patch: Any) -> Any:
    """RFC 7396, as tools/openapi/examples.mjs applies it."""
    if not isinstance(patch, dict):
        return patch
    out = dict(target) if isinstance(target, dict) else {}
    for k, v in patch.items():
        if v is None:
            out.pop(k, None)
        else:
            out[k] = merge(out.get(k), v)
    return out


# US customary factors written out here from NIST SP 811 (not read from the service's
# table): the SI value of one US unit, by the SI ending of a field name.
IN, FT, LBM, LBF = 0.0254, 0.3048, 0.45359237, 4.4482216152605
US_OF_SI = [  # (SI ending, US ending, factor), first match wins
    ("altitude_m", "altitude_ft", FT), ("rail_length_m", "rail_length_ft", FT),
    ("_kg_m2", "_slug_ft2", LBF * FT), ("_n_m_rad", "_in_lbf_rad", IN * LBF), ("_n_m2", "_lbf_in2", LBF * IN * IN),
    ("_kg_s", "_lbm_s", LBM), ("_m_s", "_ft_s", FT), ("_m2", "_in2", IN * IN), ("_pa", "_psf", LBF / FT**2),
    ("_kg", "_lbm", LBM), ("_n", "_lbf", LBF), ("_m", "_in", IN),
]


def to_us(v: Any) -> Any:
    if isinstance(v, list):
        return [to_us(x) for x in v]
    if not isinstance(v, dict):
        return v
    out = {}
    for k, x in v.items():
        if k == "source" or k.startswith("c_") or k.startswith("d_c_"):
            out[k] = x if k == "source" else to_us(x)
            continue
        for si, us, f in US_OF_SI:
            if k.endswith(si):
                out[k[: -len(si)] + us] = scale(x, 1 / f)
                break
        else:
            out[k] = to_us(x)
    return out


def to_si(v: Any) -> Any:
    """A US case converted by hand: each US number times its factor."""
    if isinstance(v, list):
        return [to_si(x) for x in v]
    if not isinstance(v, dict):
        return v
    out = {}
    for k, x in v.items():
        if k == "units":
            continue
        if k == "source":
            out[k] = x
            continue
        for si, us, f in US_OF_SI:
            if k.endswith(us) and not k.startswith("c_"):
                out[k[: -len(us)] + si] = scale(x, f)
                break
        else:
            out[k] = to_si(x)
    return out


def scale(x: Any, f: float) -> Any:
    if isinstance(x, bool) or x is None:
        return x
    if isinstance(x, (int, float)):
        return x * f
    if isinstance(x, list):
        return [scale(e, f) for e in x]
    return x


def close(a: Any, b: Any, rel: float, at: str = "") -> None:
    if isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        assert abs(a - b) <= rel * max(abs(a), abs(b), 1e-300), f"{at}: {a} vs {b}"
        return
    assert type(a) is type(b), f"{at}: {type(a).__name__} vs {type(b).__name__}"
    if isinstance(a, dict):
        assert a.keys() == b.keys(), f"{at}: keys differ: {sorted(set(a) ^ set(b))}"
        for k in a:
            if k != "request_sha256":
                close(a[k], b[k], rel, f"{at}/{k}")
    elif isinstance(a, list):
        assert len(a) == len(b), f"{at}: {len(a)} vs {len(b)} items"
        for i, (x, y) in enumerate(zip(a, b)):
            close(x, y, rel, f"{at}/{i}")
    else:
        assert a == b, f"{at}: {a!r} vs {b!r}"


class Analyses(unittest.TestCase):
    def test_examples_are_listed_and_served(self) -> None:
        names = [e["name"] for e in client().examples()]
        self.assertIn("aerobee150", names)
        case = client().example("aerobee150")
        self.assertIn("vehicle", case)
        with self.assertRaises(rollres.NotFound) as cm:
            client().example("no-such-rocket")
        self.assertEqual(cm.exception.status, 404)

    def test_every_openapi_request_example_is_accepted(self) -> None:
        # The examples openapi.yaml shows (tools/openapi/request_examples.json) run on the
        # real server: the schema and the service agree on what a request is.
        c = client()
        by_operation = {"cgTolerance": "cg_tolerance", "finsStiffness": "fins_stiffness",
                        "aeroEstimate": "aero_estimate", "lockInThreshold": "lock_in_threshold",
                        "monteCarlo": "monte_carlo"}
        for operation, listed in request_examples().items():
            method = by_operation.get(operation, operation)
            self.assertIn(method, rollres.ANALYSES)
            for e in listed:
                case = merge(c.example(e["example"]), e.get("merge", {}))
                if e.get("units") == "us":
                    case = dict(to_us(case), units="us")
                with self.subTest(operation=operation, example=e["example"]):
                    if method in ("contours", "lock_in_threshold", "monte_carlo"):  # always a job: accepted, then cancelled
                        job = c.submit(rollres.ANALYSES[method], case)
                        self.assertIn(job.state, ("queued", "running"))
                        c.cancel(job)
                        continue
                    result = getattr(c, method)(case)
                    self.assertIn("provenance", result)
                    self.assertEqual(result["provenance"]["analysis"], rollres.ANALYSES[method])

    def test_motion_result_and_frame(self) -> None:
        c = client()
        case = c.example("aerobee350")
        case["options"] = dict(case.get("options", {}), t_end_s=20)
        result = c.motion(case)
        self.assertEqual(len(result["series"]["time_s"]), result["rows"])
        df = rollres.frame(result)
        self.assertEqual(df.index.name, "time_s")
        self.assertEqual(len(df), result["rows"])
        self.assertAlmostEqual(df["alpha_t_deg"].max(), max(result["series"]["alpha_t_deg"]))
        cols = rollres.columns(result)
        self.assertEqual(cols["p_deg_s"], result["series"]["p_deg_s"])
        # resonance: a list of records becomes one row per time
        res = c.resonance(c.example("aerobee350"))
        rdf = rollres.frame(res)
        self.assertEqual(len(rdf), len(res["points"]))
        self.assertIn("p_res_deg_s", rdf.columns)

    def test_csv_and_svg(self) -> None:
        c = client()
        case = c.example("aerobee350")
        csv = c.trajectory(case, format="csv")
        self.assertTrue(csv.startswith("time_s,altitude_m,"), csv[:80])
        svg = c.motion(dict(case, options=dict(case.get("options", {}), t_end_s=5)), format="svg")
        self.assertIn("<svg", svg[:500])


class Readme(unittest.TestCase):
    def test_the_readme_scripts_run(self) -> None:
        import contextlib
        import io
        for readme in (ROOT / "README.md", ROOT / "clients" / "python" / "README.md"):
            with self.subTest(readme=str(readme)):
                script = readme.read_text().split("```python\n", 1)[1].split("```", 1)[0]
                self.assertLessEqual(len([l for l in script.splitlines() if l.strip()]), 10)
                out = io.StringIO()
                with contextlib.redirect_stdout(out):
                    exec(compile(script.replace("http://127.0.0.1:8080", SERVER.url), str(readme), "exec"), {})
                self.assertIn("succeeded", out.getvalue())


SHARED = ROOT.parent / "shared" / "data" / "openrocket"


class ImportOpenRocket(unittest.TestCase):
    def test_a_real_design_becomes_a_case_every_analysis_takes(self) -> None:
        c = client()
        design = SHARED / "A_simple_model_rocket.ork"
        self.assertTrue(design.exists(), f"{design} is missing (the shared design files)")
        imported = c.import_openrocket(design)
        case = imported["case"]
        self.assertIn("geometry", case["vehicle"])
        self.assertIsInstance(imported["warnings"], list)
        self.assertTrue(any(t["pointer"].startswith("/asymmetries") for t in imported["to_complete"]),
                        imported["to_complete"])
        estimate = c.aero_estimate(case)
        self.assertEqual(estimate["provenance"]["analysis"], "aero/estimate")
        self.assertIn("points", c.resonance(case))
        # the same file as bytes, and a bad file is a problem with its status
        self.assertEqual(c.import_openrocket(design.read_bytes())["case"]["vehicle"]["geometry"],
                         case["vehicle"]["geometry"])
        with self.assertRaises(rollres.InvalidRequest) as cm:
            c.import_openrocket(b"not a zip file")
        self.assertIn(cm.exception.status, (400, 415, 422))

    def test_with_a_motor_file(self) -> None:
        c = client()
        design = SHARED / "A_simple_model_rocket.ork"
        motor = SHARED / "Klima_C6.eng"
        imported = c.import_openrocket(design, motor=motor)
        self.assertIn("case", imported)


class Errors(unittest.TestCase):
    def test_invalid_case_carries_the_problem_and_its_pointers(self) -> None:
        case = client().example("aerobee350")
        case["vehicle"]["reference_diameter_m"] = -1
        case["vehicle"]["colour"] = "red"
        with self.assertRaises(rollres.InvalidRequest) as cm:
            client().resonance(case)
        e = cm.exception
        self.assertEqual(e.status, 422)
        self.assertEqual(e.problem["status"], 422)
        self.assertTrue(e.type.endswith("/invalid-case"), e.type)
        self.assertIn("/vehicle/reference_diameter_m", e.pointers)
        self.assertIn("/vehicle/colour", e.pointers)
        self.assertTrue(all(f.detail for f in e.errors))
        self.assertIn("/vehicle/colour", str(e))

    def test_nan_is_refused_before_sending(self) -> None:
        case = client().example("aerobee350")
        case["asymmetries"]["c_m0"] = math.nan
        with self.assertRaises(ValueError):
            client().resonance(case)

    def test_unknown_job_is_404(self) -> None:
        with self.assertRaises(rollres.NotFound):
            client().job("0" * 32)

    def test_unreachable_service_is_a_transport_error(self) -> None:
        s = socket.socket()
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
        s.close()
        with self.assertRaises(rollres.TransportError):
            rollres.Client(f"http://127.0.0.1:{port}", timeout=5).examples()

    def test_units_argument_is_checked(self) -> None:
        with self.assertRaises(ValueError):
            rollres.Client(SERVER.url, units="imperial")


class Jobs(unittest.TestCase):
    def test_submit_poll_with_progress_and_result(self) -> None:
        c = client()
        seen = []
        job = c.submit("selftest", {"shards": 4, "shard_ms": 50})
        self.assertEqual(job.total, 4)
        done = c.wait(job, progress=seen.append, poll_interval=0.05, timeout=120)
        self.assertEqual(done.state, "succeeded")
        self.assertTrue(seen and seen[-1].state == "succeeded")
        self.assertEqual([j.done for j in seen], sorted(j.done for j in seen), "progress never goes back")
        result = c.result(done)
        self.assertFalse(result["provenance"]["partial"])
        self.assertTrue(any(j.id == job.id for j in c.jobs(page_size=2)))

    def test_cancel_gives_a_partial_result(self) -> None:
        c = client()
        job = c.submit("selftest", {"shards": 200, "shard_ms": 100})
        deadline = time.monotonic() + 120
        while c.job(job).done < 1 and time.monotonic() < deadline:
            time.sleep(0.05)
        cancelled = c.cancel(job)
        self.assertIn(cancelled.state, ("cancelled", "running"))
        final = c.wait(job, timeout=60)
        self.assertEqual(final.state, "cancelled")
        partial = c.result(final)
        self.assertTrue(partial["provenance"]["partial"])
        self.assertLess(final.done, 200)

    def test_not_finished_and_failed(self) -> None:
        c = client()
        job = c.submit("selftest", {"shards": 50, "shard_ms": 200})
        with self.assertRaises(rollres.JobNotFinished):
            c.result(job)
        c.cancel(job)
        failing = c.submit("selftest", {"shards": 2, "shard_ms": 10, "fail_shard": 1})
        final = c.wait(failing, timeout=120)
        self.assertEqual(final.state, "failed")
        self.assertIsNotNone(final.error)
        with self.assertRaises(rollres.JobFailed) as cm:
            c.result(final)
        # The server keeps the exception's text in its log; the job names the failing shard.
        self.assertIn("internal error in shard 1", cm.exception.detail)
        self.assertIn(final.id, cm.exception.detail)

    def test_wait_timeout(self) -> None:
        c = client()
        job = c.submit("selftest", {"shards": 100, "shard_ms": 200})
        with self.assertRaises(rollres.JobTimeout):
            c.wait(job, timeout=0.3, poll_interval=0.1)
        c.cancel(job)

    def test_idempotency_key_returns_the_same_job(self) -> None:
        c = client()
        body = {"shards": 1, "shard_ms": 1}
        a = c.submit("selftest", body, idempotency_key="py-client-test-1")
        b = c.submit("selftest", body, idempotency_key="py-client-test-1")
        self.assertEqual(a.id, b.id)


class Units(unittest.TestCase):
    def test_us_case_and_its_si_twin_give_the_same_results(self) -> None:
        c = client()
        us = to_us(c.example("aerobee350"))
        us["units"] = "us"
        si = to_si(us)  # its SI twin
        self.assertIn("reference_diameter_in", us["vehicle"])
        self.assertIn("reference_diameter_m", si["vehicle"])
        us_si_out = copy.deepcopy(us)
        us_si_out["options"]["units"] = "si"
        for analysis in ("trajectory", "resonance"):
            with self.subTest(analysis=analysis):
                close(c.analyze(analysis, si), c.analyze(analysis, us_si_out), 1e-12)

    def test_results_in_us_units(self) -> None:
        c = client()
        si = c.example("aerobee350")
        a = c.trajectory(si)
        b = c.trajectory(si, units="us")  # Accept-Units: us
        self.assertEqual(b["provenance"]["units"], "us")
        for m, ft in zip(a["series"]["altitude_m"][::50], b["series"]["altitude_ft"][::50]):
            self.assertAlmostEqual(ft * 0.3048, m, delta=1e-9 * max(1.0, abs(m)))
        self.assertIn("apogee_altitude_ft", b["summary"])
        csv = c.trajectory(si, format="csv", units="us")
        self.assertTrue(csv.startswith("time_s,altitude_ft,"), csv[:80])
        # options.units in the case asks the same
        si["options"]["units"] = "us"
        self.assertIn("altitude_ft", c.trajectory(si)["series"])
        # and Accept-Units overrides it
        self.assertIn("altitude_m", c.trajectory(si, units="si")["series"])

    def test_us_job_result(self) -> None:
        c = client()
        si = c.example("aerobee350")
        r = c.run_job("trajectory", si, units="us", timeout=300)  # Accept-Units on the result
        self.assertIn("altitude_ft", r["series"])
        si["options"]["units"] = "us"  # remembered with the job
        job = c.wait(c.submit("trajectory", si), timeout=300)
        self.assertIn("altitude_ft", c.result(job)["series"])
        self.assertIn("altitude_m", c.result(job, units="si")["series"])

    def test_mixed_units_name_the_field(self) -> None:
        us = to_us(client().example("aerobee350"))
        us["units"] = "us"
        us["vehicle"]["reference_diameter_m"] = us["vehicle"].pop("reference_diameter_in") * IN
        with self.assertRaises(rollres.InvalidRequest) as cm:
            client().motion(us)
        self.assertIn("/vehicle/reference_diameter_m", cm.exception.pointers)

    def test_bad_accept_units_is_406(self) -> None:
        with self.assertRaises(rollres.NotAcceptable):
            client().request("POST", "/v1/trajectory", json.dumps(client().example("aerobee350")).encode(),
                             headers={"Accept-Units": "cubits"})


if __name__ == "__main__":
    unittest.main(verbosity=2)
