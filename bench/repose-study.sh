#!/usr/bin/env bash
# The angle-of-repose study of docs/repose.md: the paper's two grain classes (examples/repose/
# small.json, 10-20 mm; large.json, 40-60 mm) with E = 1e9 Pa, nu = 0.25, e = 0.2, 2650 kg/m^3,
# mu and mu_r the same on grain-grain, grain-plate and grain-cylinder contacts, several seeds each:
#   default  Scree's default contact model at the paper's mu = 0.5, mu_r = 0.2
#   liggghts the same with contact.preset "liggghts-3.8" (the paper's own model)
#   scan     Scree's default model over mu_r (at mu = 0.5) and mu (at mu_r = 0.2)
# Each run is one thread under nice; at most SCREE_JOBS (default 2) run at a time. A result that
# exists is kept, so an interrupted study resumes. The summary (mean and 95 % interval over seeds,
# Student t) is printed as a markdown table and written to $runs/summary.md.
#
#   bench/repose-study.sh [CASES_FILE]
#
# CASES_FILE: lines "class preset mu mu_r seed [lift_speed_m_s]" (default: the study's list below;
# the lift speed defaults to the example's, 0.1 m/s).
# Environment: SCREE_BUILD (default build), SCREE_RUNS (default $SCREE_BUILD/repose-runs),
# SCREE_JOBS (default 2).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SCREE_BUILD:-$root/build}"
runs="${SCREE_RUNS:-$build/repose-runs}"
jobs="${SCREE_JOBS:-2}"
sim="$build/engine/cli/scree-sim"

if [[ ! -f "$build/CMakeCache.txt" ]]; then
  cmake -S "$root" -B "$build" -DSCREE_BUILD_BENCH=OFF -DSCREE_BUILD_TESTS=OFF
fi
# A build folder configured before the repose module existed lacks it in its cached module list.
modules="$(sed -n 's/^SCREE_MODULES:[A-Z]*=//p' "$build/CMakeCache.txt")"
if [[ ";$modules;" != *";repose;"* ]]; then
  cmake -S "$root" -B "$build" "-DSCREE_MODULES=${modules:+$modules;}repose"
fi
nice -n 10 cmake --build "$build" -j2 --target scree-sim

default_cases() {
  for class in small large; do
    for seed in 1 2 3; do
      echo "$class scree 0.5 0.2 $seed"
      echo "$class liggghts-3.8 0.5 0.2 $seed"
    done
  done
  for seed in 1 2 3; do
    for mur in 0.4 0.6 0.8 1.0; do echo "small scree 0.5 $mur $seed"; done
    for mu in 0.3 0.8; do echo "small scree $mu 0.2 $seed"; done
    for mur in 0.8 1.0; do echo "large scree 0.5 $mur $seed"; done
  done
  # How much the lift speed matters: a lift a third as fast, and the cylinder removed at once.
  echo "small scree 0.5 0.2 1 0.03"
  echo "small scree 0.5 0.2 1 0"
}

mkdir -p "$runs"
cases="$runs/cases.txt"
if [[ $# -ge 1 ]]; then cp "$1" "$cases"; else default_cases > "$cases"; fi

# One run: the example of its class with the case's preset, mu, mu_r (all three contact kinds) and seed.
run_case() {
  local class="$1" preset="$2" mu="$3" mur="$4" seed="$5" lift="${6:-}"
  local name="${class}_${preset}_mu${mu}_mur${mur}_s${seed}${lift:+_lift$lift}"
  [[ -f "$runs/$name.result.json" ]] && return 0
  jq --arg preset "$preset" --argjson mu "$mu" --argjson mur "$mur" --argjson seed "$seed" --arg name "$name" \
     --arg lift "$lift" '
      .name = $name
      | .contact.preset = $preset
      | .contact.flow_flow = {friction: $mu, rolling_friction: $mur, restitution: 0.2}
      | .contact.flow_base = {friction: $mu, rolling_friction: $mur, restitution: 0.2}
      | .contact.flow_wall = {friction: $mu, rolling_friction: $mur, restitution: 0.2}
      | .run.seed = $seed
      | if $lift == "" then . else .repose.lift_speed_m_s = ($lift | tonumber) end' \
     "$root/examples/repose/$class.json" > "$runs/$name.job.json"
  OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive nice -n 10 "$sim" run "$runs/$name.job.json" \
    --out "$runs/$name.result.json" --threads 1 2> "$runs/$name.log" || { cat "$runs/$name.log" >&2; return 1; }
  tail -n 1 "$runs/$name.log"
}
export -f run_case
export runs sim root
xargs -P "$jobs" -L 1 bash -c 'run_case "$@"' _ < "$cases"

# Summary: one row per (class, preset, mu, mu_r) over its seeds.
python3 - "$runs" "$cases" <<'PY' | tee "$runs/summary.md"
import json, math, sys, statistics
runs, cases = sys.argv[1], sys.argv[2]
t975 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262}
groups = {}
for line in open(cases):
    if not line.strip(): continue
    cls, preset, mu, mur, seed, *lift = line.split()
    lift = lift[0] if lift else ""
    r = json.load(open(f"{runs}/{cls}_{preset}_mu{mu}_mur{mur}_s{seed}{'_lift' + lift if lift else ''}.result.json"))
    groups.setdefault((cls, preset, mu, mur, lift or "0.1"), []).append(r)
print("| class | model | mu | mu_r | lift (m/s) | seeds | angle (deg), mean | 95 % interval over seeds | sector spread (deg), mean | heap H (m) | heap R (m) | grains | lost | wall s per run |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
order = lambda kv: (kv[0][0] != "small", kv[0][1] != "scree", float(kv[0][2]), float(kv[0][3]), -float(kv[0][4]))
for (cls, preset, mu, mur, lift), rs in sorted(groups.items(), key=order):
    a = [r["angle_deg"] for r in rs]
    m = statistics.mean(a)
    half = t975[len(a) - 1] * statistics.stdev(a) / math.sqrt(len(a)) if len(a) > 1 else float("nan")
    interval = f"{m - half:.1f} .. {m + half:.1f}" if len(a) > 1 else "(one seed)"
    spread = statistics.mean(r["angle_std_deg"] for r in rs)
    radii = [r["heap_radius_m"] for r in rs if r["heap_radius_m"] is not None]
    print(f"| {cls} | {preset} | {mu} | {mur} | {lift} | {len(a)} | {m:.1f} | {interval} | {spread:.1f} | "
          f"{statistics.mean(r['heap_height_m'] for r in rs):.3f} | {statistics.mean(radii) if radii else float('nan'):.3f} | "
          f"{round(statistics.mean(r['stats']['grains'] for r in rs))} | {sum(r['stats']['grains_lost'] for r in rs) / len(rs):.1f} | "
          f"{statistics.mean(r['stats']['wall_s'] for r in rs):.0f} |")
PY
