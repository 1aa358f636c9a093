"""The follow mode on a line that crosses itself: a bar of tape across the line is the
stop box's entry only when the box's far side follows (controller/mission/stop_box.py);
a crossing is driven straight over."""

from __future__ import annotations

import numpy as np
import pytest

from linefollow_sim.controller.mission.contest import ContestParams
from linefollow_sim.controller.mission.stop_box import FAR_MARGIN_M, STOPPING_M, StopBoxCheck
from linefollow_sim.track import load_maze
from tests.conftest import MAZES, run_builtin

CONTEST = MAZES / "contest"


@pytest.mark.parametrize("seed", [0, 1])
def test_the_crossing_floor_is_followed_over_its_crossing_to_the_stop_box(seed):
    result = run_builtin(load_maze(CONTEST / "contest_cross.toml"), seed, algorithm="follow")
    assert result.status == "ok", result.reason
    follow = result.firmware["follow"]
    # The crossing is met twice (heading east, then south): two bars that were no box.
    assert follow["crossings"] == 2 and follow["box_edges"] == 2
    assert 2.0 < follow["longest_gap_cm"] < 7.5  # the 3 cm gap past the crossing
    assert result.stop_box["inside"] and result.off_line["time_s"] == 0.0


def test_without_the_far_side_check_the_robot_stops_at_the_crossing():
    contest = ContestParams(check_far_side=False)
    maze = load_maze(CONTEST / "contest_cross.toml")
    result = run_builtin(maze, 0, algorithm="follow", contest=contest)
    assert result.status == "wrong_stop"
    x, y = result.log.x_m[-1], result.log.y_m[-1]
    assert abs(y - 0.30) < 0.03 and 1.0 < x < 1.6  # just past the crossing X (100, 30) cm


def test_the_robot_backs_to_the_stop_box_centre_once_it_has_seen_its_far_side():
    maze = load_maze(CONTEST / "contest_19mm.toml")
    result = run_builtin(maze, 0, algorithm="follow")
    assert result.status == "ok", result.reason
    x = np.asarray(result.log.x_m)
    box = maze.box("stop")
    assert box is not None
    # Past the centre towards the far edge (the line ends 10 cm before it), then back.
    assert x.max() > box.x_m + 0.08
    assert abs(x[-1] - box.x_m) < 0.05


def test_the_check_reads_a_bar_by_what_follows_it():
    box = StopBoxCheck()
    box.begin(1.00, 1.25)
    assert box.waiting()
    assert not box.far_edge(1.10, 0.40)  # too near the entry to be its far side
    assert box.far_edge(1.30, 0.40)
    assert not box.line_goes_on(1.40 + FAR_MARGIN_M, 0.40) and box.waiting()
    assert box.line_goes_on(1.41 + FAR_MARGIN_M, 0.40) and not box.waiting()
    assert box.crossings == 1
    box.begin(2.00, 2.25)
    assert box.found(2.10) == pytest.approx(2.25 - STOPPING_M) and not box.backing
    box.begin(3.00, 3.25)
    assert box.found(3.35) == pytest.approx(3.25 + STOPPING_M) and box.backing
