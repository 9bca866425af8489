#!/usr/bin/python3
"""Checks the Dockerfile's requirements without a Docker engine (none runs on these machines,
and hadolint is in neither Debian nor npm). Parses the Dockerfile into stages and instructions
and checks each requirement of the image, then checks the runtime package list against the
shared libraries the built binary really needs (readelf NEEDED, resolved by ldd, owned per
dpkg -S): each must be in `install-deps.sh --runtime` or a direct dependency of a package there.

    dockerfile_check.py REPO_DIR ROLLRES_BINARY
    dockerfile_check.py --self-test REPO_DIR   (each check fails on a Dockerfile that breaks it)

Prints one line per failed requirement and exits 1 when any failed."""
import json
import os
import re
import subprocess
import sys

BASE_PACKAGES = {"libc6", "libstdc++6", "libgcc-s1"}  # in every Debian image


def instructions(text):
    text = re.sub(r"\\\n", " ", text)  # continuation lines
    out = []
    for line in text.splitlines():
        line = line.strip()
        if line and not line.startswith("#"):
            word, _, rest = line.partition(" ")
            out.append((word.upper(), rest.strip()))
    return out


def stages(ins):
    out = []
    for word, rest in ins:
        if word == "FROM":
            out.append({"from": rest, "ins": []})
        elif out:
            out[-1]["ins"].append((word, rest))
    return out


def packages(repo, mode, path=None):
    env = dict(os.environ, INSTALL_DEPS_LIST="1")
    if path is not None:
        env["PATH"] = path
    r = subprocess.run(["/bin/bash", os.path.join(repo, "scripts/install-deps.sh"), mode], env=env,
                       capture_output=True, text=True, check=True)
    return set(r.stdout.split())


def owner(path):
    r = subprocess.run(["dpkg", "-S", os.path.realpath(path)], capture_output=True, text=True)
    if r.returncode != 0:
        r = subprocess.run(["dpkg", "-S", path], capture_output=True, text=True)
    return r.stdout.split(":")[0].strip() if r.returncode == 0 else None


def depends(pkg):
    r = subprocess.run(["dpkg-query", "-W", "-f=${Depends},${Pre-Depends}", pkg], capture_output=True, text=True)
    return {d.strip().split(" ")[0].split(":")[0] for alt in r.stdout.split(",") for d in alt.split("|") if d.strip()}


def needed_libraries(binary):
    """(soname, resolved path) of the binary's direct NEEDED entries."""
    dyn = subprocess.run(["readelf", "-d", binary], capture_output=True, text=True, check=True).stdout
    needed = re.findall(r"\(NEEDED\).*\[(.*)\]", dyn)
    ldd = subprocess.run(["ldd", binary], capture_output=True, text=True, check=True).stdout
    paths = dict(re.findall(r"^\s*(\S+) => (\S+)", ldd, re.M))
    return [(n, paths.get(n)) for n in needed]


def runs(stage):
    return " ".join(r for w, r in stage["ins"] if w == "RUN")


def words(stage):
    return [w for w, _ in stage["ins"]]


def check_runtime(repo, runtime):
    """Only runtime libraries, a HEALTHCHECK on /livez, the binary from the build stage."""
    failures = []
    if "install-deps.sh --runtime" not in runs(runtime):
        failures.append("the runtime stage does not install with install-deps.sh --runtime")
    if re.search(r"apt-get install|-dev\b|build-essential", runs(runtime)):
        failures.append("the runtime stage installs build packages")
    dev = [p for p in packages(repo, "--runtime") if p.endswith("-dev") or p in ("cmake", "build-essential", "npm")]
    if dev:
        failures.append("install-deps.sh --runtime lists build packages: " + " ".join(dev))
    hc = [r for w, r in runtime["ins"] if w == "HEALTHCHECK"]
    if not hc or "NONE" in hc[0].upper():
        failures.append("the runtime stage has no HEALTHCHECK")
    elif "rollres\", \"health\"" not in hc[0] and "/livez" not in hc[0]:
        failures.append("the HEALTHCHECK does not ask /livez: " + hc[0])
    if "--from=" not in " ".join(r for w, r in runtime["ins"] if w == "COPY"):
        failures.append("the runtime stage does not take the binary from the build stage")
    return failures


