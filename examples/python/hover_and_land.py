"""Hover and land: one Crazyflie takes off with the high-level commander,
hovers and lands, as a cflib script would (each time.sleep(s) is
swarm.run_for(s)).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/hover_and_land.py
"""
import argparse

import playground as pg


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--height", type=float, default=0.5, help="[m]")
    ap.add_argument("--hover", type=float, default=3.0, help="hover time [s]")
    args = ap.parse_args()

    swarm = pg.Swarm(n=1)
    cf = swarm.crazyflie(0)
    commander = cf.high_level_commander

    commander.takeoff(args.height, 2.0)
    swarm.run_for(2.0)
    for _ in range(max(1, round(args.hover / 0.5))):
        swarm.run_for(0.5)
        x, y, z = swarm.positions()[0]
        print(f"t {swarm.time:5.2f} s  x {x:+.3f}  y {y:+.3f}  z {z:.3f} m")
    commander.land(0.0, 2.0)
    swarm.run_for(2.0)
    commander.stop()
    swarm.run_for(0.1)
    z = swarm.positions()[0, 2]
    print(f"landed: z {z:.3f} m, motors {cf.motor_pwm}")


if __name__ == "__main__":
    main()
