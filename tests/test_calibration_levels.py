"""The calibration's levels, noise and sums, from its ring of the last frames summed in
doubles (compiled) or in the readings' own numbers (the source), equal the formulas it
replaced (a list of the last frames' tuples, summed from 0 in Python's numbers), bit for
bit: an ADC's int counts and an RC sensor's linearised float times."""

from __future__ import annotations

import importlib
import random
import sys

import pytest

from linefollow_sim.controller import calibration as built
from linefollow_sim.controller_build import PURE_ENV

TAPS, CAP = 4, 100


def _by_list(frames: list, count: int, linear) -> dict:
    """SensorCalibration.update as it was, over a list of the last frames."""
    recent: list = []
    last = None
    step = [0] * count
    steps = 0
    sums = [0] * count
    lo, hi = [1 << 30] * count, [-1] * count
    for raw in frames:
        raw = linear(raw)
        recent.append(raw)
        if len(recent) > TAPS:
            recent.pop(0)
        if last is not None:
            for i in range(count):
                d = abs(raw[i] - last[i])
                step[i] += d if d < CAP else CAP
            steps += 1
        last = raw
        for i in range(count):
            sums[i] += raw[i]
        if len(recent) < TAPS:
            continue
        for i in range(count):
            total = 0
            for frame in recent:
                total += frame[i]
            v = total / TAPS
            if v < lo[i]:
                lo[i] = v
            if v > hi[i]:
                hi[i] = v
    noise = [s / steps / 1.128 for s in step] if steps else [0.0] * count
    return {"lo": lo, "hi": hi, "noise": noise, "sums": sums}


def _frames(rc: bool, n: int, count: int = 8, seed: int = 3) -> list:
    """A sweep: each sensor over the floor, then the tape, with noise; RC times or counts."""
    rng = random.Random(seed)
    out = []
    for k in range(n):
        row = []
        for i in range(count):
            on_tape = abs(k / n * count - i) < 0.7
            if rc:
                row.append(rng.randint(150, 190) if not on_tape else rng.randint(600, 1024))
            else:
                row.append(rng.randint(80, 140) if not on_tape else rng.randint(700, 900))
        out.append(tuple(row))
    return out


def _calibrated(module, frames: list, rc: bool) -> tuple:
    cal = module.SensorCalibration(8, rc=rc)
    for n, raw in enumerate(frames):
        cal.update(raw)
        if n == 2:  # before the window is full: the levels untouched
            assert (cal.minimum, cal.maximum) == ([1 << 30] * 8, [-1] * 8)
    return cal, _by_list(frames, 8, cal.linear)


@pytest.fixture
def source(monkeypatch):
    """calibration.py from its plain source (what MicroPython runs), whatever the build."""
    monkeypatch.setenv(PURE_ENV, "1")
    parent = importlib.import_module("linefollow_sim.controller")
    monkeypatch.setattr(parent, "calibration", built)  # restored after the test
    monkeypatch.delitem(sys.modules, built.__name__)
    module = importlib.import_module(built.__name__)
    assert module.__file__ is not None and module.__file__.endswith(".py")
    return module


@pytest.mark.parametrize("rc", [False, True], ids=["adc", "rc"])
@pytest.mark.parametrize("which", ["this install's build", "the source"])
def test_the_levels_and_noise_are_the_list_formulas_bit_for_bit(rc, which, request):
    module = built if which == "this install's build" else request.getfixturevalue("source")
    frames = _frames(rc, 400)
    cal, want = _calibrated(module, frames, rc)
    assert cal.minimum == want["lo"] and cal.maximum == want["hi"]  # floats compared with ==
    assert cal.noise_counts() == want["noise"]
    assert cal._sum == want["sums"]
    assert len(set(want["lo"])) > 1 and all(h > lo for lo, h in zip(want["lo"], want["hi"]))
    # What the line sensor and the mission read from them follows.
    assert cal.contrast() == int(min(h - lo for lo, h in zip(want["lo"], want["hi"])))
    assert cal.sweep_polarity() == built.DARK
