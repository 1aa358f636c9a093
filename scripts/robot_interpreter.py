"""A run replayed on the robot's own interpreter: MicroPython 1.22.1, 32-bit, single
precision (``scripts/build_micropython.py``), with the RP2040's heap (docs/hardware.md).

    python scripts/robot_interpreter.py [MAZE] [--follower F] [--seed N] [--heap BYTES]
                                        [--smallest]

Records the run in the simulator, then replays its frames through the controller twice:
loaded from the ``.mpy`` files of ``firmware/pololu_3pi_2040/build_mpy.py`` (as copied to
the robot's file system) and frozen into the interpreter (as ``manifest.py`` freezes it
into the robot's image), without records (``records = false``, as on a robot). Prints,
for each: whether it ran to the end, the stages, ticks with bit-identical duties, the
largest duty difference, the heap its import left taken (code), the live data's peak.
``--smallest``: also the smallest heap (to 1 kB) on which each runs to its end.
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
ROBOT_HEAP = 190 * 1024  # the RP2040 build's MicroPython heap

# Imports the controller, then replays: the bytes its import left on the heap beside the
# replay's own summary (firmware/replay.py) and what the interpreter is.
DRIVER = """
import gc, sys, json
gc.collect()
before = gc.mem_alloc()
import replay
from linefollow_sim.controller.mission import Mission
gc.collect()
code = gc.mem_alloc() - before
s = replay.replay(sys.argv[1], False)
s["code_heap_bytes"] = code
s["version"] = list(sys.implementation.version[:3])
s["maxsize"] = sys.maxsize
s["third"] = repr(1 / 3)
print("REPLAY " + json.dumps(s))
"""


def _load(path: Path, name: str) -> Any:
    import importlib.util

    spec = importlib.util.spec_from_file_location(name, path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


def mpy_flash(dest: Path) -> Path:
    """The robot's file system for the ``.mpy`` build: the controller's .mpy files."""
    build_mpy = _load(ROOT / "firmware" / "pololu_3pi_2040" / "build_mpy.py", "build_mpy")
    if not all(out is not None for _, out, _ in build_mpy.build(dest)):
        raise RuntimeError("mpy-cross 1.22.1 did not compile every module")
    return dest


def replay_on(exe: Path, flash: Path | None, recording: Path, heap: int) -> dict[str, Any] | str:
    """The replay's summary on ``exe`` with ``heap`` bytes, its flash a copy of ``flash``
    (None: empty, the controller frozen in) at a path as short as the robot's (each
    module's path is a string on the heap: a test directory's 60 characters more, times 40
    modules, are heap the robot would have); the error's last line where it failed."""
    with tempfile.TemporaryDirectory(dir="/tmp", prefix="f") as short:
        here = Path(short)
        if flash is not None:
            shutil.copytree(flash, here, dirs_exist_ok=True)
        (here / "drive.py").write_text(DRIVER)
        shutil.copyfile(ROOT / "firmware" / "replay.py", here / "replay.py")
        shutil.copyfile(recording, here / "r.jsonl")
        proc = subprocess.run(
            [str(exe), "-X", f"heapsize={heap}", "drive.py", "r.jsonl"],
            capture_output=True,
            text=True,
            cwd=here,
            timeout=600,
        )
    lines = [ln for ln in proc.stdout.splitlines() if ln.startswith("REPLAY ")]
    if proc.returncode != 0 or not lines:
        tail = (proc.stdout + proc.stderr).strip().splitlines()
        return tail[-1] if tail else f"exit {proc.returncode}"
    return dict(json.loads(lines[-1][len("REPLAY ") :]))


def smallest_heap(exe: Path, flash: Path | None, recording: Path, hi: int) -> int:
    """The smallest heap (bytes, to 1 kB) on which the replay runs to its end."""
    lo = 16 * 1024  # (fails: the controller alone is more)
    while hi - lo > 1024:
        mid = (lo + hi) // 2
        if isinstance(replay_on(exe, flash, recording, mid), dict):
            hi = mid
        else:
            lo = mid
    return hi


def main() -> int:
    from linefollow_sim.controller.mission import MissionParams
    from linefollow_sim.spec import FirmwareSpec, RunSpec
    from linefollow_sim.track import load_maze

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("maze", nargs="?", default=str(ROOT / "mazes" / "paper_fig2.toml"))
    ap.add_argument("--follower", default="pid")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--heap", type=int, default=ROBOT_HEAP)
    ap.add_argument("--smallest", action="store_true")
    args = ap.parse_args()
    builder = _load(ROOT / "scripts" / "build_micropython.py", "build_micropython")
    tools = _load(ROOT / "scripts" / "micropython_replay.py", "micropython_replay")
    maze = load_maze(args.maze)
    params = MissionParams(algorithm="mapping", follower=args.follower)
    spec = RunSpec(maze, seed=args.seed, firmware=FirmwareSpec(params=params))
    with tempfile.TemporaryDirectory() as tmp:
        rec = Path(tmp) / "frames.jsonl"
        result = tools.record(spec, rec)
        print(f"{maze.name}, {args.follower}, seed {args.seed}: {result.status} in the simulator")
        for name, frozen in (("from .mpy files", False), ("frozen", True)):
            exe = Path(builder.build(frozen))
            flash = None if frozen else mpy_flash(Path(tmp) / "flash")
            s = replay_on(exe, flash, rec, args.heap)
            if isinstance(s, str):
                print(f"{name}, heap {args.heap} B: failed: {s}")
                continue
            print(
                f"{name}, heap {args.heap} B: MicroPython {'.'.join(map(str, s['version']))}"
                f" (sys.maxsize {s['maxsize']}, 1/3 = {s['third']}): {s['status']}, stages"
                f" {s['stages']}, done at tick {s['done_tick']} of {s['ticks']};"
                f" {s['identical_ticks']} ticks bit-identical, largest duty difference"
                f" {s['max_duty_diff']:.3g}; code {s['code_heap_bytes']} B, data peak"
                f" {s['heap_peak_bytes']} B"
            )
            if args.smallest:
                least = smallest_heap(exe, flash, rec, args.heap)
                print(f"{name}: runs to its end on a heap of {least} B, not on {least - 1024} B")
    return 0


if __name__ == "__main__":
    sys.exit(main())
