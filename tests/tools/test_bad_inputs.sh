#!/usr/bin/env bash
# Runs the real CLI on inputs a user can get wrong and checks each fails the way a user needs:
# a non-zero exit, a message naming what is wrong, and no output file (not even a .partial).
# Usage: test_bad_inputs.sh <handover binary> <configs dir> <tests/tools/data dir>
set -uo pipefail
cli="$1" configs="$2" data="$3"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1

# Inputs, each wrong in one way.
trace="$data/trace.csv"
sed '3s/^\([^,]*\),[^,]*,/\1,nan,/' "$trace" > nan.csv
head -2 "$trace" > one_sample.csv
awk 'NR == 1 || NR % 2 == 0' "$trace" > wrong_step.csv
sed 's/position_sigma_m: 0.006/position_sigma_m: .nan/' "$configs/pha_model.yaml" > nan_model.yaml
sed 's/wam2_stiffness_N_per_m: \[500, 500, 500\]/wam2_stiffness_N_per_m: [500, -500, 500]/' \
  "$configs/pha_model.yaml" > negative_gain.yaml
sed 's/^command_window_steps: 10/command_window_steps: 0/' "$configs/pha_model.yaml" > no_window.yaml
printf 'name: s\nproperties:\n  - {name: p, formula: "always[5,1] x > 0"}\n' > empty_window.yaml
sed -e "s|\.\./|$configs/|g" -e 's/plant.unmodelled_effects.coulomb_friction_N:/plant.unmodelled_effects.friction_N:/' \
  "$configs/campaigns/default.yaml" > bad_plant_parameter.yaml
sed -e "s|\.\./|$configs/|g" "$configs/campaigns/glitch_while_carrying.yaml" > glitch.yaml
sed 's/^rare_event: .*/rare_event: {samples_per_stage: 1000, elite_share: 0.7}/' glitch.yaml \
  > bad_rare_event.yaml
mkdir a_directory

failures=0
# expect_failure <message fragment> <command...>: the command must exit non-zero, print the
# fragment and leave no out.* file behind.
expect_failure() {
  local fragment="$1"
  shift
  "$@" > stdout.txt 2> stderr.txt
  local status=$?
  local problem=""
  if [ "$status" -eq 0 ]; then problem="exit code 0"; fi
  if ! grep -qF -- "$fragment" stdout.txt stderr.txt; then problem="$problem; no '$fragment'"; fi
  if compgen -G 'out.*' > /dev/null; then problem="$problem; left $(echo out.*)"; rm -rf out.*; fi
  if [ -n "$problem" ]; then
    echo "FAIL: $*: $problem"
    cat stdout.txt stderr.txt
    failures=$((failures + 1))
  fi
}

expect_failure "directory '/nonexistent/dir' does not exist" \
  "$cli" estimate "$trace" -o /nonexistent/dir/out.csv
expect_failure "a_directory: is a directory" "$cli" estimate a_directory -o out.csv
expect_failure "a_directory: is a directory" "$cli" estimate "$trace" -o a_directory
expect_failure "missing.csv: cannot open file for reading: no such file" \
  "$cli" estimate missing.csv -o out.csv
expect_failure "nan.csv:3: field 'pos_x': expected a finite number, found 'nan'" \
  "$cli" estimate nan.csv -o out.csv
expect_failure "at least two samples" "$cli" estimate one_sample.csv -o out.csv
expect_failure "samples must be 0.1 s apart" "$cli" estimate wrong_step.csv -o out.csv
expect_failure "--k: Value 0 not in range" "$cli" estimate "$trace" -o out.csv --k 0
expect_failure "--mass: Value -1 not in range" "$cli" estimate "$trace" -o out.csv --mass -1
expect_failure "unknown estimator 'particle'" \
  "$cli" estimate "$trace" -o out.csv --estimator particle
expect_failure "field 'dynamics.observation_noise.position_sigma_m': expected a finite number" \
  "$cli" estimate "$trace" -o out.csv --model nan_model.yaml
expect_failure "wam2_stiffness_N_per_m[1]': value -500 outside the allowed range" \
  "$cli" estimate "$trace" -o out.csv --model negative_gain.yaml
expect_failure "field 'command_window_steps'" \
  "$cli" estimate "$trace" -o out.csv --model no_window.yaml
expect_failure "directory '/nonexistent' does not exist" \
  "$cli" estimate "$trace" -o out.csv --summary /nonexistent/out.json
expect_failure "unknown scenario 'dropped'" "$cli" simulate --scenario dropped -o out.csv
expect_failure "unknown plant 'mujoco'" "$cli" simulate --plant mujoco -o out.csv
expect_failure "field 'parameters.plant.unmodelled_effects.friction_N': the endpoint plant rejects" \
  "$cli" campaign bad_plant_parameter.yaml -o out.campaign
expect_failure "no property 'controller.carrying_trackng_settles'; did you mean 'controller.carrying_tracking_settles'?" \
  "$cli" campaign glitch.yaml --rare-event controller.carrying_trackng_settles -o out.rare
expect_failure "field 'rare_event.elite_share': value 0.7 outside the allowed range" \
  "$cli" campaign bad_rare_event.yaml --rare-event controller.carrying_tracking_settles -o out.rare
expect_failure "--rare-event runs its own trials, not --trial" \
  "$cli" campaign glitch.yaml --rare-event controller.carrying_tracking_settles --trial 3 \
  -o out.rare
expect_failure "give one of --falsify (or --validate) and --rare-event" \
  "$cli" campaign glitch.yaml --rare-event controller.carrying_tracking_settles \
  --falsify controller.carrying_tracking_settles -o out.rare
expect_failure "empty_window.yaml:3: field 'properties[0].formula'" \
  "$cli" check empty_window.yaml "$trace" --json out.json

if [ "$failures" -ne 0 ]; then
  echo "$failures bad input(s) not handled as expected"
  exit 1
fi
echo "all bad inputs rejected with a clear message and no output"
