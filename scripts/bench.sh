#!/usr/bin/env bash
# Builds every Google Benchmark program (bench/*_bench.cpp) in Release and prints one table.
#   scripts/bench.sh [BUILD_DIR] [extra benchmark flags...]
# BUILD_DIR defaults to build-bench. Set JOBS to change the build parallelism (default 1).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build-bench}
shift || true
JOBS=${JOBS:-1}
# The environment the seamnet binary gives itself (apps/seamnet/main.cpp), so that the benchmarks
# time what a user gets: passive OpenMP waits, one OpenBLAS thread per LibTorch thread.
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-PASSIVE}"
export OPENBLAS_NUM_THREADS="${OPENBLAS_NUM_THREADS:-1}"
cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSEAMNET_BUILD_BENCH=ON >/dev/null
benches=$(ls bench/*_bench.cpp 2>/dev/null | xargs -n1 basename | sed 's/\.cpp$//')
if [ -z "$benches" ]; then echo "no benchmarks in bench/"; exit 0; fi
ninja -C "$BUILD" -j "$JOBS" $benches
# Times are CPU time per iteration (items/s is computed from CPU time too), so that other load on
# the machine inflates them less; wall time is shown alongside.
printf '%-40s %12s %12s %14s  %s\n' "benchmark" "cpu/iter" "wall/iter" "items/s" "items"
for b in $benches; do
  "$BUILD/bench/$b" --benchmark_format=csv "$@" 2>/dev/null | awk -F, -v prog="$b" '
    NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
    {
      name = $col["name"]; gsub(/"/, "", name)
      u = $col["time_unit"]
      ips = $col["items_per_second"]; lab = $col["label"]; gsub(/"/, "", lab)
      printf "%-40s %9.1f %-2s %9.1f %-2s %14s  %s\n", prog ":" name, $col["cpu_time"], u, $col["real_time"], u,
             (ips == "" ? "-" : sprintf("%.0f", ips)), lab
    }'
done
