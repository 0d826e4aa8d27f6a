#!/usr/bin/env bash
# The hardening stage of CI, after the README's test command: the unit tests under
# AddressSanitizer and UBSan (the asan preset, without the slow tests), then every fuzz target
# for 20 s (scripts/fuzz.sh). Fails on the first failing step.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
jobs="${HARDENING_JOBS:-2}"
cmake --preset asan
cmake --build --preset asan -j "$jobs"
ctest --preset asan -L unit -j "$jobs"
FUZZ_JOBS="$jobs" scripts/fuzz.sh "${FUZZ_SECONDS:-20}"
