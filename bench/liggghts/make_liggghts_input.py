#!/usr/bin/env python3
"""Writes a LIGGGHTS 3.8 input deck for the FLOW phase of a Scree flume job.

Inputs: a Scree job spec (docs/job-spec.md) and the settled state Scree wrote at the gate opening
(`scree-sim run JOB.json --out R.json --state-out STATE.json`, format in
engine/scenario/settled_state.hpp). Both codes then start from the very same grains.
With --whole-run the state is the unsettled fill instead (the same command with
run.settle_max_time_s = 0) and the deck does the whole job as scree-sim run does: settling behind
the gate (a primitive plane wall, removed when it opens) until the spec's run.settle_at_rest rule
holds, then the flow until run.at_rest holds (bench/paper-time-to-solution).

Output directory:
  in.flow          the input script (run it from that directory: liggghts -in in.flow)
  data.flow        atoms: the moving grains (types 1..S, one per species) and the fixed base
                   spheres (type S+1); ids 1..M for the grains, M+1..N for the base
  mesh_type<T>.stl the flume walls (gate excluded: it opens at t = 0), one mesh per wall
                   material: the bed (type S+1, the base's material) and the side and back
                   walls (type S+2)
  final.dump       written by LIGGGHTS at the end: id type x y z radius of the grains

What is mapped, and how (LIGGGHTS 3.8 documentation: pair_gran, gran_model_hertz,
gran_tangential_history, gran_rolling_friction_epsd2, fix_wall_gran, fix_mesh_surface, fix_freeze):
  * atom types: species k -> type k+1, base -> S+1, walls -> S+2 (Scree's material ids + 1);
  * youngsModulus / poissonsRatio per type from the state's materials; coefficientFriction,
    coefficientRollingFriction, coefficientRestitution per type pair from the spec's contact
    section (flow-flow, flow-base, flow-wall; pairs Scree never evaluates get flow-flow);
  * pair_style gran model hertz tangential history rolling_friction <rolling_model>, the same
    model in fix wall/gran over the meshes; newton off, communicate single vel yes;
  * the base spheres are frozen with fix freeze: then LIGGGHTS uses the moving grain's mass as
    the effective mass of a grain-base contact (pair_gran's freeze_group_bit), as Scree does;
    base-base pairs are excluded from the neighbour list (they never interact in Scree);
  * time step, gravity and neighbour skin from the state; the box encloses every wall and
    grain, and ends 2 r_max past the open end of the channel, where Scree removes lost grains
    (LIGGGHTS loses atoms that leave the box: thermo_modify lost ignore).
Not mapped (differences of the codes' models, not of the case; docs/physics.md, "Scree and
LIGGGHTS", and docs/performance.md): LIGGGHTS 3.8 has one tangential Coulomb test (on the spring
force alone, dashpot dropped while sliding; Scree: contact.tangential_coulomb), one way of keeping
the springs in the tangent plane (projection without restoring the length, rolling torque not
projected; Scree: contact.history_projection) and one integrator (nve/sphere: standard velocity
Verlet; Scree: run.integrator), so a spec with Scree's defaults there runs a slightly different
model in LIGGGHTS. The damping: "liggghts" is LIGGGHTS's own; "liggghts_no_pull" is written as
limitForce on; Scree's "exact_*" factors have no LIGGGHTS counterpart (the deck gets LIGGGHTS's
beta from the same restitution). Rolling: "epsd2" is the same model in both codes (k_r = k_t R*^2);
Scree's "epsd" is LIGGGHTS's epsd with coefficientRollingViscousDamping 0, written so; LIGGGHTS's
cdt scales with the elastic part k_n d of the normal force (Scree: |F_n|).
"""
import argparse
import json
import math
import os
import sys

