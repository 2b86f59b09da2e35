#!/usr/bin/env bash
# LIGGGHTS 3.8 (Debian's liggghts, fix multisphere) against Scree's clump contact damping: a
# two-sphere clump (radius 5 mm, centres 5 mm apart, 2650 kg/m^3, E 1e7 Pa) landing flat on a
# plane at 0.5 m/s, no gravity, Hertz with LIGGGHTS's damping, for two restitutions; and one 5 mm
# sphere doing the same. Prints the rebound speed over the impact speed. Scree's own numbers:
# the test ClumpDynamics.AClumpLandingFlatReboundsWithTheContactsRestitution (e within 1 %).
set -euo pipefail
cd "$(dirname "$0")"
out=$(mktemp -d)
for e in 0.3 0.7; do
  for deck in clump_landing sphere_landing; do
    mpirun --allow-run-as-root -np 1 liggghts -var e "$e" -in "in.$deck" -log "$out/log" > "$out/screen" 2>&1
    vz=$(awk '/Step +Atoms +z/ {on = 1; next} on && $1 == 20000 {print $4}' "$out/log")
    printf '%-15s e_in %s  rebound / impact %.4f\n' "$deck" "$e" "$(echo "$vz / 0.5" | bc -l)"
  done
done
rm -rf "$out"
