#!/usr/bin/env bash
# Issue 25 ("Trust the tool") through the real CLI: a refused or failed command leaves earlier
# results exactly as they were, outputs are checked before any work, and `check` says truly
# which estimates it used.
# Usage: test_trust.sh <handover binary> <configs dir>
set -uo pipefail
cli="$1" configs="$2"
source "$(dirname "${BASH_SOURCE[0]}")/cli_test_lib.sh"

# A small campaign (4 trials, no shrinking) beside the shipped configs, and another one.
sed -e "s|\.\./|$configs/|g" -e 's/^trials: 200/trials: 4/' -e 's/^shrink: true/shrink: false/' \
  "$configs/campaigns/default.yaml" > small.yaml
sed 's/^seed: 1/seed: 2/' small.yaml > other.yaml
# campaign_ran <command...>: the campaign finished; exit 2 or 3 are its requirements' verdicts
# (violated, undecided: 4 trials decide little), not errors.
campaign_ran() {
  "$@"
  local status=$?
  [ "$status" -eq 0 ] || [ "$status" -eq 2 ] || [ "$status" -eq 3 ]
}
campaign_ran "$cli" campaign small.yaml -o out_a > campaign.txt 2>&1 || { cat campaign.txt; fail "small campaign"; }
for name in summary.json timing.json campaign.json trials.jsonl; do
  [ -f "out_a/$name" ] || fail "the small campaign wrote no $name"
done

# expect_refusal <directory> <message fragment> <command...>: the command exits non-zero, says
# the fragment, and every file of the directory keeps its bytes (none added, none removed).
expect_refusal() {
  local directory="$1" fragment="$2"
  shift 2
  local before after
  before="$(cd "$directory" && find . -type f -exec sha1sum {} + | sort)"
  "$@" > stdout.txt 2> stderr.txt
  local status=$?
  after="$(cd "$directory" && find . -type f -exec sha1sum {} + | sort)"
  [ "$status" -ne 0 ] || fail "$*: exit code 0"
  grep -qF -- "$fragment" stdout.txt stderr.txt || fail "$*: no '$fragment' in: $(cat stdout.txt stderr.txt)"
  [ "$before" = "$after" ] || fail "$*: changed $directory: $(diff <(echo "$before") <(echo "$after"))"
}

# Finding 1: a refused resume deleted summary.json and timing.json.
cp -r out_a out_b
expect_refusal out_b "refusing to resume a different campaign" "$cli" campaign other.yaml -o out_b
cp -r out_a out_c && rm out_c/campaign.json
expect_refusal out_c "no campaign.json beside it" "$cli" campaign small.yaml -o out_c
cp -r out_a out_d && echo "not json" > out_d/campaign.json
expect_refusal out_d "fingerprint" "$cli" campaign small.yaml -o out_d
mkdir keep && echo precious > keep/a_file
expect_refusal keep "is not a directory" "$cli" campaign small.yaml -o keep/a_file

# Finding 6 (first part): --trial --trace into a missing directory ran the trial, then failed.
expect_refusal out_a "directory 'nod' does not exist" \
  "$cli" campaign small.yaml --trial 1 --trace nod/t.csv
grep -q "^Trial 1" stdout.txt && fail "--trial ran the trial before checking --trace"

# Finding 2: with the est.csv given, a NEES property said "no est.csv was given".
"$cli" simulate --scenario stuck --mass 0.55 --seed 2 -o s2.csv > /dev/null 2>&1 || fail "simulate"
"$cli" estimate s2.csv -o s2_est.csv --mass 0.55 > /dev/null 2>&1 || fail "estimate"
"$cli" check "$configs/suites/estimator.yaml" s2.csv > online.txt 2>&1
[ $? -eq 2 ] || fail "check on the trace's own estimate: expected exit 2: $(cat online.txt)"
grep -q "nees_not_overconfident *fails" online.txt || fail "no NEES failure: $(cat online.txt)"
"$cli" check "$configs/suites/estimator.yaml" s2.csv s2_est.csv > given.txt 2>&1
grep -q "no est.csv was given" given.txt && fail "an est.csv was given: $(cat given.txt)"
grep -q "nees_not_overconfident.*not in the estimates used (the est.csv given)" given.txt ||
  fail "no true reason for the NEES property: $(cat given.txt)"

