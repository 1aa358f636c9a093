"""Race mode's learnt course: the lap recorded, the speed profile, the position along it."""

from __future__ import annotations

import ast
import json
import math
import shutil
from pathlib import Path

import pytest

import linefollow_sim.controller.mission.race as race_module
import linefollow_sim.controller.mission.race_profile as profile_module
from linefollow_sim.cli import main
from linefollow_sim.controller.mission.race_profile import (
    LEFT_MARK,
    RIGHT_MARK,
    CoursePosition,
    CourseRecorder,
    curvature,
    side_marker,
    speed_profile,
)
from tests.conftest import MAZES

SPACING = 0.01
TOP, A_LAT, A_MOTOR, A_GRIP, A_BRAKE = 1.2, 5.0, 24.0, 4.0, 4.0
F32 = 1e-5  # the profile is kept in single precision (4 bytes a sample on the robot)


def course_heading(s: float) -> float:
    """A 3 m lap: 1 m straight, a half turn left over 0.5 m (r 16 cm), 1 m straight, a
    half turn left over 0.5 m: the heading (rad) at ``s`` m, whole turns added per lap."""
    laps, s = divmod(s, 3.0)
    if s < 1.0:
        h = 0.0
    elif s < 1.5:
        h = math.pi * (s - 1.0) / 0.5
    elif s < 2.5:
        h = math.pi
    else:
        h = math.pi + math.pi * (s - 2.5) / 0.5
    return h + 2 * math.pi * laps


class FakeOdometry:
    """What the recorder reads of the mission's odometry."""

    def __init__(self) -> None:
        self.distance_m = 0.0
        self.rotation_rad = 0.0


def recorded(max_samples: int = 2000) -> tuple[CourseRecorder, FakeOdometry, float]:
    """A recorder driven round the course at 2 mm a tick until it closes (or 7 m)."""
    odo = FakeOdometry()
    rec = CourseRecorder(SPACING, max_samples, 0.5)
    rec.begin(odo)
    s = 0.0
    while s < 7.0 and not rec.closed and not rec.overflow:
        s += 0.002
        odo.distance_m, odo.rotation_rad = s, course_heading(s)
        rec.add(odo, LEFT_MARK if abs(s - 1.2) < 0.001 else 0)
    return rec, odo, s


def test_the_lap_closes_where_the_course_starts_over_and_its_memory_is_bounded():
    rec, _, s = recorded()
    assert rec.closed and not rec.overflow
    assert rec.lap_m == pytest.approx(3.0, abs=0.02)
    assert rec.turn_rad == pytest.approx(2 * math.pi, abs=0.05)
    assert len(rec.heading) == round(rec.lap_m / SPACING)  # one lap of samples kept
    assert s < 3.0 + 1.5 + 0.3  # decided just past the first curve of the second lap
    assert [side for _, side in rec.markers] == [LEFT_MARK]
    small, _, _ = recorded(max_samples=150)
    assert small.overflow and not small.closed and len(small.heading) == 150


def test_curvature_of_the_recorded_lap():
    rec, _, _ = recorded()
    kappa = curvature(rec.heading, rec.turn_rad, SPACING, 2)
    assert max(abs(k) for k in kappa[10:90]) < 0.05  # the straight
    assert kappa[125] == pytest.approx(math.pi / 0.5, rel=0.05)  # mid-curve, 1 / 16 cm
    assert kappa[-25] == pytest.approx(math.pi / 0.5, rel=0.05)  # the curve before the wrap
    assert abs(kappa[5]) < 0.05  # past the wrap: the lap's whole turn taken out


def test_the_speed_profile_brakes_before_each_curve_within_the_limits():
    kappa = [0.0] * 150 + [12.5] * 40 + [0.0] * 150 + [-10.0] * 40  # 8 and 10 cm curves
    v = speed_profile(kappa, SPACING, TOP, A_LAT, A_MOTOR, A_GRIP, A_BRAKE)
    n = len(v)
    for i in range(n):
        k = abs(kappa[i])
        if k:
            assert v[i] <= math.sqrt(A_LAT / k) + F32  # the tyres hold the curve
        nxt = v[(i + 1) % n]
        assert v[i] ** 2 - nxt**2 <= 2 * A_BRAKE * SPACING + F32  # braking within limits
        a = min(A_GRIP, A_MOTOR * (1 - v[i] / TOP))
        assert nxt**2 - v[i] ** 2 <= 2 * a * SPACING + F32  # so is accelerating
    assert max(v) == pytest.approx(TOP)  # full speed on the straights
    # The braking for the 8 cm curve starts where it must, not sooner: (top^2 - vc^2) /
    # 2 a before it.
    vc = math.sqrt(A_LAT / 12.5)
    before = (TOP**2 - vc**2) / (2 * A_BRAKE)
    start = 150 - int(before / SPACING) - 2
    assert v[start] == pytest.approx(TOP) and v[149] < TOP
    assert v[150] == pytest.approx(vc)
    slower = speed_profile(kappa, SPACING, TOP, A_LAT, A_MOTOR, A_GRIP, A_BRAKE, [0.5] * n)
    assert max(slower) == pytest.approx(0.5)  # caps (a lost line's stretch) hold


