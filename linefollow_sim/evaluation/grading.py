"""Grading a run against the truth: did the controller see the junctions that are there?

The simulator side only: it reads the maze file's truth and the run log's true poses, and
compares them with what the controller reported (its junction events). Nothing here is
ever shown to the controller.

Junctions (points of the maze: corners, T and cross junctions, dead ends):
- a *visit* is a pass of the true axle midpoint within ``visit_radius_m`` of a maze point
  (the start, while the robot sits on it, and the goal, which is the end zone, excepted);
- each controller event is placed in the maze frame from the true pose at its time plus the
  distance ahead at which the controller put the point, and matched to the nearest maze
  point within ``match_radius_m``;
- an event and a visit of the same point within ``time_window_s`` pair up; a visit with no
  event is *missed*, an event with no visit is *false*; a paired event whose ways out
  differ from the true ones (relative to the true arrival heading) is *wrong_type*;
- an end-zone event is graded apart: it is the goal when its claimed point lies in the
  end-zone square (or within half the match radius of it; the firmware knows the rules'
  zone size, not this maze's); ``centre_error_cm`` is its distance from the zone's centre;
- a visit left unpaired beside a paired event of the same point within the time window
  is the same pass seen twice (a robot turning round at a dead end leaves and re-enters
  the visit radius), not a missed junction.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from linefollow_sim.controller.segments import Segment
from linefollow_sim.evaluation.records import EventRecord
from linefollow_sim.sim.loop import StageResult
from linefollow_sim.sim.runlog import RunLog
from linefollow_sim.track.model import Maze, direction_angle, direction_number, wrap_angle

RELATIVE = {0: "straight", 1: "left", 3: "right"}  # (way - arrival) mod 4


@dataclass(frozen=True, slots=True)
class GradingParams:
    visit_radius_m: float = 0.04
    match_radius_m: float = 0.06
    time_window_s: float = 2.5
    map_tolerance_m: float = 0.06  # a map point farther from its maze point is wrong

    @classmethod
    def for_robot(cls, sensor_offset_m: float, line_width_m: float) -> GradingParams:
        """A robot turns round at a dead end with its axle short of the point by about its
        array's offset less half a tape: the visit radius must reach that far."""
        return cls(visit_radius_m=max(0.04, sensor_offset_m - line_width_m / 2 + 0.015))


def true_ways(maze: Maze, point: str, arrival_dir: int) -> tuple[str, ...]:
    """Relative ways out of ``point`` for a robot arriving heading ``arrival_dir`` (1..4)
    (a point with a way at an angle: see :func:`true_ways_angled`)."""
    if not maze.is_square(point):
        return true_ways_angled(maze, point, direction_angle(arrival_dir))
    ways = []
    for d in maze.directions_at(point):
        rel = (d - arrival_dir) % 4
        if rel in RELATIVE:
            ways.append(RELATIVE[rel])
    order = ("left", "straight", "right")
    return tuple(w for w in order if w in ways)


def true_ways_angled(maze: Maze, point: str, arrival_rad: float) -> tuple[str, ...]:
    """Relative ways out of ``point`` at any angle for a robot arriving heading
    ``arrival_rad``: each way named by the quarter it leaves in (straight within 45
    degrees of the arrival heading, left or right up to 135 degrees off it; the way back
    is not a way out). A 45-degree branch is a side way."""
    ways = set()
    for angle, _ in maze.ways_at(point):
        rel = math.degrees(wrap_angle(angle - arrival_rad))
        if abs(rel) < 45.0:
            ways.add("straight")
        elif 45.0 <= rel < 135.0:
            ways.add("left")
        elif -135.0 < rel <= -45.0:
            ways.add("right")
    return tuple(w for w in ("left", "straight", "right") if w in ways)


def _visits(
    maze: Maze, t: np.ndarray, x: np.ndarray, y: np.ndarray, skip_times: list[float], r: float
) -> list[tuple[str, float]]:
    """(point, time of closest approach) for every pass within r of a point."""
    out = []
    for name, (px, py) in maze.points.items():
        if name == maze.goal:
            continue
        near = np.hypot(x - px, y - py) < r
        if not near.any():
            continue
        edges = np.flatnonzero(np.diff(np.concatenate([[0], near.astype(np.int8), [0]])))
        for a, b in zip(edges[::2], edges[1::2]):
            d = np.hypot(x[a:b] - px, y[a:b] - py)
            tv = float(t[a + int(np.argmin(d))])
            if any(ts - 1e-9 <= t[a] <= ts + 0.05 for ts in skip_times):
                continue  # the robot was put (or started) here
            out.append((name, tv))
    return sorted(out, key=lambda v: v[1])


def grade_junctions(
    maze: Maze,
    log: RunLog,
    stages: list[StageResult],
    junctions: list[EventRecord],
    params: GradingParams | None = None,
) -> dict:
    """Per stage: counts of true, detected, missed, false and wrong-type junctions, and the
    largest centre error; ``events``: the truth for each firmware event, in order."""
    p = params or GradingParams()
    t, x, y, h = log.t_s, log.x_m, log.y_m, np.unwrap(log.heading_rad)
    skip = [0.0] + [mt for mt, _ in log.marks]
    visits = _visits(maze, t, x, y, skip, p.visit_radius_m)
    used = [False] * len(visits)
    events = []
    for ev in junctions:
        he = float(np.interp(ev.t_s, t, h))
        cx = float(np.interp(ev.t_s, t, x)) + ev.ahead_m * math.cos(he)
        cy = float(np.interp(ev.t_s, t, y)) + ev.ahead_m * math.sin(he)
        row = _event_row(maze, ev, (cx, cy, he), visits, used, p)
        row["t_s"] = ev.t_s
        row["stage"] = ev.stage
        events.append(row)
    # A visit beside a paired event of the same point, close in time, is the same pass.
    for i, (vn, tv) in enumerate(visits):
        if not used[i] and any(
            e["point"] == vn
            and e["verdict"] in ("ok", "wrong_type")
            and abs(e["t_s"] - tv) <= p.time_window_s
            for e in events
        ):
            used[i] = True
    out: dict = {"events": events}
    for st in stages:
        out[st.name] = _stage_counts(st, events, visits, used)
    return out


