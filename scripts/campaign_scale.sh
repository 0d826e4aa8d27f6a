#!/usr/bin/env bash
# The default campaign at scale (docs/campaigns.md, "At scale"): with shrinking off, for each
# trial count given, an uninterrupted run's peak RSS, disk and trials per second, and the time a
# resume of its complete log takes; with --kills K, the largest count once more, killed with
# SIGKILL at K random instants and resumed after each, whose summary.json must be byte-identical
# to the uninterrupted run's (the soak). Scratch goes to a temporary directory.
# Usage: scripts/campaign_scale.sh [--threads T] [--kills K] [--seed S] N [N ...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
handover="$root/build/bin/handover"
threads=2 kills=0 seed=1
counts=()
while (($#)); do
  case "$1" in
    --threads) threads="$2"; shift 2 ;;
    --kills) kills="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    *) counts+=("$1"); shift ;;
  esac
done
((${#counts[@]})) || { echo "usage: $0 [--threads T] [--kills K] [--seed S] N [N ...]" >&2; exit 1; }
[[ -x "$handover" ]] || { echo "$handover: not built (cmake --build --preset default)" >&2; exit 1; }
scratch="$(mktemp -d /tmp/handover-scale.XXXXXX)"

# The shipped default campaign with N trials and shrinking off, its paths made absolute.
campaign_file() {
  sed -e "s|^trials: .*|trials: $1|" -e "s|^shrink: .*|shrink: false|" \
    -e "s|\.\./|$root/configs/|g" "$root/configs/campaigns/default.yaml" >"$scratch/default_$1.yaml"
  echo "$scratch/default_$1.yaml"
}

# Runs the campaign into $2; prints "wall_s peak_rss_kb"; exit 0/2/3 are verdicts, not errors.
run() {
  local status=0
  /usr/bin/time -f "%e %M" -o "$scratch/time" "$handover" campaign "$1" -o "$2" \
    --threads "$threads" >"$scratch/out" 2>"$scratch/err" || status=$?
  if ((status != 0 && status != 2 && status != 3)); then
    echo "campaign failed (exit $status):" >&2; tail -n 20 "$scratch/err" >&2; exit 1
  fi
  tail -n 1 "$scratch/time"
}

printf "%9s %10s %12s %10s %12s %10s\n" trials wall_s peak_rss_MB disk_MB trials_per_s resume_s
wall=0
for n in "${counts[@]}"; do
  file="$(campaign_file "$n")"
  read -r wall rss < <(run "$file" "$scratch/run_$n")
  disk_kb="$(du -sk "$scratch/run_$n" | cut -f1)"
  rate="$(python3 -c "import json; print(round(json.load(open('$scratch/run_$n/timing.json'))['trials_per_s'], 1))")"
  read -r resume _ < <(run "$file" "$scratch/run_$n")
  printf "%9s %10s %12.1f %10.1f %12s %10s\n" "$n" "$wall" "$(bc -l <<<"$rss/1024")" \
    "$(bc -l <<<"$disk_kb/1024")" "$rate" "$resume"
done

if ((kills > 0)); then
  n="${counts[-1]}"
  file="$(campaign_file "$n")"
  out="$scratch/killed_$n"
  # Kill instants drawn from the seed, each a share of the uninterrupted run's wall time.
  mapfile -t instants < <(python3 -c "
import random; random.seed($seed)
print('\n'.join(f'{random.uniform(0.2, 0.9) * $wall / $kills:.2f}' for _ in range($kills)))")
  for instant in "${instants[@]}"; do
    "$handover" campaign "$file" -o "$out" --threads "$threads" >/dev/null 2>&1 &
    pid=$!
    sleep "$instant"
    kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
    echo "killed after ${instant} s: $(wc -l <"$out/trials.jsonl") trials logged"
  done
  run "$file" "$out" >/dev/null
  if cmp -s "$out/summary.json" "$scratch/run_$n/summary.json"; then
    echo "soak: $kills kills and resumes, summary.json byte-identical to the uninterrupted run"
  else
    echo "soak FAILED: summary.json differs from the uninterrupted run (kept in $scratch)" >&2
    exit 1
  fi
fi
rm -rf "$scratch"
