#!/usr/bin/env python3
"""Angle of repose of the tiny heap of the repose tests (tests/repose/repose_run_test.cpp: 1 kg of
8-12 mm grains, a 0.1 m cylinder lifted at 0.2 m/s from a plate of 6 mm spheres, E = 1e7 Pa,
mu 0.5 and mu_r 0 on every contact) for spheres and each clump of the library, 3 seeds each.

  for f in *_seed*.json; do scree-sim run $f --out ${f%.json}.result.json --threads 1; done
  python3 summarise.py        (writes summary.md)
"""
import glob
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
rows = ["| grains | runs | angle of repose (deg), mean ± sd | seeds | grains per heap | wall (s) |", "|---|---|---|---|---|---|"]
for shape in ("spheres", "angular", "flat", "elongated", "rod"):
    runs = [json.load(open(p)) for p in sorted(glob.glob(os.path.join(HERE, shape + "_seed*.result.json")))]
    if not runs:
        continue
    angles = [r["angle_deg"] for r in runs]
    mean = sum(angles) / len(angles)
    sd = math.sqrt(sum((a - mean) ** 2 for a in angles) / (len(angles) - 1)) if len(angles) > 1 else 0.0
    rows.append("| %s | %d | %.1f ± %.1f | %s | %d | %.0f |" % (
        shape, len(runs), mean, sd, ", ".join("%.1f" % a for a in angles), sum(r["stats"]["grains"] for r in runs) / len(runs),
        sum(r["stats"]["wall_s"] for r in runs) / len(runs)))
text = "\n".join(rows) + "\n"
open(os.path.join(HERE, "summary.md"), "w").write(text)
print(text)
