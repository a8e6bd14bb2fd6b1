#!/usr/bin/python3
"""The calibration's figures, drawn from a calibration file (HDF5).

Reads the groups /fits (the fits, docs/file_formats.md "Calibration file:
/fits") and /cases (one subgroup case_<index> per case of the sweep, the
CaseResult fields as attributes and datasets, with the series `time_s` and
`container_vertical_stress_pa`; <index> is the position the fits refer to in
/fits/<packing>/case_index). Writes, into --out-dir:

  wave_speed_vs_overburden.png          wave speed against overburden per kick speed,
                                        log-log, both packings, with the high-pressure
                                        power laws and the plateaus (the study's Figure 2)
  vertical_pressure_vs_time.png         the container's vertical stress against time per
                                        overburden, arrival marked (Figure 3), one kick
  squared_speed_vs_pressure_powers.png  v^2 against (P + dP)^n for n = 1/2, 1/2.5, 1/3
                                        with the linear fits (Figure 4)
  carried_energy_vs_depth.png           the energy the wave still carries, E_wave / E_kick =
                                        1 - dissipated fraction when the peak passes, against
                                        depth with the study's fitted a^z, one case per kick
  slice_energy_vs_depth.png             slice peak energy against depth with the fitted
                                        peak-motion E0 a_peak^z, one case per kick speed

A calibration without /cases gives the fitted laws only; a case without the
series is left out of Figure 3. Uses Debian's python3 with h5py and matplotlib
(python3-h5py, python3-matplotlib), Agg backend:

    /usr/bin/python3 tools/plot_calibration.py cal.h5 --out-dir figures/
    /usr/bin/python3 tools/plot_calibration.py cal.h5 --kick 0.5 --pressure-pa 100
"""

import argparse
import math
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)
import numpy as np  # noqa: E402

POWER_LABELS = {0.5: "1/2", 0.4: "1/2.5", round(1 / 3, 12): "1/3"}


def text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def attr(group, name, default=math.nan):
    if name not in group.attrs:
        return default
    v = group.attrs[name]
    if isinstance(v, (bytes, str)):
        return text(v)
    return v.item() if hasattr(v, "item") else v


def power_label(n):
    return POWER_LABELS.get(round(float(n), 12), "%g" % n)


def pair(group, name):
    if name not in group:
        return (math.nan, math.nan)
    v = group[name][()]
    return (float(v[0]), float(v[1])) if len(v) == 2 else (math.nan, math.nan)


def finite(*xs):
    return all(x is not None and math.isfinite(x) for x in xs)


# ---------------------------------------------------------------- reading


def read_fits(f):
    """{packing: dict} in the writer's order."""
    if "fits" not in f:
        sys.exit("plot_calibration: %s has no /fits group (run `regoseis calibrate` first)" % f.filename)
    out = []
    for name, g in f["fits"].items():
        if not isinstance(g, h5py.Group):
            continue
        p = {"name": text(attr(g, "packing", name)), "order": attr(g, "order", 0), "kicks": {}}
        p["best"] = int(attr(g, "best_power_index", 0))
        p["ws_pressure"] = pair(g, "wave_speed_pressure_pa")
        sq = g.get("squared_speed")
        p["squared"] = []
        if sq is not None and "powers" in sq:
            for j, n in enumerate(sq["powers"][()]):
                fit = sq[str(j)]
                p["squared"].append({
                    "power": float(n),
                    "coefficients": [float(c) for c in fit["coefficients"][()]],
                    "r2": attr(fit, "r2"),
                    "solved": bool(attr(fit, "solved", 0)),
                })
        for label, k in g.get("kicks", {}).items():
            entry = {"label": text(attr(k, "label", label)), "speed": attr(k, "kick_speed_m_s")}
            if "speed" in k:
                s = k["speed"]
                entry["exponent"] = pair(s, "exponent")
                entry["prefactor"] = pair(s, "prefactor_m_s")
                entry["min_pressure"] = attr(s, "power_law_min_pressure_pa")
                entry["plateau_speed"] = pair(s, "plateau_speed_m_s")
                entry["onset"] = attr(s, "plateau_onset_pa")
                entry["rise"] = pair(s, "pressure_rise_pa")
            p["kicks"][entry["label"]] = entry
        p["case_index"] = [int(i) for i in g["case_index"][()]] if "case_index" in g else []
        def rows(name):
            return g[name][()] if name in g else []
        p["case_a"] = rows("case_attenuation_a_per_m")
        p["case_depth"] = rows("case_attenuation_depth_m")
        p["case_peak_a"] = rows("case_peak_attenuation_a_per_m")
        p["case_ln_e0"] = rows("case_peak_attenuation_ln_e0")
        p["rejected"] = set(int(i) for i in rows("rejected_case_index"))
        out.append(p)
    out.sort(key=lambda p: p["order"])
    return out


