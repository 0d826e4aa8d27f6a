#!/usr/bin/env bash
# Issue 21: a campaign's statistical requirements through the real CLI: the verdicts in
# summary.json against Clopper-Pearson bounds computed here, the exit code each verdict gives,
# the JUnit report read by an XML parser as CI reads it, and bad requirements refused at their
# line with nothing written.
# Usage: test_requirements.sh <handover binary> <configs dir>
set -uo pipefail
cli="$1" configs="$2"
source "$(dirname "${BASH_SOURCE[0]}")/cli_test_lib.sh"

# The default campaign cut to 40 trials, without shrinking and without its requirements; then
# the same with the requirements given (a block that ends the file).
sed -e "s|\.\./|$configs/|g" -e 's/^trials: 200/trials: 40/' -e 's/^shrink: true/shrink: false/' \
  "$configs/campaigns/default.yaml" |
  awk '/^requirements:/ { skip = 1; next } skip && /^  / { next } { skip = 0; print }' > plain.yaml
grep -q '^requirements:' plain.yaml && fail "plain.yaml kept its requirements"
make_campaign() {
  local name="$1"
  shift
  { cat plain.yaml; echo "requirements:"; printf '  %s\n' "$@"; } > "$name.yaml"
}
# task.decides_within_the_timeout and task.never_delivers_a_shared_object held in all 200 trials
# of the default campaign: with k = n = 40 the lower bound is 0.025^(1/40) = 0.912, so at least
# 0.9 is met and at least 0.95 undecided (decided from n = ceil(ln 0.025 / ln 0.95) = 72 on);
# the NEES property holds in about half the trials, far below 0.95.
make_campaign mixed "task.decides_within_the_timeout: {at_least: 0.9}" \
  "estimator.nees_not_overconfident: {at_least: 0.95}" \
  "task.never_delivers_a_shared_object: {at_least: 0.95}"
make_campaign undecided "task.decides_within_the_timeout: {at_least: 0.9}" \
  "task.never_delivers_a_shared_object: {at_least: 0.95}"
make_campaign met "task.decides_within_the_timeout: {at_least: 0.9}"

