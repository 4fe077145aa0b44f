#!/usr/bin/python3
"""Tables and plots of bench/accuracy's runs: error against wall time, one curve per scheme.

    accuracyReport.py results.tsv OUTDIR MODE TOTAL_SECONDS CORES JOBS

results.tsv rows: case, scheme, dx, "particles steps wall status", "name=value ...".
Writes OUTDIR/README.md and OUTDIR/<case>.png.
"""
import datetime
import math
import os
import platform
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SCHEMES = ["paper", "paperDiffusion", "paperDeltaSPH", "paperStrongDiffusion", "paperViscous", "paperImpact", "standard"]
STYLE = {"paper": ("tab:blue", "o"), "paperDiffusion": ("tab:green", "s"),
         "paperDeltaSPH": ("tab:olive", "v"), "paperStrongDiffusion": ("tab:cyan", "X"),
         "paperViscous": ("tab:purple", "D"), "paperImpact": ("tab:brown", "P"), "standard": ("tab:red", "^")}
# Per case: (metric, label, how it is read as an error: abs or as is), in table order.
CASES = {
    "damBreak": ("Dam break (1 m x 2 m column, 5 m tank, 0.8 s) against Martin & Moyce (1952)",
                 [("frontError%", "surge-front RMS error, unshifted [%]"),
                  ("shiftedFrontError%", "front RMS error, best time shift [%]"),
                  ("heightError%", "residual-height RMS error [%]")]),
    "standingWave": ("Standing wave (l = 2 m, d = 1 m, 5 periods) against linear theory",
                     [("periodError%", "period error [%]"),
                      ("nuNum", "numerical viscosity nu_num [m^2/s] (signed)"),
                      ("amplitudeLossPerPeriod%", "amplitude loss per period [%] (signed)")]),
    "waveFlume": ("Wave flume (H = 0.1 m, T = 1.6 s, h = 0.5 m): height along the flume",
                  [("heightLossPerWavelength%", "height change per wavelength [%]"),
                   ("firstWavelengthHeightError%", "height at 1 L against 0.1 m [%]")]),
    "verticalSeawall": ("Vertical seawall (30 s, averages 10-30 s): convergence as dx halves",
                        [("H6", "H at gauge 6 [m]"), ("q", "q [m^3/(m s)]")]),
}
CONVERGENCE = {"verticalSeawall"}  # values, not errors: plotted as they are
SIGNED = {"nuNum", "amplitudeLossPerPeriod%"}  # a sign that means something: linear axis
MAGNITUDE = {"periodError%", "heightLossPerWavelength%", "firstWavelengthHeightError%"}  # |.|


def read(path):
    rows = []
    with open(path) as f:
        for line in f:
            parts = line.rstrip("\n").split("\t")
            if len(parts) < 5:
                continue
            case, scheme, dx, run, metrics = parts[:5]
            fields = run.split()
            particles, steps, wall, status = (fields + ["0", "0", "0", "?"])[:4]
            m = {}
            for item in metrics.split():
                k, _, v = item.partition("=")
                try:
                    m[k] = float(v)
                except ValueError:
                    m[k] = None
            rows.append(dict(case=case, scheme=scheme, dx=float(dx), particles=int(particles or 0),
                             steps=int(steps or 0), wall=float(wall or 0), status=status,
                             metrics=m))
    return rows


def fmt(v):
    if v is None:
        return "-"
    if v == 0:
        return "0"
    a = abs(v)
    return f"{v:.3g}" if 1e-3 <= a < 1e4 else f"{v:.2e}"


def keep_sign(case, key):
    return case in CONVERGENCE or key in SIGNED


def plot(case, rows, outdir):
    title, metrics = CASES[case]
    fig, axes = plt.subplots(1, len(metrics), figsize=(5.2 * len(metrics), 4.2), squeeze=False)
    for ax, (key, label) in zip(axes[0], metrics):
        for scheme in SCHEMES:
            pts = sorted((r["wall"], r["metrics"].get(key), r["dx"]) for r in rows
                         if r["scheme"] == scheme and r["status"] == "ok"
                         and r["metrics"].get(key) is not None)
            if not pts:
                continue
            colour, marker = STYLE[scheme]
            keep = keep_sign(case, key)
            ys = [y if keep else abs(y) for _, y, _ in pts]
            ax.plot([w for w, _, _ in pts], ys, marker=marker, color=colour, label=scheme)
            for (w, _, dx), y in zip(pts, ys):
                ax.annotate(f"dx {dx:g}", (w, y), textcoords="offset points", xytext=(4, 4),
                            fontsize=7, color=colour)
        ax.set_xscale("log")
        lines = ax.get_lines()
        if case not in CONVERGENCE and key not in SIGNED and lines:
            if all(y > 0 for l in lines for y in l.get_ydata()):
                ax.set_yscale("log")
        ax.set_xlabel("wall time, one thread [s]")
        name, unit = label.rsplit(" [", 1)
        ax.set_ylabel(f"|{name}| [{unit}" if key in MAGNITUDE else label)
        ax.grid(True, which="both", alpha=0.3)
        if lines:
            ax.legend(fontsize=8)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    name = f"{case}.png"
    fig.savefig(os.path.join(outdir, name), dpi=110)
    plt.close(fig)
    return name


def main():
    path, outdir, mode, total, cores, jobs = sys.argv[1:7]
    note = sys.argv[7] if len(sys.argv) > 7 else ""  # how the rows were gathered, if merged
    rows = read(path)
    cpu = "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    out = [f"# Speed against error ({mode} mode)", "",
           f"Written by `bench/accuracy{' -full' if mode == 'full' else ''}` on "
           f"{datetime.date.today().isoformat()}: {cores} cores ({cpu}, {platform.machine()}), "
           f"{jobs} runs at a time, one thread each, {int(float(total))} s for all runs. "
           "Wall times are one thread's, with the other runs beside it; errors are measured "
           "against numbers from outside the code (see `bench/accuracy`'s header). "
           "`unstable@t` means the run stopped itself there (the instability check); its "
           "errors are not measured." + (f" {note}" if note else ""), ""]
    for case in CASES:
        crow = [r for r in rows if r["case"] == case]
        if not crow:
            continue
        title, metrics = CASES[case]
        out += [f"## {title}", ""]
        head = ["scheme", "dx [m]", "particles", "steps", "wall [s]", "ms/step"] + \
               [label for _, label in metrics] + ["run"]
        out.append("| " + " | ".join(head) + " |")
        out.append("|" + "---|" * len(head))
        for r in sorted(crow, key=lambda r: (SCHEMES.index(r["scheme"]) if r["scheme"] in SCHEMES
                                             else 9, -r["dx"])):
            ms = 1e3 * r["wall"] / r["steps"] if r["steps"] else None
            cells = [r["scheme"], f"{r['dx']:g}", str(r["particles"]), str(r["steps"]),
                     fmt(r["wall"]) if r["status"] == "ok" else "-", fmt(ms)] + \
                    [fmt(r["metrics"].get(k)) for k, _ in metrics] + [r["status"]]
            out.append("| " + " | ".join(cells) + " |")
        out += ["", f"![{case}]({plot(case, crow, outdir)})", ""]
    with open(os.path.join(outdir, "README.md"), "w") as f:
        f.write("\n".join(out))
    print(os.path.join(outdir, "README.md"))


if __name__ == "__main__":
    main()
