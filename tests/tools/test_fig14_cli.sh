#!/usr/bin/env bash
# Fig. 14 through the real CLI: `handover fig14` and `handover campaign` on a kind: fig14 file
# with the same cells and seed write the same fig14.json, and a campaign killed mid-run resumes
# to the same fig14.json. Requirements on the MAP error (issue 21): verdicts per cell against
# Student-t intervals computed here, exit codes, JUnit and report, and bad ones refused.
# Usage: test_fig14_cli.sh <handover binary> <configs dir>
set -uo pipefail
cli="$1" configs="$2"
source "$(dirname "${BASH_SOURCE[0]}")/cli_test_lib.sh"
run() {
  local log="$1"
  shift
  if ! "$@" > "$log" 2>&1; then
    cat "$log"
    fail "$* exited non-zero"
  fi
}

# The shipped file's cells cut down, without its requirements (the block that ends it).
sed -e 's/^trials: 1000/trials: 3/' -e 's/^scenarios: .*/scenarios: [transfer, stuck]/' \
  -e 's/^masses_kg: .*/masses_kg: [0.55, 2.05]/' -e '/^requirements:/,$d' \
  "$configs/campaigns/fig14.yaml" > small.yaml
run campaign.txt "$cli" campaign small.yaml -o campaign --threads 2
run fig14.txt "$cli" fig14 --scenarios transfer stuck --masses 0.55 2.05 --trials 3 --seed 1 \
  -o fig14.json --threads 2
cmp -s campaign/fig14.json fig14.json || fail "handover fig14 and the campaign differ"
[ "$(wc -l < campaign/trials.jsonl)" -eq 12 ] || fail "the campaign did not log 12 trials"
grep -q "estimator.detects_every_transition" campaign/summary.json ||
  fail "the campaign summary has no property"

# A kill after 5 trials and half of the sixth line; the rerun resumes.
{ head -5 campaign/trials.jsonl; sed -n 6p campaign/trials.jsonl | head -c 40; } > partial.jsonl
mv partial.jsonl campaign/trials.jsonl
cp campaign/fig14.json whole.json
run resume.txt "$cli" campaign small.yaml -o campaign --threads 2
grep -q '"resumed_trials": 5,' campaign/timing.json || fail "the resume did not take 5 trials"
cmp -s whole.json campaign/fig14.json || fail "the resumed campaign's fig14.json differs"

# with_requirements <name> <entries...>: small.yaml with a requirements block.
with_requirements() {
  local name="$1"
  shift
  { cat small.yaml; echo "requirements:"; printf '  %s\n' "$@"; } > "$name.yaml"
}
# check_verdicts <exit> <fig14.json> <whole.json>: the existing fields as without requirements,
# each cell's interval the Student-t one of its 3 trials (t(0.975; 2) = 0.95 / √(2 · 0.975 ·
# 0.025) in closed form) cut to [0, 100], each verdict from it, and the exit code from them.
check_verdicts() {
  /usr/bin/python3 - "$@" <<'PYTHON'
import json, math, re, sys
status, judged, plain = int(sys.argv[1]), json.load(open(sys.argv[2])), json.load(open(sys.argv[3]))
assert {k: v for k, v in judged.items() if k != "requirements"} == plain, "fields changed"
cells = {(c["scenario"], c["mass_kg"]): c["error_percent_per_trial"] for c in plain["cells"]}
t = 0.95 / math.sqrt(2 * 0.975 * 0.025)
verdicts = []
for r in judged["requirements"]:
    scenario, mass = re.fullmatch(r"map_error_percent\[(\w+), ([0-9.]+) kg\]", r["property"]).groups()
    values = cells[(scenario, float(mass))]
    mean = sum(values) / len(values)
    s = math.sqrt(sum((v - mean) ** 2 for v in values) / (len(values) - 1))
    lower, upper = [min(max(mean + sign * t * s / math.sqrt(3), 0), 100) for sign in (-1, 1)]
    assert abs(r["interval"]["lower"] - lower) < 1e-9 and abs(r["interval"]["upper"] - upper) < 1e-9, (r, lower, upper)
    if "at_most" in r:
        threshold = r["at_most"]
        expected = "met" if upper <= threshold else "violated" if lower > threshold else "undecided"
    else:
        threshold = r["at_least"]
        expected = "met" if lower >= threshold else "violated" if upper < threshold else "undecided"
    assert r["verdict"] == expected, (r, expected)
    assert (r["trials_to_decide"] == 0) == (expected != "undecided"), r
    verdicts.append(expected)
code = 2 if "violated" in verdicts else 3 if "undecided" in verdicts else 0
assert status == code, f"exit {status}, but the verdicts {verdicts} give {code}"
print(" ".join(verdicts))
PYTHON
}

