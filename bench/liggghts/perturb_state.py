#!/usr/bin/env python3
"""A settled state with every moving grain displaced by a tiny random amount.

  perturb_state.py STATE.json OUT.json --seed N [--amplitude-m A]

Each moving grain's x, y, z gets an independent uniform offset in [-A, A] (default 1e-7 m, about
1 % of a resting grain's overlap in the quick case: d = (3 m g / (4 E* sqrt R))^(2/3) ~ 8e-6 m for
a 20 mm grain at E = 1e8 Pa); fixed base spheres and walls are untouched. Runs from such states
measure how much a deposit depends on details below any physical resolution (the chaotic
spread of a granular flow), which is the band a code-to-code difference has to be judged against
(bench/flume-vs-liggghts --band).
"""
import argparse
import json
import random
import sys


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("state")
    ap.add_argument("out")
    ap.add_argument("--seed", type=int, required=True)
    ap.add_argument("--amplitude-m", type=float, default=1e-7)
    args = ap.parse_args(argv)
    with open(args.state) as f:
        state = json.load(f)
    if state.get("format") != "scree-settled-state":
        sys.exit("%s: not a Scree settled state" % args.state)
    rng = random.Random(args.seed)
    a = args.amplitude_m
    for p in state["particles"]:
        if p["fixed"]:
            continue
        for k in ("x", "y", "z"):
            p[k] = p[k] + rng.uniform(-a, a)
    with open(args.out, "w") as f:
        json.dump(state, f)


if __name__ == "__main__":
    main(sys.argv[1:])
