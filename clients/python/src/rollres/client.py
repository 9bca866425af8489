"""The rollres HTTP client: one method per analysis, the job flow, and the OpenRocket import.

Standard library only (``urllib``). Results are plain ``dict`` objects exactly as the
service sends them (``openapi.yaml`` describes each); :func:`rollres.frame` turns their
time histories into pandas DataFrames when the ``pandas`` extra is installed.
"""
from __future__ import annotations

import json
import math
import os
import time
import urllib.error
import urllib.parse
import urllib.request
from dataclasses import dataclass, field
from typing import Any, Callable, Dict, Iterator, List, Mapping, Optional, Union

from .errors import JobFailed, JobTimeout, ProblemError, TransportError, problem_class

Case = Mapping[str, Any]
PathLike = Union[str, "os.PathLike[str]"]

#: The analyses the service serves, by method name: (analysis name, path).
ANALYSES: Dict[str, str] = {
    "motion": "motion",
    "resonance": "resonance",
    "cg_tolerance": "cg-tolerance",
    "contours": "contours",
    "lock_in_threshold": "lock-in-threshold",
    "flex": "flex",
    "fins_stiffness": "fins/stiffness",
    "trajectory": "trajectory",
    "aero_estimate": "aero/estimate",
    "checks": "checks",
    "monte_carlo": "monte-carlo",
}
_ALWAYS_JOB = {"contours", "lock-in-threshold", "monte-carlo"}
_FORMATS = {"json": "application/json", "csv": "text/csv", "svg": "image/svg+xml"}
_FINISHED = {"succeeded", "failed", "cancelled"}


@dataclass
class Job:
    """A job as ``GET /v1/jobs/{id}`` reports it.

    Attributes:
        id: 32 hexadecimal digits.
        analysis: the analysis name, e.g. ``"contours"``.
        state: ``queued``, ``running``, ``succeeded``, ``failed`` or ``cancelled``.
        done, total: shards (units of work) finished and in all.
        partial: the result lacks some shards (cancelled, or stopped at a limit).
        error: the failure (a problem+json document) when ``failed``.
        raw: the whole document.
    """

    id: str
    analysis: str
    state: str
    done: int
    total: int
    partial: bool = False
    error: Optional[Dict[str, Any]] = None
    raw: Dict[str, Any] = field(default_factory=dict, repr=False)

    @property
    def finished(self) -> bool:
        """True once the job is ``succeeded``, ``failed`` or ``cancelled``."""
        return self.state in _FINISHED

    @property
    def fraction(self) -> float:
        """The fraction of shards done, from 0 to 1."""
        return self.done / self.total if self.total else 0.0

    @classmethod
    def from_json(cls, j: Dict[str, Any]) -> "Job":
        progress = j.get("progress") or {}
        return cls(
            id=str(j["id"]),
            analysis=str(j.get("analysis", "")),
            state=str(j.get("state", "")),
            done=int(progress.get("done", 0)),
            total=int(progress.get("total", 1)),
            partial=bool(j.get("partial", False)),
            error=j.get("error"),
            raw=j,
        )


ProgressCallback = Callable[[Job], None]


def _read_token(token: Optional[str], token_file: Optional[PathLike]) -> Optional[str]:
    if token and token_file:
        raise ValueError("give token or token_file, not both")
    if token_file:
        with open(token_file, encoding="utf-8") as f:
            token = f.read().strip()
        if not token:
            raise ValueError(f"the token file {token_file} is empty")
    if token is None:
        env_file = os.environ.get("ROLLRES_AUTH_TOKEN_FILE")
        token = os.environ.get("ROLLRES_AUTH_TOKEN")
        if not token and env_file:
            return _read_token(None, env_file)
    return token or None


def _json_default(o: Any) -> Any:
    # numpy scalars and arrays, pandas Series: anything with tolist() or item().
    for attr in ("tolist", "item"):
        if hasattr(o, attr):
            return getattr(o, attr)()
    raise TypeError(f"{type(o).__name__} is not JSON serializable")


def _dumps(body: Any) -> bytes:
    # allow_nan=False: NaN is not JSON; the service would answer 422 anyway, but the
    # error is clearer here.
    return json.dumps(body, default=_json_default, allow_nan=False).encode("utf-8")


