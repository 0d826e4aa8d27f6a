#!/usr/bin/env bash
# A small hand-over campaign under `mpirun -np 2` against the same campaign in one process:
# summary.json byte for byte and trials.jsonl the same trials (sorted by index; the wall time of
# each trial aside), a resume under MPI from a log cut mid-line as a kill leaves it, a resume
# after one rank was killed mid-run, and a sequential test that decides identically; a Fig. 14
# campaign gives the same fig14.json.
# Usage: test_mpi_campaign.sh <handover binary> <configs dir> <mpiexec>
set -uo pipefail
cli="$1" configs="$2" mpiexec="$3"
source "$(dirname "${BASH_SOURCE[0]}")/cli_test_lib.sh"

# CI runs as root in a container with 2 cores: allow root and more ranks than cores, and do
# not ask for cross-memory attach between the ranks, which containers often forbid.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_btl_vader_single_copy_mechanism=none
mpi() { "$mpiexec" --allow-run-as-root --oversubscribe -np 2 "$@"; }

# The default campaign, cut short; and as a sequential test that decides after 8 trials
# (p0 0.9, p1 0.6: eight successes take the log-likelihood ratio below log(0.05/0.95)).
base() {
  sed -e "s|\.\./|$configs/|g" -e 's/^shrink: true/shrink: false/' "$configs/campaigns/default.yaml"
}
base | sed 's/^trials: 200/trials: 8/' > fixed.yaml
sprt='property: task.decides_within_the_timeout, threshold: 0.75, indifference: 0.15'
base | sed "s/^trials: 200/sequential: {$sprt, max_trials: 40, batch_size: 3}/" > sequential.yaml

# run <log> <command...>: it must finish; 2 and 3 are the requirements' verdicts (violated,
# undecided), which a few trials leave open, not errors.
run() {
  local log="$1"
  shift
  "$@" > "$log" 2>&1
  local status=$?
  if [ "$status" -ne 0 ] && [ "$status" -ne 2 ] && [ "$status" -ne 3 ]; then
    cat "$log"
    fail "$* exited $status"
  fi
}
# The trials of a log sorted by index, without their wall times.
trials() {
  sed -E -e 's/"duration_s":[^,]*,//' -e 's/^(.*"index":([0-9]+).*)$/\2 \1/' "$1" |
    sort -n | cut -d' ' -f2-
}
same_summary() {
  if ! cmp -s "$1/summary.json" "$2/summary.json"; then
    fail "$2/summary.json differs from $1's"
    diff "$1/summary.json" "$2/summary.json"
  fi
}
same_trials() {
  cmp -s <(trials "$1/trials.jsonl") <(trials "$2/trials.jsonl") ||
    fail "the trials of $2/trials.jsonl differ from $1's"
}

run single.txt "$cli" campaign fixed.yaml -o single --threads 2
run mpi.txt mpi "$cli" campaign fixed.yaml -o mpi --threads 1
grep -q "8 trials, over 2 MPI processes" mpi.txt || fail "not 2 MPI processes: $(head -1 mpi.txt)"
[ "$(wc -l < single/trials.jsonl)" -eq 8 ] || fail "single/trials.jsonl does not hold 8 trials"
same_summary single mpi
same_trials single mpi

# A kill after 3 trials and half of the fourth line; the rerun resumes under MPI.
{ head -3 mpi/trials.jsonl; sed -n 4p mpi/trials.jsonl | head -c 40; } > partial.jsonl
mv partial.jsonl mpi/trials.jsonl
rm mpi/summary.json
run resume.txt mpi "$cli" campaign fixed.yaml -o mpi --threads 1
grep -q '"resumed_trials": 3,' mpi/timing.json || fail "the resume did not take 3 trials"
grep -q '"trials_run": 5,' mpi/timing.json || fail "the resume did not run the other 5"
same_summary single mpi
same_trials single mpi

