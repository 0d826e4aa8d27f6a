#!/usr/bin/env bash
# The hardening stage of CI, after the README's test command: one clang build (the hardening
# preset: -O1, AddressSanitizer, UBSan, libFuzzer instrumentation, warnings as errors) serves
# both checks: its unit tests (no slow tests), then every fuzz target for 15 s (scripts/fuzz.sh).
# Fails on the first failing step.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
jobs="${HARDENING_JOBS:-2}"
cmake --preset hardening
cmake --build --preset hardening -j "$jobs"
ctest --preset hardening -L unit -j "$jobs"
FUZZ_JOBS="$jobs" scripts/fuzz.sh "${FUZZ_SECONDS:-15}"
