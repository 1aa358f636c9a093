"""Phases ``stop`` and ``turn``: come to rest, turn in place onto the new line, settle.

``stop`` waits until the wheels stand still. Before a turn (a way is pending) it starts
``turn``; after one it opens the next segment at the point the robot turned at and hands
over to ``follow``. That point lay ``along`` ahead of the axle (negative: it braked past
it) and the axle ``side`` to the line's left; after a turn of a quarter or a half round,
along and side trade places (see :func:`turned_offsets`). A robot braking from junction
speed coasts a centimetre and a half past the centre; turning there would start the next
line that far to its side, and the follower's hard correction spins a wheel, which the
encoders count as distance. So past ``centre_tolerance_m`` it first backs up onto the
centre (``back_up``).

``turn`` rotates in place until the array acquires the new line: past ``min_turn_rad``
(measured from the line's direction, not from the heading the robot happened to have), the
new line sweeps in from the side it turns towards; the robot slows while it comes and takes
it when it reaches the centre; if it vanishes on its way there (a tape gap where the centre
sensors sweep the branch), the robot turns on to where the array last saw it and takes it
there. Past ``max_turn_rad`` with no line, the robot is lost. A blind turn (after backing
out of the end zone, where the array sees black all round) turns round by the encoders
alone, slowing over the last degrees.
"""

import math

from linefollow_sim.controller.contract import STOP
from linefollow_sim.controller.line_sensor import edge_run_middle, one_dark_run
from linefollow_sim.controller.mission.phase import Phase
from linefollow_sim.controller.vocab import BACK, EXPLORE, LEFT, RETURN, RIGHT

TYPE_CHECKING = False  # (typing's, which MicroPython lacks: True for mypy only)
if TYPE_CHECKING:
    from linefollow_sim.controller.mission.mission import Mission


def turned_offsets(way: str, along_m: float, side_m: float) -> tuple:
    """Where a point lies after the robot turned by ``way``: (ahead, to the left) of the
    axle, for a point that lay ``along_m`` ahead of it, on a line the axle was ``side_m``
    to the left of. Turning left, the old forward is the new right and the old left the new
    forward; turning right, the other way; turning round, both reverse."""
    if way == LEFT:
        return -side_m, -along_m
    if way == BACK:
        return -along_m, side_m
    if way == RIGHT or way[:1] not in ("+", "-"):
        return side_m, along_m
    from linefollow_sim.controller.way_angles import turned_by

    return turned_by(way, along_m, side_m)


class StopPhase(Phase):
    name = "stop"

    def __init__(self) -> None:
        self.pending = ""  # the way to turn once stopped; "" after a turn
        self.turn_s = 0.0  # where the robot stood when its last turn began

    def step(self, m: "Mission", t: float, s: float, mask: int, offset: float | None) -> tuple:
        if abs(m.speed.mps) > m.p.stopped_mps:
            return STOP
        if not self.pending:
            # A turn is done: the next segment starts here.
            if m.reopen is not None:
                event, s_point, back = m.reopen
                way = BACK if back else m.turn_kind
                offset, side = turned_offsets(way, s_point - self.turn_s, m.point_side_m)
                m.reopen = None
                if m.stage == RETURN and getattr(m.navigator, "ready_for_fast_run", False):
                    # Back on the start and turned round: the fast run begins here.
                    m.start_fast_run(offset)
                    return STOP
                m.open_segment(event, offset, side)
            if m.turn_kind and m.stage == EXPLORE:
                m.time_model.add_turn(m.turn_kind, t - m.turn_t0)
            m.turn_kind = ""
            m.follower.reset()
            # Not after a blind turn out of the end zone: its array stops a centimetre or
            # two short of the point before the goal on a short goal edge (12 cm), whose
            # branch it would not see.
            if not m.turning.was_blind:
                m.ignore_until = max(m.ignore_until, s + m.p.after_turn_ignore_m)
            m.go("follow")
            return STOP
        if self.pending != BACK and m.reopen is not None:
            past = s - m.reopen[1]
            if past > m.p.centre_tolerance_m and not m.backing.done_for(m.reopen[0]):
                m.backing.begin(m.reopen[0], m.reopen[1])
                m.go("back_up")
                return STOP
            m.point_side_m = m.crossing.axle_side_m(m)  # as it stands, after braking
        self.turn_s = s
        m.turning.begin(m, self.pending)
        self.pending = ""
        m.go("turn")
        return m.turning.step(m, t, s, mask, offset)