# Every cell within 100 %: met, and the log resumes (requirements are not in the fingerprint).
with_requirements every "map_error_percent: {at_most: 100}"
"$cli" campaign every.yaml -o campaign --junit every.xml > every.txt 2>&1
status=$?
grep -q "(0 run, 12 resumed)" every.txt || fail "requirements changed the fingerprint: $(cat every.txt)"
check_verdicts "$status" campaign/fig14.json whole.json > verdicts.txt 2>&1 || fail "every: $(cat verdicts.txt)"
grep -qx "met met met met" verdicts.txt || fail "every: $(cat verdicts.txt)"
grep -q "Requirements: 4 met, 0 violated, 0 undecided (met: the 95% interval's upper bound is at most" every.txt ||
  fail "no verdict count: $(cat every.txt)"
/usr/bin/python3 - every.xml > junit.txt 2>&1 <<'PYTHON' || fail "every.xml: $(cat junit.txt)"
import sys
import xml.etree.ElementTree as ET
suite = ET.parse(sys.argv[1]).getroot().find("testsuite")
names = [c.get("name") for c in suite.findall("testcase")]
assert names == [f"map_error_percent[{s}, {m} kg] <= 100" for s in ("transfer", "stuck")
                 for m in ("0.55", "2.05")], names
assert suite.get("failures") == "0", suite.attrib
PYTHON
[ "$(grep -c 'data-requirement="map_error_percent\[' campaign/report.html)" -eq 4 ] ||
  fail "the report does not list the 4 cells' requirements"

# A threshold between the first cell's mean and upper bound (undecided); with 3 trials every
# lower bound is cut at 0, so a violation takes at_least above the upper bounds.
between=$(/usr/bin/python3 -c 'import json, sys
cell = json.load(open(sys.argv[1]))["cells"][0]
print((cell["mean_error_percent"] + cell["interval"][1]) / 2)' whole.json)
with_requirements mixed "map_error_percent: {at_most: 100}" "transfer.map_error_percent: {at_most: $between}"
"$cli" campaign mixed.yaml -o campaign > mixed.txt 2>&1
status=$?
[ "$status" -eq 3 ] || fail "an undecided cell: exit $status, expected 3: $(cat mixed.txt)"
check_verdicts "$status" campaign/fig14.json whole.json > verdicts.txt 2>&1 || fail "mixed: $(cat verdicts.txt)"
grep -qx "met met met met undecided met" verdicts.txt || fail "mixed: $(cat verdicts.txt)"
grep -q "undecided (about [0-9]* more trials would decide it at this mean and spread)" mixed.txt ||
  fail "no trials to decide: $(cat mixed.txt)"
with_requirements above "map_error_percent: {at_most: 100}" "stuck.map_error_percent: {at_least: 50}"
"$cli" campaign above.yaml -o campaign > above.txt 2>&1
status=$?
[ "$status" -eq 2 ] || fail "a violated cell: exit $status, expected 2: $(cat above.txt)"
check_verdicts "$status" campaign/fig14.json whole.json > verdicts.txt 2>&1 || fail "above: $(cat verdicts.txt)"
grep -qx "met met met met violated violated" verdicts.txt || fail "above: $(cat verdicts.txt)"

# Bad requirements: exit 1, the file, line and field, and nothing written.
expect_refused() {
  local fragment="$1" file="$2"
  "$cli" campaign "$file" -o fresh --junit fresh.xml > stdout.txt 2> stderr.txt
  local status=$?
  [ "$status" -eq 1 ] || fail "$file: exit $status, expected 1"
  grep -qF -- "$fragment" stderr.txt || fail "$file: no '$fragment' in: $(cat stdout.txt stderr.txt)"
  [ -e fresh ] || [ -e fresh.xml ] || compgen -G 'fresh.xml*' > /dev/null && fail "$file: wrote output"
}
line=$(($(wc -l < small.yaml) + 2))  # the first requirement's line
with_requirements key "map_error: {at_most: 5}"
expect_refused "key.yaml:$line: field 'requirements.map_error': unknown requirement 'map_error'" key.yaml
with_requirements over "map_error_percent: {at_most: 150}"
expect_refused "over.yaml:$line: field 'requirements.map_error_percent.at_most': value 150 outside the allowed range [0, 100]" over.yaml
with_requirements scenario "stuk.map_error_percent: {at_most: 5}"
expect_refused "scenario.yaml:$line: field 'requirements.stuk.map_error_percent': unknown scenario 'stuk'; the campaign runs transfer, stuck" scenario.yaml
with_requirements bound "map_error_percent: {at_mots: 5}"
expect_refused "bound.yaml:$line: field 'requirements.map_error_percent.at_least'" bound.yaml

[ "$failures" -eq 0 ] && echo "Fig. 14 through the CLI: one engine, same numbers, requirements judged" || exit 1
