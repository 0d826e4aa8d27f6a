"""One hand-over run in the layout of the paper's Figs. 4-7.

Top: WAM2's observed endpoint position per axis with the set points x_d1 and x_d2. Middle: the
hand commands, one bar per command window. Bottom: the true mode and, given estimates, the MAP
mode with the mode probabilities as a stacked band.

Usage: plot_run.py TRACE.csv [ESTIMATES.csv] --output RUN.png [--title TEXT] [--svg]
"""
import argparse
import os

import plot_common as common
from plot_common import numpy, pyplot

AXES = ["x", "y", "z"]
COMMANDS = ["WAM1-OPEN", "WAM1-CLOSE", "WAM2-OPEN", "WAM2-CLOSE"]
COMMAND_COLOURS = {"WAM1-OPEN": "#2ca02c", "WAM1-CLOSE": "#98df8a",
                   "WAM2-OPEN": "#d62728", "WAM2-CLOSE": "#ff9896"}
TRACE_COLUMNS = (["time"] + [f"pos_{a}" for a in AXES] + [f"xd1_{a}" for a in AXES]
                 + [f"xd2_{a}" for a in AXES] + ["command", "mode"])
SIZE_INCHES = (12, 12)
# Legends sit above their panel's right end: every corner of a panel holds data in some run.
LEGEND_ABOVE = {"loc": "lower right", "bbox_to_anchor": (1, 1), "ncol": 3, "fontsize": 9,
                "frameon": False, "borderaxespad": 0.2}


def online_estimates(table, modes):
    """The estimate a trace recorded with the estimator in the loop carries (map_mode_index and
    p_<mode> columns), in read_estimates' form; None when it carries none."""
    if "map_mode_index" not in table.header or any(f"p_{m}" not in table.header for m in modes):
        return None
    indices = table.numbers("map_mode_index")
    for index, line in zip(indices, table.lines):
        if index not in range(len(modes)):
            raise common.InputError(table.path, f"map_mode_index {index} is not a mode index",
                                    line, "map_mode_index")
    return {"time": numpy.array(table.numbers("time")),
            "map_mode": [modes[int(index)] for index in indices],
            "modes": modes,
            "probabilities": numpy.array([table.numbers(f"p_{m}") for m in modes])}


def read_trace(path, modes):
    table = common.Table(path, TRACE_COLUMNS)
    time = numpy.array(table.numbers("time"))
    if numpy.any(numpy.diff(time) <= 0):
        raise common.InputError(path, "times must increase strictly", column="time")
    trace = {"time": time,
             "command": table.choices("command", COMMANDS, optional=True),
             "mode": table.choices("mode", modes, optional=True)}
    for prefix in ("pos", "xd1", "xd2"):
        for axis in AXES:
            trace[f"{prefix}_{axis}"] = numpy.array(table.numbers(f"{prefix}_{axis}"))
    trace["metadata"] = table.metadata
    trace["online_estimates"] = online_estimates(table, modes)
    return trace


def read_estimates(path):
    table = common.Table(path, ["time", "map_mode"])
    modes = [name[2:] for name in table.header if name.startswith("p_")]
    if not modes:
        raise common.InputError(path, "no mode probability columns (p_<mode>)", line=1)
    probabilities = numpy.array([table.numbers(f"p_{mode}") for mode in modes])
    return {"time": numpy.array(table.numbers("time")),
            "map_mode": table.choices("map_mode", modes),
            "modes": modes,
            "probabilities": probabilities}


def command_windows(time, commands):
    """(command, start, duration) for each run of samples carrying the same command."""
    period = numpy.median(numpy.diff(time)) if len(time) > 1 else 0.1
    windows = []
    for i, command in enumerate(commands):
        if not command:
            continue
        if windows and windows[-1][0] == command and commands[i - 1] == command:
            windows[-1][2] = time[i] + period - windows[-1][1]
        else:
            windows.append([command, time[i], period])
    return windows


def plot_positions(axes, trace):
    for axis_name, axis in zip(AXES, axes):
        axis.plot(trace["time"], trace[f"xd1_{axis_name}"], color="#2ca02c", linestyle="--",
                  linewidth=1.4, label="$x_{d1}$ (WAM1 set point)")
        axis.plot(trace["time"], trace[f"xd2_{axis_name}"], color="#d62728", linestyle=":",
                  linewidth=1.8, label="$x_{d2}$ (WAM2 set point)")
        axis.plot(trace["time"], trace[f"pos_{axis_name}"], color="black", linewidth=1.1,
                  label="$x$ (WAM2 observed)")
        axis.set_ylabel(f"{axis_name} [m]")
        axis.grid(alpha=0.3)
    axes[0].legend(**LEGEND_ABOVE)


