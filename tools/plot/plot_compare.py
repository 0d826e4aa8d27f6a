"""Two recordings of one task, aligned in time: `handover compare --plot`.

Per axis x, y, z (rows): left, WAM2's observed endpoint position in both traces; right, the
difference second - first in mm. The first trace's true mode segments (or the second's, when
the first has none) are shaded in every panel; the lag and its correlation are in the title.
Both inputs are traces on the same times (the compare command writes them aligned).

Usage: plot_compare.py FIRST.csv SECOND.csv --output CMP.png --lag S --lag-signal NAME
       --correlation R [--first-name NAME] [--second-name NAME] [--title TEXT] [--svg]
"""
import argparse

import plot_common as common
from plot_common import numpy, pyplot

AXES = ["x", "y", "z"]
COLUMNS = ["time"] + [f"pos_{a}" for a in AXES] + ["mode"]
SIZE_INCHES = (14, 9)
FIRST_COLOUR = "#1f77b4"
SECOND_COLOUR = "#d62728"
TIME_TOLERANCE_S = 1e-9


def read_trace(path):
    table = common.Table(path, COLUMNS)
    trace = {"time": numpy.array(table.numbers("time")),
             "mode": table.choices("mode", common.DEFAULT_MODES, optional=True)}
    for axis in AXES:
        trace[axis] = numpy.array(table.numbers(f"pos_{axis}"))
    return trace


def mode_segments(time, modes):
    """(mode, start, end) for each run of samples with the same known mode."""
    period = numpy.median(numpy.diff(time)) if len(time) > 1 else 0.1
    segments = []
    for i, mode in enumerate(modes):
        end = time[i + 1] if i + 1 < len(time) else time[i] + period
        if segments and segments[-1][0] == mode and modes[i - 1] == mode:
            segments[-1][2] = end
        elif mode:
            segments.append([mode, time[i], end])
    return segments


def shade(axis, segments):
    for mode, start, end in segments:
        axis.axvspan(start, end, color=common.MODE_COLOURS[mode], alpha=0.15, linewidth=0)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("first")
    parser.add_argument("second")
    parser.add_argument("--output", required=True)
    parser.add_argument("--title")
    parser.add_argument("--svg", action="store_true")
    parser.add_argument("--lag", type=float, required=True)
    parser.add_argument("--lag-signal", required=True)
    parser.add_argument("--correlation", type=float, required=True)
    parser.add_argument("--first-name")
    parser.add_argument("--second-name")
    arguments = parser.parse_args()

    first = read_trace(arguments.first)
    second = read_trace(arguments.second)
    if len(first["time"]) != len(second["time"]) or numpy.any(
            numpy.abs(first["time"] - second["time"]) > TIME_TOLERANCE_S):
        raise common.InputError(arguments.second, "its times differ from "
                                f"{arguments.first}'s; give two aligned traces", column="time")
    first_name = arguments.first_name or arguments.first
    second_name = arguments.second_name or arguments.second
    modes_from = first if any(first["mode"]) else second
    segments = mode_segments(modes_from["time"], modes_from["mode"])

    figure, axes = pyplot.subplots(3, 2, sharex=True, figsize=SIZE_INCHES, layout="constrained",
                                   gridspec_kw={"width_ratios": [1.4, 1]})
    time = first["time"]
    for row, axis_name in enumerate(AXES):
        left, right = axes[row]
        shade(left, segments)
        shade(right, segments)
        left.plot(time, first[axis_name], color=FIRST_COLOUR, linewidth=1.2, label=first_name)
        left.plot(time, second[axis_name], color=SECOND_COLOUR, linewidth=1.0, linestyle="--",
                  label=f"{second_name} (shifted by the lag)")
        left.set_ylabel(f"{axis_name} [m]")
        difference_mm = 1000.0 * (second[axis_name] - first[axis_name])
        right.axhline(0.0, color="black", linewidth=0.6)
        right.plot(time, difference_mm, color="black", linewidth=1.0)
        right.set_ylabel(f"Δ{axis_name} [mm]")
        for axis in (left, right):
            axis.grid(alpha=0.3)
    axes[0][0].set_title("observed endpoint position")
    axes[0][1].set_title(f"difference: {second_name} − {first_name}")
    lines, labels = axes[0][0].get_legend_handles_labels()
    shown = [mode for mode in common.DEFAULT_MODES if any(s[0] == mode for s in segments)]
    lines += [pyplot.Rectangle((0, 0), 1, 1, color=common.MODE_COLOURS[mode], alpha=0.3)
              for mode in shown]
    labels += [f"true mode {mode}" for mode in shown]
    axes[0][0].legend(lines, labels, loc="best", fontsize=9, framealpha=0.8)
    for axis in axes[-1]:
        axis.set_xlabel("time [s] (the first trace's clock)")
        axis.set_xlim(time[0], time[-1])
    title = arguments.title or f"{second_name} against {first_name}"
    figure.suptitle(f"{title}: lag {arguments.lag:g} s ({arguments.lag_signal}, correlation "
                    f"{arguments.correlation:.4g})", fontsize=14)
    common.save(figure, arguments.output, arguments.svg)


if __name__ == "__main__":
    common.run(main)
