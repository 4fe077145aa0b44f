#!/usr/bin/python3
"""Overtopping discharge and mean water level over successive windows of a seawall run
(bench/seawallSteady): is the rate steady? Reads the case's overtopping.dat (cumulative
volume per metre) and the gauges' surfaceElevation.dat.
    overtoppingWindows.py CASE LABEL WINDOW END
Prints one markdown row: label, q per window [1e-3 m3/(m s)], q over the second half of
[10 s, END] over q over the first half, the trend of the volume overtopped per wave
period from 10 s (least squares, per cent of its mean per 10 s, +- one standard error;
the period from constant/waveProperties' wavePeriod: regular waves only, else "-"), the
mean level of all gauges over the last 20 s minus that over 10-30 s [cm]."""
import glob
import re
import sys

import numpy as np


def table(case, name):
    files = glob.glob(f"{case}/postProcessing/*/*/{name}")
    if not files:
        sys.exit(f"overtoppingWindows.py: no {name} under {case}/postProcessing")
    return np.loadtxt(files[0], comments="#", ndmin=2)


def wave_period(case):
    try:
        with open(f"{case}/constant/waveProperties") as f:
            m = re.search(r"^\s*wavePeriod\s+([0-9.eE+-]+)\s*;", f.read(), re.M)
    except OSError:
        return None
    return float(m.group(1)) if m else None


def per_wave_trend(volume, period, start, end):
    """Trend of the volume per wave period over [start, end]: (per cent of the mean per
    10 s, its standard error), or None with fewer than 4 periods or nothing overtopped."""
    edges = np.arange(start, end + 1e-9, period)
    if len(edges) < 5:
        return None
    v = np.diff(volume(edges))
    if v.mean() <= 0:
        return None
    t = 0.5 * (edges[1:] + edges[:-1]) - 0.5 * (edges[0] + edges[-1])
    slope = (t * (v - v.mean())).sum() / (t * t).sum()
    residual = v - v.mean() - slope * t
    error = np.sqrt((residual * residual).sum() / (len(v) - 2) / (t * t).sum())
    return 1e3 * slope / v.mean(), 1e3 * error / v.mean()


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
    period = wave_period(case)
    trend = per_wave_trend(volume, period, 10.0, end) if period else None
    trend_text = f"{trend[0]:+.1f} ± {trend[1]:.1f}" if trend else "-"
    print(f"| {label} | {per_window} | {rate(mid, end) / rate(10, mid):.2f} | {trend_text} | "
          f"{level(end - 20, end) - level(10, 30):+.2f} |")


if __name__ == "__main__":
    main()