class Client:
    """A connection to one rollres service.

    Args:
        base_url: the service, e.g. ``"http://127.0.0.1:8080"``.
        token: a bearer token, sent as ``Authorization: Bearer <token>`` (for a server
            started with ``--auth-token-file``).
        token_file: a file holding the token (the same file the server reads). Without
            ``token`` or ``token_file``, the environment's ``ROLLRES_AUTH_TOKEN`` or
            ``ROLLRES_AUTH_TOKEN_FILE`` is used when set.
        timeout: seconds to wait for one HTTP reply (a synchronous analysis may take a
            while; the server's own limit is ``--sync-wall-limit-s``, 60 s by default).
        units: ``"si"`` or ``"us"``: the unit system results are asked for in
            (``Accept-Units``); ``None`` leaves it to the case (``options.units``, else
            the case's ``units``).

    Every method raises :class:`rollres.ProblemError` (or a subclass) for an error reply
    and :class:`rollres.TransportError` when the service cannot be reached.
    """

    def __init__(
        self,
        base_url: str = "http://127.0.0.1:8080",
        *,
        token: Optional[str] = None,
        token_file: Optional[PathLike] = None,
        timeout: float = 120.0,
        units: Optional[str] = None,
    ) -> None:
        self.base_url = base_url.rstrip("/")
        self.timeout = timeout
        self.units = _check_units(units)
        self._token = _read_token(token, token_file)

    # ---- HTTP -----------------------------------------------------------------------------

    def request(
        self,
        method: str,
        path: str,
        body: Optional[bytes] = None,
        *,
        headers: Optional[Mapping[str, str]] = None,
        query: Optional[Mapping[str, Any]] = None,
    ) -> "Response":
        """Sends one request and returns the :class:`Response`; raises for error statuses."""
        url = self.base_url + path
        if query:
            url += "?" + urllib.parse.urlencode({k: v for k, v in query.items() if v is not None})
        h = {"User-Agent": "rollres-python/0.1.0"}
        if body is not None:
            h["Content-Type"] = "application/json"
        if self._token:
            h["Authorization"] = "Bearer " + self._token
        h.update(headers or {})
        req = urllib.request.Request(url, data=body, method=method, headers=h)
        try:
            with urllib.request.urlopen(req, timeout=self.timeout) as r:
                return Response(r.status, dict(r.headers.items()), r.read())
        except urllib.error.HTTPError as e:
            raw = e.read()
            raise _problem(e.code, dict(e.headers.items()) if e.headers else {}, raw) from None
        except urllib.error.URLError as e:
            raise TransportError(f"{method} {url}: {e.reason}") from e
        except (TimeoutError, ConnectionError, OSError) as e:
            raise TransportError(f"{method} {url}: {e}") from e

    def _get_json(self, path: str, **kw: Any) -> Any:
        return self.request("GET", path, **kw).json()

    def _accept(self, fmt: str, units: Optional[str]) -> Dict[str, str]:
        if fmt not in _FORMATS:
            raise ValueError(f"format must be one of {', '.join(_FORMATS)}, not {fmt!r}")
        h = {"Accept": _FORMATS[fmt]}
        u = _check_units(units) or self.units
        if u:
            h["Accept-Units"] = u
        return h

    # ---- analyses -------------------------------------------------------------------------

    def analyze(
        self,
        analysis: str,
        case: Case,
        *,
        format: str = "json",
        units: Optional[str] = None,
        progress: Optional[ProgressCallback] = None,
        poll_interval: float = 0.5,
        timeout: Optional[float] = None,
    ) -> Any:
        """Runs one analysis and returns its result.

        Args:
            analysis: the analysis name (``"motion"``, ``"cg-tolerance"``, ...).
            case: the request: a case (``vehicle``, ``asymmetries``, ``trajectory``,
                ``options``), as ``openapi.yaml`` describes it.
            format: ``"json"`` (a ``dict``), ``"csv"`` or ``"svg"`` (a ``str``).
            units: ``"si"`` or ``"us"`` for the result (``Accept-Units``).
            progress, poll_interval, timeout: for analyses that always run as a job
                (contours), as in :meth:`wait`.
        """
        name = analysis.strip("/").replace("v1/", "")
        if name in _ALWAYS_JOB:
            job = self.submit(name, case)
            job = self.wait(job, progress=progress, poll_interval=poll_interval, timeout=timeout)
            return self.result(job, format=format, units=units)
        r = self.request("POST", "/v1/" + name, _dumps(case), headers=self._accept(format, units))
        return r.json() if format == "json" else r.text()

    def motion(self, case: Case, **kw: Any) -> Any:
        """RPM dynamic option: the roll-pitch-yaw motion about the trajectory, lock-in
        diagnostics and verdict (``POST /v1/motion``). Time histories in ``series``."""
        return self.analyze("motion", case, **kw)

    def resonance(self, case: Case, **kw: Any) -> Any:
        """Steady resonant trim along the trajectory (``POST /v1/resonance``); one record
        per time in ``points``."""
        return self.analyze("resonance", case, **kw)

    def cg_tolerance(self, case: Case, **kw: Any) -> Any:
        """RPM c.g. option (DELCG): required c.g. offset histories and the tolerance
        (``POST /v1/cg-tolerance``)."""
        return self.analyze("cg-tolerance", case, **kw)

    def contours(self, case: Case, **kw: Any) -> Any:
        """Tolerance contours over C_m0 or thrust misalignment (``POST /v1/contours``,
        always a job: this submits it, waits with ``progress``, and returns the result)."""
        return self.analyze("contours", case, **kw)

    def lock_in_threshold(self, case: Case, **kw: Any) -> Any:
        """The dynamic lock-in threshold per c.g.-offset orientation, beside the steady
        tolerance (``POST /v1/lock-in-threshold``, always a job: this submits it, waits with
        ``progress``, and returns the result)."""
        return self.analyze("lock-in-threshold", case, **kw)

    def monte_carlo(self, case: Case, **kw: Any) -> Any:
        """The lock-in probability over dispersed build tolerances (``POST /v1/monte-carlo``,
        always a job: this submits it, waits with ``progress``, and returns the result)."""
        return self.analyze("monte-carlo", case, **kw)

    def flex(self, case: Case, **kw: Any) -> Any:
        """FLEXCOR: beam modes, the steady aeroelastic corrections and the RPM-FLEXCOR
        iteration (``POST /v1/flex``)."""
        return self.analyze("flex", case, **kw)

    def fins_stiffness(self, case: Case, **kw: Any) -> Any:
        """Fin torque-box stiffness, twist, divergence and flutter margins
        (``POST /v1/fins/stiffness``)."""
        return self.analyze("fins/stiffness", case, **kw)

    def trajectory(self, case: Case, **kw: Any) -> Any:
        """The point-mass multi-stage trajectory of ``trajectory.generate``
        (``POST /v1/trajectory``). Time histories in ``series``."""
        return self.analyze("trajectory", case, **kw)

    def aero_estimate(self, case: Case, **kw: Any) -> Any:
        """Barrowman derivatives from ``vehicle.geometry`` (``POST /v1/aero/estimate``)."""
        return self.analyze("aero/estimate", case, **kw)

    def checks(self, design: Case, **kw: Any) -> Any:
        """A design check: a case plus ``criteria``; ``passed`` says whether it passes
        (``POST /v1/checks``)."""
        return self.analyze("checks", design, **kw)

    # ---- jobs -----------------------------------------------------------------------------

    def submit(self, analysis: str, case: Case, *, idempotency_key: Optional[str] = None) -> Job:
        """Submits an analysis as a job (``Prefer: respond-async``) and returns it queued.

        With ``idempotency_key``, the same key and request return the same job (a retry
        after a lost reply does not run it twice)."""
        h = {"Prefer": "respond-async"}
        if idempotency_key:
            h["Idempotency-Key"] = idempotency_key
        name = analysis.strip("/").replace("v1/", "")
        return Job.from_json(self.request("POST", "/v1/" + name, _dumps(case), headers=h).json())

    def job(self, job: Union[Job, str]) -> Job:
        """The job's current state and progress."""
        return Job.from_json(self._get_json("/v1/jobs/" + _job_id(job)))

    def jobs(self, *, page_size: int = 50) -> Iterator[Job]:
        """Every job the service keeps, newest first (following the cursor)."""
        cursor: Optional[str] = None
        while True:
            page = self._get_json("/v1/jobs", query={"limit": page_size, "cursor": cursor})
            for j in page.get("jobs", []):
                yield Job.from_json(j)
            cursor = page.get("next_cursor")
            if not cursor:
                return

    def wait(
        self,
        job: Union[Job, str],
        *,
        progress: Optional[ProgressCallback] = None,
        poll_interval: float = 0.5,
        timeout: Optional[float] = None,
    ) -> Job:
        """Polls until the job is finished and returns it.

        Args:
            progress: called with the :class:`Job` after every poll whose progress or
                state changed (and once at the start).
            poll_interval: seconds between polls (the server's ``Retry-After`` is used when
                it asks for longer).
            timeout: give up after this many seconds with :class:`rollres.JobTimeout` (the
                job goes on); ``None`` waits for ever.
        """
        start = time.monotonic()
        last: Optional[tuple] = None
        while True:
            r = self.request("GET", "/v1/jobs/" + _job_id(job))
            current = Job.from_json(r.json())
            seen = (current.state, current.done, current.total)
            if progress and seen != last:
                progress(current)
            last = seen
            if current.finished:
                return current
            waited = time.monotonic() - start
            if timeout is not None and waited >= timeout:
                raise JobTimeout(current.id, waited)
            delay = poll_interval
            retry = _retry_after(r.headers)
            if retry is not None:
                delay = max(poll_interval, min(retry, 5.0))
            if timeout is not None:
                delay = min(delay, max(0.0, timeout - waited))
            time.sleep(delay)

    def cancel(self, job: Union[Job, str]) -> Job:
        """Cancels the job: running shards stop within a second, finished shards are kept
        (the result is their partial combination). Returns the job as it settled."""
        return Job.from_json(self.request("DELETE", "/v1/jobs/" + _job_id(job)).json())

    def result(
        self,
        job: Union[Job, str],
        *,
        partial: bool = False,
        format: str = "json",
        units: Optional[str] = None,
    ) -> Any:
        """A finished job's result.

        A ``failed`` job raises :class:`rollres.JobFailed` with its error, unless
        ``partial=True`` asks for the shards it finished (a job stopped at its wall-clock or
        interruption limit); a ``cancelled`` job returns its partial result
        (``provenance.partial`` is true). A job still running raises
        :class:`rollres.JobNotFinished`."""
        try:
            r = self.request(
                "GET",
                "/v1/jobs/" + _job_id(job) + "/result",
                headers=self._accept(format, units),
                query={"partial": "true"} if partial else None,
            )
        except ProblemError as e:
            # The job's own error, with its own status; not the route's (no such job, a
            # representation it cannot give, not finished, not authorized).
            if e.status not in (401, 403, 404, 406, 409):
                raise JobFailed(e.status, e.problem, e.retry_after) from None
            raise
        return r.json() if format == "json" else r.text()

    def run_job(
        self,
        analysis: str,
        case: Case,
        *,
        progress: Optional[ProgressCallback] = None,
        poll_interval: float = 0.5,
        timeout: Optional[float] = None,
        idempotency_key: Optional[str] = None,
        format: str = "json",
        units: Optional[str] = None,
    ) -> Any:
        """submit + wait + result in one call."""
        job = self.submit(analysis, case, idempotency_key=idempotency_key)
        job = self.wait(job, progress=progress, poll_interval=poll_interval, timeout=timeout)
        return self.result(job, format=format, units=units)

    # ---- examples, import, operations -----------------------------------------------------

    def examples(self) -> List[Dict[str, Any]]:
        """The bundled example cases: each one's name and the analyses that accept it."""
        return list(self._get_json("/v1/examples")["examples"])

    def example(self, name: str) -> Dict[str, Any]:
        """One bundled example case, ready to pass to an analysis."""
        return dict(self._get_json("/v1/examples/" + urllib.parse.quote(name, safe="")))

    def import_openrocket(
        self,
        design: Union[PathLike, bytes],
        *,
        motor: Optional[Union[PathLike, bytes]] = None,
        simulation: Optional[str] = None,
        trajectory: Optional[str] = None,
        stages_attached: Optional[int] = None,
        roll_model: Optional[str] = None,
    ) -> Dict[str, Any]:
        """Imports an OpenRocket design (``POST /v1/import/openrocket``).

        Returns the service's answer: ``case`` (a request every analysis accepts as it is),
        ``warnings`` (what the file has that rollres cannot represent, by code),
        ``to_complete`` (what to add, with JSON Pointers: the asymmetries, the structure),
        OpenRocket's own figures (``openrocket``) and ``comparison``.

        Args:
            design: the ``.ork`` file (a path, or its bytes).
            motor: a RASP ``.eng`` motor file (a path, or its bytes), sent beside the design
                (multipart ``design`` and ``motor`` parts).
            simulation: the simulation whose flight data is the trajectory, by name.
            trajectory: ``"auto"`` or ``"flight_data"``.
            stages_attached: the flight phase of a multi-stage design (fore stages flying).
            roll_model: ``"strip_theory"`` or ``"openrocket_like"``.
        """
        query = {"simulation": simulation, "trajectory": trajectory,
                 "stages_attached": stages_attached, "roll_model": roll_model}
        data = _read_bytes(design)
        if motor is None:
            body, content_type = data, "application/zip"
        else:
            body, content_type = _multipart({
                "design": ("design.ork", data, "application/zip"),
                "motor": ("motor.eng", _read_bytes(motor), "text/plain"),
            })
        r = self.request("POST", "/v1/import/openrocket", body,
                         headers={"Content-Type": content_type}, query=query)
        return dict(r.json())

    def ready(self) -> bool:
        """True when ``/readyz`` says the service takes work."""
        try:
            self.request("GET", "/readyz")
            return True
        except (ProblemError, TransportError):
            return False

    def openapi(self) -> str:
        """The service's OpenAPI document (YAML text)."""
        return self.request("GET", "/openapi.yaml").text()


