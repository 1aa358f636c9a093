"""The firmware's hot paths read their ring buffers in place: no list per junction.

On the robot (MicroPython, a 190 kB heap) a list of the 400 rows of the line's window,
made at each junction, fragmented the heap until no 2 kB block was left. These tests
hold the rewritten code to the list-based formulas it replaced, bit for bit, and make
sure it never iterates a ring buffer's rows (which builds a tuple per row).
"""

from __future__ import annotations

import importlib
import math
import random
import sys
from types import SimpleNamespace

import pytest

from linefollow_sim.controller.line_sensor import dark_runs, edge_run_middle, one_dark_run
from linefollow_sim.controller.mission.motion import LineAxis
from linefollow_sim.controller.tape_end import FADING, LEVEL_FROM_M, LEVEL_TO_M, TapeEndLocator
from linefollow_sim.controller.window import RecentRows
from linefollow_sim.controller_build import PURE_ENV


def _mean_by_list(axis: LineAxis, s_m: float, fallback_rad: float) -> float:
    """LineAxis.mean as it was, over a list of the window's rows."""
    last = s_m - axis.SKIP_M
    recent = [v for v in axis._samples if last - axis.window_m <= v[0] <= last]
    if not recent:
        return fallback_rad
    d0, psi0, off0 = recent[0][:3]
    d1, psi1, off1 = recent[-1][:3]
    span = d1 - d0
    if span < 0.02:
        total = 0.0
        for v in recent:
            total += v[1]
        return total / len(recent)
    area = 0.0
    for i in range(1, len(recent)):
        a, b = recent[i - 1], recent[i]
        area += 0.5 * (a[1] + b[1]) * (b[0] - a[0])
    return area / span + (off1 - off0 + axis.sensor_offset_m * (psi1 - psi0)) / span


def _side_by_list(axis: LineAxis, s_m: float, sensor_offset_m: float) -> tuple:
    for v in reversed(list(axis._samples)):
        if v[0] > s_m - axis.SKIP_M:
            continue
        if v[0] < s_m - 0.03:
            break
        return -(v[2] + sensor_offset_m * (v[1] - axis.held_rad)), v[3], v[4]
    return 0.0, None, None


def _locate_by_list(loc: TapeEndLocator, lost: float, offset_m: float, line: float, lag: float):
    """TapeEndLocator.locate as it was, over a list of the trace's rows."""
    trace = [v if v[5] == v[5] else v[:5] + (None, v[6]) for v in loc._trace]
    level, n = 0.0, 0
    for v in trace:
        if lost - LEVEL_FROM_M <= v[0] <= lost - LEVEL_TO_M:
            level += v[1]
            n += 1
    if n < 3:
        return None
    half = 0.5 * level / n
    k = -1
    for i in range(len(trace) - 1, 0, -1):
        if trace[i][0] > lost:
            continue
        if trace[i][1] < half <= trace[i - 1][1]:
            k = i
            break
    if k < 0:
        return None
    a, b = trace[k - 1], trace[k]
    f = (a[1] - half) / (a[1] - b[1])
    x = a[2] + f * (b[2] - a[2])
    y = a[3] + f * (b[3] - a[3])
    heading = a[4] + f * (b[4] - a[4])
    j0, j1 = max(0, k - 5), min(len(trace), k + 5)
    t_c = a[6] + f * (b[6] - a[6])
    pts = [(v[6] - t_c, v[0]) for v in trace[j0:j1]]
    m = len(pts)
    su = sv = suu = suv = 0.0
    for u, w in pts:
        su += u
        sv += w
        suu += u * u
        suv += u * w
    den = m * suu - su * su
    if m < 2 or den <= 0.0:
        speed, s_fit = 0.0, sv / m if m else 0.0
    else:
        speed = (m * suv - su * sv) / den
        s_fit = (sv - speed * su) / m
    along = s_fit - (a[0] + f * (b[0] - a[0]))
    x += along * math.cos(heading)
    y += along * math.sin(heading)
    clean = None
    for i in range(k - 1, -1, -1):
        v = trace[i]
        if v[5] is not None and v[1] >= FADING * half * 2:
            clean = v
            break
    c, s = math.cos(heading), math.sin(heading)
    ahead = offset_m - lag * speed
    cx, cy = x + ahead * c, y + ahead * s
    if clean is None:
        return cx, cy, speed
    c0, s0 = math.cos(clean[4]), math.sin(clean[4])
    qx = clean[2] + offset_m * c0 - clean[5] * s0
    qy = clean[3] + offset_m * s0 + clean[5] * c0
    dx, dy = math.cos(line), math.sin(line)
    lam = ((cx - qx) * dy - (cy - qy) * dx) / (s * dy + c * dx)
    return cx - lam * s, cy + lam * c, speed


def _refuse_rows(self):
    raise AssertionError("a hot path iterated a ring buffer's rows (a tuple per row)")


def test_rows_read_in_place_are_the_rows_iterated_across_the_ring_s_wrap():
    rows = RecentRows(7, 3)
    for k in range(19):  # wrapped twice and a bit
        rows.append((k, 10.0 * k, -k))
        got = [tuple(rows.values[rows.offset(i) + c] for c in range(3)) for i in range(len(rows))]
        assert got == list(rows)
    assert rows.offset(0) == rows.offset(len(rows))  # a ring: after the newest, the oldest


