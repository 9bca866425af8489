#!/usr/bin/env python3
"""Issue 16's store figures, in one command, against real processes:

    /usr/bin/python3 bench/replicas_bench.py build/release/rollres

- per-shard overhead: 300 empty selftest shards on one worker; (finished_at - started_at) / 300
  is a shard's claim, lease and write (two commits), on SQLite and on PostgreSQL;
- submission latency: 200 sequential 202s of a one-shard job (one keep-alive connection),
  p50 and p99, on both engines;
- scaling: a 60-shard contour sweep (aerobee150, C_m0) with one replica and with two replicas
  (one worker each) on one PostgreSQL; the ratio of the two run times. Twice: the bare sweep
  (shards of ~20 ms, where a shard's fixed costs show) and with each shard's verification runs
  (options.verify), the shards a real sweep has.

It starts its own PostgreSQL (Debian's, initdb into a temporary directory, as the `postgres`
user when run as root) and its own servers, and stops them. Figures from a shared machine
are only as good as its quietest minute: run it twice and read the ratio, not the times.
"""
import datetime, http.client, json, os, pwd, shutil, socket, subprocess, sys, tempfile, time

PG_BIN = os.environ.get("ROLLRES_PG_BINDIR", "/usr/lib/postgresql/15/bin")


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Postgres:
    def __init__(self):
        self.dir = tempfile.mkdtemp(prefix="rollres-pg-")
        self.port = free_port()
        self.user = None
        if os.geteuid() == 0:
            self.user = "postgres"
            pw = pwd.getpwnam(self.user)
            os.chown(self.dir, pw.pw_uid, pw.pw_gid)
        self._run([f"{PG_BIN}/initdb", "-D", f"{self.dir}/data", "-U", "rollres", "-A", "trust"])
        self._run([f"{PG_BIN}/pg_ctl", "-D", f"{self.dir}/data", "-l", f"{self.dir}/pg.log", "-w", "-o",
                   f"-p {self.port} -k {self.dir} -c listen_addresses=127.0.0.1", "start"])
        self.n = 0

    def _run(self, cmd):
        if self.user:
            cmd = ["su", self.user, "-s", "/bin/sh", "-c", " ".join(f"'{c}'" for c in cmd)]
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)

    def fresh(self):
        self.n += 1
        name = f"b{self.n}"
        subprocess.run([f"{PG_BIN}/psql", "-q", "-h", "127.0.0.1", "-p", str(self.port), "-U", "rollres", "-d",
                        "postgres", "-c", f"CREATE DATABASE {name}"], check=True)
        return f"postgresql://rollres@127.0.0.1:{self.port}/{name}"

    def stop(self):
        self._run([f"{PG_BIN}/pg_ctl", "-D", f"{self.dir}/data", "-m", "fast", "-w", "stop"])
        shutil.rmtree(self.dir, ignore_errors=True)


class Server:
    def __init__(self, binary, store=None, name="bench", workers=1):
        self.dir = tempfile.mkdtemp(prefix="rollres-bench-")
        self.port = free_port()
        args = [binary, "serve", "--port", str(self.port), "--data-dir", self.dir, "--workers", str(workers),
                "--sync-reserved-workers", "0", "--queue-limit", "10000", "--replica-id", name]
        if store:
            args += ["--store", store]
        self.p = subprocess.Popen(args, env=dict(os.environ, ROLLRES_ENABLE_SELFTEST="1"),
                                  stderr=open(f"{self.dir}/stderr.log", "w"))
        for _ in range(400):
            try:
                if self.request("GET", "/readyz")[0] == 200:
                    return
            except OSError:
                time.sleep(0.05)
        raise RuntimeError(f"{binary} serve did not become ready: " + open(f"{self.dir}/stderr.log").read())

    def request(self, method, path, body=None, headers=None):
        c = getattr(self, "c", None) or http.client.HTTPConnection("127.0.0.1", self.port, timeout=60)
        self.c = c
        try:
            c.request(method, path, body, headers or {})
            r = c.getresponse()
            return r.status, r.read()
        except OSError:
            self.c = None
            raise

    def submit(self, path, body):
        st, text = self.request("POST", path, json.dumps(body),
                                {"Prefer": "respond-async", "Content-Type": "application/json"})
        if st != 202:
            raise RuntimeError(f"{path}: {st} {text[:300]}")
        return json.loads(text)

    def wait(self, job):
        while True:
            j = json.loads(self.request("GET", job["links"]["self"])[1])
            if j["state"] in ("succeeded", "failed", "cancelled"):
                if j["state"] != "succeeded":
                    raise RuntimeError(json.dumps(j))
                return j
            time.sleep(0.02)

    def stop(self):
        self.p.terminate()
        self.p.wait()
        shutil.rmtree(self.dir, ignore_errors=True)


def seconds(j):
    t = lambda s: datetime.datetime.strptime(s, "%Y-%m-%dT%H:%M:%S.%fZ").timestamp()
    return t(j["finished_at"]) - t(j["started_at"])


def engine_figures(binary, store):
    s = Server(binary, store)
    try:
        n = 300
        per_shard_ms = seconds(s.wait(s.submit("/v1/selftest", {"shards": n, "shard_ms": 0}))) / n * 1e3
        lat = []
        for _ in range(200):
            t0 = time.perf_counter()
            s.submit("/v1/selftest", {"shards": 1, "shard_ms": 0})
            lat.append((time.perf_counter() - t0) * 1e3)
        lat.sort()
        return per_shard_ms, lat[100], lat[197]
    finally:
        s.stop()


def sweep_seconds(binary, pg, replicas, verify):
    uri = pg.fresh()
    servers = [Server(binary, uri, f"r{i}") for i in range(replicas)]
    try:
        case = json.loads(servers[0].request("GET", "/v1/examples/aerobee150")[1])
        case["options"] = {"sweep": {"parameter": "c_m0", "values": [i * 5e-5 for i in range(60)]}}
        if verify:  # each shard also flies its two verification runs (options.verify)
            case["options"]["verify"] = {"enabled": True}
        return seconds(servers[0].wait(servers[0].submit("/v1/contours", case)))
    finally:
        for s in servers:
            s.stop()


def main():
    binary = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "build/release/rollres")
    pg = Postgres()
    try:
        for name, store in (("sqlite", None), ("postgresql", pg.fresh())):
            per, p50, p99 = engine_figures(binary, store)
            print(f"{name:10s}  per-shard overhead {per:6.2f} ms   submission p50 {p50:6.2f} ms  p99 {p99:6.2f} ms",
                  flush=True)
        for verify in (False, True):
            one = sweep_seconds(binary, pg, 1, verify)
            two = sweep_seconds(binary, pg, 2, verify)
            name = "contours + verify runs" if verify else "contours"
            print(f"{name}, 60 shards: 1 replica {one:.2f} s ({one / 60 * 1e3:.0f} ms a shard), 2 replicas {two:.2f} s: "
                  f"scaling {one / two:.2f}x", flush=True)
    finally:
        pg.stop()


if __name__ == "__main__":
    main()