# check_run <expected exit> <directory> <log>: the exit code follows the verdicts of
# summary.json, each verdict follows its interval, and the intervals are Clopper-Pearson's.
check_summary() {
  /usr/bin/python3 - "$@" <<'PYTHON'
import json, math, sys
status, directory = int(sys.argv[1]), sys.argv[2]
summary = json.load(open(directory + "/summary.json"))
alpha = 1 - summary["confidence"]
verdicts = []
for r in summary["requirements"]:
    prop = summary["properties"][r["property"]]
    assert r["estimate"] == prop["estimate"] and r["interval"] == prop["interval"], r
    lower, upper, t = r["interval"]["lower"], r["interval"]["upper"], r["at_least"]
    expected = "met" if lower >= t else "violated" if upper < t else "undecided"
    assert r["verdict"] == expected, (r, expected)
    if prop["successes"] == prop["trials"]:  # Clopper-Pearson's closed form at k = n
        n = prop["trials"]
        assert abs(lower - (alpha / 2) ** (1 / n)) < 1e-12, (r, n)
        if expected == "undecided":
            # In campaign trials, of which the property's trials are a share.
            needed = math.ceil(math.log(alpha / 2) / math.log(t))
            more = -(-(needed - n) * summary["trials"] // n)
            assert r["trials_to_decide"] == more, (r, needed, more)
    if expected != "undecided":
        assert r["trials_to_decide"] == 0, r
    verdicts.append(expected)
code = 2 if "violated" in verdicts else 3 if "undecided" in verdicts else 0
assert status == code, f"exit {status}, but the verdicts {verdicts} give {code}"
print(" ".join(verdicts))
PYTHON
}

# check_junit <file> <expected case names...>: the structure CI systems read.
check_junit() {
  /usr/bin/python3 - "$@" <<'PYTHON'
import sys
import xml.etree.ElementTree as ET
path, names = sys.argv[1], sys.argv[2:]
root = ET.parse(path).getroot()
assert root.tag == "testsuites", root.tag
suites = root.findall("testsuite")
assert len(suites) == 1, suites
suite = suites[0]
cases = suite.findall("testcase")
assert [c.get("name") for c in cases] == names, [c.get("name") for c in cases]
failed = [c for c in cases if c.find("failure") is not None]
errored = [c for c in cases if c.find("error") is not None]
for element in (root, suite):
    assert element.get("tests") == str(len(cases)), element.attrib
    assert element.get("failures") == str(len(failed)), element.attrib
    assert element.get("errors") == str(len(errored)), element.attrib
    float(element.get("time"))
for case in cases:
    assert case.get("classname") == "default", case.attrib
    assert float(case.get("time")) >= 0.0, case.attrib
for case in failed:
    failure = case.find("failure")
    assert failure.get("type") in ("violated", "undecided", "failed_in_trials"), failure.attrib
    message, text = failure.get("message"), failure.text or ""
    assert message, case.attrib
    assert "trials held it (estimate " in text, text
    assert "No trial failed it." in text or "Reproduce: handover campaign " in text, text
print(" ".join(f"{c.get('name')}={'failure' if c in failed else 'pass'}" for c in cases))
PYTHON
}

"$cli" campaign mixed.yaml -o out --junit mixed.xml > mixed.txt 2>&1
status=$?
[ "$status" -eq 2 ] || fail "mixed requirements: exit $status, expected 2 (one violated): $(cat mixed.txt)"
check_summary "$status" out > verdicts.txt 2>&1 || fail "mixed summary: $(cat verdicts.txt)"
grep -qx "met violated undecided" verdicts.txt || fail "mixed verdicts: $(cat verdicts.txt)"
grep -q "Requirements: 1 met, 1 violated, 1 undecided" mixed.txt || fail "no verdict count: $(cat mixed.txt)"
grep -q "task.never_delivers_a_shared_object >= 0.95 .*undecided (about 32 more trials would decide it at this rate)" mixed.txt ||
  fail "no trials to decide in the table: $(cat mixed.txt)"
check_junit mixed.xml "task.decides_within_the_timeout >= 0.9" \
  "estimator.nees_not_overconfident >= 0.95" "task.never_delivers_a_shared_object >= 0.95" \
  > junit.txt 2>&1 || fail "mixed.xml: $(cat junit.txt)"
grep -q "estimator.nees_not_overconfident >= 0.95=failure" junit.txt || fail "no NEES failure: $(cat junit.txt)"
grep -q "task.never_delivers_a_shared_object >= 0.95=failure" junit.txt || fail "undecided passed: $(cat junit.txt)"
grep -q 'type="violated"' mixed.xml || fail "no violated failure in mixed.xml"
grep -q 'Worst counterexample: trial [0-9]* (.*) fails estimator.nees_not_overconfident' mixed.xml ||
  fail "the violated case names no counterexample of its property"

# New thresholds on the same trials: the log resumes (requirements are not in the fingerprint).
"$cli" campaign undecided.yaml -o out > undecided.txt 2>&1
status=$?
[ "$status" -eq 3 ] || fail "undecided requirement: exit $status, expected 3: $(cat undecided.txt)"
grep -q "(0 run, 40 resumed)" undecided.txt || fail "new thresholds did not resume: $(cat undecided.txt)"
check_summary "$status" out > verdicts.txt 2>&1 || fail "undecided summary: $(cat verdicts.txt)"
"$cli" campaign met.yaml -o out > met.txt 2>&1
status=$?
[ "$status" -eq 0 ] || fail "met requirement: exit $status, expected 0: $(cat met.txt)"
check_summary "$status" out > verdicts.txt 2>&1 || fail "met summary: $(cat verdicts.txt)"

# Trials that throw (their failing traces cannot be written: failures/ is a file) still exit 1,
# whatever the verdicts, and are the report's errors.
mkdir broken && touch broken/failures
"$cli" campaign mixed.yaml -o broken --junit broken.xml > broken.txt 2>&1
status=$?
[ "$status" -eq 1 ] || fail "throwing trials: exit $status, expected 1: $(tail -3 broken.txt)"
/usr/bin/python3 - broken.xml > junit.txt 2>&1 <<'PYTHON' || fail "broken.xml: $(cat junit.txt)"
import sys
import xml.etree.ElementTree as ET
suite = ET.parse(sys.argv[1]).getroot().find("testsuite")
errors = [c for c in suite.findall("testcase") if c.find("error") is not None]
assert errors and suite.get("errors") == str(len(errors)), suite.attrib
assert all(c.get("name").startswith("trial ") for c in errors), [c.get("name") for c in errors]
for case in errors:
    error = case.find("error")
    assert error.get("message") and error.text.startswith(error.get("message")), error.attrib
PYTHON

# No requirements: exit 0 as before, no "requirements" key, a JUnit case per property.
"$cli" campaign plain.yaml -o out --junit plain.xml > plain.txt 2>&1 || fail "plain campaign: $(cat plain.txt)"
grep -q '"requirements"' out/summary.json && fail "a campaign without requirements wrote some"
mapfile -t properties < <(/usr/bin/python3 -c 'import json, sys
print("\n".join(sorted(json.load(open(sys.argv[1]))["properties"])))' out/summary.json)
check_junit plain.xml "${properties[@]}" > junit.txt 2>&1 || fail "plain.xml: $(cat junit.txt)"
grep -q "outcome.unsafe=pass" junit.txt || fail "an indicator failed: $(cat junit.txt)"
grep -q "estimator.nees_not_overconfident=failure" junit.txt || fail "no failed property: $(cat junit.txt)"

# Bad requirements: exit 1, the file, line and key, and nothing written.
# expect_refused <fragment> <campaign file>: run it into fresh/ with --junit fresh.xml.
expect_refused() {
  local fragment="$1" file="$2"
  "$cli" campaign "$file" -o fresh --junit fresh.xml > stdout.txt 2> stderr.txt
  local status=$?
  [ "$status" -eq 1 ] || fail "$file: exit $status, expected 1"
  grep -qF -- "$fragment" stderr.txt || fail "$file: no '$fragment' in: $(cat stdout.txt stderr.txt)"
  [ -e fresh ] || [ -e fresh.xml ] || compgen -G 'fresh.xml*' > /dev/null && fail "$file: wrote output"
}
line=$(($(wc -l < plain.yaml) + 2))  # the first requirement's line
make_campaign typo "task.saef: {at_least: 0.9}"
expect_refused "typo.yaml:$line: field 'requirements.task.saef': unknown property 'task.saef'; did you mean 'task.safe'?" typo.yaml
make_campaign over "task.safe: {at_least: 1.5}"
expect_refused "over.yaml:$line: field 'requirements.task.safe.at_least': value 1.5 outside the allowed range [0, 1]" over.yaml
make_campaign nan "task.safe: {at_least: .nan}"
expect_refused "nan.yaml:$line: field 'requirements.task.safe.at_least': expected a finite number" nan.yaml
make_campaign scalar "task.safe: 0.9"
expect_refused "scalar.yaml:$line: field 'requirements.task.safe': expected a mapping" scalar.yaml
make_campaign key "task.safe: {at_least: 0.9, confidence: 0.99}"
expect_refused "key.yaml:$line: field 'requirements.task.safe.confidence': unknown key" key.yaml
make_campaign twice "task.safe: {at_least: 0.9}" "task.safe: {at_least: 0.95}"
expect_refused "twice.yaml:$((line + 1)): field 'requirements.task.safe': given twice in this mapping" twice.yaml
"$cli" campaign met.yaml -o fresh --junit nodir/report.xml > stdout.txt 2> stderr.txt
[ $? -eq 1 ] || fail "--junit into a missing directory did not exit 1"
grep -qF "directory 'nodir' does not exist" stderr.txt || fail "--junit nodir/: $(cat stderr.txt)"
[ -e fresh ] && fail "--junit into a missing directory ran the campaign first"

if [ "$failures" -ne 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "requirements: verdicts from Clopper-Pearson bounds, exit codes 0/2/3, JUnit as CI reads it, bad input refused"
