"""The paper's Fig. 14: mean MAP error percentage against object mass, one line per scenario,
with the confidence interval of the mean as error bars. Several fig14.json files (other plants
or estimators) share one figure: colour is the scenario, marker and line style the file.

Usage: plot_fig14.py FIG14.json [MORE.json ...] --output FIG14.png [--title TEXT] [--svg]
"""
import argparse
import os

import plot_common as common
from plot_common import pyplot
from matplotlib.lines import Line2D

SCENARIO_COLOURS = {"transfer": "#1f77b4", "missed": "#d62728", "stuck": "#2ca02c",
                    "slipped": "#9467bd"}
SERIES_STYLES = [("o", "-"), ("s", "--"), ("^", ":"), ("D", "-.")]
SIZE_INCHES = (10, 6.5)


def read_cells(path):
    data = common.read_json(path)
    cells = common.field(data, "cells", (list,), path, "top level")
    if not cells:
        raise common.InputError(path, "'cells' is empty")
    parsed = []
    for i, cell in enumerate(cells):
        where = f"cells[{i}]"
        interval = common.field(cell, "interval", (list,), path, where)
        if len(interval) != 2 or not all(isinstance(v, (int, float)) for v in interval):
            raise common.InputError(path, f"{where}: 'interval' must be [low, high]")
        parsed.append({"scenario": common.field(cell, "scenario", (str,), path, where),
                       "mass_kg": common.field(cell, "mass_kg", (int, float), path, where),
                       "mean": common.field(cell, "mean_error_percent", (int, float), path, where),
                       # A percentage's interval stays in [0, 100] (a Student-t interval
                       # over few trials reaches outside it).
                       "interval": [min(max(v, 0.0), 100.0) for v in interval]})
    return data, parsed


def series_label(data, path):
    """'<plant> plant, <estimator>' from the JSON (k for k-best), else the file name."""
    plant, estimator = data.get("plant"), data.get("estimator")
    if not plant and not estimator:
        return os.path.basename(path)
    label = ", ".join(part for part in (plant and f"{plant} plant", estimator) if part)
    if estimator == "kbest" and "k" in data:
        label += f" (k = {data['k']})"
    return label


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("inputs", nargs="+")
    parser.add_argument("--output", required=True)
    parser.add_argument("--title")
    parser.add_argument("--svg", action="store_true")
    arguments = parser.parse_args()

    series = []
    for path in arguments.inputs:
        data, cells = read_cells(path)
        series.append((series_label(data, path), data, cells))
    labels = [label for label, _, _ in series]
    if len(set(labels)) < len(labels):  # same plant and estimator twice: tell them apart
        series = [(f"{label} [{os.path.basename(path)}]", data, cells)
                  for (label, data, cells), path in zip(series, arguments.inputs)]

    figure, axis = pyplot.subplots(figsize=SIZE_INCHES, layout="constrained")
    masses = sorted({cell["mass_kg"] for _, _, cells in series for cell in cells})
    spacing = min((b - a for a, b in zip(masses, masses[1:])), default=1.0)
    scenarios = list(dict.fromkeys(c["scenario"] for _, _, cells in series for c in cells))
    lines = len(series) * len(scenarios)
    for s, (label, data, cells) in enumerate(series):
        marker, line_style = SERIES_STYLES[s % len(SERIES_STYLES)]
        for c, scenario in enumerate(scenarios):
            points = sorted((cell for cell in cells if cell["scenario"] == scenario),
                            key=lambda cell: cell["mass_kg"])
            if not points:
                continue
            # Side by side around each mass, so the error bars do not hide one another.
            offset = ((s * len(scenarios) + c) - (lines - 1) / 2) * spacing * 0.25 / lines
            means = [p["mean"] for p in points]
            axis.errorbar([p["mass_kg"] + offset for p in points], means,
                          yerr=[[m - p["interval"][0] for m, p in zip(means, points)],
                                [p["interval"][1] - m for m, p in zip(means, points)]],
                          color=SCENARIO_COLOURS.get(scenario), marker=marker,
                          linestyle=line_style, linewidth=1.6, markersize=7, capsize=4,
                          label=scenario if s == 0 else None)
    axis.set_xticks(masses, [f"{m:.3f}" for m in masses])
    axis.set_xlabel("object mass [kg]")
    axis.set_ylabel("steps with MAP mode ≠ true mode [%]")
    axis.set_ylim(bottom=0)
    axis.grid(alpha=0.3)
    scenario_legend = axis.legend(loc="upper right", fontsize=10, title="scenario")
    if len(series) == 1:
        scenario_legend.set_title(f"scenario ({series[0][0]})")
    else:  # a second legend for what marker and line style stand for
        axis.add_artist(scenario_legend)
        handles = [Line2D([], [], color="black", marker=SERIES_STYLES[i % len(SERIES_STYLES)][0],
                          linestyle=SERIES_STYLES[i % len(SERIES_STYLES)][1], label=label)
                   for i, (label, _, _) in enumerate(series)]
        axis.legend(handles=handles, loc="upper center", fontsize=10)
    trials = " / ".join(dict.fromkeys(str(d.get("trials_per_cell", "?")) for _, d, _ in series))
    confidence = " / ".join(dict.fromkeys(f"{100 * d.get('confidence', 0.95):g}"
                                          for _, d, _ in series))
    detail = f"mean of {trials} trials per point, {confidence} % confidence interval"
    title = arguments.title or "Hybrid estimation error against object mass (Fig. 14)"
    axis.set_title(f"{title}\n{detail}", fontsize=13)
    common.save(figure, arguments.output, arguments.svg)


if __name__ == "__main__":
    common.run(main)