def plot_commands(axis, trace):
    for command, start, duration in command_windows(trace["time"], trace["command"]):
        axis.broken_barh([(start, duration)], (COMMANDS.index(command) - 0.35, 0.7),
                         color=COMMAND_COLOURS[command])
    axis.set_yticks(range(len(COMMANDS)), COMMANDS, fontsize=9)
    axis.set_ylim(-0.6, len(COMMANDS) - 0.4)
    axis.set_ylabel("hand command")
    axis.grid(axis="x", alpha=0.3)


def true_mode_at(trace, times):
    """The trace's true mode at each of `times` (the sample at or before it), '' if unknown."""
    rows = numpy.clip(numpy.searchsorted(trace["time"], times, side="right") - 1, 0, None)
    return [trace["mode"][row] for row in rows]


def plot_modes(axis, trace, estimates, modes):
    level = {mode: i for i, mode in enumerate(modes)}
    if any(trace["mode"]):
        known = [m != "" for m in trace["mode"]]
        true_levels = [level[m] if k else numpy.nan for m, k in zip(trace["mode"], known)]
        axis.step(trace["time"], true_levels, where="post", color="#bbbbbb", linewidth=6,
                  solid_capstyle="butt", label="true mode")
    if estimates:
        axis.step(estimates["time"], [level[m] for m in estimates["map_mode"]], where="post",
                  color="black", linewidth=1.5, label="MAP mode")
        if any(trace["mode"]):
            time = estimates["time"]
            period = numpy.median(numpy.diff(time)) if len(time) > 1 else 0.1
            ends = numpy.append(time[1:], time[-1] + period)
            true_modes = true_mode_at(trace, time)
            wrong = [(start, end - start) for start, end, t, m in
                     zip(time, ends, true_modes, estimates["map_mode"]) if t != "" and t != m]
            axis.broken_barh(wrong, (-0.5, len(modes)), color="#d62728", alpha=0.4,
                             linewidth=0, label="MAP ≠ true")
    axis.set_yticks(range(len(modes)), modes)
    axis.set_ylim(-0.5, len(modes) - 0.5)
    axis.set_ylabel("grasp mode")
    axis.grid(axis="x", alpha=0.3)
    axis.legend(**LEGEND_ABOVE)


def plot_probabilities(axis, estimates):
    colours = [common.MODE_COLOURS.get(m) for m in estimates["modes"]]
    axis.stackplot(estimates["time"], estimates["probabilities"], labels=estimates["modes"],
                   colors=colours, step="post", alpha=0.85)
    axis.set_ylim(0, 1)
    axis.set_ylabel("mode probability")
    axis.legend(**LEGEND_ABOVE)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("trace")
    parser.add_argument("estimates", nargs="?")
    parser.add_argument("--output", required=True)
    parser.add_argument("--title")
    parser.add_argument("--svg", action="store_true")
    arguments = parser.parse_args()

    estimates = read_estimates(arguments.estimates) if arguments.estimates else None
    modes = estimates["modes"] if estimates else common.DEFAULT_MODES
    trace = read_trace(arguments.trace, modes)
    # Without an est.csv, the estimate the trace carries (recorded online) is drawn.
    if not estimates and trace["online_estimates"]:
        estimates = trace["online_estimates"]

    heights = [1, 1, 1, 0.8]
    if estimates or any(trace["mode"]):
        heights.append(0.8)
    if estimates:
        heights.append(0.7)
    figure, axes = pyplot.subplots(len(heights), 1, sharex=True, figsize=SIZE_INCHES,
                                   gridspec_kw={"height_ratios": heights},
                                   layout="constrained")
    plot_positions(axes[:3], trace)
    plot_commands(axes[3], trace)
    if len(heights) > 4:
        plot_modes(axes[4], trace, estimates, modes)
    if estimates:
        plot_probabilities(axes[5], estimates)
    axes[-1].set_xlabel("time [s]")
    axes[-1].set_xlim(trace["time"][0], trace["time"][-1])
    metadata = trace["metadata"]
    title = arguments.title or os.path.basename(arguments.trace)
    if not arguments.title and "scenario" in metadata and "object_mass_kg" in metadata:
        title += f" ({metadata['scenario']}, {metadata['object_mass_kg']} kg)"
    heading = "Hybrid estimation of WAM2's grasp mode" if estimates else "WAM2's true grasp mode"
    figure.suptitle(f"{heading}: {title}", fontsize=14)
    common.save(figure, arguments.output, arguments.svg)


if __name__ == "__main__":
    common.run(main)
