"""The Python module: numpy views, cflib's API on the drones, MJCF models,
threads and experiments (run by CTest: python.pytest)."""
import gc
import json
import math
import threading

import numpy as np
import pytest

import playground as pg

REST = 0.015  # body origin of a resting Crazyflie [m] (kRestHeight)


def test_views_share_mujoco_memory_and_keep_it_alive():
    s = pg.Swarm(n=2)
    q = s.qpos
    assert q.shape == (14,)  # two free joints
    assert np.shares_memory(q, s.qpos)
    # writing the view moves the drone in MuJoCo itself
    q[0] = 0.25
    s.step(1)
    assert s.positions()[0, 0] == pytest.approx(0.25, abs=1e-9)
    gyro = s.sensor("cf0_gyro")
    assert gyro.shape == (3,)
    assert np.shares_memory(gyro, s.sensordata)
    del s
    gc.collect()
    assert q[0] == pytest.approx(0.25, abs=1e-9)  # the owner is alive
    with pytest.raises(RuntimeError, match="cf9_gyro"):
        pg.Swarm(n=1).sensor("cf9_gyro")


def test_hover_and_land_through_the_high_level_commander():
    s = pg.Swarm(n=2, seed=3)
    for i in range(2):
        s.crazyflie(i).high_level_commander.takeoff(0.5, 2.0)
    s.run_for(4.0)
    p = s.positions()
    # 2 s after a 2 s take-off the z integrator wound up in the climb
    # still holds the drones 3.5 cm high (it decays with the slow root of
    # the PI position loop, s^2 + 2 s + 0.5: 3.4 s); over the start points
    assert p[:, 2] == pytest.approx([0.5, 0.5], abs=0.05)
    assert p[:, 0] == pytest.approx([0.0, 0.5], abs=0.01)
    for i in range(2):
        s.crazyflie(i).high_level_commander.land(0.0, 2.0)
    s.run_for(2.5)
    assert s.positions()[:, 2] == pytest.approx([REST, REST], abs=0.005)
    assert s.crazyflie(0).motor_pwm == [0.0, 0.0, 0.0, 0.0]


def test_positive_pitch_accelerates_forward_and_yawrate_turns_clockwise():
    s = pg.Swarm(n=1)
    cf = s.crazyflie(0)
    cf.high_level_commander.takeoff(0.8, 2.0)
    s.run_for(3.0)
    x0 = s.positions()[0, 0]
    cf.commander.send_setpoint(0, 0, 0, 0)  # unlocks the thrust
    for _ in range(60):
        cf.commander.send_setpoint(0, 5.0, 30.0, 36483)
        s.run_for(0.01)
    # g tan 5 deg for 0.6 s less the attitude loop's rise: 8.9 cm (C++
    # CflibFlight test), clockwise turn -11.5 deg
    assert s.positions()[0, 0] - x0 > 0.04
    assert cf.estimate["yaw_deg"] < -9.0
    with pytest.raises(ValueError, match="Thrust"):
        cf.commander.send_setpoint(0, 0, 0, 70000)


def test_hover_setpoint_flies_body_frame_velocities():
    # facing +y (yaw 90 deg): body-frame vx is world +y
    s = pg.Swarm(drones=[(0.0, 0.0, REST, 90.0)])
    cf = s.crazyflie(0)
    cf.high_level_commander.takeoff(0.5, 1.5, yaw=None)  # keep the heading
    s.run_for(2.5)
    p0 = s.positions()[0].copy()
    for _ in range(20):  # 2 s at 10 Hz, as cflib's loops send
        cf.commander.send_hover_setpoint(0.3, 0.0, 0.0, 0.5)
        s.run_for(0.1)
    d = s.positions()[0] - p0
    # 0.3 m/s for 2 s less the velocity loop's rise: most of 0.6 m in +y
    assert 0.4 < d[1] < 0.65
    assert abs(d[0]) < 0.05
    assert cf.estimate["yaw_deg"] == pytest.approx(90.0, abs=2.0)


def test_notify_setpoint_stop_hands_back_to_the_high_level_commander():
    s = pg.Swarm(n=1)
    cf = s.crazyflie(0)
    cf.high_level_commander.takeoff(0.5, 1.5)
    s.run_for(2.0)
    for _ in range(10):
        cf.commander.send_position_setpoint(0.3, 0.0, 0.5, 0.0)
        s.run_for(0.1)
    assert cf.priority == 2  # COMMANDER_PRIORITY_CRTP
    cf.commander.send_notify_setpoint_stop()
    cf.high_level_commander.go_to(0.0, 0.0, 0.5, 0.0, 1.0)
    s.run_for(0.05)
    assert cf.priority == 1
    s.run_for(2.0)
    assert s.positions()[0] == pytest.approx([0.0, 0.0, 0.5], abs=0.02)


