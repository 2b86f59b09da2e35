#!/usr/bin/env python3
"""Deposits of Scree and LIGGGHTS on the same flume, compared along the channel.

  deposit.py SPEC --scree FINAL.json [--liggghts final.dump] [--json OUT.json]

FINAL.json is what `scree-sim run ... --final-state-out` writes (the grains at the last output
time); final.dump is LIGGGHTS's `write_dump ... custom id type x y z radius` of the grains.
Each grain's channel x is its curvilinear distance along the bed (docs/flume.md,
engine/flume/flume_profile.hpp: x = 0 at the start of the last segment, the tank floor upstream
of segment 0, the end pieces extended, closest point of the bed polyline in the x-z plane).
Printed per code: grains, mass, x95 and x99 (the x at which the cumulative mass reaches 95 % /
99 %, interpolated between grain midpoints as engine/observables/mass_along_x.cpp does), and
between the codes the W1 distance of the cumulative mass curves, W1 = integral |F_a(x) - F_b(x)| dx
with F the fraction of the code's own deposit mass upstream of x (m).
"""
import argparse
import json
import math
import random
import sys

DEFAULT_SEGMENTS = [{"length_m": 2.0, "angle_deg": 38.3}, {"length_m": 1.5, "angle_deg": 17.5},
                    {"length_m": 3.0, "angle_deg": 0.0}]
DEFAULT_TANK = {"length_m": 0.5, "floor": "continue_slope"}
DEFAULT_DENSITY = 2650.0


class Profile:
    """The bed polyline (x-z plane), built backwards from the origin as FlumeProfile does."""

    def __init__(self, flume):
        segs = flume.get("segments", DEFAULT_SEGMENTS)
        tank = dict(DEFAULT_TANK)
        tank.update(flume.get("tank", {}))
        pieces = [None] * (len(segs) + 1)
        end = (0.0, 0.0)
        x_end = 0.0
        for k in range(len(segs) - 1, -1, -1):
            a = math.radians(segs[k].get("angle_deg", 0.0))
            d = (math.cos(a), -math.sin(a))
            n = (math.sin(a), math.cos(a))
            length = segs[k]["length_m"]
            if k == len(segs) - 1:
                start, x0 = (0.0, 0.0), 0.0
            else:
                start, x0 = (end[0] - length * d[0], end[1] - length * d[1]), x_end - length
            pieces[k + 1] = {"start": start, "d": d, "n": n, "length": length, "x0": x0}
            end, x_end = start, x0
        a = 0.0 if tank["floor"] == "horizontal" else math.radians(segs[0].get("angle_deg", 0.0))
        d = (math.cos(a), -math.sin(a))
        first = pieces[1]
        length = tank["length_m"]
        pieces[0] = {"start": (first["start"][0] - length * d[0], first["start"][1] - length * d[1]), "d": d,
                     "n": (math.sin(a), math.cos(a)), "length": length, "x0": first["x0"] - length}
        self.pieces = pieces

    def channel_x(self, x, z):
        last = len(self.pieces) - 1
        best = (math.inf, 0.0)
        for i, p in enumerate(self.pieces):
            qx, qz = x - p["start"][0], z - p["start"][1]
            t = qx * p["d"][0] + qz * p["d"][1]
            if i > 0 and t < 0.0:
                t = 0.0
            if i < last and t > p["length"]:
                t = p["length"]
            ex, ez = qx - t * p["d"][0], qz - t * p["d"][1]
            d2 = ex * ex + ez * ez
            if d2 < best[0]:
                best = (d2, p["x0"] + t)
        return best[1]


def read_json(path):
    with open(path) as f:
        return json.load(f)


def sphere_mass_kg(density_kg_m3, radius_m):
    return density_kg_m3 * 4.0 / 3.0 * math.pi * radius_m ** 3


def typed_grains_from_scree(path, profile, names=None):
    """(channel x, mass kg, species name, diameter m) of each moving grain of a Scree state (the
    name '' without names)."""
    out = []
    for p in read_json(path)["particles"]:
        if p.get("fixed"):
            continue
        m = sphere_mass_kg(p.get("density", DEFAULT_DENSITY), p["r"])
        out.append((profile.channel_x(p["x"], p["z"]), m, names[p["species"]] if names else "", 2.0 * p["r"]))
    return out


