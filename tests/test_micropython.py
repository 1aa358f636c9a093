"""The controller under a real MicroPython (1.27, its WebAssembly port under Node).

The same controller files, laid out as on a robot's flash (an empty package file beside
them), replay frames recorded from the simulator: each tick's commands must be the
recorded ones, compared as floats for exact equality (bit-identical, not "close"). The
3pi+ 2040 adapter runs against a fake of Pololu's library. Needs ``node``; the pinned
MicroPython package is installed by ``npm ci`` on first use.
"""

from __future__ import annotations

import importlib.util
import shutil
from pathlib import Path

import pytest

from linefollow_sim.controller.contract import RobotGeometry
from linefollow_sim.controller.mission import MissionParams
from linefollow_sim.robot.params import load_robot_params
from linefollow_sim.spec import FirmwareSpec, RunSpec
from linefollow_sim.track import load_maze
from linefollow_sim.track.generate import generate
from tests.conftest import MAZES, ROOT, load_script

pytestmark = pytest.mark.skipif(shutil.which("node") is None, reason="node is not installed")

ROBOT_3PI = ROOT / "robots" / "pololu-3pi-2040.toml"
HEAP_BUDGET = 190 * 1024  # the RP2040's MicroPython heap, about


def _tools():
    return load_script(ROOT / "scripts" / "micropython_replay.py", "micropython_replay")


mpy = _tools()


def _recorded(tmp_path: Path, spec: RunSpec):
    path = tmp_path / "frames.jsonl"
    result = mpy.record(spec, path)
    return result, path


def _spec(maze, algorithm: str = "mapping", follower: str = "pid", seed: int = 1, robot=None):
    params = MissionParams(algorithm=algorithm, follower=follower)
    kwargs = {"robot": robot} if robot is not None else {}
    return RunSpec(maze, seed=seed, firmware=FirmwareSpec(params=params), **kwargs)


def _rows(path: Path) -> list[list]:
    import json

    return [json.loads(line) for line in path.read_text().splitlines()[1:]]


def test_every_controller_module_imports_with_only_an_empty_package_beside_it(tmp_path):
    flash = mpy.flash_dir(tmp_path / "flash")
    assert (flash / "linefollow_sim" / "__init__.py").read_text() == ""
    modules = sorted(
        "linefollow_sim." + ".".join(p.relative_to(flash / "linefollow_sim").with_suffix("").parts)
        for p in (flash / "linefollow_sim" / "controller").rglob("*.py")
    )
    modules = [m.removesuffix(".__init__") for m in modules]
    script = flash / "import_all.py"
    script.write_text(
        "import sys\n"
        f"names = {modules!r}\n"
        "for n in names:\n"
        "    __import__(n)\n"
        "print('IMPORTED', len(names), sys.implementation.name)\n"
    )
    proc = mpy.run_micropython("run", flash, "import_all.py")
    assert proc.returncode == 0, proc.stderr
    assert f"IMPORTED {len(modules)} micropython" in proc.stdout
    assert len(modules) > 25  # all of them, not a few


def test_a_mapping_run_with_its_fast_run_replays_bit_identical(tmp_path):
    result, path = _recorded(tmp_path, _spec(load_maze(MAZES / "paper_fig2.toml")))
    assert result.status == "ok"
    rows = _rows(path)
    assert sum(1 for r in rows if r[4]) == 1  # the fast run's button press is in it
    s = mpy.replay_in_micropython(path)
    assert s["implementation"] == "micropython"
    assert s["ticks"] == len(rows)
    assert s["identical_ticks"] == s["ticks"], s["first_off"]
    assert s["max_duty_diff"] == 0.0
    assert s["done_tick"] == len(rows) - 1  # done on the tick the simulator stopped
    assert s["stages"] == ["explore", "fast"]
    assert 0 < s["heap_peak_bytes"] < HEAP_BUDGET


def test_a_section_ii_run_replays_bit_identical(tmp_path):
    maze = load_maze(MAZES / "tree_deep.toml")
    result, path = _recorded(tmp_path, _spec(maze, "preference", "bangbang", seed=2))
    assert result.status == "ok"
    s = mpy.replay_in_micropython(path)
    assert s["identical_ticks"] == s["ticks"] == len(_rows(path)), s["first_off"]
    assert s["stages"] == ["explore", "fast"]


def test_a_robot_without_records_drives_the_same_in_less_heap(tmp_path):
    maze = generate(6, 6, 0.3, 2)
    result, path = _recorded(tmp_path, _spec(maze))
    assert result.status == "ok"
    full = mpy.replay_in_micropython(path)
    lean = mpy.replay_in_micropython(path, records=False)
    assert full["records"] is True and lean["records"] is False
    assert lean["identical_ticks"] == lean["ticks"] == full["ticks"], lean["first_off"]
    assert lean["heap_peak_bytes"] < 0.8 * full["heap_peak_bytes"]


def _adapter_flash(tmp_path):
    flash = mpy.flash_dir(
        tmp_path / "flash",
        [
            ROOT / "firmware" / "pololu_3pi_2040" / "main.py",
            ROOT / "tests" / "micropython" / "adapter_check.py",
            ROOT / "tests" / "micropython" / "hour_check.py",
            ROOT / "tests" / "micropython" / "hour_probe.py",
        ],
    )
    shutil.copytree(
        ROOT / "tests" / "micropython" / "fake_pololu" / "pololu_3pi_2040_robot",
        flash / "pololu_3pi_2040_robot",
    )
    return flash


