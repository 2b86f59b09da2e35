#!/usr/bin/env python3
"""Timing figures of one flow run, Scree or LIGGGHTS, as one JSON line (used by bench/flume-vs-liggghts).

  timing.py scree RESULT.json STATE.json PROCESS_WALL_S
  timing.py liggghts LOG PROCESS_WALL_S

Fields: moving (grains at the start), fixed, steps, wall_s (Scree: the run's wall time, from the
spec to the result, scenario build included; LIGGGHTS: its "Loop time", setup excluded),
process_wall_s (the whole process, reading the input included), moving_steps (sum over steps of
the moving grains; grains that leave the channel stop counting), mps_per_s = moving_steps / wall_s,
ke_final_j (kinetic energy of the grains at the end, translational + rotational).
"""
import json
import re
import sys


def scree(result_path, state_path, process_wall_s):
    with open(result_path) as f:
        r = json.load(f)
    with open(state_path) as f:
        state = json.load(f)
    st = r["stats"]
    moving0 = sum(1 for p in state["particles"] if not p["fixed"])
    series = r.get("series", {})
    ke_mean = series.get("kinetic_energy_mean_j", [0.0])[-1]
    return {"code": "scree", "moving": moving0, "fixed": st["particles_fixed"], "steps": st["steps"],
            "wall_s": st["wall_s"], "process_wall_s": process_wall_s,
            "moving_steps": st["particle_steps_per_s"] * st["wall_s"], "mps_per_s": st["particle_steps_per_s"],
            "threads": st["threads"], "lost": st["particles_lost"],
            "ke_final_j": ke_mean * st["particles_moving"], "simulated_time_s": st["simulated_time_s"]}


def liggghts(log_path, process_wall_s):
    with open(log_path) as f:
        text = f.read()
    loop = re.search(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", text)
    if not loop:
        sys.exit("%s: no 'Loop time' line (LIGGGHTS failed?)" % log_path)
    loop_s, procs, steps, atoms = float(loop.group(1)), int(loop.group(2)), int(loop.group(3)), int(loop.group(4))
    # Thermo table of the run: Step Atoms v_moving KinEng c_rke [c_vmax] (the whole-run decks
    # add the fastest grain's speed for their at-rest rule)
    rows = []
    headers = list(re.finditer(r"^\s*Step\s+Atoms.*$", text[:loop.start()], re.M))
    if not headers:
        sys.exit("%s: no thermo table" % log_path)
    block = text[headers[-1].end():loop.start()].splitlines()
    for line in block:
        v = line.split()
        if len(v) not in (5, 6):
            continue
        try:
            rows.append((int(v[0]), int(v[1]), int(float(v[2])), float(v[3]), float(v[4])))
        except ValueError:
            continue  # a warning or other text between thermo lines
    moving_steps = 0.0
    for (s0, _, m0, _, _), (s1, _, m1, _, _) in zip(rows, rows[1:]):
        moving_steps += 0.5 * (m0 + m1) * (s1 - s0)
    moving0 = rows[0][2]
    return {"code": "liggghts", "moving": moving0, "fixed": rows[0][1] - moving0, "steps": steps,
            "wall_s": loop_s, "process_wall_s": process_wall_s, "moving_steps": moving_steps,
            "mps_per_s": moving_steps / loop_s if loop_s > 0 else 0.0, "threads": procs,
            "lost": moving0 - rows[-1][2], "ke_final_j": rows[-1][3] + rows[-1][4]}


def main(argv):
    if len(argv) == 4 and argv[0] == "scree":
        print(json.dumps(scree(argv[1], argv[2], float(argv[3]))))
    elif len(argv) == 3 and argv[0] == "liggghts":
        print(json.dumps(liggghts(argv[1], float(argv[2]))))
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])
