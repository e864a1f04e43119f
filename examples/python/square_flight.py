"""A cflib-style square: four Crazyflies stream position set-points at
10 Hz (cf.commander.send_position_setpoint, the low-level commander), fly a
square each around its start, then send_stop_setpoint and
send_notify_setpoint_stop hand back to the high-level commander, as
cflib's autonomous_sequence.py does. Prints each drone's worst error at
the corners.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/square_flight.py
"""
import argparse

import numpy as np

import playground as pg


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--drones", type=int, default=4)
    ap.add_argument("--side", type=float, default=0.5, help="[m]")
    ap.add_argument("--hold", type=float, default=3.0,
                    help="time at each corner [s]")
    args = ap.parse_args()

    swarm = pg.Swarm(n=args.drones, spacing=1.0)
    cfs = [swarm.crazyflie(i) for i in range(args.drones)]
    start = swarm.positions().copy()
    for cf in cfs:
        cf.high_level_commander.takeoff(1.0, 2.0)
    swarm.run_for(3.0)

    side = args.side
    corners = [(0, 0), (side, 0), (side, side), (0, side), (0, 0)]
    worst = np.zeros(args.drones)
    for dx, dy in corners:
        for _ in range(round(args.hold / 0.1)):  # 10 Hz, as cflib loops do
            for i, cf in enumerate(cfs):
                cf.commander.send_position_setpoint(
                    start[i, 0] + dx, start[i, 1] + dy, 1.0, 0.0)
            swarm.run_for(0.1)
        goal = start + np.array([dx, dy, 0.0])
        goal[:, 2] = 1.0
        err = np.linalg.norm(swarm.positions() - goal, axis=1)
        worst = np.maximum(worst, err)
        print(f"t {swarm.time:5.1f} s  corner ({dx:.2f}, {dy:.2f})  "
              f"errors {np.array2string(err, precision=3)} m")
    for cf in cfs:
        cf.commander.send_notify_setpoint_stop()
        cf.high_level_commander.land(0.0, 2.0)
    swarm.run_for(2.5)
    print("worst corner error per drone [m]:",
          np.array2string(worst, precision=3))
    print("heights after landing [m]:",
          np.array2string(swarm.positions()[:, 2], precision=3))


if __name__ == "__main__":
    main()
