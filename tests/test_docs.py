"""The docs: the site builds strictly (no broken link or anchor, no page left out of the
nav), the README is a front page whose links and commands hold, and what the firmware
contract page states about the geometry is what the code has."""

from __future__ import annotations

import glob
import importlib.util
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

from linefollow_sim.controller.contract import RobotGeometry

ROOT = Path(__file__).resolve().parent.parent
DOCS = ROOT / "docs"
README = ROOT / "README.md"


def test_the_site_builds_strictly_with_no_warning(tmp_path):
    # mkdocs comes with the test extras: missing, this fails (it is never skipped).
    out = subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(tmp_path / "s")],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=300,
    )
    log = out.stdout + out.stderr
    assert out.returncode == 0, log
    assert "WARNING" not in log, log
    for page in DOCS.glob("*.md"):
        assert (tmp_path / "s" / page.with_suffix(".html").name).exists(), page.name
    assert (tmp_path / "s" / "figures" / "robot_top_view.png").exists()


def test_every_page_is_in_the_nav():
    nav = (ROOT / "mkdocs.yml").read_text()
    listed = set(re.findall(r":\s*([\w-]+\.md)\s*$", nav, re.M))
    assert listed == {p.name for p in DOCS.glob("*.md")}


def test_the_readme_is_a_front_page_whose_links_hold():
    text = README.read_text()
    assert len(text.splitlines()) < 200
    links = re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", text)
    local = [link for link in links if not re.match(r"[a-z]+://", link)]
    assert len(local) > 15
    for link in local:
        assert (ROOT / link).exists(), link
    for page in DOCS.glob("*.md"):  # every page can be reached from the front page
        assert f"docs/{page.name}" in text, page.name


def test_the_readme_commands_are_the_ci_script_s():
    # CI installs and tests as the README says (its --quiet aside).
    ci = [line.replace(" --quiet", "") for line in (ROOT / ".ci" / "run").read_text().splitlines()]
    text = README.read_text()
    for command in ("pip install -e '.[test]'", "ruff check .", "mypy", "python -m pytest"):
        assert command in ci, command
        assert command in text, command


def test_the_python_api_page_runs(monkeypatch, capsys):
    monkeypatch.chdir(ROOT)
    blocks = re.findall(r"```python\n(.*?)```", (DOCS / "python-api.md").read_text(), re.S)
    assert len(blocks) == 2
    for block in blocks:
        exec(compile(block, "docs/python-api.md", "exec"), {})
    out = capsys.readouterr().out.split("\n")
    assert out[0].startswith("ok ")  # the first example's run succeeds
    assert out[1].startswith("[") and out[1].count(",") == 2  # three lap times


def test_the_contract_page_states_the_geometry_the_code_has():
    page = (DOCS / "firmware.md").read_text()
    g = RobotGeometry()
    rows = re.findall(r"^\| `(\w+)` \|([^|]*)\|\s*([\d.]+)\s*\|", page, re.M)
    numbers = {p.name for p in RobotGeometry.FIELDS if p.kind() not in ("floats", "str")}
    assert {name for name, _, _ in rows} == numbers
    for p in RobotGeometry.FIELDS:  # the per-sensor layout: empty by default
        if p.kind() == "floats":
            assert f"| `{p.name}` | {p.unit} | () |" in page
        if p.kind() == "str":  # a choice (the sensors' kind): its default, as a word
            assert f"| `{p.name}` | {p.unit} | {p.default} |" in page
    for name, unit, default in rows:
        assert float(default) == pytest.approx(getattr(g, name)), name
        assert unit.strip() == next(p.unit for p in RobotGeometry.FIELDS if p.name == name)
    offsets_mm = ", ".join(f"{1000 * v:+.2f}" for v in g.lateral_offsets_m())
    assert f"({offsets_mm}) mm" in page
    assert "sensor 0 is the\n**leftmost**" in page.replace("Sensor 0", "sensor 0")


def test_the_robot_picture_numbers_the_sensors_from_the_left():
    spec = importlib.util.spec_from_file_location(
        "top_view", ROOT / "scripts" / "robot_top_view.py"
    )
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    g = RobotGeometry()
    fig = module.draw(g)
    (ax,) = fig.axes
    numbers = {t.get_text(): t.get_position() for t in ax.texts if t.get_text().isdigit()}
    assert set(numbers) == {str(i) for i in range(g.sensor_count)}
    xs = [numbers[str(i)][0] for i in range(g.sensor_count)]
    assert xs == sorted(xs) and xs[0] < 0  # 0 on the left, x growing to the robot's right
    assert xs[0] == pytest.approx(-1000 * g.lateral_offsets_m()[0])
    ys = {y for _, y in numbers.values()}
    assert len(ys) == 1 and 1000 * g.sensor_offset_m < ys.pop() < 1000 * g.sensor_offset_m + 10


def _shown_commands() -> list[tuple[str, list[str]]]:
    """Every concrete ``linefollow-sim ...`` line of the sh blocks of the README and the
    docs (usage lines with [optional] parts left out), as (page, argv)."""
    out = []
    for page in [README, *sorted(DOCS.glob("*.md"))]:
        for block in re.findall(r"```sh\n(.*?)```", page.read_text(), re.S):
            for line in block.replace("\\\n", " ").splitlines():
                line = line.split(" # ")[0].strip()
                for part in line.split(" && "):
                    part = part.strip()
                    if part.startswith("linefollow-sim ") and "[" not in part:
                        out.append((page.name, shlex.split(part)[1:]))
    return out


def test_every_command_shown_parses_and_names_files_that_exist():
    from linefollow_sim.cli import parser

    commands = _shown_commands()
    assert len(commands) >= 15
    for page, argv in commands:
        argv = [a for arg in argv for a in (sorted(glob.glob(str(ROOT / arg))) or [arg])]
        try:
            parser().parse_args(argv)
        except SystemExit:
            pytest.fail(f"{page}: linefollow-sim {' '.join(argv)} does not parse")
        for arg in argv:
            if re.match(r"(mazes|examples|firmware)/", arg):
                assert (ROOT / arg.split(":")[0]).exists(), (page, arg)


def test_the_single_runs_shown_run(tmp_path, monkeypatch, capsys):
    # The batch sweeps shown are only parsed (above): each is minutes of runs.
    from linefollow_sim.cli import main

    monkeypatch.chdir(tmp_path)
    shown = ("generate", "run", "check", "show", "params", "export", "import")
    runs = [(p, a) for p, a in _shown_commands() if a[0] in shown]
    assert len(runs) >= 10
    for page, argv in runs:
        argv = [a for arg in argv for a in (sorted(glob.glob(str(ROOT / arg))) or [arg])]
        argv = [
            str(ROOT / a) if (ROOT / a.split(":")[0]).exists() and "/" in a else a for a in argv
        ]
        assert main(argv) == 0, (page, argv)


@pytest.mark.parametrize("page", ["README.md", "docs/firmware.md"])
def test_the_firmware_shown_meets_the_contract(page):
    from linefollow_sim.controller.check import check_controller

    block = re.findall(r"```python\n(.*?)```", (ROOT / page).read_text(), re.S)[0]
    namespace: dict = {}
    exec(compile(block, page, "exec"), namespace)
    assert check_controller(namespace["MyFirmware"]) == []
