"""The right-angle phases' tests of a junction at other angles (``angled_ways`` only):
whether a crossing's side branch crossed the array askew (:func:`skewed`, the crossing's)
and whether what lies past an end zone is as narrow as a line (:func:`narrow`, the end
zone's). Imported where first needed, with :mod:`~linefollow_sim.controller.mission.angled`:
off the heap of a run on right angles.
"""

import math

TYPE_CHECKING = False  # (typing's, which MicroPython lacks: True for mypy only)
if TYPE_CHECKING:
    from linefollow_sim.controller.mission.mission import Mission

SKEW = 0.36  # tan 20 degrees: a branch this far off square is read by angle
SKEW_ONE_SIDE = 0.7  # tan 35 degrees: the same from one side's stretches alone


def skewed(m: "Mission", begin_s: float, history: list) -> bool:
    """Whether a side branch crossed the array askew: where its outermost sensor
    and that one's neighbour (both off the line followed) began to read it lie along
    the travel as a tape square to the line would put them (both at once, or the
    tangent of the robot's turn off the line's held direction times their spacing
    apart) within ``SKEW`` times their spacing (20 degrees; with both sides read,
    their two slopes against each other: a line across has one, whatever the
    heading), in the mask's changes since 3 cm before the crossing began. Each
    sensor's first dark reading after a light one counts, not one whose stretch
    outlasted a tape met 30 degrees off square; none where the line followed lay
    under the inner one before the crossing (the inner dark, the outer not)."""
    n = m.g.sensor_count
    if crossed_twice(m, begin_s, history, 0) or crossed_twice(m, begin_s, history, n - 1):
        return True
    lat = m.g.lateral_offsets_m()
    held = m.axis.held_rad
    slopes: list = []
    tans: list = []
    for a, b in ((0, 1), (n - 1, n - 2)):
        if b < 0 or b >= n:
            continue
        starts = []
        turned = 0.0
        for i in (a, b):
            on = None
            # Seen light first (a stretch begun before tells nothing). The history holds
            # the mask's changes since the follower took over after the last turn: one
            # that begins inside the look-back had the line followed alone before it.
            light = bool(history) and history[0][0] >= begin_s - 0.03
            for row in history:
                if row[0] < begin_s - 0.03:
                    light = not row[1] >> i & 1  # (a mask holds till it changes)
                    continue
                if row[0] < begin_s - 0.005 and row[1] >> b & 1 and not row[1] >> a & 1:
                    # The line followed drifted under the inner one (a tape reaching it
                    # from inside: one reaching the outer first is a way leaving
                    # backwards, 135 degrees): no reading.
                    break
                if row[1] >> i & 1:
                    if on is None and light:
                        on = row[0]
                        turned += 0.5 * (row[2] - held)
                elif on is not None:
                    if row[0] - on > 2.0 * m.p.line_width_m:
                        on = None  # the line followed itself, drifted under it
                    break
                else:
                    light = True
            starts.append(on)
        if starts[0] is not None and starts[1] is not None:
            slopes.append((starts[0] - starts[1]) / (lat[a] - lat[b]))
            tans.append(math.tan(turned))
    if len(slopes) == 2:
        return abs(slopes[0] - slopes[1]) > SKEW
    # One side: against the heading held, which a bend before the junction biases.
    return bool(slopes) and abs(slopes[0] - tans[0]) > SKEW_ONE_SIDE


TWICE_M = 0.002  # a dark or light stretch counts once it lasted this much travel


def crossed_twice(m: "Mission", begin_s: float, history: list, i: int) -> bool:
    """Whether sensor ``i`` (an outermost one) crossed two tapes since the crossing began:
    dark, light, dark again, each for ``TWICE_M`` of travel. A tape square to the line
    darkens each sensor once, for its width; two ways on one side (a 45-degree way beside
    a right-angle one, 35-55 degrees apart) overlap under the inner sensors, which read
    them as one, but part before the outermost: read on by angle. Or one stretch longer
    than two line widths: a tape crossed at phi off the row darkens a sensor for w / sin
    phi, under 2 w for any way 30 degrees or more off straight on (a square one, w and
    the footprint's blur): two tapes merged on it too (a 55-70 degree way beside a
    right-angle one, 1-2 mm apart there, less than the blur)."""
    stretches = []  # (began, ended) of each dark stretch, m of travel
    began = None
    for row in history:
        if row[0] < begin_s:
            continue
        dark = row[1] >> i & 1
        if dark and began is None:
            began = row[0]
        elif not dark and began is not None:
            stretches.append((began, row[0]))
            began = None
    if began is not None:
        stretches.append((began, m.edge_s))
    count = 0
    last_end = -1.0
    for b, e in stretches:
        if e - b < TWICE_M:
            continue  # a flicker
        if e - b > 2.0 * m.p.line_width_m:
            return True  # longer than any one tape 30 degrees or more off straight on
        if count == 0 or b - last_end >= TWICE_M:
            count += 1
        last_end = e
    return count >= 2


def at_centre(m: "Mission", mask: int) -> None:
    """On the junction centre, before turning: no tape within a line width of the middle
    sensors means no way on, whatever the crossing read. The array stands a sensor offset
    (4 cm) past the centre, where the line arrived on (its end half a width past the
    centre) and a sharp corner's overlap with it (past a corner turning by 120 degrees or
    more, 1-2 cm on under the middle sensors, read as a way on: docs/mapping.md) lie
    behind it, and a way on lies under it. The map drops that way
    (``way_angles.no_way_on``)."""
    if m.g.sensor_x_m or not getattr(m.navigator, "angled", False):
        return  # two rows of sensors, or no map of angled ways
    lat = m.g.lateral_offsets_m()
    for i in range(len(lat)):
        if mask >> i & 1 and abs(lat[i]) <= m.p.line_width_m:
            return
    from linefollow_sim.controller.way_angles import no_way_on

    no_way_on(m.navigator)


def narrow(m: "Mission", mask: int) -> bool:
    """Whether the dark sensors span no more than a line (1.5 line widths): a zone met
    at an angle still lies under much of the array past its nominal size."""
    lat = m.g.lateral_offsets_m()
    lo, hi = 1.0, -1.0
    for i in range(len(lat)):
        if mask >> i & 1:
            lo, hi = min(lo, lat[i]), max(hi, lat[i])
    return hi - lo <= 1.5 * m.p.line_width_m
