#!/usr/bin/python3
"""Wave speed of the same cases under two settings, beside the scatter between seeds.

Reads two calibration files of the same cases, e.g. made with `settle = "fresh"`
and `settle = "pressure_path"` (scenarios/calibration/scatter_fresh.toml and
scatter_path.toml), or with two quiet time steps, and prints, per packing,
pressure and kick: each seed's wave speed under both (no arrival where the pulse
did not reach the measuring slice; a star where the column was not at rest at
the kick), the mean and standard deviation over the seeds of the first file,
and the difference of the means in units of that scatter. Two settings give
different packings of one seed, so the means are compared, not the seeds.

Uses Debian's python3 with h5py (python3-h5py):

    /usr/bin/python3 tools/compare_settling.py fresh.h5 path.h5
    /usr/bin/python3 tools/compare_settling.py q002.h5 q005.h5 --labels dt/50 dt/20
"""

import argparse
import math
import statistics
import sys

import h5py


def cases(path):
    """(packing, P, kick, seed) -> (wave speed or NaN where no arrival, steady: True, False or None)."""
    out = {}
    with h5py.File(path, "r") as f:
        for g in f["cases"].values():
            a = g.attrs
            key = (a["packing"], float(a["overburden_pa"]), float(a["kick_speed_m_s"]), int(a["seed"]))
            speed = float(a["wave_speed_m_s"]) if int(a["arrived"]) else math.nan
            out[key] = (speed, bool(int(a["steady"])) if "steady" in a else None)
    return out


def cell(case):
    speed, steady = case
    text = "no arrival" if math.isnan(speed) else f"{speed:.2f}"
    return text + ("*" if steady is False else " ")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("fresh", help="calibration file of the fresh settles (the reference)")
    ap.add_argument("path", help="calibration file of the pressure path (the variant)")
    ap.add_argument("--labels", nargs=2, default=["fresh", "path"], metavar=("REF", "VARIANT"),
                    help="names of the two files' settings in the table (default: fresh path)")
    a = ap.parse_args()
    ref_name, var_name = a.labels
    ref, var = cases(a.fresh), cases(a.path)
    groups = sorted({k[:3] for k in ref} & {k[:3] for k in var})
    if not groups:
        sys.exit("compare_settling.py: the two files share no cases")
    for packing, p, v in groups:
        seeds = sorted({k[3] for k in list(ref) + list(var) if k[:3] == (packing, p, v)})
        print(f"{packing} at {p:g} Pa, kick {v:g} m/s")
        print(f"  {'seed':>6} {ref_name + ' m/s':>14} {var_name + ' m/s':>14} {var_name + '-' + ref_name:>14}")
        for s in seeds:
            r_, v_ = ref.get((packing, p, v, s), (math.nan, None)), var.get((packing, p, v, s), (math.nan, None))
            print(f"  {s:>6} {cell(r_):>14} {cell(v_):>14} {v_[0] - r_[0]:>+14.2f}")
        r_speeds = [x for k, (x, _) in ref.items() if k[:3] == (packing, p, v) and not math.isnan(x)]
        v_speeds = [x for k, (x, _) in var.items() if k[:3] == (packing, p, v) and not math.isnan(x)]
        if len(r_speeds) >= 2 and len(v_speeds) >= 1:
            # The two settings give different packings of the same seed, so the
            # comparison is of the means, against the scatter between seeds.
            sd = statistics.stdev(r_speeds)
            r_mean, v_mean = statistics.mean(r_speeds), statistics.mean(v_speeds)
            err = statistics.stdev(r_speeds + v_speeds) * math.sqrt(1 / len(r_speeds) + 1 / len(v_speeds))
            print(f"  seed scatter ({ref_name}): mean {r_mean:.2f} m/s over {len(r_speeds)} seeds, standard deviation "
                  f"{sd:.2f} m/s ({100 * sd / r_mean:.1f} %)")
            print(f"  {var_name}: mean {v_mean:.2f} m/s over {len(v_speeds)} seeds; {var_name} - {ref_name}: "
                  f"{v_mean - r_mean:+.2f} m/s = {(v_mean - r_mean) / sd:+.2f} seed standard deviations "
                  f"(standard error of the difference {err:.2f} m/s)")
        else:
            print("  (fewer than two arrived cases: no scatter)")
    print("  * the column was not at rest at the kick (the case's steady flag); no mark: at rest or not recorded")


if __name__ == "__main__":
    main()
