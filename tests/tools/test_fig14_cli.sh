#!/usr/bin/env bash
# Fig. 14 through the real CLI: `handover fig14` and `handover campaign` on a kind: fig14 file
# with the same cells and seed write the same fig14.json, and a campaign killed mid-run resumes
# to the same fig14.json.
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

sed -e 's/^trials: 1000/trials: 3/' -e 's/^scenarios: .*/scenarios: [transfer, stuck]/' \
  -e 's/^masses_kg: .*/masses_kg: [0.55, 2.05]/' "$configs/campaigns/fig14.yaml" > small.yaml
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

[ "$failures" -eq 0 ] && echo "Fig. 14 through the CLI: one engine, same numbers" || exit 1
