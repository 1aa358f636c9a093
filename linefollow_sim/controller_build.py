"""Which build of the controller's hot modules runs: compiled or plain Python.

``pip install`` compiles :data:`COMPILED_MODULES` with mypyc where mypy and a C compiler
work (setup.py; as the tick core, optional: without them the package installs and runs
the source). The source is the reference and stays plain Python for MicroPython; both
builds give bit-identical reports (tests/test_controller_build.py).

The plain source runs instead where ``LFS_PURE_CONTROLLER=1``, and where any module's
source is newer than its compiled build (an editable install edited since it was built:
the edit runs, not the stale build, and every compiled module runs from its source with
it; reinstall to compile them again).
``linefollow-sim --version`` and the report's ``generator`` say which ran.
"""

from __future__ import annotations

import importlib.machinery
import importlib.util
import os
import sys
from collections.abc import Sequence
from importlib.machinery import ModuleSpec
from pathlib import Path
from types import ModuleType

#: Built with mypyc at install (setup.py reads this list): the per-tick work (the line
#: sensor and its calibration, odometry, the slew limit and wheel speeds, the followers,
#: the ring buffers and what fills them, the segment recorder, the mission's own step and
#: its phases at a junction), and the simulator's loop (sim/loop.py: its tick's
#: bookkeeping in C; the link, which other links derive from, stays Python, but the
#: in-process link's tick is a compiled object it holds: sim/link/instep.py).
#: Not the followers' parameters (follow_params.py): mypyc makes a
#: class attribute (a Params' ``FIELDS``) an instance slot, unreadable through the class,
#: unless declared ClassVar (typing: not on MicroPython). Not ``mission/phase.py``: the
#: race's and the contest's phases, plain Python, derive from its Phase (an interpreted
#: class cannot derive from a compiled one). A compiled module's variable holds one type
#: (mypyc checks it as it runs): a name reused for another type is renamed, not retyped.
COMPILED_MODULES = (
    "linefollow_sim.controller.line_sensor",
    "linefollow_sim.controller.odometry",
    "linefollow_sim.controller.mission.motion",
    "linefollow_sim.controller.follow",
    "linefollow_sim.controller.calibration",
    "linefollow_sim.controller.window",
    "linefollow_sim.controller.tape_end",
    "linefollow_sim.controller.segments",
    "linefollow_sim.controller.mission.mission",
    "linefollow_sim.controller.mission.following",
    "linefollow_sim.controller.mission.crossing",
    "linefollow_sim.controller.mission.turning",
    "linefollow_sim.controller.mission.end_zone",
    "linefollow_sim.controller.mission.calibrate",
    "linefollow_sim.controller.mission.race",
    "linefollow_sim.controller.mission.race_profile",
    "linefollow_sim.sim.loop",
    "linefollow_sim.sim.link.instep",
    "linefollow_sim.sim.runlog",
    "linefollow_sim.sim.race",
)
PURE_ENV = "LFS_PURE_CONTROLLER"
_ROOT = Path(__file__).resolve().parent.parent


def _source(name: str) -> Path:
    return _ROOT.joinpath(*name.split(".")).with_suffix(".py")


def _built(name: str) -> Path | None:
    """The module's compiled extension beside its source, if there is one."""
    src = _source(name)
    for suffix in importlib.machinery.EXTENSION_SUFFIXES:
        path = src.with_suffix(suffix)
        if path.exists():
            return path
    return None


def _stale(name: str) -> bool:
    built = _built(name)
    return built is not None and _source(name).stat().st_mtime > built.stat().st_mtime


class _SourceFirst:
    """Loads every compiled module's ``.py`` instead of its build where asked, or where
    any one of them is stale: the builds call each other's compiled code directly, not
    through the import system, so a stale one's source loaded alone would not run where a
    compiled caller uses it (a meta path finder: ``find_spec`` is all the import system
    asks of one; its abstract base, importlib.abc, imports importlib.resources: 44 M
    instructions at every start)."""

    def __init__(self) -> None:
        self._stale: bool | None = None  # found at the first compiled module's import

    def find_spec(
        self, fullname: str, path: Sequence[str] | None, target: ModuleType | None = None
    ) -> ModuleSpec | None:
        if fullname not in COMPILED_MODULES:
            return None
        if self._stale is None:
            self._stale = bool(stale_modules())
        if os.environ.get(PURE_ENV) != "1" and not self._stale:
            return None  # the normal search: the build where there is one
        return importlib.util.spec_from_file_location(fullname, _source(fullname))


def install() -> None:
    """Put the chooser first on the import path (once; called by ``linefollow_sim``)."""
    if not any(isinstance(f, _SourceFirst) for f in sys.meta_path):
        sys.meta_path.insert(0, _SourceFirst())


def stale_modules() -> list[str]:
    """The compiled modules whose source was edited after their build."""
    return [name for name in COMPILED_MODULES if _stale(name)]


def controller_build() -> str:
    """``compiled`` when every compiled module runs from its build, else ``python``."""
    import importlib

    for name in COMPILED_MODULES:
        origin = getattr(importlib.import_module(name).__spec__, "origin", "") or ""
        if not origin.endswith(tuple(importlib.machinery.EXTENSION_SUFFIXES)):
            return "python"
    return "compiled"
