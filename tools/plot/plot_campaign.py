"""A property campaign: a row per property of DIR/summary.json with its success probability and
confidence interval, coloured by the verdict of its requirement (whose threshold is drawn across
the row); below, for each property whose trials in DIR/trials.jsonl report robustness values as
details.robustness = {"<property>": rho, ...}, the distribution of rho. The figure grows with
the properties and their names, so every label keeps its size.

Usage: plot_campaign.py DIR --output CAMPAIGN.png [--title TEXT] [--svg]
"""
import argparse
import json
import os

import plot_common as common
from plot_common import pyplot
from matplotlib.font_manager import FontProperties
from matplotlib.lines import Line2D
from matplotlib.textpath import TextToPath
VERDICT_COLOURS = {"met": "#2ca02c", "violated": "#d62728", "undecided": "#ff7f0e"}
NO_REQUIREMENT = "#1f77b4"
INDICATOR = "#7f7f7f"  # outcome.*: how trials ended, not something that should hold
WIDTH_INCHES = 12  # at least; wider when property names are long
PROBABILITY_AXIS_INCHES = 6.0  # at least, between the names and the counts
ROW_INCHES = 0.3  # a property's row: its name in 10 pt with room to spare
HISTOGRAM_INCHES = 2.1  # a line of robustness panels, their titles and axis labels included
HISTOGRAM_COLUMNS = 4  # at most; fewer when the names in the panels' titles are long


def text_inches(text, points):
    """How wide `text` is drawn at `points` size, to size the margins before drawing."""
    width, _, _ = TextToPath().get_text_width_height_descent(text, FontProperties(size=points),
                                                             ismath=False)
    return width / 72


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


def read_requirements(summary, path):
    """{property: [(comparison, threshold, verdict), ...]} from the summary's requirements."""
    found = {}
    for i, requirement in enumerate(summary.get("requirements", [])):
        where = f"requirements[{i}]"
        bound = "at_least" if "at_least" in requirement else "at_most"
        found.setdefault(common.field(requirement, "property", (str,), path, where), []).append(
            ("≥" if bound == "at_least" else "≤",
             common.field(requirement, bound, (int, float), path, where),
             common.field(requirement, "verdict", (str,), path, where)))
    return found


def colour(row, requirements):
    """A property's colour: its requirement's verdict (the worst of several), else its kind."""
    verdicts = [verdict for _, _, verdict in requirements.get(row["name"], [])]
    for verdict in ("violated", "undecided", "met"):
        if verdict in verdicts:
            return VERDICT_COLOURS[verdict]
    return INDICATOR if row["name"].startswith("outcome.") else NO_REQUIREMENT


def right_label_texts(rows, requirements):
    """Each property's successes/trials, then each requirement on it and its verdict."""
    return ["  ".join([f"{row['successes']}/{row['trials']}"] +
                      [f"{comparison} {threshold:g}: {verdict}"
                       for comparison, threshold, verdict in requirements.get(row["name"], [])])
            for row in rows]


def plot_probabilities(axis, rows, requirements, confidence):
    """A row per property, first on top: the estimate and its interval on [0, 1], each
    requirement's threshold as a bar across the row; successes/trials and the verdicts on the
    right, so no number is drawn over an interval."""
    for position, row in enumerate(rows):
        if position % 2:
            axis.axhspan(position - 0.5, position + 0.5, color="#f2f2f2", zorder=0)
        shade = colour(row, requirements)
        axis.errorbar(row["estimate"], position,
                      xerr=[[row["estimate"] - row["lower"]], [row["upper"] - row["estimate"]]],
                      fmt="o", color=shade, markersize=6, capsize=4, linewidth=1.8, zorder=3)
        for _, threshold, verdict in requirements.get(row["name"], []):
            axis.plot([threshold, threshold], [position - 0.4, position + 0.4],
                      color=VERDICT_COLOURS.get(verdict, "black"), linewidth=2.5, zorder=2)
    positions = list(range(len(rows)))
    axis.set_yticks(positions, [row["name"] for row in rows])
    axis.set_ylim(len(rows) - 0.5, -0.5)
    axis.set_xlim(-0.02, 1.02)  # room for the dot of an estimate at 0 or 1
    indicators = any(row["name"].startswith("outcome.") for row in rows)
    axis.set_xlabel("probability that the property holds" +
                    (" (outcome.*: that a trial ended so)" if indicators else "") +
                    f", with its {100 * confidence:g} % Clopper-Pearson interval")
    axis.grid(axis="x", alpha=0.4)
    right = axis.twinx()
    right.set_ylim(axis.get_ylim())
    right.set_yticks(positions, right_label_texts(rows, requirements))
    right.tick_params(axis="y", length=0)
    for label, row in zip(right.get_yticklabels(), rows):
        if row["name"] in requirements:
            label.set_color(colour(row, requirements))