# Finding 3: a trace records what it was made with; estimate, replay use it as defaults.
for key in made_by tool_version plant scenario object_mass_kg seed trial task task_hash model \
  model_hash policy; do
  grep -q "^# $key: " s2.csv || fail "s2.csv has no '# $key:' line"
done
grep -q "^# object_mass_kg: 0.55$" s2.csv || fail "s2.csv does not record 0.55 kg"
"$cli" estimate s2.csv -o default_est.csv > default.txt 2>&1 || fail "estimate: $(cat default.txt)"
cmp -s default_est.csv s2_est.csv || fail "estimate without --mass differs from --mass 0.55"
grep -q "Object mass 0.55 kg from the trace" default.txt || fail "no note of the mass: $(cat default.txt)"
"$cli" estimate s2.csv -o conflict_est.csv --mass 2.05 > conflict.txt 2>&1
grep -q "Warning: --mass 2.05 differs from the trace's object_mass_kg 0.55" conflict.txt ||
  fail "no warning for a conflicting --mass: $(cat conflict.txt)"
"$cli" simulate --plant replay --config s2.csv --policy estimate-driven -o replay.csv \
  > replay.txt 2>&1 || fail "replay: $(cat replay.txt)"
grep -q "scenario 'stuck' on the replay plant with a 0.55 kg object" replay.txt ||
  fail "the replay does not take the recording's scenario and mass: $(cat replay.txt)"
grep -q "a replay cannot follow a changed plan" replay.txt ||
  fail "the replay does not say it cannot follow a changed plan: $(cat replay.txt)"
grep -q "^# recorded_scenario: stuck$" replay.csv || fail "the replay keeps no recorded_ metadata"

# Finding 6: a comment changed the fingerprint, so resume was refused; --trial exited 0 on a
# failed requirement and printed indicators as failures.
{ echo "# a comment does not make it another campaign"; cat small.yaml; } > commented.yaml
campaign_ran "$cli" campaign commented.yaml -o out_a > commented.txt 2>&1 ||
  fail "resume refused: $(cat commented.txt)"
grep -q "(0 run, 4 resumed)" commented.txt || fail "the commented campaign did not resume: $(cat commented.txt)"
for trial in 0 1 2 3; do
  "$cli" campaign small.yaml --trial "$trial" > trial.txt 2>&1
  status=$?
  grep -q "FAILS  outcome\." trial.txt && fail "--trial $trial words an indicator as a failure"
  if grep -q "FAILS" trial.txt; then expected=2; else expected=0; fi
  [ "$status" -eq "$expected" ] || fail "--trial $trial exited $status, expected $expected: $(cat trial.txt)"
done

# The fingerprint follows what the campaign's files say, not where they are: a copy of the
# model with its paths written another way resumes; the same campaign after its model changed
# is refused (resuming would mix trials of two models in one estimate).
mkdir -p moved
cp "$configs/pha_model.yaml" moved/model.yaml
sed "s|^model: .*|model: moved/model.yaml|" small.yaml > moved_campaign.yaml
campaign_ran "$cli" campaign moved_campaign.yaml -o out_a > moved.txt 2>&1 ||
  fail "a copy of the model, named another way, was refused: $(cat moved.txt)"
grep -q "(0 run, 4 resumed)" moved.txt || fail "the moved campaign did not resume: $(cat moved.txt)"
sed -i 's/position_sigma_m: 0.006/position_sigma_m: 0.0015/' moved/model.yaml
cp -r out_a out_m
expect_refusal out_m "refusing to resume a different campaign" "$cli" campaign moved_campaign.yaml -o out_m

