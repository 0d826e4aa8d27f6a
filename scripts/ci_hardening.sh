#!/usr/bin/env bash
# The hardening stage of CI, after the README's test command: formatting and the repository
# checks, then one clang build (the asan preset: ASan + UBSan, warnings as errors, libraries
# instrumented for coverage) that runs the unit tests and every fuzz target for 20 s.
# Fails on the first failing step.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
jobs="${HARDENING_JOBS:-2}"
bash scripts/check_format.sh
cmake --preset asan
cmake --build --preset asan -j "$jobs"
ctest --preset asan -L unit -j "$jobs"
FUZZ_JOBS="$jobs" scripts/fuzz.sh "${FUZZ_SECONDS:-20}"