class BackUpPhase(Phase):
    """Reverse slowly along the line's direction onto the point, then stop (once a point)."""

    name = "back_up"

    def __init__(self) -> None:
        self.event = -1
        self.to_s = 0.0

    def begin(self, event: int, to_s: float) -> None:
        self.event = event
        self.to_s = to_s

    def done_for(self, event: int) -> bool:
        return self.event == event

    def step(self, m: "Mission", t: float, s: float, mask: int, offset: float | None) -> tuple:
        if s > self.to_s + 0.001:
            forward = m.hold_axis(m.p.back_up_duty)
            return (-forward[1], -forward[0])
        m.go("stop")  # the turn that was pending follows once stopped
        return STOP


class TurnPhase(Phase):
    name = "turn"

    def __init__(self) -> None:
        self.direction = 1  # +1 left (counter-clockwise), -1 right
        self.start_rad = 0.0
        self.min_rad = 0.0
        self.max_rad = 0.0
        self.blind = False  # turn round by the encoders alone
        self.aim_rad: float | None = None  # where the new line was last seen to lie
        self.was_blind = False  # the last turn was blind
        self.middle = edge_run_middle  # the run watched (way_angles.centre_run at an angle)

    def begin(self, m: "Mission", way: str) -> None:
        self.direction = 1 if way in (LEFT, BACK) else -1
        self.start_rad = m.axis.held_rad
        m.axis.clear()
        back = way == BACK
        self.min_rad = m.p.min_back_rad if back else m.min_turn_rad
        self.max_rad = m.p.max_back_rad if back else m.p.max_turn_rad
        self.middle = edge_run_middle
        if m.p.angled_ways or way[:1] in ("+", "-"):
            # Ways at other angles (way_angles.begin_turn): a turn to an angle looks for
            # its line within a window of the encoders' turn; a right-angle turn passes
            # the angled ways in its sweep first.
            from linefollow_sim.controller.way_angles import begin_turn

            begin_turn(self, m, way)
        self.aim_rad = None
        self.was_blind = self.blind

    def step(self, m: "Mission", t: float, s: float, mask: int, offset: float | None) -> tuple:
        turned = (m.odo.rotation_rad - self.start_rad) * self.direction
        if turned > self.max_rad:
            if not (m.p.angled_ways and self.max_rad < m.p.max_back_rad):
                return m.fail(f"turn found no line within {math.degrees(self.max_rad):.0f} deg")
            from linefollow_sim.controller.mission.angled import missed_turn

            if missed_turn(self, m, turned):
                return STOP  # (the next tick turns towards the new window)
        duty = m.p.turn_duty
        if self.blind:
            # By the encoders alone: slow down over the last degrees, or the brake carries
            # the robot 15-20 degrees past the line it is to follow.
            left = math.pi - turned
            if left <= math.radians(1.5):
                self.blind = False
                m.go("stop")
                return STOP
            # Never below the slowest duty seen to turn the wheels (the calibration sweep's,
            # raised while they stand still): a gearbox's friction holds them under it, and
            # more as the battery runs down (a fixed 0.06 stalled a sagging robot here).
            duty = min(duty, max(m.calibrating.min_duty, 0.5 * left))
            m.calibrating.unstick(m, m.p.turn_duty)
        elif turned >= self.min_rad:
            middle = self.middle(mask, m.g.sensor_count, self.direction > 0)
            # How far (sensors) the run on the side turned towards lies past the centre.
            past = None if middle is None else (middle - m.mid_sensor) * self.direction
            aim = self.aim_rad
            # The new line was seen coming, then hid in a tape gap (the centre sensors sweep
            # the branch 4 cm out, right where a gap may be): it lies where the array last
            # saw it. Take it there; the follower crosses the gap.
            if (
                aim is not None
                and (m.odo.rotation_rad - aim) * self.direction >= 0.0
                and (past is None or past > 1.0)
            ):
                m.go("stop")
                return STOP
            if past is not None:
                # The new line sweeps in from the side we turn towards: watch that run, slow
                # down while it comes, take it once it reaches the centre. The line we leave
                # sweeps out on the other side and is past the centre after min_turn_rad.
                if -0.5 <= past <= 1.0:
                    m.go("stop")  # settle, then follow
                    return STOP
                if past < 0:
                    duty = m.p.turn_slow_duty
                    if one_dark_run(mask) and offset is not None:
                        # The line lies atan(offset / L) further round (L the array's
                        # offset ahead of the axle, the axle on the junction centre).
                        ahead = math.atan2(offset, m.g.sensor_offset_m)
                        self.aim_rad = m.odo.rotation_rad + ahead
            elif aim is not None:
                duty = m.p.turn_slow_duty
        d = duty * self.direction
        return (-d, d)
