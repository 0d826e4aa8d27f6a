#!/usr/bin/env bash
# Regenerates docs/results.md: runs each shipped campaign named below (or those given as
# arguments) into a scratch folder and writes its real terminal output, the command that made
# it and the commit it came from. Usage: scripts/make_results.sh [campaign ...]
# (names of configs/campaigns/*.yaml without .yaml; takes about 15 min on 2 cores for all).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
handover="${HANDOVER:-build/bin/handover}"
campaigns=("$@")
[ ${#campaigns[@]} -gt 0 ] || campaigns=(default fig14 arm_fig14 bullet_fig14 policy_scripted
  policy_estimate-driven bullet_transfer bullet_policy_scripted bullet_policy_estimate-driven)
scratch="$(mktemp -d /tmp/handover-results.XXXXXX)"
trap 'rm -rf "$scratch"' EXIT
commit="$(git rev-parse --short HEAD)"
git diff --quiet HEAD -- . ':!docs/results.md' || commit="$commit with uncommitted changes"
out="$scratch/results.md"
{
  echo "# Results"
  echo
  echo "Real output of the shipped campaigns, written by \`scripts/make_results.sh\` from commit"
  echo "$commit on $(date -u +%Y-%m-%d) ($(nproc) cores). Rerun it after a change to the model,"
  echo "the plants or the estimators; explanations of these numbers are in \`docs/fig14.md\`,"
  echo "\`docs/task.md\` and \`docs/bullet_plant.md\`."
} > "$out"
for name in "${campaigns[@]}"; do
  file="configs/campaigns/$name.yaml"
  [ -f "$file" ] || { echo "make_results: no campaign $file" >&2; exit 1; }
  echo "== $name" >&2
  command="handover campaign $file -o out/$name"
  "$handover" campaign "$file" -o "$scratch/$name" > "$scratch/$name.txt" 2>"$scratch/$name.err" || {
    status=$?
    # 2, 3: a requirement violated or undecided; the output is the result all the same.
    [ "$status" -eq 2 ] || [ "$status" -eq 3 ] || { cat "$scratch/$name.err" >&2; exit "$status"; }
  }
  {
    echo
    echo "## $name"
    echo
    echo "\`$command\`"
    echo
    echo '```'
    sed "s#$scratch/#out/#g" "$scratch/$name.txt"
    echo '```'
  } >> "$out"
done
mv "$out" docs/results.md
echo "docs/results.md written from $commit" >&2
