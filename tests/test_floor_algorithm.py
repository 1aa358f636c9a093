"""A run that names no algorithm takes the floor's own: race on a circuit, follow on a
contest floor, mapping on a maze; whatever the user names wins."""

from __future__ import annotations

from pathlib import Path

import pytest

from linefollow_sim.options import RunOptions, build_spec

ROOT = Path(__file__).resolve().parent.parent
CIRCUIT = ROOT / "mazes" / "circuits" / "tight.toml"
CONTEST = ROOT / "mazes" / "contest" / "contest_19mm.toml"
MAZE = ROOT / "mazes" / "paper_fig2.toml"


def _algorithm(options: RunOptions) -> str:
    return build_spec(options).firmware.mission_params().algorithm


@pytest.mark.parametrize(
    ("floor", "expected"), [(CIRCUIT, "race"), (CONTEST, "follow"), (MAZE, "mapping")]
)
def test_the_floor_chooses_when_the_user_does_not(floor: Path, expected: str) -> None:
    assert _algorithm(RunOptions(floor)) == expected


def test_a_flag_wins_over_the_floor() -> None:
    options = RunOptions(CIRCUIT, settings=(("algorithm", "mapping"),))
    assert _algorithm(options) == "mapping"


def test_an_override_wins_over_the_floor() -> None:
    options = RunOptions(CIRCUIT, overrides=(("controller.algorithm", "mapping"),))
    assert _algorithm(options) == "mapping"


def test_the_controller_file_wins_over_the_floor(tmp_path: Path) -> None:
    named = tmp_path / "named.toml"
    named.write_text('algorithm = "mapping"\n')
    assert _algorithm(RunOptions(CIRCUIT, controller_file=named)) == "mapping"
    silent = tmp_path / "silent.toml"
    silent.write_text('follower = "bangbang"\n')
    spec = build_spec(RunOptions(CIRCUIT, controller_file=silent))
    assert spec.firmware.mission_params().algorithm == "race"
    assert spec.firmware.mission_params().follower == "bangbang"


def test_the_angled_reading_is_on_for_a_maze_with_angled_ways_only(tmp_path: Path) -> None:
    angled = tmp_path / "y.toml"
    angled.write_text(
        'version = 2\nname = "y"\nstart = "S"\ngoal = "B"\n'
        'edges = [["S", "A"], ["A", "B"], ["A", "C"]]\n'
        "[points]\nS = [0, 0]\nA = [0, 40]\nB = [30, 70]\nC = [-30, 70]\n"
    )
    assert build_spec(RunOptions(angled)).firmware.mission_params().angled_ways
    assert not build_spec(RunOptions(MAZE)).firmware.mission_params().angled_ways
    off = RunOptions(angled, overrides=(("controller.angled_ways", False),))
    assert not build_spec(off).firmware.mission_params().angled_ways
