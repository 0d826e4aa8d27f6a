#!/usr/bin/env bash
# Issue 24: failing traces on disk are bounded and match the trials they claim. Every failing
# trial is in failures.tsv with the properties trials.jsonl says it failed; the traces kept are
# the first N failing trials and the worst per property (all with --keep-traces all); a resume
# with other counts keeps exactly the new set; a bad failure_traces value names its line.
# Usage: test_failure_traces.sh <handover binary> <configs dir>
set -uo pipefail
cli="$1" configs="$2"
source "$(dirname "${BASH_SOURCE[0]}")/cli_test_lib.sh"

sed -e "s|\.\./|$configs/|g" -e 's/^trials: 200/trials: 24/' -e 's/^shrink: true/shrink: false/' \
  "$configs/campaigns/default.yaml" > base.yaml
{ cat base.yaml; echo "failure_traces: {worst_per_property: 0, first: 3}"; } > first3.yaml

# check <directory> <expected traces: all|first:N>: failures.tsv against trials.jsonl, and the
# trace files against the expected set.
check() {
  /usr/bin/python3 - "$@" <<'PYTHON'
import json, os, sys
directory, expected = sys.argv[1], sys.argv[2]
failing = {}
for line in open(directory + "/trials.jsonl"):
    r = json.loads(line)
    failed = sorted(k for k, v in r["verdicts"].items() if not v and not k.startswith("outcome."))
    if failed:
        failing[r["index"]] = failed
rows = [l.rstrip("\n").split("\t") for l in open(directory + "/failures.tsv") if not l.startswith("#")]
assert rows[0] == ["trial", "scenario", "failed"], rows[0]
listed = {int(t): sorted(f.split(",")) for t, s, f in rows[1:]}
assert listed == failing, (listed, failing)
assert [int(r[0]) for r in rows[1:]] == sorted(failing), "failures.tsv is not in index order"
traces = sorted(int(n[6:-4]) for n in os.listdir(directory + "/failures"))
if expected == "all":
    want = sorted(failing)
else:
    want = sorted(failing)[: int(expected.split(":")[1])]
assert traces == want, (traces, want)
assert len(failing) > 3, "the default campaign's faults must fail more than 3 of 24 trials"
PYTHON
}

"$cli" campaign first3.yaml -o first3 > first3.log 2>&1
check first3 first:3 || fail "first 3: traces or failures.tsv wrong ($(tail -n 1 first3.log))"
grep -q "traces of 3 in first3/failures/" first3.log || fail "first3: the report does not say 3 traces"
# The same campaign resumed with every trace kept: the fingerprint ignores failure_traces, and
# the traces the first run did not keep are missing and said to be (nothing is rerun).
"$cli" campaign first3.yaml -o first3 --keep-traces all > again.log 2>&1
grep -q "24 already done" again.log || fail "changing failure_traces made it another campaign"
grep -q "kept trials have no trace" again.log || fail "missing traces not reported: $(tail -n 2 again.log)"
"$cli" campaign base.yaml -o all --keep-traces all > all.log 2>&1
check all all || fail "--keep-traces all: traces or failures.tsv wrong"

{ cat base.yaml; echo "failure_traces: {first: many}"; } > bad.yaml
"$cli" campaign bad.yaml -o bad > bad.log 2>&1
status=$?
[ "$status" = 1 ] || fail "a bad failure_traces value exited $status"
grep -q "bad.yaml:.*first" bad.log || fail "the error does not name the file and key: $(cat bad.log)"
[ ! -e bad/trials.jsonl ] || fail "a refused campaign ran trials"
"$cli" campaign base.yaml -o k --keep-traces 2x > k.log 2>&1 && fail "--keep-traces 2x was accepted"

exit "$failures"