# Defaults of engine/spec/job_spec.hpp (the spec may leave fields out).
DEFAULT_CONTACT = {
    "rolling_model": "epsd2",
    "damping": "exact_no_pull",
    "tangential_coulomb": "spring_and_dashpot",
    "history_projection": "keep_length",
    "flow_flow": {"friction": 0.5, "rolling_friction": 0.2, "restitution": 0.2},
    "flow_base": {"friction": 0.18, "rolling_friction": 0.2, "restitution": 0.2},
    "flow_wall": {"friction": 0.18, "rolling_friction": 0.2, "restitution": 0.2},
}
DEFAULT_END_TIME_S = 10.0
DEFAULT_GATE_OPEN_TIME_S = 0.0
DEFAULT_OUTPUT_INTERVAL_S = 0.05
DEFAULT_SETTLE_MAX_TIME_S = 3.0
# run.settle_at_rest and run.at_rest of engine/spec/job_spec.hpp (AtRestSpec).
DEFAULT_SETTLE_AT_REST = {"rule": "speed_quantile", "max_speed_m_s": 0.01, "quantile": 0.99, "cap_speed_m_s": 0.0,
                          "hold_s": 0.1, "min_time_s": 0.0}
DEFAULT_AT_REST = {"rule": "speed_quantile", "max_speed_m_s": 0.01, "quantile": 0.99, "cap_speed_m_s": 0.1,
                   "hold_s": 0.2, "min_time_s": 0.5}
# Simulated time between Scree's at-rest checks while settling (engine/scenario/run_flume_job.cpp).
SETTLE_CHECK_INTERVAL_S = 0.02


def contact_of(spec):
    c = dict(DEFAULT_CONTACT)
    given = spec.get("contact", {})
    for key in ("rolling_model", "damping", "tangential_coulomb", "history_projection"):
        if key in given:
            c[key] = given[key]
    for key in ("flow_flow", "flow_base", "flow_wall"):
        merged = dict(DEFAULT_CONTACT[key])
        merged.update(given.get(key, {}))
        c[key] = merged
    return c


def num(x):
    """Shortest text that reads back as the same double."""
    return repr(float(x))


def triangles(vertices):
    """A convex planar polygon (3 or 4 vertices in order) as a fan of triangles."""
    return [(vertices[0], vertices[k], vertices[k + 1]) for k in range(1, len(vertices) - 1)]


def facet_normal(a, b, c):
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    length = math.sqrt(sum(x * x for x in n)) or 1.0
    return [x / length for x in n]


def write_stl(path, name, walls):
    with open(path, "w") as f:
        f.write("solid %s\n" % name)
        for w in walls:
            for a, b, c in triangles(w["vertices"]):
                n = facet_normal(a, b, c)
                f.write("facet normal %s %s %s\n  outer loop\n" % tuple(num(x) for x in n))
                for p in (a, b, c):
                    f.write("    vertex %s %s %s\n" % tuple(num(x) for x in p))
                f.write("  endloop\nendfacet\n")
        f.write("endsolid %s\n" % name)


def matrix(n, value_of):
    rows = []
    for a in range(n):
        rows.append(" ".join(num(value_of(a, b)) for b in range(n)))
    return " &\n    ".join(rows)


def pair_value(contact, species_count, key):
    base, wall = species_count, species_count + 1

    def value(a, b):
        a_flow, b_flow = a < species_count, b < species_count
        if a_flow and b_flow:
            return contact["flow_flow"][key]
        if (a_flow and b == base) or (b_flow and a == base):
            return contact["flow_base"][key]
        if (a_flow and b == wall) or (b_flow and a == wall):
            return contact["flow_wall"][key]
        return contact["flow_flow"][key]  # base-wall, base-base: never evaluated

    return value


def rest_rule(spec, key, default):
    rule = dict(default)
    rule.update(spec.get("run", {}).get(key, {}))
    if rule["rule"] == "max_speed":
        rule["quantile"], rule["cap_speed_m_s"] = 1.0, 0.0
    return rule


