#!/usr/bin/env python3
"""Helpers of bench/peer_lammps.sh (standard library only).

  contact FILE              restitution and contact time of one LAMMPS collision
                            (single_contact.lammps's per-step "step gap closing"
                            lines); prints JSON {"restitution", "contact_time_s"}
  slices FILE DT            per-slice arrival times from LAMMPS's fix ave/chunk
                            output (wave_column.lammps), DT the time step; JSON
  check-contact FILE DT COLLIDE_JSON TARGET E
                            that collision against regoseis's analytic figures
  at-rest IN OUT            a copy of a data file with all velocities zero
  compare REGOSEIS LAMMPS   the per-slice arrival times side by side, from
                            `regoseis simulate --format json` and from `slices`;
                            exit 1 when a slice differs by more than --tolerance

The arrival time of a slice is the time of its kinetic-energy peak located
between samples exactly as regoseis does (column/observables.cpp,
interpolated_peak): the largest sample k, then the vertex of the parabola
through samples k-1, k, k+1, in ln E when both neighbours are within a factor
of ten of the peak and in E otherwise, clamped to half a sample either side;
no time when the peak sits on the first or the last sample.
"""
import argparse
import json
import math
import sys


def interpolated_peak(t, v):
    """(time, value) of the peak of v(t); time is NaN at the record's ends."""
    nan = float("nan")
    if len(v) < 3:
        return nan, nan
    k = max(range(len(v)), key=lambda i: (v[i], -i))  # first largest, as std::max_element
    if k == 0 or k + 1 >= len(v) or not v[k] > 0:
        return nan, v[k]
    dt = t[k] - t[k - 1]
    logs = v[k - 1] > 0.1 * v[k] and v[k + 1] > 0.1 * v[k]
    f = math.log if logs else (lambda x: x)
    a, b, c = f(v[k - 1]), f(v[k]), f(v[k + 1])
    den = a - 2 * b + c
    x = min(max(0.5 * (a - c) / den, -0.5), 0.5) if den < 0 else 0.0
    peak = b - 0.25 * (a - c) * x
    return t[k] + x * dt, math.exp(peak) if logs else peak


