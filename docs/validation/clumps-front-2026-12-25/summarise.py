#!/usr/bin/env python3
"""Tables of the Phi_L = 100 % shape study (issue 20, item 3) from the runs' result documents.

  python3 summarise.py [DIR]     (DIR: this folder; writes DIR/summary.md and prints it)

Per variant (spheres_*, angular_mur0_*, angular_mur_*): mean and sd over seeds of x50 (all mass,
interpolated on the result's 0.2 m deposit bins), x95, x99, the front and the isolated frontal
grains (the result's runout: grains beyond the first along-channel gap wider than its
gap_tolerance_m, engine/observables/runout.cpp), and W1 of the all-mass cumulative curve against
the LIGGGHTS 3.8 stand-in measurement examples/experiments/liggghts_phi_100.json on its 0.2 m
grid (both curves in percent of the released mass, as the stand-in is weighed and the calibration
compares; W1 = sum |F - F_ref| x 0.2 m). x50 and x95 of the stand-in: of its deposited mass.
"""
import glob
import json
import math
import os
import sys

HERE = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
REF = os.path.join(HERE, "..", "..", "..", "examples", "experiments", "liggghts_phi_100.json")
VARIANTS = [("spheres", "spheres, the shipped calibrated model (mu_r 0.2 / 0.1 / 0.2)"),
            ("angular_mur0", "angular clumps (4 spheres), mu_r = 0 on every contact"),
            ("angular_mur", "angular clumps with the shipped mu_r")]


def quantile(edges, cumulative, fraction):
    """x where a cumulative curve (fraction at the bins' right edges) reaches fraction, linearly."""
    x_prev, f_prev = edges[0], 0.0
    for x, f in zip(edges[1:], cumulative):
        if f >= fraction:
            return x if f == f_prev else x_prev + (fraction - f_prev) / (f - f_prev) * (x - x_prev)
        x_prev, f_prev = x, f
    return edges[-1]


def w1_against(ref, edges, cumulative_percent, deposit_share):
    """W1 of the all-mass curves in percent of the released mass (the stand-in's convention: what
    left the channel is missing from both), on the reference's grid."""
    xs, fr = ref["deposit"]["x_m"], ref["deposit"]["cumulative_percent"]["all"]
    right = {round(e, 6): c * deposit_share / 100.0 for e, c in zip(edges[1:], cumulative_percent)}
    fa = []
    for x in xs:  # F of the run at each of the reference's right edges
        key = round(x, 6)
        fa.append(right[key] if key in right else 0.0 if x <= edges[0] + 1e-9 else deposit_share)
    fb = [v / 100.0 for v in fr]
    return sum(abs(a - b) for a, b in zip(fa, fb)) * (xs[1] - xs[0])


def cpu_s(result_path):
    """User CPU seconds of the run (its .time file from /usr/bin/time): steadier than wall time on a
    machine shared with other work."""
    text = open(result_path.replace(".result.json", ".time")).read().split()
    return float(text[text.index("wall") + 1])


def deposit_share(r):
    """The share of the released mass in the deposit (the rest left the channel)."""
    deposit_kg = sum(r["deposit"]["mass_kg"]["all"])
    return deposit_kg / (deposit_kg + r["stats"]["lost_mass_kg"])


def stats(values):
    n = len(values)
    mean = sum(values) / n
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1)) if n > 1 else 0.0
    return mean, sd


def main():
    ref = json.load(open(REF))
    lines = ["| variant | runs | grains | x50, 0.2 m bins (m) | x95, 0.2 m bins (m) | x95, grains (m) | x99, grains (m) | "
             "front (m) | isolated grains | isolated mass (kg) | W1 vs LIGGGHTS (m) | steps | wall (s, 1 thread) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for prefix, label in VARIANTS:
        runs = []
        for path in sorted(glob.glob(os.path.join(HERE, prefix + "_seed*.result.json"))):
            r = json.load(open(path))
            dep = r["deposit"]
            cum = [c / 100.0 for c in dep["cumulative_percent"]["all"]]
            ro = r["runout"]
            runs.append({"grains": r["stats"]["particles_moving"] + r["stats"]["particles_lost"],
                         "x50": quantile(dep["bin_edges_m"], cum, 0.5), "x95b": quantile(dep["bin_edges_m"], cum, 0.95),
                         "x95": ro["x95_m"], "x99": ro["x99_m"],
                         "front": ro["front_x_m"], "isolated": ro["isolated_grains"],
                         "isolated_kg": ro["isolated_mass_kg"],
                         "w1": w1_against(ref, dep["bin_edges_m"], dep["cumulative_percent"]["all"],
                                          deposit_share(r)),
                         "steps": r["stats"]["steps"], "wall": cpu_s(path)})
        if not runs:
            continue
        cell = lambda k, f="%.3f": "%s ± %s" % (f % stats([x[k] for x in runs])[0], f % stats([x[k] for x in runs])[1])
        lines.append("| %s | %d | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            label, len(runs), cell("grains", "%.0f"), cell("x50"), cell("x95b"), cell("x95"), cell("x99"), cell("front"),
            cell("isolated", "%.1f"), cell("isolated_kg"), cell("w1"), cell("steps", "%.0f"), cell("wall", "%.0f")))
    d = ref["deposit"]
    fr = [c / d["cumulative_percent"]["all"][-1] for c in d["cumulative_percent"]["all"]]
    edges = [d["x_m"][0] - (d["x_m"][1] - d["x_m"][0])] + d["x_m"]
    lines.append("| LIGGGHTS 3.8 stand-in (paper model, spheres + mu_r 0.2; its runout_m %.3f) | 1 | – | %.3f | %.3f | – | – "
                 "| – | – | – | 0 | – | – |" % (ref["runout_m"], quantile(edges, fr, 0.5), quantile(edges, fr, 0.95)))
    text = "\n".join(lines) + "\n"
    open(os.path.join(HERE, "summary.md"), "w").write(text)
    print(text)


if __name__ == "__main__":
    main()
