"""A parallel Monte Carlo of hunts: the `hunt` experiment over many seeds,
each run into its own run folder by a thread (run_experiment starts the
binary and waits with the GIL released), then the encirclement times
pooled from each run's metrics.json.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/montecarlo_hunts.py \\
        --runs 8 --threads 2 --out runs/python_hunts
"""
import argparse
import concurrent.futures
import pathlib
import statistics

import playground as pg


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=8)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--duration", type=float, default=12.0, help="[s]")
    ap.add_argument("--out", default="runs/python_hunts")
    args = ap.parse_args()
    out = pathlib.Path(args.out)

    def hunt(seed):
        return pg.run_experiment("hunt", out / f"seed_{seed:03d}", seed=seed,
                                 duration=args.duration, overwrite=True)

    with concurrent.futures.ThreadPoolExecutor(args.threads) as pool:
        runs = list(pool.map(hunt, range(1, args.runs + 1)))

    times = []
    for seed, r in enumerate(runs, start=1):
        t = r.metrics.get("encircle_time_s")
        print(f"seed {seed:3d}: {r.status:10s} encircle_time_s {t}")
        if isinstance(t, (int, float)):
            times.append(t)
    print(f"{len(times)} of {len(runs)} runs encircled the target")
    if len(times) >= 2:
        print(f"encircle time {statistics.mean(times):.2f} s "
              f"+- {statistics.stdev(times):.2f} s (mean +- sd)")


if __name__ == "__main__":
    main()
