"""The run report: a versioned, strict-JSON document, written atomically.

Schema ``schema_version`` 2 (fields are only ever added within a version); docs/report.md
lists every field. In short:

- ``schema_version``, ``generator`` (package, version, which tick core and which build of
  the controller ran)
- ``spec``: the run's full :class:`RunSpec` (``linefollow-sim rerun`` rebuilds it)
- ``maze``, ``maze_file``, ``seed``, ``algorithm`` (the firmware, or the built-in's
  navigator), ``follower`` (built-in only)
- ``status``, ``reason``, ``goal_reached``, ``sim_time_s``, ``wall_time_s``, ``steps``
- ``explore`` / ``return`` / ``fast_run``: per stage time, true distance, junctions graded
- ``navigator`` (name and record), and for the built-in kinds ``preference``,
  ``hand_rule`` or the mapping's ``map``, ``plan``, ``mapping``, ``truth``
- ``segments``: every measured segment with each Section V estimator's length
- ``firmware``: the firmware's own report; ``firmware_error`` when it broke the contract
- ``robot_truth``: the simulated robot's true figures (never shown to the firmware)
"""

from __future__ import annotations

import json
import math
import os
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from linefollow_sim import __version__
from linefollow_sim.controller.distance import ESTIMATORS, DistanceCalibration, estimate_m
from linefollow_sim.controller_build import controller_build
from linefollow_sim.evaluation.grading import GradingParams, grade_junctions, segment_truth
from linefollow_sim.evaluation.map_grading import grade_map, map_in_maze_frame
from linefollow_sim.evaluation.records import FirmwareRecord
from linefollow_sim.sim.loop import RunResult, StageResult

SCHEMA_VERSION = 2


def _cm(v: float) -> float:
    return round(v * 100.0, 4)


def segment_report(
    record: FirmwareRecord, truths: list[dict], cal: DistanceCalibration
) -> list[dict[str, Any]]:
    """Every measured segment: true ends and length, and each estimator's length (cm)."""
    out = []
    for seg, truth in zip(record.segments, truths):
        out.append(
            {
                "stage": truth["stage"],
                "from": truth["from"],
                "to": truth["to"],
                "true_cm": _cm(truth["true_m"]) if truth["true_m"] is not None else None,
                "n_right": seg.n_right,
                "n_left": seg.n_left,
                "estimates_cm": {e: _cm(estimate_m(seg, e, cal)) for e in ESTIMATORS},
            }
        )
    return out


# The run log's mark when the simulator puts the robot back on the start (sim/loop.py).
PLACED_MARK = "placed on the start"
START_RADIUS_M = 0.05  # a fast run the firmware starts itself begins this close to the start


def _fast_stage(result: RunResult) -> StageResult | None:
    """The fast run: the first stage named ``fast`` that began on the start, the robot put
    back there by the simulator or driven back by the firmware (its true axle within
    :data:`START_RADIUS_M`). A stage the firmware merely calls ``fast`` mid-course (just
    before it stops in the end zone, say) is no fast run, and scores nothing."""
    log = result.log
    placed = {t for t, label in log.marks if label == PLACED_MARK}
    x0, y0, _ = result.spec.sim.placed(result.spec.maze.start_pose())
    for st in result.stages:
        if st.name != "fast":
            continue
        if st.start_s in placed:
            return st
        row = min(int(np.searchsorted(log.t_s, st.start_s)), len(log) - 1)
        if row >= 0 and math.hypot(log.x_m[row] - x0, log.y_m[row] - y0) <= START_RADIUS_M:
            return st
    return None


def _stage_report(result: RunResult, name: str) -> dict[str, Any] | None:
    st = _fast_stage(result) if name == "fast" else result.stage(name)
    if st is None:
        return None
    return {
        "sim_time_s": round(st.sim_time_s, 6),
        "distance_cm": _cm(st.distance_m),
        "goal_reached": st.goal_reached,
        "stopped_in_end_zone": st.stopped_in_end_zone,
    }


def _plan_report(plan: dict[str, Any]) -> dict[str, Any]:
    def cm(key: str) -> float | None:
        return _cm(plan[key]) if key in plan else None

    return {
        "objective": plan.get("objective"),
        "path": plan.get("path", []),
        "length_cm": cm("length_m"),
        "expected_time_s": plan.get("expected_time_s"),
        "dijkstra_length_cm": cm("dijkstra_length_m"),
        "astar_length_cm": cm("astar_length_m"),
        "time_model": plan.get("time_model"),
    }


