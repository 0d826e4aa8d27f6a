#!/usr/bin/env bash
# Runs every libFuzzer target of tests/fuzz for the given seconds (default 60) from its seed
# corpus; fails on the first crash, hang, leak or sanitizer report. The targets come from the
# asan preset's build (clang, ASan + UBSan, libraries instrumented for coverage), built here
# when absent. New inputs go to build-asan/corpus/<target>, crashers to build-asan/crashes/<target>.
# Usage: scripts/fuzz.sh [seconds]
set -euo pipefail
seconds="${1:-60}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build-asan"
cd "$root"
[ -f "$build/build.ninja" ] || cmake --preset asan >/dev/null
cmake --build --preset asan --target fuzzers -j "${FUZZ_JOBS:-2}"
# The targets are those tests/fuzz/CMakeLists.txt declares: the list is kept there only.
mapfile -t targets < <(cd "$build/bin" && ls fuzz_* | sort)

status=0
for target in "${targets[@]}"; do
  corpus="$build/corpus/$target"
  crashes="$build/crashes/$target"
  mkdir -p "$corpus" "$crashes"
  echo "== $target: ${seconds} s"
  # Seeds are read from the source tree; only new inputs are written, to the build corpus.
  if ! "$build/bin/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$crashes/" "$corpus" \
      "$root/tests/fuzz/corpus/$target" 2>"$build/$target.log"; then
    echo "!! $target failed; see $build/$target.log and $crashes/" >&2
    tail -n 40 "$build/$target.log" >&2
    status=1
  fi
  grep -m1 '^stat::number_of_executed_units' "$build/$target.log" || true
done
exit "$status"
