"""Fuzzing the input files: maze, robot and controller files with hypothesis.

Whatever the files hold, ``run`` ends either with exit 2, a message that names the bad file
and no traceback, or with a run (exit 0 or 1) whose report is strict JSON.
"""

from __future__ import annotations

import json
import math

import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from linefollow_sim.cli import main
from linefollow_sim.controller.mission import MissionParams
from linefollow_sim.robot.params import RobotParams
from linefollow_sim.toml_params import fields_of
from tests.conftest import MAZES

NUMBERS = st.one_of(
    st.integers(-(10**6), 10**6),
    st.integers(10**30, 10**400),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0, 0.0, -1, 1e-12, 1e12, 0.5, 2]),
)
VALUES = st.one_of(
    NUMBERS,
    st.booleans(),
    st.text(max_size=6),
    st.lists(NUMBERS, max_size=3),
)


def _toml_value(v: object) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, int):
        return str(v)
    if isinstance(v, str):
        return json.dumps(v)
    return "[" + ", ".join(_toml_value(x) for x in v) + "]"  # type: ignore[union-attr]


def _keys(cls: type, prefix: str = "") -> list[tuple[str, str, object]]:
    """(table, key, default) of every leaf of a parameter class."""
    out = []
    for info in fields_of(cls):
        if info.kind == "table":
            out += _keys(info.nested, f"{prefix}{info.name}.")  # type: ignore[arg-type]
        else:
            out.append((prefix.rstrip("."), info.name, info.default))
    return out


def _near(default: object):
    """Values a user might plausibly write: the default scaled, or its neighbours."""
    if default is None:  # an optional figure ([actual]): a length of the robot's order
        return st.floats(-0.01, 0.2)
    if isinstance(default, bool):
        return st.booleans()
    if isinstance(default, int):
        return st.integers(max(0, default // 2), default * 2 + 1)
    if isinstance(default, float):
        return st.floats(0.3, 3.0).map(lambda f: default * f if default else f - 0.3)
    return st.just(default)


ROBOT_KEYS = _keys(RobotParams)
CONTROLLER_KEYS = _keys(MissionParams)


def _params_file(draw, keys) -> str:
    extra = [("wheel", "diameter_m", 0.032), ("", "turbo", 1)]
    picks = draw(st.lists(st.sampled_from(keys + extra), max_size=4))
    tables: dict[str, list[str]] = {}
    for table, key, default in picks:
        value = draw(st.one_of(_near(default), VALUES) if draw(st.booleans()) else _near(default))
        tables.setdefault(table, []).append(f"{key} = {_toml_value(value)}")
    lines = tables.pop("", [])
    for table, items in tables.items():
        lines.append(f"[{table}]")
        lines += items
    return "\n".join(dict.fromkeys(lines)) + "\n"


BASE_MAZE = (MAZES / "paper_fig1.toml").read_text()


@st.composite
def maze_text(draw) -> str:
    text = BASE_MAZE
    for _ in range(draw(st.sampled_from([0, 0, 0, 1, 2, 3]))):
        kind = draw(st.sampled_from(["option", "point", "drop", "raw"]))
        if kind == "option":
            key = draw(
                st.sampled_from(
                    [
                        "scale",
                        "line_width",
                        "end_zone_size",
                        "floor_reflectance",
                        "tape_reflectance",
                        "colour",
                    ]
                )
            )
            text = f"{key} = {_toml_value(draw(VALUES))}\n" + text
        elif kind == "point":
            name = draw(st.sampled_from(["S", "A", "B", "C", "F", "Q"]))
            text = text.replace("[points]", f"[points]\n{name}_ = {_toml_value(draw(VALUES))}")
            text = text.replace(f"{name}_ =", f"{name} =")
        elif kind == "drop":
            lines = text.splitlines()
            del lines[draw(st.integers(0, len(lines) - 1))]
            text = "\n".join(lines)
        else:
            text += draw(st.text(max_size=12))
    return text


@st.composite
def input_files(draw) -> tuple[str, str, str]:
    return draw(maze_text()), _params_file(draw, ROBOT_KEYS), _params_file(draw, CONTROLLER_KEYS)


def _strict(text: str) -> dict:
    def refuse(name: str) -> None:
        raise ValueError(f"not JSON: {name}")

    return json.loads(text, parse_constant=refuse)


@pytest.mark.slow
@settings(
    max_examples=300, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(files=input_files())
def test_any_input_files_give_exit_2_naming_the_file_or_a_strict_json_report(
    tmp_path_factory, files
):
    tmp = tmp_path_factory.mktemp("fuzz")
    paths = []
    for name, text in zip(("maze.toml", "robot.toml", "controller.toml"), files):
        path = tmp / name
        path.write_text(text, encoding="utf-8", errors="surrogatepass")
        paths.append(path)
    out = tmp / "out"
    args = ["run", str(paths[0]), "--robot", str(paths[1]), "--controller", str(paths[2])]
    args += ["--out", str(out), "--no-png", "--max-time", "3"]
    import contextlib
    import io

    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        code = main(args)
    message = err.getvalue()
    assert "Traceback" not in message
    event(f"exit {code}")
    if code == 2:
        assert any(str(p) in message for p in paths), message
    else:
        assert code in (0, 1)
        report = _strict((out / "report.json").read_text())
        assert report["status"]
