"""The built-in firmware's reports on a few mazes, to prove a refactor changes nothing.

    python scripts/builtin_reports.py --write before.json      # before the change
    python scripts/builtin_reports.py --check before.json      # after: exit 1 on a difference

Runs ``simulate(RunSpec(load_maze(maze), seed=seed))`` (the default built-in firmware,
mapping with PID, records on), a Section II bang-bang run and two follow-mode runs on
contest floors, builds each report and drops
what is not the run's own (``wall_time_s``, ``spec``, ``generator``). ``--check`` compares
the rest with the saved reports, key for key, floats with ``==`` (bit-identical on the
same CPython), and names the first keys that differ.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
MAZES = ("paper_fig2", "tree_deep", "comb_12cm", "circuit")
SEED = 1
DROPPED = ("wall_time_s", "spec", "generator")


def runs() -> list[tuple[str, Any]]:
    """(name, spec) of every run compared."""
    from linefollow_sim.controller.mission import MissionParams
    from linefollow_sim.spec import FirmwareSpec, RunSpec
    from linefollow_sim.track import load_maze

    out: list[tuple[str, Any]] = []
    for name in MAZES:
        out.append((name, RunSpec(load_maze(ROOT / "mazes" / f"{name}.toml"), seed=SEED)))
    # The bang-bang follower and the preference navigator (Section II) reach other code.
    params = MissionParams(algorithm="preference", follower="bangbang")
    maze = load_maze(ROOT / "mazes" / "tree_deep.toml")
    out.append(("tree_deep/bangbang", RunSpec(maze, seed=2, firmware=FirmwareSpec(params=params))))
    # The follow mode: a crossing, a stop box backed into; a stub and gaps (bang-bang).
    for name, follower in (("contest_cross", "pid"), ("contest_19mm", "bangbang")):
        params = MissionParams(algorithm="follow", follower=follower)
        maze = load_maze(ROOT / "mazes" / "contest" / f"{name}.toml")
        spec = RunSpec(maze, seed=SEED, firmware=FirmwareSpec(params=params))
        out.append((f"{name}/{follower}", spec))
    return out


def report_of(spec: Any) -> dict[str, Any]:
    """The run's report without what differs between identical runs."""
    from linefollow_sim.evaluation.report import build_report
    from linefollow_sim.sim.loop import simulate

    report = build_report(simulate(spec))
    for key in DROPPED:
        report.pop(key, None)
    # Through JSON, as a report is written: tuples and lists compare alike.
    return dict(json.loads(json.dumps(report)))


def differences(a: Any, b: Any, where: str = "") -> list[str]:
    """Paths at which ``a`` and ``b`` differ (floats compared with ==)."""
    if isinstance(a, dict) and isinstance(b, dict):
        out: list[str] = []
        for k in sorted(set(a) | set(b)):
            if k not in a or k not in b:
                out.append(f"{where}/{k}: only in {'after' if k in b else 'before'}")
            else:
                out += differences(a[k], b[k], f"{where}/{k}")
        return out
    if isinstance(a, list) and isinstance(b, list) and len(a) == len(b):
        out = []
        for i, (x, y) in enumerate(zip(a, b)):
            out += differences(x, y, f"{where}[{i}]")
        return out
    return [] if a == b and type(a) is type(b) else [f"{where}: {a!r} != {b!r}"]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    group = ap.add_mutually_exclusive_group(required=True)
    group.add_argument("--write", type=Path, help="save the reports here")
    group.add_argument("--check", type=Path, help="compare with the reports saved here")
    args = ap.parse_args()
    reports = {}
    for name, spec in runs():
        reports[name] = report_of(spec)
        print(f"{name}: {reports[name]['status']}, {reports[name]['steps']} steps", flush=True)
    if args.write:
        args.write.write_text(json.dumps(reports, indent=1, sort_keys=True))
        return 0
    saved = json.loads(args.check.read_text())
    bad = differences(saved, reports)
    for line in bad[:20]:
        print("DIFFERS", line)
    print("identical" if not bad else f"{len(bad)} differences")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