def volumes(stage):
    out = []
    for w, r in stage["ins"]:
        if w == "VOLUME":
            out += json.loads(r) if r.startswith("[") else r.split()
    return out


def check_user(runtime):
    """A numeric, non-root USER (Kubernetes' runAsNonRoot cannot verify a name), created in the
    image with that uid (and gid), owning every VOLUME, set before the command runs."""
    users = [r.strip() for w, r in runtime["ins"] if w == "USER"]
    if not users:
        return ["the runtime stage sets no USER: it runs as root"]
    m = re.fullmatch(r"(\d+)(?::(\d+))?", users[-1])
    if not m:
        return ["USER " + users[-1] + " is not numeric (UID or UID:GID): runAsNonRoot cannot verify a name"]
    uid, gid = m.group(1), m.group(2)
    if int(uid) == 0 or (gid is not None and int(gid) == 0):
        return ["the runtime stage runs as root or in group root (USER " + users[-1] + ")"]
    failures = []
    run = runs(runtime)
    useradd = next((c for c in re.split(r"&&|;", run) if re.search(r"\buseradd\b", c)
                    and re.search(r"(?:--uid|-u)[ =]" + uid + r"\b", c)), None)
    if useradd is None:
        failures.append("uid " + uid + " is not created in the image (useradd --uid " + uid + ")")
    if gid is not None and not re.search(r"\bgroupadd\b[^&;]*(?:--gid|-g)[ =]" + gid + r"\b", run):
        failures.append("gid " + gid + " is not created in the image (groupadd --gid " + gid + ")")
    owners = {uid} | ({useradd.split()[-1]} if useradd else set())
    for vol in volumes(runtime):
        chowns = re.findall(r"\bchown\s+(?:-R\s+)?([^\s:]+)(?::\S+)?\s+([^&;]*)", run)
        if not any(o in owners and vol in paths.split() for o, paths in chowns):
            failures.append("the volume " + vol + " is not owned by uid " + uid + " (chown " + uid + " " + vol + ")")
    w = words(runtime)
    for cmd in ("ENTRYPOINT", "CMD"):
        if cmd in w and len(w) - 1 - w[::-1].index("USER") > w.index(cmd):
            failures.append("USER comes after " + cmd)
    return failures


def check_build(repo, build):
    """Only the rollres target, without the test, benchmark and browser packages."""
    failures = []
    b = runs(build)
    if "install-deps.sh --build" not in b:
        failures.append("the build stage does not install with install-deps.sh --build")
    for p in ("chromium", "clang", "python3-scipy", "libgtest-dev", "libbenchmark-dev"):
        if p in packages(repo, "--build"):
            failures.append("install-deps.sh --build installs " + p)
    # A Debian image (as a fresh CI machine) has no node: install-deps must bring Debian's.
    for mode in ("--build", ""):
        bare = packages(repo, mode, path="/nonexistent")
        if not {"nodejs", "npm"} <= bare:
            failures.append("install-deps.sh " + (mode or "(default)") + " without node installs no nodejs and npm")
    if not re.search(r"cmake --build \S+ --target rollres\b", b):
        failures.append("the build stage does not build only the rollres target")
    if "-DROLLRES_TESTS=OFF" not in b or "-DROLLRES_BENCH=OFF" not in b:
        failures.append("the build stage configures the tests or benchmarks")
    return failures


