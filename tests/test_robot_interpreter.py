"""The controller on the robot's own interpreter: MicroPython 1.22.1 (Pololu's image for
the 3pi+ 2040), its unix port built from the vendored source 32-bit with single-precision
floats (``scripts/build_micropython.py``), its heap the RP2040's 190 kB (``-X heapsize``).

A run recorded in the simulator (CPython, double precision) is replayed through the
controller there: loaded from the ``.mpy`` files of ``build_mpy.py`` as on the robot's
file system, and frozen into the interpreter as ``manifest.py`` freezes it into the
robot's image. The duties differ in their last bits (the robot's float is single); the
run must take the same course: every stage, the end on the same tick, within the heap.
Needs a C compiler for 32-bit programs (.ci/run installs gcc-multilib) and the mpy-cross
1.22.1 wheel (test extras).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from linefollow_sim.track import load_maze
from tests.conftest import MAZES, ROOT, load_script

pytestmark = pytest.mark.slow  # (it builds the interpreter: about a minute)

CODE_HEAP_BUDGET = 117_000  # as tests/test_micropython.py: what a 60-junction map leaves

robot = load_script(ROOT / "scripts" / "robot_interpreter.py", "robot_interpreter")
builder = load_script(ROOT / "scripts" / "build_micropython.py", "build_micropython")
tools = load_script(ROOT / "scripts" / "micropython_replay.py", "micropython_replay")


@pytest.fixture(scope="module")
def recording(tmp_path_factory) -> tuple[Path, int]:
    from linefollow_sim.controller.mission import MissionParams
    from linefollow_sim.spec import FirmwareSpec, RunSpec

    path = tmp_path_factory.mktemp("rec") / "frames.jsonl"
    params = MissionParams(algorithm="mapping", follower="pid")
    spec = RunSpec(
        load_maze(MAZES / "paper_fig2.toml"), seed=1, firmware=FirmwareSpec(params=params)
    )
    result = tools.record(spec, path)
    assert result.status == "ok"
    return path, len(path.read_text().splitlines()) - 1


def _replay(exe: Path, flash: Path | None, recording: Path) -> dict:
    s = robot.replay_on(exe, flash, recording, robot.ROBOT_HEAP)
    assert isinstance(s, dict), s
    return s


def _build(frozen: bool) -> Path:
    try:
        return Path(builder.build(frozen))
    except RuntimeError as exc:
        pytest.fail(str(exc))


def _same_course(s: dict, ticks: int) -> None:
    assert s["version"] == [1, 22, 1]
    assert s["maxsize"] == 2**31 - 1  # a 32-bit machine word, as the RP2040's
    assert s["third"] == "0.3333333"  # single-precision floats
    assert s["ticks"] == ticks and s["done_tick"] == ticks - 1
    assert s["stages"] == ["explore", "fast"] and s["status"] == "finished"
    # Not bit-identical (the float differs), but the same course: a duty differs in its
    # last bits (at most a hundredth of a percent of full scale).
    assert 0 < s["max_duty_diff"] < 1e-3
    assert s["identical_ticks"] < ticks


def test_the_controller_from_mpy_files_takes_the_simulators_course_on_the_robots_interpreter(
    tmp_path, recording
):
    path, ticks = recording
    flash = robot.mpy_flash(tmp_path / "flash")
    s = _replay(_build(frozen=False), flash, path)
    _same_course(s, ticks)
    assert 0 < s["code_heap_bytes"] < CODE_HEAP_BUDGET


def test_the_controller_frozen_into_the_interpreter_leaves_its_bytecode_off_the_heap(
    tmp_path, recording
):
    path, ticks = recording
    # Nothing of linefollow_sim on the file system: all of it frozen.
    s = _replay(_build(frozen=True), None, path)
    _same_course(s, ticks)
    assert 0 < s["code_heap_bytes"] < CODE_HEAP_BUDGET / 2


def test_a_58_junction_map_runs_frozen_on_the_robots_heap(tmp_path):
    """The generated 11x11 maze (97 points, 58 junctions), PID, seed 1, frozen, on the
    RP2040's 194,560 B heap: the same course to its end. Before the map's storage was
    packed (int keys, per-point dicts, a collection on arriving at a point) its heap
    fragmented and it needed 323,576 B (docs/hardware.md)."""
    from linefollow_sim.controller.mission import MissionParams
    from linefollow_sim.spec import FirmwareSpec, RunSpec
    from linefollow_sim.track.generate import generate_mapping, write_maze_toml

    maze_path = tmp_path / "g11.toml"
    write_maze_toml(maze_path, generate_mapping(11, 11, 0.3, 1))
    maze = load_maze(maze_path)
    assert sum(len(maze.neighbours(p)) >= 3 for p in maze.points) == 58
    path = tmp_path / "frames.jsonl"
    params = MissionParams(algorithm="mapping", follower="pid")
    assert (
        tools.record(RunSpec(maze, seed=1, firmware=FirmwareSpec(params=params)), path).status
        == "ok"
    )
    ticks = len(path.read_text().splitlines()) - 1
    s = _replay(_build(frozen=True), None, path)
    assert s["ticks"] == ticks and s["done_tick"] == ticks - 1
    assert s["stages"] == ["explore", "fast"] and s["status"] == "finished"
