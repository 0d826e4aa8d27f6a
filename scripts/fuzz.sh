#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz in the hardening preset (clang, ASan, UBSan; the
# libraries instrumented with -fsanitize=fuzzer-no-link) into build-hardening/ and runs each for
# the given seconds (default 60) from its seed corpus; fails on the first crash, hang, leak or
# sanitizer report. New inputs go to build-hardening/corpus/<target>, crashers to
# build-hardening/crashes/<target>. Usage: scripts/fuzz.sh [seconds]
set -euo pipefail
seconds="${1:-60}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build-hardening"

(cd "$root" && cmake --preset hardening >/dev/null)
cmake --build "$build" --target fuzzers -j "${FUZZ_JOBS:-2}"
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