# Finding 7: CLI suggestions, --version, "not a number".
"$cli" simulte > cli.txt 2>&1
[ $? -ne 0 ] && grep -q "did you mean 'simulate'" cli.txt || fail "no suggestion for simulte: $(cat cli.txt)"
"$cli" estimate s2.csv -o e.csv --mas 0.55 > cli.txt 2>&1
[ $? -ne 0 ] && grep -q "did you mean '--mass'" cli.txt || fail "no suggestion for --mas: $(cat cli.txt)"
"$cli" --version > cli.txt 2>&1 || fail "--version failed"
grep -q "^handover [0-9.]* (git [0-9a-f]*)" cli.txt || fail "--version: $(cat cli.txt)"
"$cli" estimate s2.csv -o e.csv --mass 2,05 > cli.txt 2>&1
grep -q "'2,05' is not a number" cli.txt || fail "--mass 2,05: $(cat cli.txt)"

# Finding 5: errors name the file, line and key that caused them.
# expect_error <fragment> <command...>: a non-zero exit with the fragment in the message.
expect_error() {
  local fragment="$1"
  shift
  "$@" > stdout.txt 2> stderr.txt && fail "$*: exit code 0"
  grep -qF -- "$fragment" stdout.txt stderr.txt || fail "$*: no '$fragment' in: $(cat stdout.txt stderr.txt)"
}
sed 's/^trials: 4/trails: 4/' small.yaml > typo.yaml
line="$(grep -n '^trails:' typo.yaml | cut -d: -f1)"
expect_error "typo.yaml:$line: field 'trials'" "$cli" campaign typo.yaml -o out_typo
expect_error "found the unknown key 'trails': did you mean 'trials'?" "$cli" campaign typo.yaml -o out_typo
sed 's/^estimator: {name: kbest/estimator: {name: particle/' small.yaml > estimator.yaml
line="$(grep -n '^estimator:' estimator.yaml | cut -d: -f1)"
expect_error "estimator.yaml:$line: field 'estimator': unknown estimator 'particle'" \
  "$cli" campaign estimator.yaml -o out_estimator
sed 's/^scenarios: \[transfer,/scenarios: [dropped,/' small.yaml > scenario.yaml
line="$(grep -n '^scenarios:' scenario.yaml | cut -d: -f1)"
expect_error "scenario.yaml:$line: field 'scenarios'" "$cli" campaign scenario.yaml -o out_scenario
mkdir copied && cp "$configs/campaigns/default.yaml" copied/
line="$(grep -n '^plant_config:' copied/default.yaml | cut -d: -f1)"
expect_error "copied/default.yaml:$line: field 'plant_config': cannot open 'plant_endpoint.yaml'" \
  "$cli" campaign copied/default.yaml -o out_copied
expect_error "is relative to the campaign file's directory, 'copied'" \
  "$cli" campaign copied/default.yaml -o out_copied
[ -e out_typo ] || [ -e out_estimator ] || [ -e out_scenario ] || [ -e out_copied ] &&
  fail "a refused campaign made its output directory"

# Finding 8: plot run.csv ignored the online estimate the trace carries.
plot_dir="$configs/../tools/plot"
/usr/bin/python3 - "$plot_dir" s2.csv > plot.txt 2>&1 <<'PYTHON' || fail "plot_run reads no online estimate: $(cat plot.txt)"
import sys
sys.path.insert(0, sys.argv[1])
import plot_common, plot_run
trace = plot_run.read_trace(sys.argv[2], plot_common.DEFAULT_MODES)
assert trace["online_estimates"] is not None, "no online estimate"
assert trace["metadata"]["object_mass_kg"] == "0.55", trace["metadata"]
PYTHON
"$cli" plot s2.csv -o s2.png > plot.txt 2>&1 || fail "plot s2.csv: $(cat plot.txt)"

if [ "$failures" -ne 0 ]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "refusals keep results; outputs checked first; check names the estimates it used"
