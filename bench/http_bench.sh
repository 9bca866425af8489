#!/usr/bin/env bash
# The HTTP benchmark of issue 14, side by side in one command: wrk against a real
# `rollres serve` (2 workers) on this machine.
#   - /livez and a small POST /v1/resonance (bench/http/small_resonance.json) at 8, 64 and
#     256 connections;
#   - the small /v1/resonance at 1 connection, idle and then while a heavy contour sweep
#     (the aerobee150 example over 24 c_m0 values, a job) runs on the workers.
# Prints one row per run: requests/s, p50 and p99 latency (ms), replies that were not
# 2xx (the fast 503s past --sync-queue-limit count here), socket errors, requests, the
# machine's 1-minute load at its start, and the kernel's listen-queue overflows during it
# (TcpExtListenOverflows, machine-wide: another program's can count too); then the p99 ratio
# of the sweep run to the idle run. The sweep must still be running when its run ends: the
# script fails otherwise (that comparison would measure nothing).
#   DURATION=10s   length of each run        ROLLRES_BIN=build/release/rollres
set -euo pipefail
cd "$(dirname "$0")/.."
bin="${ROLLRES_BIN:-build/release/rollres}"
duration="${DURATION:-10s}"
command -v wrk >/dev/null || { echo "http_bench: wrk is not installed (scripts/install-deps.sh installs it)" >&2; exit 1; }
[[ -x "$bin" ]] || { echo "http_bench: $bin is not built" >&2; exit 1; }

work=$(mktemp -d)
server_pid=""
cleanup() {
  [[ -n "$server_pid" ]] && kill "$server_pid" 2>/dev/null && wait "$server_pid" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

"$bin" serve --port 0 --port-file "$work/port" --data-dir "$work/data" --workers 2 --access-log off \
  --max-connections 2048 --queue-limit 1000 2>"$work/server.log" &
server_pid=$!
for _ in $(seq 1 200); do [[ -s "$work/port" ]] && break; sleep 0.05; done
port=$(cat "$work/port")
url="http://127.0.0.1:$port"
until curl -sf "$url/readyz" >/dev/null; do sleep 0.05; done

small=bench/http/small_resonance.json
curl -sf -X POST -H 'Content-Type: application/json' --data-binary @"$small" "$url/v1/resonance" >/dev/null \
  || { echo "http_bench: the small resonance request is not answered 200" >&2; exit 1; }

overflows() { nstat -az TcpExtListenOverflows 2>/dev/null | awk '/TcpExtListenOverflows/ {print $2}'; }
printf '%-34s %5s %10s %9s %9s %8s %7s %9s %6s %9s\n' run c req/s p50_ms p99_ms non2xx sockerr requests load overflows
run() {  # name connections path [body]
  local name=$1 c=$2 path=$3 body=${4:-}
  local threads=$(( c < 2 ? 1 : 2 ))
  local line load before after
  load=$(cut -d' ' -f1 /proc/loadavg)
  before=$(overflows)
  line=$(BODY_FILE="$body" wrk -t"$threads" -c"$c" -d"$duration" --timeout 10s -s bench/http/report.lua "$url$path" \
         | grep '^RESULT') || { echo "http_bench: wrk failed on $name" >&2; exit 1; }
  after=$(overflows)
  read -r _ rps p50 p99 non2xx sockerr requests <<<"$line"
  printf '%-34s %5s %10s %9s %9s %8s %7s %9s %6s %9s\n' "$name" "$c" "$rps" "$p50" "$p99" "$non2xx" "$sockerr" \
    "$requests" "$load" "$(( ${after:-0} - ${before:-0} ))"
  last_p99=$p99
}

for c in 8 64 256; do run "livez" "$c" /livez; done
for c in 8 64 256; do run "resonance (small)" "$c" /v1/resonance "$small"; done
run "resonance (small), idle" 1 /v1/resonance "$small"
idle_p99=$last_p99

# The heavy sweep: a contour job over SWEEP_VALUES (default 500, the most a sweep takes)
# magnitudes of c_m0 on the aerobee150 example, each verified by two motion runs: minutes of
# shards for the one worker that shards may use (the other is reserved for synchronous work).
job() { curl -sf "$url$location" | /usr/bin/python3 -c 'import json,sys; j=json.load(sys.stdin); print(j["state"], j["progress"]["done"], j["progress"]["total"])'; }
curl -sf "$url/v1/examples/aerobee150" | /usr/bin/python3 -c '
import json, sys
c = json.load(sys.stdin)
c["options"] = {"sweep": {"parameter": "c_m0", "from": 0.0, "to": 0.02, "count": int(sys.argv[2])},
                "verify": {"enabled": True, "output_interval_s": 0.01}}
json.dump(c, open(sys.argv[1], "w"))' "$work/sweep.json" "${SWEEP_VALUES:-500}"
location=$(curl -sf -D - -o /dev/null -X POST -H 'Content-Type: application/json' --data-binary @"$work/sweep.json" \
           "$url/v1/contours" | tr -d '\r' | sed -n 's/^Location: //p')
[[ -n "$location" ]] || { echo "http_bench: the sweep was not accepted" >&2; exit 1; }
for _ in $(seq 1 300); do read -r state done_before total <<<"$(job)"; [[ $state == running && $done_before -ge 1 ]] && break; sleep 0.1; done
[[ $state == running ]] || { echo "http_bench: the sweep is $state, not running, before the run" >&2; exit 1; }
run "resonance (small), sweep running" 1 /v1/resonance "$small"
sweep_p99=$last_p99
read -r state_after done_after total <<<"$(job)"
curl -sf -X DELETE "$url$location" >/dev/null || true
echo "sweep: $state with $done_before of $total shards done at the start of the run, $state_after with $done_after at its end"
if [[ $state_after != running ]]; then
  echo "http_bench: the sweep ended ($state_after) before the run did: the comparison measured nothing;" \
       "set SWEEP_VALUES higher or DURATION shorter" >&2
  exit 1
fi
/usr/bin/python3 -c "print('p99 with the sweep running / idle: %.1f' % ($sweep_p99 / max($idle_p99, 1e-3)))"