@dataclass
class Response:
    """One HTTP reply: status, headers (as sent) and body."""

    status: int
    headers: Dict[str, str]
    body: bytes

    def header(self, name: str) -> Optional[str]:
        """A header's value, by case-insensitive name."""
        for k, v in self.headers.items():
            if k.lower() == name.lower():
                return v
        return None

    def text(self) -> str:
        return self.body.decode("utf-8")

    def json(self) -> Any:
        try:
            return json.loads(self.body)
        except ValueError as e:
            raise TransportError(f"the reply is not JSON: {self.body[:200]!r}") from e


def _problem(status: int, headers: Dict[str, str], raw: bytes) -> ProblemError:
    retry = _retry_after(headers)
    try:
        doc = json.loads(raw) if raw else {}
    except ValueError:
        doc = {}
    if not isinstance(doc, dict) or "status" not in doc:
        doc = {"type": "about:blank", "title": f"HTTP {status}", "status": status,
               "detail": raw[:500].decode("utf-8", "replace")}
    return problem_class(status)(status, doc, retry)


def _retry_after(headers: Mapping[str, str]) -> Optional[float]:
    for k, v in headers.items():
        if k.lower() == "retry-after":
            try:
                x = float(v)
                return x if math.isfinite(x) and x >= 0 else None
            except ValueError:
                return None
    return None


def _job_id(job: Union[Job, str]) -> str:
    return job.id if isinstance(job, Job) else str(job)


def _check_units(units: Optional[str]) -> Optional[str]:
    if units is None:
        return None
    u = units.lower()
    if u not in ("si", "us"):
        raise ValueError(f"units must be 'si' or 'us', not {units!r}")
    return u


def _read_bytes(x: Union[PathLike, bytes]) -> bytes:
    if isinstance(x, (bytes, bytearray)):
        return bytes(x)
    with open(x, "rb") as f:
        return f.read()


def _multipart(files: Mapping[str, tuple]) -> tuple:
    boundary = "rollres" + os.urandom(12).hex()
    out = bytearray()
    for name, (filename, data, ctype) in files.items():
        out += f"--{boundary}\r\n".encode()
        out += f'Content-Disposition: form-data; name="{name}"; filename="{filename}"\r\n'.encode()
        out += f"Content-Type: {ctype}\r\n\r\n".encode()
        out += data + b"\r\n"
    out += f"--{boundary}--\r\n".encode()
    return bytes(out), f"multipart/form-data; boundary={boundary}"