def legend_handles(rows, requirements):
    """What the colours mean, only for those drawn."""
    shown = {colour(row, requirements) for row in rows}
    meanings = [(VERDICT_COLOURS[v], v) for v in ("met", "violated", "undecided")]
    meanings += [(NO_REQUIREMENT, "no requirement"), (INDICATOR, "indicator (outcome.*)")]
    handles = [Line2D([], [], color=c, marker="o", linewidth=1.8, label=label)
               for c, label in meanings if c in shown]
    if requirements:
        handles.append(Line2D([], [], color="black", marker="|", markersize=14, linestyle="none",
                              markeredgewidth=2.5, label="threshold"))
    return handles


def plot_robustness(axis, name, values):
    """A histogram of one property's robustness; properties have their own units and scales."""
    axis.set_title(name, fontsize=9)
    held = [v for v in values if v > 0]
    failed = [v for v in values if v <= 0]
    axis.hist([held, failed], bins=20, stacked=True, color=[NO_REQUIREMENT, "#d62728"])
    axis.axvline(0, color="black", linewidth=1)
    axis.tick_params(labelsize=8)
    axis.set_ylabel("trials", fontsize=8)
    axis.grid(axis="x", alpha=0.3)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("directory")
    parser.add_argument("--output", required=True)
    parser.add_argument("--title")
    parser.add_argument("--svg", action="store_true")
    arguments = parser.parse_args()

    summary_path = os.path.join(arguments.directory, "summary.json")
    summary, rows = read_summary(summary_path)
    requirements = read_requirements(summary, summary_path)
    robustness = read_robustness(os.path.join(arguments.directory, "trials.jsonl"))
    robust_rows = [row for row in rows if robustness.get(row["name"])]

    # Every size follows from what is drawn: the names and counts beside the axis, a row per
    # property, a panel per property that recorded robustness, as many to a line as their
    # titles leave room for.
    widest = max(text_inches(row["name"], 10) for row in rows)
    widest_right = max(text_inches(text, 10) for text in right_label_texts(rows, requirements))
    width_inches = max(WIDTH_INCHES, PROBABILITY_AXIS_INCHES + widest + widest_right + 0.8)
    header_inches, footer_inches = 1.1, 0.7
    probability_inches = header_inches + ROW_INCHES * len(rows) + footer_inches
    title_inches = max((text_inches(row["name"], 9) for row in robust_rows), default=0)
    columns = max(1, min(HISTOGRAM_COLUMNS, int(width_inches / (title_inches + 0.6))))
    lines = -(-len(robust_rows) // columns)
    robustness_inches = 0.5 + HISTOGRAM_INCHES * lines if robust_rows else 0.0
    figure = pyplot.figure(figsize=(width_inches, probability_inches + robustness_inches),
                           layout="constrained")
    if robust_rows:
        top, bottom = figure.subfigures(2, 1, height_ratios=[probability_inches,
                                                              robustness_inches])
    else:
        top, bottom = figure, None
    axis = top.add_subplot()
    plot_probabilities(axis, rows, requirements, summary.get("confidence", 0.95))
    handles = legend_handles(rows, requirements)
    axis.legend(handles=handles, loc="lower center", bbox_to_anchor=(0.5, 1.0),
                ncol=len(handles) if len(handles) <= 4 else 3, fontsize=9, frameon=False)
    if bottom:
        for i, row in enumerate(robust_rows):
            plot_robustness(bottom.add_subplot(lines, columns, i + 1), row["name"],
                            robustness[row["name"]])
        bottom.suptitle(f"Robustness ρ over the trials, each property in its own units "
                        f"(blue: ρ > 0, it held; red: ρ ≤ 0, it failed): "
                        f"{len(robust_rows)} of {len(rows)} properties record it", fontsize=11)
    title = arguments.title or f"Campaign '{summary.get('fingerprint', arguments.directory)}'"
    trials = f"{summary.get('trials', '?')} trials"
    plan = summary["plan"].get("description", "") if isinstance(summary.get("plan"), dict) else ""
    top.suptitle(f"{title}: {trials}" + (f" ({plan})" if plan and plan != trials else ""),
                 fontsize=13)
    common.save(figure, arguments.output, arguments.svg)


if __name__ == "__main__":
    common.run(main)
