#!/usr/bin/env bash
# Builds every libFuzzer target (one per fuzz/fuzz_*.cpp; clang, ASan + UBSan; the fuzz
# preset builds the server, which fuzz_http_request links) and runs each for N seconds
# (default 30) from its corpus in build/fuzz/corpus/<target> (seeded with fuzz/corpus/<target>/,
# or, for a target without its own seeds, with fuzz/corpus/*.json and the bundled examples).
# A target that is not built, or that finds a crash or undefined behaviour, fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-30}"
# UBSan's checks are built recoverable (-fsanitize=undefined): without halt_on_error a report
# would print and the run go on, so undefined behaviour would never fail the run.
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake --preset fuzz "${launcher[@]}" >/dev/null
targets=()
for src in fuzz/fuzz_*.cpp; do targets+=("$(basename "$src" .cpp)"); done
cmake --build --preset fuzz -j"$(nproc)" --target "${targets[@]}"
for name in "${targets[@]}"; do
  target="build/fuzz/fuzz/$name"
  [[ -x "$target" ]] || { echo "fuzz: $name was not built" >&2; exit 1; }
  corpus="build/fuzz/corpus/$name"
  mkdir -p "$corpus"
  # A target's own seeds, fuzz/corpus/<target>/ (HTTP requests, headers, designs, motors);
  # without them, the cases: fuzz/corpus/*.json and the bundled examples.
  if [[ -d "fuzz/corpus/$name" ]]; then
    cp -n "fuzz/corpus/$name"/* "$corpus"/ 2>/dev/null || true  # -n: some cp versions fail on a skip
  else
    cp -n fuzz/corpus/*.json examples/*.json "$corpus"/ 2>/dev/null || true
  fi
  # A target's own dictionary: fuzz/<target>.dict.
  dict=()
  [[ -f "fuzz/$name.dict" ]] && dict=(-dict="fuzz/$name.dict")
  # A target's own input size cap: the first word of fuzz/<target>.max_len (default 64 KiB).
  max_len=65536
  [[ -f "fuzz/$name.max_len" ]] && read -r max_len _ <"fuzz/$name.max_len"
  echo "fuzz: $name for ${seconds}s"
  "$target" -max_total_time="$seconds" -max_len="$max_len" -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 \
    "${dict[@]}" "$corpus" 2>&1 | tail -n 12
done
echo "fuzz: ${#targets[@]} targets ran ${seconds}s each: ${targets[*]}"
