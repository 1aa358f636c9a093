"""The built-in firmware's phases, each driven on its own with synthetic sensing.

A phase sees (t, s, mask, offset): time, distance driven, the dark sensors and the line's
position. These tests put a Mission into one phase and feed it exactly what would come.
"""

from __future__ import annotations

import math

import pytest

from linefollow_sim.controller.check import check_controller
from linefollow_sim.controller.contract import STOP, Frame, RobotGeometry
from linefollow_sim.controller.mission import Mission, MissionParams
from linefollow_sim.controller.mission.mission import branch_marks
from linefollow_sim.controller.mission.motion import LineAxis, SlewLimiter, WheelSpeed, ramp
from linefollow_sim.controller.navigation import Navigator
from linefollow_sim.controller.vocab import BACK, EXPLORED, LEFT, LOST, RIGHT, STRAIGHT
from linefollow_sim.controller.window import RecentWindow

G = RobotGeometry()
LEFT_HALF, RIGHT_HALF, CENTRE = 0b00001111, 0b11110000, 0b00011000


class Scripted(Navigator):
    """Answers from a list; records what it was asked."""

    name = "scripted"

    def __init__(self, *answers: str) -> None:
        self.answers = list(answers)
        self.asked: list[tuple[frozenset, bool]] = []

    def choose(self, ways, at):
        self.asked.append((ways, at.goal))
        return self.answers.pop(0)


def _mission(*answers: str) -> tuple[Mission, Scripted]:
    nav = Scripted(*answers)
    m = Mission(G, MissionParams(), nav)
    m.go("follow")  # as if calibrated
    m.open_segment(-1)
    return m, nav


def _stand_still(m: Mission) -> None:
    m.speed.clear()


def test_the_mission_keeps_the_contract():
    assert check_controller(Mission) == []
    m = Mission(G)
    assert (m.done, m.waiting_for_start, m.stage, m.phase) == (False, False, "explore", "calibrate")
    assert m.pose_estimate() == (0.0, 0.0, math.pi / 2)


def _spin_up(m: Mission, readings, ticks: int = 3000) -> list[float]:
    """Step the mission on wheels that go where the duties say (full duty: 0.5 m/s)."""
    left_m = right_m = 0.0
    per = G.metres_per_count
    seen = []
    for k in range(ticks):
        frame = Frame(k * 0.002, readings(k), round(left_m / per), round(right_m / per), False)
        left, right = m.step(frame)
        left_m += left * 0.5 * 0.002
        right_m += right * 0.5 * 0.002
        seen.append(m.odo.rotation_rad)
        if m.phase != "calibrate":
            break
    return seen


