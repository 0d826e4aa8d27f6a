#!/usr/bin/env python3
"""Writes to OUT, a line each, for each colour given as RRGGBB the fraction of a PNG's pixels
within 12 of it on every channel, then the fraction of inked pixels (some channel below 200),
then the fraction of inked pixels on the image's edge (a label cut off by the edge inks it):
the tests' own look at what a figure drew, read with matplotlib's PNG reader, not the plotting
code.

Usage: png_colours.py PNG OUT [RRGGBB...]
"""
import sys

import matplotlib.image
import numpy


def main():
    image = numpy.round(matplotlib.image.imread(sys.argv[1])[:, :, :3] * 255).astype(int)
    pixels = image.reshape(-1, 3)
    lines = []
    for colour in sys.argv[3:]:
        rgb = numpy.array([int(colour[i:i + 2], 16) for i in (0, 2, 4)])
        lines.append(numpy.mean(numpy.all(numpy.abs(pixels - rgb) <= 12, axis=1)))
    lines.append(numpy.mean(pixels.min(axis=1) < 200))
    edge = numpy.concatenate([image[0], image[-1], image[:, 0], image[:, -1]])
    lines.append(numpy.mean(edge.min(axis=1) < 200))
    with open(sys.argv[2], "w", encoding="utf-8") as out:
        out.write("".join(f"{value:.6f}\n" for value in lines))


if __name__ == "__main__":
    main()
