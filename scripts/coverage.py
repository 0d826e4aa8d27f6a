#!/usr/bin/env python3
"""Line and branch coverage per library from a build's gcov data, against a committed floor.

Runs gcovr over BUILD's .gcda files (written by whatever ran since they were last deleted),
counts every source file of a library folder (its .cpp and .hpp files; tests, benchmarks and
the fuzz harnesses are not libraries), prints one row per library and fails when a library's
line or branch coverage is below its floor in scripts/coverage_floor.json. The floor may only
rise: --write-floor sets it to the measured values rounded down to a whole percent, and only
when none is below its floor (branch coverage varies by a few tenths between runs; lower a
floor set just above a whole percent by hand, docs/testing.md).

Usage: coverage.py BUILD [--gcov-executable CMD] [--floor FILE] [--write-floor]
"""
import argparse
import json
import math
import pathlib
import re
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
# The libraries in their layer order (docs/architecture.md).
LIBRARIES = ["core", "pha", "stl", "campaign", "robot", "plants", "simulation", "properties",
             "tools"]
KINDS = ("line", "branch")


def measure(build, gcov_executable):
    with tempfile.TemporaryDirectory() as scratch:
        summary = pathlib.Path(scratch) / "summary.json"
        library_files = "|".join(LIBRARIES)
        subprocess.run(
            ["gcovr", "--root", str(ROOT), "--object-directory", str(build),
             "--gcov-executable", gcov_executable, "-j", "2",
             # CMake's compiler checks, not the project's code
             "--exclude-directories", re.escape(str(build)) + "/CMakeFiles",
             "--filter", re.escape(str(ROOT)) + "/(" + library_files + ")/",
             "--json-summary", str(summary)],
            check=True, cwd=ROOT)
        files = json.loads(summary.read_text())["files"]
    counts = {library: {kind: [0, 0] for kind in KINDS} for library in LIBRARIES}
    for entry in files:
        library = pathlib.PurePosixPath(entry["filename"]).parts[0]
        for kind in KINDS:
            counts[library][kind][0] += entry[kind + "_covered"]
            counts[library][kind][1] += entry[kind + "_total"]
    return counts


def percent(covered, total):
    return 100.0 * covered / total if total else 100.0


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("build")
    parser.add_argument("--gcov-executable", default="llvm-cov gcov",
                        help="gcov of the compiler that built BUILD (default: llvm-cov gcov)")
    parser.add_argument("--floor", default=str(ROOT / "scripts/coverage_floor.json"))
    parser.add_argument("--write-floor", action="store_true",
                        help="set the floor to the measured values, rounded down")
    args = parser.parse_args()
    counts = measure(pathlib.Path(args.build).resolve(), args.gcov_executable)
    floor_path = pathlib.Path(args.floor)
    floor = json.loads(floor_path.read_text()) if floor_path.exists() else {}

    print("| library | lines | line coverage | branches | branch coverage |")
    print("|---|---:|---:|---:|---:|")
    below, measured = [], {}
    for library in LIBRARIES:
        cells, measured[library] = [], {}
        for kind in KINDS:
            covered, total = counts[library][kind]
            value = percent(covered, total)
            measured[library][kind] = value
            shown = math.floor(10.0 * value) / 10.0  # cut, not rounded: 52.98 % is not 53.0 %
            cells += [f"{covered} / {total}", f"{shown:.1f} %"]
            least = floor.get(library, {}).get(kind)
            if least is not None and value < least:
                below.append(f"{library} {kind} coverage {shown:.1f} % is below its floor "
                             f"{least} %")
        print(f"| {library} | " + " | ".join(cells) + " |")

    for problem in below:
        print(problem, file=sys.stderr)
    if below:
        return 1
    if args.write_floor:
        raised = {library: {kind: math.floor(measured[library][kind]) for kind in KINDS}
                  for library in LIBRARIES}
        floor_path.write_text(json.dumps(raised, indent=2) + "\n")
        print(f"floor written to {floor_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
