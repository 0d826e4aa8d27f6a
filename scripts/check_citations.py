#!/usr/bin/env python3
"""Fails when a tracked file cites material that is not in the repository.

What the project needs from outside sources is written into docs/ (docs/model.md, docs/wam4.md)
with the public source named there; no file may point at a reference folder beside the
repository or at a path on a developer's machine.

Usage: check_citations.py [ROOT]   (ROOT: the git checkout, default: this script's parent folder)
"""
import pathlib
import re
import subprocess
import sys

FORBIDDEN = re.compile(
    r"MODEL\.md|DESIGN\.md|\.\./shared|(?<![\w.])shared/seed|"
    r"(?<![\w.])/(?:work|home|root|Users)/[\w.-]+")
SELF = pathlib.PurePosixPath("scripts/check_citations.py")


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parent.parent)
    files = subprocess.run(["git", "-C", str(root), "ls-files", "-z"], check=True,
                           capture_output=True).stdout.decode().split("\0")
    problems = []
    for name in filter(None, files):
        if pathlib.PurePosixPath(name) == SELF:
            continue
        path = root / name
        try:
            text = path.read_text()
        except (UnicodeDecodeError, FileNotFoundError, IsADirectoryError):
            continue  # binary files (images) cite nothing
        for number, line in enumerate(text.splitlines(), 1):
            match = FORBIDDEN.search(line)
            if match:
                problems.append(f"{name}:{number}: cites '{match.group(0)}', which is not in the "
                                f"repository (write what is needed into docs/ and name its public source)")
    for problem in problems:
        print(problem)
    if problems:
        print(f"check_citations: {len(problems)} citation(s) of material outside the repository")
        return 1
    print(f"check_citations: {len([f for f in files if f])} tracked files cite nothing outside the repository")
    return 0


if __name__ == "__main__":
    sys.exit(main())