def _printed(proc, tag: str) -> dict:
    import json

    assert proc.returncode == 0, proc.stderr
    line = [ln for ln in proc.stdout.splitlines() if ln.startswith(tag + " ")][-1]
    return dict(json.loads(line[len(tag) + 1 :]))


def test_the_3pi_adapter_drives_pololus_library_as_the_simulator_did(tmp_path):
    """Across a ticks_us wrap (2**30 us, as the rp2 port has it) 20 s into the run, with
    1.5 ms of control code a tick: the reading started ahead runs beside it."""
    robot = load_robot_params(ROBOT_3PI)
    result, path = _recorded(
        tmp_path, _spec(load_maze(MAZES / "paper_fig2.toml"), robot=robot, seed=3)
    )
    assert result.status == "ok"
    start_us = (1 << 30) - 20_000_000
    proc = mpy.run_micropython(
        "run", _adapter_flash(tmp_path), "adapter_check.py", path, str(start_us), "1500"
    )
    a = _printed(proc, "ADAPTER")
    assert a["errors"] == []  # every library call within Pololu's ranges
    assert a["ticks"] == a["rows"] == len(_rows(path))
    assert start_us + a["elapsed_us"] > 1 << 30 > a["ticks_us_end"]  # it wrapped
    # Frame times come from ticks_us here (integer microseconds x 1e-6) and from the step
    # count there: the duty-to-speed rounding hides that last-bit difference.
    assert a["same_speeds"] == a["ticks"]
    assert a["done"] and a["status"] == "finished" and a["stages_done"] == "fast"
    assert a["offs"] >= 2  # motors off before the start and after the run
    assert a["overruns"] == 0 and a["blocked_us"] == 0  # each reading done when asked for


def test_a_users_firmware_named_by_the_config_runs_across_a_clock_wrap(tmp_path):
    """A minute of robot time in MicroPython, the wrap half-way: steady 2 ms steps."""
    ticks = 30_000
    proc = mpy.run_micropython(
        "run",
        _adapter_flash(tmp_path),
        "hour_check.py",
        str(ticks),
        str((1 << 30) - 30_000_000),
        "1500",
    )
    h = _printed(proc, "HOUR")
    assert h["class"] == "HourProbe" and h["ticks"] == ticks and h["overruns"] == 0
    assert h["wraps"] == 1 and h["blocked_us"] == 0 and h["errors"] == []
    assert h["last_t_s"] == pytest.approx(59.998, abs=1e-9)
    assert h["min_dt_s"] == pytest.approx(0.002, abs=1e-9)
    assert h["max_dt_s"] == pytest.approx(0.002, abs=1e-9)


def test_the_controller_compiled_by_mpy_cross_1_22_replays_bit_identical(tmp_path):
    """The .mpy files of firmware/pololu_3pi_2040/build_mpy.py (MicroPython 1.22.1's
    format), and no .py beside them, drive as the simulator did."""
    spec = importlib.util.spec_from_file_location(
        "build_mpy", ROOT / "firmware" / "pololu_3pi_2040" / "build_mpy.py"
    )
    assert spec is not None and spec.loader is not None
    build_mpy = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(build_mpy)
    flash = tmp_path / "flash"
    assert all(dest is not None for _, dest, _ in build_mpy.build(flash))
    shutil.copyfile(ROOT / "firmware" / "replay.py", flash / "replay.py")
    assert not list((flash / "linefollow_sim").rglob("*.py"))
    result, path = _recorded(tmp_path, _spec(load_maze(MAZES / "paper_fig2.toml")))
    proc = mpy.run_micropython("replay", flash, str(path), "--no-records")
    assert proc.returncode == 0, proc.stderr
    s = _printed(proc, "REPLAY")
    assert s["identical_ticks"] == s["ticks"] == len(_rows(path)), s["first_off"]
    assert s["stages"] == ["explore", "fast"]
    # Loaded bytecode must leave the mapping its room in the RP2040's ~190 kB heap: the
    # 60-junction maze peaks at 72.3 kB of live data without records (docs/hardware.md;
    # 77.1 kB before the map's storage was packed), so the code may take at most
    # 190 - 72.3 = 117.7 kB (113.3 kB on this maze now).
    assert s["code_heap_bytes"] < 117_000


def test_the_adapters_geometry_is_the_robot_files_nominal_figures():
    spec = importlib.util.spec_from_file_location(
        "adapter_main", ROOT / "firmware" / "pololu_3pi_2040" / "main.py"
    )
    assert spec is not None and spec.loader is not None
    main = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(main)
    robot_geometry = RunSpec(
        load_maze(MAZES / "corners.toml"), robot=load_robot_params(ROBOT_3PI)
    ).firmware_geometry()
    assert isinstance(main.GEOMETRY, RobotGeometry)
    assert main.GEOMETRY.as_dict() == robot_geometry.as_dict()
    assert main.BUILTIN_PARAMS == {"records": False}
