#!/usr/bin/env bash
# Issue 20: falsification through the real CLI. An ARCH-COMP-style report (--repeat) with a
# pagmo2 optimiser writes a validation CSV whose falsified rows --validate re-simulates: each
# fails again with the robustness the search found, exit 0; a row that no longer fails is named
# and exits 2; malformed CSVs, unknown optimisers and properties are refused with nothing
# written.
# Usage: test_falsify.sh <handover binary> <configs dir>
set -uo pipefail
cli="$1" configs="$2"
source "$(dirname "${BASH_SOURCE[0]}")/cli_test_lib.sh"

sed -e "s|\.\./|$configs/|g" "$configs/campaigns/falsification_benchmark.yaml" > bench.yaml
"$cli" campaign bench.yaml --falsify bench.nees_bound,bench.tracking_bound --optimiser cmaes \
  --repeat 2 --evaluations 40 --threads 2 -o out > run.log 2>&1 || fail "the report exited $?: $(cat run.log)"
grep -q "^bench.nees_bound  *[0-9]*/2 " run.log || fail "no report row for bench.nees_bound: $(cat run.log)"

# The CSV: a header, one row per run (2 properties x 2 seeds), falsified rows with ρ < 0.
/usr/bin/python3 - out/falsification.csv out/falsification.json <<'PYTHON' || fail "the validation CSV disagrees with falsification.json"
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1])))
runs = json.load(open(sys.argv[2]))["runs"]
assert len(rows) == 4 == len(runs), (len(rows), len(runs))
for row, run in zip(rows, runs):
    assert row["property"] == run["property"] and int(row["seed"]) == run["seed"]
    assert (row["falsified"] == "1") == run["falsified"] == (float(row["robustness"]) < 0)
    for name, value in run["parameters"].items():
        assert float(row[name]) == value, name
assert sum(r["falsified"] == "1" for r in rows) >= 2, "cmaes falsified fewer than 2 of 4 runs"
PYTHON
falsified=$(awk -F, 'NR > 1 && $7 == 1' out/falsification.csv | wc -l)
"$cli" campaign bench.yaml --validate out/falsification.csv > validate.log 2>&1
status=$?
[ "$status" = 0 ] || fail "--validate exited $status: $(cat validate.log)"
grep -q "^$falsified of $falsified falsifying rows fail again" validate.log ||
  fail "not every falsified row failed again: $(tail -n 1 validate.log)"
# Each re-simulated robustness is the one the search wrote.
awk 'NR > 1 && $NF == "again" && $4 != $5 { bad = 1 } END { exit bad }' validate.log ||
  fail "a re-simulated robustness differs from the CSV's: $(cat validate.log)"

# A falsified row whose glitch and dropout are made harmless and whose property becomes one
# that the nominal trial meets: it is named and the command exits 2.
/usr/bin/python3 - out/falsification.csv harmless.csv <<'PYTHON'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
row = next(r for r in rows if r["falsified"] == "1")
row.update({"property": "bench.tracking_bound", "fault.glitch_magnitude_m": "0", "fault.dropout_duration_s": "0"})
writer = csv.DictWriter(open(sys.argv[2], "w", newline=""), fieldnames=list(rows[0].keys()), lineterminator="\n")
writer.writeheader()
writer.writerow(row)
PYTHON
"$cli" campaign bench.yaml --validate harmless.csv > harmless.log 2>&1
status=$?
[ "$status" = 2 ] || fail "a row that no longer fails exited $status: $(cat harmless.log)"
grep -q "DOES NOT FAIL AGAIN" harmless.log || fail "the row that holds is not named: $(cat harmless.log)"

# Refusals: a truncated row (named by line), an unknown optimiser, a property the campaign does
# not check, a population pagmo cannot use; none writes falsification.json.
head -n 2 out/falsification.csv > cut.csv
head -n 3 out/falsification.csv | tail -n 1 | cut -d, -f1-5 >> cut.csv
"$cli" campaign bench.yaml --validate cut.csv > cut.log 2>&1 && fail "a truncated CSV was accepted"
grep -q "cut.csv:3" cut.log || fail "the truncated row is not named: $(cat cut.log)"
for bad in "--optimiser cma-es" "--falsify bench.no_such" "--optimiser sade --population 5"; do
  rm -rf refused
  # shellcheck disable=SC2086
  "$cli" campaign bench.yaml --falsify bench.nees_bound $bad --evaluations 5 -o refused > refused.log 2>&1 &&
    fail "$bad was accepted"
  [ ! -e refused/falsification.json ] || fail "$bad wrote falsification.json"
done
grep -q "population of at least 7" refused.log || fail "the population's error: $(cat refused.log)"
"$cli" campaign bench.yaml --repeat 3 -o refused > refused.log 2>&1 && fail "--repeat without --falsify was accepted"
grep -q "repeat goes with --falsify" refused.log || fail "--repeat alone: $(cat refused.log)"
[ ! -e refused/trials.jsonl ] || fail "--repeat alone ran the campaign"
if [ "$failures" -ne 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "falsify: the report's CSV re-simulates, a row that holds exits 2, bad input refused"