def test_calibration_sweeps_the_array_both_ways_then_follows():
    m = Mission(G)
    seen = _spin_up(m, lambda k: (100 + (k // 20 % 2) * 800,) * 8)  # tape and floor in turn
    assert m.phase == "follow"
    assert max(seen) == pytest.approx(math.radians(55), abs=math.radians(3))
    assert min(seen) == pytest.approx(-math.radians(55), abs=math.radians(3))
    assert abs(seen[-1]) < math.radians(2)
    assert m.calibration.contrast() == 800


def test_calibration_that_sees_no_contrast_loses_the_robot():
    m = Mission(G)
    _spin_up(m, lambda k: (500 + k % 3,) * 8)
    assert m.status == LOST and "too little contrast (0 counts)" in m.reason


def test_follow_hands_a_half_dark_array_to_the_crossing():
    m, _ = _mission()
    cmd = m.following.step(m, 1.0, 0.30, LEFT_HALF, 0.02)
    assert m.phase == "crossing" and m.crossing.ways == {LEFT}
    assert cmd == m.hold_axis()  # across the junction the encoders hold the line's direction


def test_follow_turns_round_where_the_tape_ends():
    m, nav = _mission(BACK)
    s = 0.40
    for k in range(40):  # the tape is gone from s = 0.40 on
        m.edge_s = s
        m.following.step(m, 1.0 + k * 0.002, s, 0, None)
        s += 0.001
        if m.phase != "follow":
            break
    assert nav.asked == [(frozenset(), False)]
    assert m.phase == "stop" and m.stopping.pending == BACK
    event = m.junctions[-1]
    assert event.kind == "dead_end"
    # The dead end's point: half a tape before where the tape ended, an offset ahead (no
    # analog readings were traced: where the array lost the tape, uncalibrated).
    expected = 0.40 - s + 0.001 + G.sensor_offset_m - 0.019 / 2
    assert event.ahead_m == pytest.approx(expected, abs=1e-9)


def test_a_line_lost_off_the_side_is_turned_towards_not_taken_for_a_dead_end():
    m, nav = _mission()
    m.edge_s = 0.40
    m.following.step(m, 1.0, 0.40, 0b00000011, 0.028)  # last seen under the left sensors
    d = m.p.turn_slow_duty
    for k in range(40):  # 4 cm without the line: a dead end, had it left end on
        s = 0.40 + 0.001 * k
        m.edge_s = s
        assert m.following.step(m, 1.0 + k * 0.002, s, 0, None) == (-d, d)  # turn left
    assert nav.asked == [] and m.phase == "follow"
    m.following.step(m, 2.0, 0.45, 0b00011000, 0.0)  # found again: following on
    assert m.following.search_rad is None


def _gap_then(m: Mission, after: list[tuple[int, float | None]]) -> None:
    """The line under the middle sensors, 3 mm of no tape, then the readings ``after``
    (mask, offset), a millimetre apart."""
    s = 0.40
    readings = [(CENTRE, 0.0)] * 5 + [(0, None)] * 3 + after
    for k, (mask, offset) in enumerate(readings):
        m.edge_s = s
        m.following.step(m, 1.0 + k * 0.002, s, mask, offset)
        s += 0.001
        if m.phase != "follow":
            break


def test_a_line_seen_past_a_tape_s_end_off_to_the_side_is_a_dead_end_not_a_way_on():
    """Generated angled mazes 5 and 17: a dead end 4.4 or 6.1 cm from another line. Its
    tape met the array's outer sensor a few millimetres after the line ended: within
    the gap a tape may have (``gap_m``), so it was followed as the line going on, a
    junction read there. Tape 3 cm from where the line was lost, none in the middle:
    another line, and the tape's end a dead end."""
    m, nav = _mission(BACK)
    _gap_then(m, [(0b10000000, -0.0333)] * 3)
    assert nav.asked == [(frozenset(), False)]
    assert m.phase == "stop" and m.stopping.pending == BACK
    assert m.junctions[-1].kind == "dead_end"


@pytest.mark.parametrize(
    "after",
    [
        [(CENTRE, 0.002)] * 5,  # the gap's far side where the line was
        [(0, -0.0128)] * 2 + [(CENTRE, 0.0)] * 5,  # first placed far off by analog only
        [(0b10000000, -0.0333)] + [(CENTRE, 0.0)] * 5,  # one outer reading, then the line
    ],
)
def test_a_tape_gap_s_far_side_where_the_line_was_is_the_line_going_on(after):
    m, nav = _mission()
    _gap_then(m, after)
    assert nav.asked == [] and m.phase == "follow"
    assert m.following.gap_start is None  # the gap is over


def _cross(m: Mission, masks: list[int], s0: float = 0.5) -> float:
    s = s0
    m.edge_s = s
    m.following.step(m, 2.0, s, masks[0], 0.0)
    for mask in masks[1:]:
        s += 0.001
        m.edge_s = s - 0.0005
        m.crossing.step(m, 2.0 + s, s, mask, 0.0 if mask else None)
        if m.phase != "crossing":
            break
    return s


def test_the_crossing_reads_a_t_junction_and_finds_its_centre():
    m, nav = _mission(LEFT)
    # 19 mm of the left half dark (the branch tape), then only the line ahead.
    _cross(m, [LEFT_HALF] * 19 + [CENTRE] * 40)
    assert nav.asked == [(frozenset({LEFT, STRAIGHT}), False)]
    assert m.phase == "to_centre"
    # The centre: midway across the branch tape, one sensor offset ahead of the array.
    begin, end = m.crossing.begin_s, m.crossing.end_s
    assert m.to_centre.centre_s == pytest.approx(0.5 * (begin + end) + G.sensor_offset_m)
    assert m.junctions[-1].ways == (LEFT, STRAIGHT)


def test_straight_on_goes_back_to_following():
    m, nav = _mission(STRAIGHT)
    _cross(m, [RIGHT_HALF] * 19 + [CENTRE] * 40)
    assert nav.asked[0][0] == frozenset({RIGHT, STRAIGHT})
    assert m.phase == "follow"


def test_a_side_branch_with_a_tape_gap_under_one_sensor_is_still_a_branch():
    # A 1 cm gap 2 cm out on the left branch: sensor 1 never sees it.
    m, nav = _mission(LEFT)
    _cross(m, [0b00001101] * 19 + [CENTRE] * 40)
    assert nav.asked == [(frozenset({LEFT, STRAIGHT}), False)]
    # The line alone (three sensors across the middle) is no branch; on a robot with two
    # sensors a side, only the whole half is.
    assert m.branches(0b00011100) == (False, False)
    assert branch_marks(0b11, 0b01) == ({0b11}, -1)


def _follow(m: Mission, masks: list[int], s: float = 0.30, ds: float = 0.001) -> float:
    for mask in masks:
        s += ds
        m.edge_s = s
        m.following.step(m, 1.0, s, mask, 0.01 if mask else None)
        if m.phase != "follow":
            break
    return s


def test_a_half_dark_but_its_outermost_sensor_crossed_like_a_tape_is_a_branch():
    weak = 0b00011110  # sensors 1-4: a gap over sensor 0, or a wide line, or a steep one
    m, _ = _mission()
    _follow(m, [weak] * 40 + [CENTRE])  # 4 cm of it: a wide line, no branch
    assert m.phase == "follow"
    _follow(m, [weak] * 20, ds=0.0)  # pivoting in place over a line: no branch either
    _follow(m, [CENTRE] * 2)
    _follow(m, [weak] * 7)  # swept by a steep line for 7 mm: none
    _follow(m, [CENTRE] * 2)
    assert m.phase == "follow"
    s = _follow(m, [weak] * 15 + [CENTRE])  # as long as a tape is wide: a branch crossed
    assert m.phase == "crossing" and m.crossing.ways == {LEFT}
    assert m.crossing.begin_s == pytest.approx(s - 0.015)


def test_in_a_crossing_a_half_dark_but_its_outermost_sensor_counts_once_it_lasts():
    weak = 0b11111110  # the right branch whole; the left half all but sensor 0
    m, nav = _mission(RIGHT)
    _cross(m, [RIGHT_HALF | 0b0110] * 12 + [weak] * 5 + [CENTRE] * 40)  # a line met steeply
    assert nav.asked == [(frozenset({RIGHT, STRAIGHT}), False)]
    m, nav = _mission(RIGHT)
    _cross(m, [weak] * 16 + [CENTRE] * 40)  # as long as a tape is wide: a branch
    assert nav.asked == [(frozenset({LEFT, RIGHT, STRAIGHT}), False)]


def test_a_tape_gap_where_the_probe_looks_does_not_hide_the_way_on():
    m, nav = _mission(LEFT)
    # The crossing, then the line ahead from 1 cm on, then 2 cm of gap over the probe point.
    _cross(m, [LEFT_HALF] * 19 + [CENTRE] * 13 + [0] * 20)
    assert nav.asked == [(frozenset({LEFT, STRAIGHT}), False)]


def test_a_crossing_tape_met_at_an_angle_is_no_way_on():
    m, nav = _mission(LEFT)
    # The centre sensors leave the crossing tape 6 mm after the outer ones: no line ahead.
    _cross(m, [LEFT_HALF] * 19 + [CENTRE] * 6 + [0] * 30)
    assert nav.asked == [(frozenset({LEFT}), False)]


def test_to_centre_starts_the_turn_a_brake_lead_before_the_centre():
    m, _ = _mission()
    m.to_centre.begin(1.0, LEFT)
    m.go("to_centre")
    assert m.to_centre.step(m, 3.0, 0.99, 0, None) == m.hold_axis()
    assert m.phase == "to_centre"
    assert m.to_centre.step(m, 3.0, 1.0 - m.p.brake_lead_m, 0, None) == STOP
    assert m.phase == "stop" and m.stopping.pending == LEFT


def _rotate(m: Mission, rad: float) -> None:
    arc = rad * G.wheel_base_m / 2
    m.odo.left_m, m.odo.right_m = -arc, arc


def test_a_turn_takes_the_new_line_once_it_reaches_the_centre():
    m, _ = _mission()
    m.begin_turn(LEFT)
    _stand_still(m)
    m.stopping.step(m, 4.0, 0.0, 0, None)
    assert m.phase == "turn"
    _rotate(m, math.radians(30))  # before the guard nothing counts
    assert m.turning.step(m, 4.1, 0.0, 0b00000011, 0.0) == (-m.p.turn_duty, m.p.turn_duty)
    _rotate(m, math.radians(70))
    slow = m.turning.step(m, 4.2, 0.0, 0b00000011, 0.0)  # coming in from the left
    assert slow == (-m.p.turn_slow_duty, m.p.turn_slow_duty)
    assert m.turning.step(m, 4.3, 0.0, 0b00011000, 0.0) == STOP  # at the centre: take it
    assert m.phase == "stop" and m.stopping.pending == ""


def test_a_turn_whose_new_line_hides_in_a_tape_gap_takes_it_where_the_array_saw_it():
    m, _ = _mission()
    m.begin_turn(LEFT)
    _stand_still(m)
    m.stopping.step(m, 4.0, 0.0, 0, None)
    _rotate(m, math.radians(70))
    seen = 0.0333  # the line under sensor 0, 3.3 cm to the left: 40 degrees further round
    m.turning.step(m, 4.1, 0.0, 0b00000001, seen)
    aim = math.radians(70) + math.atan2(seen, G.sensor_offset_m)
    _rotate(m, aim - 0.02)  # the centre sensors sweep the gap: nothing seen, keep turning
    assert m.turning.step(m, 4.2, 0.0, 0, None) == (-m.p.turn_slow_duty, m.p.turn_slow_duty)
    _rotate(m, aim + 0.001)
    assert m.turning.step(m, 4.3, 0.0, 0, None) == STOP
    assert m.phase == "stop"


def test_a_turn_that_finds_no_line_loses_the_robot():
    m, _ = _mission()
    m.begin_turn(LEFT)
    _stand_still(m)
    m.stopping.step(m, 4.0, 0.0, 0, None)
    _rotate(m, m.p.max_turn_rad + 0.01)
    assert m.turning.step(m, 5.0, 0.0, 0, None) == STOP
    assert m.status == LOST and "turn found no line" in m.reason


def test_the_end_zone_is_a_long_dark_crossing_and_the_robot_stops_in_it():
    m, nav = _mission("stop")
    s = _cross(m, [0xFF] * 80)
    assert nav.asked == [(frozenset(), True)]
    assert m.phase == "end_zone"
    # Drive the axle into the zone, stand still: the exploration is over.
    while m.phase == "end_zone":
        s += 0.001
        _stand_still(m)
        m.end_zone.step(m, 9.0, s, 0xFF, None)
    assert m.status == EXPLORED and m.waiting_for_start and not m.done


def test_mapping_past_the_goal_backs_out_of_the_zone_and_turns_blind():
    m, _ = _mission(BACK)
    s = _cross(m, [0xFF] * 80)
    while m.phase == "end_zone":
        s += 0.001
        _stand_still(m)
        m.end_zone.step(m, 9.0, s, 0xFF, None)
    assert m.phase == "reverse"
    assert m.reversing.to_s == pytest.approx(m.end_zone.edge_s + G.sensor_offset_m)
    left, right = m.reversing.step(m, 9.5, s, 0xFF, None)
    assert left < 0 and right < 0
    _stand_still(m)
    m.reversing.step(m, 9.6, m.reversing.to_s - 0.001, 0xFF, None)
    assert m.turning.blind and m.stopping.pending == BACK


def test_ramp_and_slew_limit_only_growth():
    assert ramp(0.0, 0.5, 0.1) == pytest.approx(0.1)
    assert ramp(0.5, 0.0, 0.1) == 0.0  # braking acts at once
    assert ramp(0.3, -0.3, 0.1) == pytest.approx(-0.1)  # reversal: via the brake
    slew = SlewLimiter(8.0)
    out = slew.limit((0.5, 0.5), 0.01)
    assert out == pytest.approx((0.08, 0.08))
    assert slew.limit((0.0, 0.0), 0.02) == (0.0, 0.0)


def test_wheel_speed_comes_from_a_window_of_positions():
    speed = WheelSpeed(ticks=3)
    assert speed.mps == 0.0
    for k in range(5):
        speed.add(k * 0.002, 0.001 * k, 0.002 * k)  # right wheel at 1 m/s
    assert speed.mps == pytest.approx(1.0)


def test_the_line_axis_is_the_mean_heading_corrected_by_the_swing():
    """A robot driving 10 degrees across a line: its heading never once points along the
    line, yet the array, seeing the line slide sideways, says where the line points."""
    axis = LineAxis(window_m=0.1, sensor_offset_m=0.04)
    slant = math.radians(10.0)
    for k in range(101):  # 10 cm at 10 degrees to the line (its axis at heading 0)
        s = k * 0.001
        axis.add(s, slant, 0.005 - s * math.tan(slant), 0.0, 0.0)  # the line slides right
    assert axis.mean(0.1, 9.0) == pytest.approx(0.0, abs=math.radians(0.5))
    weave = LineAxis(window_m=0.1, sensor_offset_m=0.04)
    for k in range(301):  # a follower weaving by +-0.1 rad about the line, settled
        s = k * 0.001
        psi = 0.1 * math.sin(s / 0.01)
        weave.add(s, psi, -0.01 * (0.1 * -math.cos(s / 0.01) + 0.1) - 0.04 * psi, 0.0, 0.0)
    assert abs(weave.mean(0.3, 9.0)) < 0.02
    assert LineAxis(0.1, 0.04).mean(0.0, 0.7) == 0.7  # nothing followed yet: the fallback


def test_the_axles_side_offset_comes_from_the_array_and_the_encoders():
    """Following north 3 mm right of the line, parallel to it: the array sees the line
    3 mm to its left; then the robot drifts 2 mm further right by its encoders."""
    axis = LineAxis(window_m=0.1, sensor_offset_m=0.04)
    for k in range(100):
        s = k * 0.001
        axis.add(s, 0.0, 0.003, 0.003, s)  # odometry: x east, y north; heading north
    axis.hold(0.099, 0.0)
    ref = axis.side_reference(0.099, 0.04)
    assert ref[0] == pytest.approx(-0.003)  # the axle: 3 mm right of the line
    assert axis.side_now(ref, 0.005, 0.12) == pytest.approx(-0.005)
    # A robot turned 10 degrees left of the line puts its array 7 mm left of its axle.
    turned = LineAxis(window_m=0.1, sensor_offset_m=0.04)
    for k in range(100):
        turned.add(k * 0.001, 0.0, 0.0, 0.0, k * 0.001)
    turned.held_rad = -math.radians(10.0)  # the line points 10 degrees right
    assert turned.side_reference(0.099, 0.04)[0] == pytest.approx(-0.04 * math.radians(10.0))


def test_recent_window_keeps_the_last_values_oldest_first():
    w = RecentWindow(3)
    for v in range(5):
        w.append(v)
    assert list(w) == [2, 3, 4] and (w.oldest(), w.newest(), len(w)) == (2, 4, 3)
    w.clear()
    assert list(w) == [] and len(w) == 0


def test_holding_the_line_at_full_junction_duty_stays_within_the_motor_range():
    m = Mission(G, MissionParams(junction_duty=1.0))
    m.axis.held_rad = 1.0  # far to the left of where the robot points
    assert m.hold_axis() == (0.85, 1.0)
