#!/usr/bin/env bash
# Line and branch coverage of the unit tests per library, checked against the floor in
# scripts/coverage_floor.json (scripts/coverage.py). Measured in the hardening build (the
# coverage preset is its other name): its --coverage gives gcov data, read with llvm-cov gcov,
# so CI's hardening stage checks the floor without a third build. Counters start from zero, so
# the numbers are the unit tests' alone. Extra arguments go to coverage.py (--write-floor).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
jobs="${COVERAGE_JOBS:-2}"
cmake --preset coverage
cmake --build --preset coverage -j "$jobs"
find build-hardening -name '*.gcda' -delete
ctest --preset coverage -j "$jobs"
python3 scripts/coverage.py build-hardening "$@"