def contact(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            step, gap, closing = line.split()
            rows.append((int(step), float(gap), float(closing)))
    if len(rows) < 3:
        sys.exit(f"peer_tools contact: {path}: too few lines")
    step0 = rows[0][0]
    # Step times relative to the first line; only differences matter.
    start = end = None
    for (s0, g0, _), (s1, g1, _) in zip(rows, rows[1:]):
        if start is None and g0 > 0 >= g1:
            start = s0 + g0 / (g0 - g1) * (s1 - s0) - step0
        elif start is not None and g0 <= 0 < g1:
            end = s0 + -g0 / (g1 - g0) * (s1 - s0) - step0
            break
    if start is None or end is None:
        sys.exit(f"peer_tools contact: {path}: the grains did not touch and part within the run")
    v_in, v_out = rows[0][2], rows[-1][2]
    return {"restitution": -v_out / v_in, "contact_steps": end - start}


def read_chunks(path):
    """{timestep: [value per chunk, bottom first]} from fix ave/chunk output."""
    out, current, left = {}, None, 0
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            w = line.split()
            if left == 0:
                current, left = int(w[0]), int(w[1])
                out[current] = []
                continue
            out[current].append(float(w[-1]))
            left -= 1
    return out


def slices(path, dt):
    chunks = read_chunks(path)
    steps = sorted(chunks)
    t = [(s - steps[0]) * dt for s in steps]
    n = len(chunks[steps[0]])
    times, peaks = [], []
    for k in range(n):
        at, e = interpolated_peak(t, [chunks[s][k] for s in steps])
        times.append(at)
        peaks.append(e)
    return {"samples": len(t), "slice_arrival_time_s": times, "slice_peak_energy_j": peaks,
            "kinetic_energy_at_kick_j": sum(chunks[steps[0]])}


def at_rest(src, dst):
    """Copies a data file with every velocity and spin set to zero."""
    out, section = [], None
    with open(src) as f:
        for line in f:
            w = line.split()
            if w and w[0] in ("Atoms", "Velocities"):
                section = w[0]
            elif section == "Velocities" and len(w) >= 4 and w[0].isdigit():
                line = f"{w[0]} 0 0 0 0 0 0\n"
            out.append(line)
    with open(dst, "w") as f:
        f.writelines(out)


def check_contact(path, dt, collide_json, target, restitution, label, tolerance, info):
    """One LAMMPS collision against the analytic Hertz-Tsuji figures regoseis
    prints (`regoseis collide --format json`): the restitution against the one
    requested, the contact time against Hertz's (e = 1) or the Tsuji ODE's
    duration (e < 1). 1 when either is off by more than `tolerance` (0 with info)."""
    m = contact(path)
    t_meas = m["contact_steps"] * dt
    with open(collide_json) as f:
        rows = json.load(f)["collisions"]
    row = next(r for r in rows if r["target"] == target and abs(r["requested_restitution"] - restitution) < 1e-12)
    t_ref = row["hertz_contact_time_s"] if restitution == 1 else row["damped_contact_time_s"]
    de, dtc = m["restitution"] / restitution - 1, t_meas / t_ref - 1
    off = abs(de) > tolerance or abs(dtc) > tolerance
    verdict = "info" if info else ("OFF" if off else "ok")
    print(f"{label:<44} e {m['restitution']:.4f} (want {restitution:g}, {100 * de:+.2f}%)  "
          f"t_c {t_meas * 1e6:.2f} us (analytic {t_ref * 1e6:.2f}, {100 * dtc:+.2f}%; "
          f"regoseis {row['contact_time_s'] * 1e6:.2f})  {verdict}")
    return 1 if off and not info else 0


def fmt_ms(x):
    return "-" if not math.isfinite(x) else f"{1e3 * x:.4f}"


def compare(regoseis, lammps, tolerance):
    """Prints both codes' slice arrival times; 1 when a slice differs by more
    than `tolerance`, or has a peak in one code and none in the other."""
    a, b = regoseis["slice_arrival_time_s"], lammps["slice_arrival_time_s"]
    if len(a) != len(b):
        print(f"slice counts differ: regoseis {len(a)}, lammps {len(b)}")
        return 1
    a = [float("nan") if x is None else x for x in a]
    centres = regoseis.get("slice_centre_m", [float("nan")] * len(a))
    worst, bad = 0.0, []
    print(f"{'slice':>5} {'centre[m]':>9} {'regoseis[ms]':>12} {'lammps[ms]':>10} {'diff':>8}")
    for k, (x, y) in enumerate(zip(a, b)):
        if math.isfinite(x) and math.isfinite(y):
            d = (y - x) / x
            worst = max(worst, abs(d))
            note = ""
            if abs(d) > tolerance:
                bad.append(k + 1)
                note = "  <-- beyond the tolerance"
            ds = f"{100 * d:+7.3f}%"
        elif math.isfinite(x) or math.isfinite(y):
            bad.append(k + 1)
            ds, note = "       -", "  <-- a peak in one code only"
        else:
            ds, note = "       -", "  (no peak inside the record in either: the kicked slice peaks at the kick)"
        print(f"{k + 1:>5} {centres[k]:9.3f} {fmt_ms(x):>12} {fmt_ms(y):>10} {ds}{note}")
    print(f"largest difference {100 * worst:.3f}% (tolerance {100 * tolerance:g}%)")
    if bad:
        print("slices that disagree: " + " ".join(map(str, bad)))
        return 1
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    c = sub.add_parser("contact")
    c.add_argument("file")
    c.add_argument("dt", type=float)
    s = sub.add_parser("slices")
    s.add_argument("file")
    s.add_argument("dt", type=float)
    k = sub.add_parser("check-contact")
    k.add_argument("file")
    k.add_argument("dt", type=float)
    k.add_argument("collide_json")
    k.add_argument("target", choices=["grain", "wall"])
    k.add_argument("restitution", type=float)
    k.add_argument("--label", default="")
    k.add_argument("--tolerance", type=float, default=0.01)
    k.add_argument("--info", action="store_true", help="print only; never fail")
    r = sub.add_parser("at-rest")
    r.add_argument("src")
    r.add_argument("dst")
    m = sub.add_parser("compare")
    m.add_argument("regoseis")
    m.add_argument("lammps")
    m.add_argument("--tolerance", type=float, default=0.02)
    args = ap.parse_args()
    if args.cmd == "contact":
        res = contact(args.file)
        res["contact_time_s"] = res.pop("contact_steps") * args.dt
        print(json.dumps(res))
    elif args.cmd == "slices":
        print(json.dumps(slices(args.file, args.dt)))
    elif args.cmd == "check-contact":
        sys.exit(check_contact(args.file, args.dt, args.collide_json, args.target, args.restitution,
                               args.label or f"{args.target} e={args.restitution:g}", args.tolerance, args.info))
    elif args.cmd == "at-rest":
        at_rest(args.src, args.dst)
    else:
        with open(args.regoseis) as f:
            ra = json.load(f)
        with open(args.lammps) as f:
            la = json.load(f)
        sys.exit(compare(ra, la, args.tolerance))


if __name__ == "__main__":
    main()
