"""The compiled tick core: the same runs as the pure-Python reference, bit for bit."""

from __future__ import annotations

import json
import math
import shutil
import sysconfig

import numpy as np
import pytest

from linefollow_sim.controller.mission import MissionParams
from linefollow_sim.errors import InputError
from linefollow_sim.evaluation.report import build_report
from linefollow_sim.robot import world as world_module
from linefollow_sim.robot.params import RobotParams
from linefollow_sim.robot.world import World, chosen_tick_core, tick_core_available
from linefollow_sim.sim.loop import simulate
from linefollow_sim.spec import FirmwareSpec, RunSpec
from linefollow_sim.track import load_maze
from linefollow_sim.track.raster import rasterise
from tests.conftest import MAZES

needs_core = pytest.mark.skipif(not tick_core_available(), reason="compiled tick core not built")


def _compiler() -> str | None:
    cc = (sysconfig.get_config_var("CC") or "cc").split()[0]
    return shutil.which(cc)


def test_the_compiled_core_is_built_where_a_compiler_exists():
    # CI has gcc: a build that silently fell back would leave the fast path untested.
    if _compiler() is None:
        pytest.skip("no C compiler here: the pure-Python path is the one installed")
    assert tick_core_available()
    assert chosen_tick_core() == "compiled"


def _report(spec: RunSpec, core: str, monkeypatch) -> dict:
    monkeypatch.setenv(world_module.CORE_ENV, core)
    result = simulate(spec)
    assert result.tick_core == core
    report = build_report(result)
    assert f"({core} tick core, " in report.pop("generator")
    report.pop("wall_time_s")
    return json.loads(json.dumps(report))


@needs_core
@pytest.mark.parametrize(
    ("maze", "follower", "seed"),
    [
        ("paper_fig2.toml", "bangbang", 3),
        ("large_loop.toml", "pid", 7),
        ("corners.toml", "paper", 1),
    ],
)
def test_both_cores_give_bit_identical_reports(maze, follower, seed, monkeypatch):
    spec = RunSpec(
        load_maze(MAZES / maze),
        seed=seed,
        firmware=FirmwareSpec(params=MissionParams(follower=follower)),
    )
    python = _report(spec, "python", monkeypatch)
    compiled = _report(spec, "compiled", monkeypatch)
    assert python["status"] == "ok"
    assert compiled == python


@needs_core
def test_both_cores_agree_off_the_image_edge_and_after_a_placement(monkeypatch):
    # Near the raster's edge the IR array takes its per-sensor bounds-checked path; a
    # placement stops the wheels but keeps the encoder counts.
    floor = rasterise(load_maze(MAZES / "corners.toml"))
    x0, y0, _, _ = floor.extent_m
    readings = {}
    for core in ("python", "compiled"):
        w = World(
            RobotParams(), floor, (x0 + 0.004, y0 + 0.05, 2.0), np.random.default_rng(4), core=core
        )
        seen = []
        for i in range(300):
            w.set_duties(0.6, -0.2 if i < 150 else 0.9)
            w.advance(2)
            seen.append(w.sense())
            if i == 200:
                w.place((x0 + 0.1, y0 + 0.1, 0.5))
        readings[core] = seen
    assert readings["compiled"] == readings["python"]
    assert any(min(s[5]) != max(s[5]) for s in readings["python"])  # it read something


def test_an_unknown_or_missing_core_is_a_clear_error(monkeypatch):
    monkeypatch.setenv(world_module.CORE_ENV, "turbo")
    with pytest.raises(InputError, match="auto, python or compiled"):
        chosen_tick_core()
    monkeypatch.setattr(world_module, "TickCore", None)
    monkeypatch.setenv(world_module.CORE_ENV, "compiled")
    with pytest.raises(InputError, match="not built"):
        chosen_tick_core()
    monkeypatch.setenv(world_module.CORE_ENV, "auto")
    assert chosen_tick_core() == "python"  # falls back, and the report says so


def test_the_python_core_runs_without_the_extension(monkeypatch):
    monkeypatch.setattr(world_module, "TickCore", None)
    monkeypatch.delenv(world_module.CORE_ENV, raising=False)
    result = simulate(RunSpec(load_maze(MAZES / "corners.toml"), seed=2))
    assert result.tick_core == "python"
    assert result.status == "ok"
    assert math.isfinite(result.distance_m)
