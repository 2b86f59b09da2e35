#!/usr/bin/env python3
"""Scree deposits against LIGGGHTS deposits of the same cases: the numbers of docs/validation.md.

  compare_deposits.py --case NAME SPEC SCREE_FINAL.json LIGGGHTS_final.dump [--case ...]
                      [--markdown]

For each case (the job spec, Scree's final grains from `scree-sim run --final-state-out`, and
LIGGGHTS's final dump of the same flow from the same settled tank): per curve (all, and each
species of a mixture) the Wasserstein-1 distance W1 = integral |F_scree(x) - F_liggghts(x)| dx of
the cumulative mass fractions of each code's own deposit (bench/liggghts/deposit.py), x50 and x95
of each code, the large-minus-small centroid separation of each code (mixtures: the first species
minus the second, mass-weighted mean channel x), and the grains that left the channel. The reference may also be a Scree final state (.json):
a run with contact.preset liggghts-3.8 standing in for LIGGGHTS, or an experiment document
(examples/experiments/*.json, where the dump it was made from is not at hand: the comparison is
then on its 0.2 m bins). Channel x
as in deposit.py (docs/flume.md). Checks of issue 14: W1(all) <= 0.15 m, |dx50| <= 0.15 m,
|d separation| <= 0.1 m.
"""
import argparse
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import deposit  # noqa: E402

W1_LIMIT_M, X50_LIMIT_M, SEPARATION_LIMIT_M = 0.15, 0.15, 0.10


def scree_grains(path, profile, names):
    return [g[:3] for g in deposit.typed_grains_from_scree(path, profile, names)]


def liggghts_grains(path, profile, spec):
    return [g[:3] for g in deposit.typed_grains_from_liggghts(path, profile, spec)]


def subset(grains, name):
    return [(x, m) for x, m, s in grains if name == "all" or s == name]


def centroid(grains):
    total = sum(m for _, m in grains)
    return sum(x * m for x, m in grains) / total if total else float("nan")


def binned_quantile(xs, cumulative, fraction):
    """x where a cumulative curve sampled at the bins' right edges xs reaches fraction (linear)."""
    x_prev, f_prev = xs[0] - (xs[1] - xs[0]), 0.0
    for x, f in zip(xs, cumulative):
        if f >= fraction:
            return x if f == f_prev else x_prev + (fraction - f_prev) / (f - f_prev) * (x - x_prev)
        x_prev, f_prev = x, f
    return xs[-1]


def compare_with_experiment(name, spec, scree, names, experiment_path):
    """The reference is an experiment document (a weighed deposit: cumulative percent at the right
    edges of its bins): Scree's deposit is weighed on the same bins, both curves are normalised to
    their own mass on the grid, and W1 = sum |F_scree - F_ref| x bin width (the bins' resolution)."""
    exp = deposit.read_json(experiment_path)
    xs = exp["deposit"]["x_m"]
    width = xs[1] - xs[0]
    row = {"case": name, "grains_scree": len(scree), "grains_liggghts": -1, "reference": "experiment (binned)",
           "curves": {}}
    for curve, ref in exp["deposit"]["cumulative_percent"].items():
        a = subset(scree, curve)
        if (curve != "all" and len(names) < 2) or not a or not ref or ref[-1] <= 0:
            continue
        total = sum(m for _, m in a)
        fa = [sum(m for x, m in a if x <= e) / total for e in xs]
        fa = [v / fa[-1] for v in fa] if fa[-1] > 0 else fa
        fb = [v / ref[-1] for v in ref]
        row["curves"][curve] = {"w1_m": sum(abs(u - v) for u, v in zip(fa, fb)) * width,
                                "x50_scree_m": deposit.quantile(a, 0.5), "x50_liggghts_m": binned_quantile(xs, fb, 0.5),
                                "x95_scree_m": deposit.quantile(a, 0.95), "x95_liggghts_m": binned_quantile(xs, fb, 0.95)}
    return row


