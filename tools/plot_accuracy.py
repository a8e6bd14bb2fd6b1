#!/usr/bin/python3
"""Error against wall time for an accuracy study, log-log, one curve per knob.

Reads the CSV that `regoseis study accuracy STUDY --csv FILE` writes and draws
one panel per reference case (scene, overburden, kick): for each knob, the
wave speed's |deviation| from the knob's converged setting against the cost of
a run (the wave's wall time, plus settling for the packing knobs). The
converged setting itself (deviation 0) is drawn on the panel's floor; the
sample-interval knob has two curves, with and without peak interpolation.

Uses Debian's python3 with matplotlib (python3-matplotlib), Agg backend:

    /usr/bin/python3 tools/plot_accuracy.py accuracy_small.csv --out accuracy_small.png
"""

import argparse
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)


def read_rows(path):
    with open(path, newline="") as f:
        lines = [line for line in f if not line.startswith("#")]
    return list(csv.DictReader(lines))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv", help="CSV from regoseis study accuracy --csv")
    ap.add_argument("--out", default="accuracy.png", help="image to write (png, svg, pdf)")
    a = ap.parse_args()
    rows = read_rows(a.csv)
    if not rows:
        sys.exit(f"plot_accuracy.py: {a.csv} has no rows")
    cases = []
    for r in rows:
        key = (r["scene"], float(r["overburden_pa"]), float(r["kick_m_s"]))
        if key not in cases:
            cases.append(key)
    cols = min(4, len(cases))
    nrows = math.ceil(len(cases) / cols)
    fig, axes = plt.subplots(nrows, cols, figsize=(max(7.5, 4.2 * cols), 3.6 * nrows + 1.2), squeeze=False)
    colors = {}
    for ax, (scene, p, v) in zip(axes.flat, cases):
        mine = [r for r in rows if (r["scene"], float(r["overburden_pa"]), float(r["kick_m_s"])) == (scene, p, v)]
        devs = [abs(float(r["deviation"])) for r in mine if r["deviation"] != "nan" and float(r["deviation"]) != 0]
        floor = min(devs) / 3 if devs else 1e-6
        curves = {}
        for r in mine:
            label = r["knob"] + ("" if r["interpolated"] == "1" else " (largest sample)")
            d = float(r["deviation"])
            if math.isnan(d):
                continue
            curves.setdefault(label, []).append((float(r["cost_s"]), max(abs(d), floor), r["is_default"] == "1"))
        for label, pts in curves.items():
            pts.sort()
            color = colors.setdefault(label, f"C{len(colors) % 10}")  # one colour per knob on every panel
            ax.loglog([c for c, _, _ in pts], [e for _, e, _ in pts], "o-", ms=4, label=label, color=color)
            for c, e, default in pts:
                if default:
                    ax.loglog([c], [e], "s", ms=9, mfc="none", color=color)
        ax.axhline(floor, color="0.7", lw=0.6, ls=":")
        ax.set_title(f"{scene}, {p:g} Pa, kick {v:g} m/s", fontsize=9)
        ax.set_xlabel("wall time per run [s]")
        ax.set_ylabel("|wave speed deviation| [-]")
        ax.grid(True, which="both", lw=0.3, alpha=0.5)
    for ax in list(axes.flat)[len(cases):]:
        ax.axis("off")
    handles = [plt.Line2D([], [], color=c, marker="o", ms=4) for c in colors.values()]
    fig.legend(handles, list(colors), loc="lower center", ncol=3, fontsize=8)
    fig.suptitle("squares: the scene's default setting; dotted line: the converged setting (deviation 0)", fontsize=8)
    fig.tight_layout(rect=(0, 1.0 / (3.6 * nrows + 1.2), 1, 0.96))
    fig.savefig(a.out, dpi=120)
    print(f"plot_accuracy.py: wrote {a.out} ({len(cases)} case(s))")


if __name__ == "__main__":
    main()
