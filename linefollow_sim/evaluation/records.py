"""Typed views of what a firmware reports, for the graders.

A firmware's ``report()`` is free-form JSON; the graders read the parts they know, here
checked and typed: ``junctions`` (the points it recognised), ``segments`` (what it measured
between them, Section V) and its navigator's record. Any firmware that reports these in the
same shape is graded the same way; anything else is kept in the report as it is.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from linefollow_sim.controller.segments import Segment


@dataclass(frozen=True, slots=True)
class EventRecord:
    """A point the firmware recognised (its own frame: start (0, 0), heading north)."""

    t_s: float
    x_m: float
    y_m: float
    ways: tuple[str, ...]
    choice: str
    stage: str
    ahead_m: float  # how far ahead of the axle the firmware put the point at t_s
    kind: str = ""
    goal: bool = False


@dataclass(frozen=True, slots=True)
class FirmwareRecord:
    """The gradeable parts of a firmware's report; ``problems`` lists what was malformed."""

    junctions: list[EventRecord] = field(default_factory=list)
    segments: list[Segment] = field(default_factory=list)
    navigator_name: str = ""
    navigator: dict[str, Any] = field(default_factory=dict)
    problems: list[str] = field(default_factory=list)

    @classmethod
    def from_report(cls, report: dict[str, Any]) -> FirmwareRecord:
        problems: list[str] = []
        junctions = []
        for i, j in enumerate(report.get("junctions") or []):
            try:
                junctions.append(
                    EventRecord(
                        t_s=float(j["t_s"]),
                        x_m=float(j["x_m"]),
                        y_m=float(j["y_m"]),
                        ways=tuple(str(w) for w in j["ways"]),
                        choice=str(j["choice"]),
                        stage=str(j["stage"]),
                        ahead_m=float(j.get("ahead_m", 0.0)),
                        kind=str(j.get("kind", "")),
                        goal=bool(j.get("goal", False)),
                    )
                )
            except (KeyError, TypeError, ValueError) as exc:
                problems.append(f"junctions[{i}]: {type(exc).__name__} {exc}")
        segments = []
        for i, d in enumerate(report.get("segments") or []):
            try:
                segments.append(Segment.from_dict(d))
            except (KeyError, TypeError, ValueError) as exc:
                problems.append(f"segments[{i}]: {type(exc).__name__} {exc}")
        nav = report.get("navigator")
        return cls(
            junctions=junctions,
            segments=segments,
            navigator_name=str(report.get("navigator_name", "")),
            navigator=nav if isinstance(nav, dict) else {},
            problems=problems,
        )