def read_cases(f):
    """{index: dict} from /cases, or None when the file has none."""
    if "cases" not in f:
        return None
    cases = {}
    for name, g in f["cases"].items():
        if not name.startswith("case_"):
            continue
        try:
            index = int(name[len("case_"):])
        except ValueError:
            continue
        c = {k: attr(g, k) for k in g.attrs}
        c["packing"] = text(c.get("packing", ""))
        c["kick_label"] = text(c.get("kick_label", ""))
        c["arrived"] = bool(c.get("arrived", 0))
        for series in ("slice_depth_m", "slice_peak_energy_j", "slice_dissipated_fraction", "time_s",
                       "container_vertical_stress_pa"):
            c[series] = g[series][()] if series in g else None
        cases[index] = c
    return cases


def kick_order(packings):
    kicks = {}
    for p in packings:
        for label, k in p["kicks"].items():
            kicks[label] = k["speed"] if finite(k["speed"]) else float(label)
    return sorted(kicks, key=lambda label: kicks[label])


def colours(labels):
    cmap = plt.get_cmap("viridis")
    n = max(len(labels) - 1, 1)
    return {label: cmap(0.9 * i / n) for i, label in enumerate(labels)}


# ---------------------------------------------------------------- figures


def figure_speed(packings, cases, path):
    labels = kick_order(packings)
    col = colours(labels)
    fig, axes = plt.subplots(1, len(packings), figsize=(5.5 * len(packings), 4.5), squeeze=False, sharey=True)
    for ax, p in zip(axes[0], packings):
        for label in labels:
            pts = []
            if cases:
                pts = sorted((c["overburden_pa"], c["wave_speed_m_s"]) for c in cases.values()
                             if c["packing"] == p["name"] and c["kick_label"] == label and c["arrived"]
                             and finite(c.get("wave_speed_m_s"), c.get("overburden_pa"))
                             and c["wave_speed_m_s"] > 0 and c["overburden_pa"] > 0)
            if pts:
                ax.plot([x for x, _ in pts], [y for _, y in pts], "o", ms=4, color=col[label],
                        label="%s m/s" % label)
            k = p["kicks"].get(label)
            if not k or "exponent" not in k:
                continue
            b, v0 = k["exponent"][0], k["prefactor"][0]
            hi = p["ws_pressure"][1] if finite(p["ws_pressure"][1]) else 1e5
            if finite(b, v0, k["min_pressure"]) and hi > k["min_pressure"]:
                x = np.geomspace(k["min_pressure"], hi, 50)
                ax.plot(x, v0 * x ** b, "-", color=col[label], lw=1.2,
                        label=None if pts else "%s m/s: b = %.3f" % (label, b))
            vp, onset = k["plateau_speed"][0], k["onset"]
            lo = p["ws_pressure"][0] if finite(p["ws_pressure"][0]) else onset / 100
            if finite(vp, onset, lo) and onset > lo:
                ax.plot([lo, onset], [vp, vp], "--", color=col[label], lw=1)
                ax.axvline(onset, color=col[label], ls=":", lw=0.8)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("overburden P [Pa]")
        ax.set_title("%s: wave speed (lines: power law above 3 dP; dashed: plateau below P = dP)" % p["name"],
                     fontsize=8)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7, title="kick speed", title_fontsize=7)
    axes[0][0].set_ylabel("wave speed v [m/s]")
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def figure_pressure(packings, cases, kick, path):
    fig, axes = plt.subplots(1, len(packings), figsize=(5.5 * len(packings), 4.5), squeeze=False)
    drawn = 0
    for ax, p in zip(axes[0], packings):
        own = sorted((c for c in cases.values() if c["packing"] == p["name"] and c["kick_label"] == kick),
                     key=lambda c: c.get("overburden_pa", math.nan))
        with_series = [c for c in own if c["time_s"] is not None and c["container_vertical_stress_pa"] is not None
                       and len(c["time_s"]) == len(c["container_vertical_stress_pa"]) and len(c["time_s"]) > 1]
        cmap = plt.get_cmap("plasma")
        positive = all(np.all(c["container_vertical_stress_pa"] > 0) for c in with_series)
        for i, c in enumerate(with_series):
            t = np.asarray(c["time_s"]) * 1e3
            s = np.asarray(c["container_vertical_stress_pa"])
            colour = cmap(0.85 * i / max(len(with_series) - 1, 1))
            ax.plot(t, s, "-", lw=1, color=colour, label="P = %g Pa" % c["overburden_pa"])
            ta = c.get("arrival_time_s")
            if c["arrived"] and finite(ta):
                ax.plot([ta * 1e3], [np.interp(ta * 1e3, t, s)], "o", ms=5, mfc="none", color=colour)
            drawn += 1
        if positive and with_series:
            ax.set_yscale("log")
        missing = len(own) - len(with_series)
        note = " (%d without series)" % missing if missing else ""
        if not with_series:
            ax.text(0.5, 0.5, "no pressure series stored", ha="center", va="center", transform=ax.transAxes)
        ax.set_title("%s, kick %s m/s: vertical stress, arrival circled%s" % (p["name"], kick, note), fontsize=8)
        ax.set_xlabel("time after the kick [ms]")
        ax.set_ylabel("container vertical stress [Pa]")
        ax.grid(True, which="both", alpha=0.3)
        if with_series:
            ax.legend(fontsize=6, ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return drawn


def figure_squared(packings, cases, path):
    powers = [s["power"] for s in packings[0]["squared"]] if packings and packings[0]["squared"] else [0.5, 0.4, 1 / 3]
    fig, axes = plt.subplots(1, len(powers), figsize=(4.5 * len(powers), 4.2), squeeze=False)
    markers = ["o", "s", "^", "D"]
    for j, (ax, n) in enumerate(zip(axes[0], powers)):
        for pi, p in enumerate(packings):
            colour = "C%d" % pi
            x = []
            if cases:
                for c in cases.values():
                    if (c["packing"] == p["name"] and c["arrived"]
                            and finite(c.get("wave_speed_m_s"), c.get("pressure_rise_pa"), c.get("overburden_pa"))):
                        total = c["overburden_pa"] + c["pressure_rise_pa"]
                        if total > 0:
                            x.append((total ** n, c["wave_speed_m_s"] ** 2))
                if x:
                    ax.plot([a for a, _ in x], [b for _, b in x], markers[pi % 4], ms=3, color=colour, alpha=0.7)
            if j < len(p["squared"]) and p["squared"][j]["solved"]:
                a, b = p["squared"][j]["coefficients"]
                hi = max([a_ for a_, _ in x]) if x else (p["ws_pressure"][1] if finite(p["ws_pressure"][1]) else 1e5) ** n
                xs = np.linspace(0, hi, 50)
                best = " (best)" if j == p["best"] else ""
                ax.plot(xs, a + b * xs, "-", color=colour, lw=1.2,
                        label="%s: A = %.3g m$^2$/s$^2$, r$^2$ = %.4f%s" % (p["name"], a, p["squared"][j]["r2"], best))
        ax.set_xlabel("(P + dP)$^{%s}$ [Pa$^{%s}$]" % (power_label(n), power_label(n)))
        ax.set_title("n = %s" % power_label(n), fontsize=9)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=6)
    axes[0][0].set_ylabel("v$^2$ [m$^2$/s$^2$]")
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def chosen_cases(p, cases, labels, pressure, series):
    """Per kick label: (row, case) of the gated case nearest the chosen pressure
    (in logs), else the median one, among those with the series."""
    rows = {}
    for r, i in enumerate(p["case_index"]):
        c = cases.get(i)
        if c is None or i in p.get("rejected", set()) or c["slice_depth_m"] is None or c.get(series) is None:
            continue
        rows.setdefault(c["kick_label"], []).append((r, c))
    out = {}
    for label in labels:
        if label not in rows:
            continue
        cs = sorted(rows[label], key=lambda rc: rc[1].get("overburden_pa", math.nan))
        if pressure and pressure > 0:
            out[label] = min(cs, key=lambda rc: abs(math.log(max(rc[1]["overburden_pa"], 1e-300) / pressure)))
        else:
            out[label] = cs[len(cs) // 2]
    return out


def depth_figure(packings, cases, pressure, path, series, ylabel, title, points, fitted):
    """Per packing, a panel of each kick's slices against depth below the kick,
    with the law fitted to that case: `points(c)` gives (z, y) with a mask of the
    usable slices; `fitted(p, r, z)` the legend text, and the law's depths and
    values to draw (None when it was not fitted)."""
    labels = kick_order(packings)
    col = colours(labels)
    fig, axes = plt.subplots(1, len(packings), figsize=(5.5 * len(packings), 4.5), squeeze=False)
    for ax, p in zip(axes[0], packings):
        for label, (r, c) in chosen_cases(p, cases, labels, pressure, series).items():
            z, y, ok = points(c)
            text_a, curve = fitted(p, r, z[ok])
            ax.plot(z[ok], y[ok], "o", ms=4, color=col[label],
                    label="%s m/s, P = %g Pa: %s" % (label, c["overburden_pa"], text_a))
            if curve is not None:
                ax.plot(curve[0], curve[1], "-", color=col[label], lw=1.2)
        ax.set_yscale("log")
        ax.set_xlabel("depth below the kick z [m]")
        ax.set_ylabel(ylabel)
        ax.set_title(title % p["name"], fontsize=8)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def per_case(values, r):
    """The fit of case row r, or NaNs where the file has none."""
    return values[r] if len(values) > r else (math.nan, math.nan)


def figure_carried(packings, cases, pressure, path):
    """The study's attenuation: E_wave(z) / E_kick = 1 - D(z) against depth, with a^z."""
    def points(c):
        z = np.asarray(c["slice_depth_m"])
        carried = 1.0 - np.asarray(c["slice_dissipated_fraction"])
        return z, carried, np.isfinite(carried) & (carried > 0) & (z > 0)

    def fitted(p, r, z):
        a, sa = per_case(p["case_a"], r)
        text_a = "a = %.3g $\\pm$ %.2g /m" % (a, sa) if finite(a, sa) else "a not fitted"
        if not (finite(a) and a > 0 and len(z)):
            return text_a, None
        zz = np.linspace(0, z.max(), 30)
        return text_a, (zz, a ** zz)

    depth_figure(packings, cases, pressure, path, "slice_dissipated_fraction",
                 "energy the wave carries, E$_{wave}$ / E$_{kick}$",
                 "%s: the study's a, E$_{wave}$ / E$_{kick}$ = a$^z$", points, fitted)


def figure_energy(packings, cases, pressure, path):
    """The peak-motion attenuation: each slice's peak energy against depth, E0 a_peak^z."""
    def points(c):
        e = np.asarray(c["slice_peak_energy_j"])
        return np.asarray(c["slice_depth_m"]), e, np.isfinite(e) & (e > 0)

    def fitted(p, r, z):
        a, sa = per_case(p["case_peak_a"], r)
        ln_e0 = p["case_ln_e0"][r] if len(p["case_ln_e0"]) > r else math.nan
        text_a = "a$_{peak}$ = %.3g $\\pm$ %.2g /m" % (a, sa) if finite(a, sa) else "a$_{peak}$ not fitted"
        if not (finite(a, ln_e0) and a > 0 and len(z)):
            return text_a, None
        zz = np.linspace(z.min(), z.max(), 30)
        return text_a, (zz, np.exp(ln_e0) * a ** zz)

    depth_figure(packings, cases, pressure, path, "slice_peak_energy_j", "slice peak kinetic energy [J]",
                 "%s: peak-motion attenuation E$_{peak}$ = E$_0$ a$_{peak}^z$", points, fitted)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("calibration", help="calibration file written by `regoseis calibrate`")
    ap.add_argument("--out-dir", default=".", help="folder for the PNG files (created)")
    ap.add_argument("--kick", help="kick label for Figure 3 (default: the fastest kick)")
    ap.add_argument("--pressure-pa", type=float, help="overburden of the cases in the energy figure (default: median)")
    args = ap.parse_args()

    os.makedirs(args.out_dir, exist_ok=True)
    with h5py.File(args.calibration, "r") as f:
        layout = text(f.attrs.get("layout", b""))
        if layout != "regoseis-calibration":
            sys.exit("plot_calibration: %s is not a regoseis calibration file (layout %r)" % (args.calibration, layout))
        packings = read_fits(f)
        cases = read_cases(f)
    if not packings:
        sys.exit("plot_calibration: %s has no fitted packing under /fits" % args.calibration)
    out = lambda name: os.path.join(args.out_dir, name)  # noqa: E731

    if cases is None:
        print("plot_calibration: no /cases in %s: drawing the fitted laws only (no Figure 3, no energy figure)"
              % args.calibration)
    figure_speed(packings, cases, out("wave_speed_vs_overburden.png"))
    figure_squared(packings, cases, out("squared_speed_vs_pressure_powers.png"))
    written = [out("wave_speed_vs_overburden.png"), out("squared_speed_vs_pressure_powers.png")]
    if cases is not None:
        labels = kick_order(packings)
        kick = args.kick if args.kick else (labels[-1] if labels else "")
        drawn = figure_pressure(packings, cases, kick, out("vertical_pressure_vs_time.png"))
        if drawn == 0:
            print("plot_calibration: no case of kick %s stored its pressure series; Figure 3 is empty" % kick)
        figure_carried(packings, cases, args.pressure_pa, out("carried_energy_vs_depth.png"))
        figure_energy(packings, cases, args.pressure_pa, out("slice_energy_vs_depth.png"))
        written += [out("vertical_pressure_vs_time.png"), out("carried_energy_vs_depth.png"),
                    out("slice_energy_vs_depth.png")]
    for w in written:
        print("wrote", w)


if __name__ == "__main__":
    main()
