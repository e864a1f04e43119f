#!/usr/bin/env bash
# Builds and runs every benchmark; prints the ratios recorded in
# docs/PERFORMANCE.md. Not part of the test suite (timings are not tests).
# Run it on an otherwise idle machine: timings drift with other load.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh >/dev/null
echo "== machine"
echo "$(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
echo "== our loop vs bare mj_step"
./build/bench/bench_sim_loop --benchmark_repetitions=5 \
  --benchmark_report_aggregates_only=true 2>/dev/null | grep -E "ratio|median"
echo "== Crazyflie swarms, firmware vs bare mj_step"
./build/bench/bench_crazyflie --benchmark_repetitions=3 \
  --benchmark_report_aggregates_only=true 2>/dev/null | grep -E "ratio|median"
echo "== hunt: the default 4-hunter run without video vs bare mj_step"
./build/bench/bench_hunt --benchmark_repetitions=3 \
  --benchmark_report_aggregates_only=true 2>/dev/null | grep -E "ratio|median|real time"
echo "== video: render-only vs render + encode, 640x480 with shadows"
./build/bench/bench_video speed 150
echo "== video: memory over a long 1920x1200 recording"
./build/bench/bench_video memory 1500
echo "== optimiser: rollouts/s against workers (PSO on FL-LQR rollouts)"
./build/bench/bench_opt 5 2
echo "== memory of every experiment at two run lengths"
./build/bench/bench_memory build/bin
for extra in build/bench/bench_tracker; do
  if [ -x "$extra" ]; then echo "== $(basename "$extra")"; "$extra"; fi
done
if [ -f build/python/playground/__init__.py ]; then
  echo "== Python bindings: steps/s through Python vs the C++ loop"
  PYTHONPATH=build/python /usr/bin/python3 bench/bench_python.py
fi
