"""Steps per second through Python against the C++ loop on the same model,
playground.Swarm(n) (lean plant, firmware on every drone taking off, 1 ms
step), in the same run. Two ratios per size:

  batch b: Python calling swarm.step(b) over and over, against one call of
    swarm.step(N), which is the C++ loop inside the module; the two are
    interleaved block by block on the same swarm, and the median of the
    repeats' ratios is printed (the Python overhead alone);
  module: that one-call rate against bench_python_loop, the same swarm in a
    C++ program on the project's static libraries (best of each; the
    module's own copy is compiled position-independent).

Rates are per second of the process's CPU time (both single-threaded), to
keep other load on the machine out. 1.0 = no overhead.

    PYTHONPATH=build/python /usr/bin/python3 bench/bench_python.py \\
        [--steps 20000] [--repeat 7]
"""
import argparse
import os
import pathlib
import statistics
import subprocess
import time

import playground as pg

BATCHES = (1, 10, 100, 1000)


def swarm(n):
    s = pg.Swarm(n=n)
    cfs = [s.crazyflie(i) for i in range(n)]
    s.step(0)  # starts the simulation, as the C++ loop's Start()
    for cf in cfs:
        cf.high_level_commander.takeoff(1.0, 2.0)
    return s


def cpu(fn):
    t0 = time.process_time()
    fn()
    return time.process_time() - t0


def cpp_rate(exe, n, steps):
    out = subprocess.run([str(exe), str(n), str(steps)], check=True,
                         capture_output=True, text=True).stdout
    return float(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=20000)
    ap.add_argument("--repeat", type=int, default=7)
    args = ap.parse_args()
    exe = pathlib.Path(os.environ.get(
        "PG_BENCH_DIR", pg.bin_dir().parent / "bench")) / "bench_python_loop"
    steps = args.steps
    print(f"{'drones':>6} {'C++ program':>12} {'module':>10} {'ratio':>6}  "
          + "  ".join(f"batch {b:<4}" for b in BATCHES))
    for n in (1, 4, 16):
        s = swarm(n)
        one_call, ratios = [], {b: [] for b in BATCHES}
        for _ in range(args.repeat):
            for b in BATCHES:
                a = cpu(lambda: s.step(steps))
                c = cpu(lambda: [s.step(b) for _ in range(steps // b)])
                one_call.append(steps / a)
                ratios[b].append(a / c)
        program = max(cpp_rate(exe, n, steps) for _ in range(args.repeat))
        module = max(one_call)
        print(f"{n:6d} {program:12.0f} {module:10.0f} {module / program:6.3f}"
              + "".join(f"  {statistics.median(ratios[b]):10.3f}"
                        for b in BATCHES))


if __name__ == "__main__":
    main()
