"""What every handover plot script shares: clear input errors, readers, and atomic saving.

Errors name the file (and line and column where there is one) and end the script with exit
code 2; the `handover plot` CLI relays the message.
"""
import csv
import json
import os
import sys

EXIT_FAILURE = 2
DPI = 100  # figure sizes are given in inches; pixels = inches * DPI

# Colours shared by every figure, so a mode looks the same everywhere.
MODE_COLOURS = {"empty": "#9e9e9e", "WAM2": "#1f77b4", "both": "#ff7f0e"}
DEFAULT_MODES = ["empty", "WAM2", "both"]


class InputError(Exception):
    """A malformed input; the message already says where."""

    def __init__(self, path, message, line=None, column=None):
        where = str(path) + (f":{line}" if line is not None else "")
        field = f"column '{column}': " if column is not None else ""
        super().__init__(f"{where}: {field}{message}")


def fail(message):
    print(message, file=sys.stderr)
    sys.exit(EXIT_FAILURE)


# Checked on import, before a script touches either: a missing one is one clear message.
try:
    import matplotlib

    matplotlib.use("Agg")  # no display: render to files only
    import matplotlib.pyplot as pyplot
    import numpy
except ImportError as import_error:
    fail(f"matplotlib is not available to {sys.executable} ({import_error}); "
         "install it (Debian: apt-get install python3-matplotlib)")


def run(main):
    """Runs a script's main(), turning input errors into one message and a non-zero exit."""
    try:
        main()
    except InputError as error:
        fail(str(error))
    except OSError as error:
        fail(f"{error.filename or 'output'}: {error.strerror}")


class Table:
    """A CSV file's columns by name, with the file line of each row for error messages."""

    def __init__(self, path, required_columns):
        self.path = path
        try:
            self._read(required_columns)
        except (UnicodeDecodeError, csv.Error) as error:
            raise InputError(path, f"not a CSV text file ({error})")

    def _read(self, required_columns):
        path = self.path
        with open(path, newline="", encoding="utf-8") as file:
            # Leading '#' lines carry what the trace was made with (docs/traces.md).
            lines = file.read().splitlines(keepends=True)
            skipped = 0
            self.metadata = {}
            while skipped < len(lines) and lines[skipped].startswith("#"):
                key, colon, value = lines[skipped][1:].strip().partition(": ")
                if colon and key and " " not in key:
                    self.metadata[key] = value
                skipped += 1
            reader = csv.reader(lines[skipped:])
            header = next(reader, None)
            if not header:
                raise InputError(path, "empty file; expected a CSV header", line=1)
            self.header = [name.strip() for name in header]
            missing = [name for name in required_columns if name not in self.header]
            if missing:
                raise InputError(path, "missing column(s) " + ", ".join(missing),
                                 line=skipped + 1)
            self.rows = []
            self.lines = []
            for row in reader:
                if not row:
                    continue
                if len(row) != len(self.header):
                    raise InputError(path, f"{len(row)} fields, but the header has "
                                     f"{len(self.header)}", line=skipped + reader.line_num)
                self.rows.append(row)
                self.lines.append(skipped + reader.line_num)
        if not self.rows:
            raise InputError(path, "no data rows")

    def text(self, column):
        index = self.header.index(column)
        return [row[index].strip() for row in self.rows]

    def numbers(self, column):
        values = []
        for text, line in zip(self.text(column), self.lines):
            try:
                values.append(float(text))
            except ValueError:
                raise InputError(self.path, f"expected a number, got '{text}'", line, column)
        return values

    def choices(self, column, allowed, optional=False):
        """A text column whose values must be in `allowed` (or empty when `optional`)."""
        values = self.text(column)
        for text, line in zip(values, self.lines):
            if text in allowed or (optional and text == ""):
                continue
            raise InputError(self.path, f"unknown value '{text}'; expected one of "
                             + ", ".join(allowed), line, column)
        return values


def read_json(path):
    try:
        with open(path, encoding="utf-8") as file:
            return json.load(file)
    except json.JSONDecodeError as error:
        raise InputError(path, f"not valid JSON: {error.msg}", line=error.lineno)
    except UnicodeDecodeError as error:
        raise InputError(path, f"not a JSON text file ({error})")


def field(value, key, kinds, path, where):
    """value[key], which must exist and be of one of `kinds`; `where` names the enclosing part."""
    if not isinstance(value, dict) or key not in value:
        raise InputError(path, f"{where}: missing '{key}'")
    found = value[key]
    # bool is an int in Python, but never a valid number here.
    if (isinstance(found, bool) and bool not in kinds) or not isinstance(found, kinds):
        names = " or ".join(kind.__name__ for kind in kinds)
        raise InputError(path, f"{where}: '{key}' must be {names}")
    return found


def save(figure, output, svg):
    """Writes the PNG (and the SVG beside it) under a temporary name, then renames into place,
    so a failed run never leaves a half-written image."""
    targets = [(output, "png")]
    if svg:
        targets.append((os.path.splitext(output)[0] + ".svg", "svg"))
    for path, kind in targets:
        temporary = f"{path}.{os.getpid()}.tmp"
        try:
            figure.savefig(temporary, format=kind, dpi=DPI)
            os.replace(temporary, path)
        finally:
            if os.path.exists(temporary):
                os.remove(temporary)
