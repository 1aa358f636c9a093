"""Why generated angled mazes fail to map: each failed run's first wrong step, and the
angled junction readings that miscount their ways (docs/mapping.md).

    python scripts/angled_failures.py [--mazes 10] [--angles 0.5] [--workers 2]

Maps ``--mazes`` generated 5x5 mazes (``curves_mapping.py``'s: loops 0.25, no curves,
``--angles`` share) with the three followers through ``batch`` and walks each run's
explore segments (which name the true points driven between) beside the firmware's
junction readings and the map's Point array. Per run that does not end ``ok`` with a
correct map it prints the first wrong step: a point's ways miscounted at its first visit
(a corner's overlap read as a way on, which the map drops when it meets the dead end,
is not counted), a known point not recognised (a new copy of it), two points taken for
one, or, none of these, the grading's problems (positions off). Then per kind of angled
point (its ways relative to straight on, degrees, left positive) how many of its
readings miscount the ways.
"""

from __future__ import annotations

import argparse
import json
import math
import tempfile
from collections import Counter
from pathlib import Path
from typing import Any

from linefollow_sim import batch
from linefollow_sim.evaluation.map_grading import bends
from linefollow_sim.track import load_maze
from linefollow_sim.track.generate import generate_mapping, write_maze_toml
from linefollow_sim.track.model import Maze


def _relative(maze: Maze, point: str, prev: str) -> list[int]:
    """``point``'s ways but the one arrived by, degrees off straight on, left positive."""
    back = maze.way_angle(point, prev)
    return sorted(
        round(math.degrees(a - back) % 360 - 180) for a, n in maze.ways_at(point) if n != prev
    )


def _came_by(maze: Maze, point: str, prev: str, bent: set[str]) -> str | None:
    """The neighbour of ``point`` a segment from ``prev`` arrived by: ``prev`` itself, or
    the last of a chain of bends rounded on the way (map_grading.bends), else None."""
    if prev in maze.neighbours(point):
        return prev
    for b in maze.neighbours(point):
        last, here = point, b
        for _ in range(len(bent)):  # (a ring of bends ends the walk)
            if here not in bent:
                break
            nxt = [n for n in maze.neighbours(here) if n != last]
            if not nxt:
                break
            last, here = here, nxt[0]
            if here == prev:
                return b
    return None


def first_wrong(maze: Maze, report: dict[str, Any]) -> tuple[str, str]:
    """(cause, detail) of a failed run's first wrong step."""
    rec = report["mapping"]
    segs = [s for s in report["segments"] if s["stage"] == "explore"]
    reads = [j for j in report["firmware"]["junctions"] if j["stage"] == "explore"]
    t2m, m2t = {"S": 0}, {0: "S"}
    bent = set(bends(maze))
    for i, (seg, read) in enumerate(zip(segs, reads)):
        if i + 1 >= len(rec["point"]):
            break
        t, prev, m = seg["to"], seg["from"], rec["point"][i + 1]
        if t is None:
            if m == rec["point"][i]:
                continue  # a corner's overhang: the point named again
            return "ended off any point", f"after {prev}, read {read['ways']}"
        came = _came_by(maze, t, prev, bent)
        ways = _relative(maze, t, came) if came is not None else []
        shown = ways if came is not None else "(arrived off an edge)"
        detail = f"{t} {shown} read {read['ways']}"
        if t in t2m and t2m[t] != m:
            return "known point not recognised", detail
        if m in m2t and m2t[m] != t:
            return "two points taken for one", f"{t} as {m2t[m]}"
        if t not in t2m:
            t2m[t], m2t[m] = m, t
            overhang = "straight" in read["ways"] and len(read["ways"]) == len(ways) + 1
            if t != maze.goal and len(read["ways"]) != len(ways) and not overhang:
                return "ways miscounted at the first visit", detail
    problems = "; ".join(report["truth"]["problems"])
    return "no wrong step found: " + ("positions off" if "farther" in problems else "other"), (
        problems[:90]
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mazes", type=int, default=10)
    ap.add_argument("--angles", type=float, default=0.5)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--batch", type=Path, help="tabulate this batch's output (kept reports)")
    args = ap.parse_args()
    if args.batch is not None:
        rows = [json.loads(p.read_text()) for p in sorted((args.batch / "runs").glob("*.json"))]
        tabulate(rows, args.batch)
        return
    with tempfile.TemporaryDirectory() as tmp:
        paths = []
        for k in range(args.mazes):
            path = Path(tmp) / f"g{k:02d}.toml"
            write_maze_toml(path, generate_mapping(5, 5, 0.25, k, curves=0.0, angles=args.angles))
            paths.append(path)
        sets = batch.parse_sets(["controller.follower=pid,bangbang,paper"])
        out = Path(tmp) / "out"
        rows = batch.run_batch(
            batch.make_jobs(paths, 1, sets), out, workers=args.workers, progress=False,
            keep_reports=True,
        )  # fmt: skip
        tabulate(rows, out)


def tabulate(rows: list[dict[str, Any]], out: Path) -> None:
    """Print the tables of a batch's rows, their reports in OUT/reports."""
    causes: Counter[str] = Counter()
    kinds: Counter[tuple[int, ...]] = Counter()
    wrong: Counter[tuple[int, ...]] = Counter()
    lines = []
    for row in sorted(rows, key=lambda r: (r["maze"], r["params"]["controller.follower"])):
        maze = load_maze(Path(row["maze"]))
        report = json.loads((out / "reports" / f"{row['job']}.json").read_text())
        segs = [s for s in report["segments"] if s["stage"] == "explore"]
        reads = [j for j in report["firmware"]["junctions"] if j["stage"] == "explore"]
        for seg, read in zip(segs, reads):
            t, prev = seg["to"], seg["from"]
            if t is None or prev not in maze.neighbours(t) or t == maze.goal:
                continue
            if maze.is_square(t):
                continue
            key = tuple(_relative(maze, t, prev))
            kinds[key] += 1
            wrong[key] += len(read["ways"]) != len(key)
        if row["status"] == "ok" and row["map_correct"]:
            continue
        cause, detail = first_wrong(maze, report)
        causes[cause] += 1
        name = f"{Path(row['maze']).stem} {row['params']['controller.follower']}"
        lines.append(f"{name:<13} {row['status']:<15} {cause:<36} {detail}")
    print(f"{len(rows) - sum(causes.values())} of {len(rows)} runs ok with a correct map")
    print(f"{'run':<13} {'status':<15} {'first wrong step':<36} detail")
    print("\n".join(lines))
    print("cause                                 runs")
    for cause, n in causes.most_common():
        print(f"{cause:<36} {n:>5}")
    print("ways read at angled points (deg, left +)  miscounted")
    for key, n in sorted(kinds.items(), key=lambda kv: -wrong[kv[0]])[:12]:
        print(f"{str(list(key)):<40} {f'{wrong[key]} of {n}':>11}")
    total = sum(kinds.values())
    print(f"{'all angled readings':<40} {f'{sum(wrong.values())} of {total}':>11}")


if __name__ == "__main__":
    main()
