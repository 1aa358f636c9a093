"""A firmware's own output (its print, in its own process) reaches the user: the report
keeps its tail and `run` shows its last lines."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from linefollow_sim.cli import main

ROOT = Path(__file__).resolve().parents[1]
FIRMWARE = """
from linefollow_sim.controller import Command


class Talker:
    def __init__(self, geometry):
        self.done = False
        self.n = 0

    def step(self, frame):
        self.n += 1
        if self.n % 100 == 0:
            print("tick", self.n)
        self.done = self.n >= 600
        return Command(0.0, 0.0)
"""


@pytest.fixture()
def talker(tmp_path: Path) -> str:
    path = tmp_path / "talker.py"
    path.write_text(FIRMWARE)
    return f"{path}:Talker"


def _run(tmp_path: Path, talker: str, *extra: str) -> dict:
    out = tmp_path / "o"
    main(["run", str(ROOT / "mazes/corners.toml"), "--firmware", talker, "--no-png",
          "--out", str(out), *extra])  # fmt: skip
    return json.loads((out / "report.json").read_text())


def test_a_process_firmwares_print_is_in_the_report_and_shown(
    tmp_path: Path, talker: str, capsys: pytest.CaptureFixture
) -> None:
    report = _run(tmp_path, talker)
    output = report["firmware_output"]
    lines = [f"tick {k}" for k in range(100, 601, 100)]
    assert output == {"bytes": sum(len(v) + 1 for v in lines), "tail": "\n".join(lines)}
    err = capsys.readouterr().err
    assert "firmware output, " in err and "  tick 600" in err


def test_quiet_keeps_it_in_the_report_only(
    tmp_path: Path, talker: str, capsys: pytest.CaptureFixture
) -> None:
    report = _run(tmp_path, talker, "--quiet")
    assert report["firmware_output"]["tail"].endswith("tick 600")
    assert "tick 600" not in capsys.readouterr().err


def test_in_process_print_goes_straight_out_and_the_report_has_no_field(
    tmp_path: Path, talker: str, capsys: pytest.CaptureFixture
) -> None:
    report = _run(tmp_path, talker, "--in-process")
    assert "firmware_output" not in report
    assert "tick 600" in capsys.readouterr().out
