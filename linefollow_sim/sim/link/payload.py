"""What a firmware hands over, checked at the wall before the simulator uses it.

A firmware's report, its state strings and its pose estimate come from code the simulator
does not trust: each is bounded in size, nesting and magnitude, and every number must be
finite. A value that breaks a rule raises :class:`WallError` naming it, and the run ends
``firmware_error`` with that reason (never a traceback, never a report that is not JSON).
"""

from __future__ import annotations

import json
import math
from typing import Any

from linefollow_sim.input_limits import MAX_NESTING, loads_strict_json

MAX_REPORT_BYTES = 8 << 20
MAX_DEPTH = MAX_NESTING
MAX_ABS = 1e15  # no quantity a firmware reports is larger (metres, seconds, counts)
MAX_TEXT = 4096  # characters of a stage, phase, status or reason
MAX_POSE_M = 1e6


class WallError(Exception):
    """Something a firmware handed over breaks a rule of the wall (the message says which)."""


def _check(value: Any, where: str, depth: int) -> None:
    if depth > MAX_DEPTH:
        raise WallError(f"{where}: nested deeper than {MAX_DEPTH}")
    if isinstance(value, dict):
        for k, v in value.items():
            if not isinstance(k, str):
                raise WallError(f"{where}: key {k!r} is not a string")
            _check(v, f"{where}.{k}", depth + 1)
    elif isinstance(value, list | tuple):
        for i, v in enumerate(value):
            _check(v, f"{where}[{i}]", depth + 1)
    elif isinstance(value, bool) or value is None or isinstance(value, str):
        return
    elif isinstance(value, int | float):
        if not math.isfinite(value) or abs(value) > MAX_ABS:
            raise WallError(f"{where} = {value!r}: numbers must be finite and at most {MAX_ABS:g}")
    else:
        raise WallError(f"{where}: {type(value).__name__} is not JSON data")


def _valid(value: Any, depth: int) -> bool:
    """:func:`_check`'s rules without its names: True where it would pass. A report is a
    few thousand values; naming each one as it is checked (a formatted string a value)
    cost more than the checks, so the names are made only for a value that fails."""
    if depth > MAX_DEPTH:
        return False
    if isinstance(value, dict):
        for k, v in value.items():
            if not isinstance(k, str) or not _valid(v, depth + 1):
                return False
        return True
    if isinstance(value, list | tuple):
        for v in value:  # noqa: SIM110 - a loop: all() over a generator costs more a value
            if not _valid(v, depth + 1):
                return False
        return True
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return True
    if isinstance(value, int | float):
        return math.isfinite(value) and abs(value) <= MAX_ABS
    return False


def parse_json(text: bytes, what: str) -> Any:
    """JSON text from a firmware, parsed within bounds: its size, its nesting (scanned
    before parsing, strings skipped), its numbers (finite, integers of bounded length); a
    WallError otherwise. The same strict reader as for reports given to ``rerun``."""
    if len(text) > MAX_REPORT_BYTES:
        raise WallError(f"{what}: {len(text)} bytes, at most {MAX_REPORT_BYTES}")
    try:
        decoded = text.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise WallError(f"{what}: not UTF-8 text ({exc.reason})") from None
    try:
        return loads_strict_json(decoded, what, WallError)
    except WallError as exc:
        if "nested" in str(exc):
            raise WallError(f"{what}: nested deeper than {MAX_DEPTH}") from None
        raise


def report_from_json(text: bytes, what: str = "report()") -> dict[str, Any]:
    """A firmware's report sent as JSON text: an object (``null`` is an empty report)."""
    return report_value(parse_json(text, what), what)


def report_value(data: Any, what: str = "report()") -> dict[str, Any]:
    """A report given as a Python value (an in-process firmware's): checked the same way."""
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise WallError(f"{what} must return a dict (or None), got {type(data).__name__}")
    if not _valid(data, 0):
        _check(data, what, 0)  # raises, naming the value
    try:
        size = len(json.dumps(data, allow_nan=False))
    except (TypeError, ValueError, RecursionError) as exc:
        raise WallError(f"{what}: not JSON-ready data ({exc})") from None
    if size > MAX_REPORT_BYTES:
        raise WallError(f"{what}: {size} bytes of JSON, at most {MAX_REPORT_BYTES}")
    return data


def text_member(name: str, value: Any) -> str:
    """A stage, phase, status or reason: a string of bounded length."""
    if type(value) is not str:
        raise WallError(f"{name} must be a string, got {value!r:.80}")
    if len(value) > MAX_TEXT:
        raise WallError(f"{name} is {len(value)} characters long (at most {MAX_TEXT})")
    return value


def pose_value(pose: Any) -> tuple[float, float, float]:
    """``pose_estimate()``'s (x_m, y_m, heading_rad): three finite, bounded numbers."""
    if type(pose) is tuple and len(pose) == 3:  # the usual answer, checked without a loop
        x, y, h = pose
        # (NaN and infinities fail the bounds: the checks below name them.)
        if (
            type(x) is float
            and type(y) is float
            and type(h) is float
            and abs(x) <= MAX_POSE_M
            and abs(y) <= MAX_POSE_M
            and abs(h) <= MAX_POSE_M
        ):
            return x, y, h
    try:
        x, y, h = pose
    except (TypeError, ValueError):
        raise WallError(
            f"pose_estimate() must return (x_m, y_m, heading_rad), got {pose!r:.80}"
        ) from None
    out = []
    for v in (x, y, h):
        if isinstance(v, bool) or not isinstance(v, int | float):
            raise WallError(f"pose_estimate() returned {v!r:.80}, not a number")
        if not math.isfinite(v) or abs(v) > MAX_POSE_M:
            raise WallError(f"pose_estimate() returned {v!r}: finite and at most {MAX_POSE_M:g}")
        out.append(float(v))
    return out[0], out[1], out[2]
