openapi: 3.1.0
info:
  title: rollres
  version: 0.1.0
  summary: Sounding-rocket roll resonance and roll lock-in analysis (RPM and FLEXCOR, rebuilt).
  description: |
    One request is one complete, self-describing case: `vehicle`, `asymmetries`,
    `trajectory` and `options`. Units are in the field names (SI; angles in degrees,
    rates in deg/s). Unknown keys are errors. Every number must be finite.

    Errors are RFC 9457 `application/problem+json` with `errors: [{pointer, detail}]`:
    400 malformed JSON, 422 invalid case, 413 too large, 404 unknown resource,
    429 queue full (with Retry-After), 503 not ready. A numerical outcome (the
    integrator stopped, no resonance crossed, no root found) is a result with a named
    status, never an error.

    Limits: request body 8 MiB (`--max-body-bytes`); any one table 20000 points.
    Analysis-specific limits are stated with each analysis's options.

    Jobs: `Prefer: respond-async` runs any analysis as a job (contour sweeps always are):
    `202 Accepted` with `Location: /v1/jobs/{id}` and `Retry-After`. A job is split into
    shards (units of work) persisted in the job store as each finishes (SQLite by default;
    PostgreSQL with `--store postgresql://...`, shared by any number of replicas, any of
    which serves, cancels and runs any job), so a restarted server resumes every queued or
    running job and redoes only unfinished shards. With an
    `Idempotency-Key`, the same key and request return the same job; the same key with
    another request is a 422. At most `--queue-limit` jobs (default 64) wait to start;
    beyond that, 429 with Retry-After. Each job has a wall-clock limit
    (`--job-wall-limit-s`, default 3600 s, on its running time summed over restarts: the
    job's `run_s`); a job whose shard was running each of `--job-max-interruptions` times
    a server died (default 3; a SIGTERM drain does not count, and deaths while different
    shards ran do not add up) fails instead of running it again, and a failed job's
    finished shards are at `/v1/jobs/{id}/result?partial=true`. While the job store cannot
    be reached or written, `/readyz` and submissions answer 503 with Retry-After; the queue
    retries by itself. Each
    synchronous request has a wall-clock limit too (`--sync-wall-limit-s`, default 60 s;
    past it, 503 `time-limit`: send it as a job). A finished job, its result and its
    Idempotency-Key are kept for `--job-retention-s` (default 604800 s, 7 days; 0 keeps
    them for ever) after it finishes, then deleted: its URLs become 404. Queued and running
    jobs are never deleted. Bodies must be JSON (except the design
    files of /v1/import/openrocket): a missing Content-Type and curl's default
    `application/x-www-form-urlencoded` are read as JSON, another type is a 415. `Accept` picks JSON (default), CSV or SVG where an analysis
    has them (406 otherwise).

    Test-only facility: with `ROLLRES_ENABLE_SELFTEST=1` in the server's environment, the
    server also registers `POST /v1/selftest`, a diagnostic analysis for the job-queue
    tests: `{"shards": N, "shard_ms": M, "fail_shard": K}` runs N shards that each sleep M
    ms and return the sum of k^2 for k up to the shard index (shard K, if given, fails).
    It is not listed here and not registered by default.

    Hardening (what every request meets before its analysis; docs/service.md). Every reply
    carries `X-Request-Id` (the client's, when it is 1 to 128 visible ASCII characters,
    else a new one) and every problem its `request_id`; an internal error is a 500 whose
    detail is only that id, and the server log explains it under the same id. A body must
    be valid UTF-8 JSON: an invalid byte is a 400 naming its offset and the pointer of the
    string it sits in. Headers must be UTF-8 text without control characters, and the path
    valid UTF-8 once percent-decoded (400, `bad-request`, naming the `header`). The
    request head is at most `--max-header-bytes` (16384) with at most `--max-headers`
    (100) fields, else 431; a request target over 8192 bytes is a 414; an invalid
    Content-Length or a Transfer-Encoding other than `chunked` is an immediate 400; a POST
    without a length is a 411. `--max-body-bytes` bounds the body after decoding
    (`Content-Encoding` gzip, deflate or br; chunked or not), counted while it is read: a
    bomb is cut at the limit with a 413. The head must arrive within
    `--header-timeout-s` (10 s) and the body within `--body-timeout-s` (60 s), else 408;
    an idle keep-alive connection closes after `--keep-alive-timeout-s` (5 s) and carries
    at most `--keep-alive-max` (1000) requests. Past `--max-connections` (512) open
    connections, or `--sync-queue-limit` analysis requests waiting on a worker (default 4
    per worker), the answer is a fast 503 `busy` with `Retry-After`. Validation and the
    computation of every analysis run on the worker pool, never on a connection thread,
    and stop at the synchronous wall limit.

    Authentication is optional: with `--auth-token-file` (one bearer token a line), every
    `/v1/*` route and `/metrics` need `Authorization: Bearer <token>` (401 with
    `WWW-Authenticate` otherwise); `/livez`, `/readyz`, `/openapi.yaml` and `/ui` stay open.

    Units: SI by default. A case may be written in US customary units instead
    (`"units": "us"`: lengths in inches, masses in lbm, forces in lbf, inertias in slug ft^2,
    pressures in psf, altitudes, downrange and rail length in ft, speeds in ft/s); each
    request schema has a `...Us` twin listing those spellings. It is converted to SI once,
    on arrival; results come in the system `options.units` or the `Accept-Units` header asks
    for (default: the case's). See CaseUnits and ResultUnits.

    Every result carries `provenance`: service version, SHA-256 of the canonical
    request (the request with every default filled in, keys sorted), the model variant,
    the options used, and warnings (for example a table lookup clamped at its edge).
  license:
    name: Apache License 2.0
    identifier: Apache-2.0
servers:
  - url: http://127.0.0.1:8080
# A bearer token when the server runs with --auth-token-file; none otherwise.
security:
  - bearerAuth: []
  - {}
tags:
  - name: analyses
    description: 'One request, one complete case, one analysis: synchronous, or a job with `Prefer: respond-async`.'
  - name: jobs
    description: Queued analyses, persisted and resumed after a restart; progress, cancellation and results.
  - name: import
    description: Designs from other tools (OpenRocket) made into rollres cases.
  - name: operations
    description: Liveness, readiness, metrics, this document, the browser page and the bundled examples.
paths:
  # ---- analyses -------------------------------------------------------------------------
  /v1/motion:
    post:
      tags: [analyses]
      summary: Dynamic motion about a trajectory (RPM dynamic option)
      operationId: motion
      description: |
        Integrates the body-axis roll-pitch-yaw equations (docs/physics.md §2) about the
        trajectory with ARKODE's explicit Dormand-Prince 5(4) by default (CVODE Adams or BDF, or
        another explicit table, on request), and reports time histories,
        the lock-in diagnostics and a verdict. The run stops at `t_end_s`, at the end of the
        trajectory table, or when alpha_T reaches `alpha_t_limit_deg`. A solver failure is a
        result (`status: integrator_failed`), not an error.

        Limits: simulated time (`t_end_s - t_start_s`) at most 3600 s; at most 200000 rows on
        the output grid (`(t_end_s - t_start_s) / output_interval_s + 1`). A request past a
        limit is a 422 naming the option. A long run goes as a job (`Prefer: respond-async`).

        `Accept: text/csv` returns the time histories, one row per sample, with the columns of
        `series` in order and `event` last. `Accept: image/svg+xml` returns the plots: the
        alpha-beta locus, the inertial attitude locus, alpha_T and p with p_res against time,
        and |p|/p_res with the lock-in band, with the resonance crossings and the peak marked.
      parameters:
        - $ref: '#/components/parameters/Prefer'
        - $ref: '#/components/parameters/IdempotencyKey'
        - $ref: '#/components/parameters/AcceptUnits'
      requestBody:
        required: true
        content:
          application/json:
            schema:
              anyOf: [{$ref: '#/components/schemas/MotionRequest'}, {$ref: '#/components/schemas/MotionRequestUs'}]
            examples:
              aerobee150: {$ref: '#/components/examples/aerobee150'}
              aerobee350: {$ref: '#/components/examples/aerobee350'}
              aerobee350_us: {$ref: '#/components/examples/aerobee350_us'}
      responses:
        '200':
          description: The motion result, with provenance.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/MotionResult'}
            text/csv:
              schema: {type: string}
            image/png:
              schema: {type: string, format: binary, description: the same plots rendered by librsvg (2 device px per SVG px)}
            application/pdf:
              schema: {type: string, format: binary, description: the same plots as a one-page vector PDF}
            image/svg+xml:
              schema:
                type: string
                description: The alpha-beta locus, the inertial attitude locus, alpha_T and p with p_res against time, and |p|/p_res with the lock-in band; resonance crossings and the peak marked.
        '202': {$ref: '#/components/responses/Accepted'}
        '400': {$ref: '#/components/responses/Problem'}
        '406': {$ref: '#/components/responses/Problem'}
        '413': {$ref: '#/components/responses/Problem'}
        '422': {$ref: '#/components/responses/Problem'}
        '429': {$ref: '#/components/responses/Problem'}
  /v1/resonance:
    post:
      tags: [analyses]
      summary: Equilibrium resonance along a trajectory or at given points
      operationId: resonance
      description: |
        At every trajectory time point (or at `options.times_s`): the pitch frequency omega,
        the resonant spin p_res, the quasi-steady spin p_ss, p/p_res, and the steady trim at a
        held spin (docs/physics.md §3) with its amplitude, phase arg(xi_ss/xi_st) and
        amplification |xi_ss|/alpha_ST. The held spin is p_res(t) in the sense of the
        fin-driven spin (`spin: resonance`) or p_ss(t) (`spin: steady_roll`); pdot is its
        derivative along the trajectory.

        Linear aerodynamics: the closed form. Nonlinear and induced aerodynamics: Newton on
        the steady equations of section 2 (the motion option's loads), continued in p from
        p = 0 by pseudo-arclength, so every root at the held spin is reported with its
        branch, and the folds and the peak of alpha_T(p); and the seed's p1/p2 point B
        (reconstructed). `response_curve` returns the whole traced curve at one time.

        Points without a trim are results with a `status` (no_aerodynamics,
        statically_unstable, not_converged). `Accept: text/csv` gives one row per point.
        Cost: the nonlinear exact method traces a response curve per point (a few milliseconds).
      parameters:
        - $ref: '#/components/parameters/Prefer'
        - $ref: '#/components/parameters/IdempotencyKey'
        - $ref: '#/components/parameters/AcceptUnits'
      requestBody:
        required: true
        content:
          application/json:
            schema:
              anyOf: [{$ref: '#/components/schemas/ResonanceRequest'}, {$ref: '#/components/schemas/ResonanceRequestUs'}]
            examples:
              aerobee150: {$ref: '#/components/examples/aerobee150'}
              aerobee350: {$ref: '#/components/examples/aerobee350'}
      responses:
        '200':
          description: The resonance history, with provenance.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ResonanceResult'}
            text/csv:
              schema: {type: string}
            image/png:
              schema: {type: string, format: binary, description: the same plots rendered by librsvg (2 device px per SVG px)}
            application/pdf:
              schema: {type: string, format: binary, description: the same plots as a one-page vector PDF}
            image/svg+xml:
              schema:
                type: string
                description: 'The response curve alpha_T(p) (when options.response_curve asks for one) with p_res, the peak and the folds marked; |p_ss|/p_res and the steady trim against time.'
        '202': {$ref: '#/components/responses/Accepted'}
        '400': {$ref: '#/components/responses/Problem'}
        '406': {$ref: '#/components/responses/Problem'}
        '413': {$ref: '#/components/responses/Problem'}
        '422': {$ref: '#/components/responses/Problem'}
        '429': {$ref: '#/components/responses/Problem'}
  /v1/cg-tolerance:
    post:
      tags: [analyses]
      summary: Required c.g. offset histories and the tolerance (RPM c.g. option)
      operationId: cgTolerance
      description: |
        The seed's DELCG (docs/physics.md §4). At each time in the analysis window: the
        resonant spin and its rate, the resonant trim alpha_R without the c.g. offset
        (linear: closed form; nonlinear: the seed's p1/p2 point B), and the required offset
        dcg_req for each orientation of the Gamma family (every asymmetry rotated about the
        axis by Gamma), with the c.g. orientation that retards the roll most, found
        numerically. dcg_req is the smallest positive root of K2 dcg^2 - K1 dcg + D_t = 0;
        `none_needed` when D_t <= 0; `no_offset_holds` (no number) when there is no real root.
        Validity (docs/physics.md §4): a point whose steady solution does not hold is reported
        with its reason and never sets a tolerance: `trim_out_of_range` (the resonant trim beyond
        options.max_trim_deg, or beyond the nonlinear tables' range), `near_singular` (the
        damping denominator p b + pdot near zero), `discontinuity` (near a jump in thrust or
        mass). Each side of a jump is evaluated one-sidedly (history.side before/after). The
        tolerance says what it rests on (count, fraction, the span within 10% of the minimum),
        is refined around the minimizing time, and is flagged `fragile_tolerance` when it rests
        on fewer than 3 samples or on one side of a jump. When no valid time holds an offset the
        status is `no_offset_holds_anywhere`, with lock_in_margin.
        A cancelled job's shard has `status: cancelled` and no tolerance.

        The window runs from the nominal resonance crossing (the quasi-steady spin of the
        symmetric vehicle first reaching p_res, or with `crossing_from: motion` its spin in a
        motion run from rest) to the end of the trajectory, unless given.
        Without a crossing the result is `status: no_resonance` with the closest approach of
        p/p_res. The tolerance is the `minimum` over the family and the window, or the seed's
        `gamma_intersection` rule (the lowest meeting of the family where alpha_R = alpha*,
        the angle where C_lI changes sign; without a meeting it falls back to the minimum and
        says so). `Accept: text/csv` gives the histories, one row per time.
      parameters:
        - $ref: '#/components/parameters/Prefer'
        - $ref: '#/components/parameters/IdempotencyKey'
        - $ref: '#/components/parameters/AcceptUnits'
      requestBody:
        required: true
        content:
          application/json:
            schema:
              anyOf: [{$ref: '#/components/schemas/CgToleranceRequest'}, {$ref: '#/components/schemas/CgToleranceRequestUs'}]
            examples:
              aerobee150: {$ref: '#/components/examples/aerobee150'}
              aerobee350: {$ref: '#/components/examples/aerobee350'}
      responses:
        '200':
          description: The required-offset histories and the tolerance, with provenance.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/CgToleranceResult'}
            text/csv:
              schema: {type: string}
            image/png:
              schema: {type: string, format: binary, description: the same plots rendered by librsvg (2 device px per SVG px)}
            application/pdf:
              schema: {type: string, format: binary, description: the same plots as a one-page vector PDF}
            image/svg+xml:
              schema:
                type: string
                description: 'The dcg_req(t) family (one curve per Gamma, in mm) with the tolerance, the nominal crossing and the window marked; |p_ss|/p_res against time.'
        '202': {$ref: '#/components/responses/Accepted'}
        '400': {$ref: '#/components/responses/Problem'}
        '406': {$ref: '#/components/responses/Problem'}
        '413': {$ref: '#/components/responses/Problem'}
        '422': {$ref: '#/components/responses/Problem'}
        '429': {$ref: '#/components/responses/Problem'}
  /v1/contours:
    post:
      tags: [analyses]
      summary: Tolerance contour sweep (always a job)
      description: |
        The allowable c.g. offset against an asymmetry magnitude (C_m0 at the case's fixed
        thrust misalignment, or the misalignment at the case's fixed C_m0), per model
        variant, with the intercept at dcg = 0 (linear interpolation between sweep points)
        and its percent change between variants, as the seed reports it. Each point is the
        /v1/cg-tolerance tolerance of the case at that magnitude with the c.g. offset removed.
        Optional verification runs the motion option along the trajectory with the offset at
        inside_factor and outside_factor times the allowable value, at the orientation that
        set it; with `verify.mode: threshold` it runs instead the dynamic lock-in threshold
        search of /v1/lock-in-threshold at each point (`threshold`: threshold_m, below_m,
        ratio_to_steady, runs), the dynamic contour drawn beside the steady one. One shard per magnitude: progress counts magnitudes, a resumed job redoes
        only unfinished ones, and a cancelled job's result holds the finished magnitudes.
        Limit: 500 magnitudes. The `elastic` variant runs the RPM-FLEXCOR iteration (/v1/flex)
        on `vehicle.structure` (with `vehicle.fin_structure`'s fins coupled, when given) at every
        magnitude and computes the tolerance of the corrected vehicle; each of its points
        reports the iteration status under `flexcor`.
        The job's result with `Accept: image/svg+xml` plots the allowable dcg against the
        magnitude per variant, with the intercepts and the verification runs marked.
      operationId: contours
      parameters:
        - $ref: '#/components/parameters/IdempotencyKey'
        - $ref: '#/components/parameters/AcceptUnits'
      requestBody:
        required: true
        content:
          application/json:
            schema:
              anyOf: [{$ref: '#/components/schemas/ContoursRequest'}, {$ref: '#/components/schemas/ContoursRequestUs'}]
            examples:
              aerobee150_contours: {$ref: '#/components/examples/aerobee150_contours'}
      responses:
        '202': {$ref: '#/components/responses/Accepted'}
        '400': {$ref: '#/components/responses/Problem'}
        '413': {$ref: '#/components/responses/Problem'}
        '422': {$ref: '#/components/responses/Problem'}
        '429': {$ref: '#/components/responses/Problem'}
  /v1/lock-in-threshold:
    post:
      tags: [analyses]
      summary: Dynamic lock-in threshold by simulation (always a job)
      description: |
        The smallest lateral c.g. offset at which the full motion (/v1/motion) locks in, per
        offset orientation, beside the steady tolerance of /v1/cg-tolerance for the same case
        and form (docs/physics.md §4). For each orientation (default 12, evenly over 360 deg from
        the static trim direction of the case's other asymmetries) the search runs the motion
        at the steady tolerance (else `start_offset_m`, else max_offset_m / 64), grows the
        offset geometrically (`growth`) until a run locks in (verdict `locked_in`, or alpha_T
        reaches `alpha_t_limit_deg` when given, else the motion's default stop of 30 deg) or
        `max_offset_m` is reached (`no_lock_in_below`), or steps down to `min_offset_m` when
        the first run already locks in (`locked_at_minimum`), then bisects to
        `relative_tolerance`. The case's own c.g. offset is replaced by each run's. Each
        orientation reports its threshold, the largest passing offset, every run and the
        verdicts on each side, and `max_runs`, the stated cap on its runs; the result gives the
        worst orientation, the ratio threshold / steady tolerance, and for each orientation
        whose threshold lies below the steady tolerance `below_steady`: where the motion
        locked in and why the steady analysis missed it. One shard per orientation: progress
        counts orientations, a resumed job redoes only unfinished ones, and a cancelled job's
        result holds the finished orientations. Limits: 72 orientations; each search at most
        `max_runs` motion runs (about 30 with the defaults).
        The job's result with `Accept: image/svg+xml` plots the threshold against the
        orientation with the steady tolerance as a reference line; `text/csv` has one row per
        orientation.
      operationId: lockInThreshold
      parameters:
        - $ref: '#/components/parameters/IdempotencyKey'
        - $ref: '#/components/parameters/AcceptUnits'
      requestBody:
        required: true
        content:
          application/json:
            schema:
              anyOf: [{$ref: '#/components/schemas/LockInThresholdRequest'}, {$ref: '#/components/schemas/LockInThresholdRequestUs'}]
            examples:
              aerobee150_lockInThreshold: {$ref: '#/components/examples/aerobee150_lockInThreshold'}
      responses:
        '202': {$ref: '#/components/responses/Accepted'}
        '400': {$ref: '#/components/responses/Problem'}
        '413': {$ref: '#/components/responses/Problem'}
        '422': {$ref: '#/components/responses/Problem'}
        '429': {$ref: '#/components/responses/Problem'}
  /v1/flex:
    post:
      tags: [analyses]
      summary: FLEXCOR elastic corrections, optionally iterated with RPM
      operationId: flex
      description: |
        Builds beam finite elements from `vehicle.structure` (blocks, segments, joints as
        rotational springs), the free-free bending modes per plane and the twist modes, and
        solves the steady aeroelastic equation `[E] lambda = [A] gamma + {C}` at the linear RPM
        resonant state (p = p_res) at `options.time_s` (default: the nominal resonance time,
        where p_ss first reaches p_res). Reports `[F][E]^-1[A]` (rows X Y Z L M N, columns
        alpha, -beta, p, q, r), `[F][E]^-1{C}`, the corrected derivatives and equivalent
        asymmetries, the slop kinks (iterated until the pattern settles) and the deflection.
        `E` losing positive definiteness is `status: divergence` with the critical dynamic
        pressure or spin; no corrections are returned past it. With `options.iterate` the
        RPM-FLEXCOR passes run until the tolerance changes by less than
        `convergence_fraction`; every pass is reported.

        The tolerance is the c.g. tolerance of /v1/cg-tolerance (DELCG) by default; single-time
        measures are offered too: the smallest c.g. offset at the FLEXCOR time (`cg_offset`), or
        the C_m0 / eps magnitude at which resonance holds with no offset (`c_m0_intercept`,
        `eps_intercept`; these need induced roll). When a pass has no tolerance, the passes
        converge on RPM's resonant trim amplitude instead (`converged_on`). Limits: 2000 blocks,
        2000 segments, 200 joints.
      parameters:
        - $ref: '#/components/parameters/Prefer'
        - $ref: '#/components/parameters/IdempotencyKey'
        - $ref: '#/components/parameters/AcceptUnits'
      requestBody:
        required: true
        content:
          application/json:
            schema:
              anyOf: [{$ref: '#/components/schemas/FlexRequest'}, {$ref: '#/components/schemas/FlexRequestUs'}]
            examples:
              aerobee150: {$ref: '#/components/examples/aerobee150'}
      responses:
        '200':
          description: 'The FLEXCOR result, with provenance. Accept text/csv gives the solved deflection (station_m, v_m, w_m).'
          content:
            application/json:
              schema: {$ref: '#/components/schemas/FlexResult'}
            text/csv:
              schema: {type: string}
            image/png:
              schema: {type: string, format: binary, description: the same plots rendered by librsvg (2 device px per SVG px)}
            application/pdf:
              schema: {type: string, format: binary, description: the same plots as a one-page vector PDF}
            image/svg+xml:
              schema:
                type: string
                description: The three lowest pitch bending mode shapes (each scaled to a largest deflection of 1), the steady aeroelastic deflection in mm at the resonant state, the axial load in kN when there is thrust or drag, and the tolerance per RPM-FLEXCOR pass when the request iterated. 406 when the result has none of these.
        '202': {$ref: '#/components/responses/Accepted'}
        '400': {$ref: '#/components/responses/Problem'}
        '406': {$ref: '#/components/responses/Problem'}
        '413': {$ref: '#/components/responses/Problem'}
        '422': {$ref: '#/components/responses/Problem'}
        '429': {$ref: '#/components/responses/Problem'}
  /v1/fins/stiffness:
    post:
      tags: [analyses]
      summary: Fin stiffness, elastic axis and fin aeroelastic figures
      operationId: finsStiffness
      description: |
        Torque-box generalized stiffnesses with taper (docs/physics.md §7), the multi-cell
        torsion constant `J = 4 A^T S^-1 A` when `cells` are given, the elastic axis, and at
        every trajectory point (or `options.times_s`): the fin twist under load, the loss of
        effectiveness (uniform incidence: fin C_Na and C_ld; spanwise-linear: C_lp), the
        divergence dynamic pressure with its margin, and the NACA TN 4197 flutter velocity
        (original constant; needs `shear_modulus_pa`). `Accept: text/csv` returns the series, `Accept: image/svg+xml` the plots.
      parameters:
        - $ref: '#/components/parameters/Prefer'
        - $ref: '#/components/parameters/IdempotencyKey'
        - $ref: '#/components/parameters/AcceptUnits'
      requestBody:
        required: true
        content:
          application/json:
            schema:
              anyOf: [{$ref: '#/components/schemas/FinsRequest'}, {$ref: '#/components/schemas/FinsRequestUs'}]
            examples:
              aerobee150_finsStiffness: {$ref: '#/components/examples/aerobee150_finsStiffness'}
      responses:
        '200':
          description: The fin figures, with provenance.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/FinsResult'}
            text/csv:
              schema: {type: string}
            image/png:
              schema: {type: string, format: binary, description: the same plots rendered by librsvg (2 device px per SVG px)}
            application/pdf:
              schema: {type: string, format: binary, description: the same plots as a one-page vector PDF}
            image/svg+xml:
              schema:
                type: string
                description: The fin's lift and roll-damping effectiveness, the tip twist, and the divergence and flutter margins (limit / flight value - 1, clipped at 10) against time, the least margins marked.
        '202': {$ref: '#/components/responses/Accepted'}
        '400': {$ref: '#/components/responses/Problem'}
        '406': {$ref: '#/components/responses/Problem'}
        '413': {$ref: '#/components/responses/Problem'}
        '422': {$ref: '#/components/responses/Problem'}
        '429': {$ref: '#/components/responses/Problem'}
  /v1/trajectory:
    post:
      tags: [analyses]
      summary: Trajectory generated from a vehicle description
      description: |
        Point-mass flight in the vertical plane over a spherical, non-rotating Earth
        (docs/physics.md §8), integrated with CVODE: thrust along the velocity,
        drag from the vehicle's `aero.c_a` against `aero.mach`, gravity
        g0 (r0/(r0+h))^2, US76 atmosphere, launch elevation and rail. The request is a
        case whose `trajectory` is `{"generate": {...}}`; the same case posted to any
        other analysis flies this trajectory. Output: time histories of altitude,
        downrange, velocity, flight-path angle, Mach, qbar, drag, thrust, mass flow and
        the stack's mass properties; events (ignition, rail exit, burnout, separation,
        apogee, impact) with the state just after each. A flight that does not leave the
        rail is a result with status `no_liftoff`. CSV: the time histories.
      operationId: trajectory
      parameters:
        - $ref: '#/components/parameters/Prefer'
        - $ref: '#/components/parameters/IdempotencyKey'
        - $ref: '#/components/parameters/AcceptUnits'
      requestBody:
        required: true
        content:
          application/json:
            schema:
              anyOf: [{$ref: '#/components/schemas/TrajectoryRequest'}, {$ref: '#/components/schemas/TrajectoryRequestUs'}]
            examples:
              aerobee150: {$ref: '#/components/examples/aerobee150'}
              aerobee350: {$ref: '#/components/examples/aerobee350'}
      responses:
        '200':
          description: The generated trajectory, with provenance.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/TrajectoryResult'}
            text/csv:
              schema: {type: string}
            image/svg+xml:
              schema: {type: string, description: 'altitude and downrange, Mach, dynamic pressure, thrust and drag against time; the flight events marked'}
            image/png:
              schema: {type: string, format: binary, description: the same plots rendered by librsvg}
            application/pdf:
              schema: {type: string, format: binary, description: the same plots as a one-page vector PDF}
        '202': {$ref: '#/components/responses/Accepted'}
        '400': {$ref: '#/components/responses/Problem'}
        '413': {$ref: '#/components/responses/Problem'}
        '422': {$ref: '#/components/responses/Problem'}
        '429': {$ref: '#/components/responses/Problem'}
  /v1/aero/estimate:
    post:
      tags: [analyses]
      summary: Aerodynamic derivatives estimated from geometry (Barrowman)
      description: |
        Body C_Na and x_cp by slender-body theory as in Barrowman (1967 thesis): nose
        (cone, tangent ogive, ellipsoid, power, parabolic, Haack) and conical transitions at
        x + (L A_aft - V)/(A_aft - A_fore); trapezoidal fins with fin-body interference
        K_T(B) = 1 + R/(s + R). Fin lift and centre of pressure across Mach: Barrowman's
        subsonic formula with Prandtl-Glauert up to M 0.9 (quarter of the mean aerodynamic
        chord); from M_s = max(1.2, sqrt(1 + (c_t/2s)^2)) supersonic linear theory with the
        tip Mach-cone loss (Evvard), exact for rectangular and delta wings; a linear blend
        between (flagged `transonic_blend`). Each fin component reports `cp_fraction_of_mac`.
        C_ld and C_lp by strip theory along the span under `options.roll_model`. C_mq
        (per q d / V) by the quasi-steady component sum when `options.x_cg_m` is given.
        With `geometry.length_m`, the `nonlinear` member has C_N(alpha, M) and C_m(alpha, M)
        about the nose tip with body lift (1.1 A_plan/A_ref sin^2 alpha at the planform
        centroid), in the form of `vehicle.nonlinear`, and `c_a`: the zero-lift drag by
        component (turbulent or roughness-limited skin friction at the body's Reynolds
        number, base, fin edges, nose and shoulder joints, launch guides; docs/physics.md
        §11). The result's `aero` member has the columns of `vehicle.aero`, ready to paste.
        Induced tables are not estimated (a warning says so).
      operationId: aeroEstimate
      parameters:
        - $ref: '#/components/parameters/Prefer'
        - $ref: '#/components/parameters/IdempotencyKey'
        - $ref: '#/components/parameters/AcceptUnits'
      requestBody:
        required: true
        content:
          application/json:
            schema:
              anyOf: [{$ref: '#/components/schemas/AeroEstimateRequest'}, {$ref: '#/components/schemas/AeroEstimateRequestUs'}]
            examples:
              aerobee150: {$ref: '#/components/examples/aerobee150'}
              aerobee350: {$ref: '#/components/examples/aerobee350'}
      responses:
        '200':
          description: The estimate, with provenance.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/AeroEstimateResult'}
            text/csv:
              schema: {type: string, description: 'one row per Mach number: totals, then each component''s C_Na and x_cp'}
            image/svg+xml:
              schema: {type: string, description: 'C_Na and x_cp (total and per component), C_ld and C_lp against Mach; the transonic blend''s edges marked'}
            image/png:
              schema: {type: string, format: binary, description: the same plots rendered by librsvg}
            application/pdf:
              schema: {type: string, format: binary, description: the same plots as a one-page vector PDF}
        '202': {$ref: '#/components/responses/Accepted'}
        '400': {$ref: '#/components/responses/Problem'}
        '413': {$ref: '#/components/responses/Problem'}
        '422': {$ref: '#/components/responses/Problem'}
        '429': {$ref: '#/components/responses/Problem'}
  /v1/checks:
    post:
      tags: [analyses]
      summary: 'A design check: criteria in, pass or fail with figures out'
      description: |
        A design is a case plus `criteria`. Each criterion runs the analysis it needs
        (`max_alpha_t` and `no_lock_in`: motion; `cg_tolerance_margin`: cg-tolerance;
        `flex_cg_tolerance_margin`: flex; `fin_divergence_margin`: fins/stiffness;
        `max_lock_in_probability`: monte-carlo; `envelope_margin`: envelope) through the same code path as its own
        endpoint, once per analysis however many criteria use it. Per-analysis members
        (for example `options` of the motion run) go under `analyses/<name>`.

        The result is 200 whether the design passes or not: `passed` and `status` say which,
        and each criterion has `status` `pass`, `fail` or `unavailable`, a `message` and its
        `figures`. A criterion whose analysis is not implemented, failed, was cancelled, or
        gave no figure to judge is `unavailable`, and an unavailable criterion fails the check.
        `Accept: text/csv` gives one row per criterion. `rollres check design.json --junit
        out.xml` runs the same check offline and writes JUnit XML (docs/ci-example.md).
      operationId: checks
      parameters:
        - $ref: '#/components/parameters/Prefer'
        - $ref: '#/components/parameters/IdempotencyKey'
        - $ref: '#/components/parameters/AcceptUnits'
      requestBody:
        required: true
        content:
          application/json:
            schema:
              anyOf: [{$ref: '#/components/schemas/ChecksRequest'}, {$ref: '#/components/schemas/ChecksRequestUs'}]
            examples:
              aerobee150_checks: {$ref: '#/components/examples/aerobee150_checks'}
      responses:
        '200':
          description: The check's outcome, with provenance.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ChecksResult'}
            text/csv:
              schema: {type: string}
        '202': {$ref: '#/components/responses/Accepted'}
        '400': {$ref: '#/components/responses/Problem'}
        '406': {$ref: '#/components/responses/Problem'}
        '413': {$ref: '#/components/responses/Problem'}
        '422': {$ref: '#/components/responses/Problem'}
        '429': {$ref: '#/components/responses/Problem'}
  /v1/envelope:
    post:
      tags: [analyses]
      summary: 'Design envelope: the limit of a design variable where a check criterion stops holding (always a job)'
      description: |
        A case, one or two design variables (`design`) and one criterion of /v1/checks
        (`criterion`: `no_lock_in`, `max_alpha_t`, `cg_tolerance_margin`,
        `flex_cg_tolerance_margin` (the only one that reads `vehicle.structure`: `joint_count`
        needs it), `fin_divergence_margin`, `max_lock_in_probability` with the Monte Carlo's options under
        `analyses/monte-carlo`). Each evaluation is the design check of that criterion on the
        case with the variables set (docs/physics.md §13), so the criterion's rule is the
        check's. The search: a grid pass over `points` evenly spaced values (and the case's own
        value, the nominal), then bisection on every grid interval whose ends pass and fail,
        until each bracket is within `tolerance` (default 1% of the range). Every crossing is
        reported (a criterion that is not monotonic in the variable says so), each with its
        `limit` on the side where the criterion holds, its final `bracket` and its kind
        (`upper`: holds below; `lower`: holds above); `holds` lists the intervals where it
        holds, `nominal` the limits around the case's own value, and `curve` every
        evaluation with its outcome, margin (the criterion's graded figure where it has one)
        and message. `runs` counts the evaluations. Two crossings inside one grid interval
        cancel: refine the grid to see them.
        Two variables give a grid of outcomes and margins, the edges whose ends pass and fail
        refined by bisection, and the boundary traced through them (marching squares).
        Limits: 201 points per axis, 1681 grid points in 2-D. The ends of each range must give
        a case the service accepts (422 at `/design/from` or `/design/to` otherwise), a
        pointer must name a number of the case, and the criterion must be one the case can
        run (422 with the checks' pointers, under `/criterion`). In a US customary case
        (`"units": "us"`) the variable is spelled in US units like every field:
        `payload_mass_lbm` (`from`, `to`, `tolerance` in lbm, `station_in`, `included_lbm`),
        `payload_length_in`, a pointer to the field as the case spells it
        (`/vehicle/mass/x_cg_in/0`: `from`/`to` in inches); an SI spelling there (or a US one
        in an SI case) is a 422 at `/design/variable`. The result in US units (the case's, or
        `options.units`, or Accept-Units) gives every value of a variable in them: the design
        echo, crossings, holds, nominal, curve, CSV column, and in 2-D the grid, edges and
        boundary, and the 1-D `message` (other sentences, e.g. the curve's, keep SI figures). One shard per grid point, then
        `evaluations_per_stage` (default 2) per bisection stage, so that two workers evaluate
        a stage at once (two brackets' midpoints, or one bracket cut in thirds): progress
        counts them, a resumed job redoes only unfinished ones, a cancelled job's result
        holds what was evaluated. `Accept: text/csv` gives one row per evaluation;
        `image/svg+xml` plots the margin curve with the crossings (1-D) or the grid by
        outcome with the boundary (2-D).
      operationId: envelope
      parameters:
        - $ref: '#/components/parameters/IdempotencyKey'
        - $ref: '#/components/parameters/AcceptUnits'
      requestBody:
        required: true
        content:
          application/json:
            schema:
              anyOf: [{$ref: '#/components/schemas/EnvelopeRequest'}, {$ref: '#/components/schemas/EnvelopeRequestUs'}]
            examples:
              aerobee150_envelope: {$ref: '#/components/examples/aerobee150_envelope'}
      responses:
        '202': {$ref: '#/components/responses/Accepted'}
        '400': {$ref: '#/components/responses/Problem'}
        '413': {$ref: '#/components/responses/Problem'}
        '422': {$ref: '#/components/responses/Problem'}
        '429': {$ref: '#/components/responses/Problem'}
  # ---- import: designs from other tools ---------------------------------------------------
  /v1/monte-carlo:
    post:
      tags: [analyses]
      summary: Monte Carlo lock-in probability over dispersed build tolerances (always a job)
      description: |
        Runs the full motion (/v1/motion) of each of `options.samples` (at most 1,000,000)
        samples of the case with `options.dispersions` applied, and reports the lock-in
        probability with its Wilson and Clopper-Pearson intervals at `options.confidence`, the
        probability that peak alpha_T reaches `options.exceedance_alpha_t_deg`, the quantiles of
        peak alpha_T, the convergence of the estimate against the sample count, and the drivers
        (Spearman rank correlations of each dispersed input with lock-in and with peak
        alpha_T, sorted). Sample i is a pure function of (seed, i): `sampling: random` hashes
        (seed, i, dimension) (SplitMix64's finalizer), `sobol` takes point i of the Sobol
        sequence with a seed-derived digital shift (not Owen scrambling), so a resumed or
        redistributed job gives the same bytes. One shard per `options.shard_size` samples
        (default 250); job progress counts samples. The probability leaves out samples without
        a verdict (integrator_failed, invalid_sample: a sampled case that breaks a rule of the
        case model); `upper_counting_failures` is Wilson's upper bound with them counted as
        lock-ins, the bound `rollres check`'s `max_lock_in_probability` gates on. A
        distribution's parameters carry the unit (mean_m, sigma_deg), so a US case writes
        mean_in. With `Accept: text/csv` the job's result is
        one row per sample (outcome, peak alpha_T, time near resonance, min p/p_res, inputs);
        with `Accept: image/svg+xml` the convergence, the peak alpha_T histogram, the drivers
        and the samples over the two strongest drivers.
      operationId: monteCarlo
      parameters:
        - $ref: '#/components/parameters/IdempotencyKey'
        - $ref: '#/components/parameters/AcceptUnits'
      requestBody:
        required: true
        content:
          application/json:
            schema:
              anyOf: [{$ref: '#/components/schemas/MonteCarloRequest'}, {$ref: '#/components/schemas/MonteCarloRequestUs'}]
            examples:
              aerobee150_monteCarlo: {$ref: '#/components/examples/aerobee150_monteCarlo'}
      responses:
        '202': {$ref: '#/components/responses/Accepted'}
        '400': {$ref: '#/components/responses/Problem'}
        '413': {$ref: '#/components/responses/Problem'}
        '422': {$ref: '#/components/responses/Problem'}
        '429': {$ref: '#/components/responses/Problem'}
  /v1/import/openrocket:
    post:
      tags: [import]
      summary: An OpenRocket design (.ork), with an optional RASP motor file, as a rollres case
      description: |
        Reads an OpenRocket design and returns `case`, a request every analysis accepts as
        it is (POST it unchanged to /v1/aero/estimate, /v1/motion, /v1/resonance, ...), with
        `warnings` (what the file has that rollres cannot represent, by code: `tube_fins`,
        `freeform_fins`, `cluster`, `pod`, `elliptical_fins_as_trapezoid`,
        `fin_set_not_axisymmetric`, `fin_sets_merged`, `stages`, `nose_shape`,
        `transition_shape`, `diameter_step`, `unknown_component`, `invalid_fins`,
        `flight_data_precision`, `flight_phase`, `no_drag_data`, `statically_unstable`,
        `motor_not_used`, `generated_trajectory`, `no_motor_mount`, `cluster_of_motors`,
        `drag_above_tested_mach`, `motor_file_has_more`), `to_complete` (what the user must still add, with a JSON Pointer
        into the case and why: the asymmetries, which OpenRocket does not model and without
        which nothing resonates; the structure for /v1/flex; the fin cant when there is
        none), OpenRocket's own flight figures (`openrocket`: Mach, angle of attack, C_N,
        CP, c.g., stability margin, axial drag, roll rate) and the estimate's static margin
        beside OpenRocket's (`comparison`).

        The case: `vehicle.geometry` (nose, body tubes, conical transitions, trapezoidal and
        elliptical fin sets of the stages flying), `vehicle.aero` and `vehicle.nonlinear` from
        the /v1/aero/estimate models of that geometry every 0.05 in Mach, `aero.c_a` from
        OpenRocket's axial drag coefficient; `vehicle.mass` (mass, both inertias, c.g.),
        `vehicle.propulsion` (thrust; the propellant flow following the thrust) and the
        `trajectory` (time, total velocity, altitude above sea level) from the chosen
        simulation's flight data, from the launch rod's end (or the stage separation that
        starts the phase) to apogee, the first recovery deployment or the next separation.
        `asymmetries` are all 0.

        With a RASP motor file and no flight data (or `trajectory=generate`), the trajectory is
        `{"generate": ...}` (the point-mass flight of /v1/trajectory, docs/physics.md §8): one
        stage whose loaded and burnt-out mass properties are the design's dry mass (each
        component's material and shape, as OpenRocket computes them, with its mass overrides)
        plus the motor as a solid cylinder at the mount (a cluster's motors around the axis),
        the motor's thrust curve (times the cluster count), `aero.c_a` from the zero-lift drag
        estimate, and the launch rail, angle and site altitude of the chosen simulation
        (OpenRocket's 1 m vertical rod without one). The flight is run once at import: `flight`
        gives its apogee and burnout velocity, beside OpenRocket's own when the design holds
        that simulation's data; a motor that cannot lift the design is a 422 at `/motor`. A
        multi-stage design flies one stage at a time (`stages_attached=1`: the sustainer alone).

        Two request forms. The design alone is the raw body, `Content-Type:
        application/zip` (what an .ork is) or `application/octet-stream`
        (`application/xml` for an uncompressed design):
        `curl --data-binary @rocket.ork -H 'Content-Type: application/zip' URL`. With a
        RASP motor file, `multipart/form-data` with the parts `design` and `motor`:
        `curl -F design=@rocket.ork -F motor=@motor.eng URL`. These are the two ordinary
        HTTP file uploads: neither needs base64 (a JSON body would add a third to the size
        and a decoding step), and multipart is what HTML forms, curl -F and every HTTP
        client send for several files. Options are query parameters in both forms. A
        client builds the multipart body with any boundary; the parts' own Content-Type
        is not read. With flight data and `trajectory=auto`, the `motor` part is accepted and
        reported (`motor_not_used`).

        Errors: 413 for a design over 16 MiB, or whose rocket.ork expands beyond 64 MiB;
        422 `invalid-upload` naming the part (`/design`, `/motor`) for a file that is not
        a readable design (not a zip, no rocket.ork, XML that is not UTF-8 (the byte is
        named) or does not parse, no nose cone, neither flight data nor a motor) or motor (not UTF-8:
        the byte is named; else the sentence names the line and the rule; 1 MiB, 10,000 points); 422 naming
        `/options/<parameter>` for a bad option; 415 for
        another body type. Same as the analyses: `rollres import openrocket FILE.ork
        [--motor FILE.eng]` on the command line.
      operationId: importOpenRocket
      parameters:
        - name: simulation
          in: query
          description: the simulation whose flight data is the trajectory, by name; default the one of the default motor configuration, else the first with flight data
          schema: {type: string}
        - name: trajectory
          in: query
          description: 'where the trajectory comes from: auto (the flight data when there is some, else generated with the motor), flight_data, generate (with the motor; the simulation gives the launch conditions)'
          schema: {type: string, enum: [auto, flight_data, generate], default: auto}
        - name: stages_attached
          in: query
          description: 'the flight phase of a multi-stage design: this many fore stages still flying (0: all, from the launch)'
          schema: {type: integer, minimum: 0, maximum: 64, default: 0}
        - name: roll_model
          in: query
          description: the estimate's roll model (as /v1/aero/estimate's options.roll_model)
          schema: {type: string, enum: [strip_theory, openrocket_like], default: strip_theory}
      requestBody:
        required: true
        content:
          application/zip:
            schema: {type: string, contentMediaType: application/zip, description: the .ork file as saved by OpenRocket}
          application/octet-stream:
            schema: {type: string, contentMediaType: application/octet-stream, description: the .ork file}
          application/xml:
            schema: {type: string, description: an uncompressed OpenRocket design (the rocket.ork XML)}
          multipart/form-data:
            schema:
              type: object
              additionalProperties: false
              required: [design]
              properties:
                design: {type: string, contentMediaType: application/octet-stream, description: the .ork file}
                motor: {type: string, contentMediaType: text/plain, description: a RASP .eng motor file}
            encoding:
              design: {contentType: 'application/zip, application/octet-stream'}
              motor: {contentType: 'text/plain, application/octet-stream'}
      responses:
        '200':
          description: The case, with what it still needs, the warnings, OpenRocket's figures and provenance.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ImportResult'}
              examples:
                simple:
                  summary: A_simple_model_rocket.ork (OpenRocket's example), tables shortened
                  value:
                    status: imported
                    message: OpenRocket design 'A simple model rocket' imported with simulation 'Simulation 4''s flight from 0.209 s to 6.861 s
                    case:
                      vehicle:
                        name: A simple model rocket
                        reference_diameter_m: 0.025
                        fins: {count: 3, cant_deg: 0, fin1_roll_deg: 0}
                        mass: {time_s: [0.209, 6.861], mass_kg: [0.071, 0.06], pitch_inertia_kg_m2: [0.001, 0.0009526], roll_inertia_kg_m2: [1.025e-05, 9.847e-06], x_cg_m: [0.257, 0.24]}
                        aero: {mach: [0, 0.3], c_n_alpha_per_rad: [11.876, 11.955], x_cp_m: [0.31933, 0.31971], c_a: [0.622, 0.63], c_mq: [-390.1, -392.3], c_lp: [-40.60, -40.93], c_l_delta_per_rad: [16.79, 16.92]}
                        geometry:
                          reference_diameter_m: 0.025
                          length_m: 0.4
                          nose: {shape: ogive, length_m: 0.1, base_diameter_m: 0.025}
                          fins: [{count: 3, root_chord_m: 0.0508, tip_chord_m: 0.0508, span_m: 0.03, sweep_m: 0.0254, root_le_x_m: 0.3492}]
                      asymmetries: {cg_offset_m: 0, c_m0: 0, thrust_misalignment_deg: 0}
                      trajectory: {time_s: [0.209, 6.861], velocity_m_s: [17.9, 5.2], altitude_m: [1.0, 314.9]}
                    warnings:
                      - {code: flight_data_precision, message: "OpenRocket stores 'Longitudinal moment of inertia' to 3 decimals: its smallest value here, 0.001, has 1 significant figure(s), and the case's table inherits that resolution"}
                    to_complete:
                      - {pointer: /asymmetries, why: 'OpenRocket models a symmetric vehicle, so every asymmetry is 0 and no analysis finds a resonant amplification or lock-in. ...'}
                      - {pointer: /vehicle/structure, why: 'OpenRocket has no structural model: /v1/flex ... needs the airframe''s blocks, segment stiffnesses EI and joints.'}
                    flight: {simulation: Simulation 4, stages_attached: 1, start_event: launchrod, t_start_s: 0.209, end_event: recoverydevicedeployment, t_end_s: 6.861}
                    comparison:
                      stability_margin: {points: 263, openrocket_mean_calibers: 2.907, estimate_mean_calibers: 2.899, max_abs_difference_calibers: 0.023}
                    provenance: {service: rollres, service_version: 0.1.0, analysis: import/openrocket, request_sha256: '0000000000000000000000000000000000000000000000000000000000000000', warnings: [], partial: false}
        '400': {$ref: '#/components/responses/Problem'}
        '406': {$ref: '#/components/responses/Problem'}
        '413': {$ref: '#/components/responses/Problem'}
        '415': {$ref: '#/components/responses/Problem'}
        '422': {$ref: '#/components/responses/Problem'}
        '503': {$ref: '#/components/responses/Problem'}
  # ---- jobs, examples and operations: the server section ---------------------------------
  /v1/jobs:
    get:
      tags: [jobs]
      summary: List jobs, newest first, with cursor pagination
      operationId: listJobs
      parameters:
        - {name: limit, in: query, required: false, schema: {type: integer, minimum: 1, maximum: 200, default: 20}}
        - name: cursor
          in: query
          required: false
          description: the `next_cursor` of the previous page; absent for the first page
          schema: {type: string}
      responses:
        '200':
          description: One page of jobs.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/JobList'}
        '422': {$ref: '#/components/responses/Problem'}
  /v1/jobs/{id}:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      tags: [jobs]
      summary: A job's state, progress and timestamps
      description: '`Retry-After` is set while the job is queued or running.'
      operationId: getJob
      responses:
        '200':
          description: The job.
          headers:
            Retry-After: {schema: {type: integer}, description: seconds; only while unfinished}
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Job'}
        '404': {$ref: '#/components/responses/Problem'}
    delete:
      tags: [jobs]
      summary: Cancel a job
      description: |
        Running shards stop within a second; finished shards are kept and the job's result
        is their partial combination (`provenance.partial: true`). The reply is the job after
        up to one second's wait for it to settle. Cancelling a finished job changes nothing.
      operationId: cancelJob
      responses:
        '200':
          description: The job, normally `cancelled` (or already finished).
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Job'}
        '404': {$ref: '#/components/responses/Problem'}
  /v1/jobs/{id}/result:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      tags: [jobs]
      summary: A finished job's result, in the format the Accept header asks for
      description: |
        409 while the job is queued or running. A `failed` job answers with its error
        (problem+json, with the error's status), or, with `?partial=true`, with the shards it
        finished when it has them (a job stopped at its wall-clock or interruption limit). A
        `cancelled` job answers with its partial result. A stored result is checked against its
        SHA-256 when read: a damaged one is a 500 `stored-result-damaged` (the server log says
        more).
      operationId: getJobResult
      parameters:
        - $ref: '#/components/parameters/AcceptUnits'
        - name: partial
          in: query
          required: false
          description: 'true: a failed job''s partial result instead of its error (422 when neither true nor false)'
          schema: {type: string, enum: ['true', 'false', '1', '0'], default: 'false'}
      responses:
        '200': {$ref: '#/components/responses/Result'}
        '404': {$ref: '#/components/responses/Problem'}
        '406': {$ref: '#/components/responses/Problem'}
        '409':
          description: The job has no result yet.
          headers:
            Retry-After: {schema: {type: integer}, description: seconds}
          content:
            application/problem+json:
              schema: {$ref: '#/components/schemas/Problem'}
        default: {$ref: '#/components/responses/Problem'}
  /v1/examples:
    get:
      tags: [operations]
      summary: The bundled example cases
      operationId: listExamples
      responses:
        '200':
          description: Each example's name and the analyses that accept it as it is.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ExampleList'}
  /v1/examples/{name}:
    get:
      tags: [operations]
      summary: One example case, ready to POST
      operationId: getExample
      parameters:
        - {name: name, in: path, required: true, schema: {type: string}}
      responses:
        '200':
          description: The example request.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/CaseRequest'}
        '404': {$ref: '#/components/responses/Problem'}
  /livez:
    get:
      tags: [operations]
      summary: The process is alive
      operationId: livez
      security: []
      responses:
        '200':
          description: alive
          content:
            application/json:
              schema: {type: object, properties: {status: {type: string, const: alive}}}
  /readyz:
    get:
      tags: [operations]
      summary: The service takes work
      description: 503 until the job store is open and the workers run, while the job store cannot be reached or written, and from the start of the drain after SIGTERM.
      operationId: readyz
      security: []
      responses:
        '200':
          description: ready
          content:
            application/json:
              schema: {type: object, properties: {status: {type: string, const: ready}}}
        '503': {$ref: '#/components/responses/Problem'}
  /metrics:
    get:
      tags: [operations]
      summary: Prometheus text metrics
      description: |
        `rollres_http_requests_total{route,method,status}`,
        `rollres_http_request_duration_seconds{route}` (histogram), `rollres_jobs_queued`
        (the queue depth), `rollres_jobs_running`, `rollres_sync_requests_queued`,
        `rollres_workers`, `rollres_job_duration_seconds{analysis,state}` (histogram),
        `rollres_shards_completed_total`, `rollres_integrator_steps_total`,
        `rollres_motion_runs_total`, and the store's: `rollres_store_up`,
        `rollres_shards_running`, `rollres_shard_workers` (the workers that may run shards at
        any time), `rollres_shard_yields_total` (shards a reserved worker gave back to a
        synchronous request), `rollres_shard_reclaims_total`,
        `rollres_shard_leases_lost_total`, `rollres_store_errors_total`.
      operationId: metrics
      responses:
        '200':
          description: Prometheus text exposition format 0.0.4.
          content:
            text/plain:
              schema: {type: string}
  /openapi.yaml:
    get:
      tags: [operations]
      summary: This document (embedded in the binary at build time)
      operationId: openapi
      security: []
      responses:
        '200':
          description: OpenAPI 3.1
          content:
            application/yaml:
              schema: {type: string}
  /ui:
    get:
      tags: [operations]
      summary: The browser page
      operationId: ui
      security: []
      responses:
        '200':
          description: One self-contained HTML document.
          content:
            text/html:
              schema: {type: string}
components:
  securitySchemes:
    bearerAuth:
      type: http
      scheme: bearer
      description: One of the tokens in the server's --auth-token-file (ROLLRES_AUTH_TOKEN_FILE), when it has one.
  # ---- BEGIN request examples: generated by tools/openapi/examples.mjs --write from examples/*.json; do not edit
  examples:
    aerobee150:
      summary: examples/aerobee150.json, as GET /v1/examples/aerobee150 serves it
      value:
        vehicle:
          name: Aerobee 150 (flight 4.81 class)
          reference_diameter_m: 0.381
          fins: { count: 4, cant_deg: 0.15, fin1_roll_deg: 0 }
          aero:
            mach: [ 0, 0.3, 0.599, 0.609, 0.8, 0.9, 1.1, 1.2, 1.5, 2, 3, 4, 5, 6 ]
            c_n_alpha_per_rad: [ 30.4569, 31.2219, 32.2505, 18.4972, 18.9076, 19.6443, 21.1176, 21.8542, 24.0642, 22.2308, 18.5638, 14.8969, 13.751, 12.6051 ]
            x_cp_m: [ 6.80861, 6.78166, 6.78015, 4.98034, 4.99046, 4.99696, 5.25089, 5.35827, 5.62433, 5.77142, 5.44525, 5.12091, 4.83087, 4.57355 ]
            c_a: [ 0.45, 0.45, 0.4566, 0.457267, 0.47, 0.55, 0.75, 0.74, 0.62, 0.5, 0.38, 0.32, 0.28, 0.26 ]
            c_mq: [ -2685.24, -2706.31, -2773.81, -425.639, -427.346, -428.45, -478.592, -504.104, -582.42, -637.186, -531.231, -459.87, -412.426, -378.932 ]
            c_lp: [ -56.1521, -56.61, -58.0763, -7.69639, -7.75162, -7.78734, -9.29475, -10.0485, -12.3096, -13.4934, -9.9644, -7.80639, -6.40884, -5.43458 ]
            c_l_delta_per_rad: [ 4.60826, 4.61891, 4.6513, 4.65277, 4.68616, 4.70776, 5.61905, 6.07469, 7.44162, 8.15727, 6.02387, 4.71927, 3.8744, 3.28542 ]
            c_npa: [ 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0 ]
          geometry:
            reference_diameter_m: 0.381
            nose: { shape: ogive, length_m: 1.143 }
            fins:
              - { count: 4, root_chord_m: 0.9906, tip_chord_m: 0.6858, span_m: 0.233451, sweep_m: 0.3048, root_le_x_m: 6.7056 }
          structure:
            blocks:
              - { mass_kg: 34.0194, x_m: 0.381, length_m: 0, pitch_inertia_kg_m2: 1.95474, roll_inertia_kg_m2: 0.617287 }
              - { mass_kg: 34.0194, x_m: 1.143, length_m: 0, pitch_inertia_kg_m2: 1.95474, roll_inertia_kg_m2: 0.617287 }
              - { mass_kg: 26.2619, x_m: 1.92664, length_m: 0, pitch_inertia_kg_m2: 1.509, roll_inertia_kg_m2: 0.476526 }
              - { mass_kg: 23.2167, x_m: 2.6035, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 23.2167, x_m: 3.2385, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 23.2167, x_m: 3.8735, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 23.2167, x_m: 4.5085, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 23.2167, x_m: 5.1435, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 16.8242, x_m: 5.69647, length_m: 0, pitch_inertia_kg_m2: 0.717965, roll_inertia_kg_m2: 0.305277 }
              - { mass_kg: 2.85115, x_m: 6.3754, length_m: 0, pitch_inertia_kg_m2: 0.100058, roll_inertia_kg_m2: 0.0517345 }
              - { mass_kg: 33.3359, x_m: 6.95747, length_m: 0, pitch_inertia_kg_m2: 0.883132, roll_inertia_kg_m2: 0.604885 }
              - { mass_kg: 43.4243, x_m: 7.3025, length_m: 0, pitch_inertia_kg_m2: 0.919263, roll_inertia_kg_m2: 0.78794 }
              - { mass_kg: 23.1596, x_m: 7.5946, length_m: 0, pitch_inertia_kg_m2: 0.289806, roll_inertia_kg_m2: 0.420235 }
            segments:
              - { x_start_m: 0, x_end_m: 0.762, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 0.762, x_end_m: 1.524, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 1.524, x_end_m: 2.286, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 2.286, x_end_m: 2.921, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 2.921, x_end_m: 3.556, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 3.556, x_end_m: 4.191, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 4.191, x_end_m: 4.826, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 4.826, x_end_m: 5.461, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 5.461, x_end_m: 6.096, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 6.096, x_end_m: 6.6548, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 6.6548, x_end_m: 7.112, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 7.112, x_end_m: 7.493, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 7.493, x_end_m: 7.6962, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
            joints:
              - { name: J1, x_m: 0.762, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J2, x_m: 1.524, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J3, x_m: 2.286, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J4, x_m: 2.921, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J5, x_m: 3.556, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J6, x_m: 4.191, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J7, x_m: 4.826, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J8, x_m: 5.461, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J9, x_m: 6.096, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J10, x_m: 6.6548, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J11, x_m: 7.112, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J12, x_m: 7.493, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
          nonlinear:
            c_li:
              angle_deg: [ 0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5, 15, 15.5, 16, 16.5, 17, 17.5, 18, 18.5, 19, 19.5, 20, 20.5, 21, 21.5, 22, 22.5, 23, 23.5, 24, 24.5, 25, 25.5, 26, 26.5, 27, 27.5, 28, 28.5, 29, 29.5, 30 ]
              mach: [ 0, 6 ]
              values:
                - [ 0, 0 ]
                - [ 0.000117187, 0.000117187 ]
                - [ 0.00021875, 0.00021875 ]
                - [ 0.000304687, 0.000304687 ]
                - [ 0.000375, 0.000375 ]
                - [ 0.000429688, 0.000429688 ]
                - [ 0.00046875, 0.00046875 ]
                - [ 0.000492188, 0.000492188 ]
                - [ 0.0005, 0.0005 ]
                - [ 0.000492188, 0.000492188 ]
                - [ 0.00046875, 0.00046875 ]
                - [ 0.000429687, 0.000429687 ]
                - [ 0.000375, 0.000375 ]
                - [ 0.000304688, 0.000304688 ]
                - [ 0.00021875, 0.00021875 ]
                - [ 0.000117188, 0.000117188 ]
                - [ 0, 0 ]
                - [ -0.000132813, -0.000132813 ]
                - [ -0.00028125, -0.00028125 ]
                - [ -0.000445312, -0.000445312 ]
                - [ -0.000625, -0.000625 ]
                - [ -0.000820313, -0.000820313 ]
                - [ -0.00103125, -0.00103125 ]
                - [ -0.00125781, -0.00125781 ]
                - [ -0.0015, -0.0015 ]
                - [ -0.00175781, -0.00175781 ]
                - [ -0.00203125, -0.00203125 ]
                - [ -0.00232031, -0.00232031 ]
                - [ -0.002625, -0.002625 ]
                - [ -0.00294531, -0.00294531 ]
                - [ -0.00328125, -0.00328125 ]
                - [ -0.00363281, -0.00363281 ]
                - [ -0.004, -0.004 ]
                - [ -0.00438281, -0.00438281 ]
                - [ -0.00478125, -0.00478125 ]
                - [ -0.00519531, -0.00519531 ]
                - [ -0.005625, -0.005625 ]
                - [ -0.00607031, -0.00607031 ]
                - [ -0.00653125, -0.00653125 ]
                - [ -0.00700781, -0.00700781 ]
                - [ -0.0075, -0.0075 ]
                - [ -0.00800781, -0.00800781 ]
                - [ -0.00853125, -0.00853125 ]
                - [ -0.00907031, -0.00907031 ]
                - [ -0.009625, -0.009625 ]
                - [ -0.0101953, -0.0101953 ]
                - [ -0.0107812, -0.0107812 ]
                - [ -0.0113828, -0.0113828 ]
                - [ -0.012, -0.012 ]
                - [ -0.0126328, -0.0126328 ]
                - [ -0.0132813, -0.0132813 ]
                - [ -0.0139453, -0.0139453 ]
                - [ -0.014625, -0.014625 ]
                - [ -0.0153203, -0.0153203 ]
                - [ -0.0160313, -0.0160313 ]
                - [ -0.0167578, -0.0167578 ]
                - [ -0.0175, -0.0175 ]
                - [ -0.0182578, -0.0182578 ]
                - [ -0.0190313, -0.0190313 ]
                - [ -0.0198203, -0.0198203 ]
                - [ -0.020625, -0.020625 ]
            c_yi:
              angle_deg: [ 0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5, 15, 15.5, 16, 16.5, 17, 17.5, 18, 18.5, 19, 19.5, 20, 20.5, 21, 21.5, 22, 22.5, 23, 23.5, 24, 24.5, 25, 25.5, 26, 26.5, 27, 27.5, 28, 28.5, 29, 29.5, 30 ]
              mach: [ 0, 6 ]
              values:
                - [ 0, 0 ]
                - [ 0.00000380772, 0.00000380772 ]
                - [ 0.0000152309, 0.0000152309 ]
                - [ 0.0000342695, 0.0000342695 ]
                - [ 0.0000609235, 0.0000609235 ]
                - [ 0.0000951929, 0.0000951929 ]
                - [ 0.000137078, 0.000137078 ]
                - [ 0.000186578, 0.000186578 ]
                - [ 0.000243694, 0.000243694 ]
                - [ 0.000308425, 0.000308425 ]
                - [ 0.000380772, 0.000380772 ]
                - [ 0.000460734, 0.000460734 ]
                - [ 0.000548311, 0.000548311 ]
                - [ 0.000643504, 0.000643504 ]
                - [ 0.000746313, 0.000746313 ]
                - [ 0.000856736, 0.000856736 ]
                - [ 0.000974776, 0.000974776 ]
                - [ 0.00110043, 0.00110043 ]
                - [ 0.0012337, 0.0012337 ]
                - [ 0.00137459, 0.00137459 ]
                - [ 0.00152309, 0.00152309 ]
                - [ 0.0016792, 0.0016792 ]
                - [ 0.00184294, 0.00184294 ]
                - [ 0.00201428, 0.00201428 ]
                - [ 0.00219325, 0.00219325 ]
                - [ 0.00237982, 0.00237982 ]
                - [ 0.00257402, 0.00257402 ]
                - [ 0.00277583, 0.00277583 ]
                - [ 0.00298525, 0.00298525 ]
                - [ 0.00320229, 0.00320229 ]
                - [ 0.00342695, 0.00342695 ]
                - [ 0.00365922, 0.00365922 ]
                - [ 0.0038991, 0.0038991 ]
                - [ 0.0041466, 0.0041466 ]
                - [ 0.00440172, 0.00440172 ]
                - [ 0.00466445, 0.00466445 ]
                - [ 0.0049348, 0.0049348 ]
                - [ 0.00521277, 0.00521277 ]
                - [ 0.00549834, 0.00549834 ]
                - [ 0.00579154, 0.00579154 ]
                - [ 0.00609235, 0.00609235 ]
                - [ 0.00640077, 0.00640077 ]
                - [ 0.00671681, 0.00671681 ]
                - [ 0.00704047, 0.00704047 ]
                - [ 0.00737174, 0.00737174 ]
                - [ 0.00771063, 0.00771063 ]
                - [ 0.00805713, 0.00805713 ]
                - [ 0.00841125, 0.00841125 ]
                - [ 0.00877298, 0.00877298 ]
                - [ 0.00914233, 0.00914233 ]
                - [ 0.00951929, 0.00951929 ]
                - [ 0.00990387, 0.00990387 ]
                - [ 0.0102961, 0.0102961 ]
                - [ 0.0106959, 0.0106959 ]
                - [ 0.0111033, 0.0111033 ]
                - [ 0.0115183, 0.0115183 ]
                - [ 0.011941, 0.011941 ]
                - [ 0.0123713, 0.0123713 ]
                - [ 0.0128092, 0.0128092 ]
                - [ 0.0132547, 0.0132547 ]
                - [ 0.0137078, 0.0137078 ]
            c_nyi:
              angle_deg: [ 0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5, 15, 15.5, 16, 16.5, 17, 17.5, 18, 18.5, 19, 19.5, 20, 20.5, 21, 21.5, 22, 22.5, 23, 23.5, 24, 24.5, 25, 25.5, 26, 26.5, 27, 27.5, 28, 28.5, 29, 29.5, 30 ]
              mach: [ 0, 6 ]
              values:
                - [ -0, -0 ]
                - [ -0.00000761544, -0.00000761544 ]
                - [ -0.0000304617, -0.0000304617 ]
                - [ -0.0000685389, -0.0000685389 ]
                - [ -0.000121847, -0.000121847 ]
                - [ -0.000190386, -0.000190386 ]
                - [ -0.000274156, -0.000274156 ]
                - [ -0.000373156, -0.000373156 ]
                - [ -0.000487388, -0.000487388 ]
                - [ -0.00061685, -0.00061685 ]
                - [ -0.000761544, -0.000761544 ]
                - [ -0.000921468, -0.000921468 ]
                - [ -0.00109662, -0.00109662 ]
                - [ -0.00128701, -0.00128701 ]
                - [ -0.00149263, -0.00149263 ]
                - [ -0.00171347, -0.00171347 ]
                - [ -0.00194955, -0.00194955 ]
                - [ -0.00220086, -0.00220086 ]
                - [ -0.0024674, -0.0024674 ]
                - [ -0.00274917, -0.00274917 ]
                - [ -0.00304617, -0.00304617 ]
                - [ -0.00335841, -0.00335841 ]
                - [ -0.00368587, -0.00368587 ]
                - [ -0.00402857, -0.00402857 ]
                - [ -0.00438649, -0.00438649 ]
                - [ -0.00475965, -0.00475965 ]
                - [ -0.00514803, -0.00514803 ]
                - [ -0.00555165, -0.00555165 ]
                - [ -0.0059705, -0.0059705 ]
                - [ -0.00640458, -0.00640458 ]
                - [ -0.00685389, -0.00685389 ]
                - [ -0.00731843, -0.00731843 ]
                - [ -0.00779821, -0.00779821 ]
                - [ -0.00829321, -0.00829321 ]
                - [ -0.00880344, -0.00880344 ]
                - [ -0.00932891, -0.00932891 ]
                - [ -0.0098696, -0.0098696 ]
                - [ -0.0104255, -0.0104255 ]
                - [ -0.0109967, -0.0109967 ]
                - [ -0.0115831, -0.0115831 ]
                - [ -0.0121847, -0.0121847 ]
                - [ -0.0128015, -0.0128015 ]
                - [ -0.0134336, -0.0134336 ]
                - [ -0.0140809, -0.0140809 ]
                - [ -0.0147435, -0.0147435 ]
                - [ -0.0154213, -0.0154213 ]
                - [ -0.0161143, -0.0161143 ]
                - [ -0.0168225, -0.0168225 ]
                - [ -0.017546, -0.017546 ]
                - [ -0.0182847, -0.0182847 ]
                - [ -0.0190386, -0.0190386 ]
                - [ -0.0198077, -0.0198077 ]
                - [ -0.0205921, -0.0205921 ]
                - [ -0.0213918, -0.0213918 ]
                - [ -0.0222066, -0.0222066 ]
                - [ -0.0230367, -0.0230367 ]
                - [ -0.023882, -0.023882 ]
                - [ -0.0247425, -0.0247425 ]
                - [ -0.0256183, -0.0256183 ]
                - [ -0.0265093, -0.0265093 ]
                - [ -0.0274156, -0.0274156 ]
          source:
            reference_diameter_m: "15 in: docs/physics.md §10 (Aerobee 150/150A, secondary sources, representative)"
            length: about 303 in (docs/physics.md §10); the sustainer and payload, the booster adds a synthesized 80 in aft
            fins: "four fins (150A, docs/physics.md §10); cant 0.15 deg: seed, flight 4.81 (docs/physics.md §10); fin 1 on +y (convention)"
            geometry: "fin root 39 in and tip 27 in: docs/physics.md §10 (150A). Calibrated to seed section 2.4: resonance near 58,000 ft, the fin span 9.19 in (the 150A's is about 16 in; flight 4.81 flew an Aerobee 150), solved by scripts/make_examples.py so that |p_ss|/p_res reaches 1 at 58,000 ft (57999 ft at 38.15 s). Synthesized: leading-edge sweep 12 in (unswept trailing edge), root leading edge at 264 in (trailing edge at the tail, 303 in), tangent-ogive nose of 45 in (3 calibres)"
            aero.c_n_alpha_per_rad: "measured C_Na (docs/physics.md §10): 0.30-0.33 /deg subsonic (0.30 assigned to M 0 and 0.33 to M 0.8: synthesized assignment), 0.42 at M 1.5, 0.26 at M 4, 0.22 at M 6; linear in Mach between, converted to per rad. Up to M 0.599 (the boost, flown with the booster attached) the booster fins' Barrowman C_Na is added"
            aero.x_cp_m: "synthesized: Barrowman estimate of `geometry` (rollres aero/estimate). Up to the separation Mach, the boost configuration: the sustainer's measured C_Na at its Barrowman x_cp and the booster's four uncanted fins (synthesized: root 36 in, tip 18 in, span 18 in, sweep 18 in, root leading edge at 347 in) at theirs"
            aero.c_l_delta_per_rad, aero.c_lp: "synthesized: strip theory on `geometry` (rollres aero/estimate, core/barrowman.hpp); C_lp of the boost rows includes the booster fins (uncanted, so C_ld does not)"
            aero.c_mq: "synthesized: quasi-steady Barrowman component sum (rollres aero/estimate) about the c.g. at 40 s, x_cg = 4.220 m (boost rows: with the booster fins)"
            aero.c_a: "synthesized: representative slender finned rocket values, not measured for this vehicle"
            aero.c_npa: not estimated (0)
            nonlinear: "synthesized induced roll in the seed's form (docs/physics.md §2): C_lI(alpha_T) sin(4 phi_a) = 0.002 (a/a*)(1 - a/a*) sin(4 phi_a), changing sign at alpha* = 8 deg (peak 0.0005 at 4 deg: the seed scaled flight 4.81's induced roll data by 1/10), an induced side force C_YI = 0.05 a^2 sin(4 phi_a) and yaw moment C_nI = -0.1 a^2 sin(4 phi_a) (a in rad); tabulated every 0.5 deg to 30 deg; no Mach dependence; principal C_N, C_m linear (aero)"
            mass, propulsion: filled by the service from trajectory.generate.stages
            structure: "12 joints (seed, flight 4.81, docs/physics.md §10). Synthesized: joint stations 30, 60, 90, 115, 140, 165, 190, 215, 240, 262, 280, 295 in; one point mass block per bay holding the bay's share of the component masses at 40 s (sustainer 72% burnt; fins lumped over 264-303 in); airframe EI = E pi R^3 t with E = 70 GPa and a 0.05 in wall, GJ = EI/1.3; joint stiffness EI / 1 m; slop 0.005 deg"
        asymmetries:
          cg_offset_m: 0.01
          cg_offset_angle_deg: 108
          c_m0: 0.0005
          c_m0_angle_deg: 0
          thrust_misalignment_deg: 0.3
          thrust_misalignment_angle_deg: 90
          nozzle_offset_m: 0
          nozzle_offset_angle_deg: 0
          source: "synthesized (not from flight 4.81). Calibrated to seed section 2.4, for the rigid run lock-in around 40 s and breakout near 43 s: thrust misalignment 0.30 deg at 90 deg, large enough that an offset can hold resonance under thrust (K1^2 >= 4 K2 D_t, docs/physics.md §4) and that the passage from rest is captured (at 0.25 deg no offset of 4-32 mm at any orientation stays in the +-5% band longer than 1.6 s); the c.g. offset of 10 mm at 108 deg, inside the plateau where the capture lasts longest with a clean breakout (9-12 mm at 95-125 deg give the same exit within 0.3 s; from 0.325 deg, offsets above 7 mm drag the spin below p_res instead). The offset sits 18 deg from the worst orientation of the vehicle as flown (89.2-89.8 deg over the run) on purpose: there 10 mm drags the spin below p_res (then the alpha limit) and 8 mm breaks out at 41.6 s. The tolerance's own worst orientation is 161.2 deg, for another member of the trim-plane family: the rigid run from launch enters the +-5% band at 39.5 s and breaks out at 42.2 s, upward to p_ss (passes_through). C_m0 0.0005 (representative)"
        trajectory:
          generate:
            launch_elevation_deg: 87
            rail_length_m: 43
            launch_altitude_m: 0
            end: apogee
            output_interval_s: 0.5
            stages:
              - name: boost
                ignition_s: 0
                thrust_n: 80068
                burn_time_s: 2.5
                specific_impulse_s: 200
                loaded: { mass_kg: 244.94, pitch_inertia_kg_m2: 86.5025, roll_inertia_kg_m2: 4.44446, x_cg_m: 8.7122 }
                burnt_out: { mass_kg: 142.882, pitch_inertia_kg_m2: 50.4598, roll_inertia_kg_m2: 2.5926, x_cg_m: 8.7122 }
                nozzle_x_m: 9.7282
                separation_s: 2.5
              - name: sustainer
                ignition_s: 2.5
                thrust_n: 18237.7
                burn_time_s: 52
                specific_impulse_s: 198
                loaded: { mass_kg: 681.296, pitch_inertia_kg_m2: 2657.24, roll_inertia_kg_m2: 14.6149, x_cg_m: 3.96941 }
                burnt_out: { mass_kg: 194.138, pitch_inertia_kg_m2: 1801, roll_inertia_kg_m2: 5.77535, x_cg_m: 4.56062 }
                nozzle_x_m: 7.6962
          source:
            boost: "about 18,000 lbf for 2.5 s (docs/physics.md §10). Synthesized: booster 540 lb loaded, 315 lb burnt out (Isp 200 s gives the 225 lb of propellant from the 45,000 lbf s impulse), 80 in long aft of the sustainer, four fins; separation at burnout"
            sustainer: "about 4,100 lbf for about 52 s, Isp about 198 s, propellant about 1,074 lb, dry mass about 278 lb (docs/physics.md §10). Ignition at boost burnout: docs/physics.md §10 says a boost of about 2.5 s, then a sustainer"
            payload: "synthesized: 150 lb (the vehicle class), uniform over the first 60 in"
            inertias: "synthesized from component masses (scripts/make_examples.py): payload 150 lb solid 0-60 in; propellant 1,074 lb solid 62-232 in (the tanks behind the payload); tanks and airframe 60 lb shell 60-270 in; engine and tail 170 lb solid 270-303 in (engine, thrust structure, pressurization: the dry mass's split is synthesized, so that the c.g. moves aft as the propellant burns); fins 4 x 12 lb plates; booster solid 303-383 in; all 15 in diameter"
            launch: "synthesized: elevation 87 deg, rail (tower) 43 m, launch at sea level (flight 4.81's range is not given in the spec)"
            nozzle_x_m: "synthesized: at the aft end of each stage (sustainer 303 in, booster 383 in)"
            end, output_interval_s: "choices, not data: to apogee, sampled every 0.5 s"
        options: { aero_model: auto, p_res_form: exact }
    aerobee350:
      summary: examples/aerobee350.json, as GET /v1/examples/aerobee350 serves it
      value:
        vehicle:
          name: Aerobee 350
          source:
            reference_diameter_m: "22 in: docs/physics.md §10"
            geometry: "Barrowman's Aerobee 350 geometry (spec 9.7): 110 in ogive nose, four fins root 50 in, tip 25 in, span 34.2 in, sweep distance 34.2 in, root leading edge at 400.45 in; body length 450.45 in synthesized (fin trailing edge at the tail)"
            aero.c_n_alpha_per_rad, aero.x_cp_m: "synthesized: Barrowman estimate of `geometry` (rollres aero/estimate); 21.45 /rad and 390.5 in subsonic against Barrowman's 21.5 /rad and 391 in (spec 9.7)"
            aero.c_l_delta_per_rad, aero.c_lp: "synthesized: strip theory on `geometry` (rollres aero/estimate)"
            aero.c_mq: "synthesized: quasi-steady Barrowman component sum about the c.g. at half sustainer burn, x_cg = 6.863 m"
            aero.c_a: "synthesized: representative slender finned rocket values"
            fins.cant_deg: "synthesized: 0.15 deg, as the Aerobee 150 of flight 4.81 (no public figure for the 350); four fins (spec 9.7), fin 1 on +y (convention)"
            aero.c_npa: not estimated (0)
            mass, propulsion: filled by the service from trajectory.generate.stages
            nonlinear: "synthesized: C_N = C_Na a + 1.5 a^2 (a in rad; the body's crossflow lift, odd by symmetry) with the crossflow part at half the body length (225.2 in), C_m about the nose from the linear x_cp and that station, every 1 deg to 30 deg at the aero table's Mach numbers; induced roll in the seed's form, C_lI = 0.002 (a/a*)(1 - a/a*) sin(4 phi_a) changing sign at alpha* = 8 deg, induced side force C_YI = 0.05 a^2 sin(4 phi_a) and yaw moment C_nI = -0.1 a^2 sin(4 phi_a), every 0.5 deg to 30 deg, no Mach dependence"
          reference_diameter_m: 0.5588
          fins: { count: 4, cant_deg: 0.15, fin1_roll_deg: 0 }
          aero:
            mach: [ 0, 0.5, 0.8, 0.9, 1.1, 1.2, 1.5, 2, 3, 4, 5, 6 ]
            c_n_alpha_per_rad: [ 21.4486, 22.2912, 23.936, 24.8357, 32.4646, 36.2791, 29.2377, 20.1531, 13.3876, 10.4058, 8.68657, 7.55954 ]
            x_cp_m: [ 9.91816, 9.95166, 10.0103, 10.039, 10.3357, 10.4568, 10.3482, 10.06, 9.58037, 9.16709, 8.79854, 8.46535 ]
            c_a: [ 0.45, 0.45, 0.47, 0.55, 0.75, 0.74, 0.62, 0.5, 0.38, 0.32, 0.28, 0.26 ]
            c_mq: [ -1165.75, -1207.67, -1289.5, -1334.25, -1810.98, -2068.87, -1700.11, -1205.26, -832.875, -667.666, -572.106, -509.339 ]
            c_lp: [ -100.871, -105.241, -113.772, -118.438, -158.006, -177.79, -141.269, -94.1521, -59.0625, -43.5969, -34.6802, -28.8348 ]
            c_l_delta_per_rad: [ 37.2562, 38.8703, 42.0212, 43.7446, 58.3589, 65.666, 52.1772, 34.7746, 21.8145, 16.1023, 12.809, 10.65 ]
            c_npa: [ 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0 ]
          geometry:
            reference_diameter_m: 0.5588
            nose: { shape: ogive, length_m: 2.794 }
            fins:
              - { count: 4, root_chord_m: 1.27, tip_chord_m: 0.635, span_m: 0.86868, sweep_m: 0.86868, root_le_x_m: 10.1714 }
          nonlinear:
            moment_reference_x_m: 0
            c_n:
              angle_deg: [ 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30 ]
              mach: [ 0, 0.5, 0.8, 0.9, 1.1, 1.2, 1.5, 2, 3, 4, 5, 6 ]
              values:
                - [ 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0 ]
                - [ 0.374805, 0.389511, 0.418219, 0.433921, 0.567072, 0.633647, 0.510751, 0.352195, 0.234115, 0.182072, 0.152066, 0.132396 ]
                - [ 0.750523, 0.779936, 0.837353, 0.868756, 1.13506, 1.26821, 1.02242, 0.705305, 0.469144, 0.365058, 0.305046, 0.265705 ]
                - [ 1.12716, 1.17127, 1.2574, 1.30451, 1.70396, 1.90368, 1.53499, 1.05933, 0.705088, 0.548957, 0.45894, 0.399929 ]
                - [ 1.5047, 1.56353, 1.67836, 1.74117, 2.27377, 2.54007, 2.04849, 1.41427, 0.941944, 0.73377, 0.613748, 0.535066 ]
                - [ 1.88316, 1.95669, 2.10024, 2.17874, 2.8445, 3.17737, 2.56289, 1.77012, 1.17972, 0.919498, 0.769469, 0.671118 ]
                - [ 2.26254, 2.35077, 2.52302, 2.61724, 3.41614, 3.81559, 3.07821, 2.12688, 1.4184, 1.10614, 0.926105, 0.808083 ]
                - [ 2.64282, 2.74577, 2.94673, 3.05664, 3.98869, 4.45472, 3.59445, 2.48456, 1.658, 1.29369, 1.08365, 0.945962 ]
                - [ 3.02403, 3.14168, 3.37134, 3.49696, 4.56216, 5.09477, 4.11159, 2.84315, 1.89851, 1.48216, 1.24212, 1.08475 ]
                - [ 3.40614, 3.5385, 3.79687, 3.93819, 5.13655, 5.73572, 4.62965, 3.20266, 2.13994, 1.67155, 1.40149, 1.22446 ]
                - [ 3.78917, 3.93623, 4.22332, 4.38034, 5.71184, 6.3776, 5.14863, 3.56308, 2.38228, 1.86184, 1.56179, 1.36508 ]
                - [ 4.17311, 4.33488, 4.65068, 4.8234, 6.28805, 7.02038, 5.66852, 3.92441, 2.62553, 2.05305, 1.72299, 1.50662 ]
                - [ 4.55797, 4.73445, 5.07895, 5.26737, 6.86518, 7.66408, 6.18932, 4.28666, 2.8697, 2.24518, 1.88511, 1.64906 ]
                - [ 4.94374, 5.13492, 5.50813, 5.71226, 7.44322, 8.30869, 6.71104, 4.64982, 3.11478, 2.43821, 2.04814, 1.79243 ]
                - [ 5.33043, 5.53632, 5.93823, 6.15806, 8.02217, 8.95422, 7.23367, 5.0139, 3.36078, 2.63217, 2.21209, 1.9367 ]
                - [ 5.71803, 5.93862, 6.36925, 6.60477, 8.60203, 9.60066, 7.75721, 5.37889, 3.60768, 2.82703, 2.37695, 2.08189 ]
                - [ 6.10654, 6.34184, 6.80117, 7.0524, 9.18281, 10.248, 8.28167, 5.74479, 3.85551, 3.02281, 2.54272, 2.228 ]
                - [ 6.49597, 6.74597, 7.23401, 7.50095, 9.76451, 10.8963, 8.80704, 6.11161, 4.10424, 3.21951, 2.70941, 2.37501 ]
                - [ 6.88631, 7.15102, 7.66777, 7.9504, 10.3471, 11.5455, 9.33333, 6.47934, 4.3539, 3.41711, 2.87701, 2.52294 ]
                - [ 7.27756, 7.55698, 8.10244, 8.40077, 10.9306, 12.1956, 9.86053, 6.84798, 4.60446, 3.61563, 3.04553, 2.67179 ]
                - [ 7.66973, 7.96385, 8.53802, 8.85206, 11.5151, 12.8466, 10.3886, 7.21754, 4.85594, 3.81507, 3.21496, 2.82155 ]
                - [ 8.06281, 8.37164, 8.97452, 9.30426, 12.1004, 13.4985, 10.9177, 7.58801, 5.10833, 4.01542, 3.3853, 2.97222 ]
                - [ 8.45681, 8.78034, 9.41193, 9.75737, 12.6867, 14.1513, 11.4476, 7.9594, 5.36164, 4.21668, 3.55656, 3.12381 ]
                - [ 8.85171, 9.18996, 9.85025, 10.2114, 13.2739, 14.8051, 11.9785, 8.3317, 5.61586, 4.41886, 3.72873, 3.27631 ]
                - [ 9.24754, 9.60049, 10.2895, 10.6663, 13.8619, 15.4598, 12.5102, 8.70492, 5.87099, 4.62195, 3.90181, 3.42972 ]
                - [ 9.64428, 10.0119, 10.7296, 11.1222, 14.451, 16.1153, 13.0429, 9.07904, 6.12704, 4.82595, 4.07581, 3.58405 ]
                - [ 10.0419, 10.4243, 11.1707, 11.579, 15.0409, 16.7718, 13.5765, 9.45408, 6.384, 5.03087, 4.25072, 3.73929 ]
                - [ 10.4405, 10.8376, 11.6127, 12.0366, 15.6317, 17.4292, 14.111, 9.83004, 6.64188, 5.2367, 4.42655, 3.89545 ]
                - [ 10.84, 11.2517, 12.0556, 12.4952, 16.2234, 18.0876, 14.6465, 10.2069, 6.90067, 5.44345, 4.60329, 4.05252 ]
                - [ 11.2404, 11.6668, 12.4994, 12.9547, 16.8161, 18.7468, 15.1828, 10.5847, 7.16037, 5.65111, 4.78094, 4.2105 ]
                - [ 11.6417, 12.0829, 12.9441, 13.4152, 17.4097, 19.4069, 15.72, 10.9634, 7.42099, 5.85968, 4.95951, 4.3694 ]
            c_m:
              angle_deg: [ 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30 ]
              mach: [ 0, 0.5, 0.8, 0.9, 1.1, 1.2, 1.5, 2, 3, 4, 5, 6 ]
              values:
                - [ -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0 ]
                - [ -6.64899, -6.93334, -7.48842, -7.79202, -10.4849, -11.8536, -9.45456, -6.33695, -4.01064, -2.98406, -2.39183, -2.00344 ]
                - [ -13.3073, -13.876, -14.9862, -15.5934, -20.9792, -23.7165, -18.9185, -12.6833, -8.03064, -5.97748, -4.79301, -4.01624 ]
                - [ -19.975, -20.8281, -22.4933, -23.4041, -31.4828, -35.5888, -28.3918, -19.0389, -12.06, -8.98026, -7.20355, -6.03839 ]
                - [ -26.6521, -27.7895, -30.0098, -31.2242, -41.9957, -47.4705, -37.8744, -25.4039, -16.0987, -11.9924, -9.62345, -8.0699 ]
                - [ -33.3385, -34.7603, -37.5357, -39.0536, -52.5181, -59.3615, -47.3664, -31.7783, -20.1468, -15.0139, -12.0527, -10.1108 ]
                - [ -40.0343, -41.7404, -45.0708, -46.8924, -63.0498, -71.2619, -56.8677, -38.162, -24.2042, -18.0447, -14.4913, -12.161 ]
                - [ -46.7394, -48.7298, -52.6154, -54.7406, -73.5908, -83.1716, -66.3784, -44.5551, -28.271, -21.0849, -16.9393, -14.2206 ]
                - [ -53.4539, -55.7287, -60.1693, -62.5981, -84.1412, -95.0906, -75.8985, -50.9575, -32.3471, -24.1345, -19.3966, -16.2895 ]
                - [ -60.1777, -62.7369, -67.7326, -70.4649, -94.7009, -107.019, -85.4279, -57.3693, -36.4326, -27.1934, -21.8633, -18.3678 ]
                - [ -66.9109, -69.7544, -75.3052, -78.3412, -105.27, -118.957, -94.9666, -63.7905, -40.5274, -30.2616, -24.3393, -20.4554 ]
                - [ -73.6535, -76.7813, -82.8872, -86.2267, -115.848, -130.904, -104.515, -70.221, -44.6316, -33.3393, -26.8247, -22.5524 ]
                - [ -80.4054, -83.8175, -90.4785, -94.1217, -126.436, -142.861, -114.072, -76.6609, -48.7452, -36.4262, -29.3194, -24.6588 ]
                - [ -87.1666, -90.8631, -98.0792, -102.026, -137.033, -154.826, -123.639, -83.1101, -52.8681, -39.5226, -31.8235, -26.7745 ]
                - [ -93.9372, -97.9181, -105.689, -109.94, -147.64, -166.802, -133.215, -89.5686, -57.0004, -42.6282, -34.3369, -28.8995 ]
                - [ -100.717, -104.982, -113.309, -117.863, -158.256, -178.786, -142.801, -96.0366, -61.142, -45.7433, -36.8598, -31.034 ]
                - [ -107.507, -112.056, -120.937, -125.795, -168.881, -190.78, -152.396, -102.514, -65.293, -48.8677, -39.3919, -33.1777 ]
                - [ -114.305, -119.139, -128.575, -133.737, -179.516, -202.783, -162, -109, -69.4533, -52.0014, -41.9334, -35.3309 ]
                - [ -121.113, -126.232, -136.223, -141.688, -190.16, -214.796, -171.614, -115.496, -73.623, -55.1445, -44.4843, -37.4933 ]
                - [ -127.931, -133.333, -143.88, -149.648, -200.813, -226.818, -181.237, -122.002, -77.802, -58.297, -47.0445, -39.6652 ]
                - [ -134.757, -140.444, -151.546, -157.618, -211.476, -238.849, -190.869, -128.517, -81.9904, -61.4588, -49.6141, -41.8464 ]
                - [ -141.594, -147.565, -159.221, -165.597, -222.148, -250.89, -200.51, -135.041, -86.1882, -64.63, -52.1931, -44.0369 ]
                - [ -148.439, -154.695, -166.906, -173.585, -232.829, -262.94, -210.162, -141.574, -90.3953, -67.8105, -54.7814, -46.2368 ]
                - [ -155.294, -161.834, -174.601, -181.583, -243.52, -274.999, -219.822, -148.117, -94.6118, -71.0004, -57.379, -48.4461 ]
                - [ -162.158, -168.982, -182.304, -189.591, -254.22, -287.068, -229.492, -154.669, -98.8376, -74.1997, -59.986, -50.6647 ]
                - [ -169.031, -176.14, -190.017, -197.607, -264.929, -299.146, -239.171, -161.23, -103.073, -77.4083, -62.6024, -52.8927 ]
                - [ -175.914, -183.307, -197.739, -205.633, -275.648, -311.234, -248.859, -167.801, -107.317, -80.6262, -65.2281, -55.13 ]
                - [ -182.807, -190.484, -205.471, -213.668, -286.376, -323.331, -258.557, -174.381, -111.571, -83.8535, -67.8632, -57.3767 ]
                - [ -189.708, -197.67, -213.212, -221.713, -297.114, -335.437, -268.264, -180.971, -115.834, -87.0902, -70.5076, -59.6328 ]
                - [ -196.619, -204.865, -220.963, -229.767, -307.861, -347.552, -277.981, -187.57, -120.107, -90.3362, -73.1614, -61.8982 ]
                - [ -203.539, -212.07, -228.722, -237.83, -318.617, -359.677, -287.707, -194.178, -124.389, -93.5916, -75.8245, -64.1729 ]
            c_li:
              angle_deg: [ 0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5, 15, 15.5, 16, 16.5, 17, 17.5, 18, 18.5, 19, 19.5, 20, 20.5, 21, 21.5, 22, 22.5, 23, 23.5, 24, 24.5, 25, 25.5, 26, 26.5, 27, 27.5, 28, 28.5, 29, 29.5, 30 ]
              mach: [ 0, 6 ]
              values:
                - [ 0, 0 ]
                - [ 0.000117187, 0.000117187 ]
                - [ 0.00021875, 0.00021875 ]
                - [ 0.000304687, 0.000304687 ]
                - [ 0.000375, 0.000375 ]
                - [ 0.000429688, 0.000429688 ]
                - [ 0.00046875, 0.00046875 ]
                - [ 0.000492188, 0.000492188 ]
                - [ 0.0005, 0.0005 ]
                - [ 0.000492188, 0.000492188 ]
                - [ 0.00046875, 0.00046875 ]
                - [ 0.000429687, 0.000429687 ]
                - [ 0.000375, 0.000375 ]
                - [ 0.000304688, 0.000304688 ]
                - [ 0.00021875, 0.00021875 ]
                - [ 0.000117188, 0.000117188 ]
                - [ 0, 0 ]
                - [ -0.000132813, -0.000132813 ]
                - [ -0.00028125, -0.00028125 ]
                - [ -0.000445312, -0.000445312 ]
                - [ -0.000625, -0.000625 ]
                - [ -0.000820313, -0.000820313 ]
                - [ -0.00103125, -0.00103125 ]
                - [ -0.00125781, -0.00125781 ]
                - [ -0.0015, -0.0015 ]
                - [ -0.00175781, -0.00175781 ]
                - [ -0.00203125, -0.00203125 ]
                - [ -0.00232031, -0.00232031 ]
                - [ -0.002625, -0.002625 ]
                - [ -0.00294531, -0.00294531 ]
                - [ -0.00328125, -0.00328125 ]
                - [ -0.00363281, -0.00363281 ]
                - [ -0.004, -0.004 ]
                - [ -0.00438281, -0.00438281 ]
                - [ -0.00478125, -0.00478125 ]
                - [ -0.00519531, -0.00519531 ]
                - [ -0.005625, -0.005625 ]
                - [ -0.00607031, -0.00607031 ]
                - [ -0.00653125, -0.00653125 ]
                - [ -0.00700781, -0.00700781 ]
                - [ -0.0075, -0.0075 ]
                - [ -0.00800781, -0.00800781 ]
                - [ -0.00853125, -0.00853125 ]
                - [ -0.00907031, -0.00907031 ]
                - [ -0.009625, -0.009625 ]
                - [ -0.0101953, -0.0101953 ]
                - [ -0.0107812, -0.0107812 ]
                - [ -0.0113828, -0.0113828 ]
                - [ -0.012, -0.012 ]
                - [ -0.0126328, -0.0126328 ]
                - [ -0.0132813, -0.0132813 ]
                - [ -0.0139453, -0.0139453 ]
                - [ -0.014625, -0.014625 ]
                - [ -0.0153203, -0.0153203 ]
                - [ -0.0160313, -0.0160313 ]
                - [ -0.0167578, -0.0167578 ]
                - [ -0.0175, -0.0175 ]
                - [ -0.0182578, -0.0182578 ]
                - [ -0.0190313, -0.0190313 ]
                - [ -0.0198203, -0.0198203 ]
                - [ -0.020625, -0.020625 ]
            c_yi:
              angle_deg: [ 0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5, 15, 15.5, 16, 16.5, 17, 17.5, 18, 18.5, 19, 19.5, 20, 20.5, 21, 21.5, 22, 22.5, 23, 23.5, 24, 24.5, 25, 25.5, 26, 26.5, 27, 27.5, 28, 28.5, 29, 29.5, 30 ]
              mach: [ 0, 6 ]
              values:
                - [ 0, 0 ]
                - [ 0.00000380772, 0.00000380772 ]
                - [ 0.0000152309, 0.0000152309 ]
                - [ 0.0000342695, 0.0000342695 ]
                - [ 0.0000609235, 0.0000609235 ]
                - [ 0.0000951929, 0.0000951929 ]
                - [ 0.000137078, 0.000137078 ]
                - [ 0.000186578, 0.000186578 ]
                - [ 0.000243694, 0.000243694 ]
                - [ 0.000308425, 0.000308425 ]
                - [ 0.000380772, 0.000380772 ]
                - [ 0.000460734, 0.000460734 ]
                - [ 0.000548311, 0.000548311 ]
                - [ 0.000643504, 0.000643504 ]
                - [ 0.000746313, 0.000746313 ]
                - [ 0.000856736, 0.000856736 ]
                - [ 0.000974776, 0.000974776 ]
                - [ 0.00110043, 0.00110043 ]
                - [ 0.0012337, 0.0012337 ]
                - [ 0.00137459, 0.00137459 ]
                - [ 0.00152309, 0.00152309 ]
                - [ 0.0016792, 0.0016792 ]
                - [ 0.00184294, 0.00184294 ]
                - [ 0.00201428, 0.00201428 ]
                - [ 0.00219325, 0.00219325 ]
                - [ 0.00237982, 0.00237982 ]
                - [ 0.00257402, 0.00257402 ]
                - [ 0.00277583, 0.00277583 ]
                - [ 0.00298525, 0.00298525 ]
                - [ 0.00320229, 0.00320229 ]
                - [ 0.00342695, 0.00342695 ]
                - [ 0.00365922, 0.00365922 ]
                - [ 0.0038991, 0.0038991 ]
                - [ 0.0041466, 0.0041466 ]
                - [ 0.00440172, 0.00440172 ]
                - [ 0.00466445, 0.00466445 ]
                - [ 0.0049348, 0.0049348 ]
                - [ 0.00521277, 0.00521277 ]
                - [ 0.00549834, 0.00549834 ]
                - [ 0.00579154, 0.00579154 ]
                - [ 0.00609235, 0.00609235 ]
                - [ 0.00640077, 0.00640077 ]
                - [ 0.00671681, 0.00671681 ]
                - [ 0.00704047, 0.00704047 ]
                - [ 0.00737174, 0.00737174 ]
                - [ 0.00771063, 0.00771063 ]
                - [ 0.00805713, 0.00805713 ]
                - [ 0.00841125, 0.00841125 ]
                - [ 0.00877298, 0.00877298 ]
                - [ 0.00914233, 0.00914233 ]
                - [ 0.00951929, 0.00951929 ]
                - [ 0.00990387, 0.00990387 ]
                - [ 0.0102961, 0.0102961 ]
                - [ 0.0106959, 0.0106959 ]
                - [ 0.0111033, 0.0111033 ]
                - [ 0.0115183, 0.0115183 ]
                - [ 0.011941, 0.011941 ]
                - [ 0.0123713, 0.0123713 ]
                - [ 0.0128092, 0.0128092 ]
                - [ 0.0132547, 0.0132547 ]
                - [ 0.0137078, 0.0137078 ]
            c_nyi:
              angle_deg: [ 0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5, 15, 15.5, 16, 16.5, 17, 17.5, 18, 18.5, 19, 19.5, 20, 20.5, 21, 21.5, 22, 22.5, 23, 23.5, 24, 24.5, 25, 25.5, 26, 26.5, 27, 27.5, 28, 28.5, 29, 29.5, 30 ]
              mach: [ 0, 6 ]
              values:
                - [ -0, -0 ]
                - [ -0.00000761544, -0.00000761544 ]
                - [ -0.0000304617, -0.0000304617 ]
                - [ -0.0000685389, -0.0000685389 ]
                - [ -0.000121847, -0.000121847 ]
                - [ -0.000190386, -0.000190386 ]
                - [ -0.000274156, -0.000274156 ]
                - [ -0.000373156, -0.000373156 ]
                - [ -0.000487388, -0.000487388 ]
                - [ -0.00061685, -0.00061685 ]
                - [ -0.000761544, -0.000761544 ]
                - [ -0.000921468, -0.000921468 ]
                - [ -0.00109662, -0.00109662 ]
                - [ -0.00128701, -0.00128701 ]
                - [ -0.00149263, -0.00149263 ]
                - [ -0.00171347, -0.00171347 ]
                - [ -0.00194955, -0.00194955 ]
                - [ -0.00220086, -0.00220086 ]
                - [ -0.0024674, -0.0024674 ]
                - [ -0.00274917, -0.00274917 ]
                - [ -0.00304617, -0.00304617 ]
                - [ -0.00335841, -0.00335841 ]
                - [ -0.00368587, -0.00368587 ]
                - [ -0.00402857, -0.00402857 ]
                - [ -0.00438649, -0.00438649 ]
                - [ -0.00475965, -0.00475965 ]
                - [ -0.00514803, -0.00514803 ]
                - [ -0.00555165, -0.00555165 ]
                - [ -0.0059705, -0.0059705 ]
                - [ -0.00640458, -0.00640458 ]
                - [ -0.00685389, -0.00685389 ]
                - [ -0.00731843, -0.00731843 ]
                - [ -0.00779821, -0.00779821 ]
                - [ -0.00829321, -0.00829321 ]
                - [ -0.00880344, -0.00880344 ]
                - [ -0.00932891, -0.00932891 ]
                - [ -0.0098696, -0.0098696 ]
                - [ -0.0104255, -0.0104255 ]
                - [ -0.0109967, -0.0109967 ]
                - [ -0.0115831, -0.0115831 ]
                - [ -0.0121847, -0.0121847 ]
                - [ -0.0128015, -0.0128015 ]
                - [ -0.0134336, -0.0134336 ]
                - [ -0.0140809, -0.0140809 ]
                - [ -0.0147435, -0.0147435 ]
                - [ -0.0154213, -0.0154213 ]
                - [ -0.0161143, -0.0161143 ]
                - [ -0.0168225, -0.0168225 ]
                - [ -0.017546, -0.017546 ]
                - [ -0.0182847, -0.0182847 ]
                - [ -0.0190386, -0.0190386 ]
                - [ -0.0198077, -0.0198077 ]
                - [ -0.0205921, -0.0205921 ]
                - [ -0.0213918, -0.0213918 ]
                - [ -0.0222066, -0.0222066 ]
                - [ -0.0230367, -0.0230367 ]
                - [ -0.023882, -0.023882 ]
                - [ -0.0247425, -0.0247425 ]
                - [ -0.0256183, -0.0256183 ]
                - [ -0.0265093, -0.0265093 ]
                - [ -0.0274156, -0.0274156 ]
        asymmetries:
          source: "synthesized: small representative manufacturing asymmetries"
          cg_offset_m: 0.0005
          cg_offset_angle_deg: 0
          c_m0: 0.0005
          c_m0_angle_deg: 0
          thrust_misalignment_deg: 0.05
          thrust_misalignment_angle_deg: 90
          nozzle_offset_m: 0
          nozzle_offset_angle_deg: 0
        trajectory:
          source:
            boost: "Nike boost (docs/physics.md §10). Synthesized: 48,700 lbf for 3.5 s, 1,300 lb loaded and 550 lb burnt out (the flow follows the thrust; the 750 lb of propellant and the impulse imply Isp 227 s), 16.5 in diameter and 135 in long (representative of the Nike M5 booster); separation at burnout"
            sustainer: "synthesized: four Aerobee 150 sustainer engines (4 x 4,100 lbf for 52 s, Isp 198 s, docs/physics.md §10) with four Aerobee 150 propellant loads (4,296 lb); ignition at boost burnout"
            inertias: "synthesized from component masses (scripts/make_examples.py): payload 400 lb solid 0-140 in; tanks and airframe 600 lb shell 140-400 in; engines and tail 350 lb solid 400-450 in; fins 4 x 40 lb plates; propellant 4,296 lb solid 145-395 in; Nike solid 450-585 in"
            launch: "synthesized: elevation 87 deg, rail 43 m, launch altitude 0 m (sea-level site)"
            nozzle_x_m: "synthesized: at the aft end of each stage (sustainer 450.45 in, Nike 585.45 in)"
            end, output_interval_s: "choices, not data: to apogee, sampled every 0.5 s"
          generate:
            launch_elevation_deg: 87
            rail_length_m: 43
            launch_altitude_m: 0
            end: apogee
            output_interval_s: 0.5
            stages:
              - name: Nike boost
                ignition_s: 0
                thrust_n: 216628
                burn_time_s: 3.5
                loaded: { mass_kg: 589.67, pitch_inertia_kg_m2: 584.254, roll_inertia_kg_m2: 12.9466, x_cg_m: 13.1559 }
                burnt_out: { mass_kg: 249.476, pitch_inertia_kg_m2: 247.184, roll_inertia_kg_m2: 5.47739, x_cg_m: 13.1559 }
                nozzle_x_m: 14.8704
                separation_s: 3.5
              - name: sustainer
                ignition_s: 3.5
                thrust_n: 72950.8
                burn_time_s: 52
                specific_impulse_s: 198
                loaded: { mass_kg: 2633.56, pitch_inertia_kg_m2: 16257.7, roll_inertia_kg_m2: 152.119, x_cg_m: 6.86125 }
                burnt_out: { mass_kg: 684.924, pitch_inertia_kg_m2: 9671.76, roll_inertia_kg_m2: 76.0593, x_cg_m: 6.87051 }
                nozzle_x_m: 11.4414
        options: { aero_model: auto, p_res_form: exact }
    aerobee350_us:
      summary: 'examples/aerobee350.json in US customary units ("units": "us"; 12 significant digits)'
      value:
        units: us
        vehicle:
          name: Aerobee 350
          source:
            reference_diameter_m: "22 in: docs/physics.md §10"
            geometry: "Barrowman's Aerobee 350 geometry (spec 9.7): 110 in ogive nose, four fins root 50 in, tip 25 in, span 34.2 in, sweep distance 34.2 in, root leading edge at 400.45 in; body length 450.45 in synthesized (fin trailing edge at the tail)"
            aero.c_n_alpha_per_rad, aero.x_cp_m: "synthesized: Barrowman estimate of `geometry` (rollres aero/estimate); 21.45 /rad and 390.5 in subsonic against Barrowman's 21.5 /rad and 391 in (spec 9.7)"
            aero.c_l_delta_per_rad, aero.c_lp: "synthesized: strip theory on `geometry` (rollres aero/estimate)"
            aero.c_mq: "synthesized: quasi-steady Barrowman component sum about the c.g. at half sustainer burn, x_cg = 6.863 m"
            aero.c_a: "synthesized: representative slender finned rocket values"
            fins.cant_deg: "synthesized: 0.15 deg, as the Aerobee 150 of flight 4.81 (no public figure for the 350); four fins (spec 9.7), fin 1 on +y (convention)"
            aero.c_npa: not estimated (0)
            mass, propulsion: filled by the service from trajectory.generate.stages
            nonlinear: "synthesized: C_N = C_Na a + 1.5 a^2 (a in rad; the body's crossflow lift, odd by symmetry) with the crossflow part at half the body length (225.2 in), C_m about the nose from the linear x_cp and that station, every 1 deg to 30 deg at the aero table's Mach numbers; induced roll in the seed's form, C_lI = 0.002 (a/a*)(1 - a/a*) sin(4 phi_a) changing sign at alpha* = 8 deg, induced side force C_YI = 0.05 a^2 sin(4 phi_a) and yaw moment C_nI = -0.1 a^2 sin(4 phi_a), every 0.5 deg to 30 deg, no Mach dependence"
          reference_diameter_in: 22
          fins: { count: 4, cant_deg: 0.15, fin1_roll_deg: 0 }
          aero:
            mach: [ 0, 0.5, 0.8, 0.9, 1.1, 1.2, 1.5, 2, 3, 4, 5, 6 ]
            c_n_alpha_per_rad: [ 21.4486, 22.2912, 23.936, 24.8357, 32.4646, 36.2791, 29.2377, 20.1531, 13.3876, 10.4058, 8.68657, 7.55954 ]
            x_cp_in: [ 390.478740157, 391.797637795, 394.106299213, 395.236220472, 406.917322835, 411.68503937, 407.409448819, 396.062992126, 377.17992126, 360.909055118, 346.399212598, 333.281496063 ]
            c_a: [ 0.45, 0.45, 0.47, 0.55, 0.75, 0.74, 0.62, 0.5, 0.38, 0.32, 0.28, 0.26 ]
            c_mq: [ -1165.75, -1207.67, -1289.5, -1334.25, -1810.98, -2068.87, -1700.11, -1205.26, -832.875, -667.666, -572.106, -509.339 ]
            c_lp: [ -100.871, -105.241, -113.772, -118.438, -158.006, -177.79, -141.269, -94.1521, -59.0625, -43.5969, -34.6802, -28.8348 ]
            c_l_delta_per_rad: [ 37.2562, 38.8703, 42.0212, 43.7446, 58.3589, 65.666, 52.1772, 34.7746, 21.8145, 16.1023, 12.809, 10.65 ]
            c_npa: [ 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0 ]
          geometry:
            reference_diameter_in: 22
            nose: { shape: ogive, length_in: 110 }
            fins:
              - { count: 4, root_chord_in: 50, tip_chord_in: 25, span_in: 34.2, sweep_in: 34.2, root_le_x_in: 400.448818898 }
          nonlinear:
            moment_reference_x_in: 0
            c_n:
              angle_deg: [ 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30 ]
              mach: [ 0, 0.5, 0.8, 0.9, 1.1, 1.2, 1.5, 2, 3, 4, 5, 6 ]
              values:
                - [ 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0 ]
                - [ 0.374805, 0.389511, 0.418219, 0.433921, 0.567072, 0.633647, 0.510751, 0.352195, 0.234115, 0.182072, 0.152066, 0.132396 ]
                - [ 0.750523, 0.779936, 0.837353, 0.868756, 1.13506, 1.26821, 1.02242, 0.705305, 0.469144, 0.365058, 0.305046, 0.265705 ]
                - [ 1.12716, 1.17127, 1.2574, 1.30451, 1.70396, 1.90368, 1.53499, 1.05933, 0.705088, 0.548957, 0.45894, 0.399929 ]
                - [ 1.5047, 1.56353, 1.67836, 1.74117, 2.27377, 2.54007, 2.04849, 1.41427, 0.941944, 0.73377, 0.613748, 0.535066 ]
                - [ 1.88316, 1.95669, 2.10024, 2.17874, 2.8445, 3.17737, 2.56289, 1.77012, 1.17972, 0.919498, 0.769469, 0.671118 ]
                - [ 2.26254, 2.35077, 2.52302, 2.61724, 3.41614, 3.81559, 3.07821, 2.12688, 1.4184, 1.10614, 0.926105, 0.808083 ]
                - [ 2.64282, 2.74577, 2.94673, 3.05664, 3.98869, 4.45472, 3.59445, 2.48456, 1.658, 1.29369, 1.08365, 0.945962 ]
                - [ 3.02403, 3.14168, 3.37134, 3.49696, 4.56216, 5.09477, 4.11159, 2.84315, 1.89851, 1.48216, 1.24212, 1.08475 ]
                - [ 3.40614, 3.5385, 3.79687, 3.93819, 5.13655, 5.73572, 4.62965, 3.20266, 2.13994, 1.67155, 1.40149, 1.22446 ]
                - [ 3.78917, 3.93623, 4.22332, 4.38034, 5.71184, 6.3776, 5.14863, 3.56308, 2.38228, 1.86184, 1.56179, 1.36508 ]
                - [ 4.17311, 4.33488, 4.65068, 4.8234, 6.28805, 7.02038, 5.66852, 3.92441, 2.62553, 2.05305, 1.72299, 1.50662 ]
                - [ 4.55797, 4.73445, 5.07895, 5.26737, 6.86518, 7.66408, 6.18932, 4.28666, 2.8697, 2.24518, 1.88511, 1.64906 ]
                - [ 4.94374, 5.13492, 5.50813, 5.71226, 7.44322, 8.30869, 6.71104, 4.64982, 3.11478, 2.43821, 2.04814, 1.79243 ]
                - [ 5.33043, 5.53632, 5.93823, 6.15806, 8.02217, 8.95422, 7.23367, 5.0139, 3.36078, 2.63217, 2.21209, 1.9367 ]
                - [ 5.71803, 5.93862, 6.36925, 6.60477, 8.60203, 9.60066, 7.75721, 5.37889, 3.60768, 2.82703, 2.37695, 2.08189 ]
                - [ 6.10654, 6.34184, 6.80117, 7.0524, 9.18281, 10.248, 8.28167, 5.74479, 3.85551, 3.02281, 2.54272, 2.228 ]
                - [ 6.49597, 6.74597, 7.23401, 7.50095, 9.76451, 10.8963, 8.80704, 6.11161, 4.10424, 3.21951, 2.70941, 2.37501 ]
                - [ 6.88631, 7.15102, 7.66777, 7.9504, 10.3471, 11.5455, 9.33333, 6.47934, 4.3539, 3.41711, 2.87701, 2.52294 ]
                - [ 7.27756, 7.55698, 8.10244, 8.40077, 10.9306, 12.1956, 9.86053, 6.84798, 4.60446, 3.61563, 3.04553, 2.67179 ]
                - [ 7.66973, 7.96385, 8.53802, 8.85206, 11.5151, 12.8466, 10.3886, 7.21754, 4.85594, 3.81507, 3.21496, 2.82155 ]
                - [ 8.06281, 8.37164, 8.97452, 9.30426, 12.1004, 13.4985, 10.9177, 7.58801, 5.10833, 4.01542, 3.3853, 2.97222 ]
                - [ 8.45681, 8.78034, 9.41193, 9.75737, 12.6867, 14.1513, 11.4476, 7.9594, 5.36164, 4.21668, 3.55656, 3.12381 ]
                - [ 8.85171, 9.18996, 9.85025, 10.2114, 13.2739, 14.8051, 11.9785, 8.3317, 5.61586, 4.41886, 3.72873, 3.27631 ]
                - [ 9.24754, 9.60049, 10.2895, 10.6663, 13.8619, 15.4598, 12.5102, 8.70492, 5.87099, 4.62195, 3.90181, 3.42972 ]
                - [ 9.64428, 10.0119, 10.7296, 11.1222, 14.451, 16.1153, 13.0429, 9.07904, 6.12704, 4.82595, 4.07581, 3.58405 ]
                - [ 10.0419, 10.4243, 11.1707, 11.579, 15.0409, 16.7718, 13.5765, 9.45408, 6.384, 5.03087, 4.25072, 3.73929 ]
                - [ 10.4405, 10.8376, 11.6127, 12.0366, 15.6317, 17.4292, 14.111, 9.83004, 6.64188, 5.2367, 4.42655, 3.89545 ]
                - [ 10.84, 11.2517, 12.0556, 12.4952, 16.2234, 18.0876, 14.6465, 10.2069, 6.90067, 5.44345, 4.60329, 4.05252 ]
                - [ 11.2404, 11.6668, 12.4994, 12.9547, 16.8161, 18.7468, 15.1828, 10.5847, 7.16037, 5.65111, 4.78094, 4.2105 ]
                - [ 11.6417, 12.0829, 12.9441, 13.4152, 17.4097, 19.4069, 15.72, 10.9634, 7.42099, 5.85968, 4.95951, 4.3694 ]
            c_m:
              angle_deg: [ 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30 ]
              mach: [ 0, 0.5, 0.8, 0.9, 1.1, 1.2, 1.5, 2, 3, 4, 5, 6 ]
              values:
                - [ -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0, -0 ]
                - [ -6.64899, -6.93334, -7.48842, -7.79202, -10.4849, -11.8536, -9.45456, -6.33695, -4.01064, -2.98406, -2.39183, -2.00344 ]
                - [ -13.3073, -13.876, -14.9862, -15.5934, -20.9792, -23.7165, -18.9185, -12.6833, -8.03064, -5.97748, -4.79301, -4.01624 ]
                - [ -19.975, -20.8281, -22.4933, -23.4041, -31.4828, -35.5888, -28.3918, -19.0389, -12.06, -8.98026, -7.20355, -6.03839 ]
                - [ -26.6521, -27.7895, -30.0098, -31.2242, -41.9957, -47.4705, -37.8744, -25.4039, -16.0987, -11.9924, -9.62345, -8.0699 ]
                - [ -33.3385, -34.7603, -37.5357, -39.0536, -52.5181, -59.3615, -47.3664, -31.7783, -20.1468, -15.0139, -12.0527, -10.1108 ]
                - [ -40.0343, -41.7404, -45.0708, -46.8924, -63.0498, -71.2619, -56.8677, -38.162, -24.2042, -18.0447, -14.4913, -12.161 ]
                - [ -46.7394, -48.7298, -52.6154, -54.7406, -73.5908, -83.1716, -66.3784, -44.5551, -28.271, -21.0849, -16.9393, -14.2206 ]
                - [ -53.4539, -55.7287, -60.1693, -62.5981, -84.1412, -95.0906, -75.8985, -50.9575, -32.3471, -24.1345, -19.3966, -16.2895 ]
                - [ -60.1777, -62.7369, -67.7326, -70.4649, -94.7009, -107.019, -85.4279, -57.3693, -36.4326, -27.1934, -21.8633, -18.3678 ]
                - [ -66.9109, -69.7544, -75.3052, -78.3412, -105.27, -118.957, -94.9666, -63.7905, -40.5274, -30.2616, -24.3393, -20.4554 ]
                - [ -73.6535, -76.7813, -82.8872, -86.2267, -115.848, -130.904, -104.515, -70.221, -44.6316, -33.3393, -26.8247, -22.5524 ]
                - [ -80.4054, -83.8175, -90.4785, -94.1217, -126.436, -142.861, -114.072, -76.6609, -48.7452, -36.4262, -29.3194, -24.6588 ]
                - [ -87.1666, -90.8631, -98.0792, -102.026, -137.033, -154.826, -123.639, -83.1101, -52.8681, -39.5226, -31.8235, -26.7745 ]
                - [ -93.9372, -97.9181, -105.689, -109.94, -147.64, -166.802, -133.215, -89.5686, -57.0004, -42.6282, -34.3369, -28.8995 ]
                - [ -100.717, -104.982, -113.309, -117.863, -158.256, -178.786, -142.801, -96.0366, -61.142, -45.7433, -36.8598, -31.034 ]
                - [ -107.507, -112.056, -120.937, -125.795, -168.881, -190.78, -152.396, -102.514, -65.293, -48.8677, -39.3919, -33.1777 ]
                - [ -114.305, -119.139, -128.575, -133.737, -179.516, -202.783, -162, -109, -69.4533, -52.0014, -41.9334, -35.3309 ]
                - [ -121.113, -126.232, -136.223, -141.688, -190.16, -214.796, -171.614, -115.496, -73.623, -55.1445, -44.4843, -37.4933 ]
                - [ -127.931, -133.333, -143.88, -149.648, -200.813, -226.818, -181.237, -122.002, -77.802, -58.297, -47.0445, -39.6652 ]
                - [ -134.757, -140.444, -151.546, -157.618, -211.476, -238.849, -190.869, -128.517, -81.9904, -61.4588, -49.6141, -41.8464 ]
                - [ -141.594, -147.565, -159.221, -165.597, -222.148, -250.89, -200.51, -135.041, -86.1882, -64.63, -52.1931, -44.0369 ]
                - [ -148.439, -154.695, -166.906, -173.585, -232.829, -262.94, -210.162, -141.574, -90.3953, -67.8105, -54.7814, -46.2368 ]
                - [ -155.294, -161.834, -174.601, -181.583, -243.52, -274.999, -219.822, -148.117, -94.6118, -71.0004, -57.379, -48.4461 ]
                - [ -162.158, -168.982, -182.304, -189.591, -254.22, -287.068, -229.492, -154.669, -98.8376, -74.1997, -59.986, -50.6647 ]
                - [ -169.031, -176.14, -190.017, -197.607, -264.929, -299.146, -239.171, -161.23, -103.073, -77.4083, -62.6024, -52.8927 ]
                - [ -175.914, -183.307, -197.739, -205.633, -275.648, -311.234, -248.859, -167.801, -107.317, -80.6262, -65.2281, -55.13 ]
                - [ -182.807, -190.484, -205.471, -213.668, -286.376, -323.331, -258.557, -174.381, -111.571, -83.8535, -67.8632, -57.3767 ]
                - [ -189.708, -197.67, -213.212, -221.713, -297.114, -335.437, -268.264, -180.971, -115.834, -87.0902, -70.5076, -59.6328 ]
                - [ -196.619, -204.865, -220.963, -229.767, -307.861, -347.552, -277.981, -187.57, -120.107, -90.3362, -73.1614, -61.8982 ]
                - [ -203.539, -212.07, -228.722, -237.83, -318.617, -359.677, -287.707, -194.178, -124.389, -93.5916, -75.8245, -64.1729 ]
            c_li:
              angle_deg: [ 0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5, 15, 15.5, 16, 16.5, 17, 17.5, 18, 18.5, 19, 19.5, 20, 20.5, 21, 21.5, 22, 22.5, 23, 23.5, 24, 24.5, 25, 25.5, 26, 26.5, 27, 27.5, 28, 28.5, 29, 29.5, 30 ]
              mach: [ 0, 6 ]
              values:
                - [ 0, 0 ]
                - [ 0.000117187, 0.000117187 ]
                - [ 0.00021875, 0.00021875 ]
                - [ 0.000304687, 0.000304687 ]
                - [ 0.000375, 0.000375 ]
                - [ 0.000429688, 0.000429688 ]
                - [ 0.00046875, 0.00046875 ]
                - [ 0.000492188, 0.000492188 ]
                - [ 0.0005, 0.0005 ]
                - [ 0.000492188, 0.000492188 ]
                - [ 0.00046875, 0.00046875 ]
                - [ 0.000429687, 0.000429687 ]
                - [ 0.000375, 0.000375 ]
                - [ 0.000304688, 0.000304688 ]
                - [ 0.00021875, 0.00021875 ]
                - [ 0.000117188, 0.000117188 ]
                - [ 0, 0 ]
                - [ -0.000132813, -0.000132813 ]
                - [ -0.00028125, -0.00028125 ]
                - [ -0.000445312, -0.000445312 ]
                - [ -0.000625, -0.000625 ]
                - [ -0.000820313, -0.000820313 ]
                - [ -0.00103125, -0.00103125 ]
                - [ -0.00125781, -0.00125781 ]
                - [ -0.0015, -0.0015 ]
                - [ -0.00175781, -0.00175781 ]
                - [ -0.00203125, -0.00203125 ]
                - [ -0.00232031, -0.00232031 ]
                - [ -0.002625, -0.002625 ]
                - [ -0.00294531, -0.00294531 ]
                - [ -0.00328125, -0.00328125 ]
                - [ -0.00363281, -0.00363281 ]
                - [ -0.004, -0.004 ]
                - [ -0.00438281, -0.00438281 ]
                - [ -0.00478125, -0.00478125 ]
                - [ -0.00519531, -0.00519531 ]
                - [ -0.005625, -0.005625 ]
                - [ -0.00607031, -0.00607031 ]
                - [ -0.00653125, -0.00653125 ]
                - [ -0.00700781, -0.00700781 ]
                - [ -0.0075, -0.0075 ]
                - [ -0.00800781, -0.00800781 ]
                - [ -0.00853125, -0.00853125 ]
                - [ -0.00907031, -0.00907031 ]
                - [ -0.009625, -0.009625 ]
                - [ -0.0101953, -0.0101953 ]
                - [ -0.0107812, -0.0107812 ]
                - [ -0.0113828, -0.0113828 ]
                - [ -0.012, -0.012 ]
                - [ -0.0126328, -0.0126328 ]
                - [ -0.0132813, -0.0132813 ]
                - [ -0.0139453, -0.0139453 ]
                - [ -0.014625, -0.014625 ]
                - [ -0.0153203, -0.0153203 ]
                - [ -0.0160313, -0.0160313 ]
                - [ -0.0167578, -0.0167578 ]
                - [ -0.0175, -0.0175 ]
                - [ -0.0182578, -0.0182578 ]
                - [ -0.0190313, -0.0190313 ]
                - [ -0.0198203, -0.0198203 ]
                - [ -0.020625, -0.020625 ]
            c_yi:
              angle_deg: [ 0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5, 15, 15.5, 16, 16.5, 17, 17.5, 18, 18.5, 19, 19.5, 20, 20.5, 21, 21.5, 22, 22.5, 23, 23.5, 24, 24.5, 25, 25.5, 26, 26.5, 27, 27.5, 28, 28.5, 29, 29.5, 30 ]
              mach: [ 0, 6 ]
              values:
                - [ 0, 0 ]
                - [ 0.00000380772, 0.00000380772 ]
                - [ 0.0000152309, 0.0000152309 ]
                - [ 0.0000342695, 0.0000342695 ]
                - [ 0.0000609235, 0.0000609235 ]
                - [ 0.0000951929, 0.0000951929 ]
                - [ 0.000137078, 0.000137078 ]
                - [ 0.000186578, 0.000186578 ]
                - [ 0.000243694, 0.000243694 ]
                - [ 0.000308425, 0.000308425 ]
                - [ 0.000380772, 0.000380772 ]
                - [ 0.000460734, 0.000460734 ]
                - [ 0.000548311, 0.000548311 ]
                - [ 0.000643504, 0.000643504 ]
                - [ 0.000746313, 0.000746313 ]
                - [ 0.000856736, 0.000856736 ]
                - [ 0.000974776, 0.000974776 ]
                - [ 0.00110043, 0.00110043 ]
                - [ 0.0012337, 0.0012337 ]
                - [ 0.00137459, 0.00137459 ]
                - [ 0.00152309, 0.00152309 ]
                - [ 0.0016792, 0.0016792 ]
                - [ 0.00184294, 0.00184294 ]
                - [ 0.00201428, 0.00201428 ]
                - [ 0.00219325, 0.00219325 ]
                - [ 0.00237982, 0.00237982 ]
                - [ 0.00257402, 0.00257402 ]
                - [ 0.00277583, 0.00277583 ]
                - [ 0.00298525, 0.00298525 ]
                - [ 0.00320229, 0.00320229 ]
                - [ 0.00342695, 0.00342695 ]
                - [ 0.00365922, 0.00365922 ]
                - [ 0.0038991, 0.0038991 ]
                - [ 0.0041466, 0.0041466 ]
                - [ 0.00440172, 0.00440172 ]
                - [ 0.00466445, 0.00466445 ]
                - [ 0.0049348, 0.0049348 ]
                - [ 0.00521277, 0.00521277 ]
                - [ 0.00549834, 0.00549834 ]
                - [ 0.00579154, 0.00579154 ]
                - [ 0.00609235, 0.00609235 ]
                - [ 0.00640077, 0.00640077 ]
                - [ 0.00671681, 0.00671681 ]
                - [ 0.00704047, 0.00704047 ]
                - [ 0.00737174, 0.00737174 ]
                - [ 0.00771063, 0.00771063 ]
                - [ 0.00805713, 0.00805713 ]
                - [ 0.00841125, 0.00841125 ]
                - [ 0.00877298, 0.00877298 ]
                - [ 0.00914233, 0.00914233 ]
                - [ 0.00951929, 0.00951929 ]
                - [ 0.00990387, 0.00990387 ]
                - [ 0.0102961, 0.0102961 ]
                - [ 0.0106959, 0.0106959 ]
                - [ 0.0111033, 0.0111033 ]
                - [ 0.0115183, 0.0115183 ]
                - [ 0.011941, 0.011941 ]
                - [ 0.0123713, 0.0123713 ]
                - [ 0.0128092, 0.0128092 ]
                - [ 0.0132547, 0.0132547 ]
                - [ 0.0137078, 0.0137078 ]
            c_nyi:
              angle_deg: [ 0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5, 15, 15.5, 16, 16.5, 17, 17.5, 18, 18.5, 19, 19.5, 20, 20.5, 21, 21.5, 22, 22.5, 23, 23.5, 24, 24.5, 25, 25.5, 26, 26.5, 27, 27.5, 28, 28.5, 29, 29.5, 30 ]
              mach: [ 0, 6 ]
              values:
                - [ -0, -0 ]
                - [ -0.00000761544, -0.00000761544 ]
                - [ -0.0000304617, -0.0000304617 ]
                - [ -0.0000685389, -0.0000685389 ]
                - [ -0.000121847, -0.000121847 ]
                - [ -0.000190386, -0.000190386 ]
                - [ -0.000274156, -0.000274156 ]
                - [ -0.000373156, -0.000373156 ]
                - [ -0.000487388, -0.000487388 ]
                - [ -0.00061685, -0.00061685 ]
                - [ -0.000761544, -0.000761544 ]
                - [ -0.000921468, -0.000921468 ]
                - [ -0.00109662, -0.00109662 ]
                - [ -0.00128701, -0.00128701 ]
                - [ -0.00149263, -0.00149263 ]
                - [ -0.00171347, -0.00171347 ]
                - [ -0.00194955, -0.00194955 ]
                - [ -0.00220086, -0.00220086 ]
                - [ -0.0024674, -0.0024674 ]
                - [ -0.00274917, -0.00274917 ]
                - [ -0.00304617, -0.00304617 ]
                - [ -0.00335841, -0.00335841 ]
                - [ -0.00368587, -0.00368587 ]
                - [ -0.00402857, -0.00402857 ]
                - [ -0.00438649, -0.00438649 ]
                - [ -0.00475965, -0.00475965 ]
                - [ -0.00514803, -0.00514803 ]
                - [ -0.00555165, -0.00555165 ]
                - [ -0.0059705, -0.0059705 ]
                - [ -0.00640458, -0.00640458 ]
                - [ -0.00685389, -0.00685389 ]
                - [ -0.00731843, -0.00731843 ]
                - [ -0.00779821, -0.00779821 ]
                - [ -0.00829321, -0.00829321 ]
                - [ -0.00880344, -0.00880344 ]
                - [ -0.00932891, -0.00932891 ]
                - [ -0.0098696, -0.0098696 ]
                - [ -0.0104255, -0.0104255 ]
                - [ -0.0109967, -0.0109967 ]
                - [ -0.0115831, -0.0115831 ]
                - [ -0.0121847, -0.0121847 ]
                - [ -0.0128015, -0.0128015 ]
                - [ -0.0134336, -0.0134336 ]
                - [ -0.0140809, -0.0140809 ]
                - [ -0.0147435, -0.0147435 ]
                - [ -0.0154213, -0.0154213 ]
                - [ -0.0161143, -0.0161143 ]
                - [ -0.0168225, -0.0168225 ]
                - [ -0.017546, -0.017546 ]
                - [ -0.0182847, -0.0182847 ]
                - [ -0.0190386, -0.0190386 ]
                - [ -0.0198077, -0.0198077 ]
                - [ -0.0205921, -0.0205921 ]
                - [ -0.0213918, -0.0213918 ]
                - [ -0.0222066, -0.0222066 ]
                - [ -0.0230367, -0.0230367 ]
                - [ -0.023882, -0.023882 ]
                - [ -0.0247425, -0.0247425 ]
                - [ -0.0256183, -0.0256183 ]
                - [ -0.0265093, -0.0265093 ]
                - [ -0.0274156, -0.0274156 ]
        asymmetries:
          source: "synthesized: small representative manufacturing asymmetries"
          cg_offset_in: 0.0196850393701
          cg_offset_angle_deg: 0
          c_m0: 0.0005
          c_m0_angle_deg: 0
          thrust_misalignment_deg: 0.05
          thrust_misalignment_angle_deg: 90
          nozzle_offset_in: 0
          nozzle_offset_angle_deg: 0
        trajectory:
          source:
            boost: "Nike boost (docs/physics.md §10). Synthesized: 48,700 lbf for 3.5 s, 1,300 lb loaded and 550 lb burnt out (the flow follows the thrust; the 750 lb of propellant and the impulse imply Isp 227 s), 16.5 in diameter and 135 in long (representative of the Nike M5 booster); separation at burnout"
            sustainer: "synthesized: four Aerobee 150 sustainer engines (4 x 4,100 lbf for 52 s, Isp 198 s, docs/physics.md §10) with four Aerobee 150 propellant loads (4,296 lb); ignition at boost burnout"
            inertias: "synthesized from component masses (scripts/make_examples.py): payload 400 lb solid 0-140 in; tanks and airframe 600 lb shell 140-400 in; engines and tail 350 lb solid 400-450 in; fins 4 x 40 lb plates; propellant 4,296 lb solid 145-395 in; Nike solid 450-585 in"
            launch: "synthesized: elevation 87 deg, rail 43 m, launch altitude 0 m (sea-level site)"
            nozzle_x_m: "synthesized: at the aft end of each stage (sustainer 450.45 in, Nike 585.45 in)"
            end, output_interval_s: "choices, not data: to apogee, sampled every 0.5 s"
          generate:
            launch_elevation_deg: 87
            rail_length_ft: 141.076115486
            launch_altitude_ft: 0
            end: apogee
            output_interval_s: 0.5
            stages:
              - name: Nike boost
                ignition_s: 0
                thrust_lbf: 48699.9117258
                burn_time_s: 3.5
                loaded: { mass_lbm: 1299.99982143, pitch_inertia_slug_ft2: 430.923635964, roll_inertia_slug_ft2: 9.54892212183, x_cg_in: 517.948818898 }
                burnt_out: { mass_lbm: 550.000433208, pitch_inertia_slug_ft2: 182.313562307, roll_inertia_slug_ft2: 4.03991554083, x_cg_in: 517.948818898 }
                nozzle_x_in: 585.448818898
                separation_s: 3.5
              - name: sustainer
                ignition_s: 3.5
                thrust_lbf: 16399.9922463
                burn_time_s: 52
                specific_impulse_s: 198
                loaded: { mass_lbm: 5806.005952, pitch_inertia_slug_ft2: 11991.0641543, roll_inertia_slug_ft2: 112.197216586, x_cg_in: 270.127952756 }
                burnt_out: { mass_lbm: 1509.99894465, pitch_inertia_slug_ft2: 7133.52409289, roll_inertia_slug_ft2: 56.0984607805, x_cg_in: 270.492519685 }
                nozzle_x_in: 450.448818898
        options: { aero_model: auto, p_res_form: exact }
    aerobee150_contours:
      summary: examples/aerobee150.json with a C_m0 sweep of five magnitudes, rigid linear
      value:
        vehicle:
          name: Aerobee 150 (flight 4.81 class)
          reference_diameter_m: 0.381
          fins: { count: 4, cant_deg: 0.15, fin1_roll_deg: 0 }
          aero:
            mach: [ 0, 0.3, 0.599, 0.609, 0.8, 0.9, 1.1, 1.2, 1.5, 2, 3, 4, 5, 6 ]
            c_n_alpha_per_rad: [ 30.4569, 31.2219, 32.2505, 18.4972, 18.9076, 19.6443, 21.1176, 21.8542, 24.0642, 22.2308, 18.5638, 14.8969, 13.751, 12.6051 ]
            x_cp_m: [ 6.80861, 6.78166, 6.78015, 4.98034, 4.99046, 4.99696, 5.25089, 5.35827, 5.62433, 5.77142, 5.44525, 5.12091, 4.83087, 4.57355 ]
            c_a: [ 0.45, 0.45, 0.4566, 0.457267, 0.47, 0.55, 0.75, 0.74, 0.62, 0.5, 0.38, 0.32, 0.28, 0.26 ]
            c_mq: [ -2685.24, -2706.31, -2773.81, -425.639, -427.346, -428.45, -478.592, -504.104, -582.42, -637.186, -531.231, -459.87, -412.426, -378.932 ]
            c_lp: [ -56.1521, -56.61, -58.0763, -7.69639, -7.75162, -7.78734, -9.29475, -10.0485, -12.3096, -13.4934, -9.9644, -7.80639, -6.40884, -5.43458 ]
            c_l_delta_per_rad: [ 4.60826, 4.61891, 4.6513, 4.65277, 4.68616, 4.70776, 5.61905, 6.07469, 7.44162, 8.15727, 6.02387, 4.71927, 3.8744, 3.28542 ]
            c_npa: [ 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0 ]
          geometry:
            reference_diameter_m: 0.381
            nose: { shape: ogive, length_m: 1.143 }
            fins:
              - { count: 4, root_chord_m: 0.9906, tip_chord_m: 0.6858, span_m: 0.233451, sweep_m: 0.3048, root_le_x_m: 6.7056 }
          structure:
            blocks:
              - { mass_kg: 34.0194, x_m: 0.381, length_m: 0, pitch_inertia_kg_m2: 1.95474, roll_inertia_kg_m2: 0.617287 }
              - { mass_kg: 34.0194, x_m: 1.143, length_m: 0, pitch_inertia_kg_m2: 1.95474, roll_inertia_kg_m2: 0.617287 }
              - { mass_kg: 26.2619, x_m: 1.92664, length_m: 0, pitch_inertia_kg_m2: 1.509, roll_inertia_kg_m2: 0.476526 }
              - { mass_kg: 23.2167, x_m: 2.6035, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 23.2167, x_m: 3.2385, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 23.2167, x_m: 3.8735, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 23.2167, x_m: 4.5085, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 23.2167, x_m: 5.1435, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 16.8242, x_m: 5.69647, length_m: 0, pitch_inertia_kg_m2: 0.717965, roll_inertia_kg_m2: 0.305277 }
              - { mass_kg: 2.85115, x_m: 6.3754, length_m: 0, pitch_inertia_kg_m2: 0.100058, roll_inertia_kg_m2: 0.0517345 }
              - { mass_kg: 33.3359, x_m: 6.95747, length_m: 0, pitch_inertia_kg_m2: 0.883132, roll_inertia_kg_m2: 0.604885 }
              - { mass_kg: 43.4243, x_m: 7.3025, length_m: 0, pitch_inertia_kg_m2: 0.919263, roll_inertia_kg_m2: 0.78794 }
              - { mass_kg: 23.1596, x_m: 7.5946, length_m: 0, pitch_inertia_kg_m2: 0.289806, roll_inertia_kg_m2: 0.420235 }
            segments:
              - { x_start_m: 0, x_end_m: 0.762, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 0.762, x_end_m: 1.524, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 1.524, x_end_m: 2.286, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 2.286, x_end_m: 2.921, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 2.921, x_end_m: 3.556, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 3.556, x_end_m: 4.191, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 4.191, x_end_m: 4.826, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 4.826, x_end_m: 5.461, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 5.461, x_end_m: 6.096, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 6.096, x_end_m: 6.6548, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 6.6548, x_end_m: 7.112, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 7.112, x_end_m: 7.493, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 7.493, x_end_m: 7.6962, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
            joints:
              - { name: J1, x_m: 0.762, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J2, x_m: 1.524, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J3, x_m: 2.286, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J4, x_m: 2.921, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J5, x_m: 3.556, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J6, x_m: 4.191, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J7, x_m: 4.826, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J8, x_m: 5.461, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J9, x_m: 6.096, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J10, x_m: 6.6548, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J11, x_m: 7.112, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J12, x_m: 7.493, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
          nonlinear:
            c_li:
              angle_deg: [ 0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5, 15, 15.5, 16, 16.5, 17, 17.5, 18, 18.5, 19, 19.5, 20, 20.5, 21, 21.5, 22, 22.5, 23, 23.5, 24, 24.5, 25, 25.5, 26, 26.5, 27, 27.5, 28, 28.5, 29, 29.5, 30 ]
              mach: [ 0, 6 ]
              values:
                - [ 0, 0 ]
                - [ 0.000117187, 0.000117187 ]
                - [ 0.00021875, 0.00021875 ]
                - [ 0.000304687, 0.000304687 ]
                - [ 0.000375, 0.000375 ]
                - [ 0.000429688, 0.000429688 ]
                - [ 0.00046875, 0.00046875 ]
                - [ 0.000492188, 0.000492188 ]
                - [ 0.0005, 0.0005 ]
                - [ 0.000492188, 0.000492188 ]
                - [ 0.00046875, 0.00046875 ]
                - [ 0.000429687, 0.000429687 ]
                - [ 0.000375, 0.000375 ]
                - [ 0.000304688, 0.000304688 ]
                - [ 0.00021875, 0.00021875 ]
                - [ 0.000117188, 0.000117188 ]
                - [ 0, 0 ]
                - [ -0.000132813, -0.000132813 ]
                - [ -0.00028125, -0.00028125 ]
                - [ -0.000445312, -0.000445312 ]
                - [ -0.000625, -0.000625 ]
                - [ -0.000820313, -0.000820313 ]
                - [ -0.00103125, -0.00103125 ]
                - [ -0.00125781, -0.00125781 ]
                - [ -0.0015, -0.0015 ]
                - [ -0.00175781, -0.00175781 ]
                - [ -0.00203125, -0.00203125 ]
                - [ -0.00232031, -0.00232031 ]
                - [ -0.002625, -0.002625 ]
                - [ -0.00294531, -0.00294531 ]
                - [ -0.00328125, -0.00328125 ]
                - [ -0.00363281, -0.00363281 ]
                - [ -0.004, -0.004 ]
                - [ -0.00438281, -0.00438281 ]
                - [ -0.00478125, -0.00478125 ]
                - [ -0.00519531, -0.00519531 ]
                - [ -0.005625, -0.005625 ]
                - [ -0.00607031, -0.00607031 ]
                - [ -0.00653125, -0.00653125 ]
                - [ -0.00700781, -0.00700781 ]
                - [ -0.0075, -0.0075 ]
                - [ -0.00800781, -0.00800781 ]
                - [ -0.00853125, -0.00853125 ]
                - [ -0.00907031, -0.00907031 ]
                - [ -0.009625, -0.009625 ]
                - [ -0.0101953, -0.0101953 ]
                - [ -0.0107812, -0.0107812 ]
                - [ -0.0113828, -0.0113828 ]
                - [ -0.012, -0.012 ]
                - [ -0.0126328, -0.0126328 ]
                - [ -0.0132813, -0.0132813 ]
                - [ -0.0139453, -0.0139453 ]
                - [ -0.014625, -0.014625 ]
                - [ -0.0153203, -0.0153203 ]
                - [ -0.0160313, -0.0160313 ]
                - [ -0.0167578, -0.0167578 ]
                - [ -0.0175, -0.0175 ]
                - [ -0.0182578, -0.0182578 ]
                - [ -0.0190313, -0.0190313 ]
                - [ -0.0198203, -0.0198203 ]
                - [ -0.020625, -0.020625 ]
            c_yi:
              angle_deg: [ 0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5, 15, 15.5, 16, 16.5, 17, 17.5, 18, 18.5, 19, 19.5, 20, 20.5, 21, 21.5, 22, 22.5, 23, 23.5, 24, 24.5, 25, 25.5, 26, 26.5, 27, 27.5, 28, 28.5, 29, 29.5, 30 ]
              mach: [ 0, 6 ]
              values:
                - [ 0, 0 ]
                - [ 0.00000380772, 0.00000380772 ]
                - [ 0.0000152309, 0.0000152309 ]
                - [ 0.0000342695, 0.0000342695 ]
                - [ 0.0000609235, 0.0000609235 ]
                - [ 0.0000951929, 0.0000951929 ]
                - [ 0.000137078, 0.000137078 ]
                - [ 0.000186578, 0.000186578 ]
                - [ 0.000243694, 0.000243694 ]
                - [ 0.000308425, 0.000308425 ]
                - [ 0.000380772, 0.000380772 ]
                - [ 0.000460734, 0.000460734 ]
                - [ 0.000548311, 0.000548311 ]
                - [ 0.000643504, 0.000643504 ]
                - [ 0.000746313, 0.000746313 ]
                - [ 0.000856736, 0.000856736 ]
                - [ 0.000974776, 0.000974776 ]
                - [ 0.00110043, 0.00110043 ]
                - [ 0.0012337, 0.0012337 ]
                - [ 0.00137459, 0.00137459 ]
                - [ 0.00152309, 0.00152309 ]
                - [ 0.0016792, 0.0016792 ]
                - [ 0.00184294, 0.00184294 ]
                - [ 0.00201428, 0.00201428 ]
                - [ 0.00219325, 0.00219325 ]
                - [ 0.00237982, 0.00237982 ]
                - [ 0.00257402, 0.00257402 ]
                - [ 0.00277583, 0.00277583 ]
                - [ 0.00298525, 0.00298525 ]
                - [ 0.00320229, 0.00320229 ]
                - [ 0.00342695, 0.00342695 ]
                - [ 0.00365922, 0.00365922 ]
                - [ 0.0038991, 0.0038991 ]
                - [ 0.0041466, 0.0041466 ]
                - [ 0.00440172, 0.00440172 ]
                - [ 0.00466445, 0.00466445 ]
                - [ 0.0049348, 0.0049348 ]
                - [ 0.00521277, 0.00521277 ]
                - [ 0.00549834, 0.00549834 ]
                - [ 0.00579154, 0.00579154 ]
                - [ 0.00609235, 0.00609235 ]
                - [ 0.00640077, 0.00640077 ]
                - [ 0.00671681, 0.00671681 ]
                - [ 0.00704047, 0.00704047 ]
                - [ 0.00737174, 0.00737174 ]
                - [ 0.00771063, 0.00771063 ]
                - [ 0.00805713, 0.00805713 ]
                - [ 0.00841125, 0.00841125 ]
                - [ 0.00877298, 0.00877298 ]
                - [ 0.00914233, 0.00914233 ]
                - [ 0.00951929, 0.00951929 ]
                - [ 0.00990387, 0.00990387 ]
                - [ 0.0102961, 0.0102961 ]
                - [ 0.0106959, 0.0106959 ]
                - [ 0.0111033, 0.0111033 ]
                - [ 0.0115183, 0.0115183 ]
                - [ 0.011941, 0.011941 ]
                - [ 0.0123713, 0.0123713 ]
                - [ 0.0128092, 0.0128092 ]
                - [ 0.0132547, 0.0132547 ]
                - [ 0.0137078, 0.0137078 ]
            c_nyi:
              angle_deg: [ 0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5, 15, 15.5, 16, 16.5, 17, 17.5, 18, 18.5, 19, 19.5, 20, 20.5, 21, 21.5, 22, 22.5, 23, 23.5, 24, 24.5, 25, 25.5, 26, 26.5, 27, 27.5, 28, 28.5, 29, 29.5, 30 ]
              mach: [ 0, 6 ]
              values:
                - [ -0, -0 ]
                - [ -0.00000761544, -0.00000761544 ]
                - [ -0.0000304617, -0.0000304617 ]
                - [ -0.0000685389, -0.0000685389 ]
                - [ -0.000121847, -0.000121847 ]
                - [ -0.000190386, -0.000190386 ]
                - [ -0.000274156, -0.000274156 ]
                - [ -0.000373156, -0.000373156 ]
                - [ -0.000487388, -0.000487388 ]
                - [ -0.00061685, -0.00061685 ]
                - [ -0.000761544, -0.000761544 ]
                - [ -0.000921468, -0.000921468 ]
                - [ -0.00109662, -0.00109662 ]
                - [ -0.00128701, -0.00128701 ]
                - [ -0.00149263, -0.00149263 ]
                - [ -0.00171347, -0.00171347 ]
                - [ -0.00194955, -0.00194955 ]
                - [ -0.00220086, -0.00220086 ]
                - [ -0.0024674, -0.0024674 ]
                - [ -0.00274917, -0.00274917 ]
                - [ -0.00304617, -0.00304617 ]
                - [ -0.00335841, -0.00335841 ]
                - [ -0.00368587, -0.00368587 ]
                - [ -0.00402857, -0.00402857 ]
                - [ -0.00438649, -0.00438649 ]
                - [ -0.00475965, -0.00475965 ]
                - [ -0.00514803, -0.00514803 ]
                - [ -0.00555165, -0.00555165 ]
                - [ -0.0059705, -0.0059705 ]
                - [ -0.00640458, -0.00640458 ]
                - [ -0.00685389, -0.00685389 ]
                - [ -0.00731843, -0.00731843 ]
                - [ -0.00779821, -0.00779821 ]
                - [ -0.00829321, -0.00829321 ]
                - [ -0.00880344, -0.00880344 ]
                - [ -0.00932891, -0.00932891 ]
                - [ -0.0098696, -0.0098696 ]
                - [ -0.0104255, -0.0104255 ]
                - [ -0.0109967, -0.0109967 ]
                - [ -0.0115831, -0.0115831 ]
                - [ -0.0121847, -0.0121847 ]
                - [ -0.0128015, -0.0128015 ]
                - [ -0.0134336, -0.0134336 ]
                - [ -0.0140809, -0.0140809 ]
                - [ -0.0147435, -0.0147435 ]
                - [ -0.0154213, -0.0154213 ]
                - [ -0.0161143, -0.0161143 ]
                - [ -0.0168225, -0.0168225 ]
                - [ -0.017546, -0.017546 ]
                - [ -0.0182847, -0.0182847 ]
                - [ -0.0190386, -0.0190386 ]
                - [ -0.0198077, -0.0198077 ]
                - [ -0.0205921, -0.0205921 ]
                - [ -0.0213918, -0.0213918 ]
                - [ -0.0222066, -0.0222066 ]
                - [ -0.0230367, -0.0230367 ]
                - [ -0.023882, -0.023882 ]
                - [ -0.0247425, -0.0247425 ]
                - [ -0.0256183, -0.0256183 ]
                - [ -0.0265093, -0.0265093 ]
                - [ -0.0274156, -0.0274156 ]
          source:
            reference_diameter_m: "15 in: docs/physics.md §10 (Aerobee 150/150A, secondary sources, representative)"
            length: about 303 in (docs/physics.md §10); the sustainer and payload, the booster adds a synthesized 80 in aft
            fins: "four fins (150A, docs/physics.md §10); cant 0.15 deg: seed, flight 4.81 (docs/physics.md §10); fin 1 on +y (convention)"
            geometry: "fin root 39 in and tip 27 in: docs/physics.md §10 (150A). Calibrated to seed section 2.4: resonance near 58,000 ft, the fin span 9.19 in (the 150A's is about 16 in; flight 4.81 flew an Aerobee 150), solved by scripts/make_examples.py so that |p_ss|/p_res reaches 1 at 58,000 ft (57999 ft at 38.15 s). Synthesized: leading-edge sweep 12 in (unswept trailing edge), root leading edge at 264 in (trailing edge at the tail, 303 in), tangent-ogive nose of 45 in (3 calibres)"
            aero.c_n_alpha_per_rad: "measured C_Na (docs/physics.md §10): 0.30-0.33 /deg subsonic (0.30 assigned to M 0 and 0.33 to M 0.8: synthesized assignment), 0.42 at M 1.5, 0.26 at M 4, 0.22 at M 6; linear in Mach between, converted to per rad. Up to M 0.599 (the boost, flown with the booster attached) the booster fins' Barrowman C_Na is added"
            aero.x_cp_m: "synthesized: Barrowman estimate of `geometry` (rollres aero/estimate). Up to the separation Mach, the boost configuration: the sustainer's measured C_Na at its Barrowman x_cp and the booster's four uncanted fins (synthesized: root 36 in, tip 18 in, span 18 in, sweep 18 in, root leading edge at 347 in) at theirs"
            aero.c_l_delta_per_rad, aero.c_lp: "synthesized: strip theory on `geometry` (rollres aero/estimate, core/barrowman.hpp); C_lp of the boost rows includes the booster fins (uncanted, so C_ld does not)"
            aero.c_mq: "synthesized: quasi-steady Barrowman component sum (rollres aero/estimate) about the c.g. at 40 s, x_cg = 4.220 m (boost rows: with the booster fins)"
            aero.c_a: "synthesized: representative slender finned rocket values, not measured for this vehicle"
            aero.c_npa: not estimated (0)
            nonlinear: "synthesized induced roll in the seed's form (docs/physics.md §2): C_lI(alpha_T) sin(4 phi_a) = 0.002 (a/a*)(1 - a/a*) sin(4 phi_a), changing sign at alpha* = 8 deg (peak 0.0005 at 4 deg: the seed scaled flight 4.81's induced roll data by 1/10), an induced side force C_YI = 0.05 a^2 sin(4 phi_a) and yaw moment C_nI = -0.1 a^2 sin(4 phi_a) (a in rad); tabulated every 0.5 deg to 30 deg; no Mach dependence; principal C_N, C_m linear (aero)"
            mass, propulsion: filled by the service from trajectory.generate.stages
            structure: "12 joints (seed, flight 4.81, docs/physics.md §10). Synthesized: joint stations 30, 60, 90, 115, 140, 165, 190, 215, 240, 262, 280, 295 in; one point mass block per bay holding the bay's share of the component masses at 40 s (sustainer 72% burnt; fins lumped over 264-303 in); airframe EI = E pi R^3 t with E = 70 GPa and a 0.05 in wall, GJ = EI/1.3; joint stiffness EI / 1 m; slop 0.005 deg"
        asymmetries:
          cg_offset_m: 0.01
          cg_offset_angle_deg: 108
          c_m0: 0.0005
          c_m0_angle_deg: 0
          thrust_misalignment_deg: 0.3
          thrust_misalignment_angle_deg: 90
          nozzle_offset_m: 0
          nozzle_offset_angle_deg: 0
          source: "synthesized (not from flight 4.81). Calibrated to seed section 2.4, for the rigid run lock-in around 40 s and breakout near 43 s: thrust misalignment 0.30 deg at 90 deg, large enough that an offset can hold resonance under thrust (K1^2 >= 4 K2 D_t, docs/physics.md §4) and that the passage from rest is captured (at 0.25 deg no offset of 4-32 mm at any orientation stays in the +-5% band longer than 1.6 s); the c.g. offset of 10 mm at 108 deg, inside the plateau where the capture lasts longest with a clean breakout (9-12 mm at 95-125 deg give the same exit within 0.3 s; from 0.325 deg, offsets above 7 mm drag the spin below p_res instead). The offset sits 18 deg from the worst orientation of the vehicle as flown (89.2-89.8 deg over the run) on purpose: there 10 mm drags the spin below p_res (then the alpha limit) and 8 mm breaks out at 41.6 s. The tolerance's own worst orientation is 161.2 deg, for another member of the trim-plane family: the rigid run from launch enters the +-5% band at 39.5 s and breaks out at 42.2 s, upward to p_ss (passes_through). C_m0 0.0005 (representative)"
        trajectory:
          generate:
            launch_elevation_deg: 87
            rail_length_m: 43
            launch_altitude_m: 0
            end: apogee
            output_interval_s: 0.5
            stages:
              - name: boost
                ignition_s: 0
                thrust_n: 80068
                burn_time_s: 2.5
                specific_impulse_s: 200
                loaded: { mass_kg: 244.94, pitch_inertia_kg_m2: 86.5025, roll_inertia_kg_m2: 4.44446, x_cg_m: 8.7122 }
                burnt_out: { mass_kg: 142.882, pitch_inertia_kg_m2: 50.4598, roll_inertia_kg_m2: 2.5926, x_cg_m: 8.7122 }
                nozzle_x_m: 9.7282
                separation_s: 2.5
              - name: sustainer
                ignition_s: 2.5
                thrust_n: 18237.7
                burn_time_s: 52
                specific_impulse_s: 198
                loaded: { mass_kg: 681.296, pitch_inertia_kg_m2: 2657.24, roll_inertia_kg_m2: 14.6149, x_cg_m: 3.96941 }
                burnt_out: { mass_kg: 194.138, pitch_inertia_kg_m2: 1801, roll_inertia_kg_m2: 5.77535, x_cg_m: 4.56062 }
                nozzle_x_m: 7.6962
          source:
            boost: "about 18,000 lbf for 2.5 s (docs/physics.md §10). Synthesized: booster 540 lb loaded, 315 lb burnt out (Isp 200 s gives the 225 lb of propellant from the 45,000 lbf s impulse), 80 in long aft of the sustainer, four fins; separation at burnout"
            sustainer: "about 4,100 lbf for about 52 s, Isp about 198 s, propellant about 1,074 lb, dry mass about 278 lb (docs/physics.md §10). Ignition at boost burnout: docs/physics.md §10 says a boost of about 2.5 s, then a sustainer"
            payload: "synthesized: 150 lb (the vehicle class), uniform over the first 60 in"
            inertias: "synthesized from component masses (scripts/make_examples.py): payload 150 lb solid 0-60 in; propellant 1,074 lb solid 62-232 in (the tanks behind the payload); tanks and airframe 60 lb shell 60-270 in; engine and tail 170 lb solid 270-303 in (engine, thrust structure, pressurization: the dry mass's split is synthesized, so that the c.g. moves aft as the propellant burns); fins 4 x 12 lb plates; booster solid 303-383 in; all 15 in diameter"
            launch: "synthesized: elevation 87 deg, rail (tower) 43 m, launch at sea level (flight 4.81's range is not given in the spec)"
            nozzle_x_m: "synthesized: at the aft end of each stage (sustainer 303 in, booster 383 in)"
            end, output_interval_s: "choices, not data: to apogee, sampled every 0.5 s"
        options:
          aero_model: auto
          p_res_form: exact
          sweep: { parameter: c_m0, from: 0, to: 0.002, count: 5 }
          variants: [ rigid_linear ]
    aerobee150_lockInThreshold:
      summary: examples/aerobee150.json with the threshold at 4 orientations, linear aerodynamics
      value:
        vehicle:
          name: Aerobee 150 (flight 4.81 class)
          reference_diameter_m: 0.381
          fins: { count: 4, cant_deg: 0.15, fin1_roll_deg: 0 }
          aero:
            mach: [ 0, 0.3, 0.599, 0.609, 0.8, 0.9, 1.1, 1.2, 1.5, 2, 3, 4, 5, 6 ]
            c_n_alpha_per_rad: [ 30.4569, 31.2219, 32.2505, 18.4972, 18.9076, 19.6443, 21.1176, 21.8542, 24.0642, 22.2308, 18.5638, 14.8969, 13.751, 12.6051 ]
            x_cp_m: [ 6.80861, 6.78166, 6.78015, 4.98034, 4.99046, 4.99696, 5.25089, 5.35827, 5.62433, 5.77142, 5.44525, 5.12091, 4.83087, 4.57355 ]
            c_a: [ 0.45, 0.45, 0.4566, 0.457267, 0.47, 0.55, 0.75, 0.74, 0.62, 0.5, 0.38, 0.32, 0.28, 0.26 ]
            c_mq: [ -2685.24, -2706.31, -2773.81, -425.639, -427.346, -428.45, -478.592, -504.104, -582.42, -637.186, -531.231, -459.87, -412.426, -378.932 ]
            c_lp: [ -56.1521, -56.61, -58.0763, -7.69639, -7.75162, -7.78734, -9.29475, -10.0485, -12.3096, -13.4934, -9.9644, -7.80639, -6.40884, -5.43458 ]
            c_l_delta_per_rad: [ 4.60826, 4.61891, 4.6513, 4.65277, 4.68616, 4.70776, 5.61905, 6.07469, 7.44162, 8.15727, 6.02387, 4.71927, 3.8744, 3.28542 ]
            c_npa: [ 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0 ]
          geometry:
            reference_diameter_m: 0.381
            nose: { shape: ogive, length_m: 1.143 }
            fins:
              - { count: 4, root_chord_m: 0.9906, tip_chord_m: 0.6858, span_m: 0.233451, sweep_m: 0.3048, root_le_x_m: 6.7056 }
          structure:
            blocks:
              - { mass_kg: 34.0194, x_m: 0.381, length_m: 0, pitch_inertia_kg_m2: 1.95474, roll_inertia_kg_m2: 0.617287 }
              - { mass_kg: 34.0194, x_m: 1.143, length_m: 0, pitch_inertia_kg_m2: 1.95474, roll_inertia_kg_m2: 0.617287 }
              - { mass_kg: 26.2619, x_m: 1.92664, length_m: 0, pitch_inertia_kg_m2: 1.509, roll_inertia_kg_m2: 0.476526 }
              - { mass_kg: 23.2167, x_m: 2.6035, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 23.2167, x_m: 3.2385, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 23.2167, x_m: 3.8735, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 23.2167, x_m: 4.5085, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 23.2167, x_m: 5.1435, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 16.8242, x_m: 5.69647, length_m: 0, pitch_inertia_kg_m2: 0.717965, roll_inertia_kg_m2: 0.305277 }
              - { mass_kg: 2.85115, x_m: 6.3754, length_m: 0, pitch_inertia_kg_m2: 0.100058, roll_inertia_kg_m2: 0.0517345 }
              - { mass_kg: 33.3359, x_m: 6.95747, length_m: 0, pitch_inertia_kg_m2: 0.883132, roll_inertia_kg_m2: 0.604885 }
              - { mass_kg: 43.4243, x_m: 7.3025, length_m: 0, pitch_inertia_kg_m2: 0.919263, roll_inertia_kg_m2: 0.78794 }
              - { mass_kg: 23.1596, x_m: 7.5946, length_m: 0, pitch_inertia_kg_m2: 0.289806, roll_inertia_kg_m2: 0.420235 }
            segments:
              - { x_start_m: 0, x_end_m: 0.762, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 0.762, x_end_m: 1.524, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 1.524, x_end_m: 2.286, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 2.286, x_end_m: 2.921, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 2.921, x_end_m: 3.556, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 3.556, x_end_m: 4.191, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 4.191, x_end_m: 4.826, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 4.826, x_end_m: 5.461, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 5.461, x_end_m: 6.096, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 6.096, x_end_m: 6.6548, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 6.6548, x_end_m: 7.112, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 7.112, x_end_m: 7.493, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 7.493, x_end_m: 7.6962, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
            joints:
              - { name: J1, x_m: 0.762, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J2, x_m: 1.524, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J3, x_m: 2.286, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J4, x_m: 2.921, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J5, x_m: 3.556, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J6, x_m: 4.191, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J7, x_m: 4.826, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J8, x_m: 5.461, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J9, x_m: 6.096, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J10, x_m: 6.6548, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J11, x_m: 7.112, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J12, x_m: 7.493, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
          nonlinear:
            c_li:
              angle_deg: [ 0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5, 15, 15.5, 16, 16.5, 17, 17.5, 18, 18.5, 19, 19.5, 20, 20.5, 21, 21.5, 22, 22.5, 23, 23.5, 24, 24.5, 25, 25.5, 26, 26.5, 27, 27.5, 28, 28.5, 29, 29.5, 30 ]
              mach: [ 0, 6 ]
              values:
                - [ 0, 0 ]
                - [ 0.000117187, 0.000117187 ]
                - [ 0.00021875, 0.00021875 ]
                - [ 0.000304687, 0.000304687 ]
                - [ 0.000375, 0.000375 ]
                - [ 0.000429688, 0.000429688 ]
                - [ 0.00046875, 0.00046875 ]
                - [ 0.000492188, 0.000492188 ]
                - [ 0.0005, 0.0005 ]
                - [ 0.000492188, 0.000492188 ]
                - [ 0.00046875, 0.00046875 ]
                - [ 0.000429687, 0.000429687 ]
                - [ 0.000375, 0.000375 ]
                - [ 0.000304688, 0.000304688 ]
                - [ 0.00021875, 0.00021875 ]
                - [ 0.000117188, 0.000117188 ]
                - [ 0, 0 ]
                - [ -0.000132813, -0.000132813 ]
                - [ -0.00028125, -0.00028125 ]
                - [ -0.000445312, -0.000445312 ]
                - [ -0.000625, -0.000625 ]
                - [ -0.000820313, -0.000820313 ]
                - [ -0.00103125, -0.00103125 ]
                - [ -0.00125781, -0.00125781 ]
                - [ -0.0015, -0.0015 ]
                - [ -0.00175781, -0.00175781 ]
                - [ -0.00203125, -0.00203125 ]
                - [ -0.00232031, -0.00232031 ]
                - [ -0.002625, -0.002625 ]
                - [ -0.00294531, -0.00294531 ]
                - [ -0.00328125, -0.00328125 ]
                - [ -0.00363281, -0.00363281 ]
                - [ -0.004, -0.004 ]
                - [ -0.00438281, -0.00438281 ]
                - [ -0.00478125, -0.00478125 ]
                - [ -0.00519531, -0.00519531 ]
                - [ -0.005625, -0.005625 ]
                - [ -0.00607031, -0.00607031 ]
                - [ -0.00653125, -0.00653125 ]
                - [ -0.00700781, -0.00700781 ]
                - [ -0.0075, -0.0075 ]
                - [ -0.00800781, -0.00800781 ]
                - [ -0.00853125, -0.00853125 ]
                - [ -0.00907031, -0.00907031 ]
                - [ -0.009625, -0.009625 ]
                - [ -0.0101953, -0.0101953 ]
                - [ -0.0107812, -0.0107812 ]
                - [ -0.0113828, -0.0113828 ]
                - [ -0.012, -0.012 ]
                - [ -0.0126328, -0.0126328 ]
                - [ -0.0132813, -0.0132813 ]
                - [ -0.0139453, -0.0139453 ]
                - [ -0.014625, -0.014625 ]
                - [ -0.0153203, -0.0153203 ]
                - [ -0.0160313, -0.0160313 ]
                - [ -0.0167578, -0.0167578 ]
                - [ -0.0175, -0.0175 ]
                - [ -0.0182578, -0.0182578 ]
                - [ -0.0190313, -0.0190313 ]
                - [ -0.0198203, -0.0198203 ]
                - [ -0.020625, -0.020625 ]
            c_yi:
              angle_deg: [ 0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5, 15, 15.5, 16, 16.5, 17, 17.5, 18, 18.5, 19, 19.5, 20, 20.5, 21, 21.5, 22, 22.5, 23, 23.5, 24, 24.5, 25, 25.5, 26, 26.5, 27, 27.5, 28, 28.5, 29, 29.5, 30 ]
              mach: [ 0, 6 ]
              values:
                - [ 0, 0 ]
                - [ 0.00000380772, 0.00000380772 ]
                - [ 0.0000152309, 0.0000152309 ]
                - [ 0.0000342695, 0.0000342695 ]
                - [ 0.0000609235, 0.0000609235 ]
                - [ 0.0000951929, 0.0000951929 ]
                - [ 0.000137078, 0.000137078 ]
                - [ 0.000186578, 0.000186578 ]
                - [ 0.000243694, 0.000243694 ]
                - [ 0.000308425, 0.000308425 ]
                - [ 0.000380772, 0.000380772 ]
                - [ 0.000460734, 0.000460734 ]
                - [ 0.000548311, 0.000548311 ]
                - [ 0.000643504, 0.000643504 ]
                - [ 0.000746313, 0.000746313 ]
                - [ 0.000856736, 0.000856736 ]
                - [ 0.000974776, 0.000974776 ]
                - [ 0.00110043, 0.00110043 ]
                - [ 0.0012337, 0.0012337 ]
                - [ 0.00137459, 0.00137459 ]
                - [ 0.00152309, 0.00152309 ]
                - [ 0.0016792, 0.0016792 ]
                - [ 0.00184294, 0.00184294 ]
                - [ 0.00201428, 0.00201428 ]
                - [ 0.00219325, 0.00219325 ]
                - [ 0.00237982, 0.00237982 ]
                - [ 0.00257402, 0.00257402 ]
                - [ 0.00277583, 0.00277583 ]
                - [ 0.00298525, 0.00298525 ]
                - [ 0.00320229, 0.00320229 ]
                - [ 0.00342695, 0.00342695 ]
                - [ 0.00365922, 0.00365922 ]
                - [ 0.0038991, 0.0038991 ]
                - [ 0.0041466, 0.0041466 ]
                - [ 0.00440172, 0.00440172 ]
                - [ 0.00466445, 0.00466445 ]
                - [ 0.0049348, 0.0049348 ]
                - [ 0.00521277, 0.00521277 ]
                - [ 0.00549834, 0.00549834 ]
                - [ 0.00579154, 0.00579154 ]
                - [ 0.00609235, 0.00609235 ]
                - [ 0.00640077, 0.00640077 ]
                - [ 0.00671681, 0.00671681 ]
                - [ 0.00704047, 0.00704047 ]
                - [ 0.00737174, 0.00737174 ]
                - [ 0.00771063, 0.00771063 ]
                - [ 0.00805713, 0.00805713 ]
                - [ 0.00841125, 0.00841125 ]
                - [ 0.00877298, 0.00877298 ]
                - [ 0.00914233, 0.00914233 ]
                - [ 0.00951929, 0.00951929 ]
                - [ 0.00990387, 0.00990387 ]
                - [ 0.0102961, 0.0102961 ]
                - [ 0.0106959, 0.0106959 ]
                - [ 0.0111033, 0.0111033 ]
                - [ 0.0115183, 0.0115183 ]
                - [ 0.011941, 0.011941 ]
                - [ 0.0123713, 0.0123713 ]
                - [ 0.0128092, 0.0128092 ]
                - [ 0.0132547, 0.0132547 ]
                - [ 0.0137078, 0.0137078 ]
            c_nyi:
              angle_deg: [ 0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5, 15, 15.5, 16, 16.5, 17, 17.5, 18, 18.5, 19, 19.5, 20, 20.5, 21, 21.5, 22, 22.5, 23, 23.5, 24, 24.5, 25, 25.5, 26, 26.5, 27, 27.5, 28, 28.5, 29, 29.5, 30 ]
              mach: [ 0, 6 ]
              values:
                - [ -0, -0 ]
                - [ -0.00000761544, -0.00000761544 ]
                - [ -0.0000304617, -0.0000304617 ]
                - [ -0.0000685389, -0.0000685389 ]
                - [ -0.000121847, -0.000121847 ]
                - [ -0.000190386, -0.000190386 ]
                - [ -0.000274156, -0.000274156 ]
                - [ -0.000373156, -0.000373156 ]
                - [ -0.000487388, -0.000487388 ]
                - [ -0.00061685, -0.00061685 ]
                - [ -0.000761544, -0.000761544 ]
                - [ -0.000921468, -0.000921468 ]
                - [ -0.00109662, -0.00109662 ]
                - [ -0.00128701, -0.00128701 ]
                - [ -0.00149263, -0.00149263 ]
                - [ -0.00171347, -0.00171347 ]
                - [ -0.00194955, -0.00194955 ]
                - [ -0.00220086, -0.00220086 ]
                - [ -0.0024674, -0.0024674 ]
                - [ -0.00274917, -0.00274917 ]
                - [ -0.00304617, -0.00304617 ]
                - [ -0.00335841, -0.00335841 ]
                - [ -0.00368587, -0.00368587 ]
                - [ -0.00402857, -0.00402857 ]
                - [ -0.00438649, -0.00438649 ]
                - [ -0.00475965, -0.00475965 ]
                - [ -0.00514803, -0.00514803 ]
                - [ -0.00555165, -0.00555165 ]
                - [ -0.0059705, -0.0059705 ]
                - [ -0.00640458, -0.00640458 ]
                - [ -0.00685389, -0.00685389 ]
                - [ -0.00731843, -0.00731843 ]
                - [ -0.00779821, -0.00779821 ]
                - [ -0.00829321, -0.00829321 ]
                - [ -0.00880344, -0.00880344 ]
                - [ -0.00932891, -0.00932891 ]
                - [ -0.0098696, -0.0098696 ]
                - [ -0.0104255, -0.0104255 ]
                - [ -0.0109967, -0.0109967 ]
                - [ -0.0115831, -0.0115831 ]
                - [ -0.0121847, -0.0121847 ]
                - [ -0.0128015, -0.0128015 ]
                - [ -0.0134336, -0.0134336 ]
                - [ -0.0140809, -0.0140809 ]
                - [ -0.0147435, -0.0147435 ]
                - [ -0.0154213, -0.0154213 ]
                - [ -0.0161143, -0.0161143 ]
                - [ -0.0168225, -0.0168225 ]
                - [ -0.017546, -0.017546 ]
                - [ -0.0182847, -0.0182847 ]
                - [ -0.0190386, -0.0190386 ]
                - [ -0.0198077, -0.0198077 ]
                - [ -0.0205921, -0.0205921 ]
                - [ -0.0213918, -0.0213918 ]
                - [ -0.0222066, -0.0222066 ]
                - [ -0.0230367, -0.0230367 ]
                - [ -0.023882, -0.023882 ]
                - [ -0.0247425, -0.0247425 ]
                - [ -0.0256183, -0.0256183 ]
                - [ -0.0265093, -0.0265093 ]
                - [ -0.0274156, -0.0274156 ]
          source:
            reference_diameter_m: "15 in: docs/physics.md §10 (Aerobee 150/150A, secondary sources, representative)"
            length: about 303 in (docs/physics.md §10); the sustainer and payload, the booster adds a synthesized 80 in aft
            fins: "four fins (150A, docs/physics.md §10); cant 0.15 deg: seed, flight 4.81 (docs/physics.md §10); fin 1 on +y (convention)"
            geometry: "fin root 39 in and tip 27 in: docs/physics.md §10 (150A). Calibrated to seed section 2.4: resonance near 58,000 ft, the fin span 9.19 in (the 150A's is about 16 in; flight 4.81 flew an Aerobee 150), solved by scripts/make_examples.py so that |p_ss|/p_res reaches 1 at 58,000 ft (57999 ft at 38.15 s). Synthesized: leading-edge sweep 12 in (unswept trailing edge), root leading edge at 264 in (trailing edge at the tail, 303 in), tangent-ogive nose of 45 in (3 calibres)"
            aero.c_n_alpha_per_rad: "measured C_Na (docs/physics.md §10): 0.30-0.33 /deg subsonic (0.30 assigned to M 0 and 0.33 to M 0.8: synthesized assignment), 0.42 at M 1.5, 0.26 at M 4, 0.22 at M 6; linear in Mach between, converted to per rad. Up to M 0.599 (the boost, flown with the booster attached) the booster fins' Barrowman C_Na is added"
            aero.x_cp_m: "synthesized: Barrowman estimate of `geometry` (rollres aero/estimate). Up to the separation Mach, the boost configuration: the sustainer's measured C_Na at its Barrowman x_cp and the booster's four uncanted fins (synthesized: root 36 in, tip 18 in, span 18 in, sweep 18 in, root leading edge at 347 in) at theirs"
            aero.c_l_delta_per_rad, aero.c_lp: "synthesized: strip theory on `geometry` (rollres aero/estimate, core/barrowman.hpp); C_lp of the boost rows includes the booster fins (uncanted, so C_ld does not)"
            aero.c_mq: "synthesized: quasi-steady Barrowman component sum (rollres aero/estimate) about the c.g. at 40 s, x_cg = 4.220 m (boost rows: with the booster fins)"
            aero.c_a: "synthesized: representative slender finned rocket values, not measured for this vehicle"
            aero.c_npa: not estimated (0)
            nonlinear: "synthesized induced roll in the seed's form (docs/physics.md §2): C_lI(alpha_T) sin(4 phi_a) = 0.002 (a/a*)(1 - a/a*) sin(4 phi_a), changing sign at alpha* = 8 deg (peak 0.0005 at 4 deg: the seed scaled flight 4.81's induced roll data by 1/10), an induced side force C_YI = 0.05 a^2 sin(4 phi_a) and yaw moment C_nI = -0.1 a^2 sin(4 phi_a) (a in rad); tabulated every 0.5 deg to 30 deg; no Mach dependence; principal C_N, C_m linear (aero)"
            mass, propulsion: filled by the service from trajectory.generate.stages
            structure: "12 joints (seed, flight 4.81, docs/physics.md §10). Synthesized: joint stations 30, 60, 90, 115, 140, 165, 190, 215, 240, 262, 280, 295 in; one point mass block per bay holding the bay's share of the component masses at 40 s (sustainer 72% burnt; fins lumped over 264-303 in); airframe EI = E pi R^3 t with E = 70 GPa and a 0.05 in wall, GJ = EI/1.3; joint stiffness EI / 1 m; slop 0.005 deg"
        asymmetries:
          cg_offset_m: 0.01
          cg_offset_angle_deg: 108
          c_m0: 0.0005
          c_m0_angle_deg: 0
          thrust_misalignment_deg: 0.3
          thrust_misalignment_angle_deg: 90
          nozzle_offset_m: 0
          nozzle_offset_angle_deg: 0
          source: "synthesized (not from flight 4.81). Calibrated to seed section 2.4, for the rigid run lock-in around 40 s and breakout near 43 s: thrust misalignment 0.30 deg at 90 deg, large enough that an offset can hold resonance under thrust (K1^2 >= 4 K2 D_t, docs/physics.md §4) and that the passage from rest is captured (at 0.25 deg no offset of 4-32 mm at any orientation stays in the +-5% band longer than 1.6 s); the c.g. offset of 10 mm at 108 deg, inside the plateau where the capture lasts longest with a clean breakout (9-12 mm at 95-125 deg give the same exit within 0.3 s; from 0.325 deg, offsets above 7 mm drag the spin below p_res instead). The offset sits 18 deg from the worst orientation of the vehicle as flown (89.2-89.8 deg over the run) on purpose: there 10 mm drags the spin below p_res (then the alpha limit) and 8 mm breaks out at 41.6 s. The tolerance's own worst orientation is 161.2 deg, for another member of the trim-plane family: the rigid run from launch enters the +-5% band at 39.5 s and breaks out at 42.2 s, upward to p_ss (passes_through). C_m0 0.0005 (representative)"
        trajectory:
          generate:
            launch_elevation_deg: 87
            rail_length_m: 43
            launch_altitude_m: 0
            end: apogee
            output_interval_s: 0.5
            stages:
              - name: boost
                ignition_s: 0
                thrust_n: 80068
                burn_time_s: 2.5
                specific_impulse_s: 200
                loaded: { mass_kg: 244.94, pitch_inertia_kg_m2: 86.5025, roll_inertia_kg_m2: 4.44446, x_cg_m: 8.7122 }
                burnt_out: { mass_kg: 142.882, pitch_inertia_kg_m2: 50.4598, roll_inertia_kg_m2: 2.5926, x_cg_m: 8.7122 }
                nozzle_x_m: 9.7282
                separation_s: 2.5
              - name: sustainer
                ignition_s: 2.5
                thrust_n: 18237.7
                burn_time_s: 52
                specific_impulse_s: 198
                loaded: { mass_kg: 681.296, pitch_inertia_kg_m2: 2657.24, roll_inertia_kg_m2: 14.6149, x_cg_m: 3.96941 }
                burnt_out: { mass_kg: 194.138, pitch_inertia_kg_m2: 1801, roll_inertia_kg_m2: 5.77535, x_cg_m: 4.56062 }
                nozzle_x_m: 7.6962
          source:
            boost: "about 18,000 lbf for 2.5 s (docs/physics.md §10). Synthesized: booster 540 lb loaded, 315 lb burnt out (Isp 200 s gives the 225 lb of propellant from the 45,000 lbf s impulse), 80 in long aft of the sustainer, four fins; separation at burnout"
            sustainer: "about 4,100 lbf for about 52 s, Isp about 198 s, propellant about 1,074 lb, dry mass about 278 lb (docs/physics.md §10). Ignition at boost burnout: docs/physics.md §10 says a boost of about 2.5 s, then a sustainer"
            payload: "synthesized: 150 lb (the vehicle class), uniform over the first 60 in"
            inertias: "synthesized from component masses (scripts/make_examples.py): payload 150 lb solid 0-60 in; propellant 1,074 lb solid 62-232 in (the tanks behind the payload); tanks and airframe 60 lb shell 60-270 in; engine and tail 170 lb solid 270-303 in (engine, thrust structure, pressurization: the dry mass's split is synthesized, so that the c.g. moves aft as the propellant burns); fins 4 x 12 lb plates; booster solid 303-383 in; all 15 in diameter"
            launch: "synthesized: elevation 87 deg, rail (tower) 43 m, launch at sea level (flight 4.81's range is not given in the spec)"
            nozzle_x_m: "synthesized: at the aft end of each stage (sustainer 303 in, booster 383 in)"
            end, output_interval_s: "choices, not data: to apogee, sampled every 0.5 s"
        options: { aero_model: linear, p_res_form: exact, orientations: 4 }
    aerobee150_finsStiffness:
      summary: "examples/aerobee150.json with a fin structure (synthesized: a solid plate of the example's fin planform with a 0.3 m wide torque box)"
      value:
        vehicle:
          name: Aerobee 150 (flight 4.81 class)
          reference_diameter_m: 0.381
          fins: { count: 4, cant_deg: 0.15, fin1_roll_deg: 0 }
          aero:
            mach: [ 0, 0.3, 0.599, 0.609, 0.8, 0.9, 1.1, 1.2, 1.5, 2, 3, 4, 5, 6 ]
            c_n_alpha_per_rad: [ 30.4569, 31.2219, 32.2505, 18.4972, 18.9076, 19.6443, 21.1176, 21.8542, 24.0642, 22.2308, 18.5638, 14.8969, 13.751, 12.6051 ]
            x_cp_m: [ 6.80861, 6.78166, 6.78015, 4.98034, 4.99046, 4.99696, 5.25089, 5.35827, 5.62433, 5.77142, 5.44525, 5.12091, 4.83087, 4.57355 ]
            c_a: [ 0.45, 0.45, 0.4566, 0.457267, 0.47, 0.55, 0.75, 0.74, 0.62, 0.5, 0.38, 0.32, 0.28, 0.26 ]
            c_mq: [ -2685.24, -2706.31, -2773.81, -425.639, -427.346, -428.45, -478.592, -504.104, -582.42, -637.186, -531.231, -459.87, -412.426, -378.932 ]
            c_lp: [ -56.1521, -56.61, -58.0763, -7.69639, -7.75162, -7.78734, -9.29475, -10.0485, -12.3096, -13.4934, -9.9644, -7.80639, -6.40884, -5.43458 ]
            c_l_delta_per_rad: [ 4.60826, 4.61891, 4.6513, 4.65277, 4.68616, 4.70776, 5.61905, 6.07469, 7.44162, 8.15727, 6.02387, 4.71927, 3.8744, 3.28542 ]
            c_npa: [ 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0 ]
          geometry:
            reference_diameter_m: 0.381
            nose: { shape: ogive, length_m: 1.143 }
            fins:
              - { count: 4, root_chord_m: 0.9906, tip_chord_m: 0.6858, span_m: 0.233451, sweep_m: 0.3048, root_le_x_m: 6.7056 }
          structure:
            blocks:
              - { mass_kg: 34.0194, x_m: 0.381, length_m: 0, pitch_inertia_kg_m2: 1.95474, roll_inertia_kg_m2: 0.617287 }
              - { mass_kg: 34.0194, x_m: 1.143, length_m: 0, pitch_inertia_kg_m2: 1.95474, roll_inertia_kg_m2: 0.617287 }
              - { mass_kg: 26.2619, x_m: 1.92664, length_m: 0, pitch_inertia_kg_m2: 1.509, roll_inertia_kg_m2: 0.476526 }
              - { mass_kg: 23.2167, x_m: 2.6035, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 23.2167, x_m: 3.2385, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 23.2167, x_m: 3.8735, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 23.2167, x_m: 4.5085, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 23.2167, x_m: 5.1435, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 16.8242, x_m: 5.69647, length_m: 0, pitch_inertia_kg_m2: 0.717965, roll_inertia_kg_m2: 0.305277 }
              - { mass_kg: 2.85115, x_m: 6.3754, length_m: 0, pitch_inertia_kg_m2: 0.100058, roll_inertia_kg_m2: 0.0517345 }
              - { mass_kg: 33.3359, x_m: 6.95747, length_m: 0, pitch_inertia_kg_m2: 0.883132, roll_inertia_kg_m2: 0.604885 }
              - { mass_kg: 43.4243, x_m: 7.3025, length_m: 0, pitch_inertia_kg_m2: 0.919263, roll_inertia_kg_m2: 0.78794 }
              - { mass_kg: 23.1596, x_m: 7.5946, length_m: 0, pitch_inertia_kg_m2: 0.289806, roll_inertia_kg_m2: 0.420235 }
            segments:
              - { x_start_m: 0, x_end_m: 0.762, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 0.762, x_end_m: 1.524, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 1.524, x_end_m: 2.286, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 2.286, x_end_m: 2.921, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 2.921, x_end_m: 3.556, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 3.556, x_end_m: 4.191, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 4.191, x_end_m: 4.826, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 4.826, x_end_m: 5.461, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 5.461, x_end_m: 6.096, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 6.096, x_end_m: 6.6548, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 6.6548, x_end_m: 7.112, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 7.112, x_end_m: 7.493, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 7.493, x_end_m: 7.6962, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
            joints:
              - { name: J1, x_m: 0.762, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J2, x_m: 1.524, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J3, x_m: 2.286, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J4, x_m: 2.921, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J5, x_m: 3.556, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J6, x_m: 4.191, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J7, x_m: 4.826, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J8, x_m: 5.461, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J9, x_m: 6.096, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J10, x_m: 6.6548, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J11, x_m: 7.112, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J12, x_m: 7.493, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
          nonlinear:
            c_li:
              angle_deg: [ 0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5, 15, 15.5, 16, 16.5, 17, 17.5, 18, 18.5, 19, 19.5, 20, 20.5, 21, 21.5, 22, 22.5, 23, 23.5, 24, 24.5, 25, 25.5, 26, 26.5, 27, 27.5, 28, 28.5, 29, 29.5, 30 ]
              mach: [ 0, 6 ]
              values:
                - [ 0, 0 ]
                - [ 0.000117187, 0.000117187 ]
                - [ 0.00021875, 0.00021875 ]
                - [ 0.000304687, 0.000304687 ]
                - [ 0.000375, 0.000375 ]
                - [ 0.000429688, 0.000429688 ]
                - [ 0.00046875, 0.00046875 ]
                - [ 0.000492188, 0.000492188 ]
                - [ 0.0005, 0.0005 ]
                - [ 0.000492188, 0.000492188 ]
                - [ 0.00046875, 0.00046875 ]
                - [ 0.000429687, 0.000429687 ]
                - [ 0.000375, 0.000375 ]
                - [ 0.000304688, 0.000304688 ]
                - [ 0.00021875, 0.00021875 ]
                - [ 0.000117188, 0.000117188 ]
                - [ 0, 0 ]
                - [ -0.000132813, -0.000132813 ]
                - [ -0.00028125, -0.00028125 ]
                - [ -0.000445312, -0.000445312 ]
                - [ -0.000625, -0.000625 ]
                - [ -0.000820313, -0.000820313 ]
                - [ -0.00103125, -0.00103125 ]
                - [ -0.00125781, -0.00125781 ]
                - [ -0.0015, -0.0015 ]
                - [ -0.00175781, -0.00175781 ]
                - [ -0.00203125, -0.00203125 ]
                - [ -0.00232031, -0.00232031 ]
                - [ -0.002625, -0.002625 ]
                - [ -0.00294531, -0.00294531 ]
                - [ -0.00328125, -0.00328125 ]
                - [ -0.00363281, -0.00363281 ]
                - [ -0.004, -0.004 ]
                - [ -0.00438281, -0.00438281 ]
                - [ -0.00478125, -0.00478125 ]
                - [ -0.00519531, -0.00519531 ]
                - [ -0.005625, -0.005625 ]
                - [ -0.00607031, -0.00607031 ]
                - [ -0.00653125, -0.00653125 ]
                - [ -0.00700781, -0.00700781 ]
                - [ -0.0075, -0.0075 ]
                - [ -0.00800781, -0.00800781 ]
                - [ -0.00853125, -0.00853125 ]
                - [ -0.00907031, -0.00907031 ]
                - [ -0.009625, -0.009625 ]
                - [ -0.0101953, -0.0101953 ]
                - [ -0.0107812, -0.0107812 ]
                - [ -0.0113828, -0.0113828 ]
                - [ -0.012, -0.012 ]
                - [ -0.0126328, -0.0126328 ]
                - [ -0.0132813, -0.0132813 ]
                - [ -0.0139453, -0.0139453 ]
                - [ -0.014625, -0.014625 ]
                - [ -0.0153203, -0.0153203 ]
                - [ -0.0160313, -0.0160313 ]
                - [ -0.0167578, -0.0167578 ]
                - [ -0.0175, -0.0175 ]
                - [ -0.0182578, -0.0182578 ]
                - [ -0.0190313, -0.0190313 ]
                - [ -0.0198203, -0.0198203 ]
                - [ -0.020625, -0.020625 ]
            c_yi:
              angle_deg: [ 0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5, 15, 15.5, 16, 16.5, 17, 17.5, 18, 18.5, 19, 19.5, 20, 20.5, 21, 21.5, 22, 22.5, 23, 23.5, 24, 24.5, 25, 25.5, 26, 26.5, 27, 27.5, 28, 28.5, 29, 29.5, 30 ]
              mach: [ 0, 6 ]
              values:
                - [ 0, 0 ]
                - [ 0.00000380772, 0.00000380772 ]
                - [ 0.0000152309, 0.0000152309 ]
                - [ 0.0000342695, 0.0000342695 ]
                - [ 0.0000609235, 0.0000609235 ]
                - [ 0.0000951929, 0.0000951929 ]
                - [ 0.000137078, 0.000137078 ]
                - [ 0.000186578, 0.000186578 ]
                - [ 0.000243694, 0.000243694 ]
                - [ 0.000308425, 0.000308425 ]
                - [ 0.000380772, 0.000380772 ]
                - [ 0.000460734, 0.000460734 ]
                - [ 0.000548311, 0.000548311 ]
                - [ 0.000643504, 0.000643504 ]
                - [ 0.000746313, 0.000746313 ]
                - [ 0.000856736, 0.000856736 ]
                - [ 0.000974776, 0.000974776 ]
                - [ 0.00110043, 0.00110043 ]
                - [ 0.0012337, 0.0012337 ]
                - [ 0.00137459, 0.00137459 ]
                - [ 0.00152309, 0.00152309 ]
                - [ 0.0016792, 0.0016792 ]
                - [ 0.00184294, 0.00184294 ]
                - [ 0.00201428, 0.00201428 ]
                - [ 0.00219325, 0.00219325 ]
                - [ 0.00237982, 0.00237982 ]
                - [ 0.00257402, 0.00257402 ]
                - [ 0.00277583, 0.00277583 ]
                - [ 0.00298525, 0.00298525 ]
                - [ 0.00320229, 0.00320229 ]
                - [ 0.00342695, 0.00342695 ]
                - [ 0.00365922, 0.00365922 ]
                - [ 0.0038991, 0.0038991 ]
                - [ 0.0041466, 0.0041466 ]
                - [ 0.00440172, 0.00440172 ]
                - [ 0.00466445, 0.00466445 ]
                - [ 0.0049348, 0.0049348 ]
                - [ 0.00521277, 0.00521277 ]
                - [ 0.00549834, 0.00549834 ]
                - [ 0.00579154, 0.00579154 ]
                - [ 0.00609235, 0.00609235 ]
                - [ 0.00640077, 0.00640077 ]
                - [ 0.00671681, 0.00671681 ]
                - [ 0.00704047, 0.00704047 ]
                - [ 0.00737174, 0.00737174 ]
                - [ 0.00771063, 0.00771063 ]
                - [ 0.00805713, 0.00805713 ]
                - [ 0.00841125, 0.00841125 ]
                - [ 0.00877298, 0.00877298 ]
                - [ 0.00914233, 0.00914233 ]
                - [ 0.00951929, 0.00951929 ]
                - [ 0.00990387, 0.00990387 ]
                - [ 0.0102961, 0.0102961 ]
                - [ 0.0106959, 0.0106959 ]
                - [ 0.0111033, 0.0111033 ]
                - [ 0.0115183, 0.0115183 ]
                - [ 0.011941, 0.011941 ]
                - [ 0.0123713, 0.0123713 ]
                - [ 0.0128092, 0.0128092 ]
                - [ 0.0132547, 0.0132547 ]
                - [ 0.0137078, 0.0137078 ]
            c_nyi:
              angle_deg: [ 0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5, 15, 15.5, 16, 16.5, 17, 17.5, 18, 18.5, 19, 19.5, 20, 20.5, 21, 21.5, 22, 22.5, 23, 23.5, 24, 24.5, 25, 25.5, 26, 26.5, 27, 27.5, 28, 28.5, 29, 29.5, 30 ]
              mach: [ 0, 6 ]
              values:
                - [ -0, -0 ]
                - [ -0.00000761544, -0.00000761544 ]
                - [ -0.0000304617, -0.0000304617 ]
                - [ -0.0000685389, -0.0000685389 ]
                - [ -0.000121847, -0.000121847 ]
                - [ -0.000190386, -0.000190386 ]
                - [ -0.000274156, -0.000274156 ]
                - [ -0.000373156, -0.000373156 ]
                - [ -0.000487388, -0.000487388 ]
                - [ -0.00061685, -0.00061685 ]
                - [ -0.000761544, -0.000761544 ]
                - [ -0.000921468, -0.000921468 ]
                - [ -0.00109662, -0.00109662 ]
                - [ -0.00128701, -0.00128701 ]
                - [ -0.00149263, -0.00149263 ]
                - [ -0.00171347, -0.00171347 ]
                - [ -0.00194955, -0.00194955 ]
                - [ -0.00220086, -0.00220086 ]
                - [ -0.0024674, -0.0024674 ]
                - [ -0.00274917, -0.00274917 ]
                - [ -0.00304617, -0.00304617 ]
                - [ -0.00335841, -0.00335841 ]
                - [ -0.00368587, -0.00368587 ]
                - [ -0.00402857, -0.00402857 ]
                - [ -0.00438649, -0.00438649 ]
                - [ -0.00475965, -0.00475965 ]
                - [ -0.00514803, -0.00514803 ]
                - [ -0.00555165, -0.00555165 ]
                - [ -0.0059705, -0.0059705 ]
                - [ -0.00640458, -0.00640458 ]
                - [ -0.00685389, -0.00685389 ]
                - [ -0.00731843, -0.00731843 ]
                - [ -0.00779821, -0.00779821 ]
                - [ -0.00829321, -0.00829321 ]
                - [ -0.00880344, -0.00880344 ]
                - [ -0.00932891, -0.00932891 ]
                - [ -0.0098696, -0.0098696 ]
                - [ -0.0104255, -0.0104255 ]
                - [ -0.0109967, -0.0109967 ]
                - [ -0.0115831, -0.0115831 ]
                - [ -0.0121847, -0.0121847 ]
                - [ -0.0128015, -0.0128015 ]
                - [ -0.0134336, -0.0134336 ]
                - [ -0.0140809, -0.0140809 ]
                - [ -0.0147435, -0.0147435 ]
                - [ -0.0154213, -0.0154213 ]
                - [ -0.0161143, -0.0161143 ]
                - [ -0.0168225, -0.0168225 ]
                - [ -0.017546, -0.017546 ]
                - [ -0.0182847, -0.0182847 ]
                - [ -0.0190386, -0.0190386 ]
                - [ -0.0198077, -0.0198077 ]
                - [ -0.0205921, -0.0205921 ]
                - [ -0.0213918, -0.0213918 ]
                - [ -0.0222066, -0.0222066 ]
                - [ -0.0230367, -0.0230367 ]
                - [ -0.023882, -0.023882 ]
                - [ -0.0247425, -0.0247425 ]
                - [ -0.0256183, -0.0256183 ]
                - [ -0.0265093, -0.0265093 ]
                - [ -0.0274156, -0.0274156 ]
          source:
            reference_diameter_m: "15 in: docs/physics.md §10 (Aerobee 150/150A, secondary sources, representative)"
            length: about 303 in (docs/physics.md §10); the sustainer and payload, the booster adds a synthesized 80 in aft
            fins: "four fins (150A, docs/physics.md §10); cant 0.15 deg: seed, flight 4.81 (docs/physics.md §10); fin 1 on +y (convention)"
            geometry: "fin root 39 in and tip 27 in: docs/physics.md §10 (150A). Calibrated to seed section 2.4: resonance near 58,000 ft, the fin span 9.19 in (the 150A's is about 16 in; flight 4.81 flew an Aerobee 150), solved by scripts/make_examples.py so that |p_ss|/p_res reaches 1 at 58,000 ft (57999 ft at 38.15 s). Synthesized: leading-edge sweep 12 in (unswept trailing edge), root leading edge at 264 in (trailing edge at the tail, 303 in), tangent-ogive nose of 45 in (3 calibres)"
            aero.c_n_alpha_per_rad: "measured C_Na (docs/physics.md §10): 0.30-0.33 /deg subsonic (0.30 assigned to M 0 and 0.33 to M 0.8: synthesized assignment), 0.42 at M 1.5, 0.26 at M 4, 0.22 at M 6; linear in Mach between, converted to per rad. Up to M 0.599 (the boost, flown with the booster attached) the booster fins' Barrowman C_Na is added"
            aero.x_cp_m: "synthesized: Barrowman estimate of `geometry` (rollres aero/estimate). Up to the separation Mach, the boost configuration: the sustainer's measured C_Na at its Barrowman x_cp and the booster's four uncanted fins (synthesized: root 36 in, tip 18 in, span 18 in, sweep 18 in, root leading edge at 347 in) at theirs"
            aero.c_l_delta_per_rad, aero.c_lp: "synthesized: strip theory on `geometry` (rollres aero/estimate, core/barrowman.hpp); C_lp of the boost rows includes the booster fins (uncanted, so C_ld does not)"
            aero.c_mq: "synthesized: quasi-steady Barrowman component sum (rollres aero/estimate) about the c.g. at 40 s, x_cg = 4.220 m (boost rows: with the booster fins)"
            aero.c_a: "synthesized: representative slender finned rocket values, not measured for this vehicle"
            aero.c_npa: not estimated (0)
            nonlinear: "synthesized induced roll in the seed's form (docs/physics.md §2): C_lI(alpha_T) sin(4 phi_a) = 0.002 (a/a*)(1 - a/a*) sin(4 phi_a), changing sign at alpha* = 8 deg (peak 0.0005 at 4 deg: the seed scaled flight 4.81's induced roll data by 1/10), an induced side force C_YI = 0.05 a^2 sin(4 phi_a) and yaw moment C_nI = -0.1 a^2 sin(4 phi_a) (a in rad); tabulated every 0.5 deg to 30 deg; no Mach dependence; principal C_N, C_m linear (aero)"
            mass, propulsion: filled by the service from trajectory.generate.stages
            structure: "12 joints (seed, flight 4.81, docs/physics.md §10). Synthesized: joint stations 30, 60, 90, 115, 140, 165, 190, 215, 240, 262, 280, 295 in; one point mass block per bay holding the bay's share of the component masses at 40 s (sustainer 72% burnt; fins lumped over 264-303 in); airframe EI = E pi R^3 t with E = 70 GPa and a 0.05 in wall, GJ = EI/1.3; joint stiffness EI / 1 m; slop 0.005 deg"
          fin_structure:
            source: "synthesized for this example, not Aerobee data: the planform of vehicle.geometry.fins, 12 mm thick, a 0.3 m wide solid torque box"
            root_chord_m: 0.9906
            tip_chord_m: 0.6858
            span_m: 0.4064
            sweep_m: 0.3048
            root_thickness_m: 0.012
            elastic_axis_chord_fraction: 0.4
            shear_modulus_pa: 26000000000
            torque_box: { root_width_m: 0.3, tip_width_m: 0.3, root_depth_m: 0.012, tip_depth_m: 0.012, gj_root_n_m2: 4000, ei_root_n_m2: 12000 }
        asymmetries:
          cg_offset_m: 0.01
          cg_offset_angle_deg: 108
          c_m0: 0.0005
          c_m0_angle_deg: 0
          thrust_misalignment_deg: 0.3
          thrust_misalignment_angle_deg: 90
          nozzle_offset_m: 0
          nozzle_offset_angle_deg: 0
          source: "synthesized (not from flight 4.81). Calibrated to seed section 2.4, for the rigid run lock-in around 40 s and breakout near 43 s: thrust misalignment 0.30 deg at 90 deg, large enough that an offset can hold resonance under thrust (K1^2 >= 4 K2 D_t, docs/physics.md §4) and that the passage from rest is captured (at 0.25 deg no offset of 4-32 mm at any orientation stays in the +-5% band longer than 1.6 s); the c.g. offset of 10 mm at 108 deg, inside the plateau where the capture lasts longest with a clean breakout (9-12 mm at 95-125 deg give the same exit within 0.3 s; from 0.325 deg, offsets above 7 mm drag the spin below p_res instead). The offset sits 18 deg from the worst orientation of the vehicle as flown (89.2-89.8 deg over the run) on purpose: there 10 mm drags the spin below p_res (then the alpha limit) and 8 mm breaks out at 41.6 s. The tolerance's own worst orientation is 161.2 deg, for another member of the trim-plane family: the rigid run from launch enters the +-5% band at 39.5 s and breaks out at 42.2 s, upward to p_ss (passes_through). C_m0 0.0005 (representative)"
        trajectory:
          generate:
            launch_elevation_deg: 87
            rail_length_m: 43
            launch_altitude_m: 0
            end: apogee
            output_interval_s: 0.5
            stages:
              - name: boost
                ignition_s: 0
                thrust_n: 80068
                burn_time_s: 2.5
                specific_impulse_s: 200
                loaded: { mass_kg: 244.94, pitch_inertia_kg_m2: 86.5025, roll_inertia_kg_m2: 4.44446, x_cg_m: 8.7122 }
                burnt_out: { mass_kg: 142.882, pitch_inertia_kg_m2: 50.4598, roll_inertia_kg_m2: 2.5926, x_cg_m: 8.7122 }
                nozzle_x_m: 9.7282
                separation_s: 2.5
              - name: sustainer
                ignition_s: 2.5
                thrust_n: 18237.7
                burn_time_s: 52
                specific_impulse_s: 198
                loaded: { mass_kg: 681.296, pitch_inertia_kg_m2: 2657.24, roll_inertia_kg_m2: 14.6149, x_cg_m: 3.96941 }
                burnt_out: { mass_kg: 194.138, pitch_inertia_kg_m2: 1801, roll_inertia_kg_m2: 5.77535, x_cg_m: 4.56062 }
                nozzle_x_m: 7.6962
          source:
            boost: "about 18,000 lbf for 2.5 s (docs/physics.md §10). Synthesized: booster 540 lb loaded, 315 lb burnt out (Isp 200 s gives the 225 lb of propellant from the 45,000 lbf s impulse), 80 in long aft of the sustainer, four fins; separation at burnout"
            sustainer: "about 4,100 lbf for about 52 s, Isp about 198 s, propellant about 1,074 lb, dry mass about 278 lb (docs/physics.md §10). Ignition at boost burnout: docs/physics.md §10 says a boost of about 2.5 s, then a sustainer"
            payload: "synthesized: 150 lb (the vehicle class), uniform over the first 60 in"
            inertias: "synthesized from component masses (scripts/make_examples.py): payload 150 lb solid 0-60 in; propellant 1,074 lb solid 62-232 in (the tanks behind the payload); tanks and airframe 60 lb shell 60-270 in; engine and tail 170 lb solid 270-303 in (engine, thrust structure, pressurization: the dry mass's split is synthesized, so that the c.g. moves aft as the propellant burns); fins 4 x 12 lb plates; booster solid 303-383 in; all 15 in diameter"
            launch: "synthesized: elevation 87 deg, rail (tower) 43 m, launch at sea level (flight 4.81's range is not given in the spec)"
            nozzle_x_m: "synthesized: at the aft end of each stage (sustainer 303 in, booster 383 in)"
            end, output_interval_s: "choices, not data: to apogee, sampled every 0.5 s"
        options: { aero_model: auto, p_res_form: exact }
    aerobee150_checks:
      summary: "examples/aerobee150.json with design criteria: the peak alpha_T, no lock-in, and a c.g. tolerance margin"
      value:
        vehicle:
          name: Aerobee 150 (flight 4.81 class)
          reference_diameter_m: 0.381
          fins: { count: 4, cant_deg: 0.15, fin1_roll_deg: 0 }
          aero:
            mach: [ 0, 0.3, 0.599, 0.609, 0.8, 0.9, 1.1, 1.2, 1.5, 2, 3, 4, 5, 6 ]
            c_n_alpha_per_rad: [ 30.4569, 31.2219, 32.2505, 18.4972, 18.9076, 19.6443, 21.1176, 21.8542, 24.0642, 22.2308, 18.5638, 14.8969, 13.751, 12.6051 ]
            x_cp_m: [ 6.80861, 6.78166, 6.78015, 4.98034, 4.99046, 4.99696, 5.25089, 5.35827, 5.62433, 5.77142, 5.44525, 5.12091, 4.83087, 4.57355 ]
            c_a: [ 0.45, 0.45, 0.4566, 0.457267, 0.47, 0.55, 0.75, 0.74, 0.62, 0.5, 0.38, 0.32, 0.28, 0.26 ]
            c_mq: [ -2685.24, -2706.31, -2773.81, -425.639, -427.346, -428.45, -478.592, -504.104, -582.42, -637.186, -531.231, -459.87, -412.426, -378.932 ]
            c_lp: [ -56.1521, -56.61, -58.0763, -7.69639, -7.75162, -7.78734, -9.29475, -10.0485, -12.3096, -13.4934, -9.9644, -7.80639, -6.40884, -5.43458 ]
            c_l_delta_per_rad: [ 4.60826, 4.61891, 4.6513, 4.65277, 4.68616, 4.70776, 5.61905, 6.07469, 7.44162, 8.15727, 6.02387, 4.71927, 3.8744, 3.28542 ]
            c_npa: [ 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0 ]
          geometry:
            reference_diameter_m: 0.381
            nose: { shape: ogive, length_m: 1.143 }
            fins:
              - { count: 4, root_chord_m: 0.9906, tip_chord_m: 0.6858, span_m: 0.233451, sweep_m: 0.3048, root_le_x_m: 6.7056 }
          structure:
            blocks:
              - { mass_kg: 34.0194, x_m: 0.381, length_m: 0, pitch_inertia_kg_m2: 1.95474, roll_inertia_kg_m2: 0.617287 }
              - { mass_kg: 34.0194, x_m: 1.143, length_m: 0, pitch_inertia_kg_m2: 1.95474, roll_inertia_kg_m2: 0.617287 }
              - { mass_kg: 26.2619, x_m: 1.92664, length_m: 0, pitch_inertia_kg_m2: 1.509, roll_inertia_kg_m2: 0.476526 }
              - { mass_kg: 23.2167, x_m: 2.6035, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 23.2167, x_m: 3.2385, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 23.2167, x_m: 3.8735, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 23.2167, x_m: 4.5085, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 23.2167, x_m: 5.1435, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 16.8242, x_m: 5.69647, length_m: 0, pitch_inertia_kg_m2: 0.717965, roll_inertia_kg_m2: 0.305277 }
              - { mass_kg: 2.85115, x_m: 6.3754, length_m: 0, pitch_inertia_kg_m2: 0.100058, roll_inertia_kg_m2: 0.0517345 }
              - { mass_kg: 33.3359, x_m: 6.95747, length_m: 0, pitch_inertia_kg_m2: 0.883132, roll_inertia_kg_m2: 0.604885 }
              - { mass_kg: 43.4243, x_m: 7.3025, length_m: 0, pitch_inertia_kg_m2: 0.919263, roll_inertia_kg_m2: 0.78794 }
              - { mass_kg: 23.1596, x_m: 7.5946, length_m: 0, pitch_inertia_kg_m2: 0.289806, roll_inertia_kg_m2: 0.420235 }
            segments:
              - { x_start_m: 0, x_end_m: 0.762, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 0.762, x_end_m: 1.524, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 1.524, x_end_m: 2.286, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 2.286, x_end_m: 2.921, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 2.921, x_end_m: 3.556, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 3.556, x_end_m: 4.191, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 4.191, x_end_m: 4.826, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 4.826, x_end_m: 5.461, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 5.461, x_end_m: 6.096, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 6.096, x_end_m: 6.6548, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 6.6548, x_end_m: 7.112, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 7.112, x_end_m: 7.493, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 7.493, x_end_m: 7.6962, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
            joints:
              - { name: J1, x_m: 0.762, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J2, x_m: 1.524, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J3, x_m: 2.286, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J4, x_m: 2.921, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J5, x_m: 3.556, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J6, x_m: 4.191, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J7, x_m: 4.826, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J8, x_m: 5.461, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J9, x_m: 6.096, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J10, x_m: 6.6548, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J11, x_m: 7.112, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J12, x_m: 7.493, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
          nonlinear:
            c_li:
              angle_deg: [ 0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5, 15, 15.5, 16, 16.5, 17, 17.5, 18, 18.5, 19, 19.5, 20, 20.5, 21, 21.5, 22, 22.5, 23, 23.5, 24, 24.5, 25, 25.5, 26, 26.5, 27, 27.5, 28, 28.5, 29, 29.5, 30 ]
              mach: [ 0, 6 ]
              values:
                - [ 0, 0 ]
                - [ 0.000117187, 0.000117187 ]
                - [ 0.00021875, 0.00021875 ]
                - [ 0.000304687, 0.000304687 ]
                - [ 0.000375, 0.000375 ]
                - [ 0.000429688, 0.000429688 ]
                - [ 0.00046875, 0.00046875 ]
                - [ 0.000492188, 0.000492188 ]
                - [ 0.0005, 0.0005 ]
                - [ 0.000492188, 0.000492188 ]
                - [ 0.00046875, 0.00046875 ]
                - [ 0.000429687, 0.000429687 ]
                - [ 0.000375, 0.000375 ]
                - [ 0.000304688, 0.000304688 ]
                - [ 0.00021875, 0.00021875 ]
                - [ 0.000117188, 0.000117188 ]
                - [ 0, 0 ]
                - [ -0.000132813, -0.000132813 ]
                - [ -0.00028125, -0.00028125 ]
                - [ -0.000445312, -0.000445312 ]
                - [ -0.000625, -0.000625 ]
                - [ -0.000820313, -0.000820313 ]
                - [ -0.00103125, -0.00103125 ]
                - [ -0.00125781, -0.00125781 ]
                - [ -0.0015, -0.0015 ]
                - [ -0.00175781, -0.00175781 ]
                - [ -0.00203125, -0.00203125 ]
                - [ -0.00232031, -0.00232031 ]
                - [ -0.002625, -0.002625 ]
                - [ -0.00294531, -0.00294531 ]
                - [ -0.00328125, -0.00328125 ]
                - [ -0.00363281, -0.00363281 ]
                - [ -0.004, -0.004 ]
                - [ -0.00438281, -0.00438281 ]
                - [ -0.00478125, -0.00478125 ]
                - [ -0.00519531, -0.00519531 ]
                - [ -0.005625, -0.005625 ]
                - [ -0.00607031, -0.00607031 ]
                - [ -0.00653125, -0.00653125 ]
                - [ -0.00700781, -0.00700781 ]
                - [ -0.0075, -0.0075 ]
                - [ -0.00800781, -0.00800781 ]
                - [ -0.00853125, -0.00853125 ]
                - [ -0.00907031, -0.00907031 ]
                - [ -0.009625, -0.009625 ]
                - [ -0.0101953, -0.0101953 ]
                - [ -0.0107812, -0.0107812 ]
                - [ -0.0113828, -0.0113828 ]
                - [ -0.012, -0.012 ]
                - [ -0.0126328, -0.0126328 ]
                - [ -0.0132813, -0.0132813 ]
                - [ -0.0139453, -0.0139453 ]
                - [ -0.014625, -0.014625 ]
                - [ -0.0153203, -0.0153203 ]
                - [ -0.0160313, -0.0160313 ]
                - [ -0.0167578, -0.0167578 ]
                - [ -0.0175, -0.0175 ]
                - [ -0.0182578, -0.0182578 ]
                - [ -0.0190313, -0.0190313 ]
                - [ -0.0198203, -0.0198203 ]
                - [ -0.020625, -0.020625 ]
            c_yi:
              angle_deg: [ 0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5, 15, 15.5, 16, 16.5, 17, 17.5, 18, 18.5, 19, 19.5, 20, 20.5, 21, 21.5, 22, 22.5, 23, 23.5, 24, 24.5, 25, 25.5, 26, 26.5, 27, 27.5, 28, 28.5, 29, 29.5, 30 ]
              mach: [ 0, 6 ]
              values:
                - [ 0, 0 ]
                - [ 0.00000380772, 0.00000380772 ]
                - [ 0.0000152309, 0.0000152309 ]
                - [ 0.0000342695, 0.0000342695 ]
                - [ 0.0000609235, 0.0000609235 ]
                - [ 0.0000951929, 0.0000951929 ]
                - [ 0.000137078, 0.000137078 ]
                - [ 0.000186578, 0.000186578 ]
                - [ 0.000243694, 0.000243694 ]
                - [ 0.000308425, 0.000308425 ]
                - [ 0.000380772, 0.000380772 ]
                - [ 0.000460734, 0.000460734 ]
                - [ 0.000548311, 0.000548311 ]
                - [ 0.000643504, 0.000643504 ]
                - [ 0.000746313, 0.000746313 ]
                - [ 0.000856736, 0.000856736 ]
                - [ 0.000974776, 0.000974776 ]
                - [ 0.00110043, 0.00110043 ]
                - [ 0.0012337, 0.0012337 ]
                - [ 0.00137459, 0.00137459 ]
                - [ 0.00152309, 0.00152309 ]
                - [ 0.0016792, 0.0016792 ]
                - [ 0.00184294, 0.00184294 ]
                - [ 0.00201428, 0.00201428 ]
                - [ 0.00219325, 0.00219325 ]
                - [ 0.00237982, 0.00237982 ]
                - [ 0.00257402, 0.00257402 ]
                - [ 0.00277583, 0.00277583 ]
                - [ 0.00298525, 0.00298525 ]
                - [ 0.00320229, 0.00320229 ]
                - [ 0.00342695, 0.00342695 ]
                - [ 0.00365922, 0.00365922 ]
                - [ 0.0038991, 0.0038991 ]
                - [ 0.0041466, 0.0041466 ]
                - [ 0.00440172, 0.00440172 ]
                - [ 0.00466445, 0.00466445 ]
                - [ 0.0049348, 0.0049348 ]
                - [ 0.00521277, 0.00521277 ]
                - [ 0.00549834, 0.00549834 ]
                - [ 0.00579154, 0.00579154 ]
                - [ 0.00609235, 0.00609235 ]
                - [ 0.00640077, 0.00640077 ]
                - [ 0.00671681, 0.00671681 ]
                - [ 0.00704047, 0.00704047 ]
                - [ 0.00737174, 0.00737174 ]
                - [ 0.00771063, 0.00771063 ]
                - [ 0.00805713, 0.00805713 ]
                - [ 0.00841125, 0.00841125 ]
                - [ 0.00877298, 0.00877298 ]
                - [ 0.00914233, 0.00914233 ]
                - [ 0.00951929, 0.00951929 ]
                - [ 0.00990387, 0.00990387 ]
                - [ 0.0102961, 0.0102961 ]
                - [ 0.0106959, 0.0106959 ]
                - [ 0.0111033, 0.0111033 ]
                - [ 0.0115183, 0.0115183 ]
                - [ 0.011941, 0.011941 ]
                - [ 0.0123713, 0.0123713 ]
                - [ 0.0128092, 0.0128092 ]
                - [ 0.0132547, 0.0132547 ]
                - [ 0.0137078, 0.0137078 ]
            c_nyi:
              angle_deg: [ 0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5, 15, 15.5, 16, 16.5, 17, 17.5, 18, 18.5, 19, 19.5, 20, 20.5, 21, 21.5, 22, 22.5, 23, 23.5, 24, 24.5, 25, 25.5, 26, 26.5, 27, 27.5, 28, 28.5, 29, 29.5, 30 ]
              mach: [ 0, 6 ]
              values:
                - [ -0, -0 ]
                - [ -0.00000761544, -0.00000761544 ]
                - [ -0.0000304617, -0.0000304617 ]
                - [ -0.0000685389, -0.0000685389 ]
                - [ -0.000121847, -0.000121847 ]
                - [ -0.000190386, -0.000190386 ]
                - [ -0.000274156, -0.000274156 ]
                - [ -0.000373156, -0.000373156 ]
                - [ -0.000487388, -0.000487388 ]
                - [ -0.00061685, -0.00061685 ]
                - [ -0.000761544, -0.000761544 ]
                - [ -0.000921468, -0.000921468 ]
                - [ -0.00109662, -0.00109662 ]
                - [ -0.00128701, -0.00128701 ]
                - [ -0.00149263, -0.00149263 ]
                - [ -0.00171347, -0.00171347 ]
                - [ -0.00194955, -0.00194955 ]
                - [ -0.00220086, -0.00220086 ]
                - [ -0.0024674, -0.0024674 ]
                - [ -0.00274917, -0.00274917 ]
                - [ -0.00304617, -0.00304617 ]
                - [ -0.00335841, -0.00335841 ]
                - [ -0.00368587, -0.00368587 ]
                - [ -0.00402857, -0.00402857 ]
                - [ -0.00438649, -0.00438649 ]
                - [ -0.00475965, -0.00475965 ]
                - [ -0.00514803, -0.00514803 ]
                - [ -0.00555165, -0.00555165 ]
                - [ -0.0059705, -0.0059705 ]
                - [ -0.00640458, -0.00640458 ]
                - [ -0.00685389, -0.00685389 ]
                - [ -0.00731843, -0.00731843 ]
                - [ -0.00779821, -0.00779821 ]
                - [ -0.00829321, -0.00829321 ]
                - [ -0.00880344, -0.00880344 ]
                - [ -0.00932891, -0.00932891 ]
                - [ -0.0098696, -0.0098696 ]
                - [ -0.0104255, -0.0104255 ]
                - [ -0.0109967, -0.0109967 ]
                - [ -0.0115831, -0.0115831 ]
                - [ -0.0121847, -0.0121847 ]
                - [ -0.0128015, -0.0128015 ]
                - [ -0.0134336, -0.0134336 ]
                - [ -0.0140809, -0.0140809 ]
                - [ -0.0147435, -0.0147435 ]
                - [ -0.0154213, -0.0154213 ]
                - [ -0.0161143, -0.0161143 ]
                - [ -0.0168225, -0.0168225 ]
                - [ -0.017546, -0.017546 ]
                - [ -0.0182847, -0.0182847 ]
                - [ -0.0190386, -0.0190386 ]
                - [ -0.0198077, -0.0198077 ]
                - [ -0.0205921, -0.0205921 ]
                - [ -0.0213918, -0.0213918 ]
                - [ -0.0222066, -0.0222066 ]
                - [ -0.0230367, -0.0230367 ]
                - [ -0.023882, -0.023882 ]
                - [ -0.0247425, -0.0247425 ]
                - [ -0.0256183, -0.0256183 ]
                - [ -0.0265093, -0.0265093 ]
                - [ -0.0274156, -0.0274156 ]
          source:
            reference_diameter_m: "15 in: docs/physics.md §10 (Aerobee 150/150A, secondary sources, representative)"
            length: about 303 in (docs/physics.md §10); the sustainer and payload, the booster adds a synthesized 80 in aft
            fins: "four fins (150A, docs/physics.md §10); cant 0.15 deg: seed, flight 4.81 (docs/physics.md §10); fin 1 on +y (convention)"
            geometry: "fin root 39 in and tip 27 in: docs/physics.md §10 (150A). Calibrated to seed section 2.4: resonance near 58,000 ft, the fin span 9.19 in (the 150A's is about 16 in; flight 4.81 flew an Aerobee 150), solved by scripts/make_examples.py so that |p_ss|/p_res reaches 1 at 58,000 ft (57999 ft at 38.15 s). Synthesized: leading-edge sweep 12 in (unswept trailing edge), root leading edge at 264 in (trailing edge at the tail, 303 in), tangent-ogive nose of 45 in (3 calibres)"
            aero.c_n_alpha_per_rad: "measured C_Na (docs/physics.md §10): 0.30-0.33 /deg subsonic (0.30 assigned to M 0 and 0.33 to M 0.8: synthesized assignment), 0.42 at M 1.5, 0.26 at M 4, 0.22 at M 6; linear in Mach between, converted to per rad. Up to M 0.599 (the boost, flown with the booster attached) the booster fins' Barrowman C_Na is added"
            aero.x_cp_m: "synthesized: Barrowman estimate of `geometry` (rollres aero/estimate). Up to the separation Mach, the boost configuration: the sustainer's measured C_Na at its Barrowman x_cp and the booster's four uncanted fins (synthesized: root 36 in, tip 18 in, span 18 in, sweep 18 in, root leading edge at 347 in) at theirs"
            aero.c_l_delta_per_rad, aero.c_lp: "synthesized: strip theory on `geometry` (rollres aero/estimate, core/barrowman.hpp); C_lp of the boost rows includes the booster fins (uncanted, so C_ld does not)"
            aero.c_mq: "synthesized: quasi-steady Barrowman component sum (rollres aero/estimate) about the c.g. at 40 s, x_cg = 4.220 m (boost rows: with the booster fins)"
            aero.c_a: "synthesized: representative slender finned rocket values, not measured for this vehicle"
            aero.c_npa: not estimated (0)
            nonlinear: "synthesized induced roll in the seed's form (docs/physics.md §2): C_lI(alpha_T) sin(4 phi_a) = 0.002 (a/a*)(1 - a/a*) sin(4 phi_a), changing sign at alpha* = 8 deg (peak 0.0005 at 4 deg: the seed scaled flight 4.81's induced roll data by 1/10), an induced side force C_YI = 0.05 a^2 sin(4 phi_a) and yaw moment C_nI = -0.1 a^2 sin(4 phi_a) (a in rad); tabulated every 0.5 deg to 30 deg; no Mach dependence; principal C_N, C_m linear (aero)"
            mass, propulsion: filled by the service from trajectory.generate.stages
            structure: "12 joints (seed, flight 4.81, docs/physics.md §10). Synthesized: joint stations 30, 60, 90, 115, 140, 165, 190, 215, 240, 262, 280, 295 in; one point mass block per bay holding the bay's share of the component masses at 40 s (sustainer 72% burnt; fins lumped over 264-303 in); airframe EI = E pi R^3 t with E = 70 GPa and a 0.05 in wall, GJ = EI/1.3; joint stiffness EI / 1 m; slop 0.005 deg"
        asymmetries:
          cg_offset_m: 0.01
          cg_offset_angle_deg: 108
          c_m0: 0.0005
          c_m0_angle_deg: 0
          thrust_misalignment_deg: 0.3
          thrust_misalignment_angle_deg: 90
          nozzle_offset_m: 0
          nozzle_offset_angle_deg: 0
          source: "synthesized (not from flight 4.81). Calibrated to seed section 2.4, for the rigid run lock-in around 40 s and breakout near 43 s: thrust misalignment 0.30 deg at 90 deg, large enough that an offset can hold resonance under thrust (K1^2 >= 4 K2 D_t, docs/physics.md §4) and that the passage from rest is captured (at 0.25 deg no offset of 4-32 mm at any orientation stays in the +-5% band longer than 1.6 s); the c.g. offset of 10 mm at 108 deg, inside the plateau where the capture lasts longest with a clean breakout (9-12 mm at 95-125 deg give the same exit within 0.3 s; from 0.325 deg, offsets above 7 mm drag the spin below p_res instead). The offset sits 18 deg from the worst orientation of the vehicle as flown (89.2-89.8 deg over the run) on purpose: there 10 mm drags the spin below p_res (then the alpha limit) and 8 mm breaks out at 41.6 s. The tolerance's own worst orientation is 161.2 deg, for another member of the trim-plane family: the rigid run from launch enters the +-5% band at 39.5 s and breaks out at 42.2 s, upward to p_ss (passes_through). C_m0 0.0005 (representative)"
        trajectory:
          generate:
            launch_elevation_deg: 87
            rail_length_m: 43
            launch_altitude_m: 0
            end: apogee
            output_interval_s: 0.5
            stages:
              - name: boost
                ignition_s: 0
                thrust_n: 80068
                burn_time_s: 2.5
                specific_impulse_s: 200
                loaded: { mass_kg: 244.94, pitch_inertia_kg_m2: 86.5025, roll_inertia_kg_m2: 4.44446, x_cg_m: 8.7122 }
                burnt_out: { mass_kg: 142.882, pitch_inertia_kg_m2: 50.4598, roll_inertia_kg_m2: 2.5926, x_cg_m: 8.7122 }
                nozzle_x_m: 9.7282
                separation_s: 2.5
              - name: sustainer
                ignition_s: 2.5
                thrust_n: 18237.7
                burn_time_s: 52
                specific_impulse_s: 198
                loaded: { mass_kg: 681.296, pitch_inertia_kg_m2: 2657.24, roll_inertia_kg_m2: 14.6149, x_cg_m: 3.96941 }
                burnt_out: { mass_kg: 194.138, pitch_inertia_kg_m2: 1801, roll_inertia_kg_m2: 5.77535, x_cg_m: 4.56062 }
                nozzle_x_m: 7.6962
          source:
            boost: "about 18,000 lbf for 2.5 s (docs/physics.md §10). Synthesized: booster 540 lb loaded, 315 lb burnt out (Isp 200 s gives the 225 lb of propellant from the 45,000 lbf s impulse), 80 in long aft of the sustainer, four fins; separation at burnout"
            sustainer: "about 4,100 lbf for about 52 s, Isp about 198 s, propellant about 1,074 lb, dry mass about 278 lb (docs/physics.md §10). Ignition at boost burnout: docs/physics.md §10 says a boost of about 2.5 s, then a sustainer"
            payload: "synthesized: 150 lb (the vehicle class), uniform over the first 60 in"
            inertias: "synthesized from component masses (scripts/make_examples.py): payload 150 lb solid 0-60 in; propellant 1,074 lb solid 62-232 in (the tanks behind the payload); tanks and airframe 60 lb shell 60-270 in; engine and tail 170 lb solid 270-303 in (engine, thrust structure, pressurization: the dry mass's split is synthesized, so that the c.g. moves aft as the propellant burns); fins 4 x 12 lb plates; booster solid 303-383 in; all 15 in diameter"
            launch: "synthesized: elevation 87 deg, rail (tower) 43 m, launch at sea level (flight 4.81's range is not given in the spec)"
            nozzle_x_m: "synthesized: at the aft end of each stage (sustainer 303 in, booster 383 in)"
            end, output_interval_s: "choices, not data: to apogee, sampled every 0.5 s"
        options: { aero_model: auto, p_res_form: exact }
        criteria:
          - { kind: max_alpha_t, max_alpha_t_deg: 5 }
          - { kind: no_lock_in }
          - { kind: cg_tolerance_margin, expected_cg_offset_m: 0.0005, min_margin_factor: 2 }
    aerobee150_envelope:
      summary: examples/aerobee150.json with the payload mass at the nose cone's block at which lock-in begins
      value:
        vehicle:
          name: Aerobee 150 (flight 4.81 class)
          reference_diameter_m: 0.381
          fins: { count: 4, cant_deg: 0.15, fin1_roll_deg: 0 }
          aero:
            mach: [ 0, 0.3, 0.599, 0.609, 0.8, 0.9, 1.1, 1.2, 1.5, 2, 3, 4, 5, 6 ]
            c_n_alpha_per_rad: [ 30.4569, 31.2219, 32.2505, 18.4972, 18.9076, 19.6443, 21.1176, 21.8542, 24.0642, 22.2308, 18.5638, 14.8969, 13.751, 12.6051 ]
            x_cp_m: [ 6.80861, 6.78166, 6.78015, 4.98034, 4.99046, 4.99696, 5.25089, 5.35827, 5.62433, 5.77142, 5.44525, 5.12091, 4.83087, 4.57355 ]
            c_a: [ 0.45, 0.45, 0.4566, 0.457267, 0.47, 0.55, 0.75, 0.74, 0.62, 0.5, 0.38, 0.32, 0.28, 0.26 ]
            c_mq: [ -2685.24, -2706.31, -2773.81, -425.639, -427.346, -428.45, -478.592, -504.104, -582.42, -637.186, -531.231, -459.87, -412.426, -378.932 ]
            c_lp: [ -56.1521, -56.61, -58.0763, -7.69639, -7.75162, -7.78734, -9.29475, -10.0485, -12.3096, -13.4934, -9.9644, -7.80639, -6.40884, -5.43458 ]
            c_l_delta_per_rad: [ 4.60826, 4.61891, 4.6513, 4.65277, 4.68616, 4.70776, 5.61905, 6.07469, 7.44162, 8.15727, 6.02387, 4.71927, 3.8744, 3.28542 ]
            c_npa: [ 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0 ]
          geometry:
            reference_diameter_m: 0.381
            nose: { shape: ogive, length_m: 1.143 }
            fins:
              - { count: 4, root_chord_m: 0.9906, tip_chord_m: 0.6858, span_m: 0.233451, sweep_m: 0.3048, root_le_x_m: 6.7056 }
          structure:
            blocks:
              - { mass_kg: 34.0194, x_m: 0.381, length_m: 0, pitch_inertia_kg_m2: 1.95474, roll_inertia_kg_m2: 0.617287 }
              - { mass_kg: 34.0194, x_m: 1.143, length_m: 0, pitch_inertia_kg_m2: 1.95474, roll_inertia_kg_m2: 0.617287 }
              - { mass_kg: 26.2619, x_m: 1.92664, length_m: 0, pitch_inertia_kg_m2: 1.509, roll_inertia_kg_m2: 0.476526 }
              - { mass_kg: 23.2167, x_m: 2.6035, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 23.2167, x_m: 3.2385, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 23.2167, x_m: 3.8735, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 23.2167, x_m: 4.5085, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 23.2167, x_m: 5.1435, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 16.8242, x_m: 5.69647, length_m: 0, pitch_inertia_kg_m2: 0.717965, roll_inertia_kg_m2: 0.305277 }
              - { mass_kg: 2.85115, x_m: 6.3754, length_m: 0, pitch_inertia_kg_m2: 0.100058, roll_inertia_kg_m2: 0.0517345 }
              - { mass_kg: 33.3359, x_m: 6.95747, length_m: 0, pitch_inertia_kg_m2: 0.883132, roll_inertia_kg_m2: 0.604885 }
              - { mass_kg: 43.4243, x_m: 7.3025, length_m: 0, pitch_inertia_kg_m2: 0.919263, roll_inertia_kg_m2: 0.78794 }
              - { mass_kg: 23.1596, x_m: 7.5946, length_m: 0, pitch_inertia_kg_m2: 0.289806, roll_inertia_kg_m2: 0.420235 }
            segments:
              - { x_start_m: 0, x_end_m: 0.762, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 0.762, x_end_m: 1.524, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 1.524, x_end_m: 2.286, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 2.286, x_end_m: 2.921, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 2.921, x_end_m: 3.556, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 3.556, x_end_m: 4.191, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 4.191, x_end_m: 4.826, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 4.826, x_end_m: 5.461, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 5.461, x_end_m: 6.096, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 6.096, x_end_m: 6.6548, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 6.6548, x_end_m: 7.112, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 7.112, x_end_m: 7.493, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 7.493, x_end_m: 7.6962, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
            joints:
              - { name: J1, x_m: 0.762, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J2, x_m: 1.524, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J3, x_m: 2.286, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J4, x_m: 2.921, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J5, x_m: 3.556, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J6, x_m: 4.191, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J7, x_m: 4.826, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J8, x_m: 5.461, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J9, x_m: 6.096, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J10, x_m: 6.6548, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J11, x_m: 7.112, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J12, x_m: 7.493, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
          nonlinear:
            c_li:
              angle_deg: [ 0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5, 15, 15.5, 16, 16.5, 17, 17.5, 18, 18.5, 19, 19.5, 20, 20.5, 21, 21.5, 22, 22.5, 23, 23.5, 24, 24.5, 25, 25.5, 26, 26.5, 27, 27.5, 28, 28.5, 29, 29.5, 30 ]
              mach: [ 0, 6 ]
              values:
                - [ 0, 0 ]
                - [ 0.000117187, 0.000117187 ]
                - [ 0.00021875, 0.00021875 ]
                - [ 0.000304687, 0.000304687 ]
                - [ 0.000375, 0.000375 ]
                - [ 0.000429688, 0.000429688 ]
                - [ 0.00046875, 0.00046875 ]
                - [ 0.000492188, 0.000492188 ]
                - [ 0.0005, 0.0005 ]
                - [ 0.000492188, 0.000492188 ]
                - [ 0.00046875, 0.00046875 ]
                - [ 0.000429687, 0.000429687 ]
                - [ 0.000375, 0.000375 ]
                - [ 0.000304688, 0.000304688 ]
                - [ 0.00021875, 0.00021875 ]
                - [ 0.000117188, 0.000117188 ]
                - [ 0, 0 ]
                - [ -0.000132813, -0.000132813 ]
                - [ -0.00028125, -0.00028125 ]
                - [ -0.000445312, -0.000445312 ]
                - [ -0.000625, -0.000625 ]
                - [ -0.000820313, -0.000820313 ]
                - [ -0.00103125, -0.00103125 ]
                - [ -0.00125781, -0.00125781 ]
                - [ -0.0015, -0.0015 ]
                - [ -0.00175781, -0.00175781 ]
                - [ -0.00203125, -0.00203125 ]
                - [ -0.00232031, -0.00232031 ]
                - [ -0.002625, -0.002625 ]
                - [ -0.00294531, -0.00294531 ]
                - [ -0.00328125, -0.00328125 ]
                - [ -0.00363281, -0.00363281 ]
                - [ -0.004, -0.004 ]
                - [ -0.00438281, -0.00438281 ]
                - [ -0.00478125, -0.00478125 ]
                - [ -0.00519531, -0.00519531 ]
                - [ -0.005625, -0.005625 ]
                - [ -0.00607031, -0.00607031 ]
                - [ -0.00653125, -0.00653125 ]
                - [ -0.00700781, -0.00700781 ]
                - [ -0.0075, -0.0075 ]
                - [ -0.00800781, -0.00800781 ]
                - [ -0.00853125, -0.00853125 ]
                - [ -0.00907031, -0.00907031 ]
                - [ -0.009625, -0.009625 ]
                - [ -0.0101953, -0.0101953 ]
                - [ -0.0107812, -0.0107812 ]
                - [ -0.0113828, -0.0113828 ]
                - [ -0.012, -0.012 ]
                - [ -0.0126328, -0.0126328 ]
                - [ -0.0132813, -0.0132813 ]
                - [ -0.0139453, -0.0139453 ]
                - [ -0.014625, -0.014625 ]
                - [ -0.0153203, -0.0153203 ]
                - [ -0.0160313, -0.0160313 ]
                - [ -0.0167578, -0.0167578 ]
                - [ -0.0175, -0.0175 ]
                - [ -0.0182578, -0.0182578 ]
                - [ -0.0190313, -0.0190313 ]
                - [ -0.0198203, -0.0198203 ]
                - [ -0.020625, -0.020625 ]
            c_yi:
              angle_deg: [ 0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5, 15, 15.5, 16, 16.5, 17, 17.5, 18, 18.5, 19, 19.5, 20, 20.5, 21, 21.5, 22, 22.5, 23, 23.5, 24, 24.5, 25, 25.5, 26, 26.5, 27, 27.5, 28, 28.5, 29, 29.5, 30 ]
              mach: [ 0, 6 ]
              values:
                - [ 0, 0 ]
                - [ 0.00000380772, 0.00000380772 ]
                - [ 0.0000152309, 0.0000152309 ]
                - [ 0.0000342695, 0.0000342695 ]
                - [ 0.0000609235, 0.0000609235 ]
                - [ 0.0000951929, 0.0000951929 ]
                - [ 0.000137078, 0.000137078 ]
                - [ 0.000186578, 0.000186578 ]
                - [ 0.000243694, 0.000243694 ]
                - [ 0.000308425, 0.000308425 ]
                - [ 0.000380772, 0.000380772 ]
                - [ 0.000460734, 0.000460734 ]
                - [ 0.000548311, 0.000548311 ]
                - [ 0.000643504, 0.000643504 ]
                - [ 0.000746313, 0.000746313 ]
                - [ 0.000856736, 0.000856736 ]
                - [ 0.000974776, 0.000974776 ]
                - [ 0.00110043, 0.00110043 ]
                - [ 0.0012337, 0.0012337 ]
                - [ 0.00137459, 0.00137459 ]
                - [ 0.00152309, 0.00152309 ]
                - [ 0.0016792, 0.0016792 ]
                - [ 0.00184294, 0.00184294 ]
                - [ 0.00201428, 0.00201428 ]
                - [ 0.00219325, 0.00219325 ]
                - [ 0.00237982, 0.00237982 ]
                - [ 0.00257402, 0.00257402 ]
                - [ 0.00277583, 0.00277583 ]
                - [ 0.00298525, 0.00298525 ]
                - [ 0.00320229, 0.00320229 ]
                - [ 0.00342695, 0.00342695 ]
                - [ 0.00365922, 0.00365922 ]
                - [ 0.0038991, 0.0038991 ]
                - [ 0.0041466, 0.0041466 ]
                - [ 0.00440172, 0.00440172 ]
                - [ 0.00466445, 0.00466445 ]
                - [ 0.0049348, 0.0049348 ]
                - [ 0.00521277, 0.00521277 ]
                - [ 0.00549834, 0.00549834 ]
                - [ 0.00579154, 0.00579154 ]
                - [ 0.00609235, 0.00609235 ]
                - [ 0.00640077, 0.00640077 ]
                - [ 0.00671681, 0.00671681 ]
                - [ 0.00704047, 0.00704047 ]
                - [ 0.00737174, 0.00737174 ]
                - [ 0.00771063, 0.00771063 ]
                - [ 0.00805713, 0.00805713 ]
                - [ 0.00841125, 0.00841125 ]
                - [ 0.00877298, 0.00877298 ]
                - [ 0.00914233, 0.00914233 ]
                - [ 0.00951929, 0.00951929 ]
                - [ 0.00990387, 0.00990387 ]
                - [ 0.0102961, 0.0102961 ]
                - [ 0.0106959, 0.0106959 ]
                - [ 0.0111033, 0.0111033 ]
                - [ 0.0115183, 0.0115183 ]
                - [ 0.011941, 0.011941 ]
                - [ 0.0123713, 0.0123713 ]
                - [ 0.0128092, 0.0128092 ]
                - [ 0.0132547, 0.0132547 ]
                - [ 0.0137078, 0.0137078 ]
            c_nyi:
              angle_deg: [ 0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5, 15, 15.5, 16, 16.5, 17, 17.5, 18, 18.5, 19, 19.5, 20, 20.5, 21, 21.5, 22, 22.5, 23, 23.5, 24, 24.5, 25, 25.5, 26, 26.5, 27, 27.5, 28, 28.5, 29, 29.5, 30 ]
              mach: [ 0, 6 ]
              values:
                - [ -0, -0 ]
                - [ -0.00000761544, -0.00000761544 ]
                - [ -0.0000304617, -0.0000304617 ]
                - [ -0.0000685389, -0.0000685389 ]
                - [ -0.000121847, -0.000121847 ]
                - [ -0.000190386, -0.000190386 ]
                - [ -0.000274156, -0.000274156 ]
                - [ -0.000373156, -0.000373156 ]
                - [ -0.000487388, -0.000487388 ]
                - [ -0.00061685, -0.00061685 ]
                - [ -0.000761544, -0.000761544 ]
                - [ -0.000921468, -0.000921468 ]
                - [ -0.00109662, -0.00109662 ]
                - [ -0.00128701, -0.00128701 ]
                - [ -0.00149263, -0.00149263 ]
                - [ -0.00171347, -0.00171347 ]
                - [ -0.00194955, -0.00194955 ]
                - [ -0.00220086, -0.00220086 ]
                - [ -0.0024674, -0.0024674 ]
                - [ -0.00274917, -0.00274917 ]
                - [ -0.00304617, -0.00304617 ]
                - [ -0.00335841, -0.00335841 ]
                - [ -0.00368587, -0.00368587 ]
                - [ -0.00402857, -0.00402857 ]
                - [ -0.00438649, -0.00438649 ]
                - [ -0.00475965, -0.00475965 ]
                - [ -0.00514803, -0.00514803 ]
                - [ -0.00555165, -0.00555165 ]
                - [ -0.0059705, -0.0059705 ]
                - [ -0.00640458, -0.00640458 ]
                - [ -0.00685389, -0.00685389 ]
                - [ -0.00731843, -0.00731843 ]
                - [ -0.00779821, -0.00779821 ]
                - [ -0.00829321, -0.00829321 ]
                - [ -0.00880344, -0.00880344 ]
                - [ -0.00932891, -0.00932891 ]
                - [ -0.0098696, -0.0098696 ]
                - [ -0.0104255, -0.0104255 ]
                - [ -0.0109967, -0.0109967 ]
                - [ -0.0115831, -0.0115831 ]
                - [ -0.0121847, -0.0121847 ]
                - [ -0.0128015, -0.0128015 ]
                - [ -0.0134336, -0.0134336 ]
                - [ -0.0140809, -0.0140809 ]
                - [ -0.0147435, -0.0147435 ]
                - [ -0.0154213, -0.0154213 ]
                - [ -0.0161143, -0.0161143 ]
                - [ -0.0168225, -0.0168225 ]
                - [ -0.017546, -0.017546 ]
                - [ -0.0182847, -0.0182847 ]
                - [ -0.0190386, -0.0190386 ]
                - [ -0.0198077, -0.0198077 ]
                - [ -0.0205921, -0.0205921 ]
                - [ -0.0213918, -0.0213918 ]
                - [ -0.0222066, -0.0222066 ]
                - [ -0.0230367, -0.0230367 ]
                - [ -0.023882, -0.023882 ]
                - [ -0.0247425, -0.0247425 ]
                - [ -0.0256183, -0.0256183 ]
                - [ -0.0265093, -0.0265093 ]
                - [ -0.0274156, -0.0274156 ]
          source:
            reference_diameter_m: "15 in: docs/physics.md §10 (Aerobee 150/150A, secondary sources, representative)"
            length: about 303 in (docs/physics.md §10); the sustainer and payload, the booster adds a synthesized 80 in aft
            fins: "four fins (150A, docs/physics.md §10); cant 0.15 deg: seed, flight 4.81 (docs/physics.md §10); fin 1 on +y (convention)"
            geometry: "fin root 39 in and tip 27 in: docs/physics.md §10 (150A). Calibrated to seed section 2.4: resonance near 58,000 ft, the fin span 9.19 in (the 150A's is about 16 in; flight 4.81 flew an Aerobee 150), solved by scripts/make_examples.py so that |p_ss|/p_res reaches 1 at 58,000 ft (57999 ft at 38.15 s). Synthesized: leading-edge sweep 12 in (unswept trailing edge), root leading edge at 264 in (trailing edge at the tail, 303 in), tangent-ogive nose of 45 in (3 calibres)"
            aero.c_n_alpha_per_rad: "measured C_Na (docs/physics.md §10): 0.30-0.33 /deg subsonic (0.30 assigned to M 0 and 0.33 to M 0.8: synthesized assignment), 0.42 at M 1.5, 0.26 at M 4, 0.22 at M 6; linear in Mach between, converted to per rad. Up to M 0.599 (the boost, flown with the booster attached) the booster fins' Barrowman C_Na is added"
            aero.x_cp_m: "synthesized: Barrowman estimate of `geometry` (rollres aero/estimate). Up to the separation Mach, the boost configuration: the sustainer's measured C_Na at its Barrowman x_cp and the booster's four uncanted fins (synthesized: root 36 in, tip 18 in, span 18 in, sweep 18 in, root leading edge at 347 in) at theirs"
            aero.c_l_delta_per_rad, aero.c_lp: "synthesized: strip theory on `geometry` (rollres aero/estimate, core/barrowman.hpp); C_lp of the boost rows includes the booster fins (uncanted, so C_ld does not)"
            aero.c_mq: "synthesized: quasi-steady Barrowman component sum (rollres aero/estimate) about the c.g. at 40 s, x_cg = 4.220 m (boost rows: with the booster fins)"
            aero.c_a: "synthesized: representative slender finned rocket values, not measured for this vehicle"
            aero.c_npa: not estimated (0)
            nonlinear: "synthesized induced roll in the seed's form (docs/physics.md §2): C_lI(alpha_T) sin(4 phi_a) = 0.002 (a/a*)(1 - a/a*) sin(4 phi_a), changing sign at alpha* = 8 deg (peak 0.0005 at 4 deg: the seed scaled flight 4.81's induced roll data by 1/10), an induced side force C_YI = 0.05 a^2 sin(4 phi_a) and yaw moment C_nI = -0.1 a^2 sin(4 phi_a) (a in rad); tabulated every 0.5 deg to 30 deg; no Mach dependence; principal C_N, C_m linear (aero)"
            mass, propulsion: filled by the service from trajectory.generate.stages
            structure: "12 joints (seed, flight 4.81, docs/physics.md §10). Synthesized: joint stations 30, 60, 90, 115, 140, 165, 190, 215, 240, 262, 280, 295 in; one point mass block per bay holding the bay's share of the component masses at 40 s (sustainer 72% burnt; fins lumped over 264-303 in); airframe EI = E pi R^3 t with E = 70 GPa and a 0.05 in wall, GJ = EI/1.3; joint stiffness EI / 1 m; slop 0.005 deg"
        asymmetries:
          cg_offset_m: 0.01
          cg_offset_angle_deg: 108
          c_m0: 0.0005
          c_m0_angle_deg: 0
          thrust_misalignment_deg: 0.3
          thrust_misalignment_angle_deg: 90
          nozzle_offset_m: 0
          nozzle_offset_angle_deg: 0
          source: "synthesized (not from flight 4.81). Calibrated to seed section 2.4, for the rigid run lock-in around 40 s and breakout near 43 s: thrust misalignment 0.30 deg at 90 deg, large enough that an offset can hold resonance under thrust (K1^2 >= 4 K2 D_t, docs/physics.md §4) and that the passage from rest is captured (at 0.25 deg no offset of 4-32 mm at any orientation stays in the +-5% band longer than 1.6 s); the c.g. offset of 10 mm at 108 deg, inside the plateau where the capture lasts longest with a clean breakout (9-12 mm at 95-125 deg give the same exit within 0.3 s; from 0.325 deg, offsets above 7 mm drag the spin below p_res instead). The offset sits 18 deg from the worst orientation of the vehicle as flown (89.2-89.8 deg over the run) on purpose: there 10 mm drags the spin below p_res (then the alpha limit) and 8 mm breaks out at 41.6 s. The tolerance's own worst orientation is 161.2 deg, for another member of the trim-plane family: the rigid run from launch enters the +-5% band at 39.5 s and breaks out at 42.2 s, upward to p_ss (passes_through). C_m0 0.0005 (representative)"
        trajectory:
          generate:
            launch_elevation_deg: 87
            rail_length_m: 43
            launch_altitude_m: 0
            end: apogee
            output_interval_s: 0.5
            stages:
              - name: boost
                ignition_s: 0
                thrust_n: 80068
                burn_time_s: 2.5
                specific_impulse_s: 200
                loaded: { mass_kg: 244.94, pitch_inertia_kg_m2: 86.5025, roll_inertia_kg_m2: 4.44446, x_cg_m: 8.7122 }
                burnt_out: { mass_kg: 142.882, pitch_inertia_kg_m2: 50.4598, roll_inertia_kg_m2: 2.5926, x_cg_m: 8.7122 }
                nozzle_x_m: 9.7282
                separation_s: 2.5
              - name: sustainer
                ignition_s: 2.5
                thrust_n: 18237.7
                burn_time_s: 52
                specific_impulse_s: 198
                loaded: { mass_kg: 681.296, pitch_inertia_kg_m2: 2657.24, roll_inertia_kg_m2: 14.6149, x_cg_m: 3.96941 }
                burnt_out: { mass_kg: 194.138, pitch_inertia_kg_m2: 1801, roll_inertia_kg_m2: 5.77535, x_cg_m: 4.56062 }
                nozzle_x_m: 7.6962
          source:
            boost: "about 18,000 lbf for 2.5 s (docs/physics.md §10). Synthesized: booster 540 lb loaded, 315 lb burnt out (Isp 200 s gives the 225 lb of propellant from the 45,000 lbf s impulse), 80 in long aft of the sustainer, four fins; separation at burnout"
            sustainer: "about 4,100 lbf for about 52 s, Isp about 198 s, propellant about 1,074 lb, dry mass about 278 lb (docs/physics.md §10). Ignition at boost burnout: docs/physics.md §10 says a boost of about 2.5 s, then a sustainer"
            payload: "synthesized: 150 lb (the vehicle class), uniform over the first 60 in"
            inertias: "synthesized from component masses (scripts/make_examples.py): payload 150 lb solid 0-60 in; propellant 1,074 lb solid 62-232 in (the tanks behind the payload); tanks and airframe 60 lb shell 60-270 in; engine and tail 170 lb solid 270-303 in (engine, thrust structure, pressurization: the dry mass's split is synthesized, so that the c.g. moves aft as the propellant burns); fins 4 x 12 lb plates; booster solid 303-383 in; all 15 in diameter"
            launch: "synthesized: elevation 87 deg, rail (tower) 43 m, launch at sea level (flight 4.81's range is not given in the spec)"
            nozzle_x_m: "synthesized: at the aft end of each stage (sustainer 303 in, booster 383 in)"
            end, output_interval_s: "choices, not data: to apogee, sampled every 0.5 s"
        options: { aero_model: auto, p_res_form: exact }
        design: { variable: payload_mass_kg, from: 0, to: 150, station_m: 1.143, tolerance: 1.5 }
        criterion: { kind: no_lock_in }
    aerobee150_monteCarlo:
      summary: "examples/aerobee150.json with 1000 samples, linear aero: the c.g. offset per axis, the thrust misalignment and the mass dispersed"
      value:
        vehicle:
          name: Aerobee 150 (flight 4.81 class)
          reference_diameter_m: 0.381
          fins: { count: 4, cant_deg: 0.15, fin1_roll_deg: 0 }
          aero:
            mach: [ 0, 0.3, 0.599, 0.609, 0.8, 0.9, 1.1, 1.2, 1.5, 2, 3, 4, 5, 6 ]
            c_n_alpha_per_rad: [ 30.4569, 31.2219, 32.2505, 18.4972, 18.9076, 19.6443, 21.1176, 21.8542, 24.0642, 22.2308, 18.5638, 14.8969, 13.751, 12.6051 ]
            x_cp_m: [ 6.80861, 6.78166, 6.78015, 4.98034, 4.99046, 4.99696, 5.25089, 5.35827, 5.62433, 5.77142, 5.44525, 5.12091, 4.83087, 4.57355 ]
            c_a: [ 0.45, 0.45, 0.4566, 0.457267, 0.47, 0.55, 0.75, 0.74, 0.62, 0.5, 0.38, 0.32, 0.28, 0.26 ]
            c_mq: [ -2685.24, -2706.31, -2773.81, -425.639, -427.346, -428.45, -478.592, -504.104, -582.42, -637.186, -531.231, -459.87, -412.426, -378.932 ]
            c_lp: [ -56.1521, -56.61, -58.0763, -7.69639, -7.75162, -7.78734, -9.29475, -10.0485, -12.3096, -13.4934, -9.9644, -7.80639, -6.40884, -5.43458 ]
            c_l_delta_per_rad: [ 4.60826, 4.61891, 4.6513, 4.65277, 4.68616, 4.70776, 5.61905, 6.07469, 7.44162, 8.15727, 6.02387, 4.71927, 3.8744, 3.28542 ]
            c_npa: [ 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0 ]
          geometry:
            reference_diameter_m: 0.381
            nose: { shape: ogive, length_m: 1.143 }
            fins:
              - { count: 4, root_chord_m: 0.9906, tip_chord_m: 0.6858, span_m: 0.233451, sweep_m: 0.3048, root_le_x_m: 6.7056 }
          structure:
            blocks:
              - { mass_kg: 34.0194, x_m: 0.381, length_m: 0, pitch_inertia_kg_m2: 1.95474, roll_inertia_kg_m2: 0.617287 }
              - { mass_kg: 34.0194, x_m: 1.143, length_m: 0, pitch_inertia_kg_m2: 1.95474, roll_inertia_kg_m2: 0.617287 }
              - { mass_kg: 26.2619, x_m: 1.92664, length_m: 0, pitch_inertia_kg_m2: 1.509, roll_inertia_kg_m2: 0.476526 }
              - { mass_kg: 23.2167, x_m: 2.6035, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 23.2167, x_m: 3.2385, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 23.2167, x_m: 3.8735, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 23.2167, x_m: 4.5085, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 23.2167, x_m: 5.1435, length_m: 0, pitch_inertia_kg_m2: 0.990766, roll_inertia_kg_m2: 0.421271 }
              - { mass_kg: 16.8242, x_m: 5.69647, length_m: 0, pitch_inertia_kg_m2: 0.717965, roll_inertia_kg_m2: 0.305277 }
              - { mass_kg: 2.85115, x_m: 6.3754, length_m: 0, pitch_inertia_kg_m2: 0.100058, roll_inertia_kg_m2: 0.0517345 }
              - { mass_kg: 33.3359, x_m: 6.95747, length_m: 0, pitch_inertia_kg_m2: 0.883132, roll_inertia_kg_m2: 0.604885 }
              - { mass_kg: 43.4243, x_m: 7.3025, length_m: 0, pitch_inertia_kg_m2: 0.919263, roll_inertia_kg_m2: 0.78794 }
              - { mass_kg: 23.1596, x_m: 7.5946, length_m: 0, pitch_inertia_kg_m2: 0.289806, roll_inertia_kg_m2: 0.420235 }
            segments:
              - { x_start_m: 0, x_end_m: 0.762, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 0.762, x_end_m: 1.524, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 1.524, x_end_m: 2.286, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 2.286, x_end_m: 2.921, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 2.921, x_end_m: 3.556, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 3.556, x_end_m: 4.191, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 4.191, x_end_m: 4.826, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 4.826, x_end_m: 5.461, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 5.461, x_end_m: 6.096, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 6.096, x_end_m: 6.6548, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 6.6548, x_end_m: 7.112, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 7.112, x_end_m: 7.493, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
              - { x_start_m: 7.493, x_end_m: 7.6962, ei_y_n_m2: 1930800, ei_z_n_m2: 1930800, gj_n_m2: 1485230 }
            joints:
              - { name: J1, x_m: 0.762, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J2, x_m: 1.524, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J3, x_m: 2.286, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J4, x_m: 2.921, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J5, x_m: 3.556, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J6, x_m: 4.191, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J7, x_m: 4.826, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J8, x_m: 5.461, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J9, x_m: 6.096, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J10, x_m: 6.6548, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J11, x_m: 7.112, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
              - { name: J12, x_m: 7.493, k_y_n_m_rad: 1930800, k_z_n_m_rad: 1930800, slop_deg: 0.005 }
          nonlinear:
            c_li:
              angle_deg: [ 0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5, 15, 15.5, 16, 16.5, 17, 17.5, 18, 18.5, 19, 19.5, 20, 20.5, 21, 21.5, 22, 22.5, 23, 23.5, 24, 24.5, 25, 25.5, 26, 26.5, 27, 27.5, 28, 28.5, 29, 29.5, 30 ]
              mach: [ 0, 6 ]
              values:
                - [ 0, 0 ]
                - [ 0.000117187, 0.000117187 ]
                - [ 0.00021875, 0.00021875 ]
                - [ 0.000304687, 0.000304687 ]
                - [ 0.000375, 0.000375 ]
                - [ 0.000429688, 0.000429688 ]
                - [ 0.00046875, 0.00046875 ]
                - [ 0.000492188, 0.000492188 ]
                - [ 0.0005, 0.0005 ]
                - [ 0.000492188, 0.000492188 ]
                - [ 0.00046875, 0.00046875 ]
                - [ 0.000429687, 0.000429687 ]
                - [ 0.000375, 0.000375 ]
                - [ 0.000304688, 0.000304688 ]
                - [ 0.00021875, 0.00021875 ]
                - [ 0.000117188, 0.000117188 ]
                - [ 0, 0 ]
                - [ -0.000132813, -0.000132813 ]
                - [ -0.00028125, -0.00028125 ]
                - [ -0.000445312, -0.000445312 ]
                - [ -0.000625, -0.000625 ]
                - [ -0.000820313, -0.000820313 ]
                - [ -0.00103125, -0.00103125 ]
                - [ -0.00125781, -0.00125781 ]
                - [ -0.0015, -0.0015 ]
                - [ -0.00175781, -0.00175781 ]
                - [ -0.00203125, -0.00203125 ]
                - [ -0.00232031, -0.00232031 ]
                - [ -0.002625, -0.002625 ]
                - [ -0.00294531, -0.00294531 ]
                - [ -0.00328125, -0.00328125 ]
                - [ -0.00363281, -0.00363281 ]
                - [ -0.004, -0.004 ]
                - [ -0.00438281, -0.00438281 ]
                - [ -0.00478125, -0.00478125 ]
                - [ -0.00519531, -0.00519531 ]
                - [ -0.005625, -0.005625 ]
                - [ -0.00607031, -0.00607031 ]
                - [ -0.00653125, -0.00653125 ]
                - [ -0.00700781, -0.00700781 ]
                - [ -0.0075, -0.0075 ]
                - [ -0.00800781, -0.00800781 ]
                - [ -0.00853125, -0.00853125 ]
                - [ -0.00907031, -0.00907031 ]
                - [ -0.009625, -0.009625 ]
                - [ -0.0101953, -0.0101953 ]
                - [ -0.0107812, -0.0107812 ]
                - [ -0.0113828, -0.0113828 ]
                - [ -0.012, -0.012 ]
                - [ -0.0126328, -0.0126328 ]
                - [ -0.0132813, -0.0132813 ]
                - [ -0.0139453, -0.0139453 ]
                - [ -0.014625, -0.014625 ]
                - [ -0.0153203, -0.0153203 ]
                - [ -0.0160313, -0.0160313 ]
                - [ -0.0167578, -0.0167578 ]
                - [ -0.0175, -0.0175 ]
                - [ -0.0182578, -0.0182578 ]
                - [ -0.0190313, -0.0190313 ]
                - [ -0.0198203, -0.0198203 ]
                - [ -0.020625, -0.020625 ]
            c_yi:
              angle_deg: [ 0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5, 15, 15.5, 16, 16.5, 17, 17.5, 18, 18.5, 19, 19.5, 20, 20.5, 21, 21.5, 22, 22.5, 23, 23.5, 24, 24.5, 25, 25.5, 26, 26.5, 27, 27.5, 28, 28.5, 29, 29.5, 30 ]
              mach: [ 0, 6 ]
              values:
                - [ 0, 0 ]
                - [ 0.00000380772, 0.00000380772 ]
                - [ 0.0000152309, 0.0000152309 ]
                - [ 0.0000342695, 0.0000342695 ]
                - [ 0.0000609235, 0.0000609235 ]
                - [ 0.0000951929, 0.0000951929 ]
                - [ 0.000137078, 0.000137078 ]
                - [ 0.000186578, 0.000186578 ]
                - [ 0.000243694, 0.000243694 ]
                - [ 0.000308425, 0.000308425 ]
                - [ 0.000380772, 0.000380772 ]
                - [ 0.000460734, 0.000460734 ]
                - [ 0.000548311, 0.000548311 ]
                - [ 0.000643504, 0.000643504 ]
                - [ 0.000746313, 0.000746313 ]
                - [ 0.000856736, 0.000856736 ]
                - [ 0.000974776, 0.000974776 ]
                - [ 0.00110043, 0.00110043 ]
                - [ 0.0012337, 0.0012337 ]
                - [ 0.00137459, 0.00137459 ]
                - [ 0.00152309, 0.00152309 ]
                - [ 0.0016792, 0.0016792 ]
                - [ 0.00184294, 0.00184294 ]
                - [ 0.00201428, 0.00201428 ]
                - [ 0.00219325, 0.00219325 ]
                - [ 0.00237982, 0.00237982 ]
                - [ 0.00257402, 0.00257402 ]
                - [ 0.00277583, 0.00277583 ]
                - [ 0.00298525, 0.00298525 ]
                - [ 0.00320229, 0.00320229 ]
                - [ 0.00342695, 0.00342695 ]
                - [ 0.00365922, 0.00365922 ]
                - [ 0.0038991, 0.0038991 ]
                - [ 0.0041466, 0.0041466 ]
                - [ 0.00440172, 0.00440172 ]
                - [ 0.00466445, 0.00466445 ]
                - [ 0.0049348, 0.0049348 ]
                - [ 0.00521277, 0.00521277 ]
                - [ 0.00549834, 0.00549834 ]
                - [ 0.00579154, 0.00579154 ]
                - [ 0.00609235, 0.00609235 ]
                - [ 0.00640077, 0.00640077 ]
                - [ 0.00671681, 0.00671681 ]
                - [ 0.00704047, 0.00704047 ]
                - [ 0.00737174, 0.00737174 ]
                - [ 0.00771063, 0.00771063 ]
                - [ 0.00805713, 0.00805713 ]
                - [ 0.00841125, 0.00841125 ]
                - [ 0.00877298, 0.00877298 ]
                - [ 0.00914233, 0.00914233 ]
                - [ 0.00951929, 0.00951929 ]
                - [ 0.00990387, 0.00990387 ]
                - [ 0.0102961, 0.0102961 ]
                - [ 0.0106959, 0.0106959 ]
                - [ 0.0111033, 0.0111033 ]
                - [ 0.0115183, 0.0115183 ]
                - [ 0.011941, 0.011941 ]
                - [ 0.0123713, 0.0123713 ]
                - [ 0.0128092, 0.0128092 ]
                - [ 0.0132547, 0.0132547 ]
                - [ 0.0137078, 0.0137078 ]
            c_nyi:
              angle_deg: [ 0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5, 5.5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 10.5, 11, 11.5, 12, 12.5, 13, 13.5, 14, 14.5, 15, 15.5, 16, 16.5, 17, 17.5, 18, 18.5, 19, 19.5, 20, 20.5, 21, 21.5, 22, 22.5, 23, 23.5, 24, 24.5, 25, 25.5, 26, 26.5, 27, 27.5, 28, 28.5, 29, 29.5, 30 ]
              mach: [ 0, 6 ]
              values:
                - [ -0, -0 ]
                - [ -0.00000761544, -0.00000761544 ]
                - [ -0.0000304617, -0.0000304617 ]
                - [ -0.0000685389, -0.0000685389 ]
                - [ -0.000121847, -0.000121847 ]
                - [ -0.000190386, -0.000190386 ]
                - [ -0.000274156, -0.000274156 ]
                - [ -0.000373156, -0.000373156 ]
                - [ -0.000487388, -0.000487388 ]
                - [ -0.00061685, -0.00061685 ]
                - [ -0.000761544, -0.000761544 ]
                - [ -0.000921468, -0.000921468 ]
                - [ -0.00109662, -0.00109662 ]
                - [ -0.00128701, -0.00128701 ]
                - [ -0.00149263, -0.00149263 ]
                - [ -0.00171347, -0.00171347 ]
                - [ -0.00194955, -0.00194955 ]
                - [ -0.00220086, -0.00220086 ]
                - [ -0.0024674, -0.0024674 ]
                - [ -0.00274917, -0.00274917 ]
                - [ -0.00304617, -0.00304617 ]
                - [ -0.00335841, -0.00335841 ]
                - [ -0.00368587, -0.00368587 ]
                - [ -0.00402857, -0.00402857 ]
                - [ -0.00438649, -0.00438649 ]
                - [ -0.00475965, -0.00475965 ]
                - [ -0.00514803, -0.00514803 ]
                - [ -0.00555165, -0.00555165 ]
                - [ -0.0059705, -0.0059705 ]
                - [ -0.00640458, -0.00640458 ]
                - [ -0.00685389, -0.00685389 ]
                - [ -0.00731843, -0.00731843 ]
                - [ -0.00779821, -0.00779821 ]
                - [ -0.00829321, -0.00829321 ]
                - [ -0.00880344, -0.00880344 ]
                - [ -0.00932891, -0.00932891 ]
                - [ -0.0098696, -0.0098696 ]
                - [ -0.0104255, -0.0104255 ]
                - [ -0.0109967, -0.0109967 ]
                - [ -0.0115831, -0.0115831 ]
                - [ -0.0121847, -0.0121847 ]
                - [ -0.0128015, -0.0128015 ]
                - [ -0.0134336, -0.0134336 ]
                - [ -0.0140809, -0.0140809 ]
                - [ -0.0147435, -0.0147435 ]
                - [ -0.0154213, -0.0154213 ]
                - [ -0.0161143, -0.0161143 ]
                - [ -0.0168225, -0.0168225 ]
                - [ -0.017546, -0.017546 ]
                - [ -0.0182847, -0.0182847 ]
                - [ -0.0190386, -0.0190386 ]
                - [ -0.0198077, -0.0198077 ]
                - [ -0.0205921, -0.0205921 ]
                - [ -0.0213918, -0.0213918 ]
                - [ -0.0222066, -0.0222066 ]
                - [ -0.0230367, -0.0230367 ]
                - [ -0.023882, -0.023882 ]
                - [ -0.0247425, -0.0247425 ]
                - [ -0.0256183, -0.0256183 ]
                - [ -0.0265093, -0.0265093 ]
                - [ -0.0274156, -0.0274156 ]
          source:
            reference_diameter_m: "15 in: docs/physics.md §10 (Aerobee 150/150A, secondary sources, representative)"
            length: about 303 in (docs/physics.md §10); the sustainer and payload, the booster adds a synthesized 80 in aft
            fins: "four fins (150A, docs/physics.md §10); cant 0.15 deg: seed, flight 4.81 (docs/physics.md §10); fin 1 on +y (convention)"
            geometry: "fin root 39 in and tip 27 in: docs/physics.md §10 (150A). Calibrated to seed section 2.4: resonance near 58,000 ft, the fin span 9.19 in (the 150A's is about 16 in; flight 4.81 flew an Aerobee 150), solved by scripts/make_examples.py so that |p_ss|/p_res reaches 1 at 58,000 ft (57999 ft at 38.15 s). Synthesized: leading-edge sweep 12 in (unswept trailing edge), root leading edge at 264 in (trailing edge at the tail, 303 in), tangent-ogive nose of 45 in (3 calibres)"
            aero.c_n_alpha_per_rad: "measured C_Na (docs/physics.md §10): 0.30-0.33 /deg subsonic (0.30 assigned to M 0 and 0.33 to M 0.8: synthesized assignment), 0.42 at M 1.5, 0.26 at M 4, 0.22 at M 6; linear in Mach between, converted to per rad. Up to M 0.599 (the boost, flown with the booster attached) the booster fins' Barrowman C_Na is added"
            aero.x_cp_m: "synthesized: Barrowman estimate of `geometry` (rollres aero/estimate). Up to the separation Mach, the boost configuration: the sustainer's measured C_Na at its Barrowman x_cp and the booster's four uncanted fins (synthesized: root 36 in, tip 18 in, span 18 in, sweep 18 in, root leading edge at 347 in) at theirs"
            aero.c_l_delta_per_rad, aero.c_lp: "synthesized: strip theory on `geometry` (rollres aero/estimate, core/barrowman.hpp); C_lp of the boost rows includes the booster fins (uncanted, so C_ld does not)"
            aero.c_mq: "synthesized: quasi-steady Barrowman component sum (rollres aero/estimate) about the c.g. at 40 s, x_cg = 4.220 m (boost rows: with the booster fins)"
            aero.c_a: "synthesized: representative slender finned rocket values, not measured for this vehicle"
            aero.c_npa: not estimated (0)
            nonlinear: "synthesized induced roll in the seed's form (docs/physics.md §2): C_lI(alpha_T) sin(4 phi_a) = 0.002 (a/a*)(1 - a/a*) sin(4 phi_a), changing sign at alpha* = 8 deg (peak 0.0005 at 4 deg: the seed scaled flight 4.81's induced roll data by 1/10), an induced side force C_YI = 0.05 a^2 sin(4 phi_a) and yaw moment C_nI = -0.1 a^2 sin(4 phi_a) (a in rad); tabulated every 0.5 deg to 30 deg; no Mach dependence; principal C_N, C_m linear (aero)"
            mass, propulsion: filled by the service from trajectory.generate.stages
            structure: "12 joints (seed, flight 4.81, docs/physics.md §10). Synthesized: joint stations 30, 60, 90, 115, 140, 165, 190, 215, 240, 262, 280, 295 in; one point mass block per bay holding the bay's share of the component masses at 40 s (sustainer 72% burnt; fins lumped over 264-303 in); airframe EI = E pi R^3 t with E = 70 GPa and a 0.05 in wall, GJ = EI/1.3; joint stiffness EI / 1 m; slop 0.005 deg"
        asymmetries:
          cg_offset_m: 0.01
          cg_offset_angle_deg: 108
          c_m0: 0.0005
          c_m0_angle_deg: 0
          thrust_misalignment_deg: 0.3
          thrust_misalignment_angle_deg: 90
          nozzle_offset_m: 0
          nozzle_offset_angle_deg: 0
          source: "synthesized (not from flight 4.81). Calibrated to seed section 2.4, for the rigid run lock-in around 40 s and breakout near 43 s: thrust misalignment 0.30 deg at 90 deg, large enough that an offset can hold resonance under thrust (K1^2 >= 4 K2 D_t, docs/physics.md §4) and that the passage from rest is captured (at 0.25 deg no offset of 4-32 mm at any orientation stays in the +-5% band longer than 1.6 s); the c.g. offset of 10 mm at 108 deg, inside the plateau where the capture lasts longest with a clean breakout (9-12 mm at 95-125 deg give the same exit within 0.3 s; from 0.325 deg, offsets above 7 mm drag the spin below p_res instead). The offset sits 18 deg from the worst orientation of the vehicle as flown (89.2-89.8 deg over the run) on purpose: there 10 mm drags the spin below p_res (then the alpha limit) and 8 mm breaks out at 41.6 s. The tolerance's own worst orientation is 161.2 deg, for another member of the trim-plane family: the rigid run from launch enters the +-5% band at 39.5 s and breaks out at 42.2 s, upward to p_ss (passes_through). C_m0 0.0005 (representative)"
        trajectory:
          generate:
            launch_elevation_deg: 87
            rail_length_m: 43
            launch_altitude_m: 0
            end: apogee
            output_interval_s: 0.5
            stages:
              - name: boost
                ignition_s: 0
                thrust_n: 80068
                burn_time_s: 2.5
                specific_impulse_s: 200
                loaded: { mass_kg: 244.94, pitch_inertia_kg_m2: 86.5025, roll_inertia_kg_m2: 4.44446, x_cg_m: 8.7122 }
                burnt_out: { mass_kg: 142.882, pitch_inertia_kg_m2: 50.4598, roll_inertia_kg_m2: 2.5926, x_cg_m: 8.7122 }
                nozzle_x_m: 9.7282
                separation_s: 2.5
              - name: sustainer
                ignition_s: 2.5
                thrust_n: 18237.7
                burn_time_s: 52
                specific_impulse_s: 198
                loaded: { mass_kg: 681.296, pitch_inertia_kg_m2: 2657.24, roll_inertia_kg_m2: 14.6149, x_cg_m: 3.96941 }
                burnt_out: { mass_kg: 194.138, pitch_inertia_kg_m2: 1801, roll_inertia_kg_m2: 5.77535, x_cg_m: 4.56062 }
                nozzle_x_m: 7.6962
          source:
            boost: "about 18,000 lbf for 2.5 s (docs/physics.md §10). Synthesized: booster 540 lb loaded, 315 lb burnt out (Isp 200 s gives the 225 lb of propellant from the 45,000 lbf s impulse), 80 in long aft of the sustainer, four fins; separation at burnout"
            sustainer: "about 4,100 lbf for about 52 s, Isp about 198 s, propellant about 1,074 lb, dry mass about 278 lb (docs/physics.md §10). Ignition at boost burnout: docs/physics.md §10 says a boost of about 2.5 s, then a sustainer"
            payload: "synthesized: 150 lb (the vehicle class), uniform over the first 60 in"
            inertias: "synthesized from component masses (scripts/make_examples.py): payload 150 lb solid 0-60 in; propellant 1,074 lb solid 62-232 in (the tanks behind the payload); tanks and airframe 60 lb shell 60-270 in; engine and tail 170 lb solid 270-303 in (engine, thrust structure, pressurization: the dry mass's split is synthesized, so that the c.g. moves aft as the propellant burns); fins 4 x 12 lb plates; booster solid 303-383 in; all 15 in diameter"
            launch: "synthesized: elevation 87 deg, rail (tower) 43 m, launch at sea level (flight 4.81's range is not given in the spec)"
            nozzle_x_m: "synthesized: at the aft end of each stage (sustainer 303 in, booster 383 in)"
            end, output_interval_s: "choices, not data: to apogee, sampled every 0.5 s"
        options:
          aero_model: linear
          p_res_form: exact
          samples: 1000
          seed: 1
          sampling: random
          dispersions:
            cg_offset:
              y: { distribution: normal, mean_m: 0, sigma_m: 0.004 }
              z: { distribution: normal, mean_m: 0, sigma_m: 0.004 }
            thrust_misalignment:
              magnitude: { distribution: normal, mean_deg: 0, sigma_deg: 0.05, lower_deg: 0 }
            mass_scale: { distribution: normal, mean: 1, sigma: 0.01 }
  # ---- END request examples
  parameters:
    JobId:
      name: id
      in: path
      required: true
      description: 32 hexadecimal digits (128 random bits)
      schema: {type: string, pattern: '^[0-9a-f]{32}$'}
    Prefer:
      name: Prefer
      in: header
      required: false
      description: '`respond-async` runs the analysis as a job (202 with Location).'
      schema: {type: string, examples: [respond-async]}
    AcceptUnits:
      name: Accept-Units
      in: header
      required: false
      description: '`si` or `us`: the unit system of this reply''s result (ResultUnits), over `options.units` and the case''s `units`. Anything else is a 406.'
      schema: {type: string, enum: [si, us]}
    IdempotencyKey:
      name: Idempotency-Key
      in: header
      required: false
      description: The same key and body return the same job; the same key with another body is a 422. 1 to 200 visible ASCII characters (else a 400).
      schema: {type: string, minLength: 1, maxLength: 200, pattern: '^[!-~]+$'}
  responses:
    Result:
      description: The analysis result, with provenance.
      content:
        application/json:
          schema:
            description: The result of the job's analysis (the job's `analysis`), as its own endpoint answers it.
            anyOf:
              - {$ref: '#/components/schemas/MotionResult'}
              - {$ref: '#/components/schemas/ResonanceResult'}
              - {$ref: '#/components/schemas/CgToleranceResult'}
              - {$ref: '#/components/schemas/ContoursResult'}
              - {$ref: '#/components/schemas/LockInThresholdResult'}
              - {$ref: '#/components/schemas/FlexResult'}
              - {$ref: '#/components/schemas/FinsResult'}
              - {$ref: '#/components/schemas/TrajectoryResult'}
              - {$ref: '#/components/schemas/AeroEstimateResult'}
              - {$ref: '#/components/schemas/ChecksResult'}
              - {$ref: '#/components/schemas/MonteCarloResult'}
              - {$ref: '#/components/schemas/EnvelopeResult'}
              - {$ref: '#/components/schemas/Result'}
        text/csv:
          schema: {type: string}
        image/png:
          schema: {type: string, format: binary, description: the same plots rendered by librsvg (2 device px per SVG px)}
        application/pdf:
          schema: {type: string, format: binary, description: the same plots as a one-page vector PDF}
        image/svg+xml:
          schema: {type: string}
    Accepted:
      description: The job was accepted (or, with a repeated Idempotency-Key, found); poll Location.
      headers:
        Location: {schema: {type: string}, description: 'the job, /v1/jobs/{id}'}
        Retry-After: {schema: {type: integer}, description: seconds}
        Preference-Applied: {schema: {type: string}, description: '`respond-async` when the request asked for it'}
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Job'}
    Problem:
      description: RFC 9457 problem details.
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
  schemas:
    # ---- BEGIN US customary request schemas: generated by tools/openapi/units.mjs --write from the SI schemas and api/units_us.json; do not edit
    MotionRequestUs:
      type: object
      additionalProperties: false
      required: [ vehicle, trajectory, units ]
      properties:
        units:
          type: string
          const: us
          description: this case is in US customary units
        vehicle:
          $ref: "#/components/schemas/VehicleUs"
        asymmetries:
          $ref: "#/components/schemas/AsymmetriesUs"
        trajectory:
          $ref: "#/components/schemas/TrajectoryUs"
        options:
          $ref: "#/components/schemas/MotionOptions"
      description: 'MotionRequest in US customary units (`"units": "us"`), generated from it with api/units_us.json.'
    VehicleUs:
      type: object
      additionalProperties: false
      required: [ reference_diameter_in, aero ]
      description: 'Vehicle in US customary units (`"units": "us"`), generated from it with api/units_us.json. Vehicle: `mass` is required unless the trajectory is `generate` (then `mass` and `propulsion` must be absent).'
      properties:
        name: { type: string, maxLength: 200 }
        source:
          description: free-form provenance of the numbers
        reference_diameter_in:
          type: number
          minimum: 0.0393700787402
          maximum: 3937.00787402
          description: "length, in in: reference_diameter_m = reference_diameter_in x 0.0254"
        reference_area_in2:
          type: number
          minimum: 0.00155000310001
          maximum: 15500031.0001
          description: "area, in in2: reference_area_m2 = reference_area_in2 x 0.00064516: default pi d^2 / 4"
        fins:
          type: object
          additionalProperties: false
          properties:
            count: { type: integer, minimum: 0, maximum: 16, default: 4 }
            cant_deg: { type: number, minimum: -10, maximum: 10, default: 0 }
            fin1_roll_deg:
              type: number
              default: 0
              description: roll angle of fin 1 from +y toward +z
        mass:
          type: object
          additionalProperties: false
          required: [ time_s, mass_lbm, pitch_inertia_slug_ft2, roll_inertia_slug_ft2, x_cg_in ]
          description: Mass properties against time, interpolated linearly; roll inertia below pitch inertia.
          properties:
            time_s:
              $ref: "#/components/schemas/Series"
            mass_lbm:
              $ref: "#/components/schemas/Series"
              description: "mass, in lbm: mass_kg = mass_lbm x 0.45359237"
            pitch_inertia_slug_ft2:
              $ref: "#/components/schemas/Series"
              description: "moment of inertia (slug ft^2 = lbf ft s^2), in slug_ft2: pitch_inertia_kg_m2 = pitch_inertia_slug_ft2 x 1.3558179483314003"
            roll_inertia_slug_ft2:
              $ref: "#/components/schemas/Series"
              description: "moment of inertia (slug ft^2 = lbf ft s^2), in slug_ft2: roll_inertia_kg_m2 = roll_inertia_slug_ft2 x 1.3558179483314003"
            x_cg_in:
              $ref: "#/components/schemas/Series"
              items: { type: number, minimum: 0, maximum: 39370.0787402 }
              description: "length, in in: x_cg_m = x_cg_in x 0.0254: c.g. station from the nose tip"
              positive aft: null
        propulsion:
          type: object
          additionalProperties: false
          required: [ time_s, thrust_lbf, mass_flow_lbm_s, nozzle_x_in ]
          description: Thrust against time; the motor is off outside the table.
          properties:
            time_s:
              $ref: "#/components/schemas/Series"
            thrust_lbf:
              $ref: "#/components/schemas/Series"
              items: { type: number, minimum: 0, maximum: 22480894.31 }
              description: "force, in lbf: thrust_n = thrust_lbf x 4.4482216152605"
            mass_flow_lbm_s:
              $ref: "#/components/schemas/Series"
              description: "mass flow, in lbm_s: mass_flow_kg_s = mass_flow_lbm_s x 0.45359237"
            nozzle_x_in:
              type: number
              minimum: 0
              maximum: 39370.0787402
              description: "length, in in: nozzle_x_m = nozzle_x_in x 0.0254: nozzle throat station from the nose"
        aero:
          description: "Linear derivatives against Mach (the columns; optional ones default to zero), or `estimate`: the columns and the body-lift tables estimated from `geometry` when the case is read (AeroFromGeometry)."
          oneOf:
            - $ref: "#/components/schemas/AeroTablesUs"
            - $ref: "#/components/schemas/AeroFromGeometryUs"
        nonlinear:
          type: object
          additionalProperties: false
          description: Nonlinear principal terms per body plane and induced terms (docs/physics.md §2).
          properties:
            moment_reference_x_in:
              type: number
              minimum: 0
              maximum: 39370.0787402
              default: 0
              description: "length, in in: moment_reference_x_m = moment_reference_x_in x 0.0254"
            c_n:
              $ref: "#/components/schemas/Table2D"
            c_m:
              $ref: "#/components/schemas/Table2D"
            c_xi:
              $ref: "#/components/schemas/Table2D"
            c_ni:
              $ref: "#/components/schemas/Table2D"
            c_yi:
              $ref: "#/components/schemas/Table2D"
            c_mi:
              $ref: "#/components/schemas/Table2D"
            c_nyi:
              $ref: "#/components/schemas/Table2D"
            c_li:
              $ref: "#/components/schemas/Table2D"
        structure:
          $ref: "#/components/schemas/FlexStructureUs"
        fin_structure:
          $ref: "#/components/schemas/FinsStructureUs"
        geometry:
          type: object
          description: body and fin geometry (see /v1/aero/estimate)
    AeroTablesUs:
      type: object
      additionalProperties: false
      description: "AeroTables in US customary units (`\"units\": \"us\"`), generated from it with api/units_us.json. AeroTables: The vehicle's linear aerodynamic derivatives against Mach, as columns (optional ones default to zero)."
      required: [ mach, c_n_alpha_per_rad, x_cp_in ]
      properties:
        mach:
          $ref: "#/components/schemas/Series"
        c_n_alpha_per_rad:
          $ref: "#/components/schemas/Series"
          items: { type: number, exclusiveMinimum: 0, maximum: 100000 }
        x_cp_in:
          $ref: "#/components/schemas/Series"
          items: { type: number, minimum: 0, maximum: 39370.0787402 }
          description: "length, in in: x_cp_m = x_cp_in x 0.0254"
        c_a:
          $ref: "#/components/schemas/Series"
          items: { type: number, minimum: -100000, maximum: 100000 }
        c_mq:
          $ref: "#/components/schemas/Series"
          items: { type: number, minimum: -100000, maximum: 100000 }
          description: per (q d / V)
        c_lp:
          $ref: "#/components/schemas/Series"
          items: { type: number, minimum: -100000, maximum: 100000 }
          description: per (p d / 2V)
        c_l_delta_per_rad:
          $ref: "#/components/schemas/Series"
          items: { type: number, minimum: -100000, maximum: 100000 }
        c_npa:
          $ref: "#/components/schemas/Series"
          items: { type: number, minimum: -100000, maximum: 100000 }
          description: Magnus, per (p d / V) per rad
    AeroFromGeometryUs:
      type: object
      additionalProperties: false
      required: [ estimate ]
      description: |-
        AeroFromGeometry in US customary units (`"units": "us"`), generated from it with api/units_us.json. AeroFromGeometry: The vehicle's aerodynamics from its `geometry` (required) by the models of
        /v1/aero/estimate (docs/physics.md §11), computed when the case is read: the same as
        pasting that result. The estimate fills `c_n_alpha_per_rad`, `x_cp_m`,
        `c_l_delta_per_rad`, `c_lp` and `c_mq` (giving one of them here is a 422), and, with
        body lift (`geometry.length_m`), `nonlinear.c_n` and `nonlinear.c_m` about the nose
        tip; `nonlinear` may then hold only the induced tables. With `estimate.induced_roll`,
        `nonlinear.c_li` in the seed's shape. `geometry.reference_diameter_m` must equal the
        vehicle's.
      properties:
        estimate:
          type: object
          additionalProperties: false
          properties:
            roll_model:
              type: string
              enum: [ strip_theory, openrocket_like ]
              default: strip_theory
            interference:
              type: string
              enum: [ barrowman, slender_body ]
              default: barrowman
              description: as /v1/aero/estimate's options.interference
            x_cg_in:
              type: number
              minimum: 0
              description: "length, in in: x_cg_m = x_cg_in x 0.0254: the c.g. of C_mq; default the mean of the mass table's c.g. (of the generated stack's with `trajectory.generate`)"
            altitude_ft:
              type: number
              minimum: -16404.1994751
              maximum: 328083.989501
              default: 0
              description: "altitude, in altitude_ft: altitude_m = altitude_ft x 0.3048: the altitude of the drag's Reynolds number"
            nonlinear:
              type: string
              enum: [ auto, on, off ]
              default: auto
              description: "the body-lift tables; auto: with geometry.length_m"
            angles_deg:
              type: array
              items: { type: number, minimum: 0, maximum: 89 }
              maxItems: 100
              description: the tables' angles, from 0, strictly increasing; default 0..30 deg
            induced_roll:
              $ref: "#/components/schemas/InducedRollShape"
              description: fills nonlinear.c_li (then not given in nonlinear)
        mach:
          type: array
          items: { type: number, minimum: 0, maximum: 10 }
          maxItems: 200
          description: the grid; default /v1/aero/estimate's
        c_a:
          $ref: "#/components/schemas/Series"
          items: { type: number, minimum: -100000, maximum: 100000 }
          description: on `mach` (required with it); default the drag estimate with geometry.length_m, else 0
        c_npa:
          $ref: "#/components/schemas/Series"
          items: { type: number, minimum: -100000, maximum: 100000 }
          description: Magnus, on `mach`; default 0
    FlexStructureUs:
      type: object
      additionalProperties: false
      required: [ blocks, segments ]
      properties:
        blocks:
          type: array
          maxItems: 2000
          items:
            type: object
            additionalProperties: false
            required: [ mass_lbm, x_in ]
            properties:
              name: { type: string }
              mass_lbm:
                type: number
                exclusiveMinimum: 0
                description: "mass, in lbm: mass_kg = mass_lbm x 0.45359237"
              x_in:
                type: number
                description: "length, in in: x_m = x_in x 0.0254: c.g. station of the block from the nose"
              length_in:
                type: number
                minimum: 0
                default: 0
                description: "length, in in: length_m = length_in x 0.0254: axial extent centred on x_m; blocks may not overlap"
              pitch_inertia_slug_ft2:
                type: number
                minimum: 0
                default: 0
                description: "moment of inertia (slug ft^2 = lbf ft s^2), in slug_ft2: pitch_inertia_kg_m2 = pitch_inertia_slug_ft2 x 1.3558179483314003: about the block's own c.g."
              roll_inertia_slug_ft2:
                type: number
                minimum: 0
                default: 0
                description: "moment of inertia (slug ft^2 = lbf ft s^2), in slug_ft2: roll_inertia_kg_m2 = roll_inertia_slug_ft2 x 1.3558179483314003: twist modes; i_y = i_z = Ix/2 in the five-point form"
              sigma_y_lbm_in:
                type: number
                default: 0
                description: "mass per length, in lbm_in: sigma_y_kg_m = sigma_y_lbm_in x 17.857967322834646: static unbalance sum m y"
              sigma_z_lbm_in:
                type: number
                default: 0
                description: "mass per length, in lbm_in: sigma_z_kg_m = sigma_z_lbm_in x 17.857967322834646: static unbalance sum m z"
              source:
                description: free-form provenance of the numbers
        segments:
          type: array
          maxItems: 2000
          description: contiguous, from the nose (0) to the aft end, which sets the body length
          items:
            type: object
            additionalProperties: false
            required: [ x_start_in, x_end_in, gj_lbf_in2 ]
            properties:
              x_start_in:
                type: number
                description: "length, in in: x_start_m = x_start_in x 0.0254"
              x_end_in:
                type: number
                description: "length, in in: x_end_m = x_end_in x 0.0254"
              rigid:
                type: boolean
                default: false
                description: "rigid in bending (both planes): its nodes move with the segment's first node and EI is not needed. For stiff bodies on soft joints: an EI many decades above the joints' springs swamps them in the stiffness matrix and costs the lowest modes their accuracy."
              ei_y_lbf_in2:
                type: number
                minimum: 348.454558714
                maximum: 348454558714000000
                description: "bending or torsional rigidity (EI, GJ), in lbf_in2: ei_y_n_m2 = ei_y_lbf_in2 x 0.0028698146573014637: pitch-plane bending (deflection along z); required unless rigid"
              ei_z_lbf_in2:
                type: number
                minimum: 348.454558714
                maximum: 348454558714000000
                description: "bending or torsional rigidity (EI, GJ), in lbf_in2: ei_z_n_m2 = ei_z_lbf_in2 x 0.0028698146573014637: yaw-plane bending; default ei_y_n_m2"
              gj_lbf_in2:
                type: number
                minimum: 348.454558714
                maximum: 348454558714000000
                description: "bending or torsional rigidity (EI, GJ), in lbf_in2: gj_n_m2 = gj_lbf_in2 x 0.0028698146573014637"
              mass_per_length_lbm_in:
                type: number
                minimum: 0
                default: 0
                description: "mass per length, in lbm_in: mass_per_length_kg_m = mass_per_length_lbm_in x 17.857967322834646"
              roll_inertia_per_length_lbm_in:
                type: number
                minimum: 0
                default: 0
                description: "mass per length, in lbm_in: roll_inertia_per_length_kg_m = roll_inertia_per_length_lbm_in x 17.857967322834646"
              source: {}
        joints:
          type: array
          maxItems: 200
          items:
            type: object
            additionalProperties: false
            required: [ x_in, k_y_in_lbf_rad ]
            properties:
              name: { type: string }
              x_in:
                type: number
                description: "length, in in: x_m = x_in x 0.0254: strictly inside the body"
              k_y_in_lbf_rad:
                type: number
                minimum: 8.85074579133
                maximum: 8850745791330000
                description: "joint rotational stiffness, in in_lbf_rad: k_y_n_m_rad = k_y_in_lbf_rad x 0.11298482902761668: pitch-plane rotational stiffness"
              k_z_in_lbf_rad:
                type: number
                minimum: 8.85074579133
                maximum: 8850745791330000
                description: "joint rotational stiffness, in in_lbf_rad: k_z_n_m_rad = k_z_in_lbf_rad x 0.11298482902761668: yaw plane; default k_y_n_m_rad"
              slop_deg: { type: number, minimum: 0, maximum: 10, default: 0 }
              source: {}
        normal_force_distribution:
          type: object
          additionalProperties: false
          required: [ x_in, weight ]
          description: "relative weights of dC_N/dx at stations, scaled to C_Na. Absent: a nose lump at 1.4 d and a fin lump d/2 from the base, weighted to reproduce x_cp (reconstructed)."
          properties:
            x_in:
              type: array
              items: { type: number }
              description: "length, in in: x_m = x_in x 0.0254"
            weight:
              type: array
              items: { type: number, minimum: 0 }
            source: {}
        five_point_radius_in:
          type: number
          minimum: 0
          default: 0
          description: "length, in in: five_point_radius_m = five_point_radius_in x 0.0254: 0: half the reference diameter"
        trim_station_in:
          type: number
          minimum: 0
          default: 0
          description: "length, in in: trim_station_m = trim_station_in x 0.0254: where the C_m0 couple is applied"
        source: {}
      description: 'FlexStructure in US customary units (`"units": "us"`), generated from it with api/units_us.json.'
    FinsStructureUs:
      type: object
      additionalProperties: false
      required: [ root_chord_in, tip_chord_in, span_in, root_thickness_in, torque_box ]
      properties:
        root_chord_in:
          type: number
          minimum: 0.000393700787402
          maximum: 39370.0787402
          description: "length, in in: root_chord_m = root_chord_in x 0.0254"
        tip_chord_in:
          type: number
          minimum: 0
          maximum: 39370.0787402
          description: "length, in in: tip_chord_m = tip_chord_in x 0.0254"
        span_in:
          type: number
          minimum: 0.000393700787402
          maximum: 39370.0787402
          description: "length, in in: span_m = span_in x 0.0254"
        sweep_in:
          type: number
          minimum: -39370.0787402
          maximum: 39370.0787402
          default: 0
          description: "length, in in: sweep_m = sweep_in x 0.0254: leading-edge sweep distance"
        root_thickness_in:
          type: number
          minimum: 0.000393700787402
          maximum: 39370.0787402
          description: "length, in in: root_thickness_m = root_thickness_in x 0.0254"
        body_radius_in:
          type: number
          minimum: 0
          description: "length, in in: body_radius_m = body_radius_in x 0.0254: default: half the reference diameter"
        elastic_axis_chord_fraction: { type: number, minimum: 0, maximum: 1, default: 0.5 }
        shear_modulus_psf:
          type: number
          minimum: 0
          default: 0
          description: "pressure, in psf: shear_modulus_pa = shear_modulus_psf x 47.88025898033584: G for TN 4197 and, with cells, G J"
        cells:
          type: object
          additionalProperties: false
          required: [ cell_area_in2, walls ]
          properties:
            cell_area_in2:
              type: array
              maxItems: 20
              items: { type: number, exclusiveMinimum: 0 }
              description: "area, in in2: cell_area_m2 = cell_area_in2 x 0.00064516"
            walls:
              type: array
              maxItems: 100
              items:
                type: object
                additionalProperties: false
                required: [ length_in, thickness_in ]
                properties:
                  length_in:
                    type: number
                    minimum: 0.000393700787402
                    maximum: 39370.0787402
                    description: "length, in in: length_m = length_in x 0.0254"
                  thickness_in:
                    type: number
                    minimum: 0.000393700787402
                    maximum: 39370.0787402
                    description: "length, in in: thickness_m = thickness_in x 0.0254"
                  cell_a: { type: integer, minimum: 0, default: 0 }
                  cell_b: { type: integer, minimum: -1, default: -1, description: "-1: outer skin" }
        torque_box:
          type: object
          additionalProperties: false
          required: [ root_width_in, tip_width_in, root_depth_in, tip_depth_in, ei_root_lbf_in2 ]
          properties:
            root_width_in:
              type: number
              minimum: 0.000393700787402
              maximum: 39370.0787402
              description: "length, in in: root_width_m = root_width_in x 0.0254"
            tip_width_in:
              type: number
              minimum: 0.000393700787402
              maximum: 39370.0787402
              description: "length, in in: tip_width_m = tip_width_in x 0.0254"
            root_depth_in:
              type: number
              minimum: 0.000393700787402
              maximum: 39370.0787402
              description: "length, in in: root_depth_m = root_depth_in x 0.0254"
            tip_depth_in:
              type: number
              minimum: 0.000393700787402
              maximum: 39370.0787402
              description: "length, in in: tip_depth_m = tip_depth_in x 0.0254"
            gj_root_lbf_in2:
              type: number
              minimum: 348.454558714
              maximum: 348454558714000000
              description: "bending or torsional rigidity (EI, GJ), in lbf_in2: gj_root_n_m2 = gj_root_lbf_in2 x 0.0028698146573014637: required unless cells and shear_modulus_pa are given"
            ei_root_lbf_in2:
              type: number
              minimum: 348.454558714
              maximum: 348454558714000000
              description: "bending or torsional rigidity (EI, GJ), in lbf_in2: ei_root_n_m2 = ei_root_lbf_in2 x 0.0028698146573014637"
            elastic_axis_tip_in:
              type: number
              default: 0
              description: "length, in in: elastic_axis_tip_m = elastic_axis_tip_in x 0.0254: sets K_tb = K_bb X_EA,tip"
            source: {}
        source: {}
      description: 'FinsStructure in US customary units (`"units": "us"`), generated from it with api/units_us.json.'
    AsymmetriesUs:
      type: object
      additionalProperties: false
      description: 'Asymmetries in US customary units (`"units": "us"`), generated from it with api/units_us.json. Asymmetries: Fixed in the body; orientations are roll angles from +y toward +z.'
      properties:
        source: { description: free-form provenance }
        cg_offset_in:
          type: number
          minimum: 0
          maximum: 39.3700787402
          default: 0
          description: "length, in in: cg_offset_m = cg_offset_in x 0.0254"
        cg_offset_angle_deg: { type: number, default: 0 }
        c_m0: { type: number, minimum: -1, maximum: 1, default: 0 }
        c_m0_angle_deg:
          type: number
          default: 0
          description: direction of the static trim
        thrust_misalignment_deg: { type: number, minimum: 0, maximum: 10, default: 0 }
        thrust_misalignment_angle_deg: { type: number, default: 0 }
        nozzle_offset_in:
          type: number
          minimum: 0
          maximum: 39.3700787402
          default: 0
          description: "length, in in: nozzle_offset_m = nozzle_offset_in x 0.0254"
        nozzle_offset_angle_deg: { type: number, default: 0 }
    TrajectoryUs:
      description: |-
        Trajectory in US customary units (`"units": "us"`), generated from it with api/units_us.json. Trajectory: The flight path: a table against time (`TrajectoryTable`), or
        `{"generate": {...}}` (`TrajectoryGenerated`), the point-mass flight of
        /v1/trajectory. With `generate`, the vehicle gives no `mass` and no `propulsion`:
        they are filled from the stages (a 422 names `/vehicle/mass` if both are given),
        and the trajectory table is the generated flight from rail exit to the end event.
      oneOf:
        - $ref: "#/components/schemas/TrajectoryTableUs"
        - $ref: "#/components/schemas/TrajectoryGeneratedUs"
    TrajectoryTableUs:
      type: object
      additionalProperties: false
      required: [ time_s, velocity_ft_s ]
      description: 'TrajectoryTable in US customary units (`"units": "us"`), generated from it with api/units_us.json. TrajectoryTable: Either altitude_m (qbar and Mach from US76), or qbar_pa with mach, against time_s.'
      properties:
        source: { description: free-form provenance }
        time_s:
          $ref: "#/components/schemas/Series"
        velocity_ft_s:
          $ref: "#/components/schemas/Series"
          description: "speed, in ft_s: velocity_m_s = velocity_ft_s x 0.3048"
        altitude_ft:
          $ref: "#/components/schemas/Series"
          description: "altitude, in altitude_ft: altitude_m = altitude_ft x 0.3048"
        qbar_psf:
          $ref: "#/components/schemas/Series"
          items: { type: number, minimum: 0, maximum: 208854.342332 }
          description: "pressure, in psf: qbar_pa = qbar_psf x 47.88025898033584"
        mach:
          $ref: "#/components/schemas/Series"
    TrajectoryGeneratedUs:
      type: object
      additionalProperties: false
      required: [ generate ]
      properties:
        source: { description: free-form provenance }
        generate:
          $ref: "#/components/schemas/TrajectoryGenerateUs"
      description: 'TrajectoryGenerated in US customary units (`"units": "us"`), generated from it with api/units_us.json.'
    TrajectoryGenerateUs:
      type: object
      additionalProperties: false
      required: [ stages ]
      description: |-
        TrajectoryGenerate in US customary units (`"units": "us"`), generated from it with api/units_us.json. TrajectoryGenerate: Stack rule: each stage is a component of the vehicle with its own mass properties
        about its own c.g. (stations from the vehicle's nose tip); the last stage carries
        the payload. While a stage burns, its mass, I, Ix and x_cg go linearly in the
        fraction of its propellant consumed, from `loaded` to `burnt_out` (continuous
        across the burn); a stage is dropped at `separation_s` (the only jump). The stack
        is the parallel-axis sum of the attached stages. In the case's tables a jump is
        two rows 1e-6 s apart; the case's propulsion uses the nozzle of the last stage that
        never separates.
      properties:
        launch_elevation_deg: { type: number, exclusiveMinimum: 0, maximum: 90, default: 90 }
        rail_length_ft:
          type: number
          exclusiveMinimum: 0
          maximum: 3280.83989501
          default: 32.8083989501
          description: "launch rail length, in rail_length_ft: rail_length_m = rail_length_ft x 0.3048: the flight path is held at the launch elevation until this path length"
        launch_altitude_ft:
          type: number
          minimum: -1640.41994751
          maximum: 32808.3989501
          default: 0
          description: "altitude, in altitude_ft: launch_altitude_m = launch_altitude_ft x 0.3048: geometric altitude of the launcher above sea level"
        end:
          type: string
          enum: [ apogee, impact ]
          default: apogee
        max_time_s: { type: number, exclusiveMinimum: 0, maximum: 20000, default: 3000 }
        output_interval_s:
          type: number
          minimum: 0.001
          maximum: 100
          default: 0.5
          description: samples on this grid, plus every event; at most 20000 samples
        rtol:
          type: number
          minimum: 1e-12
          maximum: 0.001
          default: 1e-8
          description: CVODE relative tolerance (Adams)
        atol: { type: number, minimum: 1e-14, maximum: 1, default: 1e-8, description: CVODE absolute tolerance }
        model:
          type: object
          additionalProperties: false
          description: Switches for checking against closed forms; the defaults are the physics.
          properties:
            gravity:
              type: string
              enum: [ inverse_square, constant, none ]
              default: inverse_square
            atmosphere:
              type: string
              enum: [ us76, vacuum ]
              default: us76
            earth:
              type: string
              enum: [ spherical, flat ]
              default: spherical
        stages:
          type: array
          minItems: 1
          maxItems: 8
          items:
            $ref: "#/components/schemas/TrajectoryStageUs"
    TrajectoryStageUs:
      type: object
      additionalProperties: false
      required: [ loaded, burnt_out, nozzle_x_in ]
      description: |-
        TrajectoryStage in US customary units (`"units": "us"`), generated from it with api/units_us.json. TrajectoryStage: Thrust: `thrust_n` with `burn_time_s` (constant), or a `thrust` table (time since
        ignition from 0; burn time = its last time). Propellant flow: by default it follows
        the thrust and consumes exactly loaded - burnt_out. `specific_impulse_s`
        (mdot = T/(g0 Isp)) or `mass_flow_kg_s` (constant over the burn) fix the propellant
        themselves; `burnt_out.mass_kg` may then be omitted (derived), and if given must
        agree to 2% (the flow is then scaled to consume exactly loaded - burnt_out).
      properties:
        name: { type: string, maxLength: 80 }
        ignition_s: { type: number, minimum: 0, default: 0 }
        thrust_lbf:
          type: number
          exclusiveMinimum: 0
          maximum: 22480894.31
          description: "force, in lbf: thrust_n = thrust_lbf x 4.4482216152605"
        burn_time_s: { type: number, exclusiveMinimum: 0 }
        thrust:
          type: object
          additionalProperties: false
          required: [ time_s, thrust_lbf ]
          properties:
            time_s:
              $ref: "#/components/schemas/Series"
            thrust_lbf:
              $ref: "#/components/schemas/Series"
              items: { type: number, minimum: 0, maximum: 22480894.31 }
              description: "force, in lbf: thrust_n = thrust_lbf x 4.4482216152605"
        specific_impulse_s: { type: number, exclusiveMinimum: 0 }
        mass_flow_lbm_s:
          type: number
          exclusiveMinimum: 0
          description: "mass flow, in lbm_s: mass_flow_kg_s = mass_flow_lbm_s x 0.45359237"
        separation_s:
          type: number
          minimum: 0
          description: absolute time the stage is dropped, at or after its burnout; omit for the last stage
        loaded:
          $ref: "#/components/schemas/TrajectoryStageMassUs"
        burnt_out:
          $ref: "#/components/schemas/TrajectoryStageMassUs"
        nozzle_x_in:
          type: number
          minimum: 0
          maximum: 39370.0787402
          description: "length, in in: nozzle_x_m = nozzle_x_in x 0.0254: nozzle throat station from the nose tip"
    TrajectoryStageMassUs:
      type: object
      additionalProperties: false
      required: [ pitch_inertia_slug_ft2, roll_inertia_slug_ft2, x_cg_in ]
      description: 'TrajectoryStageMass in US customary units (`"units": "us"`), generated from it with api/units_us.json. TrajectoryStageMass: The stage as a component, about its own c.g.'
      properties:
        mass_lbm:
          type: number
          exclusiveMinimum: 0
          description: "mass, in lbm: mass_kg = mass_lbm x 0.45359237: required for loaded; see TrajectoryStage for burnt_out"
        pitch_inertia_slug_ft2:
          type: number
          exclusiveMinimum: 0
          description: "moment of inertia (slug ft^2 = lbf ft s^2), in slug_ft2: pitch_inertia_kg_m2 = pitch_inertia_slug_ft2 x 1.3558179483314003"
        roll_inertia_slug_ft2:
          type: number
          exclusiveMinimum: 0
          description: "moment of inertia (slug ft^2 = lbf ft s^2), in slug_ft2: roll_inertia_kg_m2 = roll_inertia_slug_ft2 x 1.3558179483314003"
        x_cg_in:
          type: number
          minimum: 0
          maximum: 39370.0787402
          description: "length, in in: x_cg_m = x_cg_in x 0.0254"
    ResonanceRequestUs:
      type: object
      additionalProperties: false
      required: [ vehicle, trajectory, units ]
      properties:
        units:
          type: string
          const: us
          description: this case is in US customary units
        vehicle:
          $ref: "#/components/schemas/VehicleUs"
        asymmetries:
          $ref: "#/components/schemas/AsymmetriesUs"
        trajectory:
          $ref: "#/components/schemas/TrajectoryUs"
        options:
          $ref: "#/components/schemas/ResonanceOptions"
      description: 'ResonanceRequest in US customary units (`"units": "us"`), generated from it with api/units_us.json.'
    CgToleranceRequestUs:
      type: object
      additionalProperties: false
      required: [ vehicle, trajectory, units ]
      properties:
        units:
          type: string
          const: us
          description: this case is in US customary units
        vehicle:
          $ref: "#/components/schemas/VehicleUs"
        asymmetries:
          $ref: "#/components/schemas/AsymmetriesUs"
        trajectory:
          $ref: "#/components/schemas/TrajectoryUs"
        options:
          $ref: "#/components/schemas/CgToleranceOptions"
      description: 'CgToleranceRequest in US customary units (`"units": "us"`), generated from it with api/units_us.json.'
    ContoursRequestUs:
      type: object
      additionalProperties: false
      required: [ vehicle, trajectory, options, units ]
      properties:
        units:
          type: string
          const: us
          description: this case is in US customary units
        vehicle:
          $ref: "#/components/schemas/VehicleUs"
        asymmetries:
          $ref: "#/components/schemas/AsymmetriesUs"
        trajectory:
          $ref: "#/components/schemas/TrajectoryUs"
        options:
          $ref: "#/components/schemas/ContoursOptions"
      description: 'ContoursRequest in US customary units (`"units": "us"`), generated from it with api/units_us.json.'
    LockInThresholdRequestUs:
      type: object
      additionalProperties: false
      required: [ vehicle, trajectory, units ]
      properties:
        units:
          type: string
          const: us
          description: this case is in US customary units
        vehicle:
          $ref: "#/components/schemas/VehicleUs"
        asymmetries:
          $ref: "#/components/schemas/AsymmetriesUs"
        trajectory:
          $ref: "#/components/schemas/TrajectoryUs"
        options:
          $ref: "#/components/schemas/LockInThresholdOptionsUs"
      description: 'LockInThresholdRequest in US customary units (`"units": "us"`), generated from it with api/units_us.json.'
    LockInThresholdOptionsUs:
      type: object
      additionalProperties: false
      properties:
        units:
          $ref: "#/components/schemas/ResultUnits"
        aero_model:
          type: string
          enum: [ auto, linear, nonlinear ]
          default: auto
        p_res_form:
          type: string
          enum: [ exact, seed ]
          default: exact
        orientations:
          type: integer
          minimum: 1
          maximum: 72
          default: 12
          description: evenly over 360 deg from the trim direction; not with orientations_deg
        orientations_deg:
          type: array
          items: { type: number, minimum: -360, maximum: 360 }
          minItems: 1
          maxItems: 72
          description: the orientations of the c.g. offset relative to the static trim direction
        relative_tolerance:
          type: number
          minimum: 0.0001
          maximum: 0.5
          default: 0.02
          description: the bisection stops when (threshold - below) <= relative_tolerance * threshold
        growth: { type: number, exclusiveMinimum: 1, maximum: 100, default: 2, description: the bracket's step ratio }
        max_offset_in:
          type: number
          exclusiveMinimum: 0
          maximum: 39.3700787402
          description: "length, in in: max_offset_m = max_offset_in x 0.0254: the bracket's upper end; default a quarter of the reference diameter"
        min_offset_in:
          type: number
          exclusiveMinimum: 0
          maximum: 39.3700787402
          description: "length, in in: min_offset_m = min_offset_in x 0.0254: the lower end when the first run locks in; default 1e-4 max_offset_m; at most max_offset_m"
        start_offset_in:
          type: [ number, "null" ]
          exclusiveMinimum: 0
          maximum: 39.3700787402
          default: null
          description: "length, in in: start_offset_m = start_offset_in x 0.0254: null: the steady tolerance, else max_offset_m / 64"
        alpha_t_limit_deg:
          type: [ number, "null" ]
          exclusiveMinimum: 0
          maximum: 90
          default: null
          description: "given: a run whose alpha_T reaches it fails (and stops there)"
        motion:
          type: object
          description: the options of every motion run, as /v1/motion's (MotionOptions) without hold_spin, alpha_t_limit_deg (set once, above), units, aero_model and p_res_form; output_interval_s defaults to the whole window
        cg_tolerance:
          type: object
          description: the /v1/cg-tolerance options (CgToleranceOptions) of the steady tolerance compared with, except aero_model and p_res_form
      description: 'LockInThresholdOptions in US customary units (`"units": "us"`), generated from it with api/units_us.json.'
    FlexRequestUs:
      type: object
      additionalProperties: false
      required: [ vehicle, trajectory, units ]
      description: "FlexRequest in US customary units (`\"units\": \"us\"`), generated from it with api/units_us.json. FlexRequest: `vehicle.structure` is required (FlexStructure); `vehicle.fin_structure` couples the fins to the body: the fin lump's lift is scaled by the fins' effectiveness in the elastic solve, and their losses enter dC_Na, dC_ma, dC_ld and dC_lp (correction.fins)."
      properties:
        units:
          type: string
          const: us
          description: this case is in US customary units
        vehicle:
          $ref: "#/components/schemas/VehicleUs"
        asymmetries:
          $ref: "#/components/schemas/AsymmetriesUs"
        trajectory:
          $ref: "#/components/schemas/TrajectoryUs"
        options:
          $ref: "#/components/schemas/FlexOptions"
    FinsRequestUs:
      type: object
      additionalProperties: false
      required: [ vehicle, trajectory, units ]
      description: 'FinsRequest in US customary units (`"units": "us"`), generated from it with api/units_us.json. FinsRequest: `vehicle.fin_structure` is required (FinsStructure).'
      properties:
        units:
          type: string
          const: us
          description: this case is in US customary units
        vehicle:
          $ref: "#/components/schemas/VehicleUs"
        asymmetries:
          $ref: "#/components/schemas/AsymmetriesUs"
        trajectory:
          $ref: "#/components/schemas/TrajectoryUs"
        options:
          type: object
          additionalProperties: false
          properties:
            units:
              $ref: "#/components/schemas/ResultUnits"
            aero_model:
              type: string
              enum: [ auto, linear, nonlinear ]
              default: auto
            p_res_form:
              type: string
              enum: [ exact, seed ]
              default: exact
            times_s:
              type: array
              maxItems: 10000
              items: { type: number }
              description: "default: every trajectory point"
            incidence_deg: { type: number, minimum: 0, maximum: 30, default: 1, description: for tip_twist_deg }
    TrajectoryRequestUs:
      type: object
      additionalProperties: false
      required: [ vehicle, trajectory, units ]
      description: 'TrajectoryRequest in US customary units (`"units": "us"`), generated from it with api/units_us.json. TrajectoryRequest: A case (CaseRequest) whose trajectory is `generate`; asymmetries are accepted and not used.'
      properties:
        units:
          type: string
          const: us
          description: this case is in US customary units
        vehicle:
          $ref: "#/components/schemas/VehicleUs"
        asymmetries:
          $ref: "#/components/schemas/AsymmetriesUs"
        trajectory:
          $ref: "#/components/schemas/TrajectoryGeneratedUs"
        options:
          type: object
          additionalProperties: false
          properties:
            units:
              $ref: "#/components/schemas/ResultUnits"
            include_case_tables:
              type: boolean
              default: false
              description: also return the trajectory, mass and propulsion tables the case form uses
            aero_model:
              type: string
              description: accepted (common option), not used
            p_res_form:
              type: string
              description: accepted (common option), not used
    AeroEstimateRequestUs:
      type: object
      additionalProperties: false
      description: 'AeroEstimateRequest in US customary units (`"units": "us"`), generated from it with api/units_us.json. AeroEstimateRequest: `geometry`, or a whole case (for example a bundled example) whose `vehicle.geometry` is used; the rest of the case is accepted and not used.'
      properties:
        units:
          type: string
          const: us
          description: this case is in US customary units
        geometry:
          $ref: "#/components/schemas/AeroGeometryUs"
        vehicle:
          type: object
          description: a case vehicle with `geometry` (AeroGeometry)
        asymmetries: { type: object, description: "accepted, not used" }
        trajectory: { type: object, description: "accepted, not used" }
        options:
          type: object
          additionalProperties: false
          properties:
            units:
              $ref: "#/components/schemas/ResultUnits"
            aero_model:
              type: string
              description: accepted (common option), not used
            p_res_form:
              type: string
              description: accepted (common option), not used
            mach:
              type: array
              items: { type: number, minimum: 0, maximum: 10 }
              minItems: 1
              maxItems: 200
              description: strictly increasing
              default: [ 0, 0.3, 0.6, 0.8, 0.9, 1.1, 1.3, 1.5, 2, 2.5, 3, 4, 5, 6 ]
            x_cg_in:
              type: number
              minimum: 0
              description: "length, in in: x_cg_m = x_cg_in x 0.0254: c.g. station for C_mq; without it C_mq is not estimated"
            altitude_ft:
              type: number
              minimum: -16404.1994751
              maximum: 328083.989501
              default: 0
              description: "altitude, in altitude_ft: altitude_m = altitude_ft x 0.3048: the altitude of the drag's Reynolds number (US76), with geometry.length_m"
            roll_model:
              type: string
              enum: [ strip_theory, openrocket_like ]
              default: strip_theory
              description: "strip_theory: the fin's own lift slope in roll forcing and damping (p_ss = V delta int c r dr / int c r^2 dr, the classical result; default, see README \"Roll model\"). openrocket_like: K_T(B) on the forcing and the 2-D section slope in the damping, as OpenRocket and a 6-DOF peer."
            interference:
              type: string
              enum: [ barrowman, slender_body ]
              default: barrowman
              description: "fin-body interference on the fins' normal force, tau = R/(s + R). barrowman: K_T(B) = 1 + tau (Barrowman 1967, as OpenRocket). slender_body: K_W(B) + K_B(W) = (1 + tau)^2 of slender-body theory (NACA Report 1307), with the lift carried over onto the body (docs/physics.md §11)"
            nonlinear:
              type: string
              enum: [ auto, on, off ]
              default: auto
              description: "the C_N/C_m tables with body lift; auto: when geometry.length_m is given"
            angles_deg:
              type: array
              items: { type: number, minimum: 0, maximum: 89 }
              maxItems: 100
              description: angles of the nonlinear tables, from 0, strictly increasing; default 0,1,2,3,4,5,6,8,10,12,15,20,25,30
            induced_roll:
              $ref: "#/components/schemas/InducedRollShape"
      required: [ units ]
    AeroGeometryUs:
      type: object
      additionalProperties: false
      required: [ reference_diameter_in, nose ]
      description: 'AeroGeometry in US customary units (`"units": "us"`), generated from it with api/units_us.json. AeroGeometry: Stations from the nose tip. The body tube between components carries no normal force at small angles (Barrowman); with length_m it carries body lift in the nonlinear tables.'
      properties:
        source: { description: free-form provenance }
        reference_diameter_in:
          type: number
          minimum: 0.0393700787402
          maximum: 3937.00787402
          description: "length, in in: reference_diameter_m = reference_diameter_in x 0.0254"
        length_in:
          type: number
          minimum: 0
          maximum: 39370.0787402
          default: 0
          description: "length, in in: length_m = length_in x 0.0254: body length, nose tip to base, for body lift and drag; 0: not given"
        roughness_in:
          type: number
          minimum: 0
          maximum: 0.393700787402
          default: 0.00236220472441
          description: "length, in in: roughness_m = roughness_in x 0.0254: surface roughness height for the skin friction (6e-5: regular paint; OpenRocket's finishes: rough 5e-4, unfinished 1.5e-4, smooth 2e-5, polished 2e-6)"
        launch_guides:
          type: array
          maxItems: 32
          description: launch lugs and rail buttons, for the drag only (a rail button as the solid lug of its frontal area)
          items:
            type: object
            additionalProperties: false
            required: [ outer_radius_in, length_in ]
            properties:
              outer_radius_in:
                type: number
                minimum: 0.0000393700787402
                maximum: 39.3700787402
                description: "length, in in: outer_radius_m = outer_radius_in x 0.0254"
              inner_radius_in:
                type: number
                minimum: 0
                default: 0
                description: "length, in in: inner_radius_m = inner_radius_in x 0.0254"
              length_in:
                type: number
                minimum: 0
                description: "length, in in: length_m = length_in x 0.0254"
              count: { type: integer, minimum: 1, maximum: 64, default: 1 }
        nose:
          type: object
          additionalProperties: false
          required: [ length_in ]
          properties:
            shape:
              type: string
              enum: [ ogive, cone, ellipsoid, power, parabolic, haack ]
              default: ogive
              description: "ogive: tangent ogive"
            shape_parameter:
              type: number
              minimum: 0
              maximum: 1
              description: "power exponent (0, 1] (default 0.5), parabolic K [0, 1], Haack C [0, 1/3] (0: von Karman)"
            length_in:
              type: number
              minimum: 0.000393700787402
              maximum: 39370.0787402
              description: "length, in in: length_m = length_in x 0.0254"
            base_diameter_in:
              type: number
              minimum: 0
              maximum: 39370.0787402
              default: 0
              description: "length, in in: base_diameter_m = base_diameter_in x 0.0254: 0: the reference diameter"
        transitions:
          type: array
          maxItems: 32
          items:
            type: object
            additionalProperties: false
            required: [ x_in, length_in, fore_diameter_in, aft_diameter_in ]
            description: conical shoulder or boattail
            properties:
              x_in:
                type: number
                minimum: 0
                maximum: 39370.0787402
                description: "length, in in: x_m = x_in x 0.0254: station of the fore end"
              length_in:
                type: number
                minimum: 0.000393700787402
                maximum: 39370.0787402
                description: "length, in in: length_m = length_in x 0.0254"
              fore_diameter_in:
                type: number
                minimum: 0
                maximum: 39370.0787402
                description: "length, in in: fore_diameter_m = fore_diameter_in x 0.0254"
              aft_diameter_in:
                type: number
                minimum: 0
                maximum: 39370.0787402
                description: "length, in in: aft_diameter_m = aft_diameter_in x 0.0254"
        fins:
          type: array
          maxItems: 8
          items:
            type: object
            additionalProperties: false
            required: [ root_chord_in, tip_chord_in, span_in, root_le_x_in ]
            description: a set of identical trapezoidal fins
            properties:
              count: { type: integer, minimum: 1, maximum: 16, default: 4 }
              root_chord_in:
                type: number
                minimum: 0.000393700787402
                maximum: 39370.0787402
                description: "length, in in: root_chord_m = root_chord_in x 0.0254"
              tip_chord_in:
                type: number
                minimum: 0
                maximum: 39370.0787402
                description: "length, in in: tip_chord_m = tip_chord_in x 0.0254"
              span_in:
                type: number
                minimum: 0.000393700787402
                maximum: 39370.0787402
                description: "length, in in: span_m = span_in x 0.0254: one fin, root to tip"
              sweep_in:
                type: number
                default: 0
                description: "length, in in: sweep_m = sweep_in x 0.0254: root leading edge to tip leading edge, along the axis"
              root_le_x_in:
                type: number
                minimum: 0
                maximum: 39370.0787402
                description: "length, in in: root_le_x_m = root_le_x_in x 0.0254"
              body_diameter_in:
                type: number
                minimum: 0
                maximum: 39370.0787402
                default: 0
                description: "length, in in: body_diameter_m = body_diameter_in x 0.0254: 0: the reference diameter"
              thickness_in:
                type: number
                minimum: 0
                maximum: 39.3700787402
                default: 0
                description: "length, in in: thickness_m = thickness_in x 0.0254: panel thickness, for the drag (0: no fin pressure drag)"
              cross_section:
                type: string
                enum: [ square, rounded, airfoil ]
                default: rounded
                description: edges, for the drag
    ChecksRequestUs:
      type: object
      additionalProperties: false
      required: [ vehicle, trajectory, criteria, units ]
      properties:
        units:
          type: string
          const: us
          description: this case is in US customary units
        vehicle:
          $ref: "#/components/schemas/VehicleUs"
        asymmetries:
          $ref: "#/components/schemas/AsymmetriesUs"
        trajectory:
          $ref: "#/components/schemas/TrajectoryUs"
        options:
          $ref: "#/components/schemas/CommonOptions"
          description: Options passed to every analysis the criteria run.
        criteria:
          type: array
          minItems: 1
          maxItems: 100
          items:
            $ref: "#/components/schemas/ChecksCriterionUs"
        analyses:
          type: object
          description: |
            Members added to the request of one analysis, keyed by its name (`motion`,
            `cg-tolerance`, `flex`, `fins/stiffness`, `monte-carlo`); its `options` are merged
            over the top-level options. Every key must be used by a criterion. Errors point here.
          additionalProperties: { type: object }
      description: 'ChecksRequest in US customary units (`"units": "us"`), generated from it with api/units_us.json.'
    ChecksCriterionUs:
      type: object
      additionalProperties: false
      required: [ kind ]
      description: |-
        ChecksCriterion in US customary units (`"units": "us"`), generated from it with api/units_us.json. ChecksCriterion: `max_alpha_t`: the peak total angle of attack of the motion run within
        [`from_s`, `to_s`] (default the whole run) is at most `max_alpha_t_deg`.
        `no_lock_in`: the motion run's lock-in verdict is `passes_through` or `no_resonance`.
        `cg_tolerance_margin`: the c.g. tolerance is at least `min_margin_factor` times
        `expected_cg_offset_m` (a design that never reaches resonance passes; so does one where
        no valid time holds an offset, `no_offset_holds_anywhere`, with its lock-in margin in the
        figures, and without any valid time it is unavailable); a `fragile_tolerance` is reported
        in the message and figures.
        `flex_cg_tolerance_margin`: the c.g. tolerance of the flexible vehicle (/v1/flex's
        RPM-FLEXCOR iteration, with the structure's bending and joint slop; its options under
        `analyses/flex`) is at least `min_margin_factor` times `expected_cg_offset_m`. The
        tolerance is that of pass `pass` (0 is the rigid vehicle, 1 the first corrected one)
        or, without `pass`, of the converged iteration: one that does not settle is
        unavailable, naming every pass's tolerance; divergence fails. The check's flex request
        iterates (`options.iterate` true; false is a 422) with a tolerance in metres (`delcg`
        or `cg_offset`), and stops at the pass named unless the design sets `max_passes`. This
        criterion reads `vehicle.structure`, so an envelope over `joint_count` answers with it.
        `fin_divergence_margin`: the fins' smallest divergence margin over the trajectory,
        q_div/qbar - 1 as /v1/fins/stiffness reports it, is at least `min_margin` (fins that
        cannot diverge pass).
        `max_lock_in_probability`: the Monte Carlo's (/v1/monte-carlo, its options under
        `analyses["monte-carlo"]`) upper bound of Wilson's interval at `confidence`, with every
        sample without a verdict counted as a lock-in, is at most `max_probability`.
      properties:
        kind:
          type: string
          enum: [ max_alpha_t, no_lock_in, cg_tolerance_margin, flex_cg_tolerance_margin, fin_divergence_margin, max_lock_in_probability, envelope_margin ]
        name:
          type: string
          maxLength: 200
          description: "shown in reports and JUnit; default: a description of the criterion"
        max_alpha_t_deg: { type: number, exclusiveMinimum: 0, maximum: 90, description: required for max_alpha_t }
        from_s:
          type: number
          description: "max_alpha_t window start (default: the start of the run)"
        to_s:
          type: number
          description: "max_alpha_t window end, > from_s (default: the end of the run)"
        expected_cg_offset_in:
          type: number
          exclusiveMinimum: 0
          description: "length, in in: expected_cg_offset_m = expected_cg_offset_in x 0.0254: required for cg_tolerance_margin and flex_cg_tolerance_margin"
        min_margin_factor: { type: number, minimum: 1, default: 1 }
        pass:
          type: integer
          minimum: 0
          maximum: 20
          description: "flex_cg_tolerance_margin: the pass of the RPM-FLEXCOR iteration whose tolerance is judged (0: the rigid vehicle); default: the converged iteration"
        min_margin:
          type: number
          minimum: 0
          default: 0.5
          description: "fin_divergence_margin: the least q_div/qbar - 1"
        min_margin_fraction:
          type: number
          minimum: 0
          maximum: 1
          description: "envelope_margin (required): the least fraction of its limit by which the flown value must be inside it"
        max_probability:
          type: number
          minimum: 0
          maximum: 1
          description: required for max_lock_in_probability
        confidence:
          type: number
          minimum: 0.5
          exclusiveMaximum: 1
          default: 0.95
          description: "max_lock_in_probability: the confidence level of the bound"
    EnvelopeRequestUs:
      type: object
      additionalProperties: false
      required: [ vehicle, trajectory, design, criterion, units ]
      properties:
        units:
          type: string
          const: us
          description: this case is in US customary units
        vehicle:
          $ref: "#/components/schemas/VehicleUs"
        asymmetries:
          $ref: "#/components/schemas/AsymmetriesUs"
        trajectory:
          $ref: "#/components/schemas/TrajectoryUs"
        options:
          $ref: "#/components/schemas/CommonOptions"
          description: Options passed to the analysis the criterion runs.
        design:
          description: One variable, or an array of one or two (two give a 2-D envelope).
          oneOf:
            - $ref: "#/components/schemas/EnvelopeVariableUs"
            - type: array
              minItems: 1
              maxItems: 2
              items:
                $ref: "#/components/schemas/EnvelopeVariableUs"
        criterion:
          $ref: "#/components/schemas/ChecksCriterionUs"
        evaluations_per_stage:
          type: integer
          minimum: 1
          maximum: 16
          default: 2
          description: |
            Evaluations of each bisection stage, spread over the open brackets (each at least
            one; one bracket with 2 is cut in thirds, with 3 in quarters), one shard each, so
            that as many workers evaluate a stage at once. The result depends on it, never on
            the workers that ran it. 1 is plain bisection (fewest runs on one worker).
        analyses:
          type: object
          description: "As in ChecksRequest (for example `motion: {options: {t_end_s: 60}}`)."
          additionalProperties: { type: object }
      description: 'EnvelopeRequest in US customary units (`"units": "us"`), generated from it with api/units_us.json.'
    EnvelopeVariableUs:
      type: object
      additionalProperties: false
      required: [ variable, from, to ]
      description: |-
        EnvelopeVariable in US customary units (`"units": "us"`), generated from it with api/units_us.json. EnvelopeVariable: `variable` is a JSON Pointer to a number of the case (`/vehicle/fins/cant_deg`; its
        value in the case is the nominal; `/vehicle/fins/count` takes integers; `from`, `to`
        and `tolerance` are in the unit of the field it names, and in a US case it names
        the field as the case spells it, `payload_mass_lbm`, `/vehicle/mass/x_cg_in/0`), or a
        structured change that keeps the case consistent:
        `payload_mass_kg`, the total mass of a payload at `station_m` of which `included_kg`
        is already in the case: the difference (with inertias m k^2 from the radii of
        gyration) joins the mass table's rows, the carrying stage's loaded and burnt-out
        properties (`stage`, default the last stage never dropped) and the structure's
        blocks by the parallel-axis theorem;
        `payload_length_m`, the forward body lengthened at the cut `station_m` (of which
        `included_m` is in the case): every station aft of the cut moves aft with the aft
        body's mass, the added section (`mass_per_length_kg_m`, a thin shell of
        `section_radius_m`) joins the body, and the c.p. moves with the lift aft of the cut
        (`forward_c_n_alpha_per_rad` stays);
        `joint_count`, the structure's joints, added at the middle of the longest bay (a copy
        of the nearest joint) or removed where two bays are shortest.
        A variable that changes only `vehicle.structure` (`joint_count`, a pointer into it)
        needs a criterion whose analysis reads the structure: `flex_cg_tolerance_margin` (the
        flexible vehicle's c.g. tolerance, /v1/flex). Every other check criterion runs the
        rigid vehicle, so such an envelope is a 422 at `variable` naming the criterion, not a
        flat answer.
        Integer variables (`joint_count`, `/vehicle/fins/count`) are JSON integers in the
        result and the CSV.
        At the nominal value a variable leaves the case bit for bit as given.
      properties:
        variable: { type: string, maxLength: 500 }
        from: { type: number }
        to: { type: number, description: "> from" }
        points:
          type: integer
          minimum: 2
          maximum: 201
          default: 9
          description: grid points, ends included
        tolerance:
          type: number
          exclusiveMinimum: 0
          description: "bracket width at which bisection stops (default (to - from) / 100; integers: adjacent values)"
        station_in:
          type: number
          minimum: 0
          description: "length, in in: station_m = station_in x 0.0254: payload_mass_kg and payload_length_m"
        included_lbm:
          type: number
          minimum: 0
          default: 0
          description: "mass, in lbm: included_kg = included_lbm x 0.45359237"
        included_in:
          type: number
          minimum: 0
          default: 0
          description: "length, in in: included_m = included_in x 0.0254"
        pitch_gyration_radius_in:
          type: number
          minimum: 0
          default: 0
          description: "length, in in: pitch_gyration_radius_m = pitch_gyration_radius_in x 0.0254"
        roll_gyration_radius_in:
          type: number
          minimum: 0
          default: 0
          description: "length, in in: roll_gyration_radius_m = roll_gyration_radius_in x 0.0254"
        stage: { type: integer, minimum: 0 }
        mass_per_length_lbm_in:
          type: number
          minimum: 0
          description: "mass per length, in lbm_in: mass_per_length_kg_m = mass_per_length_lbm_in x 17.857967322834646"
        section_radius_in:
          type: number
          minimum: 0
          description: "length, in in: section_radius_m = section_radius_in x 0.0254: default: half the reference diameter"
        forward_mass_lbm:
          type: number
          minimum: 0
          description: "mass, in lbm: forward_mass_kg = forward_mass_lbm x 0.45359237: default: the structure blocks forward of the cut"
        forward_x_cg_in:
          type: number
          minimum: 0
          description: "length, in in: forward_x_cg_m = forward_x_cg_in x 0.0254"
        forward_c_n_alpha_per_rad: { type: number, minimum: 0, default: 2 }
    MonteCarloRequestUs:
      type: object
      additionalProperties: false
      required: [ vehicle, trajectory, options, units ]
      properties:
        units:
          type: string
          const: us
          description: this case is in US customary units
        vehicle:
          $ref: "#/components/schemas/VehicleUs"
        asymmetries:
          $ref: "#/components/schemas/AsymmetriesUs"
        trajectory:
          $ref: "#/components/schemas/TrajectoryUs"
        options:
          $ref: "#/components/schemas/MonteCarloOptionsUs"
      description: 'MonteCarloRequest in US customary units (`"units": "us"`), generated from it with api/units_us.json.'
    MonteCarloOptionsUs:
      type: object
      additionalProperties: false
      required: [ dispersions ]
      description: "MonteCarloOptions in US customary units (`\"units\": \"us\"`), generated from it with api/units_us.json. MonteCarloOptions: The motion options of every run (as /v1/motion's, without hold_spin; output_interval_s defaults to the whole window), and the ensemble's."
      properties:
        units:
          $ref: "#/components/schemas/ResultUnits"
        aero_model:
          type: string
          enum: [ auto, linear, nonlinear ]
          default: auto
        p_res_form:
          type: string
          enum: [ exact, seed ]
          default: exact
        t_start_s: { type: number }
        t_end_s: { type: number }
        output_interval_s:
          type: number
          exclusiveMinimum: 0
          description: "default: the whole window (the verdict and peak come from the internal steps and refined events); min_p_over_p_res is taken on these rows"
        alpha_t_limit_deg: { type: number, exclusiveMinimum: 0, maximum: 90, default: 30 }
        lock_in_duration_s: { type: number, exclusiveMinimum: 0, default: 10 }
        lock_in_band: { type: number, exclusiveMinimum: 0, maximum: 0.5, default: 0.05 }
        initial:
          $ref: "#/components/schemas/MotionInitialState"
        accuracy: { type: number, minimum: 1e-12, maximum: 0.01, default: 0.000001 }
        integrator:
          $ref: "#/components/schemas/MotionIntegrator"
        dispersions:
          $ref: "#/components/schemas/DispersionsUs"
        samples: { type: integer, minimum: 1, maximum: 1000000, default: 1000 }
        seed: { type: integer, minimum: 0, maximum: 9007199254740991, default: 1 }
        sampling:
          type: string
          enum: [ random, sobol ]
          default: random
        shard_size: { type: integer, minimum: 1, maximum: 100000, default: 250, description: samples per shard }
        listed_samples:
          type: integer
          minimum: 0
          maximum: 10000
          default: 1000
          description: samples listed in the JSON result (the first by index); text/csv of the job gives every sample
        confidence: { type: number, minimum: 0.5, exclusiveMaximum: 1, default: 0.95 }
        exceedance_alpha_t_deg:
          type: number
          exclusiveMinimum: 0
          maximum: 90
          description: "default: alpha_t_limit_deg; at most that (every run stops there)"
    DispersionsUs:
      type: object
      additionalProperties: false
      properties:
        cg_offset:
          $ref: "#/components/schemas/VectorDispersionMUs"
        thrust_misalignment:
          $ref: "#/components/schemas/VectorDispersionDeg"
        nozzle_offset:
          $ref: "#/components/schemas/VectorDispersionMUs"
        c_m0:
          $ref: "#/components/schemas/VectorDispersionPlain"
        fin_cant:
          type: object
          additionalProperties: false
          required: [ misalignment, trim_c_m0_per_deg ]
          description: "Per fin: the roll drive follows the mean cant; uneven cants add C_m0 along each fin's normal force (docs/physics.md §12)."
          properties:
            mean_cant:
              $ref: "#/components/schemas/DistributionDeg"
            misalignment:
              $ref: "#/components/schemas/DistributionDeg"
            trim_c_m0_per_deg:
              type: number
              minimum: -1
              maximum: 1
              description: C_m0 of one degree of one fin's misalignment
        mass_scale:
          $ref: "#/components/schemas/DistributionPlain"
        pitch_inertia_scale:
          $ref: "#/components/schemas/DistributionPlain"
        roll_inertia_scale:
          $ref: "#/components/schemas/DistributionPlain"
        x_cg_scale:
          $ref: "#/components/schemas/DistributionPlain"
        c_n_alpha_scale:
          $ref: "#/components/schemas/DistributionPlain"
        c_l_delta_scale:
          $ref: "#/components/schemas/DistributionPlain"
        c_lp_scale:
          $ref: "#/components/schemas/DistributionPlain"
        x_cp_scale:
          $ref: "#/components/schemas/DistributionPlain"
      description: 'Dispersions in US customary units (`"units": "us"`), generated from it with api/units_us.json.'
    VectorDispersionMUs:
      type: object
      additionalProperties: false
      description: "VectorDispersionM in US customary units (`\"units\": \"us\"`), generated from it with api/units_us.json. VectorDispersionM: A lateral offset (m). Either magnitude with orientation (default uniform over 0-360 deg), or y and z; added to the case's own."
      properties:
        magnitude:
          $ref: "#/components/schemas/DistributionMUs"
        orientation:
          $ref: "#/components/schemas/DistributionDeg"
        y:
          $ref: "#/components/schemas/DistributionMUs"
        z:
          $ref: "#/components/schemas/DistributionMUs"
    DistributionMUs:
      type: object
      additionalProperties: false
      required: [ distribution ]
      description: 'DistributionM in US customary units (`"units": "us"`), generated from it with api/units_us.json. DistributionM: A length distribution (m).'
      properties:
        distribution:
          type: string
          enum: [ normal, uniform, fixed ]
        mean_in:
          type: number
          description: "length, in in: mean_m = mean_in x 0.0254: normal"
        sigma_in:
          type: number
          minimum: 0
          description: "length, in in: sigma_m = sigma_in x 0.0254: normal"
        lower_in:
          type: number
          description: "length, in in: lower_m = lower_in x 0.0254: normal: truncated below here"
        upper_in:
          type: number
          description: "length, in in: upper_m = upper_in x 0.0254: normal: truncated above here"
        low_in:
          type: number
          description: "length, in in: low_m = low_in x 0.0254: uniform"
        high_in:
          type: number
          description: "length, in in: high_m = high_in x 0.0254: uniform; at least low"
        value_in:
          type: number
          description: "length, in in: value_m = value_in x 0.0254: fixed"
    # ---- END US customary request schemas
    CaseUnits:
      type: string
      enum: [si]
      default: si
      description: |
        The unit system the case is written in. `si` (the default): the field names end in
        SI units (`_m`, `_kg`, `_kg_m2`, `_n`, `_pa`, `_m_s`). A case written in US customary
        units says `"units": "us"` and follows the `...Us` twin of its request schema, where
        each dimensional field has its US spelling (`reference_diameter_in`, `mass_lbm`,
        `thrust_lbf`, `pitch_inertia_slug_ft2`, `qbar_psf`, `altitude_ft`); it is converted
        into this SI case once, on arrival (api/units_us.json is the one table). A field in
        the other system than the case declares is a 422 naming it as written.
    ResultUnits:
      type: string
      enum: [si, us]
      description: |
        The unit system of the results (default: the case's `units`). An `Accept-Units: si|us`
        request header overrides it for that reply. In `us`, every dimensional field of the
        result (JSON and CSV) is renamed to its US spelling by the same table and converted,
        and `provenance.units` is `us`. SVG plots are drawn in SI.
    Job:
      type: object
      required: [id, analysis, state, progress, created_at, request_sha256, partial, links]
      properties:
        id: {type: string, pattern: '^[0-9a-f]{32}$'}
        analysis: {type: string, description: 'the analysis name, e.g. contours'}
        state: {type: string, enum: [queued, running, succeeded, failed, cancelled]}
        progress:
          type: object
          required: [done, total]
          description: shards (units of work) finished and in all
          properties:
            done: {type: integer, minimum: 0}
            total: {type: integer, minimum: 1}
            work:
              type: object
              required: [unit, done, total]
              description: 'the work of the finished shards in the analysis''s own unit (motion runs of a bisection, samples of a Monte Carlo), for analyses that count one; persisted with each shard, so it survives a restart'
              properties:
                unit: {type: string, enum: [runs, samples]}
                done: {type: integer, minimum: 0}
                total: {type: [integer, 'null'], minimum: 0, description: 'null when not known in advance (a bisection''s runs)'}
        created_at: {type: string, format: date-time}
        started_at: {type: [string, 'null'], format: date-time}
        finished_at: {type: [string, 'null'], format: date-time}
        request_sha256: {type: string, pattern: '^[0-9a-f]{64}$', description: SHA-256 of the canonical request}
        partial: {type: boolean, description: 'the result lacks some shards (cancelled, or failed at the wall-clock or interruption limit)'}
        run_s: {type: number, minimum: 0, description: 'wall seconds spent running, summed over every server process that ran it: live while it runs, else as of its last finished shard (or its finish); --job-wall-limit-s applies to this sum'}
        interruptions: {type: integer, minimum: 0, description: 'shard runs of this job lost to a server that stopped without a clean shutdown (a crash, SIGKILL) while running them; when one shard has been lost --job-max-interruptions times (default 3), the job fails instead of running it again. A SIGTERM drain is not counted.'}
        error:
          description: the failure, in problem form; null unless failed
          oneOf:
            - {type: 'null'}
            - {$ref: '#/components/schemas/Problem'}
        idempotency_key: {type: string}
        links:
          type: object
          properties:
            self: {type: string}
            result: {type: string}
    JobList:
      type: object
      required: [jobs, next_cursor]
      properties:
        jobs: {type: array, items: {$ref: '#/components/schemas/Job'}}
        next_cursor: {type: [string, 'null'], description: pass as `cursor` for the next page; null on the last}
    ExampleList:
      type: object
      required: [examples]
      properties:
        examples:
          type: array
          items:
            type: object
            required: [name, analyses, href]
            properties:
              name: {type: string}
              analyses: {type: array, items: {type: string}}
              href: {type: string}
    Problem:
      type: object
      required: [type, title, status, detail]
      properties:
        type: {type: string}
        title: {type: string}
        status: {type: integer}
        detail: {type: string}
        request_id: {type: string, description: 'the X-Request-Id of the request, under which the server log explains a 500'}
        errors:
          type: array
          items:
            type: object
            required: [detail]
            description: one offending place, named by `pointer` (in the body), `header` or `parameter` (in the query or path)
            properties:
              pointer: {type: string, description: JSON Pointer into the request body}
              header: {type: string, description: the name of the offending header}
              parameter: {type: string, description: the name of the offending query or path parameter}
              detail: {type: string}
    Provenance:
      type: object
      properties:
        service: {type: string}
        service_version: {type: string}
        analysis: {type: string}
        case_name: {type: string, description: "the vehicle's name (vehicle.name), named on every plot; empty when the request has none"}
        request_sha256: {type: string, pattern: '^[0-9a-f]{64}$'}
        model_variant: {type: string, enum: [linear, nonlinear]}
        options: {type: object, description: 'the options used, with defaults filled in'}
        warnings: {type: array, items: {type: string}}
        partial: {type: boolean, description: true for a cancelled job's partial result}
    Result:
      type: object
      required: [provenance]
      properties:
        provenance: {$ref: '#/components/schemas/Provenance'}
      additionalProperties: true
    CaseRequest:
      type: object
      description: A case as the bundled examples give it, accepted as it is by the analyses its example lists; each analysis's request adds that analysis's options.
      additionalProperties: false
      required: [vehicle, trajectory]
      properties:
        units: {$ref: '#/components/schemas/CaseUnits'}
        vehicle: {$ref: '#/components/schemas/Vehicle'}
        asymmetries: {$ref: '#/components/schemas/Asymmetries'}
        trajectory: {$ref: '#/components/schemas/Trajectory'}
        options: {$ref: '#/components/schemas/CommonOptions'}
    CommonOptions:
      type: object
      description: Options every analysis shares; each analysis adds its own (see its section).
      properties:
        units: {$ref: '#/components/schemas/ResultUnits'}
        aero_model:
          type: string
          enum: [auto, linear, nonlinear]
          default: auto
          description: '`auto` uses the nonlinear and induced tables when the vehicle has any.'
        p_res_form:
          type: string
          enum: [exact, seed]
          default: exact
          description: '`exact`: p_res = omega / sqrt(1 - Ix/I). `seed`: p_res = omega.'
        plots:
          type: boolean
          default: false
          description: |
            true: the JSON result also carries `plots: {svg: "<svg ...>"}`, the same document
            `Accept: image/svg+xml` returns (analyses without plots add a warning instead).
            Echoed in provenance only when true.
    ResonanceRequest:
      type: object
      additionalProperties: false
      required: [vehicle, trajectory]
      properties:
        units: {$ref: '#/components/schemas/CaseUnits'}
        vehicle: {$ref: '#/components/schemas/Vehicle'}
        asymmetries: {$ref: '#/components/schemas/Asymmetries'}
        trajectory: {$ref: '#/components/schemas/Trajectory'}
        options: {$ref: '#/components/schemas/ResonanceOptions'}
    ResonanceOptions:
      type: object
      additionalProperties: false
      properties:
        units: {$ref: '#/components/schemas/ResultUnits'}
        aero_model: {type: string, enum: [auto, linear, nonlinear], default: auto}
        p_res_form: {type: string, enum: [exact, seed], default: exact}
        times_s:
          description: time points (within the trajectory); null or absent for every trajectory point
          oneOf: [{$ref: '#/components/schemas/Series'}, {type: 'null'}]
        spin:
          type: string
          enum: [resonance, steady_roll]
          default: resonance
          description: the held spin, p_res(t) in the sense of the fin-driven spin, or p_ss(t)
        nonlinear_method: {type: string, enum: [both, newton, seed], default: both}
        derivative_step_s: {type: number, exclusiveMinimum: 0, maximum: 100, default: 0.01, description: central difference for pdot}
        sweep_end_ratio: {type: number, exclusiveMinimum: 1, maximum: 10, default: 1.6, description: 'continuation from p = 0 to this times max(|p|, p_res)'}
        newton:
          type: object
          additionalProperties: false
          properties:
            tolerance: {type: number, exclusiveMinimum: 0, maximum: 0.001, default: 1.0e-12, description: 'on the scaled residual, relative to the forcing'}
            max_iterations: {type: integer, minimum: 1, maximum: 1000, default: 60}
        continuation:
          type: object
          additionalProperties: false
          properties:
            step_max: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.02, description: 'largest arclength step in (alpha_T / scale, p / omega)'}
            max_steps: {type: integer, minimum: 10, maximum: 200000, default: 20000}
            alpha_max_deg: {type: number, exclusiveMinimum: 0, maximum: 90, default: 57.29577951308232}
        response_curve:
          description: the whole traced curve alpha_T(p) at one time (any model; Newton continuation from p = 0); null for none
          oneOf:
            - type: 'null'
            - type: object
              additionalProperties: false
              required: [time_s]
              properties:
                time_s: {type: number}
                p_end_ratio: {type: number, exclusiveMinimum: 0, maximum: 10, default: 2, description: the curve ends at this times p_res}
    ResonancePeak:
      type: [object, 'null']
      properties:
        p_deg_s: {type: number}
        p_over_omega: {type: number}
        alpha_t_deg: {type: number}
        phase_deg: {type: [number, 'null']}
        amplification: {type: [number, 'null']}
    ResonanceFold:
      type: object
      properties:
        p_deg_s: {type: number}
        alpha_t_deg: {type: number}
    ResonancePoint:
      type: object
      required: [time_s, status, message]
      properties:
        time_s: {type: number}
        status: {type: string, enum: [ok, no_aerodynamics, statically_unstable, not_converged]}
        message: {type: string}
        omega_deg_s: {type: number}
        p_res_deg_s: {type: number}
        p_ss_deg_s: {type: [number, 'null']}
        p_over_p_res: {type: [number, 'null']}
        p_deg_s: {type: number, description: the held spin}
        pdot_deg_s2: {type: number}
        alpha_st_deg: {type: number, description: '|xi_st|, the static trim (C_m0/|C_ma|; without C_m0, the trim at p = 0)'}
        alpha_ss_deg: {type: [number, 'null'], description: 'the steady trim (nonlinear: the first root)'}
        phase_deg: {type: [number, 'null'], description: 'arg(xi_ss / xi_st)'}
        amplification: {type: [number, 'null']}
        roots:
          type: array
          description: nonlinear only; every steady trim at the held spin, with its branch (0 from p = 0, +1 per fold)
          items:
            type: object
            properties:
              alpha_t_deg: {type: number}
              phase_deg: {type: [number, 'null']}
              amplification: {type: [number, 'null']}
              branch: {type: integer}
        folds: {type: array, items: {$ref: '#/components/schemas/ResonanceFold'}}
        peak: {$ref: '#/components/schemas/ResonancePeak'}
        continuation_status: {type: string, enum: [complete, start_failed, step_too_small, max_steps, alpha_limit]}
        seed:
          type: [object, 'null']
          description: "the seed's p1/p2 point B (reconstructed)"
          properties:
            status: {type: string, enum: [ok, no_aerodynamics, statically_unstable, negative_damping, no_forcing, no_intersection]}
            message: {type: string}
            alpha_p_deg: {type: [number, 'null']}
            p_deg_s: {type: [number, 'null']}
            p_over_omega: {type: [number, 'null']}
            omega_secant_deg_s: {type: [number, 'null']}
            damping_b_per_s: {type: [number, 'null']}
            amplification: {type: [number, 'null']}
    ResonanceResult:
      type: object
      required: [status, message, model, points, provenance]
      properties:
        status: {type: string, enum: [ok, incomplete], description: incomplete when some point has no trim}
        message: {type: string}
        model: {type: string, enum: [linear, nonlinear]}
        points: {type: array, items: {$ref: '#/components/schemas/ResonancePoint'}}
        response_curve:
          type: [object, 'null']
          properties:
            time_s: {type: number}
            status: {type: string}
            continuation_status: {type: string}
            message: {type: string}
            omega_deg_s: {type: number}
            p_res_deg_s: {type: number}
            folds: {type: array, items: {$ref: '#/components/schemas/ResonanceFold'}}
            peak: {$ref: '#/components/schemas/ResonancePeak'}
            points:
              type: object
              properties:
                p_deg_s: {type: array, items: {type: number}}
                alpha_t_deg: {type: array, items: {type: number}}
                phase_deg: {type: array, items: {type: [number, 'null']}}
                branch: {type: array, items: {type: integer}}
        provenance: {$ref: '#/components/schemas/Provenance'}
    ContoursRequest:
      type: object
      additionalProperties: false
      required: [vehicle, trajectory, options]
      properties:
        units: {$ref: '#/components/schemas/CaseUnits'}
        vehicle: {$ref: '#/components/schemas/Vehicle'}
        asymmetries: {$ref: '#/components/schemas/Asymmetries'}
        trajectory: {$ref: '#/components/schemas/Trajectory'}
        options: {$ref: '#/components/schemas/ContoursOptions'}
    ContoursOptions:
      type: object
      additionalProperties: false
      required: [sweep]
      properties:
        units: {$ref: '#/components/schemas/ResultUnits'}
        aero_model: {type: string, enum: [auto, linear, nonlinear], default: auto, description: 'with variants absent: rigid_linear, plus rigid_nonlinear when this resolves to nonlinear'}
        p_res_form: {type: string, enum: [exact, seed], default: exact}
        sweep:
          type: object
          additionalProperties: false
          description: 'either values, or from/to/count (evenly spaced)'
          properties:
            parameter: {type: string, enum: [c_m0, thrust_misalignment_deg], default: c_m0}
            values: {type: array, items: {type: number}, minItems: 2, maxItems: 500, description: "strictly increasing magnitudes: C_m0 in [0, 1], or degrees in [0, 10]"}
            from: {type: number}
            to: {type: number}
            count: {type: integer, minimum: 2, maximum: 500, default: 21}
        variants:
          type: array
          items: {type: string, enum: [rigid_linear, rigid_nonlinear, elastic]}
          minItems: 1
          maxItems: 3
          description: the first is the reference for intercept changes
        flexcor:
          type: object
          additionalProperties: false
          description: 'the elastic variant''s FLEXCOR model and RPM-FLEXCOR passes, as in /v1/flex''s options (a 422 without the elastic variant)'
          properties:
            min_elements: {type: integer, minimum: 4, maximum: 400, default: 60, description: 'as /v1/flex: the mesh may have at most 400 elements'}
            elastic_modes: {type: integer, minimum: 0, maximum: 200, default: 40}
            slop: {type: boolean, default: true}
            centrifugal: {type: boolean, default: true}
            aero_stiffness: {type: boolean, default: true}
            follower_thrust: {type: boolean, default: true}
            geometric_stiffness: {type: boolean, default: false}
            max_slop_iterations: {type: integer, minimum: 1, maximum: 10000, default: 50}
            max_passes: {type: integer, minimum: 1, maximum: 20, default: 10}
            convergence_fraction: {type: number, minimum: 1.0e-9, maximum: 1, default: 0.05}
            relaxation: {type: number, exclusiveMinimum: 0, maximum: 1, default: 1}
        cg_tolerance:
          type: object
          description: the /v1/cg-tolerance options (CgToleranceOptions) except aero_model and p_res_form
        verify:
          type: object
          additionalProperties: false
          properties:
            enabled: {type: boolean, default: false}
            mode: {type: string, enum: [runs, threshold], default: runs, description: '`runs`: two motion runs at inside_factor and outside_factor times the allowable offset; `threshold`: the dynamic lock-in threshold of /v1/lock-in-threshold at each point (at the orientation and on the family member that set it, from the allowable offset), reported as `threshold` and drawn as the dynamic contour beside the steady one'}
            inside_factor: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.8}
            outside_factor: {type: number, minimum: 1, maximum: 100, default: 1.2}
            output_interval_s: {type: number, exclusiveMinimum: 0, maximum: 100, default: 0.5}
            threshold:
              type: object
              description: 'mode threshold only: the search options of /v1/lock-in-threshold (relative_tolerance, growth, max_offset_m, min_offset_m, start_offset_m, alpha_t_limit_deg, motion)'
    ContoursResult:
      type: object
      properties:
        status: {type: string, enum: [completed, partial]}
        message: {type: string}
        parameter: {type: string, enum: [c_m0, thrust_misalignment_deg]}
        magnitudes_done: {type: integer}
        contours:
          type: object
          description: 'per variant, one point per magnitude: magnitude, dcg_allow_m (null when no offset holds or no resonance), status, time_s and gamma_deg and cg_orientation_deg that set it, point_status, and verification runs [{factor, dcg_m, status, verdict, peak_alpha_t_deg, time_near_resonance_s}]'
          additionalProperties: {type: array, items: {type: object}}
        intercepts:
          type: object
          description: per variant, the magnitude where dcg_allow reaches 0 (null inside the sweep)
          additionalProperties: {type: [number, 'null']}
        intercept_changes:
          type: array
          items:
            type: object
            properties:
              variant: {type: string}
              reference: {type: string}
              intercept_change_percent: {type: [number, 'null']}
        provenance: {$ref: '#/components/schemas/Provenance'}
    LockInThresholdRequest:
      type: object
      additionalProperties: false
      required: [vehicle, trajectory]
      properties:
        units: {$ref: '#/components/schemas/CaseUnits'}
        vehicle: {$ref: '#/components/schemas/Vehicle'}
        asymmetries: {$ref: '#/components/schemas/Asymmetries'}
        trajectory: {$ref: '#/components/schemas/Trajectory'}
        options: {$ref: '#/components/schemas/LockInThresholdOptions'}
    LockInThresholdOptions:
      type: object
      additionalProperties: false
      properties:
        units: {$ref: '#/components/schemas/ResultUnits'}
        aero_model: {type: string, enum: [auto, linear, nonlinear], default: auto}
        p_res_form: {type: string, enum: [exact, seed], default: exact}
        orientations: {type: integer, minimum: 1, maximum: 72, default: 12, description: 'evenly over 360 deg from the trim direction; not with orientations_deg'}
        orientations_deg:
          type: array
          items: {type: number, minimum: -360, maximum: 360}
          minItems: 1
          maxItems: 72
          description: the orientations of the c.g. offset relative to the static trim direction
        relative_tolerance: {type: number, minimum: 1.0e-4, maximum: 0.5, default: 0.02, description: 'the bisection stops when (threshold - below) <= relative_tolerance * threshold'}
        growth: {type: number, exclusiveMinimum: 1, maximum: 100, default: 2, description: the bracket's step ratio}
        max_offset_m: {type: number, exclusiveMinimum: 0, maximum: 1, description: 'the bracket''s upper end; default a quarter of the reference diameter'}
        min_offset_m: {type: number, exclusiveMinimum: 0, maximum: 1, description: 'the lower end when the first run locks in; default 1e-4 max_offset_m; at most max_offset_m'}
        start_offset_m: {type: [number, 'null'], exclusiveMinimum: 0, maximum: 1, default: null, description: 'null: the steady tolerance, else max_offset_m / 64'}
        alpha_t_limit_deg: {type: [number, 'null'], exclusiveMinimum: 0, maximum: 90, default: null, description: 'given: a run whose alpha_T reaches it fails (and stops there)'}
        motion:
          type: object
          description: 'the options of every motion run, as /v1/motion''s (MotionOptions) without hold_spin, alpha_t_limit_deg (set once, above), units, aero_model and p_res_form; output_interval_s defaults to the whole window'
        cg_tolerance:
          type: object
          description: the /v1/cg-tolerance options (CgToleranceOptions) of the steady tolerance compared with, except aero_model and p_res_form
    LockInThresholdResult:
      type: object
      properties:
        status: {type: string, enum: [completed, partial]}
        message: {type: string}
        steady:
          type: object
          description: 'the /v1/cg-tolerance result summarized: status, message, tolerance_m (null without one), time_s, cg_orientation_deg, cg_orientation_relative_deg (from the trim direction), point_status, window'
        reference:
          type: object
          description: 'time_s (the steady tolerance''s time, else the nominal crossing, else the window''s start) and trim_direction_deg there'
        worst:
          type: [object, 'null']
          description: 'the orientation with the lowest threshold: index, orientation_deg, cg_orientation_deg, threshold_m, status, ratio_to_steady, below_steady'
        steady_is_conservative: {type: [boolean, 'null'], description: 'no orientation''s threshold lies below the steady tolerance'}
        orientations:
          type: array
          items:
            type: object
            properties:
              index: {type: integer}
              orientation_deg: {type: number, description: from the trim direction}
              cg_orientation_deg: {type: number, description: 'absolute, from +y toward +z'}
              status: {type: string, enum: [found, no_lock_in_below, locked_at_minimum, integrator_failed, cancelled]}
              message: {type: string}
              threshold_m: {type: [number, 'null'], description: 'the smallest offset seen to fail (lock in, or reach the alpha_T limit)'}
              below_m: {type: [number, 'null'], description: the largest offset seen to pass}
              ratio_to_steady: {type: [number, 'null']}
              below: {type: [object, 'null'], description: the run at below_m}
              above: {type: [object, 'null'], description: the run at threshold_m}
              below_steady: {type: [object, 'null'], description: 'threshold below the steady tolerance (or none to compare): time_s, in_window, steady_dcg_m, point_status, message'}
              start_offset_m: {type: number}
              run_count: {type: integer}
              max_runs: {type: integer, description: the stated cap on this search's runs}
              runs:
                type: array
                description: 'every run, in order: dcg_m, status, verdict, fails, peak_alpha_t_deg, time_near_resonance_s, min_p_over_p_res, lock_in_start_s, stop_s, end_p_over_p_res, held_below, steps, message'
                items: {type: object}
        runs: {type: integer, description: motion runs over every orientation}
        integrator_steps: {type: integer}
        warnings: {type: array, items: {type: string}}
        provenance: {$ref: '#/components/schemas/Provenance'}
    MonteCarloRequest:
      type: object
      additionalProperties: false
      required: [vehicle, trajectory, options]
      properties:
        units: {$ref: '#/components/schemas/CaseUnits'}
        vehicle: {$ref: '#/components/schemas/Vehicle'}
        asymmetries: {$ref: '#/components/schemas/Asymmetries'}
        trajectory: {$ref: '#/components/schemas/Trajectory'}
        options: {$ref: '#/components/schemas/MonteCarloOptions'}
    MonteCarloOptions:
      type: object
      additionalProperties: false
      required: [dispersions]
      description: 'The motion options of every run (as /v1/motion''s, without hold_spin; output_interval_s defaults to the whole window), and the ensemble''s.'
      properties:
        units: {$ref: '#/components/schemas/ResultUnits'}
        aero_model: {type: string, enum: [auto, linear, nonlinear], default: auto}
        p_res_form: {type: string, enum: [exact, seed], default: exact}
        t_start_s: {type: number}
        t_end_s: {type: number}
        output_interval_s: {type: number, exclusiveMinimum: 0, description: 'default: the whole window (the verdict and peak come from the internal steps and refined events); min_p_over_p_res is taken on these rows'}
        alpha_t_limit_deg: {type: number, exclusiveMinimum: 0, maximum: 90, default: 30}
        lock_in_duration_s: {type: number, exclusiveMinimum: 0, default: 10}
        lock_in_band: {type: number, exclusiveMinimum: 0, maximum: 0.5, default: 0.05}
        initial: {$ref: '#/components/schemas/MotionInitialState'}
        accuracy: {type: number, minimum: 1.0e-12, maximum: 1.0e-2, default: 1.0e-6}
        integrator: {$ref: '#/components/schemas/MotionIntegrator'}
        dispersions: {$ref: '#/components/schemas/Dispersions'}
        samples: {type: integer, minimum: 1, maximum: 1000000, default: 1000}
        seed: {type: integer, minimum: 0, maximum: 9007199254740991, default: 1}
        sampling: {type: string, enum: [random, sobol], default: random}
        shard_size: {type: integer, minimum: 1, maximum: 100000, default: 250, description: samples per shard}
        listed_samples: {type: integer, minimum: 0, maximum: 10000, default: 1000, description: 'samples listed in the JSON result (the first by index); text/csv of the job gives every sample'}
        confidence: {type: number, minimum: 0.5, exclusiveMaximum: 1, default: 0.95}
        exceedance_alpha_t_deg: {type: number, exclusiveMinimum: 0, maximum: 90, description: 'default: alpha_t_limit_deg; at most that (every run stops there)'}
    DistributionM:
      type: object
      additionalProperties: false
      required: [distribution]
      description: 'A length distribution (m).'
      properties:
        distribution: {type: string, enum: [normal, uniform, fixed]}
        mean_m: {type: number, description: normal}
        sigma_m: {type: number, minimum: 0, description: normal}
        lower_m: {type: number, description: 'normal: truncated below here'}
        upper_m: {type: number, description: 'normal: truncated above here'}
        low_m: {type: number, description: uniform}
        high_m: {type: number, description: 'uniform; at least low'}
        value_m: {type: number, description: fixed}
    DistributionDeg:
      type: object
      additionalProperties: false
      required: [distribution]
      description: 'An angle distribution (deg).'
      properties:
        distribution: {type: string, enum: [normal, uniform, fixed]}
        mean_deg: {type: number, description: normal}
        sigma_deg: {type: number, minimum: 0, description: normal}
        lower_deg: {type: number, description: 'normal: truncated below here'}
        upper_deg: {type: number, description: 'normal: truncated above here'}
        low_deg: {type: number, description: uniform}
        high_deg: {type: number, description: 'uniform; at least low'}
        value_deg: {type: number, description: fixed}
    DistributionPlain:
      type: object
      additionalProperties: false
      required: [distribution]
      description: 'A distribution of a coefficient or a scale factor.'
      properties:
        distribution: {type: string, enum: [normal, uniform, fixed]}
        mean: {type: number, description: normal}
        sigma: {type: number, minimum: 0, description: normal}
        lower: {type: number, description: 'normal: truncated below here'}
        upper: {type: number, description: 'normal: truncated above here'}
        low: {type: number, description: uniform}
        high: {type: number, description: 'uniform; at least low'}
        value: {type: number, description: fixed}
    VectorDispersionM:
      type: object
      additionalProperties: false
      description: 'A lateral offset (m). Either magnitude with orientation (default uniform over 0-360 deg), or y and z; added to the case''s own.'
      properties:
        magnitude: {$ref: '#/components/schemas/DistributionM'}
        orientation: {$ref: '#/components/schemas/DistributionDeg'}
        y: {$ref: '#/components/schemas/DistributionM'}
        z: {$ref: '#/components/schemas/DistributionM'}
    VectorDispersionDeg:
      type: object
      additionalProperties: false
      description: 'A lateral angle (deg). Either magnitude with orientation (default uniform over 0-360 deg), or y and z; added to the case''s own.'
      properties:
        magnitude: {$ref: '#/components/schemas/DistributionDeg'}
        orientation: {$ref: '#/components/schemas/DistributionDeg'}
        y: {$ref: '#/components/schemas/DistributionDeg'}
        z: {$ref: '#/components/schemas/DistributionDeg'}
    VectorDispersionPlain:
      type: object
      additionalProperties: false
      description: 'A lateral coefficient (C_m0). Either magnitude with orientation (default uniform over 0-360 deg), or y and z; added to the case''s own.'
      properties:
        magnitude: {$ref: '#/components/schemas/DistributionPlain'}
        orientation: {$ref: '#/components/schemas/DistributionDeg'}
        y: {$ref: '#/components/schemas/DistributionPlain'}
        z: {$ref: '#/components/schemas/DistributionPlain'}
    Dispersions:
      type: object
      additionalProperties: false
      properties:
        cg_offset: {$ref: '#/components/schemas/VectorDispersionM'}
        thrust_misalignment: {$ref: '#/components/schemas/VectorDispersionDeg'}
        nozzle_offset: {$ref: '#/components/schemas/VectorDispersionM'}
        c_m0: {$ref: '#/components/schemas/VectorDispersionPlain'}
        fin_cant:
          type: object
          additionalProperties: false
          required: [misalignment, trim_c_m0_per_deg]
          description: 'Per fin: the roll drive follows the mean cant; uneven cants add C_m0 along each fin''s normal force (docs/physics.md §12).'
          properties:
            mean_cant: {$ref: '#/components/schemas/DistributionDeg'}
            misalignment: {$ref: '#/components/schemas/DistributionDeg'}
            trim_c_m0_per_deg: {type: number, minimum: -1, maximum: 1, description: 'C_m0 of one degree of one fin''s misalignment'}
        mass_scale: {$ref: '#/components/schemas/DistributionPlain'}
        pitch_inertia_scale: {$ref: '#/components/schemas/DistributionPlain'}
        roll_inertia_scale: {$ref: '#/components/schemas/DistributionPlain'}
        x_cg_scale: {$ref: '#/components/schemas/DistributionPlain'}
        c_n_alpha_scale: {$ref: '#/components/schemas/DistributionPlain'}
        c_l_delta_scale: {$ref: '#/components/schemas/DistributionPlain'}
        c_lp_scale: {$ref: '#/components/schemas/DistributionPlain'}
        x_cp_scale: {$ref: '#/components/schemas/DistributionPlain'}
    MonteCarloResult:
      type: object
      properties:
        status: {type: string, enum: [completed, partial]}
        message: {type: string}
        samples_requested: {type: integer}
        samples_done: {type: integer}
        shards_done: {type: integer}
        outcomes: {type: object, description: 'counts by outcome: locked_in, passes_through, no_resonance, limit_exceeded, integrator_failed, invalid_sample', additionalProperties: {type: integer}}
        lock_in_probability:
          type: object
          properties:
            estimate: {type: [number, 'null']}
            confidence: {type: number}
            evaluated: {type: integer, description: samples with a verdict (the denominator)}
            locked_in: {type: integer}
            wilson: {type: object, properties: {lower: {type: [number, 'null']}, upper: {type: [number, 'null']}}}
            clopper_pearson: {type: object, properties: {lower: {type: [number, 'null']}, upper: {type: [number, 'null']}}}
            upper_counting_failures: {type: [number, 'null'], description: 'Wilson''s upper bound over all samples with those without a verdict counted as lock-ins'}
        exceedance: {type: object, description: 'alpha_t_deg, samples, estimate, wilson'}
        peak_alpha_t_deg: {type: object, description: 'quantiles [{q, alpha_t_deg}] at 0.01 0.05 0.25 0.5 0.75 0.95 0.99, mean, max, and histogram {edges_deg (41), counts (40)} from 0 to the largest over the samples with a verdict (null when none)'}
        convergence: {type: array, items: {type: object, description: 'samples, locked_in, estimate, lower, upper (Wilson) after the first samples'}}
        drivers: {type: array, items: {type: object, description: 'input, with_lock_in, with_peak_alpha_t (null when undefined)'}}
        failures: {type: array, items: {type: object, description: 'index, outcome, message of the first 100 samples without a verdict (at most 20 per shard)'}}
        failures_total: {type: integer, description: samples without a verdict (integrator_failed or invalid_sample)}
        samples_listed: {type: integer, description: 'min(listed_samples, samples_done): the samples in `samples`'}
        samples: {type: object, description: 'the first listed_samples samples, by index: outcome, peak_alpha_t_deg, time_near_resonance_s, min_p_over_p_res (over the internal steps from the first arrival at resonance; null without one), and inputs {name: values}. The result''s size does not grow with the samples; text/csv of the job has one row per sample, every sample (made from the shards the store keeps, and sent as it is written: Transfer-Encoding chunked)'}
        provenance: {$ref: '#/components/schemas/Provenance'}
    CgToleranceRequest:
      type: object
      additionalProperties: false
      required: [vehicle, trajectory]
      properties:
        units: {$ref: '#/components/schemas/CaseUnits'}
        vehicle: {$ref: '#/components/schemas/Vehicle'}
        asymmetries: {$ref: '#/components/schemas/Asymmetries'}
        trajectory: {$ref: '#/components/schemas/Trajectory'}
        options: {$ref: '#/components/schemas/CgToleranceOptions'}
    CgToleranceOptions:
      type: object
      additionalProperties: false
      properties:
        units: {$ref: '#/components/schemas/ResultUnits'}
        aero_model: {type: string, enum: [auto, linear, nonlinear], default: auto}
        p_res_form: {type: string, enum: [exact, seed], default: exact}
        times_s:
          description: time points (within the trajectory); null or absent for every trajectory point
          oneOf: [{$ref: '#/components/schemas/Series'}, {type: 'null'}]
        gamma_family_deg:
          type: array
          items: {type: number, minimum: -360, maximum: 360}
          minItems: 1
          maxItems: 64
          description: 'rotations of every asymmetry about the axis; default five evenly over one fin period 360/N (0 without fins)'
        criterion: {type: string, enum: [minimum, gamma_intersection], default: minimum}
        dcg_form: {type: string, enum: [self_trim, seed_linear], default: self_trim, description: '`self_trim`: L_cg = -K1 dcg + K2 dcg^2, the offset also trims the vehicle (i X Delta); it gives the dynamic lock-in threshold wherever it has a root. `seed_linear`: K2 = 0, dcg_req = D_t/K1, the seed''s text (seed 4.5), for comparison with the seed''s figures only: it does not match the dynamics (non-conservative in coast, and under thrust it predicts lock-in that does not happen); the result warns.'}
        window:
          type: object
          additionalProperties: false
          properties:
            start_s: {type: [number, 'null'], description: null for the nominal resonance crossing}
            end_s: {type: [number, 'null'], description: null for the end of the trajectory}
        crossing_from: {type: string, enum: [quasi_steady, motion], default: quasi_steady, description: 'the nominal crossing: where p_ss(t) first reaches p_res, or where a motion run of the symmetric vehicle spun up from rest first does'}
        derivative_step_s: {type: number, exclusiveMinimum: 0, maximum: 100, default: 0.01}
        orientation_samples: {type: integer, minimum: 3, maximum: 3600, default: 16, description: 'worst-orientation search, then bisection on the slope'}
        validity_guards: {type: boolean, default: true, description: 'the validity rules of docs/physics.md §4: a point whose steady solution does not hold is reported with its reason (trim_out_of_range, near_singular, discontinuity) and never sets a tolerance; off only to compare'}
        max_trim_deg: {type: number, exclusiveMinimum: 0, maximum: 90, default: 15, description: 'trim_out_of_range above this linear resonant trim; for nonlinear aerodynamics the tables'' angle range is the bound (and this one for any part still linear)'}
        near_singular_fraction: {type: number, minimum: 0, maximum: 1, default: 0.1, description: 'near_singular when the damping denominator p b + pdot_res is below this fraction of p b: near zero, or past it (the spin''s rate of change overwhelms the damping, so no steady trim settles)'}
        discontinuity_guard_s: {type: number, minimum: 0, maximum: 100, default: 0.05, description: 'discontinuity: a two-sided point within this of a jump in thrust or mass (at least derivative_step_s); each side of a jump is evaluated one-sidedly, with one-sided pdot_res'}
        refine: {type: boolean, default: true, description: 'refine the time grid around the minimizing time (criterion minimum) until the tolerance changes by less than refine_change'}
        refine_change: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.01}
    CgLockStability:
      type: [object, 'null']
      description: 'the locked states of the motion equations at the minimum''s time (trim steady, dp/dt = pdot_res) at offset_m = 1.1 x the minimum, over p/p_res 0.8-1.2; the one a spin released at p_res meets, and its linear stability (largest real part of the eigenvalues of the 5 x 5 Jacobian of xi, w_c, p)'
      properties:
        stability: {type: string, enum: [attractor, not_attractor, no_locked_state, unavailable]}
        message: {type: string}
        time_s: {type: [number, 'null']}
        offset_m: {type: [number, 'null'], description: 'the offset checked, 1.1 x the minimum'}
        locked_states: {type: integer, description: locked states found in the band}
        searched_p_over_p_res: {type: [array, 'null'], items: {type: number}, description: 'the part of the band where the steady trim was found'}
        p_over_p_res: {type: [number, 'null'], description: the locked state met}
        alpha_t_deg: {type: [number, 'null'], description: its trim}
        growth_rate_per_s: {type: [number, 'null'], description: 'its largest eigenvalue real part (negative: an attractor)'}
    CgToleranceSeries:
      type: array
      items: {type: [number, 'null']}
    CgToleranceResult:
      type: object
      required: [status, message, tolerance, criterion, crossing, window, intersections, history, provenance]
      properties:
        status: {type: string, enum: [ok, no_resonance, no_offset_holds_anywhere, cancelled], description: '`no_offset_holds_anywhere`: no valid time in the window holds an offset; lock_in_margin says how close it came. `cancelled`: the job was cancelled during the run; no tolerance from the partial history'}
        message: {type: string}
        dcg_form:
          type: object
          description: the DELCG form used (options.dcg_form) and what it means against the dynamics
          properties:
            form: {type: string, enum: [self_trim, seed_linear]}
            matches_dynamics: {type: boolean}
            note: {type: string}
        tolerance:
          type: [object, 'null']
          properties:
            dcg_m: {type: number}
            time_s: {type: number, description: the time that sets the tolerance}
            gamma_deg: {type: number, description: the family member that sets it}
            cg_orientation_deg: {type: number, description: 'the worst c.g. orientation, from +y toward +z'}
            cg_orientation_relative_deg: {type: number, description: relative to the C_m0 direction of that member}
            point_status: {type: string, enum: [offset_required, none_needed]}
            side: {type: string, enum: [two_sided, before, after], description: 'before/after: set on one side of a jump in thrust or mass'}
            rests_on:
              type: object
              description: 'what the tolerance rests on, for the orientation that sets it: the samples that hold an offset, the run of valid ones around the grid minimum (run_*), and the span inside it where dcg_req stays within 10% of the minimum (span_*)'
              properties:
                samples_holding_offset: {type: integer}
                fraction_holding_offset: {type: number}
                run_samples: {type: integer}
                run_s: {type: number}
                run_start_s: {type: number}
                run_end_s: {type: number}
                span_samples: {type: integer}
                span_s: {type: number}
                span_start_s: {type: number}
                span_end_s: {type: number}
            fragile: {type: boolean, description: 'fragile_tolerance: its run holds fewer than 3 valid samples, or it rests on one side of a jump (also in the warnings)'}
            fragile_reason: {type: [string, 'null']}
            kind:
              type: string
              enum: [threshold, bound, unchecked]
              description: 'threshold: the locked state a spin released at p_res meets, at 1.1 x the tolerance at its time, is an attractor (stable), so offsets above the tolerance hold the spin there; bound: it is unstable, or there is none, so the tolerance is only a lower bound of the offset that locks in; unchecked: not evaluated (criterion gamma_intersection, or no offset needed). Linear stability is local: a small basin can still let a released spin go (docs/physics.md §4)'
            lock: {$ref: '#/components/schemas/CgLockStability'}
            refinement:
              type: object
              description: 'the time grid refined around the minimizing time until the tolerance changes by less than refine_change'
              properties:
                grid_dcg_m: {type: [number, 'null'], description: 'the minimum on the history''s grid'}
                passes: {type: integer}
                converged: {type: boolean}
                last_change: {type: number}
                points: {type: array, items: {type: object, properties: {time_s: {type: number}, dcg_m: {type: [number, 'null']}}}}
        lock_in_margin:
          type: [object, 'null']
          description: 'with no_offset_holds_anywhere: at the closest approach, the largest retarding torque any offset can give (K1^2/(4 K2)) against the fins'' surplus D_t (ratio < 1: no offset holds); null otherwise, or when no valid point bounds it'
          properties:
            time_s: {type: number}
            side: {type: string}
            gamma_deg: {type: number}
            ratio: {type: number}
            max_retarding_torque_nm: {type: number}
            torque_surplus_nm: {type: number}
        support:
          type: array
          description: per family member, what its minimum rests on
          items:
            type: object
            properties:
              gamma_deg: {type: number}
              samples: {type: integer}
              holding_offset: {type: integer}
              fraction: {type: number}
              status_counts: {type: object, additionalProperties: {type: integer}}
              min_dcg_m: {type: [number, 'null']}
              min_time_s: {type: [number, 'null']}
              min_side: {type: string}
              run:
                type: [object, 'null']
                description: 'the contiguous valid samples holding an offset around the minimum, and what bounds them (a status, or the window''s edge)'
                properties:
                  start_s: {type: number}
                  end_s: {type: number}
                  duration_s: {type: number}
                  samples: {type: integer}
                  one_sided: {type: boolean}
                  bounded_before_by: {type: string}
                  bounded_after_by: {type: string}
              span_within_10_percent:
                type: [object, 'null']
                properties:
                  start_s: {type: number}
                  end_s: {type: number}
                  duration_s: {type: number}
                  samples: {type: integer}
              lock: {$ref: '#/components/schemas/CgLockStability'}
        jumps_s: {type: array, items: {type: number}, description: 'jumps in thrust or mass inside the window (each evaluated on both sides)'}
        criterion:
          type: object
          properties:
            requested: {type: string}
            used: {type: string}
            fell_back: {type: boolean}
            message: {type: string}
        crossing:
          type: object
          properties:
            found: {type: boolean}
            time_s: {type: [number, 'null']}
            closest_p_over_p_res: {type: [number, 'null']}
            closest_time_s: {type: number}
        window:
          type: [object, 'null']
          properties:
            start_s: {type: number}
            end_s: {type: number}
        intersections:
          type: array
          items:
            type: object
            properties:
              time_s: {type: number}
              alpha_r_deg: {type: number}
              alpha_star_deg: {type: number}
              dcg_m: {type: [number, 'null']}
              family_spread_m: {type: [number, 'null']}
              gamma_deg: {type: number}
              status: {type: string}
        history:
          type: object
          properties:
            time_s: {type: array, items: {type: number}}
            side: {type: array, items: {type: string, enum: [two_sided, before, after]}, description: 'before/after: the point is one side of a jump, evaluated with that side''s condition and one-sided pdot_res'}
            p_res_deg_s: {$ref: '#/components/schemas/CgToleranceSeries'}
            pdot_res_deg_s2: {$ref: '#/components/schemas/CgToleranceSeries'}
            p_ss_deg_s: {$ref: '#/components/schemas/CgToleranceSeries'}
            p_over_p_res: {$ref: '#/components/schemas/CgToleranceSeries'}
            alpha_star_deg: {$ref: '#/components/schemas/CgToleranceSeries'}
            family:
              type: array
              items:
                type: object
                properties:
                  gamma_deg: {type: number}
                  dcg_req_m: {$ref: '#/components/schemas/CgToleranceSeries'}
                  status: {type: array, items: {type: string, enum: [offset_required, none_needed, no_offset_holds, no_trim, trim_out_of_range, near_singular, discontinuity]}}
                  cg_orientation_deg: {$ref: '#/components/schemas/CgToleranceSeries'}
                  alpha_r_deg: {$ref: '#/components/schemas/CgToleranceSeries'}
                  phase_deg: {$ref: '#/components/schemas/CgToleranceSeries'}
                  k1_n: {$ref: '#/components/schemas/CgToleranceSeries'}
                  k2_n_per_m: {$ref: '#/components/schemas/CgToleranceSeries'}
                  torque_surplus_nm: {$ref: '#/components/schemas/CgToleranceSeries'}
                  max_retarding_torque_nm: {$ref: '#/components/schemas/CgToleranceSeries'}
                  damping_ratio: {$ref: '#/components/schemas/CgToleranceSeries'}
                  induced_roll_nm: {$ref: '#/components/schemas/CgToleranceSeries'}
        provenance: {$ref: '#/components/schemas/Provenance'}
    MotionRequest:
      type: object
      additionalProperties: false
      required: [vehicle, trajectory]
      properties:
        units: {$ref: '#/components/schemas/CaseUnits'}
        vehicle: {$ref: '#/components/schemas/Vehicle'}
        asymmetries: {$ref: '#/components/schemas/Asymmetries'}
        trajectory: {$ref: '#/components/schemas/Trajectory'}
        options: {$ref: '#/components/schemas/MotionOptions'}
    MotionOptions:
      type: object
      additionalProperties: false
      description: Options of /v1/motion. The result's provenance echoes them with every default filled in.
      properties:
        units: {$ref: '#/components/schemas/ResultUnits'}
        aero_model: {type: string, enum: [auto, linear, nonlinear], default: auto}
        p_res_form: {type: string, enum: [exact, seed], default: exact}
        t_start_s: {type: number, description: 'default: the trajectory''s first time; must lie within the trajectory'}
        t_end_s: {type: number, description: 'default: the trajectory''s last time; a later time is a 422 (trajectory too short). At most 3600 s after t_start_s.'}
        output_interval_s: {type: number, exclusiveMinimum: 0, default: 0.1, description: 'grid of the time histories; at most 200000 grid rows'}
        hold_spin: {type: boolean, default: false, description: 'dp/dt = 0: the spin stays at its initial value (steady-trim checks)'}
        alpha_t_limit_deg: {type: number, exclusiveMinimum: 0, maximum: 90, default: 30, description: 'the run stops where alpha_T reaches it (refined on the dense output)'}
        lock_in_duration_s: {type: number, exclusiveMinimum: 0, default: 10, description: 'time within the band, after reaching resonance, that counts as lock-in'}
        lock_in_band: {type: number, exclusiveMinimum: 0, maximum: 0.5, default: 0.05, description: '|p|/p_res within 1 +- band is "at resonance"'}
        initial: {$ref: '#/components/schemas/MotionInitialState'}
        accuracy: {type: number, minimum: 1.0e-12, maximum: 1.0e-2, default: 1.0e-6, description: 'target error of alpha_T(t) relative to its scale, the largest of the closed-form linear steady trim at the start (at the initial spin), the initial alpha_T, the initial transverse rate over the pitch frequency, 1e-6 rad, and the largest closed-form trim of the quasi-steady spin (p_ss of the cant, or the held spin) on the trajectory''s points within the window (reported as integrator.alpha_t_scale_deg and alpha_t_scale_from). A per-component atol follows from it (each method has its own measured factor) and rtol is held at 1e-14, so the error test is absolute, unless integrator.rtol or integrator.atol is given.'}
        integrator: {$ref: '#/components/schemas/MotionIntegrator'}
    MotionInitialState:
      type: object
      additionalProperties: false
      properties:
        start:
          type: string
          enum: [given, steady_resonant]
          default: given
          description: '`steady_resonant` starts at p = p_res(t_start) in the closed-form linear steady trim (the other fields but phi_deg are ignored); it needs a statically stable vehicle at t_start.'
        alpha_deg: {type: number, minimum: -90, maximum: 90, default: 0}
        beta_deg: {type: number, minimum: -90, maximum: 90, default: 0}
        q_deg_s: {type: number, default: 0}
        r_deg_s: {type: number, default: 0}
        p_deg_s: {type: number, default: 0}
        phi_deg: {type: number, minimum: -360, maximum: 360, default: 0}
    MotionIntegrator:
      type: object
      additionalProperties: false
      properties:
        method: {type: string, enum: [adams, bdf, erk], default: erk, description: 'CVODE Adams, CVODE BDF, or ARKODE explicit Runge-Kutta with erk_table (the default, with Dormand-Prince 5: the fastest that meets the default accuracy on every case of bench/bench_motion_precision, README)'}
        erk_table: {type: string, enum: [dormand_prince_5, verner_6, fehlberg_8], default: dormand_prince_5, description: 'the embedded table of method erk (order of the solution: 5, 6, 8)'}
        rtol: {type: [number, 'null'], minimum: 1.0e-14, maximum: 1.0e-2, default: null, description: 'null: 1e-14 (the error test is absolute: atol follows from options.accuracy)'}
        atol: {type: [number, 'null'], exclusiveMinimum: 0, maximum: 1, default: null, description: 'every state component (rad, rad/s); null: per component from options.accuracy'}
        min_step_s: {type: number, minimum: 0, default: 0, description: 0 is no minimum}
        max_step_s: {type: number, minimum: 0, default: 0, description: 0 is no maximum}
        max_steps: {type: integer, minimum: 1, maximum: 100000000, default: 5000000, description: over the whole run}
        max_order: {type: integer, minimum: 0, maximum: 12, default: 0, description: '0: CVODE''s default (12 Adams, 5 BDF); must be 0 for erk'}
    MotionResult:
      type: object
      required: [status, message, window, summary, integrator, rows, series, provenance]
      properties:
        status: {type: string, enum: [completed, alpha_limit_exceeded, integrator_failed, cancelled], description: '`cancelled`: a cancelled job''s partial result'}
        message: {type: string, description: one sentence on why the run stopped}
        window:
          type: object
          properties:
            t_start_s: {type: number}
            t_end_s: {type: number}
            t_stop_s: {type: number}
        summary: {$ref: '#/components/schemas/MotionSummary'}
        integrator:
          type: object
          description: 'What the integrator used and what it cost. The run is integrated segment by segment between the points of the time tables (trajectory, mass, propulsion); at a propulsion table''s end the motor''s jump restarts the integrator.'
          properties:
            method: {type: string, enum: [adams, bdf, erk]}
            erk_table: {type: string, enum: [dormand_prince_5, verner_6, fehlberg_8], description: only for erk}
            accuracy: {type: number}
            alpha_t_scale_deg: {type: number, description: the scale of the accuracy}
            alpha_t_scale_from: {type: string, enum: [start, quasi_steady_peak], description: 'which bound set the scale: the start (trim, initial motion or floor) or the largest quasi-steady trim on the trajectory''s points'}
            rate_scale_rad_s: {type: number, description: 'the pitch frequency at the start (1 without one): the scale of the transverse rate''s atol'}
            rtol: {type: number}
            rtol_from: {type: string, enum: [accuracy, options]}
            atol:
              type: object
              properties:
                xi_rad: {type: number}
                w_c_rad_s: {type: number}
                p_rad_s: {type: number}
                phi_rad: {type: number}
                attitude_rad: {type: number}
            atol_from: {type: string, enum: [accuracy, options]}
            segments: {type: integer}
            steps: {type: integer}
            rhs_evaluations: {type: integer}
        rows: {type: integer, description: length of every series column}
        series: {$ref: '#/components/schemas/MotionSeries'}
        provenance: {$ref: '#/components/schemas/Provenance'}
    MotionSummary:
      type: object
      description: 'Lock-in diagnostics. The ratio used is |p|/p_res (either sense of spin).'
      properties:
        verdict: {type: string, enum: [passes_through, locked_in, limit_exceeded, no_resonance]}
        verdict_message: {type: string}
        lock_in_cause:
          type: [string, 'null']
          enum: [within_band, held_below, null]
          description: 'locked_in only: within_band, a resonant interval within the band lasted lock_in_duration_s or to the end; held_below, after reaching p_res the spin stayed under it (in or below the band) that long or to the end while the fins'' steady spin p_ss lay above p_res (docs/physics.md §2)'
        lock_in_start_s: {type: [number, 'null'], description: 'locked_in: where the interval or stretch that locked began'}
        min_p_over_p_res_after_resonance: {type: [number, 'null'], description: 'the smallest |p|/p_res over the integrator''s internal steps from the first arrival at resonance on; null when never reached'}
        resonance_crossings_s: {type: array, items: {type: number}, description: 'times where |p|/p_res passes through 1 (root-found)'}
        time_near_resonance_s: {type: number, description: total time within the band}
        longest_time_near_resonance_s: {type: number}
        near_resonance_intervals:
          type: array
          items:
            type: object
            properties:
              enter_s: {type: number}
              exit_s: {type: number}
              resonant: {type: boolean, description: 'contains a crossing of 1, or began at the start'}
              open_at_start: {type: boolean}
              open_at_end: {type: boolean}
        lock_in_band: {type: number}
        breakout_time_s: {type: [number, 'null'], description: 'leaving resonance for good; null when the run ends at resonance or never reached it'}
        peak_alpha_t_deg: {type: number}
        peak_alpha_t_time_s: {type: number, description: refined on the integrator's interpolant}
        closest_p_over_p_res: {type: [number, 'null']}
        final:
          type: object
          properties:
            time_s: {type: number}
            p_deg_s: {type: number}
            p_over_p_res: {type: [number, 'null']}
            alpha_t_deg: {type: number}
    MotionSeries:
      type: object
      description: 'Columns of equal length: the output grid plus the event rows (peak alpha_T, resonance crossings, stop), in time order. null where a value is undefined (p/p_res without a pitch frequency). Roll moments by source in N m.'
      properties:
        time_s: {type: array, items: {type: number}}
        alpha_deg: {type: array, items: {type: number}}
        beta_deg: {type: array, items: {type: number}}
        alpha_t_deg: {type: array, items: {type: number}}
        p_deg_s: {type: array, items: {type: number}}
        q_deg_s: {type: array, items: {type: number}}
        r_deg_s: {type: array, items: {type: number}}
        phi_deg: {type: array, items: {type: number}, description: accumulated roll angle}
        omega_deg_s: {type: array, items: {type: number}, description: aerodynamic pitch frequency}
        p_res_deg_s: {type: array, items: {type: number}}
        p_over_p_res: {type: array, items: {type: [number, 'null']}}
        theta_nr_deg: {type: array, items: {type: number}, description: 'non-rolling (inertial) pitch attitude change, small angles'}
        psi_nr_deg: {type: array, items: {type: number}, description: non-rolling (inertial) yaw attitude change}
        roll_fins_nm: {type: array, items: {type: number}}
        roll_damping_nm: {type: array, items: {type: number}}
        roll_cg_offset_nm: {type: array, items: {type: number}}
        roll_induced_nm: {type: array, items: {type: number}}
        event: {type: array, items: {type: string}, description: 'names joined by +: peak_alpha_t, resonance_crossing, stop; empty for grid rows'}
    Series:
      type: array
      items: {type: number}
      minItems: 1
      maxItems: 20000
    Table2D:
      type: object
      additionalProperties: false
      required: [angle_deg, mach, values]
      description: A coefficient c(angle, Mach), odd in the angle; angles start at 0.
      properties:
        angle_deg: {$ref: '#/components/schemas/Series'}
        mach: {$ref: '#/components/schemas/Series'}
        values:
          type: array
          description: one row per angle, one value per Mach number
          items: {$ref: '#/components/schemas/Series', items: {type: number, minimum: -100000, maximum: 100000}}
    Vehicle:
      type: object
      additionalProperties: false
      required: [reference_diameter_m, aero]
      description: '`mass` is required unless the trajectory is `generate` (then `mass` and `propulsion` must be absent).'
      properties:
        name: {type: string, maxLength: 200}
        source: {description: free-form provenance of the numbers}
        reference_diameter_m: {type: number, minimum: 0.001, maximum: 100}
        reference_area_m2: {type: number, minimum: 0.000001, maximum: 10000, description: 'default pi d^2 / 4'}
        fins:
          type: object
          additionalProperties: false
          properties:
            count: {type: integer, minimum: 0, maximum: 16, default: 4}
            cant_deg: {type: number, minimum: -10, maximum: 10, default: 0}
            fin1_roll_deg: {type: number, default: 0, description: roll angle of fin 1 from +y toward +z}
        mass:
          type: object
          additionalProperties: false
          required: [time_s, mass_kg, pitch_inertia_kg_m2, roll_inertia_kg_m2, x_cg_m]
          description: Mass properties against time, interpolated linearly; roll inertia below pitch inertia.
          properties:
            time_s: {$ref: '#/components/schemas/Series'}
            mass_kg: {$ref: '#/components/schemas/Series'}
            pitch_inertia_kg_m2: {$ref: '#/components/schemas/Series'}
            roll_inertia_kg_m2: {$ref: '#/components/schemas/Series'}
            x_cg_m: {$ref: '#/components/schemas/Series', items: {type: number, minimum: 0, maximum: 1000}, description: c.g. station from the nose tip, positive aft}
        propulsion:
          type: object
          additionalProperties: false
          required: [time_s, thrust_n, mass_flow_kg_s, nozzle_x_m]
          description: Thrust against time; the motor is off outside the table.
          properties:
            time_s: {$ref: '#/components/schemas/Series'}
            thrust_n: {$ref: '#/components/schemas/Series', items: {type: number, minimum: 0, maximum: 100000000}}
            mass_flow_kg_s: {$ref: '#/components/schemas/Series'}
            nozzle_x_m: {type: number, minimum: 0, maximum: 1000, description: nozzle throat station from the nose}
        aero:
          description: 'Linear derivatives against Mach (the columns; optional ones default to zero), or `estimate`: the columns and the body-lift tables estimated from `geometry` when the case is read (AeroFromGeometry).'
          oneOf:
            - $ref: '#/components/schemas/AeroTables'
            - $ref: '#/components/schemas/AeroFromGeometry'
        nonlinear:
          type: object
          additionalProperties: false
          description: Nonlinear principal terms per body plane and induced terms (docs/physics.md §2).
          properties:
            moment_reference_x_m: {type: number, minimum: 0, maximum: 1000, default: 0}
            c_n: {$ref: '#/components/schemas/Table2D'}
            c_m: {$ref: '#/components/schemas/Table2D'}
            c_xi: {$ref: '#/components/schemas/Table2D'}
            c_ni: {$ref: '#/components/schemas/Table2D'}
            c_yi: {$ref: '#/components/schemas/Table2D'}
            c_mi: {$ref: '#/components/schemas/Table2D'}
            c_nyi: {$ref: '#/components/schemas/Table2D'}
            c_li: {$ref: '#/components/schemas/Table2D'}
        structure: {$ref: '#/components/schemas/FlexStructure'}
        fin_structure: {$ref: '#/components/schemas/FinsStructure'}
        geometry: {type: object, description: body and fin geometry (see /v1/aero/estimate)}
    Asymmetries:
      type: object
      additionalProperties: false
      description: Fixed in the body; orientations are roll angles from +y toward +z.
      properties:
        source: {description: free-form provenance}
        cg_offset_m: {type: number, minimum: 0, maximum: 1, default: 0}
        cg_offset_angle_deg: {type: number, default: 0}
        c_m0: {type: number, minimum: -1, maximum: 1, default: 0}
        c_m0_angle_deg: {type: number, default: 0, description: direction of the static trim}
        thrust_misalignment_deg: {type: number, minimum: 0, maximum: 10, default: 0}
        thrust_misalignment_angle_deg: {type: number, default: 0}
        nozzle_offset_m: {type: number, minimum: 0, maximum: 1, default: 0}
        nozzle_offset_angle_deg: {type: number, default: 0}
    Trajectory:
      description: |
        The flight path: a table against time (`TrajectoryTable`), or
        `{"generate": {...}}` (`TrajectoryGenerated`), the point-mass flight of
        /v1/trajectory. With `generate`, the vehicle gives no `mass` and no `propulsion`:
        they are filled from the stages (a 422 names `/vehicle/mass` if both are given),
        and the trajectory table is the generated flight from rail exit to the end event.
      oneOf:
        - $ref: '#/components/schemas/TrajectoryTable'
        - $ref: '#/components/schemas/TrajectoryGenerated'
    TrajectoryTable:
      type: object
      additionalProperties: false
      required: [time_s, velocity_m_s]
      description: Either altitude_m (qbar and Mach from US76), or qbar_pa with mach, against time_s.
      properties:
        source: {description: free-form provenance}
        time_s: {$ref: '#/components/schemas/Series'}
        velocity_m_s: {$ref: '#/components/schemas/Series'}
        altitude_m: {$ref: '#/components/schemas/Series'}
        qbar_pa: {$ref: '#/components/schemas/Series', items: {type: number, minimum: 0, maximum: 10000000}}
        mach: {$ref: '#/components/schemas/Series'}
    ChecksRequest:
      type: object
      additionalProperties: false
      required: [vehicle, trajectory, criteria]
      properties:
        units: {$ref: '#/components/schemas/CaseUnits'}
        vehicle: {$ref: '#/components/schemas/Vehicle'}
        asymmetries: {$ref: '#/components/schemas/Asymmetries'}
        trajectory: {$ref: '#/components/schemas/Trajectory'}
        options:
          $ref: '#/components/schemas/CommonOptions'
          description: Options passed to every analysis the criteria run.
        criteria:
          type: array
          minItems: 1
          maxItems: 100
          items: {$ref: '#/components/schemas/ChecksCriterion'}
        analyses:
          type: object
          description: |
            Members added to the request of one analysis, keyed by its name (`motion`,
            `cg-tolerance`, `flex`, `fins/stiffness`, `monte-carlo`); its `options` are merged
            over the top-level options. Every key must be used by a criterion. Errors point here.
          additionalProperties: {type: object}
          examples:
            - motion: {options: {t_end_s: 60}}
    ChecksCriterion:
      type: object
      additionalProperties: false
      required: [kind]
      description: |
        `max_alpha_t`: the peak total angle of attack of the motion run within
        [`from_s`, `to_s`] (default the whole run) is at most `max_alpha_t_deg`.
        `no_lock_in`: the motion run's lock-in verdict is `passes_through` or `no_resonance`.
        `cg_tolerance_margin`: the c.g. tolerance is at least `min_margin_factor` times
        `expected_cg_offset_m` (a design that never reaches resonance passes; so does one where
        no valid time holds an offset, `no_offset_holds_anywhere`, with its lock-in margin in the
        figures, and without any valid time it is unavailable); a `fragile_tolerance` is reported
        in the message and figures.
        `flex_cg_tolerance_margin`: the c.g. tolerance of the flexible vehicle (/v1/flex's
        RPM-FLEXCOR iteration, with the structure's bending and joint slop; its options under
        `analyses/flex`) is at least `min_margin_factor` times `expected_cg_offset_m`. The
        tolerance is that of pass `pass` (0 is the rigid vehicle, 1 the first corrected one)
        or, without `pass`, of the converged iteration: one that does not settle is
        unavailable, naming every pass's tolerance; divergence fails. The check's flex request
        iterates (`options.iterate` true; false is a 422) with a tolerance in metres (`delcg`
        or `cg_offset`), and stops at the pass named unless the design sets `max_passes`. This
        criterion reads `vehicle.structure`, so an envelope over `joint_count` answers with it.
        `fin_divergence_margin`: the fins' smallest divergence margin over the trajectory,
        q_div/qbar - 1 as /v1/fins/stiffness reports it, is at least `min_margin` (fins that
        cannot diverge pass).
        `max_lock_in_probability`: the Monte Carlo's (/v1/monte-carlo, its options under
        `analyses["monte-carlo"]`) upper bound of Wilson's interval at `confidence`, with every
        sample without a verdict counted as a lock-in, is at most `max_probability`.
      properties:
        kind: {type: string, enum: [max_alpha_t, no_lock_in, cg_tolerance_margin, flex_cg_tolerance_margin, fin_divergence_margin, max_lock_in_probability, envelope_margin]}
        name: {type: string, maxLength: 200, description: 'shown in reports and JUnit; default: a description of the criterion'}
        max_alpha_t_deg: {type: number, exclusiveMinimum: 0, maximum: 90, description: required for max_alpha_t}
        from_s: {type: number, description: 'max_alpha_t window start (default: the start of the run)'}
        to_s: {type: number, description: 'max_alpha_t window end, > from_s (default: the end of the run)'}
        expected_cg_offset_m: {type: number, exclusiveMinimum: 0, description: required for cg_tolerance_margin and flex_cg_tolerance_margin}
        min_margin_factor: {type: number, minimum: 1, default: 1}
        pass: {type: integer, minimum: 0, maximum: 20, description: 'flex_cg_tolerance_margin: the pass of the RPM-FLEXCOR iteration whose tolerance is judged (0: the rigid vehicle); default: the converged iteration'}
        min_margin: {type: number, minimum: 0, default: 0.5, description: 'fin_divergence_margin: the least q_div/qbar - 1'}
        min_margin_fraction: {type: number, minimum: 0, maximum: 1, description: 'envelope_margin (required): the least fraction of its limit by which the flown value must be inside it'}
        max_probability: {type: number, minimum: 0, maximum: 1, description: required for max_lock_in_probability}
        confidence: {type: number, minimum: 0.5, exclusiveMaximum: 1, default: 0.95, description: 'max_lock_in_probability: the confidence level of the bound'}
    ChecksCriterionResult:
      type: object
      required: [name, kind, analysis, status, message, figures]
      properties:
        name: {type: string}
        kind: {type: string}
        analysis: {type: string}
        status: {type: string, enum: [pass, fail, unavailable]}
        message: {type: string, description: one sentence with the deciding figures}
        figures:
          type: object
          description: |
            The numbers behind the verdict, e.g. `peak_alpha_t_deg`, `peak_time_s`,
            `window_s`; `verdict`, `resonance_crossings_s`, `breakout_time_s`; `tolerance_m`,
            `margin_factor`; `min_divergence_margin`.
    ChecksResult:
      type: object
      required: [status, passed, message, criteria, analyses, provenance]
      properties:
        status: {type: string, enum: [passed, failed]}
        passed: {type: boolean}
        message: {type: string}
        counts:
          type: object
          properties:
            pass: {type: integer}
            fail: {type: integer}
            unavailable: {type: integer}
        criteria:
          type: array
          items: {$ref: '#/components/schemas/ChecksCriterionResult'}
        analyses:
          type: object
          description: Per analysis run, its HTTP status, result status, message and request_sha256.
          additionalProperties: {type: object}
        provenance: {$ref: '#/components/schemas/Provenance'}
    EnvelopeRequest:
      type: object
      additionalProperties: false
      required: [vehicle, trajectory, design, criterion]
      properties:
        units: {$ref: '#/components/schemas/CaseUnits'}
        vehicle: {$ref: '#/components/schemas/Vehicle'}
        asymmetries: {$ref: '#/components/schemas/Asymmetries'}
        trajectory: {$ref: '#/components/schemas/Trajectory'}
        options:
          $ref: '#/components/schemas/CommonOptions'
          description: Options passed to the analysis the criterion runs.
        design:
          description: One variable, or an array of one or two (two give a 2-D envelope).
          oneOf:
            - {$ref: '#/components/schemas/EnvelopeVariable'}
            - {type: array, minItems: 1, maxItems: 2, items: {$ref: '#/components/schemas/EnvelopeVariable'}}
        criterion: {$ref: '#/components/schemas/ChecksCriterion'}
        evaluations_per_stage:
          type: integer
          minimum: 1
          maximum: 16
          default: 2
          description: |
            Evaluations of each bisection stage, spread over the open brackets (each at least
            one; one bracket with 2 is cut in thirds, with 3 in quarters), one shard each, so
            that as many workers evaluate a stage at once. The result depends on it, never on
            the workers that ran it. 1 is plain bisection (fewest runs on one worker).
        analyses:
          type: object
          description: 'As in ChecksRequest (for example `motion: {options: {t_end_s: 60}}`).'
          additionalProperties: {type: object}
    EnvelopeVariable:
      type: object
      additionalProperties: false
      required: [variable, from, to]
      description: |
        `variable` is a JSON Pointer to a number of the case (`/vehicle/fins/cant_deg`; its
        value in the case is the nominal; `/vehicle/fins/count` takes integers; `from`, `to`
        and `tolerance` are in the unit of the field it names, and in a US case it names
        the field as the case spells it, `payload_mass_lbm`, `/vehicle/mass/x_cg_in/0`), or a
        structured change that keeps the case consistent:
        `payload_mass_kg`, the total mass of a payload at `station_m` of which `included_kg`
        is already in the case: the difference (with inertias m k^2 from the radii of
        gyration) joins the mass table's rows, the carrying stage's loaded and burnt-out
        properties (`stage`, default the last stage never dropped) and the structure's
        blocks by the parallel-axis theorem;
        `payload_length_m`, the forward body lengthened at the cut `station_m` (of which
        `included_m` is in the case): every station aft of the cut moves aft with the aft
        body's mass, the added section (`mass_per_length_kg_m`, a thin shell of
        `section_radius_m`) joins the body, and the c.p. moves with the lift aft of the cut
        (`forward_c_n_alpha_per_rad` stays);
        `joint_count`, the structure's joints, added at the middle of the longest bay (a copy
        of the nearest joint) or removed where two bays are shortest.
        A variable that changes only `vehicle.structure` (`joint_count`, a pointer into it)
        needs a criterion whose analysis reads the structure: `flex_cg_tolerance_margin` (the
        flexible vehicle's c.g. tolerance, /v1/flex). Every other check criterion runs the
        rigid vehicle, so such an envelope is a 422 at `variable` naming the criterion, not a
        flat answer.
        Integer variables (`joint_count`, `/vehicle/fins/count`) are JSON integers in the
        result and the CSV.
        At the nominal value a variable leaves the case bit for bit as given.
      properties:
        variable: {type: string, maxLength: 500}
        from: {type: number}
        to: {type: number, description: '> from'}
        points: {type: integer, minimum: 2, maximum: 201, default: 9, description: 'grid points, ends included'}
        tolerance: {type: number, exclusiveMinimum: 0, description: 'bracket width at which bisection stops (default (to - from) / 100; integers: adjacent values)'}
        station_m: {type: number, minimum: 0, description: payload_mass_kg and payload_length_m}
        included_kg: {type: number, minimum: 0, default: 0}
        included_m: {type: number, minimum: 0, default: 0}
        pitch_gyration_radius_m: {type: number, minimum: 0, default: 0}
        roll_gyration_radius_m: {type: number, minimum: 0, default: 0}
        stage: {type: integer, minimum: 0}
        mass_per_length_kg_m: {type: number, minimum: 0}
        section_radius_m: {type: number, minimum: 0, description: 'default: half the reference diameter'}
        forward_mass_kg: {type: number, minimum: 0, description: 'default: the structure blocks forward of the cut'}
        forward_x_cg_m: {type: number, minimum: 0}
        forward_c_n_alpha_per_rad: {type: number, minimum: 0, default: 2}
    EnvelopeResult:
      type: object
      required: [status, message, dimensions, design, criterion, curve, runs]
      properties:
        status: {type: string, enum: [found, holds_everywhere, fails_everywhere, undecided]}
        message: {type: string}
        dimensions: {type: integer, enum: [1, 2]}
        design: {type: array, items: {type: object}, description: the variables with every default filled in}
        criterion: {type: object}
        monotonic: {type: boolean, description: '1-D: at most one crossing and every grid value decided'}
        crossings:
          type: array
          items:
            type: object
            properties:
              limit: {type: number, description: the bracket's end where the criterion holds}
              kind: {type: string, enum: [upper, lower]}
              bracket: {type: array, items: {type: number}}
              status: {type: string, enum: [converged, open, unavailable]}
              unavailable_at: {type: [number, 'null']}
        holds: {type: array, items: {type: array, items: {type: number}}}
        nominal: {type: object, description: '1-D: the case''s value, whether it holds, and the limits around it'}
        curve: {type: array, items: {type: object}, description: 'every evaluation: value (or values), stage, outcome, margin, message, figures'}
        runs: {type: integer, description: evaluations of the criterion}
        bisection_stages: {type: integer, description: stages after the grid pass that evaluated something}
        evaluations_per_stage: {type: integer, description: the request's (default 2)}
        grid: {type: object, description: '2-D: the axes and the outcome and margin at each grid point'}
        edges: {type: array, items: {type: object}, description: '2-D: grid edges that cross, refined'}
        boundary: {type: array, items: {type: array, items: {type: array, items: {type: number}}}}
        provenance: {$ref: '#/components/schemas/Provenance'}
    TrajectoryGenerated:
      type: object
      additionalProperties: false
      required: [generate]
      properties:
        source: {description: free-form provenance}
        generate: {$ref: '#/components/schemas/TrajectoryGenerate'}
    TrajectoryGenerate:
      type: object
      additionalProperties: false
      required: [stages]
      description: |
        Stack rule: each stage is a component of the vehicle with its own mass properties
        about its own c.g. (stations from the vehicle's nose tip); the last stage carries
        the payload. While a stage burns, its mass, I, Ix and x_cg go linearly in the
        fraction of its propellant consumed, from `loaded` to `burnt_out` (continuous
        across the burn); a stage is dropped at `separation_s` (the only jump). The stack
        is the parallel-axis sum of the attached stages. In the case's tables a jump is
        two rows 1e-6 s apart; the case's propulsion uses the nozzle of the last stage that
        never separates.
      properties:
        launch_elevation_deg: {type: number, exclusiveMinimum: 0, maximum: 90, default: 90}
        rail_length_m: {type: number, exclusiveMinimum: 0, maximum: 1000, default: 10, description: the flight path is held at the launch elevation until this path length}
        launch_altitude_m: {type: number, minimum: -500, maximum: 10000, default: 0, description: geometric altitude of the launcher above sea level}
        end: {type: string, enum: [apogee, impact], default: apogee}
        max_time_s: {type: number, exclusiveMinimum: 0, maximum: 20000, default: 3000}
        output_interval_s: {type: number, minimum: 0.001, maximum: 100, default: 0.5, description: 'samples on this grid, plus every event; at most 20000 samples'}
        rtol: {type: number, minimum: 1.0e-12, maximum: 1.0e-3, default: 1.0e-8, description: CVODE relative tolerance (Adams)}
        atol: {type: number, minimum: 1.0e-14, maximum: 1, default: 1.0e-8, description: CVODE absolute tolerance}
        model:
          type: object
          additionalProperties: false
          description: Switches for checking against closed forms; the defaults are the physics.
          properties:
            gravity: {type: string, enum: [inverse_square, constant, none], default: inverse_square}
            atmosphere: {type: string, enum: [us76, vacuum], default: us76}
            earth: {type: string, enum: [spherical, flat], default: spherical}
        stages:
          type: array
          minItems: 1
          maxItems: 8
          items: {$ref: '#/components/schemas/TrajectoryStage'}
    TrajectoryStage:
      type: object
      additionalProperties: false
      required: [loaded, burnt_out, nozzle_x_m]
      description: |
        Thrust: `thrust_n` with `burn_time_s` (constant), or a `thrust` table (time since
        ignition from 0; burn time = its last time). Propellant flow: by default it follows
        the thrust and consumes exactly loaded - burnt_out. `specific_impulse_s`
        (mdot = T/(g0 Isp)) or `mass_flow_kg_s` (constant over the burn) fix the propellant
        themselves; `burnt_out.mass_kg` may then be omitted (derived), and if given must
        agree to 2% (the flow is then scaled to consume exactly loaded - burnt_out).
      properties:
        name: {type: string, maxLength: 80}
        ignition_s: {type: number, minimum: 0, default: 0}
        thrust_n: {type: number, exclusiveMinimum: 0, maximum: 100000000}
        burn_time_s: {type: number, exclusiveMinimum: 0}
        thrust:
          type: object
          additionalProperties: false
          required: [time_s, thrust_n]
          properties:
            time_s: {$ref: '#/components/schemas/Series'}
            thrust_n: {$ref: '#/components/schemas/Series', items: {type: number, minimum: 0, maximum: 100000000}}
        specific_impulse_s: {type: number, exclusiveMinimum: 0}
        mass_flow_kg_s: {type: number, exclusiveMinimum: 0}
        separation_s: {type: number, minimum: 0, description: 'absolute time the stage is dropped, at or after its burnout; omit for the last stage'}
        loaded: {$ref: '#/components/schemas/TrajectoryStageMass'}
        burnt_out: {$ref: '#/components/schemas/TrajectoryStageMass'}
        nozzle_x_m: {type: number, minimum: 0, maximum: 1000, description: nozzle throat station from the nose tip}
    TrajectoryStageMass:
      type: object
      additionalProperties: false
      required: [pitch_inertia_kg_m2, roll_inertia_kg_m2, x_cg_m]
      description: The stage as a component, about its own c.g.
      properties:
        mass_kg: {type: number, exclusiveMinimum: 0, description: required for loaded; see TrajectoryStage for burnt_out}
        pitch_inertia_kg_m2: {type: number, exclusiveMinimum: 0}
        roll_inertia_kg_m2: {type: number, exclusiveMinimum: 0}
        x_cg_m: {type: number, minimum: 0, maximum: 1000}
    TrajectoryRequest:
      type: object
      additionalProperties: false
      required: [vehicle, trajectory]
      description: A case (CaseRequest) whose trajectory is `generate`; asymmetries are accepted and not used.
      properties:
        units: {$ref: '#/components/schemas/CaseUnits'}
        vehicle: {$ref: '#/components/schemas/Vehicle'}
        asymmetries: {$ref: '#/components/schemas/Asymmetries'}
        trajectory: {$ref: '#/components/schemas/TrajectoryGenerated'}
        options:
          type: object
          additionalProperties: false
          properties:
            units: {$ref: '#/components/schemas/ResultUnits'}
            include_case_tables: {type: boolean, default: false, description: 'also return the trajectory, mass and propulsion tables the case form uses'}
            aero_model: {type: string, description: 'accepted (common option), not used'}
            p_res_form: {type: string, description: 'accepted (common option), not used'}
    TrajectoryResult:
      type: object
      required: [status, message, events, series, provenance]
      properties:
        status: {type: string, enum: [completed, time_limit, no_liftoff, integrator_failed], description: '`integrator_failed` also when the whole flight takes more than 200000 integrator steps'}
        message: {type: string}
        generate: {$ref: '#/components/schemas/TrajectoryGenerate'}
        summary:
          type: object
          properties:
            apogee_altitude_m: {type: number}
            apogee_time_s: {type: number}
            max_mach: {type: number}
            max_qbar_pa: {type: number}
            max_qbar_time_s: {type: number}
        events:
          type: array
          items:
            type: object
            properties:
              kind: {type: string, enum: [ignition, rail_exit, burnout, separation, apogee, impact]}
              stage: {type: string}
              time_s: {type: number}
              altitude_m: {type: number}
              altitude_ft: {type: number}
              downrange_m: {type: number}
              velocity_m_s: {type: number}
              flight_path_deg: {type: number}
              mach: {type: number}
              qbar_pa: {type: number}
              thrust_n: {type: number}
              mass_kg: {type: number}
              pitch_inertia_kg_m2: {type: number}
              roll_inertia_kg_m2: {type: number}
              x_cg_m: {type: number}
        series:
          type: object
          description: 'columns: time_s, altitude_m, downrange_m, velocity_m_s, flight_path_deg, mach, qbar_pa, drag_n, thrust_n, mass_flow_kg_s, mass_kg, pitch_inertia_kg_m2, roll_inertia_kg_m2, x_cg_m'
          additionalProperties: {type: array, items: {type: number}}
        integrator_steps: {type: integer}
        case_tables: {type: object, description: 'with include_case_tables: trajectory, mass and propulsion in the case wire form'}
        provenance: {$ref: '#/components/schemas/Provenance'}
    AeroEstimateRequest:
      type: object
      additionalProperties: false
      description: '`geometry`, or a whole case (for example a bundled example) whose `vehicle.geometry` is used; the rest of the case is accepted and not used.'
      properties:
        units: {$ref: '#/components/schemas/CaseUnits'}
        geometry: {$ref: '#/components/schemas/AeroGeometry'}
        vehicle: {type: object, description: 'a case vehicle with `geometry` (AeroGeometry)'}
        asymmetries: {type: object, description: 'accepted, not used'}
        trajectory: {type: object, description: 'accepted, not used'}
        options:
          type: object
          additionalProperties: false
          properties:
            units: {$ref: '#/components/schemas/ResultUnits'}
            aero_model: {type: string, description: 'accepted (common option), not used'}
            p_res_form: {type: string, description: 'accepted (common option), not used'}
            mach:
              type: array
              items: {type: number, minimum: 0, maximum: 10}
              minItems: 1
              maxItems: 200
              description: strictly increasing
              default: [0, 0.3, 0.6, 0.8, 0.9, 1.1, 1.3, 1.5, 2, 2.5, 3, 4, 5, 6]
            x_cg_m: {type: number, minimum: 0, description: c.g. station for C_mq; without it C_mq is not estimated}
            altitude_m: {type: number, minimum: -5000, maximum: 100000, default: 0, description: 'the altitude of the drag''s Reynolds number (US76), with geometry.length_m'}
            roll_model:
              type: string
              enum: [strip_theory, openrocket_like]
              default: strip_theory
              description: 'strip_theory: the fin''s own lift slope in roll forcing and damping (p_ss = V delta int c r dr / int c r^2 dr, the classical result; default, see README "Roll model"). openrocket_like: K_T(B) on the forcing and the 2-D section slope in the damping, as OpenRocket and a 6-DOF peer.'
            interference:
              type: string
              enum: [barrowman, slender_body]
              default: barrowman
              description: 'fin-body interference on the fins'' normal force, tau = R/(s + R). barrowman: K_T(B) = 1 + tau (Barrowman 1967, as OpenRocket). slender_body: K_W(B) + K_B(W) = (1 + tau)^2 of slender-body theory (NACA Report 1307), with the lift carried over onto the body (docs/physics.md §11)'
            nonlinear:
              type: string
              enum: [auto, 'on', 'off']
              default: auto
              description: 'the C_N/C_m tables with body lift; auto: when geometry.length_m is given'
            angles_deg:
              type: array
              items: {type: number, minimum: 0, maximum: 89}
              maxItems: 100
              description: 'angles of the nonlinear tables, from 0, strictly increasing; default 0,1,2,3,4,5,6,8,10,12,15,20,25,30'
            induced_roll: {$ref: '#/components/schemas/InducedRollShape'}
    InducedRollShape:
      type: object
      additionalProperties: false
      required: [alpha_star_deg, c_li_peak]
      description: 'The seed''s induced-roll shape from its two vortex parameters, not an estimate from geometry (docs/physics.md §2 and §11): nonlinear.c_li = 4 c_li_peak (a/a*)(1 - a/a*), the coefficient of sin(N phi_a); zero at 0 and at alpha*, c_li_peak at alpha*/2, negative beyond alpha*; the same at every Mach. Tabulated on the tables'' angles (angles_deg) with alpha*/2 and alpha* added.'
      properties:
        alpha_star_deg: {type: number, minimum: 0.1, maximum: 89, description: 'alpha*, the angle at which the induced roll changes sign (where the gamma family''s curves meet, docs/physics.md §4)'}
        c_li_peak: {type: number, minimum: -1, maximum: 1, description: 'C_lI at alpha*/2'}
    AeroGeometry:
      type: object
      additionalProperties: false
      required: [reference_diameter_m, nose]
      description: Stations from the nose tip. The body tube between components carries no normal force at small angles (Barrowman); with length_m it carries body lift in the nonlinear tables.
      properties:
        source: {description: free-form provenance}
        reference_diameter_m: {type: number, minimum: 0.001, maximum: 100}
        length_m: {type: number, minimum: 0, maximum: 1000, default: 0, description: 'body length, nose tip to base, for body lift and drag; 0: not given'}
        roughness_m: {type: number, minimum: 0, maximum: 0.01, default: 6.0e-5, description: 'surface roughness height for the skin friction (6e-5: regular paint; OpenRocket''s finishes: rough 5e-4, unfinished 1.5e-4, smooth 2e-5, polished 2e-6)'}
        launch_guides:
          type: array
          maxItems: 32
          description: launch lugs and rail buttons, for the drag only (a rail button as the solid lug of its frontal area)
          items:
            type: object
            additionalProperties: false
            required: [outer_radius_m, length_m]
            properties:
              outer_radius_m: {type: number, minimum: 1.0e-6, maximum: 1}
              inner_radius_m: {type: number, minimum: 0, default: 0}
              length_m: {type: number, minimum: 0}
              count: {type: integer, minimum: 1, maximum: 64, default: 1}
        nose:
          type: object
          additionalProperties: false
          required: [length_m]
          properties:
            shape: {type: string, enum: [ogive, cone, ellipsoid, power, parabolic, haack], default: ogive, description: 'ogive: tangent ogive'}
            shape_parameter: {type: number, minimum: 0, maximum: 1, description: 'power exponent (0, 1] (default 0.5), parabolic K [0, 1], Haack C [0, 1/3] (0: von Karman)'}
            length_m: {type: number, minimum: 0.00001, maximum: 1000}
            base_diameter_m: {type: number, minimum: 0, maximum: 1000, default: 0, description: '0: the reference diameter'}
        transitions:
          type: array
          maxItems: 32
          items:
            type: object
            additionalProperties: false
            required: [x_m, length_m, fore_diameter_m, aft_diameter_m]
            description: conical shoulder or boattail
            properties:
              x_m: {type: number, minimum: 0, maximum: 1000, description: station of the fore end}
              length_m: {type: number, minimum: 0.00001, maximum: 1000}
              fore_diameter_m: {type: number, minimum: 0, maximum: 1000}
              aft_diameter_m: {type: number, minimum: 0, maximum: 1000}
        fins:
          type: array
          maxItems: 8
          items:
            type: object
            additionalProperties: false
            required: [root_chord_m, tip_chord_m, span_m, root_le_x_m]
            description: a set of identical trapezoidal fins
            properties:
              count: {type: integer, minimum: 1, maximum: 16, default: 4}
              root_chord_m: {type: number, minimum: 0.00001, maximum: 1000}
              tip_chord_m: {type: number, minimum: 0, maximum: 1000}
              span_m: {type: number, minimum: 0.00001, maximum: 1000, description: 'one fin, root to tip'}
              sweep_m: {type: number, default: 0, description: 'root leading edge to tip leading edge, along the axis'}
              root_le_x_m: {type: number, minimum: 0, maximum: 1000}
              body_diameter_m: {type: number, minimum: 0, maximum: 1000, default: 0, description: '0: the reference diameter'}
              thickness_m: {type: number, minimum: 0, maximum: 1, default: 0, description: 'panel thickness, for the drag (0: no fin pressure drag)'}
              cross_section: {type: string, enum: [square, rounded, airfoil], default: rounded, description: 'edges, for the drag'}
    AeroTables:
      type: object
      additionalProperties: false
      description: The vehicle's linear aerodynamic derivatives against Mach, as columns (optional ones default to zero).
      required: [mach, c_n_alpha_per_rad, x_cp_m]
      properties:
        mach: {$ref: '#/components/schemas/Series'}
        c_n_alpha_per_rad: {$ref: '#/components/schemas/Series', items: {type: number, exclusiveMinimum: 0, maximum: 100000}}
        x_cp_m: {$ref: '#/components/schemas/Series', items: {type: number, minimum: 0, maximum: 1000}}
        c_a: {$ref: '#/components/schemas/Series', items: {type: number, minimum: -100000, maximum: 100000}}
        c_mq: {$ref: '#/components/schemas/Series', items: {type: number, minimum: -100000, maximum: 100000}, description: 'per (q d / V)'}
        c_lp: {$ref: '#/components/schemas/Series', items: {type: number, minimum: -100000, maximum: 100000}, description: 'per (p d / 2V)'}
        c_l_delta_per_rad: {$ref: '#/components/schemas/Series', items: {type: number, minimum: -100000, maximum: 100000}}
        c_npa: {$ref: '#/components/schemas/Series', items: {type: number, minimum: -100000, maximum: 100000}, description: 'Magnus, per (p d / V) per rad'}
    AeroFromGeometry:
      type: object
      additionalProperties: false
      required: [estimate]
      description: |
        The vehicle's aerodynamics from its `geometry` (required) by the models of
        /v1/aero/estimate (docs/physics.md §11), computed when the case is read: the same as
        pasting that result. The estimate fills `c_n_alpha_per_rad`, `x_cp_m`,
        `c_l_delta_per_rad`, `c_lp` and `c_mq` (giving one of them here is a 422), and, with
        body lift (`geometry.length_m`), `nonlinear.c_n` and `nonlinear.c_m` about the nose
        tip; `nonlinear` may then hold only the induced tables. With `estimate.induced_roll`,
        `nonlinear.c_li` in the seed's shape. `geometry.reference_diameter_m` must equal the
        vehicle's.
      properties:
        estimate:
          type: object
          additionalProperties: false
          properties:
            roll_model: {type: string, enum: [strip_theory, openrocket_like], default: strip_theory}
            interference: {type: string, enum: [barrowman, slender_body], default: barrowman, description: as /v1/aero/estimate's options.interference}
            x_cg_m: {type: number, minimum: 0, description: 'the c.g. of C_mq; default the mean of the mass table''s c.g. (of the generated stack''s with `trajectory.generate`)'}
            altitude_m: {type: number, minimum: -5000, maximum: 100000, default: 0, description: the altitude of the drag's Reynolds number}
            nonlinear: {type: string, enum: [auto, 'on', 'off'], default: auto, description: 'the body-lift tables; auto: with geometry.length_m'}
            angles_deg:
              type: array
              items: {type: number, minimum: 0, maximum: 89}
              maxItems: 100
              description: 'the tables'' angles, from 0, strictly increasing; default 0..30 deg'
            induced_roll: {$ref: '#/components/schemas/InducedRollShape', description: 'fills nonlinear.c_li (then not given in nonlinear)'}
        mach: {type: array, items: {type: number, minimum: 0, maximum: 10}, maxItems: 200, description: 'the grid; default /v1/aero/estimate''s'}
        c_a: {$ref: '#/components/schemas/Series', items: {type: number, minimum: -100000, maximum: 100000}, description: 'on `mach` (required with it); default the drag estimate with geometry.length_m, else 0'}
        c_npa: {$ref: '#/components/schemas/Series', items: {type: number, minimum: -100000, maximum: 100000}, description: 'Magnus, on `mach`; default 0'}
    AeroEstimateResult:
      type: object
      required: [status, estimates, aero, notes, provenance]
      properties:
        status: {type: string, enum: [estimated]}
        message: {type: string}
        estimates:
          type: array
          items:
            type: object
            properties:
              mach: {type: number}
              regime: {type: string, enum: [subsonic, transonic_blend, supersonic]}
              c_n_alpha_per_rad: {type: number}
              x_cp_m: {type: number}
              c_l_delta_per_rad: {type: number}
              c_lp: {type: number, description: 'per (p d / 2V)'}
              c_mq: {type: [number, 'null'], description: 'per (q d / V); null without x_cg_m'}
              c_a: {type: number, description: 'zero-lift axial force (drag) coefficient, with geometry.length_m (docs/physics.md §11)'}
              drag:
                type: object
                description: the parts of c_a, and the body's Reynolds number
                properties:
                  friction: {type: number}
                  pressure: {type: number}
                  base: {type: number}
                  reynolds: {type: number}
              components:
                type: array
                items:
                  type: object
                  properties:
                    name: {type: string}
                    c_n_alpha_per_rad: {type: number}
                    x_cp_m: {type: number}
                    cp_fraction_of_mac: {type: number, description: 'fins: (x_cp - x_MAC,LE) / MAC'}
        aero: {type: object, description: 'columns of vehicle.aero: mach, c_n_alpha_per_rad, x_cp_m, c_l_delta_per_rad, c_lp (and c_mq with x_cg_m, c_a with geometry.length_m)'}
        nonlinear: {type: object, description: 'vehicle.nonlinear form: moment_reference_x_m (0, the nose tip), c_n and c_m tables {angle_deg, mach, values} (with body lift), c_li (with options.induced_roll)'}
        body_planform: {type: object, properties: {area_m2: {type: number}, centroid_x_m: {type: number}}}
        warnings: {type: array, items: {type: string}}
        validity:
          type: object
          properties:
            subsonic_max_mach: {type: number}
            supersonic_min_mach: {type: number}
        notes: {type: array, items: {type: string}, description: the source and the validity of each formula}
        provenance: {$ref: '#/components/schemas/Provenance'}
    ImportResult:
      type: object
      required: [status, case, warnings, to_complete, provenance]
      properties:
        status: {type: string, enum: [imported]}
        message: {type: string}
        case: {$ref: '#/components/schemas/CaseRequest'}
        warnings:
          type: array
          description: what the file has that rollres cannot represent or approximates, by code (see the operation)
          items:
            type: object
            required: [code, message]
            properties:
              code: {type: string}
              message: {type: string}
        to_complete:
          type: array
          description: what the case still needs and why, each with a JSON Pointer into `case`
          items:
            type: object
            required: [pointer, why]
            properties:
              pointer: {type: string}
              why: {type: string}
        flight:
          type: object
          description: 'the trajectory''s source: the simulation and flight phase (flight_data), or the generated flight''s motor, apogee (above the site) and burnout velocity with OpenRocket''s beside them (generated)'
          properties:
            trajectory: {type: string, enum: [flight_data, generated]}
            apogee_m: {type: number}
            burnout_velocity_m_s: {type: number}
            liftoff_mass_kg: {type: number}
            motor: {type: object, additionalProperties: true}
            openrocket:
              type: object
              properties:
                simulation: {type: string}
                apogee_m: {type: number}
                burnout_velocity_m_s: {type: number}
            simulation: {type: string}
            stages_attached: {type: integer}
            start_event: {type: string}
            t_start_s: {type: number}
            end_event: {type: string}
            t_end_s: {type: number}
        openrocket:
          type: object
          description: "OpenRocket's own figures at the case's trajectory times (null where it stored NaN): time_s, mach, angle_of_attack_rad, normal_force_coefficient, cp_x_m, cg_x_m, stability_margin_calibers, axial_drag_coefficient, roll_rate_rad_s"
          additionalProperties: true
        comparison:
          type: object
          properties:
            stability_margin:
              type: [object, 'null']
              description: the estimate's static margin (its body lift at OpenRocket's angle of attack, OpenRocket's c.g.) against OpenRocket's, over the points up to 5 deg
              properties:
                points: {type: integer}
                openrocket_mean_calibers: {type: number}
                estimate_mean_calibers: {type: number}
                max_abs_difference_calibers: {type: number}
                note: {type: string}
        design:
          type: object
          description: the design as read (stages, motors of the default configuration, mass components and overrides, simulations and which was used)
          additionalProperties: true
        provenance: {$ref: '#/components/schemas/Provenance'}
    FlexRequest:
      type: object
      additionalProperties: false
      required: [vehicle, trajectory]
      description: '`vehicle.structure` is required (FlexStructure); `vehicle.fin_structure` couples the fins to the body: the fin lump''s lift is scaled by the fins'' effectiveness in the elastic solve, and their losses enter dC_Na, dC_ma, dC_ld and dC_lp (correction.fins).'
      properties:
        units: {$ref: '#/components/schemas/CaseUnits'}
        vehicle: {$ref: '#/components/schemas/Vehicle'}
        asymmetries: {$ref: '#/components/schemas/Asymmetries'}
        trajectory: {$ref: '#/components/schemas/Trajectory'}
        options: {$ref: '#/components/schemas/FlexOptions'}
    FlexStructure:
      type: object
      additionalProperties: false
      required: [blocks, segments]
      properties:
        blocks:
          type: array
          maxItems: 2000
          items:
            type: object
            additionalProperties: false
            required: [mass_kg, x_m]
            properties:
              name: {type: string}
              mass_kg: {type: number, exclusiveMinimum: 0}
              x_m: {type: number, description: c.g. station of the block from the nose}
              length_m: {type: number, minimum: 0, default: 0, description: 'axial extent centred on x_m; blocks may not overlap'}
              pitch_inertia_kg_m2: {type: number, minimum: 0, default: 0, description: about the block's own c.g.}
              roll_inertia_kg_m2: {type: number, minimum: 0, default: 0, description: 'twist modes; i_y = i_z = Ix/2 in the five-point form'}
              sigma_y_kg_m: {type: number, default: 0, description: static unbalance sum m y}
              sigma_z_kg_m: {type: number, default: 0, description: static unbalance sum m z}
              source: {description: free-form provenance of the numbers}
        segments:
          type: array
          maxItems: 2000
          description: contiguous, from the nose (0) to the aft end, which sets the body length
          items:
            type: object
            additionalProperties: false
            required: [x_start_m, x_end_m, gj_n_m2]
            properties:
              x_start_m: {type: number}
              x_end_m: {type: number}
              rigid: {type: boolean, default: false, description: 'rigid in bending (both planes): its nodes move with the segment''s first node and EI is not needed. For stiff bodies on soft joints: an EI many decades above the joints'' springs swamps them in the stiffness matrix and costs the lowest modes their accuracy.'}
              ei_y_n_m2: {type: number, minimum: 1, maximum: 1000000000000000, description: 'pitch-plane bending (deflection along z); required unless rigid'}
              ei_z_n_m2: {type: number, minimum: 1, maximum: 1000000000000000, description: 'yaw-plane bending; default ei_y_n_m2'}
              gj_n_m2: {type: number, minimum: 1, maximum: 1000000000000000}
              mass_per_length_kg_m: {type: number, minimum: 0, default: 0}
              roll_inertia_per_length_kg_m: {type: number, minimum: 0, default: 0}
              source: {}
        joints:
          type: array
          maxItems: 200
          items:
            type: object
            additionalProperties: false
            required: [x_m, k_y_n_m_rad]
            properties:
              name: {type: string}
              x_m: {type: number, description: strictly inside the body}
              k_y_n_m_rad: {type: number, minimum: 1, maximum: 1000000000000000, description: pitch-plane rotational stiffness}
              k_z_n_m_rad: {type: number, minimum: 1, maximum: 1000000000000000, description: 'yaw plane; default k_y_n_m_rad'}
              slop_deg: {type: number, minimum: 0, maximum: 10, default: 0}
              source: {}
        normal_force_distribution:
          type: object
          additionalProperties: false
          required: [x_m, weight]
          description: 'relative weights of dC_N/dx at stations, scaled to C_Na. Absent: a nose lump at 1.4 d and a fin lump d/2 from the base, weighted to reproduce x_cp (reconstructed).'
          properties:
            x_m: {type: array, items: {type: number}}
            weight: {type: array, items: {type: number, minimum: 0}}
            source: {}
        five_point_radius_m: {type: number, minimum: 0, default: 0, description: '0: half the reference diameter'}
        trim_station_m: {type: number, minimum: 0, default: 0, description: where the C_m0 couple is applied}
        source: {}
    FlexOptions:
      type: object
      additionalProperties: false
      properties:
        units: {$ref: '#/components/schemas/ResultUnits'}
        aero_model: {type: string, enum: [auto, linear, nonlinear], default: auto}
        p_res_form: {type: string, enum: [exact, seed], default: exact}
        time_s: {type: [number, 'null'], description: 'the resonance time to evaluate at; default: where p_ss first reaches p_res'}
        min_elements: {type: integer, minimum: 4, maximum: 400, default: 60, description: 'the body is cut into at least this many elements, more at joints, blocks and load points; the mesh may have at most 400 elements in all (a 422 names the count): the dense eigensolutions cost the cube of its size and cannot be interrupted by a cancellation'}
        elastic_modes: {type: integer, minimum: 0, maximum: 200, default: 40, description: 'per plane, lowest first; 0 keeps every finite-frequency mode, at most 200'}
        slop: {type: boolean, default: true}
        centrifugal: {type: boolean, default: true}
        aero_stiffness: {type: boolean, default: true}
        follower_thrust: {type: boolean, default: true}
        geometric_stiffness: {type: boolean, default: false, description: 'the beam geometric stiffness K_G of the axial load (docs/physics.md §6, optional): compression softens the body in bending. Its drag part scales with qbar and enters critical_qbar_pa; see correction.axial_load.'}
        max_slop_iterations: {type: integer, minimum: 1, maximum: 10000, default: 50}
        iterate: {type: boolean, default: false, description: run the RPM-FLEXCOR passes}
        max_passes: {type: integer, minimum: 1, maximum: 20, default: 10, description: 'a cap: the passes stop as soon as the tolerance changes by less than convergence_fraction'}
        convergence_fraction: {type: number, minimum: 1.0e-9, maximum: 1, default: 0.05}
        relaxation: {type: number, exclusiveMinimum: 0, maximum: 1, default: 1, description: 'weight of each new pass''s equivalent asymmetries against the previous pass''s (from pass 2); 1 is the seed''s plain passes'}
        dcg_form: {type: string, enum: [self_trim, seed_linear], default: self_trim, description: 'the DELCG form of the `delcg` tolerance (as /v1/cg-tolerance options.dcg_form)'}
        gamma_family_deg: {type: array, minItems: 1, maxItems: 64, items: {type: number, minimum: -360, maximum: 360}, description: 'the Gamma family of the `delcg` tolerance, as /v1/cg-tolerance options.gamma_family_deg (default: five orientations over one fin period), so that pass 0 is that analysis''s rigid tolerance'}
        tolerance: {type: string, enum: [auto, delcg, cg_offset, c_m0_intercept, eps_intercept], default: auto, description: '`auto` and `delcg`: the c.g. tolerance of /v1/cg-tolerance (minimum over the window, over options.gamma_family_deg); the next pass evaluates FLEXCOR at the time that set it. `cg_offset`: the smallest offset at the one FLEXCOR time. `c_m0_intercept`, `eps_intercept`: the magnitude that holds resonance with no offset at that time (needs induced roll).'}
        shapes_reported: {type: integer, minimum: 0, maximum: 50, default: 4, description: mode shapes included per plane}
        rigid_state: {type: string, enum: [linear_trim, resonance], default: linear_trim, description: '`linear_trim`: the linear RPM resonant trim at p = p_res (with the c.g. offset). `resonance`: the state of /v1/resonance and /v1/cg-tolerance (closed form, or the seed''s p1/p2 point for nonlinear aerodynamics; without the c.g. offset)'}
    FlexResult:
      type: object
      required: [status, message, resonance, rigid_state, modes, correction, provenance]
      properties:
        status: {type: string, enum: [ok, divergence, slop_not_settled]}
        message: {type: string}
        resonance:
          type: object
          properties:
            time_s: {type: number}
            crossed: {type: boolean}
            closest_p_ss_over_p_res: {type: number}
        rigid_state: {$ref: '#/components/schemas/FlexState'}
        modes:
          type: object
          properties:
            rigid: {type: object, properties: {mass_kg: {type: number}, x_cg_m: {type: number}, pitch_inertia_kg_m2: {type: number}}}
            station_m: {type: array, items: {type: number}}
            pitch: {type: array, items: {$ref: '#/components/schemas/FlexMode'}}
            yaw: {type: array, items: {$ref: '#/components/schemas/FlexMode'}}
            twist:
              type: array
              items: {type: object, properties: {omega_rad_s: {type: number}, frequency_hz: {type: number}, generalized_inertia_kg_m2: {type: number}}}
        correction: {$ref: '#/components/schemas/FlexCorrection'}
        iteration:
          type: object
          properties:
            status: {type: string, enum: [converged, converged_without_tolerance, not_converged, divergence, no_tolerance]}
            message: {type: string}
            converged_on: {type: string, enum: [tolerance, resonant_alpha_t, ''], description: 'the measure of change; the resonant trim amplitude when a pass has no tolerance'}
            tolerance: {type: string, enum: [delcg, cg_offset, c_m0_intercept, eps_intercept]}
            tolerance_units: {type: string, enum: [m, c_m0, rad]}
            time_s: {type: number}
            passes:
              type: array
              items:
                type: object
                properties:
                  pass: {type: integer, description: 0 is the rigid vehicle}
                  tolerance: {type: [number, 'null']}
                  tolerance_status: {type: string}
                  change_fraction: {type: [number, 'null']}
                  rpm_alpha_t_deg: {type: number, description: RPM's resonant trim amplitude on this pass's corrected vehicle}
                  state: {$ref: '#/components/schemas/FlexState'}
        provenance: {$ref: '#/components/schemas/Provenance'}
    FlexState:
      type: object
      properties:
        time_s: {type: number}
        p_res_deg_s: {type: number}
        alpha_deg: {type: number}
        beta_deg: {type: number}
        alpha_t_deg: {type: number}
        p_deg_s: {type: number}
        q_deg_s: {type: number}
        r_deg_s: {type: number}
        qbar_pa: {type: number}
        mach: {type: number}
    FlexMode:
      type: object
      properties:
        omega_rad_s: {type: number}
        frequency_hz: {type: number}
        generalized_mass_kg: {type: number, description: with the largest deflection 1}
        deflection: {type: array, items: {type: number}, description: 'at modes.station_m (first shapes_reported modes)'}
    FlexCorrection:
      type: object
      properties:
        status: {type: string, enum: [ok, divergence, slop_not_settled]}
        message: {type: string}
        critical_qbar_pa: {type: [number, 'null']}
        critical_p_deg_s: {type: [number, 'null']}
        critical_thrust_n: {type: [number, 'null'], description: 'the thrust at which E loses positive definiteness at this qbar and spin (the follower and K_G thrust terms scaled together); null when none. A dead thrust with geometric_stiffness buckles a free-free body (17.24 EI/L^2 for a uniform beam); a follower thrust alone does not (Beck''s column loses stability by flutter, which this steady solve cannot show).'}
        qbar_margin: {type: [number, 'null']}
        rows: {type: array, items: {type: string}}
        columns: {type: array, items: {type: string}}
        f_e_inv_a: {type: array, items: {type: array, items: {type: number}}, description: '6 x 5, SI per unit rigid variable'}
        f_e_inv_c: {type: array, items: {type: array, items: {type: number}}, description: 6 x 1}
        derivatives:
          type: object
          properties:
            d_c_n_alpha_per_rad: {type: number}
            d_c_m_alpha_per_rad: {type: number, description: about the c.g.}
            d_c_mq: {type: number}
            d_c_a: {type: number, description: 'second order, at the solved state'}
            d_c_l_delta_per_rad: {type: number, description: from fin_structure when given}
            d_c_lp: {type: number}
        relative: {type: object, additionalProperties: {type: [number, 'null']}}
        equivalent_asymmetries:
          type: object
          properties:
            d_c_m0: {type: number}
            d_c_m0_angle_deg: {type: number}
            d_thrust_misalignment_deg: {type: number}
            d_thrust_misalignment_angle_deg: {type: number}
            d_nozzle_offset_m: {type: number}
            d_nozzle_offset_angle_deg: {type: number}
        slop:
          type: object
          properties:
            iterations: {type: integer}
            joints:
              type: array
              items:
                type: object
                properties:
                  name: {type: string}
                  x_m: {type: number}
                  bending_moment_nm: {type: number}
                  bending_moment_angle_deg: {type: number}
                  kink_deg: {type: number}
                  kink_angle_deg: {type: number}
        deflection:
          type: object
          properties:
            station_m: {type: array, items: {type: number}}
            v_m: {type: array, items: {type: number}}
            w_m: {type: array, items: {type: number}}
        fins:
          type: object
          description: 'present when the request has vehicle.fin_structure: the fins coupled to the body (docs/physics.md §7). The fin lump (the aft-most normal-force station; the default distribution''s fin lump) carries lift_effectiveness times its rigid share in the elastic solve, and the fins'' own losses are included in derivatives.d_c_n_alpha_per_rad, d_c_m_alpha_per_rad, d_c_l_delta_per_rad and d_c_lp, for the single correction and every RPM-FLEXCOR pass (reconstructed). applied is false past the fins'' divergence dynamic pressure (then left out, with a warning).'
          properties:
            applied: {type: boolean}
            lift_effectiveness: {type: number}
            roll_damping_effectiveness: {type: number}
            divergence_qbar_pa: {type: [number, 'null'], description: null when the fin cannot diverge}
            fin_lump_x_m: {type: number}
            fin_lump_c_n_alpha_per_rad: {type: number, description: the fin lump's rigid share of C_Na}
        axial_load:
          type: object
          description: 'the axial load at the beam elements'' midpoints, compression positive: D + a m_fwd(x) - T [x > x_nozzle], with a = (T - D)/m and the axial aerodynamic force D = C_A qbar A at the nose (reconstructed). Reported whether or not geometric_stiffness is on.'
          properties:
            x_m: {type: array, items: {type: number}}
            compression_n: {type: array, items: {type: number}}
    FinsStructure:
      type: object
      additionalProperties: false
      required: [root_chord_m, tip_chord_m, span_m, root_thickness_m, torque_box]
      properties:
        root_chord_m: {type: number, minimum: 0.00001, maximum: 1000}
        tip_chord_m: {type: number, minimum: 0, maximum: 1000}
        span_m: {type: number, minimum: 0.00001, maximum: 1000}
        sweep_m: {type: number, minimum: -1000, maximum: 1000, default: 0, description: leading-edge sweep distance}
        root_thickness_m: {type: number, minimum: 0.00001, maximum: 1000}
        body_radius_m: {type: number, minimum: 0, description: 'default: half the reference diameter'}
        elastic_axis_chord_fraction: {type: number, minimum: 0, maximum: 1, default: 0.5}
        shear_modulus_pa: {type: number, minimum: 0, default: 0, description: 'G for TN 4197 and, with cells, G J'}
        cells:
          type: object
          additionalProperties: false
          required: [cell_area_m2, walls]
          properties:
            cell_area_m2: {type: array, maxItems: 20, items: {type: number, exclusiveMinimum: 0}}
            walls:
              type: array
              maxItems: 100
              items:
                type: object
                additionalProperties: false
                required: [length_m, thickness_m]
                properties:
                  length_m: {type: number, minimum: 0.00001, maximum: 1000}
                  thickness_m: {type: number, minimum: 0.00001, maximum: 1000}
                  cell_a: {type: integer, minimum: 0, default: 0}
                  cell_b: {type: integer, minimum: -1, default: -1, description: '-1: outer skin'}
        torque_box:
          type: object
          additionalProperties: false
          required: [root_width_m, tip_width_m, root_depth_m, tip_depth_m, ei_root_n_m2]
          properties:
            root_width_m: {type: number, minimum: 0.00001, maximum: 1000}
            tip_width_m: {type: number, minimum: 0.00001, maximum: 1000}
            root_depth_m: {type: number, minimum: 0.00001, maximum: 1000}
            tip_depth_m: {type: number, minimum: 0.00001, maximum: 1000}
            gj_root_n_m2: {type: number, minimum: 1, maximum: 1000000000000000, description: 'required unless cells and shear_modulus_pa are given'}
            ei_root_n_m2: {type: number, minimum: 1, maximum: 1000000000000000}
            elastic_axis_tip_m: {type: number, default: 0, description: 'sets K_tb = K_bb X_EA,tip'}
            source: {}
        source: {}
    FinsRequest:
      type: object
      additionalProperties: false
      required: [vehicle, trajectory]
      description: '`vehicle.fin_structure` is required (FinsStructure).'
      properties:
        units: {$ref: '#/components/schemas/CaseUnits'}
        vehicle: {$ref: '#/components/schemas/Vehicle'}
        asymmetries: {$ref: '#/components/schemas/Asymmetries'}
        trajectory: {$ref: '#/components/schemas/Trajectory'}
        options:
          type: object
          additionalProperties: false
          properties:
            units: {$ref: '#/components/schemas/ResultUnits'}
            aero_model: {type: string, enum: [auto, linear, nonlinear], default: auto}
            p_res_form: {type: string, enum: [exact, seed], default: exact}
            times_s: {type: array, maxItems: 10000, items: {type: number}, description: 'default: every trajectory point'}
            incidence_deg: {type: number, minimum: 0, maximum: 30, default: 1, description: 'for tip_twist_deg'}
    FinsResult:
      type: object
      required: [status, message, torque_box, elastic_axis, summary, rows, series, provenance]
      properties:
        status: {type: string, enum: [ok, divergence, flutter_margin_exceeded]}
        message: {type: string}
        torque_box:
          type: object
          properties:
            k_tt_n_m_per_rad: {type: number}
            k_bb_n_per_m: {type: number}
            k_tb_n: {type: number}
            gj_root_n_m2: {type: number}
            ei_root_n_m2: {type: number}
            taper: {type: object, additionalProperties: {type: number}}
        torsion_constant_m4: {type: [number, 'null']}
        elastic_axis: {type: object}
        summary:
          type: object
          properties:
            min_divergence_margin: {type: [number, 'null']}
            min_divergence_margin_time_s: {type: number}
            min_flutter_margin: {type: [number, 'null']}
            min_flutter_margin_time_s: {type: number}
        rows: {type: integer}
        series:
          type: object
          description: 'columns of equal length; null where not defined (past divergence, no flutter estimate)'
          additionalProperties: {type: array, items: {type: [number, 'null']}}
        provenance: {$ref: '#/components/schemas/Provenance'}
