#!/usr/bin/env python3
"""Fails when a source file includes a header from a layer above its own.

The layers (docs/architecture.md), each allowed to include only itself and those listed:
core <- pha, stl, campaign <- robot <- plants <- simulation <- properties <- tools.
tests/ and bench/ are not checked: a test may drive its layer with data from a layer above (a
plant's runs for the estimator, CVODE as an independent reference) without the library
depending on it.

Usage: check_layers.py [ROOT]   (ROOT: the repository, default: this script's parent folder)
Prints one line per offending include (file:line: ...) and exits 1 if there is any.
"""
import pathlib
import re
import sys

ALLOWED = {
    "core": set(),
    "pha": {"core"},
    "stl": {"core"},
    "campaign": {"core"},
    "robot": {"core", "pha"},
    "plants": {"core", "pha", "robot"},
    "simulation": {"core", "pha", "robot", "plants"},
    "properties": {"core", "pha", "stl", "campaign", "robot", "plants", "simulation"},
}
ALLOWED["tools"] = set(ALLOWED)
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def layer_of(relative: pathlib.PurePosixPath):
    """The layer a file belongs to and the layers it may include, or None if unchecked."""
    layer = relative.parts[0]
    return (layer, ALLOWED[layer] | {layer}) if layer in ALLOWED else None


def check(root: pathlib.Path):
    problems = []
    for path in sorted(root.rglob("*")):
        if path.suffix not in (".hpp", ".cpp", ".h") or not path.is_file():
            continue
        relative = pathlib.PurePosixPath(path.relative_to(root).as_posix())
        rule = layer_of(relative)
        if rule is None:
            continue
        layer, allowed = rule
        for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
            match = INCLUDE.match(line)
            if not match or "/" not in match.group(1):
                continue  # a header beside the file
            target = match.group(1).split("/")[0]
            if target in ALLOWED and target not in allowed:
                problems.append(f"{relative}:{number}: {layer} may not include "
                                f"'{match.group(1)}' ({target} is not below {layer}; "
                                f"see docs/architecture.md)")
    return problems


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parent.parent)
    problems = check(root.resolve())
    for problem in problems:
        print(problem)
    if problems:
        print(f"check_layers: {len(problems)} include(s) against the layer order")
        return 1
    print("check_layers: every include points down the layers")
    return 0


if __name__ == "__main__":
    sys.exit(main())
