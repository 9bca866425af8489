#!/usr/bin/env bash
# Sets everything up and runs every test: unit, known-answer, HTTP, browser, the OpenAPI
# validation, the source rules (scripts/check_source.py), and bounded fuzz runs (every
# fuzz/fuzz_*.cpp target). Exits non-zero on any failure.
#   FUZZ_SECONDS=N  length of each fuzz run (default 30)
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
scripts/build.sh  # installs the packages first (python3 among them)
/usr/bin/python3 scripts/check_source.py
log=$(mktemp)
ctest --preset release -j2 --timeout 900 | tee "$log"
total=$(sed -n 's/.*tests failed out of \([0-9]*\).*/\1/p' "$log" | tail -n 1)
rm -f "$log"
scripts/fuzz.sh "${FUZZ_SECONDS:-30}"
echo "test.sh: everything passed in $(( $(date +%s) - start )) s"
echo "tests: $(( ${total:-0} + 2 )) passed, 0 failed"  # ctest's, the fuzz runs, the source check
