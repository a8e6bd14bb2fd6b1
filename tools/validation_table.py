#!/usr/bin/python3
"""The tables of docs/validation.md: every observation a scenario records,
and the tool's prediction for it under each source model and law.

Runs `regoseis mission SCENARIO --source MODEL [--law study] --format json`
for every scenario that records observations (scenarios/mission/ and
scenarios/validation/) and prints two markdown tables: the observations, and
the predictions (central figure, band, agreement). docs/validation.md quotes
its output in a block that tools/doc_outputs.py makes and checks (the test
Docs.OutputsAreTheCommandsOutput), so the page always holds what the current
tool and shipped calibration predict:

    /usr/bin/python3 tools/validation_table.py --regoseis build/release/regoseis

With --summary it prints one line instead (the README's validation row).
"""

import argparse
import glob
import json
import os
import subprocess
import sys

COMBINATIONS = [("seismic_energy", "shipped", []), ("seismic_energy", "round", ["--law", "study"]),
                ("study", "shipped", []), ("study", "round", ["--law", "study"])]


def three(x):
    return "%.3g" % x


def observed_words(o):
    if o["observed_exponent"] is not None:
        return "v ~ R^" + three(o["observed_exponent"])
    if o["observed_distance_m"] is not None:
        return three(o["observed_distance_m"]) + " m"
    return "reshaping"


def predicted_words(o):
    if not o["comparable"]:
        return "n/a"
    if o["observed_exponent"] is not None:
        cell = "R^" + three(o["predicted_exponent"])
    elif o["predicted_distance_m"] is not None:
        lo, hi = o["predicted_distance_low_m"], o["predicted_distance_high_m"]
        cell = three(o["predicted_distance_m"]) + " m"
        if three(lo) != three(hi):
            cell += " (" + three(lo) + " to " + three(hi) + ")"
    else:
        cell = o["predicted"].replace("regime ", "")
    if not o["agrees"]:
        return cell + ": **no**"
    return cell + (": yes" if o["central_agrees"] else ": yes, by the band only")


def summary_line(agreement):
    """One line per model and law: how many comparable observations agree."""
    cells = []
    for model, law, _ in COMBINATIONS:
        flags = [f for f in agreement.get((model, law), []) if f is not None]
        cells.append("%s model, %s law: %d of %d agree" % (model.replace("_", "-"), law, sum(flags), len(flags)))
    return "; ".join(cells)


def tables(regoseis, root, summary=False):
    files = sorted(glob.glob(os.path.join(root, "scenarios", "mission", "*.toml"))) + \
        sorted(glob.glob(os.path.join(root, "scenarios", "validation", "*.toml")))
    observations, predictions, agreement = [], {}, {}
    for f in files:
        stem = os.path.splitext(os.path.basename(f))[0]
        rel = os.path.relpath(f, root)
        for model, law, args in COMBINATIONS:
            cmd = [regoseis, "mission", f, "--source", model, "--format", "json"] + args
            out = subprocess.run(cmd, capture_output=True, text=True)
            if out.returncode != 0:
                sys.exit("validation_table: %s failed: %s" % (" ".join(cmd), out.stderr))
            doc = json.loads(out.stdout)
            for k, o in enumerate(doc["observations"]):
                key = "%s#%d" % (stem, k + 1)
                if key not in predictions:
                    observations.append([key, doc["name"], o["description"], o["source"], observed_words(o),
                                         "`%s`" % rel])
                    predictions[key] = []
                predictions[key].append(predicted_words(o))
                agreement.setdefault((model, law), []).append(o["agrees"] if o["comparable"] else None)
    if summary:
        return summary_line(agreement)
    lines = ["| id | event | observation | source | observed | scenario |", "|---|---|---|---|---|---|"]
    lines += ["| " + " | ".join(r) + " |" for r in observations]
    lines += ["", "| id | " + " | ".join("%s, %s law" % (m, l) for m, l, _ in COMBINATIONS) + " |",
              "|---|" + "---|" * len(COMBINATIONS)]
    lines += ["| " + key + " | " + " | ".join(predictions[key]) + " |" for key, *_ in observations]
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--regoseis", default=os.environ.get("REGOSEIS", "build/release/regoseis"))
    ap.add_argument("--root", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    ap.add_argument("--summary", action="store_true",
                    help="one line: how many comparable observations agree under each model and law")
    a = ap.parse_args()
    print(tables(a.regoseis, os.path.abspath(a.root), a.summary))


if __name__ == "__main__":
    main()
