"""A Bullet run's scene at a few instants, from the frames file of `simulate --frames`.

One column per instant: on top the side view (x-z), below it the top view (x-y), each box
(pads, object, table, floor) drawn as the outline of its eight corners' projection and each arm
as the polyline base, J1..J4, tool. The frame's title gives its time, the true grasp mode and
the hand command in force. Without --times the instants are the ends of the hand commands'
windows (after each hand has acted).

Usage: plot_frames.py FRAMES.json --output STRIP.png [--times 10.5,34.5] [--title TEXT] [--svg]
"""
import argparse
import os

import plot_common as common
from plot_common import numpy, pyplot

PANEL_INCHES = 3.4  # each view's width and height
ARMS = ["wam1", "wam2"]
ARM_COLOURS = {"wam1": "#2ca02c", "wam2": "#1f77b4"}
BOX_COLOURS = {"support": "#ececec", "object": "#8c564b"}
KINDS = ["pad", "object", "support"]
MARGIN_M = 0.08
VIEWS = [("side view", (0, 2), "x [m]", "z [m]"), ("top view", (0, 1), "x [m]", "y [m]")]
SAME_TIME_S = 1e-6


def vector3(value, path, where):
    if (not isinstance(value, list) or len(value) != 3
            or any(isinstance(v, bool) or not isinstance(v, (int, float)) for v in value)):
        raise common.InputError(path, f"{where}: expected 3 numbers")
    return numpy.array(value, dtype=float)


def read_box(box, path, where):
    kind = common.field(box, "kind", (str,), path, where)
    if kind not in KINDS:
        raise common.InputError(path, f"{where}: unknown kind '{kind}'; expected one of "
                                + ", ".join(KINDS))
    orientation = common.field(box, "orientation_wxyz", (list,), path, where)
    if len(orientation) != 4:
        raise common.InputError(path, f"{where}: orientation_wxyz needs 4 numbers")
    hand = box.get("hand") if kind == "pad" else None
    if kind == "pad" and hand not in ARMS:
        raise common.InputError(path, f"{where}: a pad's 'hand' must be one of "
                                + ", ".join(ARMS))
    return {"kind": kind, "hand": hand,
            "half_extents": vector3(common.field(box, "half_extents_m", (list,), path, where),
                                    path, f"{where}.half_extents_m"),
            "position": vector3(common.field(box, "position_m", (list,), path, where),
                                path, f"{where}.position_m"),
            "rotation": rotation(vector3(orientation[1:], path, f"{where}.orientation_wxyz"),
                                 orientation[0], path, where)}


def rotation(vector, w, path, where):
    """The rotation matrix of the unit quaternion (w, vector)."""
    if isinstance(w, bool) or not isinstance(w, (int, float)):
        raise common.InputError(path, f"{where}.orientation_wxyz: expected 4 numbers")
    x, y, z = vector
    if abs(w * w + x * x + y * y + z * z - 1.0) > 1e-6:
        raise common.InputError(path, f"{where}.orientation_wxyz: not a unit quaternion")
    return numpy.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def read_frames(path):
    data = common.read_json(path)
    if not isinstance(data, dict) or data.get("format") != "handover-bullet-frames":
        raise common.InputError(path, "not a frames file (format is not "
                                "'handover-bullet-frames'); write one with handover simulate "
                                "--plant bullet --frames")
    frames = []
    for index, frame in enumerate(common.field(data, "frames", (list,), path, "top level")):
        where = f"frames[{index}]"
        arms = common.field(frame, "arms", (dict,), path, where)
        frames.append({
            "time": float(common.field(frame, "time_s", (int, float), path, where)),
            "mode": common.field(frame, "mode", (str,), path, where),
            "command": frame.get("command"),
            "boxes": [read_box(box, path, f"{where}.boxes[{b}]") for b, box in
                      enumerate(common.field(frame, "boxes", (list,), path, where))],
            "arms": {arm: numpy.array([vector3(p, path, f"{where}.arms.{arm}[{i}]") for i, p in
                                       enumerate(common.field(arms, arm, (list,), path,
                                                              f"{where}.arms"))])
                     for arm in ARMS}})
    if not frames:
        raise common.InputError(path, "'frames' is empty")
    times = [frame["time"] for frame in frames]
    if any(later <= earlier for earlier, later in zip(times, times[1:])):
        raise common.InputError(path, "frame times must increase strictly")
    return frames