def _event_row(
    maze: Maze,
    ev: EventRecord,
    centre: tuple[float, float, float],
    visits: list[tuple[str, float]],
    used: list[bool],
    p: GradingParams,
) -> dict:
    """One firmware event against the truth: the end zone by where its centre was put, a
    junction by the nearest point's unused visit within the time window (``used`` marked),
    else ``false``. ``centre``: the event's junction centre (m) and the heading (rad)."""
    cx, cy, he = centre
    name, dist = min(
        ((n, math.hypot(px - cx, py - cy)) for n, (px, py) in maze.points.items()),
        key=lambda v: v[1],
    )
    if ev.goal:
        # The end zone: not a junction; graded by where its centre was put.
        gx, gy = maze.points[maze.goal]
        ok = maze.end_zone_distance_m(cx, cy) <= p.match_radius_m / 2
        return {
            "point": maze.goal if ok else None,
            "verdict": "goal" if ok else "false",
            "centre_error_cm": round(math.hypot(gx - cx, gy - cy) * 100, 2),
        }
    if dist <= p.match_radius_m:
        for i, (vn, tv) in enumerate(visits):
            if not used[i] and vn == name and abs(tv - ev.t_s) <= p.time_window_s:
                used[i] = True
                if maze.is_square(name):
                    arrival = direction_number(math.cos(he), math.sin(he))
                    truth = true_ways(maze, name, arrival)
                else:  # arrived along the way whose reverse is nearest the heading
                    back = min(
                        (abs(wrap_angle(a + math.pi - he)), a) for a, _ in maze.ways_at(name)
                    )[1]
                    truth = true_ways_angled(maze, name, back + math.pi)
                return {
                    "point": name,
                    "verdict": "ok" if ev.ways == truth else "wrong_type",
                    "true_ways": list(truth),
                    "centre_error_cm": round(dist * 100, 2),
                }
    return {"point": None, "verdict": "false", "centre_error_cm": None}


def _stage_counts(
    st: StageResult, events: list[dict], visits: list[tuple[str, float]], used: list[bool]
) -> dict:
    """One stage's counts over the events and visits inside its time span."""
    t0, t1 = st.start_s, st.start_s + st.sim_time_s + 1e-9
    evs = [e for e in events if t0 <= e["t_s"] <= t1]
    vis = [(v, u) for v, u in zip(visits, used) if t0 <= v[1] <= t1]
    errors = [
        e["centre_error_cm"]
        for e in evs
        if e["centre_error_cm"] is not None and e["verdict"] != "goal"
    ]
    goal_errors = [e["centre_error_cm"] for e in evs if e["verdict"] == "goal"]
    evs = [e for e in evs if e["verdict"] != "goal"]
    return {
        "true": len(vis),
        "detected": sum(e["verdict"] != "false" for e in evs),
        "missed": sum(not u for _, u in vis),
        "false": sum(e["verdict"] == "false" for e in evs),
        "wrong_type": sum(e["verdict"] == "wrong_type" for e in evs),
        "max_centre_error_cm": max(errors) if errors else None,
        "missed_points": [vn for (vn, _), u in vis if not u],
        "goal_error_cm": max(goal_errors) if goal_errors else None,
    }


def stage_route(maze: Maze, grading: dict, stage: str) -> list[str]:
    """The maze points a stage drove through: start, every matched event, goal."""
    route = [maze.start]
    for ev in grading["events"]:
        if ev["stage"] == stage and ev["point"] is not None and ev["point"] != route[-1]:
            route.append(ev["point"])
    if route[-1] != maze.goal:
        route.append(maze.goal)
    return route


def route_length_m(maze: Maze, route: list[str]) -> float:
    """Length of a route along maze edges; ValueError if two consecutive points are not joined."""
    total = 0.0
    for a, b in zip(route, route[1:]):
        if b not in maze.neighbours(a):
            raise ValueError(f"{a} and {b} are not joined by an edge")
        total += maze.edge_length_m(a, b)
    return total


def segment_truth(maze: Maze, segments: list[Segment], grading: dict) -> list[dict]:
    """For every measured segment: its true end points and length (None if unknown).

    Ends come from the junction grading (the matched maze point of each event, the end
    zone's included); the start is known. A segment whose ends are not joined by one edge
    gets no length.
    """
    events = grading["events"]
    out = []

    def point(i: int) -> str | None:
        if i == -1:
            return maze.start
        return events[i]["point"] if 0 <= i < len(events) else None

    for seg in segments:
        a, b = point(seg.start_event), point(seg.end_event)
        length = maze.edge_length_m(a, b) if a and b and b in maze.neighbours(a) else None
        out.append({"from": a, "to": b, "true_m": length, "stage": seg.stage})
    return out
