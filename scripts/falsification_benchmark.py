#!/usr/bin/env python3
"""The falsification benchmark of docs/properties.md: each optimiser (and uniform random) runs
`handover campaign CAMPAIGN --falsify PROPERTIES --repeat R --evaluations BUDGET`, an
ARCH-COMP-style report of R seeded runs per property, each stopping at its first
falsification; then `--validate` re-simulates every falsifying row of its validation CSV.
Prints one Markdown table: per property and optimiser the falsification rate, the simulations
to the first falsification (median, mean, min, max over the falsified runs), the wall time of
the runs and how many falsifying rows failed again.

Usage: falsification_benchmark.py HANDOVER CAMPAIGN PROPERTY[,PROPERTY...] [--repeat 20]
       [--evaluations 200] [--trial 0] [--threads 0] [--optimisers uniform,compass,...] [-o DIR]
Exit 1 when a run fails or a falsifying row does not fail again.
"""
import argparse
import json
import os
import re
import subprocess
import sys

OPTIMISERS = "uniform,compass,cmaes,xnes,simulated_annealing,de,sade,pso"


def run(command):
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if done.returncode != 0:
        sys.exit(f"{' '.join(command)} exited {done.returncode}:\n{done.stdout}")
    return done.stdout


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("handover")
    parser.add_argument("campaign")
    parser.add_argument("properties")
    parser.add_argument("--repeat", type=int, default=20)
    parser.add_argument("--evaluations", type=int, default=200)
    parser.add_argument("--trial", type=int, default=0)
    parser.add_argument("--threads", type=int, default=0)
    parser.add_argument("--optimisers", default=OPTIMISERS)
    parser.add_argument("-o", "--output", default="falsification_benchmark")
    args = parser.parse_args()

    rows = []
    for optimiser in args.optimisers.split(","):
        directory = os.path.join(args.output, optimiser)
        run([args.handover, "campaign", args.campaign, "--falsify", args.properties,
             "--optimiser", optimiser, "--repeat", str(args.repeat), "--evaluations",
             str(args.evaluations), "--trial", str(args.trial), "--threads", str(args.threads),
             "-o", directory])
        report = json.load(open(os.path.join(directory, "falsification.json")))
        validated = run([args.handover, "campaign", args.campaign, "--threads", str(args.threads),
                         "--validate", os.path.join(directory, "falsification.csv")])
        again = {}
        for line in validated.splitlines():
            match = re.match(r"\d+\s+(\S+)\s+\d+\s+\S+\s+\S+\s+(fails again|DOES NOT)", line)
            if match:
                ok, total = again.get(match.group(1), (0, 0))
                again[match.group(1)] = (ok + (match.group(2) == "fails again"), total + 1)
        for p in report["properties"]:
            rows.append((p["property"], optimiser, p, again.get(p["property"], (0, 0))))

    print(f"Budget {args.evaluations} simulations per run, {args.repeat} runs per property and "
          f"optimiser, trial {args.trial}.\n")
    print("| property | optimiser | falsified | median | mean | min | max | wall s | "
          "re-simulated, fail again |")
    print("|---|---|---|---|---|---|---|---|---|")
    failed_again = True
    for prop, optimiser, p, (ok, total) in sorted(rows, key=lambda r: r[0]):
        found = p["falsified"] > 0
        numbers = (f"{p['median_simulations']:g} | {p['mean_simulations']:.1f} | "
                   f"{p['min_simulations']} | {p['max_simulations']}" if found else "- | - | - | -")
        print(f"| {prop} | {optimiser} | {p['falsified']}/{p['runs']} | {numbers} | "
              f"{p['wall_time_s']:.1f} | {ok}/{total} |")
        failed_again = failed_again and ok == total
    sys.exit(0 if failed_again else 1)


if __name__ == "__main__":
    main()
