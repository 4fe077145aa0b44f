#!/usr/bin/python3
"""Overtopping discharge and mean water level over successive windows of a seawall run
(bench/seawallSteady): is the rate steady? Reads the case's overtopping.dat (cumulative
volume per metre) and the gauges' surfaceElevation.dat.
    overtoppingWindows.py CASE LABEL WINDOW END
Prints one markdown row: label, q per window [1e-3 m3/(m s)], q over the second half of
[10 s, END] over q over the first half, the mean level of all gauges over the last
20 s minus that over 10-30 s [cm]."""
import glob
import sys

import numpy as np


def table(case, name):
    files = glob.glob(f"{case}/postProcessing/*/*/{name}")
    if not files:
        sys.exit(f"overtoppingWindows.py: no {name} under {case}/postProcessing")
    return np.loadtxt(files[0], comments="#", ndmin=2)


def main():
    case, label, window, end = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
    ov = table(case, "overtopping.dat")
    gauges = table(case, "surfaceElevation.dat")

    def volume(t):
        return np.interp(t, ov[:, 0], ov[:, 1])

    def rate(a, b):
        return (volume(b) - volume(a)) / (b - a)

    def level(a, b):
        rows = (gauges[:, 0] >= a) & (gauges[:, 0] < b)
        return 100 * gauges[rows, 1:].mean()

    edges = np.arange(10.0, end + 1e-9, window)
    per_window = " ".join(f"{1e3 * rate(a, b):.2f}" for a, b in zip(edges[:-1], edges[1:]))
    mid = 0.5 * (10 + end)
    print(f"| {label} | {per_window} | {rate(mid, end) / rate(10, mid):.2f} | "
          f"{level(end - 20, end) - level(10, 30):+.2f} |")


if __name__ == "__main__":
    main()