def default_times(frames):
    """The last frame of each run of frames under one hand command: the end of its window."""
    times = [frame["time"] for frame, after in zip(frames, frames[1:] + [None])
             if frame["command"] and (after is None or after["command"] != frame["command"])]
    return times or [frames[0]["time"], frames[-1]["time"]]


def parse_times(text):
    try:
        return [float(part) for part in text.split(",")]
    except ValueError:
        common.fail(f"--times: expected numbers separated by commas, got '{text}'")


def frames_at(frames, times, path):
    first, last = frames[0]["time"], frames[-1]["time"]
    chosen = []
    for time in times:
        if not first - SAME_TIME_S <= time <= last + SAME_TIME_S:
            raise common.InputError(path, f"time {time:g} s is outside the run "
                                    f"({first:g} to {last:g} s)")
        chosen.append(min(frames, key=lambda frame: abs(frame["time"] - time)))
    return chosen


def corners(box):
    signs = numpy.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    return box["position"] + (signs * box["half_extents"]) @ box["rotation"].T


def convex_hull(points):
    """The hull's vertices in order (Andrew's monotone chain)."""
    points = sorted(map(tuple, points))

    def turns_left(a, b, c):
        return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) > 0

    def half(sequence):
        hull = []
        for point in sequence:
            while len(hull) >= 2 and not turns_left(hull[-2], hull[-1], point):
                hull.pop()
            hull.append(point)
        return hull[:-1]

    return half(points) + half(reversed(points))


def limits(frames, axes):
    """One window for every frame: the arms, pads and object with a margin (not the floor)."""
    points = numpy.vstack([frame["arms"][arm] for frame in frames for arm in ARMS]
                          + [corners(box) for frame in frames for box in frame["boxes"]
                             if box["kind"] != "support"])[:, axes]
    low, high = points.min(axis=0) - MARGIN_M, points.max(axis=0) + MARGIN_M
    centre, half = (low + high) / 2, (high - low).max() / 2
    return [(centre[i] - half, centre[i] + half) for i in range(2)]


def draw(axis, frame, axes):
    # Supports first, the largest (the floor) first of all, then the object, then the pads.
    order = sorted(frame["boxes"], key=lambda box: (-KINDS.index(box["kind"]),
                                                    -numpy.prod(box["half_extents"])))
    for box in order:
        colour = ARM_COLOURS[box["hand"]] if box["kind"] == "pad" else BOX_COLOURS[box["kind"]]
        edge = "#969696" if box["kind"] == "support" else "black"
        outline = convex_hull(corners(box)[:, axes])
        axis.add_patch(pyplot.Polygon(outline, closed=True, facecolor=colour, edgecolor=edge,
                                      linewidth=0.8))
    for arm in ARMS:
        chain = frame["arms"][arm][:, axes]
        axis.plot(chain[:, 0], chain[:, 1], "-o", color=ARM_COLOURS[arm], markersize=3,
                  linewidth=2, label=arm.upper())


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("frames")
    parser.add_argument("--output", required=True)
    parser.add_argument("--times")
    parser.add_argument("--title")
    parser.add_argument("--svg", action="store_true")
    arguments = parser.parse_args()

    frames = read_frames(arguments.frames)
    times = parse_times(arguments.times) if arguments.times else default_times(frames)
    chosen = frames_at(frames, times, arguments.frames)
    figure, panels = pyplot.subplots(len(VIEWS), len(chosen), squeeze=False, layout="constrained",
                                     figsize=(PANEL_INCHES * len(chosen),
                                              PANEL_INCHES * len(VIEWS) + 0.4))
    for row, (name, axes, xlabel, ylabel) in enumerate(VIEWS):
        window = limits(chosen, list(axes))
        for column, frame in enumerate(chosen):
            axis = panels[row][column]
            draw(axis, frame, list(axes))
            axis.set_xlim(*window[0])
            axis.set_ylim(*window[1])
            axis.set_aspect("equal")
            axis.set_xlabel(xlabel)
            axis.set_ylabel(f"{ylabel} ({name})")
            if row == 0:
                command = f", {frame['command']}" if frame["command"] else ""
                axis.set_title(f"t = {frame['time']:.1f} s: {frame['mode']}{command}",
                               fontsize=10)
    panels[0][0].legend(loc="upper left", fontsize=8)
    title = arguments.title or os.path.basename(arguments.frames)
    figure.suptitle(f"Bullet run: {title} (each title: time, WAM2's true grasp mode, the hand "
                    "command in force)", fontsize=11)
    common.save(figure, arguments.output, arguments.svg)


if __name__ == "__main__":
    common.run(main)
