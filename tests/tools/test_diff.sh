#!/usr/bin/env bash
# Issue 21 item 4: handover diff as a CI gate through the real CLI. Two campaigns that differ
# only in their seed pass (exit 0); the same campaign with the estimator's observation noise
# mis-set to a quarter fails (exit 2) on the NEES property; campaigns that drew other
# parameters are refused unless allowed; a directory that is no campaign output is an error
# naming it, with nothing written.
# Usage: test_diff.sh <handover binary> <configs dir>
set -uo pipefail
cli="$1" configs="$2"
source "$(dirname "${BASH_SOURCE[0]}")/cli_test_lib.sh"

sed -e "s|\.\./|$configs/|g" -e 's/^trials: 200/trials: 40/' -e 's/^shrink: true/shrink: false/' \
  "$configs/campaigns/default.yaml" > a.yaml
sed -e 's/^seed: 1/seed: 2/' a.yaml > seed2.yaml
sed -e 's/position_sigma_m: 0.006/position_sigma_m: 0.0015/' \
  -e 's/velocity_sigma_m_per_s: 0.02/velocity_sigma_m_per_s: 0.005/' "$configs/pha_model.yaml" > misset_model.yaml
grep -q "position_sigma_m: 0.0015" misset_model.yaml || fail "the model's noise was not mis-set"
sed -e "s|^model: .*|model: $work/misset_model.yaml|" a.yaml > misset.yaml
sed -e 's/object_mass_kg: {choice: \[0.55, 1.175, 2.05\]}/object_mass_kg: 2.05/' a.yaml > heavy.yaml
grep -q "object_mass_kg: 2.05$" heavy.yaml || fail "heavy.yaml did not fix the mass"
for name in a seed2 misset heavy; do "$cli" campaign $name.yaml -o $name > $name.log 2>&1; done

"$cli" diff a seed2 --json seed.json > seed.log 2>&1
status=$?
[ "$status" = 0 ] || fail "seed-only difference exited $status: $(tail -n 3 seed.log)"
grep -q "differ in: seed" seed.log || fail "the seed difference is not named"
/usr/bin/python3 -c "import json; d = json.load(open('seed.json')); assert not d['regressed']" ||
  fail "seed.json says regressed"

"$cli" diff a misset > misset.log 2>&1
status=$?
[ "$status" = 2 ] || fail "the mis-set noise exited $status, not 2"
grep -q "^estimator.nees_not_overconfident .*REGRESSION" misset.log ||
  fail "the NEES regression is not flagged: $(grep nees misset.log)"
grep -q "^controller.* REGRESSION" misset.log && fail "a controller property was flagged"

"$cli" diff a heavy > heavy.log 2>&1
status=$?
[ "$status" = 1 ] || fail "other parameter distributions exited $status, not 1"
grep -q "other parameter distributions" heavy.log || fail "the refusal does not say why: $(cat heavy.log)"
"$cli" diff a heavy --allow-different-parameters > allowed.log 2>&1
status=$?
{ [ "$status" = 0 ] || [ "$status" = 2 ]; } || fail "--allow-different-parameters exited $status"
grep -q "WARNING: other trial parameters" allowed.log || fail "no warning when allowed"

mkdir empty
"$cli" diff a empty --json out.json > empty.log 2>&1
status=$?
[ "$status" = 1 ] || fail "a directory that is no campaign output exited $status"
grep -q "empty.*no summary.json" empty.log || fail "the error does not name the directory: $(cat empty.log)"
[ ! -e out.json ] || fail "out.json was written for a refused diff"
"$cli" diff a missing > missing.log 2>&1 && fail "a missing directory was accepted"

exit "$failures"