def motors_report(result: RunResult) -> dict[str, Any]:
    """Each motor's current over the run (A), from the log's rows (every ``log_period_s``,
    each the current as that tick's duty takes effect): the mean of its size, its peak
    size, and the stall current it is the fraction of (negative currents brake)."""
    log = result.log
    out: dict[str, Any] = {"stall_current_a": result.spec.robot.motor.stall_current_a}
    for side, col in (("left", log.left_current_a), ("right", log.right_current_a)):
        size = np.abs(col)
        out[side] = {
            "mean_current_a": round(float(size.mean()), 4) if len(size) else None,
            "peak_current_a": round(float(size.max()), 4) if len(size) else None,
        }
    return out


def _graded_junctions(
    result: RunResult, record: FirmwareRecord
) -> tuple[dict[str, list[dict[str, Any]]], dict[str, Any]]:
    """The firmware's junctions by stage, each with its verdict against the truth, and the
    grading (an image track without a graph: ungraded)."""
    maze = result.spec.maze
    if maze.graph_known:
        geometry = result.spec.firmware_geometry()
        grading = grade_junctions(
            maze,
            result.log,
            result.stages,
            record.junctions,
            GradingParams.for_robot(geometry.sensor_offset_m, maze.line_width_m),
        )
    else:  # an image track without a graph: no true junctions to grade against
        grading = {
            "events": [
                {"point": None, "verdict": "ungraded", "centre_error_cm": None}
                for _ in record.junctions
            ]
        }
    junctions: dict[str, list[dict[str, Any]]] = {}
    for j, truth in zip(record.junctions, grading["events"]):
        junctions.setdefault(j.stage, []).append(
            {
                "t_s": j.t_s,
                "x_cm": _cm(j.x_m),
                "y_cm": _cm(j.y_m),
                "kind": j.kind,
                "ways": list(j.ways),
                "choice": j.choice,
                "truth": truth,
            }
        )
    return junctions, grading


def _stages(
    report: dict[str, Any],
    result: RunResult,
    junctions: dict[str, list[dict[str, Any]]],
    grading: dict[str, Any],
) -> None:
    """The return and fast-run stages' sections, with their junctions."""
    back = _stage_report(result, "return")
    if back is not None:
        back["junctions"] = junctions.get("return", [])
        report["return"] = back
    fast = _stage_report(result, "fast")
    if fast is not None:
        fast["junctions"] = junctions.get("fast", [])
        fast["junction_grading"] = grading.get("fast")
        report["fast_run"] = fast


def _navigator(
    report: dict[str, Any], result: RunResult, record: FirmwareRecord, grading: dict[str, Any]
) -> None:
    """The navigator's record: Section II's array, a hand rule's path, or the mapping's
    points, map (in the maze's frame), plan and its grading against the true maze."""
    maze = result.spec.maze
    builtin = result.spec.firmware.builtin
    nav_name, nav = record.navigator_name, record.navigator
    if nav_name:
        report["navigator"] = {"name": nav_name, "record": nav}
    if builtin and nav_name == "preference":
        report["preference"] = nav
    elif builtin and nav_name in ("left-hand", "right-hand"):
        report["hand_rule"] = nav
    elif nav_name == "mapping" and "point" in nav:
        report["explore"]["points"] = nav["point"]
        report["map"] = map_in_maze_frame(maze, nav)
        report["plan"] = _plan_report(nav.get("plan") or {})
        report["mapping"] = {k: v for k, v in nav.items() if k != "plan"}
        # An image track without a graph has no truth to grade a map against.
        report["truth"] = (
            grade_map(maze, nav, grading, GradingParams().map_tolerance_m)
            if maze.graph_known
            else None
        )


