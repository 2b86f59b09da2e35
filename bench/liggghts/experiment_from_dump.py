#!/usr/bin/env python3
"""Turns LIGGGHTS deposits (final.dump) into a Scree experiment document (schemas/experiment.schema.json).

  experiment_from_dump.py SPEC final.dump [final.dump ...] --out EXPERIMENT.json
                          [--name NAME] [--bin-width 0.2] [--notes TEXT]

The first dump is the deposit, the others its repeats (other seeds of the same setup). As the
paper weighed its deposits: the mass of each species in 0.2 m bins along the channel (x along the
bed, x = 0 at the start of the runout channel, the slopes and the tank at x < 0), as cumulative
percentages at each bin's right edge, on one grid from the tank's back wall to the channel's end.
With --released STATE.json (the settled tank the LIGGGHTS deck was made from, one per dump) the
percentages are of the mass released, as Scree's result curves are (engine/calibrate/
result_curves.hpp): grains that left the channel count as mass beyond its end, so a curve reaches
100 % minus the lost share. Without it they are of the deposit's own mass.
runout_m is the front as engine/observables/front_position.cpp finds it: from the grain at half
the mass, the last grain before a gap along x wider than twice the largest diameter.
"""
import argparse
import datetime
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import deposit  # noqa: E402  (Profile, grains_from_liggghts: the same channel x as deposit.py)

typed_grains = deposit.typed_grains_from_liggghts


def grid(spec, bin_width):
    """Right edges from the tank's back wall (rounded down to the bin width) to the channel's end."""
    flume = spec.get("flume", {})
    segments = flume.get("segments", deposit.DEFAULT_SEGMENTS)
    tank = dict(deposit.DEFAULT_TANK)
    tank.update(flume.get("tank", {}))
    upstream = sum(s["length_m"] * math.cos(math.radians(s.get("angle_deg", 0.0))) for s in segments[:-1])
    upstream += tank["length_m"]
    first = math.floor(-upstream / bin_width) * bin_width
    end = segments[-1]["length_m"]
    n = int(round((end - first) / bin_width))
    return [round(first + bin_width * (k + 1), 10) for k in range(n)]


def released_mass(state_path, names):
    """Mass (kg) of each species, and of all, among the moving grains of a Scree settled state."""
    state = deposit.read_json(state_path)
    state_names = state.get("species_names", names)
    out = {"all": 0.0}
    for p in state["particles"]:
        if p.get("fixed"):
            continue
        m = deposit.sphere_mass_kg(p.get("density", deposit.DEFAULT_DENSITY), p["r"])
        name = state_names[p["species"]]
        out[name] = out.get(name, 0.0) + m
        out["all"] += m
    return out


def curves(grains, edges, names, released=None):
    out = {}
    for name in ["all"] + names:
        g = [(x, m) for x, m, s, _ in grains if name == "all" or s == name]
        total = released.get(name, 0.0) if released else sum(m for _, m in g)
        if total <= 0:
            continue
        # The released mass (from the spec) and the dump's grain masses differ by round-off, so a
        # complete deposit can sum to 100.000001 %: the schema allows [0, 100].
        out[name] = [min(100.0, round(100.0 * sum(m for x, m in g if x <= e) / total, 6)) for e in edges]
    return out


def front(grains):
    g = sorted((x, m) for x, m, _, _ in grains)
    tolerance = 2.0 * max(d for _, _, _, d in grains)
    half = 0.5 * sum(m for _, m in g)
    k, cumulative = 0, g[0][1]
    while cumulative < half and k + 1 < len(g):
        k += 1
        cumulative += g[k][1]
    while k + 1 < len(g) and g[k + 1][0] - g[k][0] <= tolerance:
        k += 1
    return g[k][0]


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("spec")
    ap.add_argument("dumps", nargs="+")
    ap.add_argument("--out", required=True)
    ap.add_argument("--name")
    ap.add_argument("--bin-width", type=float, default=0.2)
    ap.add_argument("--notes", default="")
    ap.add_argument("--released", nargs="*", default=[],
                    help="settled states the decks were made from (one per dump): percentages of the released mass")
    args = ap.parse_args(argv)
    if args.released and len(args.released) != len(args.dumps):
        ap.error("--released needs one settled state per dump")
    spec = deposit.read_json(args.spec)
    profile = deposit.Profile(spec.get("flume", {}))
    edges = grid(spec, args.bin_width)
    names = [s["name"] for s in spec["species"]]
    deposits = [typed_grains(p, profile, spec) for p in args.dumps]
    released = [released_mass(p, names) for p in args.released] or [None] * len(deposits)
    doc = {
        "name": args.name or spec.get("name", "experiment"),
        "lab": "LIGGGHTS 3.8 stand-in (bench/liggghts)",
        "date": datetime.date.today().isoformat(),
        "flume": spec.get("flume", {}),
        "species": spec["species"],
        "deposit": {"x_m": edges, "cumulative_percent": curves(deposits[0], edges, names, released[0])},
        "runout_m": round(front(deposits[0]), 6),
        "notes": args.notes,
    }
    if "material" in spec:
        doc["material"] = spec["material"]
    if len(deposits) > 1:
        doc["repeats"] = [{"x_m": edges, "cumulative_percent": curves(d, edges, names, r)}
                         for d, r in zip(deposits, released)]
    with open(args.out, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")
    for k, d in enumerate(deposits):
        print("%s: %d grains, %.3f kg, front %.3f m" % (args.dumps[k], len(d), sum(m for _, m, _, _ in d), front(d)))


if __name__ == "__main__":
    main(sys.argv[1:])
