#!/usr/bin/env bash
# Throughput of scree-server's worker pool (issue 7): the same batch of quick flume jobs through
# the real HTTP API, with one worker and with two (each job one OpenMP thread), timed from the
# first submission until the last job has succeeded. Prints jobs per minute for each and the
# ratio two workers / one worker.
#   bench/server_throughput.sh [BUILD_DIR]
# Environment: JOBS (default 12), SPEC (default examples/quick/phi_33.json; seeds 1..JOBS are set),
# WORKERS (default "1 2"), REPEAT (default 3: the worker counts alternate, 1 2 1 2 ..., so that a
# drift of the machine's speed falls on both; the ratio of each round and their median are printed).
#
# Nothing but the submissions (curl) and one tail -f | grep runs while a batch is timed: no
# interpreter start-ups and no polling on the cores being measured.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-${SCREE_BUILD_DIR:-$root/build}}"
server="$build/server/scree-server"
sim="$build/engine/cli/scree-sim"
jobs="${JOBS:-12}" spec="${SPEC:-$root/examples/quick/phi_33.json}" workers_list="${WORKERS:-1 2}"
repeat="${REPEAT:-3}"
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

# One batch on a fresh server and database; writes "wall_s sum_of_job_durations_s" to $work/batch.
run_batch() {
  local workers=$1 db="$work/w$1-$2.db"
  "$server" --db "$db" --listen 127.0.0.1:0 --workers "$workers" --threads-per-job 1 --sim "$sim" \
    > "$work/out" 2> "$work/log" &
  pid=$!
  for _ in $(seq 100); do grep -q '^listening on' "$work/out" 2> /dev/null && break; sleep 0.1; done
  local url
  url="$(sed -n 's/^listening on //p' "$work/out")"
  [ -n "$url" ] || { cat "$work/log" >&2; exit 1; }
  local start end k done_count
  start=$(date +%s.%N)
  for k in $(seq 1 "$jobs"); do
    curl -sf -o /dev/null -H 'Content-Type: application/json' --data-binary @"$work/job_$k.json" "$url/v1/jobs" ||
      { echo "server_throughput: submission $k refused" >&2; cat "$work/log" >&2; exit 1; }
  done
  # Completion: the worker pool logs "job N succeeded after ..." once the outcome is stored. The
  # log is followed with tail -f (inotify: no CPU while it waits) instead of polling the API,
  # which costs a process start every poll on the cores being measured; the API is asked after.
  # (Its output goes to a file: GNU grep with stdout on /dev/null ignores -m and reads to EOF.)
  grep -m "$jobs" -E 'job [0-9]+ (succeeded|failed|cancelled|invalid)' < <(tail -n +1 -f --pid="$pid" "$work/log") > "$work/finished"
  end=$(date +%s.%N)
  done_count="$(curl -sf "$url/metrics" | sed -n 's/^scree_jobs{state="succeeded"} \([0-9]*\)$/\1/p')"
  [ "${done_count:-0}" -eq "$jobs" ] ||
    { echo "server_throughput: $done_count of $jobs jobs succeeded" >&2; cat "$work/log" >&2; exit 1; }
  # The server's own CPU time (user + system, s: HTTP, database, the pool's bookkeeping) and its
  # scree-sim children's, read before it exits.
  local cpu
  cpu=$(awk -v hz="$(getconf CLK_TCK)" '{printf "server %.2f s, scree-sim children %.2f s user %.2f s sys", ($14 + $15) / hz, $16 / hz, $17 / hz}' "/proc/$pid/stat")
  kill "$pid"; wait "$pid" 2> /dev/null || true; pid=""
  # Each job's duration as the worker pool logged it (claim to stored outcome).
  local sum
  sum=$(sed -n 's/.*job [0-9]* succeeded after \([0-9.]*\) s.*/\1/p' "$work/log" | awk '{s += $1} END {printf "%.3f", s}')
  echo "workers $workers round $2: $jobs jobs in $(awk -v a="$start" -v b="$end" 'BEGIN{printf "%.2f", b - a}') s wall; jobs busy $sum s; CPU: $cpu"
  awk -v a="$start" -v b="$end" -v s="$sum" 'BEGIN{printf "%.4f %s\n", b - a, s}' > "$work/batch"
}

echo "server_throughput: $jobs jobs of $(basename "$spec"), $(nproc) cores, $repeat rounds, load $(cut -d' ' -f1-3 /proc/loadavg)"
ratios=()
for round in $(seq 1 "$repeat"); do
  declare -A wall=()
  for workers in $workers_list; do
    run_batch "$workers" "$round"
    read -r w busy < "$work/batch"
    wall[$workers]=$w
    awk -v n="$jobs" -v w="$w" -v b="$busy" -v k="$workers" \
      'BEGIN{printf "  workers %d: %.2f jobs/min; workers busy %.0f %% of the time\n", k, 60 * n / w, 100 * b / (k * w)}'
  done
  if [[ -n "${wall[1]:-}" && -n "${wall[2]:-}" ]]; then
    ratios+=("$(awk -v a="${wall[1]}" -v b="${wall[2]}" 'BEGIN{printf "%.3f", a / b}')")
    echo "  round $round: throughput two workers / one worker ${ratios[-1]}"
  fi
done
if [ "${#ratios[@]}" -gt 0 ]; then
  printf '%s\n' "${ratios[@]}" | sort -n |
    awk '{r[NR] = $1} END {m = (NR % 2) ? r[(NR + 1) / 2] : (r[NR / 2] + r[NR / 2 + 1]) / 2;
         printf "throughput two workers / one worker: median %.2f over %d rounds (min %.2f, max %.2f)\n", m, NR, r[1], r[NR]}'
fi
echo "server_throughput: load at the end $(cut -d' ' -f1-3 /proc/loadavg)"
