"""The run report: a versioned JSON document, written atomically.

Schema (``schema_version`` 1; fields are only ever added within a version):

- ``schema_version``, ``generator`` (package and version)
- ``maze`` (name), ``maze_file``, ``seed``, ``algorithm`` (the navigator), ``follower``
- ``status``: ``ok`` | ``lost`` | ``timeout`` | ``wrong_stop``; ``reason`` (empty when ok)
- ``goal_reached``: the simulator's verdict (true axle midpoint inside the end zone)
- ``sim_time_s``, ``wall_time_s`` (the only field that differs between identical runs),
  ``steps`` (physics steps)
- ``explore``: ``sim_time_s``, ``distance_cm`` (true path length of the axle midpoint),
  ``corrective_turns`` {right, left} (the bang-bang follower's N_R, N_L),
  ``junctions``: what the controller recognised, in order: ``t_s``, ``x_cm``, ``y_cm``
  (its own dead-reckoning, start at (0, 0) heading north), ``kind``, ``ways``, ``choice``
- ``controller``: the controller's final status, reason and phase, and its navigator's record
- ``segments``: every measured segment (stage, true ends ``from``/``to``, ``true_cm``,
  corrective rotations, and ``estimates_cm`` by each Section V estimator)
- ``params``: every robot, controller and simulation parameter of the run
"""

from __future__ import annotations

import dataclasses
import json
import os
import tempfile
from pathlib import Path
from typing import Any

from linefollow_sim import __version__
from linefollow_sim.controller.distance import ESTIMATORS, estimate_m
from linefollow_sim.controller.mission import MissionParams
from linefollow_sim.controller.segments import Segment
from linefollow_sim.evaluation.grading import GradingParams, grade_junctions, segment_truth
from linefollow_sim.evaluation.map_grading import grade_map, map_in_maze_frame
from linefollow_sim.maze.model import Maze
from linefollow_sim.robot.params import RobotParams
from linefollow_sim.sim.loop import RunResult, SimParams

SCHEMA_VERSION = 1


def _cm(v: float) -> float:
    return round(v * 100.0, 4)


def segment_report(result: RunResult, maze: Maze, grading: dict, mission: MissionParams) -> list:
    """Every measured segment: true ends and length, and each estimator's length (cm)."""
    out = []
    truths = segment_truth(maze, result, grading)
    for seg_d, truth in zip(result.controller["segments"], truths):  # type: ignore[arg-type]
        seg = Segment.from_dict(seg_d)
        out.append(
            {
                "stage": truth["stage"],
                "from": truth["from"],
                "to": truth["to"],
                "true_cm": _cm(truth["true_m"]) if truth["true_m"] is not None else None,
                "n_right": seg.n_right,
                "n_left": seg.n_left,
                "estimates_cm": {e: _cm(estimate_m(seg, e, mission.distance)) for e in ESTIMATORS},
            }
        )
    return out


def _stage_report(result: RunResult, name: str) -> dict[str, Any] | None:
    st = result.stage(name)
    if st is None:
        return None
    return {
        "sim_time_s": round(st.sim_time_s, 6),
        "distance_cm": _cm(st.distance_m),
        "goal_reached": st.goal_reached,
    }


def build_report(
    result: RunResult,
    maze: Maze,
    seed: int,
    robot: RobotParams,
    mission: MissionParams,
    sim: SimParams,
) -> dict[str, Any]:
    """The report dictionary for one run (JSON-ready; deterministic but for wall_time_s)."""
    ctrl = result.controller
    grading = grade_junctions(
        maze, result, GradingParams.for_robot(robot.ir.forward_offset_m, maze.line_width_m)
    )
    junctions: dict[str, list[dict[str, Any]]] = {"explore": [], "return": [], "fast": []}
    for j, truth in zip(ctrl["junctions"], grading["events"]):  # type: ignore[arg-type]
        junctions[j["stage"]].append(
            {
                "t_s": j["t_s"],
                "x_cm": _cm(j["x_m"]),
                "y_cm": _cm(j["y_m"]),
                "kind": j["kind"],
                "ways": j["ways"],
                "choice": j["choice"],
                "truth": truth,
            }
        )
    explore = _stage_report(result, "explore") or {
        "sim_time_s": round(result.sim_time_s, 6),
        "distance_cm": _cm(result.distance_m),
        "goal_reached": False,
    }
    explore.update(
        {
            "corrective_turns": ctrl["corrective_turns"],
            "junctions": junctions["explore"],
            "junction_grading": grading.get("explore"),
        }
    )
    report: dict[str, Any] = {
        "schema_version": SCHEMA_VERSION,
        "generator": f"linefollow-sim {__version__}",
        "maze": maze.name,
        "maze_file": maze.source,
        "seed": seed,
        "algorithm": ctrl["navigator_name"],
        "follower": mission.follower,
        "status": result.status,
        "reason": result.reason,
        "goal_reached": result.goal_reached,
        "sim_time_s": round(result.sim_time_s, 6),
        "wall_time_s": round(result.wall_time_s, 3),
        "steps": result.steps,
        "explore": explore,
    }
    back = _stage_report(result, "return")
    if back is not None:
        back["junctions"] = junctions["return"]
        report["return"] = back
    fast = _stage_report(result, "fast")
    if fast is not None:
        fast["junctions"] = junctions["fast"]
        fast["junction_grading"] = grading.get("fast")
        report["fast_run"] = fast
    nav = ctrl["navigator"]
    if ctrl["navigator_name"] == "preference":
        report["preference"] = nav
    elif ctrl["navigator_name"] == "mapping":
        report["explore"]["points"] = nav["point"]
        report["map"] = map_in_maze_frame(maze, nav)
        plan = nav.get("plan") or {}
        report["plan"] = {
            "objective": plan.get("objective"),
            "path": plan.get("path", []),
            "length_cm": _cm(plan["length_m"]) if "length_m" in plan else None,
            "expected_time_s": plan.get("expected_time_s"),
            "dijkstra_length_cm": _cm(plan["dijkstra_length_m"])
            if "dijkstra_length_m" in plan
            else None,
            "astar_length_cm": _cm(plan["astar_length_m"]) if "astar_length_m" in plan else None,
            "time_model": plan.get("time_model"),
        }
        report["mapping"] = {k: v for k, v in nav.items() if k != "plan"}
        report["truth"] = grade_map(maze, nav, grading)
    else:
        report["hand_rule"] = nav
    report["segments"] = segment_report(result, maze, grading, mission)
    report["controller"] = {
        "status": ctrl["status"],
        "reason": ctrl["reason"],
        "phase": ctrl["phase"],
    }
    report["params"] = {
        "robot": dataclasses.asdict(robot),
        "controller": dataclasses.asdict(mission),
        "sim": dataclasses.asdict(sim),
    }
    return report


def write_json(path: Path, data: dict[str, Any]) -> None:
    """Write JSON atomically: a reader sees the old file or the whole new one."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=path.name + ".", suffix=".tmp")
    try:
        with os.fdopen(fd, "w") as f:
            json.dump(data, f, indent=2, sort_keys=False)
            f.write("\n")
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
