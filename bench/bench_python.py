"""Steps per second through Python against the C++ loop on the same model:
playground.Swarm(n) (lean plant, firmware, 1 ms step) stepped in batches of
b steps per Python call, against bench_python_loop (the same swarm in a
plain C++ loop, the project's static libraries), in the same run. Prints a
table of ratios (Python / C++; 1.0 = no overhead).

    PYTHONPATH=build/python /usr/bin/python3 bench/bench_python.py \\
        [--steps 20000] [--repeat 3]
"""
import argparse
import os
import pathlib
import subprocess
import time

import playground as pg


def python_rate(n, steps, batch):
    s = pg.Swarm(n=n)
    cfs = [s.crazyflie(i) for i in range(n)]
    s.step(0)  # starts the simulation, as the C++ loop's Start()
    for cf in cfs:
        cf.high_level_commander.takeoff(1.0, 2.0)
    calls = steps // batch
    t0 = time.perf_counter()
    for _ in range(calls):
        s.step(batch)
    return calls * batch / (time.perf_counter() - t0)


def cpp_rate(exe, n, steps):
    out = subprocess.run([str(exe), str(n), str(steps)], check=True,
                         capture_output=True, text=True).stdout
    return float(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=20000)
    ap.add_argument("--repeat", type=int, default=3,
                    help="best of this many runs of each")
    args = ap.parse_args()
    exe = pathlib.Path(os.environ.get(
        "PG_BENCH_DIR", pg.bin_dir().parent / "bench")) / "bench_python_loop"
    print(f"{'drones':>6} {'batch':>6} {'C++ steps/s':>12} "
          f"{'Python steps/s':>15} {'ratio':>6}")
    for n in (1, 4, 16):
        base = max(cpp_rate(exe, n, args.steps) for _ in range(args.repeat))
        for batch in (1, 10, 100, 1000):
            py = max(python_rate(n, args.steps, batch)
                     for _ in range(args.repeat))
            print(f"{n:6d} {batch:6d} {base:12.0f} {py:15.0f} "
                  f"{py / base:6.3f}")


if __name__ == "__main__":
    main()
