#!/usr/bin/env bash
# A trace written by `handover simulate`, replayed (`simulate --plant replay`), estimated and
# checked, through the real CLI: the replay keeps the recording's estimate as recorded_<name>
# beside its own, the two are equal (the estimator sees the same numbers), and the property
# suites give the replay the recording's verdicts. A replay of the replay works the same way.
# Usage: test_replay_roundtrip.sh <handover binary> <configs dir>
set -euo pipefail
cli="$1" configs="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"

fail() { echo "FAIL: $*"; exit 1; }

# Values of the named column of a CSV, one a line.
column() {
  awk -F, -v name="$2" '/^#/ && !header { next }
                        !header { header = 1; for (i = 1; i <= NF; ++i) if ($i == name) c = i; if (!c) exit 1; next }
                        { print $c }' "$1"
}

"$cli" simulate --scenario slipped --mass 1.175 --seed 5 --policy estimate-driven -o run.csv > /dev/null
"$cli" simulate --plant replay --config run.csv --mass 1.175 --policy estimate-driven -o replayed.csv \
  > replay.txt
grep -q "kept as recorded_<name>" replay.txt || fail "no note of the kept estimate: $(cat replay.txt)"
"$cli" simulate --plant replay --config replayed.csv --mass 1.175 --policy estimate-driven \
  -o replayed2.csv > replay2.txt
grep -q "older recorded_\* columns (.*) are dropped" replay2.txt || fail "no note: $(cat replay2.txt)"

for trace in replayed.csv replayed2.csv; do
  duplicates="$(awk '!/^#/ { print; exit }' "$trace" | tr , '\n' | sort | uniq -d)"
  [ -z "$duplicates" ] || fail "$trace has duplicate columns: $duplicates"
  for name in map_mode_index p_empty p_WAM2 p_both est_x est_vz captured_mass executive_phase; do
    cmp -s <(column run.csv "$name") <(column "$trace" "$name") || fail "$trace: $name differs from run.csv"
    cmp -s <(column run.csv "$name") <(column "$trace" "recorded_$name") ||
      fail "$trace: recorded_$name is not run.csv's $name"
  done
done

"$cli" estimate run.csv -o run_est.csv > /dev/null
"$cli" estimate replayed.csv -o replayed_est.csv > /dev/null
cmp -s run_est.csv replayed_est.csv || fail "estimate on the replay differs from estimate on the recording"

# check: the same verdicts on the recording and its replay, online and with the est.csv.
verdicts() {
  local status=0
  "$cli" check "$@" > verdicts.txt || status=$?
  [ "$status" -le 2 ] || fail "check $* exited $status"
  [ "$status" -ne 1 ] || fail "check $* failed: $(cat verdicts.txt)"
  echo "exit $status"
  cat verdicts.txt
}
for suite in estimator controller task; do
  [ "$(verdicts "$configs/suites/$suite.yaml" run.csv)" = \
    "$(verdicts "$configs/suites/$suite.yaml" replayed.csv)" ] || fail "$suite verdicts differ on the replay"
done
[ "$(verdicts "$configs/suites/estimator.yaml" run.csv run_est.csv)" = \
  "$(verdicts "$configs/suites/estimator.yaml" replayed.csv replayed_est.csv)" ] ||
  fail "estimator verdicts with est.csv differ on the replay"
echo "replay round trip: ok"