def typed_grains_from_liggghts(path, profile, spec):
    """(channel x, mass kg, species name, diameter m) of each grain of a LIGGGHTS dump (id type x y z
    radius); atom type k + 1 is the spec's species k, other types (base spheres) are left out."""
    species = spec["species"]
    with open(path) as f:
        lines = f.read().splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS"))
    ix = {c: k for k, c in enumerate(lines[start].split()[2:])}
    out = []
    for line in lines[start + 1:]:
        v = line.split()
        if not v:
            continue
        t = int(v[ix["type"]])
        if t < 1 or t > len(species):
            continue  # not a grain (the dump is of the flow group)
        s = species[t - 1]
        r = float(v[ix["radius"]])
        m = sphere_mass_kg(s.get("density_kg_m3", DEFAULT_DENSITY), r)
        out.append((profile.channel_x(float(v[ix["x"]]), float(v[ix["z"]])), m, s["name"], 2.0 * r))
    return out


def grains_from_scree(path, profile):
    return [(x, m) for x, m, _, _ in typed_grains_from_scree(path, profile)]


def grains_from_liggghts(path, profile, spec):
    return [(x, m) for x, m, _, _ in typed_grains_from_liggghts(path, profile, spec)]


def quantile(grains, fraction):
    """engine/observables/mass_along_x.cpp: linear between the grains' midpoint cumulative masses."""
    g = sorted(grains)
    total = sum(m for _, m in g)
    target = min(max(fraction, 0.0), 1.0) * total
    before = prev_mid = 0.0
    for k, (x, m) in enumerate(g):
        mid = before + 0.5 * m
        if mid >= target:
            if k == 0 or mid == prev_mid:
                return x
            t = (target - prev_mid) / (mid - prev_mid)
            return g[k - 1][0] + t * (x - g[k - 1][0])
        prev_mid = mid
        before += m
    return g[-1][0]


def w1(a, b):
    """Integral of |F_a - F_b| over x, F = step cumulative mass fraction of each deposit."""
    ta, tb = sum(m for _, m in a), sum(m for _, m in b)
    events = sorted([(x, m / ta, 0.0) for x, m in a] + [(x, 0.0, m / tb) for x, m in b])
    fa = fb = 0.0
    total = 0.0
    prev_x = None
    for x, da, db in events:
        if prev_x is not None:
            total += abs(fa - fb) * (x - prev_x)
        fa += da
        fb += db
        prev_x = x
    return total


def summary(grains):
    return {"grains": len(grains), "mass_kg": sum(m for _, m in grains),
            "x95_m": quantile(grains, 0.95), "x99_m": quantile(grains, 0.99)}


def mean_sd(values):
    n = len(values)
    mean = sum(values) / n
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1)) if n > 1 else 0.0
    return mean, sd


