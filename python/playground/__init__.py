"""MuJoCo playground from Python.

Swarm and Model are C++ simulations (the swarm builder's Crazyflies, or any
MJCF file) stepped with the GIL released; their qpos, qvel, ctrl,
sensordata, xpos and xquat are numpy views on MuJoCo's mjData (no copy; a
view keeps its simulation alive). Every drone has cflib's Commander and
HighLevelCommander (cflib 0.1.32 names, arguments, units and signs) on the
firmware's own commander. run_experiment runs one of the project's
experiments into a run folder and returns its metrics.

    import playground as pg
    swarm = pg.Swarm(n=4)
    cf = swarm.crazyflie(0)
    cf.high_level_commander.takeoff(1.0, 2.0)
    swarm.run_for(3.0)           # a cflib script's time.sleep(3.0)
    print(swarm.positions())
"""
import dataclasses
import json
import os
import pathlib
import subprocess

from ._core import (  # noqa: F401
    Commander,
    Crazyflie,
    DivergenceError,
    HighLevelCommander,
    Model,
    Poly4D,
    Swarm,
    TrajectoryMemory,
    crazyflie_mjcf,
)


def bin_dir() -> pathlib.Path:
    """Folder of the experiment binaries: $PG_BIN_DIR, else the build's
    bin/ (this package lives in <build>/python/playground)."""
    env = os.environ.get("PG_BIN_DIR")
    if env:
        return pathlib.Path(env)
    return pathlib.Path(__file__).resolve().parents[2] / "bin"


class ExperimentError(RuntimeError):
    """An experiment exited non-zero (2: bad input, 3: diverged, 130:
    interrupted); `exit_code`, `stderr` and `result` say more."""

    def __init__(self, message, exit_code, stderr, result):
        super().__init__(message)
        self.exit_code = exit_code
        self.stderr = stderr
        self.result = result


@dataclasses.dataclass
class RunResult:
    folder: pathlib.Path
    exit_code: int
    metrics: dict  # metrics.json, or None when none was written

    @property
    def status(self):
        return None if self.metrics is None else self.metrics.get("status")


def _value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    return str(v)


def run_experiment(name, out, *, set=None, seed=None, duration=None,
                   config=None, video=False, overwrite=False, timeout=None,
                   check=True):
    """Runs experiment `name` (a binary of bin_dir()) into the run folder
    `out` and returns a RunResult with its metrics. `set` maps parameter
    keys to values (--set key=value); video off unless asked. Raises
    ExperimentError on a non-zero exit when `check`."""
    exe = bin_dir() / name
    if not exe.is_file():
        raise FileNotFoundError(
            f"experiment '{name}' not found in {bin_dir()} (set PG_BIN_DIR)")
    cmd = [str(exe), "--out", str(out), "--quiet"]
    if config is not None:
        cmd += ["--config", str(config)]
    for key, value in (set or {}).items():
        cmd += ["--set", f"{key}={_value(value)}"]
    if seed is not None:
        cmd += ["--seed", str(seed)]
    if duration is not None:
        cmd += ["--duration", _value(duration)]
    if not video:
        cmd.append("--no-video")
    if overwrite:
        cmd.append("--overwrite")
    proc = subprocess.run(cmd, capture_output=True, text=True,
                          timeout=timeout, check=False)
    metrics_path = pathlib.Path(out) / "metrics.json"
    metrics = None
    if metrics_path.is_file():
        metrics = json.loads(metrics_path.read_text())
    result = RunResult(pathlib.Path(out), proc.returncode, metrics)
    if check and proc.returncode != 0:
        raise ExperimentError(
            f"{name} exited {proc.returncode}: {proc.stderr.strip()}",
            proc.returncode, proc.stderr, result)
    return result
