#!/usr/bin/env bash
# Throughput of scree-server's worker pool (issue 7): the same batch of quick flume jobs through
# the real HTTP API, once with one worker and once with two (each job one OpenMP thread), timed
# from the first submission until the last job has succeeded. Prints jobs per minute for each and
# the ratio two workers / one worker.
#   bench/server_throughput.sh [BUILD_DIR]
# Environment: JOBS (default 8), SPEC (default examples/quick/phi_33.json; seeds 1..JOBS are set),
# WORKERS (default "1 2").
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-${SCREE_BUILD_DIR:-$root/build}}"
server="$build/server/scree-server"
sim="$build/engine/cli/scree-sim"
jobs="${JOBS:-8}" spec="${SPEC:-$root/examples/quick/phi_33.json}" workers_list="${WORKERS:-1 2}"
for f in "$server" "$sim"; do [ -x "$f" ] || { echo "server_throughput: $f not built" >&2; exit 2; }; done
command -v curl > /dev/null || { echo "server_throughput: curl is missing (apt-get install -y curl)" >&2; exit 2; }

work="$(mktemp -d)"
pid=""
cleanup() { [ -n "$pid" ] && kill "$pid" 2> /dev/null && wait "$pid" 2> /dev/null; rm -rf "$work"; }
trap cleanup EXIT

for k in $(seq 1 "$jobs"); do
  python3 - "$spec" "$k" > "$work/job_$k.json" <<'EOF'
import json, sys
s = json.load(open(sys.argv[1]))
s.setdefault("run", {})["seed"] = int(sys.argv[2])
s["name"] = "throughput-%s" % sys.argv[2]
print(json.dumps(s))
EOF
done

declare -A rate
echo "server_throughput: $jobs jobs of $(basename "$spec"), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
for workers in $workers_list; do
  db="$work/w$workers.db"
  "$server" --db "$db" --listen 127.0.0.1:0 --workers "$workers" --threads-per-job 1 --sim "$sim" \
    > "$work/out" 2> "$work/log" &
  pid=$!
  for _ in $(seq 100); do grep -q '^listening on' "$work/out" 2> /dev/null && break; sleep 0.1; done
  url="$(sed -n 's/^listening on //p' "$work/out")"
  [ -n "$url" ] || { cat "$work/log" >&2; exit 1; }
  start=$(date +%s.%N)
  ids=()
  for k in $(seq 1 "$jobs"); do
    ids+=("$(curl -sf -H 'Content-Type: application/json' --data-binary @"$work/job_$k.json" "$url/v1/jobs" |
      python3 -c 'import json,sys; print(json.load(sys.stdin)["id"])')")
  done
  # Poll with curl and grep only (no interpreter start-ups stealing the cores being measured).
  for id in "${ids[@]}"; do
    while :; do
      status="$(curl -sf "$url/v1/jobs/$id" | grep -o '"status": *"[a-z]*"' | head -1 | grep -o '[a-z]*"$' | tr -d '"')"
      case "$status" in
        succeeded) break ;;
        failed|cancelled) echo "server_throughput: job $id $status" >&2; exit 1 ;;
      esac
      sleep 0.5
    done
  done
  end=$(date +%s.%N)
  # The server's own CPU time (user + system, s): HTTP, database, the worker pool's bookkeeping.
  server_cpu=$(awk -v hz="$(getconf CLK_TCK)" '{print ($14 + $15) / hz}' "/proc/$pid/stat")
  kill "$pid"; wait "$pid" 2> /dev/null || true; pid=""
  rate[$workers]=$(python3 -c "print(60.0 * $jobs / ($end - $start))")
  python3 -c "print('workers %d: %d jobs in %.1f s wall -> %.2f jobs/min (server process CPU %.2f s)' % ($workers, $jobs, $end - $start, ${rate[$workers]}, $server_cpu))"
done
if [[ -n "${rate[1]:-}" && -n "${rate[2]:-}" ]]; then
  python3 -c "print('throughput two workers / one worker: %.2f' % (${rate[2]} / ${rate[1]}))"
fi
echo "server_throughput: load at the end $(cut -d' ' -f1-3 /proc/loadavg)"
