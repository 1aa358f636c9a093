"""The race benchmark: each circuit's best lap at fixed duties, the profiled lap, the limit.

    python scripts/race_table.py                 # seed 0, the five circuits
    python scripts/race_table.py --seeds 4       # the worst of seeds 0-3 in each cell
    python scripts/race_table.py --seeds 8 --workers 2   # the same runs in 2 processes

Runs ``--algorithm race`` on the bundled circuit and those of ``mazes/circuits/`` (the
robot and settings at their defaults, three laps as each track file says): once with
``race_mode = "fixed"`` at each ``race_duty`` of ``DUTIES``, once at the defaults (the
learnt speed profile). Prints a Markdown table: the best lap at each fixed duty ("lost"
where a run does not finish), the profile's best lap (its laps after the learning lap),
the physical limit (``report.race.limit``) and the profiled lap's ratio to it. With
several seeds, each cell is the slowest seed's best lap (the worst ratio), and "lost"
if any seed is lost.
"""

from __future__ import annotations

import argparse
from concurrent.futures import Executor, ProcessPoolExecutor
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
CIRCUITS = (
    "circuit.toml",
    "circuits/circuit_white.toml",
    "circuits/tight.toml",
    "circuits/sbends.toml",
    "circuits/figure8.toml",
)
DUTIES = (0.6, 0.8, 0.9, 1.0)


def race(track: Path, seed: int, **params: Any) -> dict[str, Any]:
    """The report's race section of one run (None laps when it did not finish)."""
    from linefollow_sim.controller.mission import MissionParams
    from linefollow_sim.evaluation.report import build_report
    from linefollow_sim.sim.loop import simulate
    from linefollow_sim.spec import FirmwareSpec, RunSpec
    from linefollow_sim.track import load_maze

    firmware = FirmwareSpec(params=MissionParams(algorithm="race", **params))
    report = build_report(simulate(RunSpec(load_maze(track), seed=seed, firmware=firmware)))
    out = dict(report["race"])
    out["status"] = report["status"]
    out["mode"] = report["firmware"].get("race", {}).get("mode")
    return out


def best_lap(runs: list[dict[str, Any]]) -> float | None:
    """The slowest seed's best lap (s), None if any seed did not finish."""
    laps = [r["best_lap_s"] if r["status"] == "ok" else None for r in runs]
    return None if any(t is None for t in laps) else max(laps)  # type: ignore[type-var]


def _race(job: tuple[Path, int, dict[str, Any]]) -> dict[str, Any]:
    track, seed, params = job
    return race(track, seed, **params)


def row(track: Path, seeds: int, pool: Executor | None = None) -> str:
    modes: list[dict[str, Any]] = [dict(race_mode="fixed", race_duty=d) for d in DUTIES] + [{}]
    jobs = [(track, s, p) for p in modes for s in range(seeds)]
    done = list(pool.map(_race, jobs)) if pool is not None else [_race(j) for j in jobs]
    cells = []
    for k in range(len(DUTIES)):
        lap = best_lap(done[k * seeds : (k + 1) * seeds])
        cells.append("lost" if lap is None else f"{lap:.2f}")
    runs = done[len(DUTIES) * seeds :]
    lap = best_lap(runs)
    limit = runs[0]["limit"]["limit_lap_s"] if runs[0]["limit"] else None
    ratio = "" if lap is None or limit is None else f"{lap / limit:.3f}"
    try:
        name = track.relative_to(ROOT / "mazes").as_posix()
    except ValueError:  # a track from elsewhere
        name = track.name
    profiled = "lost" if lap is None else f"**{lap:.2f}**"
    limit_s = "" if limit is None else f"{limit:.2f}"
    return f"| `{name}` | " + " | ".join(cells) + f" | {profiled} | {limit_s} | {ratio} |"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=1, help="seeds 0..N-1 (default: 1)")
    ap.add_argument("--workers", type=int, default=1, help="processes (default: 1)")
    ap.add_argument("tracks", nargs="*", type=Path, help="track files (default: the five)")
    args = ap.parse_args()
    if not 1 <= args.seeds <= 100:
        raise SystemExit("--seeds: 1 to 100")
    if not 1 <= args.workers <= 64:
        raise SystemExit("--workers: 1 to 64")
    tracks = [t.resolve() for t in args.tracks] or [ROOT / "mazes" / c for c in CIRCUITS]
    head = " | ".join(f"duty {d:g}" for d in DUTIES)
    print(f"| circuit | {head} | profile | limit | profile / limit |")
    print("|---|" + "---:|" * (len(DUTIES) + 3))
    pool = ProcessPoolExecutor(args.workers) if args.workers > 1 else None
    try:
        for track in tracks:
            print(row(track, args.seeds, pool), flush=True)
    finally:
        if pool is not None:
            pool.shutdown()


if __name__ == "__main__":
    main()
