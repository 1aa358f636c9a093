"""Start-up: a run imports only what it needs, and the script's fast exit keeps its outputs.

Each check runs in a fresh interpreter (``sys.modules`` of this one holds whatever other
tests imported)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
HEAVY = ("cv2", "networkx", "matplotlib", "linefollow_sim.track.generate")

# Runs the CLI's main in this child, then names which of argv[1]'s modules were imported.
_CHILD = r"""
import json, sys
from linefollow_sim.cli import main
watch = sys.argv[1].split(",")
code = main(sys.argv[2:]) if len(sys.argv) > 2 else 0
print("IMPORTED " + json.dumps([m for m in watch if m in sys.modules]))
"""


def _imported(*argv: str) -> list[str]:
    proc = subprocess.run(
        [sys.executable, "-c", _CHILD, ",".join(HEAVY), *argv],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=300,
    )
    line = [ln for ln in proc.stdout.splitlines() if ln.startswith("IMPORTED ")]
    assert line, proc.stdout + proc.stderr
    return json.loads(line[-1][len("IMPORTED ") :])


def test_the_cli_imports_no_drawing_or_graph_library() -> None:
    assert _imported() == []


def test_a_run_that_grades_no_map_imports_neither_networkx_nor_matplotlib(tmp_path: Path) -> None:
    got = _imported("run", "mazes/corners.toml", "--algorithm", "left-hand", "--out", str(tmp_path))
    # cv2 blurs the floor the sensors see (and draws run.png): the one heavy import left.
    assert got == ["cv2"]
    assert (tmp_path / "run.png").is_file()


def test_a_mapping_run_imports_networkx_for_its_grading_only(tmp_path: Path) -> None:
    got = _imported("run", "mazes/corners.toml", "--no-png", "--out", str(tmp_path))
    assert got == ["cv2", "networkx"]  # networkx: the report's Dijkstra cross-check
    report = json.loads((tmp_path / "report.json").read_text())
    assert report["truth"]["networkx_shortest_cm"] is not None


def test_the_script_exits_fast_with_its_status_and_flushed_outputs(tmp_path: Path) -> None:
    # A run cut short ends with status timeout: exit 1, through os._exit.
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "linefollow_sim",
            "run",
            "mazes/corners.toml",
            "--max-time",
            "0.5",
            "--no-png",
            "--out",
            str(tmp_path),
        ],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=300,
    )
    assert proc.returncode == 1, proc.stderr
    assert proc.stdout.startswith("corners: timeout") and proc.stdout.endswith("\n")
    assert json.loads((tmp_path / "report.json").read_text())["status"] == "timeout"


def test_the_script_keeps_a_bad_inputs_status(tmp_path: Path) -> None:
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "linefollow_sim",
            "run",
            str(tmp_path / "none.toml"),
            "--out",
            str(tmp_path),
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert proc.returncode == 2
    assert "none.toml" in proc.stderr
