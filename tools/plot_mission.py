#!/usr/bin/python3
"""Ground speed against distance for the mission scenarios, on one log-log figure.

Reads `regoseis mission --format json` reports: either runs the binary on every
scenario of a folder, or reads JSON files written earlier. Draws each scenario's
central curve with its calibration band, its escape-speed and one-grain-hop
thresholds as dashed lines, and marks where the curve crosses them.

Uses Debian's python3 with matplotlib (python3-matplotlib), Agg backend:

    /usr/bin/python3 tools/plot_mission.py --regoseis build/release/regoseis \
        --scenarios scenarios/mission --out mission_ground_speed.png
    /usr/bin/python3 tools/plot_mission.py --json ryugu.json dart.json --out two.png
"""

import argparse
import glob
import json
import math
import os
import subprocess
import sys
import textwrap

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)


def run_reports(regoseis, folder, law_args):
    """Runs the binary on every *.toml of `folder`; returns the parsed reports."""
    files = sorted(glob.glob(os.path.join(folder, "*.toml")))
    if not files:
        sys.exit(f"plot_mission: no scenario files (*.toml) in {folder}")
    reports = []
    for f in files:
        cmd = [regoseis, "mission", f, "--format", "json"] + law_args
        done = subprocess.run(cmd, capture_output=True, text=True)
        if done.returncode != 0:
            sys.exit(f"plot_mission: {' '.join(cmd)} failed:\n{done.stderr}")
        reports.append(json.loads(done.stdout))
    return reports


def read_reports(paths):
    reports = []
    for p in paths:
        with open(p) as f:
            doc = json.load(f)
        if doc.get("kind") != "mission" or "curve" not in doc:
            sys.exit(f"plot_mission: {p} is not a `regoseis mission --format json` report")
        reports.append(doc)
    return reports


def positive_points(xs, ys):
    """Pairs with a drawable (positive, finite) speed; underflowed values are dropped."""
    return [(x, y) for x, y in zip(xs, ys) if y is not None and y > 0 and math.isfinite(y)]


def plot(reports, out, floor):
    fig, ax = plt.subplots(figsize=(10, 6.5))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    ymax = 0.0
    xmin, xmax = math.inf, 0.0
    for k, doc in enumerate(reports):
        c = colours[k % len(colours)]
        curve = doc["curve"]
        d = curve["distance_m"]
        central = positive_points(d, curve["ground_speed_m_s"])
        if not central:
            continue
        # Equal events (two touchdowns at 0.1 m/s) overlap exactly: earlier curves
        # are drawn wider so that both stay visible.
        ax.loglog(*zip(*central), color=c, lw=max(1.2, 3.6 - 0.6 * k), label=doc["name"], zorder=2 + k)
        lo, hi = curve["ground_speed_low_m_s"], curve["ground_speed_high_m_s"]
        band = [(x, max(a or 0.0, floor * 1e-3), b) for x, a, b in zip(d, lo, hi) if b and b > 0]
        if band and any(b != a for _, a, b in band):
            xs, a, b = zip(*band)
            ax.fill_between(xs, a, b, color=c, alpha=0.2, lw=0)
        ymax = max(ymax, max(y for _, y in central))
        # Right edge: where the last curve leaves the drawn range, not the far
        # end of the largest body (the shaking is gone long before).
        above = [x for x, y in central if y >= floor]
        xmin, xmax = min(xmin, d[0]), max(xmax, (above[-1] if above else d[0]) * 1.5)
        for t in doc["thresholds"]:
            if t["kind"] == "user":
                continue  # user thresholds are shared figures: drawn once below
            style = "--" if t["kind"] == "escape_speed" else ":"
            ax.axhline(t["speed_m_s"], color=c, ls=style, lw=1)
            if t["result"] == "found":
                ax.plot([t["distance_m"]], [t["speed_m_s"]], "o", color=c, ms=5)
    users = sorted({t["speed_m_s"] for doc in reports for t in doc["thresholds"] if t["kind"] == "user"})
    for v in users:
        ax.axhline(v, color="0.4", ls="-.", lw=1)
        ax.annotate(f"user threshold {v:g} m/s", (xmax, v), xytext=(-4, 3), textcoords="offset points",
                    ha="right", fontsize=8, color="0.3")
    ax.set_ylim(floor, ymax * 3)
    ax.set_xlim(xmin * 0.9, xmax * 1.1)
    ax.set_xlabel("distance from the impact point R [m]")
    ax.set_ylabel("ground speed v(R) [m/s]")
    laws = sorted({doc["calibration"]["source"] for doc in reports})
    ax.set_title("Ground speed against distance: " + "; ".join(laws))
    # Legend for the line styles as well as the scenarios.
    from matplotlib.lines import Line2D

    handles, labels = ax.get_legend_handles_labels()
    handles += [Line2D([], [], color="k", ls="--", lw=1), Line2D([], [], color="k", ls=":", lw=1),
                Line2D([], [], color="k", ls="", marker="o", ms=5)]
    labels += ["escape speed (per body)", "one-grain hop sqrt(2 g d)", "where the curve falls below it"]
    ax.legend(handles, labels, fontsize=8, loc="upper right")
    ax.grid(True, which="major", alpha=0.3)
    info = reports[0]["regoseis"]
    notes = {doc["calibration"]["note"] for doc in reports if doc["calibration"]["note"]}
    footer = f"regoseis {info['version']} (commit {info['git_commit'][:12]})"
    if notes:
        footer += "; " + "; ".join(sorted(notes))
    fig.text(0.01, 0.01, "\n".join(textwrap.wrap(footer, 160)), fontsize=6.5, color="0.35")
    fig.tight_layout(rect=(0, 0.045, 1, 1))
    fig.savefig(out, dpi=150)
    print(f"plot_mission: wrote {out} ({len(reports)} scenarios)")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    src = ap.add_mutually_exclusive_group()
    src.add_argument("--scenarios", default="scenarios/mission", help="folder of scenario files (default %(default)s)")
    src.add_argument("--json", nargs="+", metavar="FILE", help="read these JSON reports instead of running regoseis")
    ap.add_argument("--regoseis", default="build/release/regoseis", help="the regoseis binary (default %(default)s)")
    ap.add_argument("--law", choices=["study", "default"], help="passed on as --law")
    ap.add_argument("--calibration", help="passed on as --calibration FILE")
    ap.add_argument("--floor", type=float, default=1e-6, help="lowest speed drawn [m/s] (default %(default)g)")
    ap.add_argument("--out", default="mission_ground_speed.png", help="PNG to write (default %(default)s)")
    a = ap.parse_args()
    if a.json:
        reports = read_reports(a.json)
    else:
        law_args = (["--law", a.law] if a.law else []) + (["--calibration", a.calibration] if a.calibration else [])
        reports = run_reports(a.regoseis, a.scenarios, law_args)
    plot(reports, a.out, a.floor)


if __name__ == "__main__":
    main()