def rest_loop(add, name, rule, check_s, max_time_s, dt):
    """LIGGGHTS commands that run `name` in chunks of check_s until Scree's rest rule holds
    (observables/rest_detector.cpp): at each check the ceil(q n)-th smallest grain speed is below
    max_speed (i.e. at most n - ceil(q n) grains are at or above it) and, with a cap, the fastest
    grain below the cap; held for hold_s (consecutive checks) and not before min_time_s; or until
    max_time_s."""
    # Scree advances to each check time in whole steps, the last one reaching or passing it.
    chunk = max(1, int(math.ceil(check_s / dt - 1e-9)))
    chunks = int(math.ceil(max_time_s / check_s - 1e-9))
    hold_checks = int(math.floor(rule["hold_s"] / check_s + 1e-9)) + 1
    min_checks = int(math.ceil(rule["min_time_s"] / check_s - 1e-9))
    cap = rule["cap_speed_m_s"]
    add("variable %s_still equal 0" % name)
    add("variable %s_k loop %d" % (name, chunks))
    add("label %s_loop" % name)
    add("run %d" % chunk)
    add("variable %s_allowed equal $(v_moving-ceil(%s*v_moving-1e-9))" % (name, num(rule["quantile"])))
    test = "${nfast} <= ${%s_allowed}" % name
    if cap > 0:
        test += " && ${vm} < %s" % num(cap)
    add("if \"%s\" then \"variable %s_still equal $(v_%s_still+1)\" else \"variable %s_still equal 0\"" %
        (test, name, name, name))
    add("if \"${%s_still} >= %d && ${%s_k} >= %d\" then \"jump SELF %s_done\"" %
        (name, hold_checks, name, min_checks, name))
    add("next %s_k" % name)
    add("jump SELF %s_loop" % name)
    add("label %s_done" % name)
    add("print \"%s ended at step $(step) with vmax ${vm}, ${nfast} grains at or above %s m/s\"" %
        (name, num(rule["max_speed_m_s"])))


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("spec", help="Scree job spec (JSON)")
    ap.add_argument("state", help="settled state written by scree-sim run --state-out")
    ap.add_argument("--out-dir", required=True, help="directory for in.flow, data.flow, meshes")
    ap.add_argument("--flow-time", type=float, default=None,
                    help="simulated flow time (s); default: the spec's run.end_time_s")
    ap.add_argument("--thermo-every", type=int, default=0, help="thermo output interval in steps (default: ~20 per run)")
    ap.add_argument("--processors", default="1 * 1",
                    help="LIGGGHTS processor grid (default '1 * 1': ranks split the channel across its width, "
                         "so every rank holds grains throughout the flow; LIGGGHTS-PUBLIC has no load balancing)")
    ap.add_argument("--limit-force", action="store_true",
                    help="model hertz limitForce on (no attractive normal force, like Scree's exact_no_pull)")
    ap.add_argument("--check-timestep", action="store_true", help="add fix check/timestep/gran")
    ap.add_argument("--timestep", type=float, default=None,
                    help="LIGGGHTS's time step (s); default: the state's (the step Scree ran at)")
    ap.add_argument("--until-rest", type=float, default=None, metavar="SPEED",
                    help="stop the flow early once no grain is faster than SPEED (m/s) at two checks in a row, "
                         "checked every --check-every seconds and not before --min-time; --flow-time stays the limit")
    ap.add_argument("--check-every", type=float, default=0.1, help="interval of the --until-rest check (s)")
    ap.add_argument("--min-time", type=float, default=1.0, help="no --until-rest stop before this flow time (s)")
    ap.add_argument("--whole-run", action="store_true",
                    help="the state is the unsettled fill (scree-sim run with run.settle_max_time_s = 0): settle "
                         "behind the gate until Scree's run.settle_at_rest rule holds (or settle_max_time_s), zero "
                         "the velocities, remove the gate, flow until run.at_rest holds (or end_time_s), as "
                         "scree-sim run does (time to solution: bench/paper-time-to-solution)")
    ap.add_argument("--no-bed-mesh", action="store_true",
                    help="leave out the bed walls under the base spheres (Scree keeps them as a safety net that "
                         "grains do not reach through a close-packed base; in LIGGGHTS every frozen base sphere "
                         "resting on the bed mesh costs wall-contact work each step)")
    args = ap.parse_args(argv)

    with open(args.spec) as f:
        spec = json.load(f)
    with open(args.state) as f:
        state = json.load(f)
    if state.get("format") != "scree-settled-state":
        sys.exit("%s: not a Scree settled state" % args.state)

    species_count = len(spec["species"])
    n_types = species_count + 2
    base_type, wall_type = species_count + 1, species_count + 2
    contact = contact_of(spec)
    rolling = contact["rolling_model"]
    gate_open = spec.get("flume", {}).get("tank", {}).get("gate_open_time_s", DEFAULT_GATE_OPEN_TIME_S)
    if gate_open > 0:
        print("warning: gate_open_time_s = %g s; the LIGGGHTS deck opens the gate at t = 0" % gate_open,
              file=sys.stderr)
    flow_time = args.flow_time if args.flow_time is not None else spec.get("run", {}).get("end_time_s", DEFAULT_END_TIME_S)
    dt = args.timestep if args.timestep is not None else state["time_step_s"]
    steps = int(math.ceil(flow_time / dt - 1e-9))
    thermo = args.thermo_every or max(1, steps // 20)

    particles = state["particles"]
    moving = [p for p in particles if not p["fixed"]]
    fixed = [p for p in particles if p["fixed"]]
    for p in moving:
        if p["material"] >= species_count:
            sys.exit("grain with material %d: the state does not belong to this spec" % p["material"])
    walls = [w for w in state["walls"] if not w.get("gate", False)]
    gate_walls = [w for w in state["walls"] if w.get("gate", False)] if args.whole_run else []
    if args.whole_run and not gate_walls:
        sys.exit("%s: --whole-run needs the state's gate wall (a state written before the gate opened)" % args.state)
    if args.no_bed_mesh and fixed:
        walls = [w for w in walls if w["material"] != species_count]
    if len(state["materials"]) != n_types:
        sys.exit("the state has %d materials, the spec needs %d" % (len(state["materials"]), n_types))

    # Box: every wall vertex and grain, plus margins; it ends 2 r_max past the channel's open end.
    r_max = max(p["r"] for p in moving)
    pts = [v for w in walls for v in w["vertices"]] + [[p["x"], p["y"], p["z"]] for p in particles]
    lo = [min(p[i] for p in pts) for i in range(3)]
    hi = [max(p[i] for p in pts) for i in range(3)]
    x_end = max(v[0] for w in walls for v in w["vertices"])
    margin = 4.0 * r_max
    box_lo = [lo[0] - margin, lo[1] - 2.0 * r_max, lo[2] - margin]
    box_hi = [x_end + 2.0 * r_max, hi[1] + 2.0 * r_max, hi[2] + 0.5]

    os.makedirs(args.out_dir, exist_ok=True)
    with open(os.path.join(args.out_dir, "data.flow"), "w") as f:
        f.write("LIGGGHTS data file: settled state of %s (from Scree)\n\n" % spec.get("name", "job"))
        f.write("%d atoms\n%d atom types\n\n" % (len(particles), n_types))
        for i, axis in enumerate("xyz"):
            f.write("%s %s %slo %shi\n" % (num(box_lo[i]), num(box_hi[i]), axis, axis))
        f.write("\nAtoms\n\n")
        # atom_style granular: atom-ID atom-type diameter density x y z
        for k, p in enumerate(moving + fixed, start=1):
            t = base_type if p["fixed"] else p["material"] + 1
            f.write("%d %d %s %s %s %s %s\n" % (k, t, num(2.0 * p["r"]), num(p["density"]), num(p["x"]), num(p["y"]), num(p["z"])))

    mesh_ids = []
    for t in sorted({w["material"] + 1 for w in walls}):
        name = "mesh_type%d" % t
        write_stl(os.path.join(args.out_dir, name + ".stl"), name, [w for w in walls if w["material"] + 1 == t])
        mesh_ids.append((name, t))
    gate_x = None
    if gate_walls:
        # LIGGGHTS 3.8 takes one mesh wall fix only; the gate (a vertical plane across the tank's
        # outlet) becomes a primitive plane in a fix of its own, removed when the gate opens. The
        # plane is infinite, but only grains in the tank, behind it, ever reach it.
        xs = {v[0] for w in gate_walls for v in w["vertices"]}
        if max(xs) - min(xs) > 1e-9:
            sys.exit("--whole-run: the gate is not a plane x = const")
        gate_x = min(xs)

    materials = state["materials"]
    g = state.get("gravity_m_s2", [0.0, 0.0, -9.81])
    g_mag = math.sqrt(sum(x * x for x in g))
    model = "model hertz tangential history"
    if rolling != "none":
        model += " rolling_friction %s" % rolling
    # Scree's "liggghts_no_pull" is LIGGGHTS's beta with the force clamped: limitForce on.
    limit_force = args.limit_force or contact["damping"] == "liggghts_no_pull"
    model_keywords = " limitForce on" if limit_force else ""

    lines = []
    add = lines.append
    add("# LIGGGHTS 3.8 deck for the flow phase of Scree job '%s'" % spec.get("name", "job"))
    add("# generated by bench/liggghts/make_liggghts_input.py from %s and %s" % (os.path.basename(args.spec), os.path.basename(args.state)))
    add("# %d moving grains, %d fixed base spheres, %d walls (gate removed), dt = %s s, %d steps = %s s" %
        (len(moving), len(fixed), len(walls), num(dt), steps, num(steps * dt)))
    add("atom_style granular")
    add("atom_modify map array")
    add("boundary f f f")
    add("newton off")
    add("communicate single vel yes")
    add("units si")
    add("processors %s" % args.processors)
    add("read_data data.flow")
    add("neighbor %s bin" % num(state["skin_m"]))
    add("neigh_modify delay 0")
    add("neigh_modify exclude type %d %d" % (base_type, base_type))
    add("")
    add("fix m1 all property/global youngsModulus peratomtype %s" % " ".join(num(m["youngs_modulus_pa"]) for m in materials))
    add("fix m2 all property/global poissonsRatio peratomtype %s" % " ".join(num(m["poisson_ratio"]) for m in materials))
    add("fix m3 all property/global coefficientRestitution peratomtypepair %d &\n    %s" %
        (n_types, matrix(n_types, pair_value(contact, species_count, "restitution"))))
    add("fix m4 all property/global coefficientFriction peratomtypepair %d &\n    %s" %
        (n_types, matrix(n_types, pair_value(contact, species_count, "friction"))))
    if rolling != "none":
        add("fix m5 all property/global coefficientRollingFriction peratomtypepair %d &\n    %s" %
            (n_types, matrix(n_types, pair_value(contact, species_count, "rolling_friction"))))
    if rolling == "epsd":
        # Scree's epsd is Ai et al.'s spring without the viscous damping torque (docs/physics.md).
        add("fix m6 all property/global coefficientRollingViscousDamping peratomtypepair %d &\n    %s" %
            (n_types, matrix(n_types, lambda a, b: 0.0)))
    add("")
    add("pair_style gran %s%s" % (model, model_keywords))
    add("pair_coeff * *")
    add("timestep %s" % num(dt))
    add("fix gravi all gravity %s vector %s %s %s" % ((num(g_mag),) + tuple(num(x / g_mag) for x in g)))
    add("")
    add("group base type %d" % base_type)
    add("group flow subtract all base")
    for name, t in mesh_ids:
        add("fix %s all mesh/surface file %s.stl type %d" % (name, name, t))
    # wall/gran: model pairs, then the wall style and its arguments, then the model keywords.
    add("fix walls flow wall/gran %s mesh n_meshes %d meshes %s%s" %
        (model, len(mesh_ids), " ".join(name for name, _ in mesh_ids), model_keywords))
    if gate_x is not None:
        # The gate in a wall fix of its own, so removing it keeps the other walls' contact histories.
        add("fix gate flow wall/gran %s primitive type %d xplane %s%s" % (model, wall_type, num(gate_x), model_keywords))
    add("fix frozen base freeze")
    add("fix integrate flow nve/sphere")
    if args.check_timestep:
        add("fix ts_check all check/timestep/gran %d 0.2 0.2" % thermo)
    add("")
    add("compute rke flow erotate/sphere")
    add("variable moving equal count(flow)")
    add("variable speed atom sqrt(vx*vx+vy*vy+vz*vz)")
    add("compute vmax flow reduce max v_speed")
    if args.whole_run:
        add("variable fast atom v_speed>=%s" % num(rest_rule(spec, "at_rest", DEFAULT_AT_REST)["max_speed_m_s"]))
        add("compute nfast flow reduce sum v_fast")
        add("variable nfast equal c_nfast")
        add("variable vm equal c_vmax")
    add("thermo_style custom step atoms v_moving ke c_rke c_vmax%s" % (" c_nfast" if args.whole_run else ""))
    add("thermo %d" % thermo)
    add("thermo_modify lost ignore norm no")
    add("")
    if args.whole_run:
        run_spec = spec.get("run", {})
        settle_rule = rest_rule(spec, "settle_at_rest", DEFAULT_SETTLE_AT_REST)
        flow_rule = rest_rule(spec, "at_rest", DEFAULT_AT_REST)
        if settle_rule["max_speed_m_s"] != flow_rule["max_speed_m_s"]:
            sys.exit("--whole-run: settle_at_rest and at_rest with different max_speed_m_s are not written")
        if gate_open > 0:
            sys.exit("--whole-run: gate_open_time_s > 0 is not written")
        add("# 1. settle behind the gate (Scree: run.settle_at_rest, checked every %s s)" % num(SETTLE_CHECK_INTERVAL_S))
        rest_loop(add, "settle", settle_rule, SETTLE_CHECK_INTERVAL_S,
                  run_spec.get("settle_max_time_s", DEFAULT_SETTLE_MAX_TIME_S), dt)
        add("# 2. velocities zeroed, the gate removed, the flow until run.at_rest (checked every output interval)")
        # (LIGGGHTS 3.8's set has no omega keyword: the settled grains keep their small spins, where
        # Scree zeroes those too.)
        add("velocity flow set 0.0 0.0 0.0")
        add("unfix gate")
        add("reset_timestep 0")
        rest_loop(add, "flow", flow_rule, run_spec.get("output_interval_s", DEFAULT_OUTPUT_INTERVAL_S), flow_time, dt)
    elif args.until_rest is None:
        add("run %d" % steps)
    else:
        # Chunks of --check-every; thermo prints at the end of every run, so c_vmax is current there.
        chunk = max(1, int(round(args.check_every / dt)))
        chunks = int(math.ceil(steps / chunk))
        min_chunks = int(math.ceil(args.min_time / (chunk * dt) - 1e-9))
        add("variable vm equal c_vmax")
        add("variable still equal 0")
        add("variable k loop %d" % chunks)
        add("label flowloop")
        add("run %d" % chunk)
        add("if \"${vm} < %s\" then \"variable still equal $(v_still+1)\" else \"variable still equal 0\"" % num(args.until_rest))
        add("if \"${still} >= 2 && ${k} >= %d\" then \"jump SELF flowdone\"" % min_chunks)
        add("next k")
        add("jump SELF flowloop")
        add("label flowdone")
        add("print \"flow ended at step $(step) with vmax ${vm}\"")
    add("write_dump flow custom final.dump id type x y z radius")
    with open(os.path.join(args.out_dir, "in.flow"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("%s: %d moving + %d fixed particles, %d walls in %d meshes, %d steps of %s s" %
          (os.path.join(args.out_dir, "in.flow"), len(moving), len(fixed), len(walls), len(mesh_ids), steps, num(dt)))


if __name__ == "__main__":
    main(sys.argv[1:])