run sequential_single.txt "$cli" campaign sequential.yaml -o sequential_single --threads 2
run sequential_mpi.txt mpi "$cli" campaign sequential.yaml -o sequential_mpi --threads 1
grep -q '"decision": "accept_h0"' sequential_single/summary.json ||
  fail "the sequential test did not accept H0: $(cat sequential_single/summary.json)"
grep -q 'accept_h0 after 8 trials' sequential_mpi.txt || fail "MPI: no decision after 8"
same_summary sequential_single sequential_mpi

# Issue 24: one rank killed mid-campaign (SIGKILL to rank 1: Open MPI then ends the whole job);
# the rerun resumes from what rank 0 logged and ends with the uninterrupted summary.
base | sed 's/^trials: 200/trials: 120/' > long.yaml
run long_single.txt "$cli" campaign long.yaml -o long_single --threads 2
mpi "$cli" campaign long.yaml -o long_killed --threads 1 > killed.txt 2>&1 &
job=$!
for _ in $(seq 600); do
  [ "$(cat long_killed/trials.jsonl 2> /dev/null | wc -l)" -ge 5 ] && break
  sleep 0.05
done
victim=""
for pid in $(pgrep -f "campaign long.yaml -o long_killed"); do
  tr '\0' '\n' < "/proc/$pid/environ" 2> /dev/null | grep -qx "OMPI_COMM_WORLD_RANK=1" && victim="$pid"
done
if [ -z "$victim" ]; then
  fail "no rank 1 to kill (the job ended before 5 trials were logged?)"
else
  kill -KILL "$victim"
fi
wait "$job" && fail "the job with a killed rank exited 0"
logged="$(wc -l < long_killed/trials.jsonl)"
[ "$logged" -lt 120 ] || fail "the killed job logged every trial ($logged): the kill came too late"
run long_resumed.txt mpi "$cli" campaign long.yaml -o long_killed --threads 1
same_summary long_single long_killed
same_trials long_single long_killed
cmp -s <(ls long_single/failures) <(ls long_killed/failures) ||
  fail "the kept traces after the kill differ: $(diff <(ls long_single/failures) <(ls long_killed/failures))"
cmp -s long_single/failures.tsv long_killed/failures.tsv || fail "failures.tsv differs after the kill"

# Trials that throw on any rank (their failing traces cannot be written: failures/ is a file)
# are recorded as errors: the campaign completes, lists them and exits non-zero.
mkdir broken && touch broken/failures
if mpi "$cli" campaign fixed.yaml -o broken --threads 1 > broken.txt 2>&1; then
  fail "a campaign with throwing trials under MPI exited 0"
fi
grep -qE "trials? threw \(recorded as errors" broken.txt ||
  fail "the throwing trials under MPI are not reported: $(head -3 broken.txt)"
grep -qE "trial [0-9]+: .*Not a directory" broken.txt || fail "a throwing trial is not named"
grep -q '"errors"' broken/summary.json || fail "the summary lists no errors"

# A Fig. 14 campaign runs under MPI like any campaign: the same summary and fig14.json.
# Without the shipped requirements (the block that ends the file): 2 trials decide none.
sed -e "s|\.\./|$configs/|g" -e 's/^trials: 1000/trials: 2/' \
  -e 's/^masses_kg: .*/masses_kg: [0.55, 2.05]/' -e '/^requirements:/,$d' \
  "$configs/campaigns/fig14.yaml" > fig14.yaml
run fig14_single.txt "$cli" campaign fig14.yaml -o fig14_single --threads 2
run fig14_mpi.txt mpi "$cli" campaign fig14.yaml -o fig14_mpi --threads 1
grep -q "over 2 MPI processes" fig14_mpi.txt || fail "Fig. 14 not on 2 MPI processes"
same_summary fig14_single fig14_mpi
cmp -s fig14_single/fig14.json fig14_mpi/fig14.json || fail "fig14.json differs under MPI"

[ "$failures" -eq 0 ] && echo "MPI campaigns match one process" || exit 1
