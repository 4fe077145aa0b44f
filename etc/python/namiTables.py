"""Reading NamiSPH's tables from Python (Debian's numpy; no other dependency).

A table is '#' comment lines, the last of them naming the columns, then rows of numbers.
Function-object tables live in postProcessing/<name>/<startTime>/<file>; a restarted run
starts a new <startTime> folder, and read_series() joins them the way the solver means it:
each folder's rows up to the next folder's start time, then that folder's.
"""
import os
import re

import numpy as np


class TableError(Exception):
    """A table that cannot be read; the message names the file and line."""


def read_table(path):
    """Returns (column names, rows as a 2-D array, comment lines without '# ')."""
    comments, rows, names = [], [], None
    try:
        with open(path) as f:
            for number, line in enumerate(f, 1):
                text = line.strip()
                if not text:
                    continue
                if text.startswith("#"):
                    comments.append(text[1:].strip())
                    continue
                try:
                    rows.append([float(v) for v in text.split()])
                except ValueError:
                    raise TableError(f"{path}:{number}: not a row of numbers: '{text[:60]}'")
                if len(rows[-1]) != len(rows[0]):
                    raise TableError(f"{path}:{number}: {len(rows[-1])} columns, "
                                     f"the first row has {len(rows[0])}")
    except OSError as e:
        raise TableError(f"{path}: {e.strerror}")
    width = len(rows[0]) if rows else 0
    for c in reversed(comments):
        words = c.replace("\t", " ").split()
        if len(words) == width and width:
            names = words
            break
    if names is None:
        names = [f"c{i}" for i in range(width)]
    return names, np.array(rows).reshape(-1, width), comments


def start_folders(case, name):
    """The <startTime> folders of postProcessing/<name>, sorted by time."""
    base = os.path.join(case, "postProcessing", name)
    if not os.path.isdir(base):
        return []
    out = []
    for entry in os.listdir(base):
        try:
            out.append((float(entry), os.path.join(base, entry)))
        except ValueError:
            pass
    return sorted(out)


def read_series(case, name, file):
    """A function object's table over all restart folders; None if there is none."""
    folders = [(t, os.path.join(d, file)) for t, d in start_folders(case, name)
               if os.path.exists(os.path.join(d, file))]
    if not folders:
        return None
    names, parts, comments = None, [], []
    for k, (start, path) in enumerate(folders):
        n, data, c = read_table(path)
        names = names or n
        comments += c
        if k + 1 < len(folders):
            data = data[data[:, 0] <= folders[k + 1][0] + 1e-9]
        parts.append(data)
    return names, np.vstack(parts), comments


def gauges_from_comments(comments):
    """[(name, x, zMin)] and the still-water level, from a gauge table's header."""
    gauges, level = [], 0.0
    for c in comments:
        m = re.match(r"gauge (\S+) x (\S+) zMin (\S+)", c)
        if m:
            gauges.append((m.group(1), float(m.group(2)), float(m.group(3))))
        m = re.search(r"above stillWaterLevel (\S+)", c)
        if m:
            level = float(m.group(1))
    return gauges, level


def mean_discharge_from_comments(comments):
    """(q [m3/(m s)], from, to) of the last 'mean discharge' comment, or None."""
    for c in reversed(comments):
        m = re.search(r"mean discharge q over (\S+)-(\S+) s: (\S+) m3/\(m s\)", c)
        if m:
            return float(m.group(3)), float(m.group(1)), float(m.group(2))
    return None
