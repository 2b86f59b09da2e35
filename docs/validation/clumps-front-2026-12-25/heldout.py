#!/usr/bin/env python3
"""Does the shape row's calibrated stand-in (rolling resistance 0.455, dem_confusion_shape_row.log)
carry to a held-out mixture? On the reduced flume of the DEM trials (tests/support/reduced_flume.cpp)
with a two-size mixture the trials never saw: the "measurement" made with angular clumps (mu_r 0),
the model with spheres at mu_r 0 (the base) and at the calibrated 0.455 (rolling model epsd2, as
the workflow's candidate sets it). W1 of the all, large and small cumulative curves (percent of the
released mass, on the runs' 0.025 m bins) between every measurement seed and every model seed.

  python3 heldout.py SCREE_SIM [DIR]     (writes DIR/heldout/*.json and DIR/heldout.md)
"""
import itertools
import json
import os
import subprocess
import sys

SIM = sys.argv[1]
HERE = sys.argv[2] if len(sys.argv) > 2 else os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "heldout")
SEEDS = [1, 2, 3]
BASE = {
    "name": "reduced-flume-mixture",
    "flume": {"width_m": 0.1, "side_wall_height_m": 0.12,
              "segments": [{"length_m": 0.3, "angle_deg": 32}, {"length_m": 1.0, "angle_deg": 0}],
              "tank": {"length_m": 0.1, "wall_height_m": 0.2}, "base": {"kind": "flat"}},
    "material": {"youngs_modulus_pa": 5e6, "poisson_ratio": 0.25},
    "species": [{"name": "large", "mass_kg": 0.4, "diameter_min_m": 0.014, "diameter_max_m": 0.018},
                {"name": "small", "mass_kg": 0.4, "diameter_min_m": 0.008, "diameter_max_m": 0.010}],
    "contact": {"rolling_model": "epsd2", "flow_flow": {"rolling_friction": 0.0},
                "flow_base": {"friction": 0.45, "rolling_friction": 0.0}, "flow_wall": {"rolling_friction": 0.0}},
    "run": {"end_time_s": 1.5, "output_interval_s": 0.25, "settle_max_time_s": 0.25,
            "at_rest": {"max_speed_m_s": 0.03, "hold_s": 0.1, "min_time_s": 0.3}},
    "observables": {"deposit_bin_width_m": 0.025},
}
VARIANTS = {"measurement_angular_clumps": ("angular", 0.0), "spheres_mu_r_0": (None, 0.0),
            "spheres_mu_r_0.455": (None, 0.455)}


def run(variant, seed):
    shape, mu_r = VARIANTS[variant]
    spec = json.loads(json.dumps(BASE))
    spec["name"] = f"heldout-{variant}-seed{seed}"
    spec["run"]["seed"] = seed
    spec["contact"]["flow_flow"]["rolling_friction"] = mu_r
    if shape:
        for s in spec["species"]:
            s["shape"] = {"clump": shape}
    path = os.path.join(OUT, f"{variant}_seed{seed}.json")
    json.dump(spec, open(path, "w"), indent=1)
    result = path.replace(".json", ".result.json")
    if not os.path.exists(result):
        subprocess.run([SIM, "run", path, "--out", result, "--threads", "1", "--no-tank-cache"], check=True,
                       stdout=subprocess.DEVNULL)
    return json.load(open(result))


def curve(r, name):
    """Cumulative fraction of the released mass of `name` at the right edges, by x (m)."""
    dep = r["deposit"]
    mass = dep["mass_kg"][name]
    lost = r["stats"]["lost_mass_kg"] if name == "all" else r["stats"]["lost_mass_by_species_kg"][name]
    total = sum(mass) + lost
    out, acc = {}, 0.0
    for e, m in zip(dep["bin_edges_m"][1:], mass):
        acc += m
        out[round(e, 6)] = acc / total
    return out, round(dep["bin_edges_m"][0], 6)


def w1(a, b, width=0.025):
    (fa, lo_a), (fb, lo_b) = a, b
    xs = sorted(set(fa) | set(fb))
    last_a, last_b = max(fa.values()), max(fb.values())
    value = lambda f, lo, last, x: f[x] if x in f else (0.0 if x <= lo + 1e-9 else last)
    return sum(abs(value(fa, lo_a, last_a, x) - value(fb, lo_b, last_b, x)) for x in xs) * width


def main():
    os.makedirs(OUT, exist_ok=True)
    runs = {v: [run(v, s) for s in SEEDS] for v in VARIANTS}
    lines = ["| model | W1 all (m) | W1 large (m) | W1 small (m) | x95 model (m) | x95 measurement (m) |",
             "|---|---|---|---|---|---|"]
    meas = runs["measurement_angular_clumps"]
    for v in ("spheres_mu_r_0", "spheres_mu_r_0.455"):
        cells = []
        for name in ("all", "large", "small"):
            values = [w1(curve(a, name), curve(b, name)) for a, b in itertools.product(runs[v], meas)]
            cells.append("%.3f (%.3f–%.3f)" % (sum(values) / len(values), min(values), max(values)))
        x95 = sum(r["runout"]["x95_m"] for r in runs[v]) / len(SEEDS)
        x95m = sum(r["runout"]["x95_m"] for r in meas) / len(SEEDS)
        lines.append("| %s | %s | %.3f | %.3f |" % (v, " | ".join(cells), x95, x95m))
    # The measurement's own seed spread: W1 between its seeds.
    spread = [w1(curve(a, "all"), curve(b, "all")) for a, b in itertools.combinations(meas, 2)]
    lines.append("| (measurement seed against seed) | %.3f (%.3f–%.3f) | | | | |"
                 % (sum(spread) / len(spread), min(spread), max(spread)))
    text = "\n".join(lines) + "\n"
    open(os.path.join(HERE, "heldout.md"), "w").write(text)
    print(text)


if __name__ == "__main__":
    main()
