"""Start-up: a run imports only what it needs, and the script's fast exit keeps its outputs.

Each check runs in a fresh interpreter (``sys.modules`` of this one holds whatever other
tests imported)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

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


# The script's process set-up, with the command line stubbed: what it sees on entry.
_SETUP_CHILD = r"""
import gc, os, sys, types
stub = types.ModuleType("linefollow_sim.cli")
stub.entry = lambda: print("SEEN", os.environ.get("OPENBLAS_NUM_THREADS"), "numpy" in sys.modules)
sys.modules["linefollow_sim.cli"] = stub
from linefollow_sim.__main__ import main
main()
"""


@pytest.mark.parametrize(("given", "seen"), [(None, "1"), ("2", "2")])
def test_the_script_keeps_numpy_to_one_blas_thread_unless_told(given, seen) -> None:
    env = {k: v for k, v in os.environ.items() if k != "OPENBLAS_NUM_THREADS"}
    if given is not None:
        env["OPENBLAS_NUM_THREADS"] = given
    proc = subprocess.run(
        [sys.executable, "-c", _SETUP_CHILD], capture_output=True, text=True, env=env, timeout=60
    )
    # Set before numpy's first import (OpenBLAS reads it once, as it loads).
    assert proc.stdout.split() == ["SEEN", seen, "False"], proc.stderr


def test_a_command_runs_with_the_imports_frozen_out_of_the_collectors_sight() -> None:
    child = (
        "import gc, sys\nfrom linefollow_sim import cli\n"
        "cli._dispatch = lambda args: print('GC', gc.get_freeze_count() > 10000, "
        "gc.get_threshold()[0]) or 0\nsys.argv = ['linefollow-sim', 'check', 'x.toml']\n"
        "cli.entry()\n"
    )
    proc = subprocess.run([sys.executable, "-c", child], capture_output=True, text=True, timeout=60)
    assert proc.stdout.split() == ["GC", "True", "10000"], proc.stderr
