#!/usr/bin/env bash
# The hardening stage of CI, after the README's test command: one clang build (the hardening
# preset: -O1, AddressSanitizer, UBSan, libFuzzer and gcov instrumentation, warnings as errors)
# serves three checks: its unit tests (no slow tests), their coverage per library against the
# floor (both by scripts/coverage.sh), then every fuzz target for 15 s (scripts/fuzz.sh).
# Fails on the first failing step.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
jobs="${HARDENING_JOBS:-2}"
COVERAGE_JOBS="$jobs" scripts/coverage.sh
FUZZ_JOBS="$jobs" scripts/fuzz.sh "${FUZZ_SECONDS:-15}"
