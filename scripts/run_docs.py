#!/usr/bin/env python3
"""Executed documentation: runs every shell block of README.md and docs/*.md and compares its
output with the block (a cram-style test; docs/docs_test.md describes the format).

A shell block is a fenced block with `$ command` lines, or one marked ```bash/sh/shell/console.
Each `$ ` line runs in bash, in a scratch directory per Markdown file (so a file's blocks run in
order and share their files), with build/bin on PATH (`handover`), build/ and docs/examples/ of
the source tree reachable under the same names and a copy of configs/; `/tmp/` in a command is the
scratch directory's tmp/. Its output (stdout and stderr together) must match the lines after it
up to the next `$ ` line:
  - a line `...` matches any number of lines (none too);
  - `...` inside a line matches any text there;
  - a line ending in ` (re)` is a Python regular expression for the whole line.
A block preceded by `<!-- docs-test: skip: <reason> -->` is illustrative and not run; its
reason is printed. An `<!-- docs-test: no-output -->` block runs its commands without comparing
their output (for output that is a large table of timings). An `<!-- docs-test: requires: PROGRAM -->`
block runs when PROGRAM is on PATH and is reported as not run otherwise (mpirun: a build
without MPI).

Usage: run_docs.py SOURCE_DIR BIN_DIR [FILE.md...] [--list]
Exit 0 when every block matches; 1 otherwise, with a diff per mismatching command.
"""
import glob
import os
import re
import shutil
import subprocess
import sys
import tempfile

MARKER = re.compile(r"<!--\s*docs-test:\s*(skip|no-output|requires)\s*:?\s*(.*?)\s*-->")
SHELL_INFOS = {"bash", "sh", "shell", "console"}


def blocks(path):
    """(line of the fence, info string, marker, reason, body lines) of each fenced block."""
    lines = open(path, encoding="utf-8").read().split("\n")
    found, inside, body, start, info, marker, reason = [], False, [], 0, "", None, ""
    for number, line in enumerate(lines, 1):
        if line.startswith("```"):
            if not inside:
                inside, body, start, info = True, [], number, line[3:].strip()
                marker, reason = None, ""
                for previous in reversed(lines[:number - 1]):
                    if previous.strip():
                        match = MARKER.search(previous)
                        if match:
                            marker, reason = match.group(1), match.group(2)
                        break
            else:
                inside = False
                if any(b.startswith("$ ") for b in body) or info in SHELL_INFOS:
                    found.append((start, info, marker, reason, body))
        elif inside:
            body.append(line)
    return found


def commands(body):
    """(command, expected lines) pairs of a block."""
    pairs = []
    for line in body:
        if line.startswith("$ "):
            pairs.append((line[2:], []))
        elif pairs:
            pairs[-1][1].append(line)
    for _, expected in pairs:
        while expected and not expected[-1].strip():
            expected.pop()
    return pairs


def line_matches(pattern, line):
    if pattern.endswith(" (re)"):
        return re.fullmatch(pattern[:-5], line) is not None
    if "..." in pattern:
        parts = [re.escape(p) for p in pattern.split("...")]
        return re.fullmatch(".*".join(parts), line) is not None
    return pattern == line


def matches(expected, actual):
    """Whether the actual lines match the expected ones (`...` lines match any lines)."""
    if not expected:
        return not actual
    if expected[0] == "...":
        return any(matches(expected[1:], actual[i:]) for i in range(len(actual) + 1))
    return bool(actual) and line_matches(expected[0], actual[0]) and matches(expected[1:], actual[1:])


def scratch_for(source, bin_dir):
    scratch = tempfile.mkdtemp(prefix="handover_docs_")
    os.makedirs(os.path.join(scratch, "build"))
    os.symlink(bin_dir, os.path.join(scratch, "build", "bin"))
    # A copy, so that a block may write a variant beside the shipped files, as a user would.
    shutil.copytree(os.path.join(source, "configs"), os.path.join(scratch, "configs"))
    os.makedirs(os.path.join(scratch, "docs", "images"))  # written to here, never the source's
    os.symlink(os.path.join(source, "docs", "examples"), os.path.join(scratch, "docs", "examples"))
    os.symlink(os.path.join(source, "tests"), os.path.join(scratch, "tests"))  # test data
    os.makedirs(os.path.join(scratch, "tmp"))
    return scratch


def run_block(pairs, scratch, bin_dir):
    """The actual output lines of each command of a block, run in one bash."""
    script = ["set +e"]
    for index, (command, _) in enumerate(pairs):
        command = command.replace("/tmp/", scratch + "/tmp/")
        # Keep $? across the marker, so `echo $?` sees the documented command's status.
        script.append(f"__status=$?; echo '@@docs-test {index}@@'; (exit $__status)")
        script.append(f"{{ {command}\n}} 2>&1")
    environment = dict(os.environ, PATH=bin_dir + os.pathsep + os.environ["PATH"])
    result = subprocess.run(["bash", "-c", "\n".join(script)], cwd=scratch, env=environment,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    outputs, current = [], None
    for line in result.stdout.replace(scratch + "/tmp/", "/tmp/").split("\n"):
        if re.fullmatch(r"@@docs-test \d+@@", line):
            current = []
            outputs.append(current)
        elif current is not None:
            current.append(line.rstrip())
    for output in outputs:
        while output and not output[-1]:
            output.pop()
    return outputs


def main(arguments):
    listing = "--list" in arguments
    arguments = [a for a in arguments if a != "--list"]
    source, bin_dir = os.path.abspath(arguments[0]), os.path.abspath(arguments[1])
    files = arguments[2:] or [os.path.join(source, "README.md")] + sorted(
        glob.glob(os.path.join(source, "docs", "*.md")))
    ran = skipped = failed = commands_run = 0
    for path in files:
        found = blocks(path)
        if not found:
            continue
        name = os.path.relpath(path, source)
        scratch = None if listing else scratch_for(source, bin_dir)
        try:
            for start, info, marker, reason, body in found:
                if marker == "requires" and not shutil.which(reason):
                    marker, reason = "skip", f"{reason} is not on PATH"
                if marker == "skip":
                    skipped += 1
                    print(f"{name}:{start}: not run: {reason or '(no reason given)'}")
                    if not reason:
                        failed += 1
                    continue
                pairs = commands(body)
                ran += 1
                commands_run += len(pairs)
                if listing:
                    print(f"{name}:{start}: {len(pairs)} command(s)")
                    continue
                outputs = run_block(pairs, scratch, bin_dir)
                for (command, expected), actual in zip(pairs, outputs):
                    if marker == "no-output" or matches(expected, actual):
                        continue
                    failed += 1
                    print(f"{name}:{start}: $ {command}\n  expected:")
                    print("\n".join("    " + line for line in expected) or "    (nothing)")
                    print("  got:")
                    print("\n".join("    " + line for line in actual) or "    (nothing)")
        finally:
            if scratch:
                shutil.rmtree(scratch, ignore_errors=True)
    print(f"docs test: {ran + skipped} shell blocks: {ran} run ({commands_run} commands), "
          f"{skipped} not run (illustrative, with reasons); {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