def test_uploaded_trajectory_as_cflib_uploads_it():
    s = pg.Swarm(n=1)
    cf = s.crazyflie(0)
    mem = cf.trajectory_memory
    mem.trajectory = []
    # x = 0.2 t^2 - (0.2 / 3) t^3 over 2 s: from rest to 0.2667 m at rest
    mem.trajectory.append(pg.Poly4D(
        2.0, pg.Poly4D.Poly([0, 0, 0.2, -0.2 / 3, 0, 0, 0, 0])))
    assert len(mem.trajectory) == 1
    assert mem.write_data_sync()
    cf.high_level_commander.define_trajectory(3, 0, len(mem.trajectory))
    cf.high_level_commander.takeoff(0.6, 1.5)
    s.run_for(2.5)
    start = np.array(cf.setpoint_position)
    cf.high_level_commander.start_trajectory(3, 1.0, relative_position=True)
    s.run_for(1.0 + 0.01)  # 10 ms radio slot; the set-point is 100 Hz
    t = 1.0
    assert cf.setpoint_position[0] - start[0] == pytest.approx(
        0.2 * t**2 - 0.2 / 3 * t**3, abs=2e-3)
    s.run_for(2.0)
    assert cf.setpoint_position[0] - start[0] == pytest.approx(
        0.8 - 1.6 / 3, abs=1e-6)
    assert s.positions()[0, 0] - start[0] == pytest.approx(0.2667, abs=0.02)


def _rollout(seed):
    s = pg.Swarm(n=3, seed=seed)
    for i in range(3):
        s.crazyflie(i).high_level_commander.takeoff(0.4 + 0.1 * i, 1.0)
    s.step(1500)
    return s.positions().copy()


def test_threads_run_rollouts_that_equal_serial_ones_bit_for_bit():
    serial = [_rollout(seed) for seed in (1, 2, 3, 4)]
    out = [None] * 4

    def work(k):
        out[k] = _rollout(k + 1)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for a, b in zip(serial, out):
        assert np.array_equal(a, b)
    # seeds draw different positioning noise
    assert not np.array_equal(serial[0], serial[1])


def test_any_mjcf_model_gets_firmware_on_its_crazyflies(tmp_path):
    xml = pg.crazyflie_mjcf(n=2, spacing=0.6)
    path = tmp_path / "two.xml"
    path.write_text(xml)
    m = pg.Model.from_file(str(path))
    cf = m.attach_firmware(1, seed=5)
    with pytest.raises(RuntimeError, match="cf7"):
        m.attach_firmware(7)
    cf.high_level_commander.takeoff(0.6, 1.5)
    m.run_for(3.5)
    body = m.body_id("cf1")
    # z: the integrator's residue after the climb, as above
    assert m.xpos[body] == pytest.approx([0.6, 0.0, 0.6], abs=0.05)
    assert m.xpos[m.body_id("cf0"), 2] == pytest.approx(REST, abs=1e-3)
    assert m.ctrl.shape == (8,)  # four motor actuators per drone
    with pytest.raises(RuntimeError, match="nowhere.xml"):
        pg.Model.from_file(str(tmp_path / "nowhere.xml"))


def test_run_experiment_writes_a_run_folder_and_returns_its_metrics(tmp_path):
    out = tmp_path / "swarm"
    r = pg.run_experiment("swarm_flight", out, duration=1.0,
                          set={"swarm.n": 2})
    assert r.exit_code == 0 and r.status == "completed"
    assert r.metrics == json.loads((out / "metrics.json").read_text())
    assert (out / "config.toml").is_file()
    with pytest.raises(pg.ExperimentError, match="no.such.key") as e:
        pg.run_experiment("swarm_flight", tmp_path / "bad",
                          set={"no.such.key": 1})
    assert e.value.exit_code == 2
    assert not (tmp_path / "bad" / "metrics.json").exists()
    with pytest.raises(FileNotFoundError):
        pg.run_experiment("no_such_experiment", tmp_path / "x")


def test_bad_arguments_name_what_is_wrong():
    with pytest.raises(ValueError, match="plant"):
        pg.Swarm(plant="heavy")
    with pytest.raises(ValueError, match="drones"):
        pg.Swarm(drones=[(0.0, 0.0)])
    s = pg.Swarm(drones=[(0.0, 0.0, REST, 90.0)])
    with pytest.raises(ValueError):
        s.run_for(math.nan)
    with pytest.raises(IndexError):
        s.crazyflie(1)
    with pytest.raises(ValueError, match="group_mask"):
        s.crazyflie(0).high_level_commander.takeoff(1.0, 2.0, group_mask=300)


def test_a_diverging_step_raises_divergence_error():
    s = pg.Swarm(n=1)
    s.step(1)
    s.qvel[2] = math.inf  # through the view, into MuJoCo's state
    with pytest.raises(pg.DivergenceError):
        s.step(10)
    assert issubclass(pg.DivergenceError, RuntimeError)