def build_report(result: RunResult) -> dict[str, Any]:
    """The report dictionary for one run (JSON-ready; deterministic but for wall time)."""
    spec = result.spec
    maze = spec.maze
    record = FirmwareRecord.from_report(result.firmware)
    junctions, grading = _graded_junctions(result, record)
    explore = _stage_report(result, "explore") or {
        "sim_time_s": round(result.sim_time_s, 6),
        "distance_cm": _cm(result.distance_m),
        "goal_reached": result.goal_reached,
        "stopped_in_end_zone": False,
    }
    explore.update(
        {
            "corrective_turns": result.firmware.get("corrective_turns"),
            "junctions": junctions.get("explore", []),
            "junction_grading": grading.get("explore"),
        }
    )
    mission = spec.firmware.mission_params() if spec.firmware.builtin else None
    report: dict[str, Any] = {
        "schema_version": SCHEMA_VERSION,
        "generator": (
            f"linefollow-sim {__version__} ({result.tick_core} tick core, "
            f"{controller_build()} controller)"
        ),
        "maze": maze.name,
        "maze_file": maze.source,
        "seed": spec.seed,
        "algorithm": result.firmware_name,
        "firmware_transport": result.transport,
        "follower": mission.follower if mission is not None else None,
        "status": result.status,
        "reason": result.reason,
        "goal_reached": result.goal_reached,
        "sim_time_s": round(result.sim_time_s, 6),
        "wall_time_s": round(result.wall_time_s, 3),
        "steps": result.steps,
        "explore": explore,
    }
    _stages(report, result, junctions, grading)
    _navigator(report, result, record, grading)
    cal = mission.distance if mission is not None else DistanceCalibration()
    truths = segment_truth(maze, record.segments, grading)
    report["segments"] = segment_report(record, truths, cal)
    report["firmware"] = result.firmware
    if record.problems:
        report["firmware_record_problems"] = record.problems
    if result.error:
        report["firmware_error"] = result.error
    if result.firmware_output is not None and result.firmware_output[0]:
        total, tail = result.firmware_output
        report["firmware_output"] = {"bytes": total, "tail": tail}
    # The judges' sections, present where the floor has them.
    for key, section in (
        ("race", result.race),
        ("off_line", result.off_line),
        ("stop_box", result.stop_box),
    ):
        if section is not None:
            report[key] = section
    report["end"] = end_report(result)
    report["score"] = score_report(report)
    report["robot_truth"] = result.truth
    report["motors"] = motors_report(result)
    report["spec"] = spec.to_dict()
    return report


# The micromouse rule that many line-maze contests also use: the fast run's time plus a
# thirtieth of the exploration's ("search") time. Others count the fast run alone.
SEARCH_TIME_WEIGHT = 1 / 30


def score_report(report: dict[str, Any]) -> dict[str, Any] | None:
    """The competition's numbers: the fast-run time, and with a thirtieth of the explore
    time added (the micromouse rule); None unless the fast run reached the goal (ok)."""
    fast = report.get("fast_run")
    if report["status"] != "ok" or not fast or not fast.get("goal_reached"):
        return None
    explore_s = report["explore"]["sim_time_s"]
    return {
        "fast_run_s": fast["sim_time_s"],
        "with_search_s": round(fast["sim_time_s"] + explore_s * SEARCH_TIME_WEIGHT, 3),
        "search_weight": round(SEARCH_TIME_WEIGHT, 6),
        "rule": "fast_run_s: the fast run's time; with_search_s: plus explore time / 30",
    }


def end_report(result: RunResult) -> dict[str, Any]:
    """Where and why the run ended: the true pose, the stage, the maze edge nearest (the
    segment the robot was on), and the verdict."""
    x, y, heading = result.end_pose
    near = result.spec.maze.nearest_edge(x, y)
    return {
        "t_s": round(result.sim_time_s, 6),
        "stage": result.end_stage,
        "x_cm": _cm(x),
        "y_cm": _cm(y),
        "heading_deg": round(math.degrees(heading), 2),
        "edge": [near[0], near[1]] if near else None,
        "off_line_cm": _cm(near[2]) if near else None,
        "status": result.status,
        "reason": result.reason,
    }


def write_json(path: Path, data: dict[str, Any]) -> None:
    """Write strict JSON atomically (a reader sees the old file or the whole new one).

    NaN and infinities are not JSON: a report holding one is a bug, and raises here.
    """
    text = json.dumps(data, indent=2, allow_nan=False) + "\n"
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=path.name + ".", suffix=".tmp")
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
