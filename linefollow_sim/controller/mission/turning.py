"""Phases ``stop`` and ``turn``: come to rest, turn in place onto the new line, settle.

``stop`` waits until the wheels stand still. Before a turn (a way is pending) it starts
``turn``; after one it opens the next segment where the robot now stands (after turning
round, the point the robot turned at lies behind the axle by what was left to reach it)
and hands over to ``follow``.

``turn`` rotates in place until the array acquires the new line: past ``min_turn_rad``
(measured from the line's direction, not from the heading the robot happened to have),
the new line sweeps in from the side it turns towards; the robot slows while it comes and
takes it when it reaches the centre. Past ``max_turn_rad`` with no line, the robot is
lost. A blind turn (after backing out of the end zone, where the array sees black all
round) turns round by the encoders alone, slowing over the last degrees.
"""

import math

from linefollow_sim.controller.contract import STOP, Command
from linefollow_sim.controller.line_sensor import dark_runs
from linefollow_sim.controller.mission.phase import Phase
from linefollow_sim.controller.vocab import BACK, EXPLORE, LEFT, RETURN


class StopPhase(Phase):
    name = "stop"

    def __init__(self) -> None:
        self.pending = ""  # the way to turn once stopped; "" after a turn
        self.turn_s = 0.0  # where the robot stood when its last turn began

    def step(self, m, t: float, s: float, mask: int, offset: float | None) -> Command:
        if abs(m.speed.mps) > m.p.stopped_mps:
            return STOP
        if not self.pending:
            # A turn is done: the next segment starts here.
            if m.reopen is not None:
                event, s_point, back = m.reopen
                offset = -(s_point - self.turn_s) if back else 0.0
                m.reopen = None
                if m.stage == RETURN and getattr(m.navigator, "ready_for_fast_run", False):
                    # Back on the start and turned round: the fast run begins here.
                    m.start_fast_run(offset)
                    return STOP
                m.open_segment(event, offset)
            if m.turn_kind and m.stage == EXPLORE:
                m.time_model.add_turn(m.turn_kind, t - m.turn_t0)
            m.turn_kind = ""
            m.follower.reset()
            m.ignore_until = max(m.ignore_until, s + m.p.after_turn_ignore_m)
            m.go("follow")
            return STOP
        self.turn_s = s
        m.turning.begin(m, self.pending)
        self.pending = ""
        m.go("turn")
        return m.turning.step(m, t, s, mask, offset)


class TurnPhase(Phase):
    name = "turn"

    def __init__(self) -> None:
        self.direction = 1  # +1 left (counter-clockwise), -1 right
        self.start_rad = 0.0
        self.min_rad = 0.0
        self.max_rad = 0.0
        self.blind = False  # turn round by the encoders alone

    def begin(self, m, way: str) -> None:
        self.direction = 1 if way in (LEFT, BACK) else -1
        self.start_rad = m.axis.held_rad
        m.axis.clear()
        back = way == BACK
        self.min_rad = m.p.min_back_rad if back else m.p.min_turn_rad
        self.max_rad = m.p.max_back_rad if back else m.p.max_turn_rad

    def step(self, m, t: float, s: float, mask: int, offset: float | None) -> Command:
        turned = (m.odo.rotation_rad - self.start_rad) * self.direction
        if turned > self.max_rad:
            return m.fail(f"turn found no line within {math.degrees(self.max_rad):.0f} deg")
        duty = m.p.turn_duty
        if self.blind:
            # By the encoders alone: slow down over the last degrees, or the brake carries
            # the robot 15-20 degrees past the line it is to follow.
            left = math.pi - turned
            if left <= math.radians(1.5):
                self.blind = False
                m.go("stop")
                return STOP
            duty = min(duty, max(0.06, 0.5 * left))
        elif turned >= self.min_rad:
            runs = dark_runs(mask, m.g.sensor_count)
            if runs:
                # The new line sweeps in from the side we turn towards: watch that run, slow
                # down while it comes, take it once it reaches the centre. The line we leave
                # sweeps out on the other side and is past the centre after min_turn_rad.
                first, last = runs[0] if self.direction > 0 else runs[-1]
                past = (0.5 * (first + last) - m.mid_sensor) * self.direction  # >0: past centre
                if -0.5 <= past <= 1.0:
                    m.go("stop")  # settle, then follow
                    return STOP
                if past < 0:
                    duty = m.p.turn_slow_duty
        d = duty * self.direction
        return Command(-d, d)
