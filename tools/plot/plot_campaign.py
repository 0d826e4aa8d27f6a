"""A property campaign: each property's success probability with its confidence interval, from
DIR/summary.json; and, when the trials in DIR/trials.jsonl report robustness values as
details.robustness = {"<property>": rho, ...}, the distribution of rho per property beside it.

Usage: plot_campaign.py DIR --output CAMPAIGN.png [--title TEXT] [--svg]
"""
import argparse
import json
import os

import plot_common as common
from plot_common import pyplot

SIZE_INCHES = (12, 7)


def read_summary(path):
    data = common.read_json(path)
    properties = common.field(data, "properties", (dict,), path, "top level")
    if not properties:
        raise common.InputError(path, "'properties' is empty")
    rows = []
    for name, value in sorted(properties.items()):
        where = f"properties.{name}"
        interval = common.field(value, "interval", (dict,), path, where)
        rows.append({"name": name,
                     "estimate": common.field(value, "estimate", (int, float), path, where),
                     "lower": common.field(interval, "lower", (int, float), path, where),
                     "upper": common.field(interval, "upper", (int, float), path, where),
                     "successes": common.field(value, "successes", (int,), path, where),
                     "trials": common.field(value, "trials", (int,), path, where)})
    return data, rows


def read_robustness(path):
    """{property: [rho, ...]} from the trial log; empty when there is none."""
    robustness = {}
    if not os.path.exists(path):
        return robustness
    with open(path, encoding="utf-8") as file:
        lines = file.read().split("\n")
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            record = json.loads(line)
        except json.JSONDecodeError as error:
            if number == len(lines):  # a last line cut short by a killed run, as the runner does
                break
            raise common.InputError(path, f"not valid JSON: {error.msg}", line=number)
        details = record.get("details") if isinstance(record, dict) else None
        values = details.get("robustness") if isinstance(details, dict) else None
        if values is None:
            continue
        if not isinstance(values, dict):
            raise common.InputError(path, "details.robustness must map property names to "
                                    "numbers", line=number)
        for name, value in values.items():
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise common.InputError(path, f"details.robustness.{name} must be a number",
                                        line=number)
            robustness.setdefault(name, []).append(value)
    return robustness


def plot_probabilities(axis, rows, confidence):
    positions = range(len(rows))
    estimates = [row["estimate"] for row in rows]
    axis.errorbar(estimates, positions,
                  xerr=[[e - row["lower"] for e, row in zip(estimates, rows)],
                        [row["upper"] - e for e, row in zip(estimates, rows)]],
                  fmt="o", color="#1f77b4", markersize=8, capsize=5, linewidth=1.8,
                  label=f"estimate, {100 * confidence:g} % Clopper-Pearson interval")
    for position, row in zip(positions, rows):
        axis.annotate(f"{row['successes']}/{row['trials']}", (row["estimate"], position),
                      xytext=(0, 9), textcoords="offset points", ha="center", fontsize=9)
    axis.set_yticks(list(positions), [row["name"] for row in rows])
    axis.set_ylim(len(rows) - 0.5, -0.5)  # first property on top
    axis.set_xlim(-0.02, 1.02)
    axis.set_xlabel("probability that the property holds")
    axis.grid(axis="x", alpha=0.3)
    axis.legend(loc="lower left", fontsize=9)


def plot_robustness(axis, name, values):
    """A histogram of one property's robustness; properties have their own units and scales."""
    axis.set_title(name, fontsize=9, loc="left")
    if not values:
        axis.text(0.5, 0.5, "no robustness recorded", transform=axis.transAxes, ha="center",
                  va="center", color="#777777")
        axis.set_axis_off()
        return
    below = [v for v in values if v <= 0]
    above = [v for v in values if v > 0]
    axis.hist([above, below], bins=20, stacked=True, color=["#1f77b4", "#d62728"],
              label=["holds (ρ > 0)", "violated (ρ ≤ 0)"])
    axis.axvline(0, color="black", linewidth=1)
    axis.set_ylabel("trials", fontsize=9)
    axis.grid(axis="x", alpha=0.3)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("directory")
    parser.add_argument("--output", required=True)
    parser.add_argument("--title")
    parser.add_argument("--svg", action="store_true")
    arguments = parser.parse_args()

    summary, rows = read_summary(os.path.join(arguments.directory, "summary.json"))
    robustness = read_robustness(os.path.join(arguments.directory, "trials.jsonl"))
    has_robustness = any(robustness.get(row["name"]) for row in rows)

    figure = pyplot.figure(figsize=SIZE_INCHES, layout="constrained")
    if has_robustness:
        # Probabilities on the left; one robustness row per property on the right, level with it.
        grid = figure.add_gridspec(len(rows), 2)
        plot_probabilities(figure.add_subplot(grid[:, 0]), rows, summary.get("confidence", 0.95))
        for i, row in enumerate(rows):
            axis = figure.add_subplot(grid[i, 1])
            plot_robustness(axis, row["name"], robustness.get(row["name"]))
        axis.set_xlabel("robustness ρ over trials (> 0: the property holds)")
        figure.axes[1].legend(loc="best", fontsize=9)
    else:
        plot_probabilities(figure.add_subplot(), rows, summary.get("confidence", 0.95))
    title = arguments.title or f"Campaign '{summary.get('fingerprint', arguments.directory)}'"
    trials = f"{summary.get('trials', '?')} trials"
    plan = summary["plan"].get("description", "") if isinstance(summary.get("plan"), dict) else ""
    figure.suptitle(f"{title}: {trials}" + (f" ({plan})" if plan and plan != trials else ""),
                    fontsize=13)
    common.save(figure, arguments.output, arguments.svg)


if __name__ == "__main__":
    common.run(main)