def _axis_queries(answer, axis_class=LineAxis) -> list:
    """Feed a LineAxis 1500 ticks (wrapping its 400-row ring, with stops and creeping) and
    ask ``answer(axis, s)`` every 23rd tick at points before, at and after it."""
    rng = random.Random(7)
    axis = axis_class(window_m=0.1, sensor_offset_m=0.04, samples=400)
    out = []
    s = 0.0
    for k in range(1500):
        s += rng.choice((0.0, 0.0003, 0.0009, 0.0011))
        psi = 0.2 * math.sin(k / 37.0) + rng.gauss(0.0, 0.01)
        axis.add(s, psi, rng.gauss(0.0, 0.003), rng.gauss(0.0, 1.0), s)
        if k % 23 == 0:
            axis.held_rad = rng.uniform(-0.3, 0.3)
            for q in (s, s - 0.005, s + 0.02, s - 0.2, s - 0.0101):
                out.append(answer(axis, q))
    return out


_RING_USERS = (
    "linefollow_sim.controller.window",
    "linefollow_sim.controller.mission.motion",
    "linefollow_sim.controller.tape_end",
)


def _plain_source(monkeypatch) -> SimpleNamespace:
    """The ring buffer and its users from their plain source, what MicroPython runs,
    whatever this install's build (a compiled class cannot be patched to refuse iteration;
    that the build answers as the source does is tests/test_controller_build.py's). The
    modules imported before come back after the test."""
    monkeypatch.setenv(PURE_ENV, "1")
    for name in _RING_USERS:
        parent, _, leaf = name.rpartition(".")
        monkeypatch.setattr(sys.modules[parent], leaf, importlib.import_module(name))
        monkeypatch.delitem(sys.modules, name)
    window, motion, tape_end = (importlib.import_module(name) for name in _RING_USERS)
    assert window.__file__.endswith(".py") and tape_end.RecentRows is window.RecentRows
    return SimpleNamespace(
        RecentRows=window.RecentRows,
        LineAxis=motion.LineAxis,
        TapeEndLocator=tape_end.TapeEndLocator,
    )


def test_the_line_axis_without_lists_equals_the_list_formulas_bit_for_bit(monkeypatch):
    want = _axis_queries(lambda a, q: (_mean_by_list(a, q, 0.7), _side_by_list(a, q, 0.04)))
    # This install's build, then the source with its rows refused to iteration.
    assert _axis_queries(lambda a, q: (a.mean(q, 0.7), a.side_reference(q, 0.04))) == want
    plain = _plain_source(monkeypatch)
    monkeypatch.setattr(plain.RecentRows, "__iter__", _refuse_rows)
    got = _axis_queries(lambda a, q: (a.mean(q, 0.7), a.side_reference(q, 0.04)), plain.LineAxis)
    assert got == want  # floats compared with ==
    assert len(want) > 300
    assert any(w[1][1] is not None for w in want) and any(w[1][1] is None for w in want)
    assert any(w[0] == 0.7 for w in want) and any(w[0] != 0.7 for w in want)


def _drive(loc: TapeEndLocator, end_m: float, rng: random.Random) -> float:
    t = s = 0.0
    while True:
        dark = 2000.0 * 0.5 * math.erfc((s + 0.04 - end_m) / (0.002 * math.sqrt(2)))
        dark += rng.gauss(0.0, 20.0)
        offset = rng.gauss(0.001, 0.0005) if dark > 300 else None
        loc.add(t, s, dark, rng.gauss(0.0, 0.001), s, math.pi / 2 + rng.gauss(0, 0.02), offset)
        if offset is None:
            return s
        t += 0.002
        s += rng.choice((0.0008, 0.0006, 0.00003))


@pytest.mark.parametrize("build", ["installed", "plain source"])
def test_the_tape_end_without_lists_equals_the_list_formulas_bit_for_bit(monkeypatch, build):
    rng = random.Random(3)
    plain = _plain_source(monkeypatch) if build == "plain source" else None
    for end in (0.1, 0.1003, 0.2517, 0.4):
        loc = TapeEndLocator() if plain is None else plain.TapeEndLocator()
        lost = _drive(loc, end, rng)
        for lag in (0.0, 0.003):
            want = _locate_by_list(loc, lost, 0.04, math.pi / 2, lag)
            if plain is not None:  # the rows refused to iteration meanwhile
                with monkeypatch.context() as patch:
                    patch.setattr(plain.RecentRows, "__iter__", _refuse_rows)
                    assert loc.locate(lost, 0.04, math.pi / 2, lag) == want
            else:
                assert loc.locate(lost, 0.04, math.pi / 2, lag) == want
            assert want is not None
    assert TapeEndLocator().locate(0.1, 0.04, 0.0, 0.0) is None


@pytest.mark.parametrize("count", [1, 2, 5, 8])
def test_the_edge_run_s_middle_is_the_first_or_last_dark_run_s(count):
    for mask in range(1 << count):
        runs = dark_runs(mask, count)
        for from_left in (True, False):
            want = None
            if runs:
                first, last = runs[0] if from_left else runs[-1]
                want = 0.5 * (first + last)
            assert edge_run_middle(mask, count, from_left) == want


@pytest.mark.parametrize("count", [1, 2, 5, 8])
def test_one_dark_run_is_exactly_one_run_of_dark_runs(count):
    for mask in range(1 << count):
        assert one_dark_run(mask) == (len(dark_runs(mask, count)) == 1), bin(mask)