def compare(name, spec_path, scree_path, liggghts_path):
    spec = deposit.read_json(spec_path)
    profile = deposit.Profile(spec.get("flume", {}))
    names = [s["name"] for s in spec["species"]]
    s = scree_grains(scree_path, profile, names)
    if liggghts_path.endswith(".json"):
        with open(liggghts_path) as f:
            is_experiment = "deposit" in json.load(f)
        if is_experiment:
            row = compare_with_experiment(name, spec, s, names, liggghts_path)
            a = row["curves"]["all"]
            row["meets"] = a["w1_m"] <= W1_LIMIT_M and abs(a["x50_scree_m"] - a["x50_liggghts_m"]) <= X50_LIMIT_M
            return row
    # The reference: a LIGGGHTS dump, or a Scree final state (a liggghts-3.8 preset run standing in
    # for LIGGGHTS where no LIGGGHTS run exists; say so in the case's name).
    g = scree_grains(liggghts_path, profile, names) if liggghts_path.endswith(".json") else \
        liggghts_grains(liggghts_path, profile, spec)
    row = {"case": name, "grains_scree": len(s), "grains_liggghts": len(g), "curves": {}}
    for curve in ["all"] + (names if len(names) > 1 else []):
        a, b = subset(s, curve), subset(g, curve)
        if not a or not b:
            continue
        row["curves"][curve] = {"w1_m": deposit.w1(a, b), "x50_scree_m": deposit.quantile(a, 0.5),
                                "x50_liggghts_m": deposit.quantile(b, 0.5), "x95_scree_m": deposit.quantile(a, 0.95),
                                "x95_liggghts_m": deposit.quantile(b, 0.95)}
    if len(names) == 2:
        row["separation_scree_m"] = centroid(subset(s, names[0])) - centroid(subset(s, names[1]))
        row["separation_liggghts_m"] = centroid(subset(g, names[0])) - centroid(subset(g, names[1]))
    a = row["curves"]["all"]
    row["meets"] = a["w1_m"] <= W1_LIMIT_M and abs(a["x50_scree_m"] - a["x50_liggghts_m"]) <= X50_LIMIT_M and (
        "separation_scree_m" not in row or abs(row["separation_scree_m"] - row["separation_liggghts_m"]) <= SEPARATION_LIMIT_M)
    return row


def markdown(rows):
    out = ["| case | grains Scree / LIGGGHTS | W1 all (m) | x50 Scree / LIGGGHTS (m) | x95 Scree / LIGGGHTS (m) "
           "| W1 large / small (m) | separation Scree / LIGGGHTS (m) | meets |",
           "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        a = r["curves"]["all"]
        species = [k for k in r["curves"] if k != "all"]
        w1s = " / ".join("%.3f" % r["curves"][k]["w1_m"] for k in species) or "–"
        sep = ("%.3f / %.3f" % (r["separation_scree_m"], r["separation_liggghts_m"])) if "separation_scree_m" in r else "–"
        ref_grains = "%d" % r["grains_liggghts"] if r["grains_liggghts"] >= 0 else "binned"
        out.append("| %s | %d / %s | %.3f | %.3f / %.3f | %.3f / %.3f | %s | %s | %s |" % (
            r["case"], r["grains_scree"], ref_grains, a["w1_m"], a["x50_scree_m"], a["x50_liggghts_m"],
            a["x95_scree_m"], a["x95_liggghts_m"], w1s, sep, "yes" if r["meets"] else "**no**"))
    return "\n".join(out)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--case", nargs=4, action="append", required=True,
                    metavar=("NAME", "SPEC", "SCREE_FINAL", "LIGGGHTS_DUMP"))
    ap.add_argument("--markdown", action="store_true", help="a Markdown table instead of JSON")
    args = ap.parse_args(argv)
    rows = [compare(*c) for c in args.case]
    print(markdown(rows) if args.markdown else json.dumps(rows, indent=1))


if __name__ == "__main__":
    main(sys.argv[1:])