def test_a_side_marker_moves_the_position_to_the_recorded_one():
    rec, _, _ = recorded()
    where = CoursePosition(rec, 0.1, 30)
    where.start(10.0)  # the next lap begins at 10 m of encoder distance
    assert where.at(11.25) == pytest.approx(1.25)
    assert not where.marker(11.25, RIGHT_MARK)  # none recorded on that side
    assert where.marker(11.25, LEFT_MARK)  # the left one recorded at 1.2 m
    assert where.at(11.25) == pytest.approx(1.2, abs=0.003)
    assert where.at(12.0) == pytest.approx(1.95, abs=0.003)  # the shift stays
    assert not where.marker(11.6, LEFT_MARK)  # 40 cm off: no recorded marker within reach


def test_a_distinctive_curve_moves_the_position_to_where_the_shapes_match():
    rec, _, _ = recorded()
    where = CoursePosition(rec, 0.1, 30)
    where.start(0.0)
    # The encoders run 5 cm ahead of the recorded lap (the wheels slipped, or the line
    # was cut shorter): the heading at encoder distance s is the lap's at s - 0.05.
    s = 0.0
    while s < 1.3:
        s += 0.002
        where.tick(s, course_heading(s - 0.05))
    assert where.corrections > 0
    assert where.at(s) == pytest.approx(s - 0.05, abs=0.011)
    # Along a straight nothing moves it (the same shape everywhere).
    fresh = CoursePosition(rec, 0.1, 30)
    fresh.start(0.0)
    for k in range(400):
        fresh.tick(k * 0.002, 0.0)
    assert fresh.corrections == 0


def test_side_markers_are_outer_sensors_dark_apart_from_the_line():
    n = 8
    line = 0b00011000  # the middle two
    assert side_marker(line, n) == 0
    assert side_marker(line | 1, n) == LEFT_MARK
    assert side_marker(line | 1 << 7, n) == RIGHT_MARK
    assert side_marker(0b11111111, n) == 0  # a crossing
    assert side_marker(0b00000011, n) == 0  # the line itself at the edge
    assert side_marker(line | 1 | 1 << 7, n) == 0  # both sides: no side to say