def ensemble_difference(runs_b, runs_a, resamples=2000, seed=20261215):
    """Two ensembles of deposits (lists of runs, each a list of grains). The x95 of each run, their
    means and the relative difference B vs A of the means; the same for the pooled deposits (all
    runs' grains together) and their W1. Intervals: percentile bootstrap over runs (each ensemble
    resampled with replacement, seeded, so the numbers repeat), 90 % two-sided, i.e. the
    two one-sided tests of equivalence at the 5 % level (Schuirmann 1987, J. Pharmacokin.
    Biopharm. 15, 657) when both bounds lie inside +-5 %. Pooled deposits are resampled fewer
    times (W1 over thousands of grains is the slow part)."""
    x95_b = [quantile(g, 0.95) for g in runs_b]
    x95_a = [quantile(g, 0.95) for g in runs_a]
    mb, sb = mean_sd(x95_b)
    ma, sa = mean_sd(x95_a)
    rng = random.Random(seed)

    def pick(values):
        return [values[rng.randrange(len(values))] for _ in values]

    def interval(samples):
        samples = sorted(samples)
        return [samples[int(0.05 * (len(samples) - 1))], samples[int(math.ceil(0.95 * (len(samples) - 1)))]]

    mean_diff = [100.0 * (sum(b) / len(b) / (sum(a) / len(a)) - 1.0) for b, a in
                 ((pick(x95_b), pick(x95_a)) for _ in range(resamples))]
    index_b, index_a = list(range(len(runs_b))), list(range(len(runs_a)))
    pooled_diff, pooled_w1 = [], []
    for _ in range(max(resamples // 10, 100)):
        gb = [g for k in pick(index_b) for g in runs_b[k]]
        ga = [g for k in pick(index_a) for g in runs_a[k]]
        pooled_diff.append(100.0 * (quantile(gb, 0.95) / quantile(ga, 0.95) - 1.0))
        pooled_w1.append(w1(gb, ga))
    all_b = [g for run in runs_b for g in run]
    all_a = [g for run in runs_a for g in run]
    e = {"runs_b": len(runs_b), "runs_a": len(runs_a),
         "x95_mean_b_m": mb, "x95_sd_b_m": sb, "x95_se_b_m": sb / math.sqrt(len(x95_b)),
         "x95_mean_a_m": ma, "x95_sd_a_m": sa, "x95_se_a_m": sa / math.sqrt(len(x95_a)),
         "x95_mean_diff_percent": 100.0 * (mb / ma - 1.0), "x95_mean_diff_percent_90": interval(mean_diff),
         "pooled_x95_b_m": quantile(all_b, 0.95), "pooled_x95_a_m": quantile(all_a, 0.95),
         "pooled_w1_m": w1(all_b, all_a), "pooled_w1_m_90": interval(pooled_w1)}
    e["pooled_x95_diff_percent"] = 100.0 * (e["pooled_x95_b_m"] / e["pooled_x95_a_m"] - 1.0)
    e["pooled_x95_diff_percent_90"] = interval(pooled_diff)
    e["within_5_percent_shown"] = all(-5.0 <= v <= 5.0 for v in e["x95_mean_diff_percent_90"] + e["pooled_x95_diff_percent_90"])
    return e


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("spec")
    ap.add_argument("--scree", action="append", default=[], metavar="LABEL=FINAL.json",
                    help="a Scree final state (repeatable; LABEL= optional)")
    ap.add_argument("--liggghts", action="append", default=[], metavar="LABEL=final.dump",
                    help="a LIGGGHTS final dump (repeatable)")
    ap.add_argument("--json", help="also write the numbers here")
    ap.add_argument("--pair", action="append", default=[], metavar="B:A",
                    help="print W1 and the x95 difference of deposit B against A (repeatable; default: every pair)")
    ap.add_argument("--pool", action="append", default=[], metavar="NAME=L1,L2,...",
                    help="a deposit made of the grains of several (each run's grains keep their mass; the runs "
                         "release the same mass, so each counts equally): the ensemble's deposit (repeatable)")
    ap.add_argument("--band", action="append", default=[], metavar="REF:L1,L2,...",
                    help="a perturbation band: W1 and x95 of each Lk against REF, and the spread of x95 over "
                         "REF and all Lk (repeatable)")
    ap.add_argument("--ensemble", action="append", default=[], metavar="B=L1,L2,...:A=M1,M2,...",
                    help="two ensembles of runs (e.g. LIGGGHTS's and Scree's from perturbed states): mean x95 "
                         "of each run +- standard error, the difference B vs A in %% with a 90 %% bootstrap "
                         "interval, and whether that interval lies within +-5 %% (repeatable)")
    args = ap.parse_args(argv)
    spec = read_json(args.spec)
    profile = Profile(spec.get("flume", {}))

    def labelled(items, default):
        for k, item in enumerate(items):
            label, _, path = item.rpartition("=")
            yield (label or "%s%d" % (default, k + 1)), path

    deposits = [(label, grains_from_scree(path, profile)) for label, path in labelled(args.scree, "scree")]
    deposits += [(label, grains_from_liggghts(path, profile, spec)) for label, path in labelled(args.liggghts, "liggghts")]
    for pool in args.pool:
        name, _, members = pool.partition("=")
        found = dict(deposits)
        deposits.append((name, [g for m in members.split(",") if m for g in found[m]]))
    result = {"deposits": {}, "w1_m": {}}
    print("%-24s %7s %9s %9s %9s" % ("deposit", "grains", "mass_kg", "x95_m", "x99_m"))
    for label, grains in deposits:
        s = summary(grains)
        result["deposits"][label] = s
        print("%-24s %7d %9.4f %9.4f %9.4f" % (label, s["grains"], s["mass_kg"], s["x95_m"], s["x99_m"]))
    by_label = dict(deposits)

    def compare(lb, la):
        d = w1(by_label[la], by_label[lb])
        xa, xb = result["deposits"][la]["x95_m"], result["deposits"][lb]["x95_m"]
        rel = 100.0 * (xb - xa) / abs(xa) if xa != 0 else float("nan")
        result["w1_m"]["%s vs %s" % (lb, la)] = {"w1_m": d, "x95_diff_percent": rel}
        return d, rel

    if args.pair:
        pairs = [tuple(p.split(":", 1)) for p in args.pair]
    else:
        pairs = [(deposits[j][0], deposits[i][0]) for i in range(len(deposits)) for j in range(i + 1, len(deposits))]
    if pairs:
        print("%-56s %8s %11s" % ("pair (b vs a)", "W1_m", "x95 b-a %"))
        for lb, la in pairs:
            d, rel = compare(lb, la)
            print("%-56s %8.4f %11.1f" % ("%s vs %s" % (lb, la), d, rel))
    result["bands"] = {}
    for band in args.band:
        ref, _, members = band.partition(":")
        members = [m for m in members.split(",") if m]
        rows = [compare(m, ref) for m in members]
        x95 = [result["deposits"][l]["x95_m"] for l in [ref] + members]
        mean = sum(x95) / len(x95)
        spread = {"reference": ref, "members": members,
                  "w1_m_max": max(d for d, _ in rows) if rows else 0.0,
                  "x95_diff_percent_max_abs": max(abs(r) for _, r in rows) if rows else 0.0,
                  "x95_min_m": min(x95), "x95_max_m": max(x95), "x95_mean_m": mean,
                  "x95_range_percent_of_mean": 100.0 * (max(x95) - min(x95)) / mean if mean else float("nan")}
        result["bands"][ref] = spread
        print("band of %s (%d perturbed runs): W1 vs it up to %.4f m, x95 vs it up to %.1f %%; x95 over all %d: "
              "%.4f .. %.4f m (range %.1f %% of the mean %.4f m)" %
              (ref, len(members), spread["w1_m_max"], spread["x95_diff_percent_max_abs"], len(x95),
               spread["x95_min_m"], spread["x95_max_m"], spread["x95_range_percent_of_mean"], mean))
    result["ensembles"] = {}
    for item in args.ensemble:
        (name_b, runs_b), (name_a, runs_a) = [(g.partition("=")[0], [m for m in g.partition("=")[2].split(",") if m])
                                              for g in item.split(":", 1)]
        e = ensemble_difference([by_label[m] for m in runs_b], [by_label[m] for m in runs_a])
        result["ensembles"]["%s vs %s" % (name_b, name_a)] = e
        print("ensemble %s (%d runs) vs %s (%d runs):" % (name_b, e["runs_b"], name_a, e["runs_a"]))
        print("  x95 per run: %.4f +- %.4f m (SD %.4f) vs %.4f +- %.4f m (SD %.4f); difference of the means "
              "%+.1f %%, 90 %% interval [%+.1f, %+.1f] %%" %
              (e["x95_mean_b_m"], e["x95_se_b_m"], e["x95_sd_b_m"], e["x95_mean_a_m"], e["x95_se_a_m"],
               e["x95_sd_a_m"], e["x95_mean_diff_percent"], *e["x95_mean_diff_percent_90"]))
        print("  pooled deposits: x95 %.4f vs %.4f m, %+.1f %%, 90 %% interval [%+.1f, %+.1f] %%; W1 %.4f m "
              "(90 %% interval [%.4f, %.4f])" %
              (e["pooled_x95_b_m"], e["pooled_x95_a_m"], e["pooled_x95_diff_percent"],
               *e["pooled_x95_diff_percent_90"], e["pooled_w1_m"], *e["pooled_w1_m_90"]))
        print("  x95 within 5 %% (both 90 %% intervals inside +-5 %%, i.e. two one-sided tests at 5 %%): %s" %
              ("SHOWN" if e["within_5_percent_shown"] else "not shown"))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(result, f, indent=1)


if __name__ == "__main__":
    main(sys.argv[1:])
