#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, clang with ASan and UBSan) in ./build-fuzz and runs each
# for SECONDS_PER_TARGET (default 10), starting from the committed seeds (fuzz/corpus/<target>)
# in a working corpus build-fuzz/corpus/<target> that the runs keep growing. Prints each
# target's executions and any crash; a crash leaves its input in build-fuzz/crashes/<target>/.
# Exit status 1 when a target found something.
#   deploy/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]     (targets: see fuzz/CMakeLists.txt)
# SCREE_FUZZ_BUILD_DIR overrides the build directory; SCREE_FUZZ_JOBS the build's parallelism;
# SCREE_FUZZ_NO_BUILD=1 runs what is built.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-10}"
shift || true
build_dir="${SCREE_FUZZ_BUILD_DIR:-$root/build-fuzz}"
jobs="${SCREE_FUZZ_JOBS:-$(nproc)}"

bash "$root/deploy/install-deps.sh"
# clang and its runtime (libFuzzer and the sanitizers), and OpenMP for clang (the engine uses it).
bash "$root/deploy/apt-install-missing.sh" clang libclang-rt-dev libomp-dev

launcher=()
if command -v ccache >/dev/null 2>&1; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DSCREE_FUZZ=ON -DSCREE_BUILD_TESTS=OFF -DSCREE_BUILD_BENCH=OFF "${launcher[@]}" >/dev/null
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for d in "$root"/fuzz/corpus/*/; do targets+=("$(basename "$d")"); done
fi
if [ -z "${SCREE_FUZZ_NO_BUILD:-}" ]; then
  cmake --build "$build_dir" -j"$jobs" --target "${targets[@]/#/scree_fuzz_}"
fi

# ASan: no leak report at exit (the HTTP target keeps one API for the whole run); UBSan: stop at
# the first report, with a stack.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=0:allocator_may_return_null=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export OMP_NUM_THREADS=1

failed=()
for t in "${targets[@]}"; do
  program="$build_dir/fuzz/scree_fuzz_$t"
  corpus="$build_dir/corpus/$t"
  crashes="$build_dir/crashes/$t"
  mkdir -p "$corpus" "$crashes"
  log="$build_dir/fuzz-$t.log"
  echo "fuzz: $t for ${seconds} s"
  status=0
  (cd "$crashes" && "$program" -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=4096 \
    -print_final_stats=1 "$corpus" "$root/fuzz/corpus/$t") >"$log" 2>&1 || status=$?
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  units=$(ls "$corpus" | wc -l)
  if [ "$status" -ne 0 ]; then
    echo "fuzz: $t FOUND A PROBLEM after ${runs} executions (exit $status); log $log, inputs in $crashes:"
    grep -E 'ERROR|fuzz invariant broken|runtime error|SUMMARY|Test unit written' "$log" | head -20 || true
    failed+=("$t")
  else
    echo "fuzz: $t: ${runs} executions, no crash (corpus now ${units} inputs)"
  fi
done

if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: problems found by: ${failed[*]}"
  exit 1
fi
echo "fuzz: ${#targets[@]} targets, ${seconds} s each, nothing found"