def test_the_race_modules_learn_from_the_firmware_side_only():
    """The course, the profile and the position come from odometry and the array's mask:
    the race modules import math, array and the controller package, nothing of the
    simulator."""
    for module in (race_module, profile_module):
        built = Path(module.__file__)  # the source, or the compiled build beside it
        tree = ast.parse((built.parent / (built.name.split(".")[0] + ".py")).read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                assert [a.name for a in node.names] == ["math"]
            elif isinstance(node, ast.ImportFrom):
                name = node.module or ""
                assert name == "array" or name.startswith("linefollow_sim.controller")


def run_race(tmp_path: Path, track: Path, name: str, settings: str = "", robot: str = "") -> dict:
    out = tmp_path / name
    args = ["run", str(track), "--algorithm", "race", "--no-png", "--out", str(out)]
    args += ["--robot", robot] if robot else []
    if settings:
        params = tmp_path / f"{name}.toml"
        params.write_text(settings)
        args += ["--controller", str(params)]
    main(args)
    return json.loads((out / "report.json").read_text())


def test_the_profile_beats_the_best_fixed_duty_on_a_tight_circuit(tmp_path):
    track = MAZES / "circuits" / "tight.toml"
    profiled = run_race(tmp_path, track, "profile")
    # 0.8 is the best fixed duty that finishes here (1.0 ends lost; 0.9 is slower).
    fixed = run_race(tmp_path, track, "fixed", 'race_mode = "fixed"\nrace_duty = 0.8\n')
    assert profiled["status"] == fixed["status"] == "ok"
    assert profiled["firmware"]["race"]["mode"] == "profile"
    assert profiled["race"]["best_lap_s"] < 0.9 * fixed["race"]["best_lap_s"]
    assert min(profiled["race"]["lap_ratio"]) <= 1.15  # within 15 % of the point mass


def test_a_lost_line_on_a_profiled_lap_slows_the_profile_there(tmp_path):
    """Told its tyres hold three times what they do, the firmware plans 8 cm corners at
    top speed, loses the line in them, backs up the way it came (undoing the turn it made
    meanwhile), rejoins it, plans those stretches slower and finishes. On the ideal
    drivetrain (robots/ideal.toml): the default robot's gearbox friction takes 6 % off its
    top speed, and at that speed it holds tight's corners (no line lost to recover)."""
    track = MAZES / "circuits" / "tight.toml"
    ideal = str(MAZES.parent / "robots" / "ideal.toml")
    greedy = "race_grip_mps2 = 20.0\nrace_corner_share = 1.0\n"
    report = run_race(tmp_path, track, "greedy", greedy, robot=ideal)
    fw = report["firmware"]["race"]
    assert report["status"] == "ok" and report["race"]["laps_done"] == 3
    assert fw["mode"] == "profile" and fw["recoveries"] >= 1
    assert fw["min_profile_mps"] < 0.9 * fw["top_profile_mps"]  # planned at top speed first
    assert report["race"]["off_track_s"] > 0  # the official counted the time off it


def test_a_lap_longer_than_the_firmware_records_falls_back_to_the_fixed_duty(tmp_path):
    report = run_race(tmp_path, MAZES / "circuit.toml", "short", "race_course_max_m = 1.0\n")
    fw = report["firmware"]["race"]
    assert report["status"] == "ok" and fw["mode"] == "fixed"
    assert "race_course_max_m" in fw["why"]
    laps = report["race"]["lap_times_s"]
    # The fixed follower from the first lap on: the first lap only adds the start from
    # rest (a learning lap at race_learn_duty takes nearly twice a race lap).
    assert max(laps) < 1.25 * min(laps)


@pytest.mark.skipif(shutil.which("node") is None, reason="node is not installed")
def test_a_profiled_race_replays_bit_identical_under_micropython(tmp_path):
    """The learning lap, the profile and its laps, under MicroPython 1.27 (WebAssembly),
    command for command, within the robot's heap."""
    from linefollow_sim.controller.mission import MissionParams
    from linefollow_sim.spec import FirmwareSpec, RunSpec
    from linefollow_sim.track import load_maze
    from tests.conftest import ROOT, load_script

    mpy = load_script(ROOT / "scripts" / "micropython_replay.py", "micropython_replay")
    firmware = FirmwareSpec(params=MissionParams(algorithm="race"))
    spec = RunSpec(load_maze(MAZES / "circuits" / "tight.toml"), seed=1, firmware=firmware)
    path = tmp_path / "frames.jsonl"
    result = mpy.record(spec, path)
    assert result.status == "ok" and result.firmware["race"]["mode"] == "profile"
    s = mpy.replay_in_micropython(path)
    assert s["implementation"] == "micropython"
    assert s["identical_ticks"] == s["ticks"], s["first_off"]
    assert 0 < s["heap_peak_bytes"] < 190 * 1024  # the RP2040's MicroPython heap, about


def test_a_learnt_course_too_large_for_the_robot_is_refused_at_load(tmp_path, capsys):
    params = tmp_path / "huge.toml"
    params.write_text("race_spacing_m = 0.002\nrace_course_max_m = 200.0\n")
    args = ["run", str(MAZES / "circuit.toml"), "--algorithm", "race"]
    assert main(args + ["--controller", str(params), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert "huge.toml" in err and "20000 samples" in err


def test_the_outer_sensors_read_robotrace_side_markers_on_the_learning_lap(tmp_path):
    """sbends.toml has a start/goal marker on the right and a curvature marker on the left
    (scripts/make_race_circuits.py): the 3pi+ row's outermost sensors see both."""
    report = run_race(tmp_path, MAZES / "circuits" / "sbends.toml", "markers")
    fw = report["firmware"]["race"]
    assert report["status"] == "ok" and fw["mode"] == "profile"
    assert fw["markers"] == 2
    assert min(report["race"]["lap_ratio"]) <= 1.15


class _SweepOdometry:
    def __init__(self) -> None:
        self.rotation_rad = 0.0
        self.left_m = self.right_m = 0.0


class _SweepMission:
    """What the race phase reads of the mission while it looks for a lost line."""

    def __init__(self) -> None:
        from linefollow_sim.controller.mission.params import MissionParams

        self.p = MissionParams(algorithm="race")
        self.odo = _SweepOdometry()
        self.failed = ""

    def fail(self, reason: str):
        self.failed = reason
        return (0.0, 0.0)


def test_a_back_up_that_finds_nothing_sweeps_left_then_right_before_giving_up():
    phase = race_module.RacePhase()
    phase.mode = race_module.FIXED
    m = _SweepMission()
    s = 1.0
    phase._lost(m, s)  # lost here
    s += m.p.race_lost_m + 0.001
    back = phase._lost(m, s)  # backs up
    assert back[0] < 0 and back[1] < 0
    s -= m.p.race_back_m + 0.001  # backed up all the way: nothing
    turns = []
    for _ in range(1000):
        cmd = phase._lost(m, s)
        if m.failed:
            break
        turns.append(1 if cmd[1] > cmd[0] else -1)
        m.odo.rotation_rad += 0.01 * turns[-1]
    assert turns[0] == 1 and -1 in turns  # left first, then right
    assert m.odo.rotation_rad <= -phase.SWEEP_RAD + 0.02  # as far right
    assert max(turns[: turns.index(-1)]) == 1 and turns.index(-1) >= 99  # 1 rad left first
    assert "swept" in m.failed and phase.sweeps == 1
