#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each for N seconds
# (default 30) from the corpus in fuzz/corpus (seeded with the bundled examples).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-30}"
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j"$(nproc)"
for target in build/fuzz/fuzz/fuzz_*; do
  [[ -x "$target" ]] || continue
  name=$(basename "$target")
  corpus="build/fuzz/corpus/$name"
  mkdir -p "$corpus"
  cp -n fuzz/corpus/*.json examples/*.json "$corpus"/ 2>/dev/null || true
  # A target's own seeds and dictionary: fuzz/corpus/<target>/ and fuzz/<target>.dict.
  [[ -d "fuzz/corpus/$name" ]] && cp -n "fuzz/corpus/$name"/* "$corpus"/ 2>/dev/null || true
  dict=()
  [[ -f "fuzz/$name.dict" ]] && dict=(-dict="fuzz/$name.dict")
  # A target's own input size cap: the first word of fuzz/<target>.max_len (default 64 KiB).
  max_len=65536
  [[ -f "fuzz/$name.max_len" ]] && read -r max_len _ <"fuzz/$name.max_len"
  echo "fuzz: $name for ${seconds}s"
  "$target" -max_total_time="$seconds" -max_len="$max_len" -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 \
    "${dict[@]}" "$corpus" 2>&1 | tail -n 12
done
