#!/usr/bin/python3
"""Wave speed after a fresh settle against after a pressure path, beside the scatter between seeds.

Reads two calibration files of the same cases made with `settle = "fresh"` and
`settle = "pressure_path"` (e.g. scenarios/calibration/scatter_fresh.toml and
scatter_path.toml) and prints, per packing, pressure and kick: each seed's wave
speed both ways, the mean and standard deviation over the seeds of the fresh
settles, and the mean path-minus-fresh difference in units of that scatter.

Uses Debian's python3 with h5py (python3-h5py):

    /usr/bin/python3 tools/compare_settling.py fresh.h5 path.h5
"""

import argparse
import math
import statistics
import sys

import h5py


def cases(path):
    out = {}
    with h5py.File(path, "r") as f:
        for g in f["cases"].values():
            a = g.attrs
            key = (a["packing"], float(a["overburden_pa"]), float(a["kick_speed_m_s"]), int(a["seed"]))
            out[key] = float(a["wave_speed_m_s"]) if int(a["arrived"]) else math.nan
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("fresh", help="calibration file of the fresh settles")
    ap.add_argument("path", help="calibration file of the pressure path")
    a = ap.parse_args()
    fresh, path = cases(a.fresh), cases(a.path)
    groups = sorted({k[:3] for k in fresh} & {k[:3] for k in path})
    if not groups:
        sys.exit("compare_settling.py: the two files share no cases")
    for packing, p, v in groups:
        seeds = sorted(k[3] for k in fresh if k[:3] == (packing, p, v) and (packing, p, v, k[3]) in path)
        print(f"{packing} at {p:g} Pa, kick {v:g} m/s")
        print(f"  {'seed':>6} {'fresh m/s':>10} {'path m/s':>10} {'path-fresh':>11}")
        diffs = []
        for s in seeds:
            f_, p_ = fresh[(packing, p, v, s)], path[(packing, p, v, s)]
            diffs.append(p_ - f_)
            print(f"  {s:>6} {f_:>10.2f} {p_:>10.2f} {p_ - f_:>+11.2f}")
        speeds = [fresh[(packing, p, v, s)] for s in seeds]
        if len(speeds) >= 2 and not any(math.isnan(x) for x in speeds + diffs):
            sd = statistics.stdev(speeds)
            mean_diff = statistics.mean(diffs)
            print(f"  seed scatter (fresh): mean {statistics.mean(speeds):.2f} m/s, standard deviation {sd:.2f} m/s "
                  f"({100 * sd / statistics.mean(speeds):.1f} %)")
            print(f"  path - fresh: mean {mean_diff:+.2f} m/s = {mean_diff / sd:+.2f} seed standard deviations")
        else:
            print("  (a case did not arrive, or fewer than two seeds: no scatter)")


if __name__ == "__main__":
    main()
