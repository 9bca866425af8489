#!/usr/bin/env bash
# The HTTP benchmark of issue 14, side by side in one command: wrk against a real
# `rollres serve` (2 workers) on this machine.
#   - /livez and a small POST /v1/resonance (bench/http/small_resonance.json) at 8, 64 and
#     256 connections;
#   - the small /v1/resonance at 1 connection, idle and then while a heavy contour sweep
#     (the aerobee150 example over 24 c_m0 values, a job) runs on the workers.
# Prints one row per run: requests/s, p50 and p99 latency (ms), replies that were not
# 2xx (the fast 503s past --sync-queue-limit count here), socket errors, requests; and the
# p99 ratio of the sweep run to the idle run.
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

printf '%-34s %5s %10s %9s %9s %8s %7s %9s\n' run c req/s p50_ms p99_ms non2xx sockerr requests
run() {  # name connections path [body]
  local name=$1 c=$2 path=$3 body=${4:-}
  local threads=$(( c < 2 ? 1 : 2 ))
  local line
  line=$(BODY_FILE="$body" wrk -t"$threads" -c"$c" -d"$duration" --timeout 10s -s bench/http/report.lua "$url$path" \
         | grep '^RESULT') || { echo "http_bench: wrk failed on $name" >&2; exit 1; }
  read -r _ rps p50 p99 non2xx sockerr requests <<<"$line"
  printf '%-34s %5s %10s %9s %9s %8s %7s %9s\n' "$name" "$c" "$rps" "$p50" "$p99" "$non2xx" "$sockerr" "$requests"
  last_p99=$p99
}

for c in 8 64 256; do run "livez" "$c" /livez; done
for c in 8 64 256; do run "resonance (small)" "$c" /v1/resonance "$small"; done
run "resonance (small), idle" 1 /v1/resonance "$small"
idle_p99=$last_p99

# The heavy sweep: a contour job over 24 magnitudes of c_m0 on the aerobee150 example.
curl -sf "$url/v1/examples/aerobee150" | /usr/bin/python3 -c '
import json, sys
c = json.load(sys.stdin)
c["options"] = {"sweep": {"parameter": "c_m0", "values": [0.0005 * i for i in range(24)]}}
json.dump(c, open(sys.argv[1], "w"))' "$work/sweep.json"
location=$(curl -sf -D - -o /dev/null -X POST -H 'Content-Type: application/json' --data-binary @"$work/sweep.json" \
           "$url/v1/contours" | tr -d '\r' | sed -n 's/^Location: //p')
[[ -n "$location" ]] || { echo "http_bench: the sweep was not accepted" >&2; exit 1; }
sleep 1
state=$(curl -sf "$url$location" | /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["state"])')
run "resonance (small), sweep running" 1 /v1/resonance "$small"
sweep_p99=$last_p99
state_after=$(curl -sf "$url$location" | /usr/bin/python3 -c 'import json,sys; j=json.load(sys.stdin); print(j["state"], j["progress"]["done"], "of", j["progress"]["total"])')
curl -sf -X DELETE "$url$location" >/dev/null || true
echo "sweep: $state at the start of the run, $state_after at its end"
/usr/bin/python3 -c "print('p99 with the sweep running / idle: %.1f' % ($sweep_p99 / max($idle_p99, 1e-3)))"