def check_layers(repo, build):
    """No whole-tree COPY; packages before sources; docs and tests stay out; every source the
    build reads (${PROJECT_SOURCE_DIR}/X in CMakeLists.txt) is copied."""
    failures = []
    copies = [r for w, r in build["ins"] if w == "COPY"]
    for c in copies:
        srcs = c.split()[:-1]
        if "." in srcs or "./" in srcs:
            failures.append("COPY of the whole tree (a doc edit rebuilds): COPY " + c)
        for s in srcs:
            if re.match(r"(docs|tests|bench|fuzz|README)", s):
                failures.append("the build stage copies " + s)
    cmake = open(os.path.join(repo, "CMakeLists.txt")).read()
    copied = {src.rstrip("/") for c in copies for src in c.split()[:-1]}
    for used in sorted(set(re.findall(r"\$\{PROJECT_SOURCE_DIR\}/([A-Za-z0-9_.-]+)", cmake))):
        if used not in copied and os.path.exists(os.path.join(repo, used)):
            failures.append("the build reads " + used + " but the build stage does not copy it")
    first_copy_src = next((i for i, (w, r) in enumerate(build["ins"]) if w == "COPY" and "install-deps" not in r), None)
    deps_run = next((i for i, (w, r) in enumerate(build["ins"]) if w == "RUN" and "install-deps" in r), None)
    if deps_run is None or first_copy_src is None or deps_run > first_copy_src:
        failures.append("the package layer does not come before the sources")
    path = os.path.join(repo, ".dockerignore")
    ignore = open(path).read().split() if os.path.exists(path) else []
    for p in ("docs/", "tests/", "README.md"):
        if p not in ignore:
            failures.append(".dockerignore does not keep out " + p)
    return failures


def check_libraries(repo, binary):
    """The runtime packages cover every shared library the binary needs."""
    failures = []
    runtime_pkgs = packages(repo, "--runtime")
    allowed = runtime_pkgs | BASE_PACKAGES
    for p in runtime_pkgs:
        allowed |= depends(p)
    for soname, path in needed_libraries(binary):
        pkg = owner(path) if path else None
        if pkg is None:
            failures.append("no Debian package owns " + soname)
        elif pkg not in allowed:
            failures.append(soname + " (" + pkg + ") is missing from install-deps.sh --runtime")
    return failures


def check_dockerfile(repo, text):
    st = stages(instructions(text))
    if len(st) < 2:
        return ["the Dockerfile has no separate build and runtime stages"]
    build, runtime = st[0], st[-1]
    return check_runtime(repo, runtime) + check_user(runtime) + check_build(repo, build) + check_layers(repo, build)


# (what the mutation replaces, by what, the failure it must cause): each requirement's check
# is shown to fail on a Dockerfile that breaks it.
MUTATIONS = [
    (r"^USER .*$", "USER rollres", "is not numeric"),
    (r"^USER .*$", "USER 0", "runs as root"),
    (r"^USER .*$", "USER 10001:0", "runs as root"),
    (r"^USER .*\n", "", "sets no USER"),
    (r"--uid 10001", "--uid 10002", "uid 10001 is not created"),
    (r"groupadd --system --gid 10001 rollres", "true", "gid 10001 is not created"),
    (r"chown 10001:10001 /data", "chown 10002 /data", "volume /data is not owned"),
    (r"^(USER .*)\n((?:.*\n)*)(CMD .*)$", r"\2\3\n\1", "USER comes after"),
    (r"^HEALTHCHECK .*\n", "", "no HEALTHCHECK"),
    (r"--target rollres", "", "only the rollres target"),
    (r"^COPY server/ server/\n", "COPY . .\n", "whole tree"),
]


def self_test(repo):
    text = open(os.path.join(repo, "Dockerfile")).read()
    bad = []
    for pattern, repl, expected in MUTATIONS:
        mutated, n = re.subn(pattern, repl, text, count=1, flags=re.M)
        if n != 1:
            bad.append("mutation " + pattern + " does not apply to the Dockerfile")
            continue
        failures = check_dockerfile(repo, mutated)
        if not any(expected in f for f in failures):
            bad.append("a Dockerfile with " + repr(repl or "no " + pattern) + " passes the '" + expected + "' check: "
                       + "; ".join(failures))
    return bad


def main():
    if sys.argv[1] == "--self-test":
        failures = self_test(sys.argv[2])
        for f in failures:
            print("dockerfile_check --self-test: " + f)
        if not failures:
            print("dockerfile_check --self-test: each of the %d broken Dockerfiles fails its check" % len(MUTATIONS))
        return 1 if failures else 0
    repo = sys.argv[1]
    failures = check_dockerfile(repo, open(os.path.join(repo, "Dockerfile")).read()) + check_libraries(repo, sys.argv[2])
    for f in failures:
        print("dockerfile_check: " + f)
    if not failures:
        print("dockerfile_check: every requirement holds")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
