#!/usr/bin/env python3
"""Applies each hand-written mutant of tests/mutants/mutants.yaml, rebuilds and runs its tests.

For every mutant: the file's exact `original` snippet (it must occur exactly once) becomes
`replacement`, the `targets` are rebuilt in the default build, the tests those executables
declare run (narrowed by the mutant's `tests` regex when given, the whole unit label with
--all), then the file gets its original bytes back. A mutant is killed when a test fails
(or times out), survives when all pass; one that does not build is reported as such. Prints a
markdown table; exits 1 if any mutant survived or did not build.

The original bytes are also kept in BUILD/mutants/active.json while a mutant is applied, so a
run killed with SIGKILL is restored by the next run before it starts.

Usage: scripts/mutants.py [--only ID ...] [--all] [--no-baseline] [--jobs N] [--build DIR]
"""
import argparse
import json
import pathlib
import re
import signal
import subprocess
import sys
import time

import yaml

ROOT = pathlib.Path(__file__).resolve().parent.parent
# A value-parameterised test's name ends in its parameter, which may hold spaces and brackets.
FAILED_TEST = re.compile(r"^\s*\d+ - (.+?) \((Failed|Timeout|SEGFAULT|Subprocess aborted|"
                         r"Exception|Child aborted|Not Run)[^)]*\)\s*$", re.M)


def short_name(name):
    """A test's name without the parameter a value-parameterised test appends."""
    return name.split(" ")[0].rsplit("/", 1)[0] if " " in name else name


def run(command, **kwargs):
    return subprocess.run(command, cwd=ROOT, text=True, capture_output=True, **kwargs)


def restore_interrupted(active):
    if active.exists():
        saved = json.loads(active.read_text())
        (ROOT / saved["file"]).write_bytes(bytes.fromhex(saved["original"]))
        active.unlink()
        print(f"restored {saved['file']} from an interrupted run", file=sys.stderr)


def load_mutants(path, only):
    mutants = yaml.safe_load(path.read_text())
    ids = [m["id"] for m in mutants]
    if len(set(ids)) != len(ids):
        sys.exit("mutant ids must be unique")
    if only:
        unknown = set(only) - set(ids)
        if unknown:
            sys.exit(f"unknown mutant ids: {', '.join(sorted(unknown))}")
        mutants = [m for m in mutants if m["id"] in only]
    for m in mutants:
        text = (ROOT / m["file"]).read_text()
        count = text.count(m["original"])
        if count != 1:
            sys.exit(f"{m['id']}: the original snippet occurs {count} times in {m['file']}, "
                     "not once; refusing to guess")
    return mutants


def tests_by_executable(build):
    listing = json.loads(run(["ctest", "--test-dir", str(build), "--show-only=json-v1"],
                             check=True).stdout)
    tests = {}
    for test in listing["tests"]:
        command = test.get("command") or [""]
        tests.setdefault(pathlib.Path(command[0]).name, []).append(test["name"])
    return tests


def selected_tests(mutant, tests):
    names = [name for target in mutant["targets"] for name in tests.get(target, [])]
    if "tests" in mutant:
        names = [name for name in names if re.search(mutant["tests"], name)]
    if not names:
        sys.exit(f"{mutant['id']}: no test selected")
    return names


def ctest(build, jobs, names=None, label=None):
    command = ["ctest", "--test-dir", str(build), "-j", str(jobs), "--timeout", "300"]
    if label:
        command += ["-L", label]
    if names:
        command += ["-R", "^(" + "|".join(re.escape(name) for name in names) + ")$"]
    result = run(command)
    return result.returncode == 0, FAILED_TEST.findall(result.stdout), result.stdout


def build_targets(build, targets, jobs):
    result = run(["cmake", "--build", str(build), "-j", str(jobs), "--target", *targets])
    return result.returncode == 0, result.stdout + result.stderr


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--only", nargs="+", help="run these mutant ids only")
    parser.add_argument("--all", action="store_true",
                        help="run the whole unit label for every mutant, not its targets' tests")
    parser.add_argument("--no-baseline", action="store_true",
                        help="skip checking that the chosen tests pass unmutated")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--build", default=str(ROOT / "build"))
    parser.add_argument("--mutants", default=str(ROOT / "tests/mutants/mutants.yaml"))
    args = parser.parse_args()
    build = pathlib.Path(args.build)
    active = build / "mutants" / "active.json"
    active.parent.mkdir(parents=True, exist_ok=True)
    restore_interrupted(active)
    mutants = load_mutants(pathlib.Path(args.mutants), args.only)
    all_targets = sorted({t for m in mutants for t in m["targets"]})

    # A SIGTERM or SIGHUP unwinds like Ctrl-C, so the `finally` below restores the file.
    def interrupted(signum, frame):
        raise KeyboardInterrupt(signal.Signals(signum).name)

    for signum in (signal.SIGTERM, signal.SIGHUP):
        signal.signal(signum, interrupted)

    ok, output = build_targets(build, all_targets, args.jobs)
    if not ok:
        sys.exit("the unmutated build fails:\n" + output)
    tests = tests_by_executable(build)
    if not args.no_baseline:
        names = None if args.all else sorted({n for m in mutants for n in selected_tests(m, tests)})
        passed, failed, _ = ctest(build, args.jobs, names, "unit" if args.all else None)
        if not passed:
            sys.exit("tests fail without a mutant: " + ", ".join(name for name, _ in failed))

    rows, bad = [], 0
    for m in mutants:
        path = ROOT / m["file"]
        original = path.read_bytes()
        started = time.monotonic()
        try:
            active.write_text(json.dumps({"file": m["file"], "original": original.hex()}))
            path.write_bytes(original.replace(m["original"].encode(), m["replacement"].encode(), 1))
            built, output = build_targets(build, m["targets"], args.jobs)
            if not built:
                result, killer = "did not build", output.strip().splitlines()[-1][:80]
            else:
                names = None if args.all else selected_tests(m, tests)
                passed, failed, _ = ctest(build, args.jobs, names, "unit" if args.all else None)
                result = "survived" if passed else "killed"
                killer = ", ".join(f"`{short_name(name)}`" for name, _ in failed[:3])
                if len(failed) > 3:
                    killer += f" (+{len(failed) - 3})"
        finally:
            path.write_bytes(original)  # a fresh mtime: the next build recompiles the original
            active.unlink(missing_ok=True)
        bad += result != "killed"
        seconds = time.monotonic() - started
        rows.append((m["id"], m["library"], m["description"], result, killer, seconds))
        print(f"{m['id']}: {result} {killer} ({seconds:.0f} s)", file=sys.stderr, flush=True)

    ok, output = build_targets(build, all_targets, args.jobs)  # binaries of the real code again
    if not ok:
        print("rebuilding the unmutated targets failed:\n" + output, file=sys.stderr)
        bad += 1
    print("| mutant | library | what it changes | result | killed by |")
    print("|---|---|---|---|---|")
    for mutant_id, library, description, result, killer, _ in rows:
        print(f"| `{mutant_id}` | {library} | {description} | {result} | {killer} |")
    killed = sum(row[3] == "killed" for row in rows)
    print(f"\n{killed} of {len(rows)} mutants killed.")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
