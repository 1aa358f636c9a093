"""Benchmarks: figures printed, never asserted in tests (machines here are shared and noisy).

    python scripts/bench.py [--only startup,process,loop,instructions,glue,breakdown,wall,
                             big,batch,sweep,batchcount,sweepcount,scaling,validate,
                             curves,patches]
                            [--quick] [--repeat N]

- ``startup``: the interpreter alone, then each import a run makes (``python -X
  importtime``, cumulative, in a fresh interpreter), and a whole run's time to its first
  tick.
- ``process``: whole-process real-time factor (simulated s per wall s of ``python -m
  linefollow_sim run MAZE --no-png``, interpreter start-up and exit included; also per
  CPU second, which other jobs on the machine disturb less) and peak RSS, on
  ``paper_fig2.toml``, a generated 8x8 maze with loops and a generated 24x24 maze, with
  each tick core.
- ``loop``: in-loop cost per 2 ms control tick (the run's own wall time, floor prebuilt),
  each tick core.
- ``instructions``: instructions per control tick in the loop, counted by valgrind
  (cachegrind, no cache model: load-independent), the difference of a long and a short
  run (so start-up cancels); skipped, and said so, without valgrind.
- ``glue``: where a tick's instructions go (valgrind, compiled tick core, paper_fig2,
  ticks 500-2500): the whole tick with the built-in firmware; the loop's glue and the
  tick core (the same run's recorded commands replayed by a firmware that does nothing
  else, so the world moves the same); the firmware's step (the built-in firmware stepped
  over the same recorded frames, once against twice); and the whole run's tick with the
  built-in firmware (a run to its end less a 0.01 s run, over the ticks between: the
  calibration sweep, junctions and the fast run included, where ticks 500-2500 hold the
  sweep's last 0.6 s and then following).
- ``breakdown``: the tick's parts (valgrind's callgrind over the compiled loop, paper_fig2
  with the compiled tick core, ticks 500-2500 as ``glue``: a 5 s run less a 1 s one), each
  part's instructions per tick with what it calls; skipped without valgrind's
  ``callgrind_annotate`` or the compiled loop.
- ``big``: a generated 60x60 maze (``linefollow-sim generate --cols 60 --rows 60 --loops
  0.35 --seed 1``) run whole in a fresh process, its floor's raster budget raised to
  2500 MB (its 1 mm raster is 1.9 GB, over the 1024 MB default): wall and CPU time, the
  status, peak RSS.
- ``batch``: ``batch`` throughput over the bundled mazes (robot-seconds per wall second,
  and per CPU second of the workers and the parent) with 1 and 2 workers.
- ``sweep``: the bundled mazes' sweep (docs/robustness.md's) as a user runs it
  (``linefollow-sim batch mazes/ --seeds 16 --set controller.follower=pid,bangbang,paper
  --workers 2``, the circuit too: 576 runs), whole process: robot-seconds per wall second
  and per CPU second.
- ``batchcount``: the same batch with 2 workers under valgrind (cachegrind, the workers
  traced): instructions of the parent and its workers together, and per robot-second
  (load-independent, where the wall-clock rates above move with the machine's load).
- ``sweepcount``: the sweep's jobs under valgrind (cachegrind): every bundled maze file x
  seed 0 x the three followers (36 runs) in one process, each maze's floor kept as a
  worker keeps it, less the same process stopped after its warm-up job: instructions per
  robot-second of the jobs themselves (load-independent; the start-up and the pool aside).
- ``scaling``: mapping runs on generated mazes of about 10, 30, 100 and 300 junctions, each
  in a fresh process: wall time, steps per second, peak memory (max RSS), raster size.
- ``validate``: loading and validating a generated 60x60 maze file.
- ``curves``: loading and validating a v2 maze of 100 curves (a comb: a spine of T
  junctions, each with a curve to a dead end; about 8 kB).
- ``patches``: building the floor a sensor sees (raster and blur) of a 10 m maze with
  ``patches_per_m2 = 100``.

Each figure is the best of ``--repeat`` runs (the least disturbed by other jobs).
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SIZES = {10: (5, 5, 0.3), 30: (8, 8, 0.3), 100: (14, 14, 0.35), 300: (24, 24, 0.35)}
CORE_ENV = "LINEFOLLOW_SIM_TICK_CORE"
# Under valgrind, for counts that repeat: one BLAS/OpenMP thread (idle worker threads spin
# under valgrind's serialised scheduler and their instructions count too: paper_fig2's
# tick read 31k to 37k from run to run with them, 37.5k every time without) and one hash
# seed.
VALGRIND_ENV = {"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "PYTHONHASHSEED": "0"}

# The modules whose import time `startup` shows (cumulative, as -X importtime counts).
STARTUP_MODULES = (
    "numpy",
    "pymunk",
    "cv2",
    "networkx",
    "linefollow_sim.cli",
    "linefollow_sim.sim.loop",
    "linefollow_sim.evaluation.report",
)
# A run cut short after its first tick: start-up (imports, maze, floor, world) alone.
_FIRST_TICK = r"""
import sys, time
t0 = time.perf_counter()
from linefollow_sim.track import load_maze
from linefollow_sim.sim.loop import simulate
from linefollow_sim.spec import RunSpec, SimParams
t1 = time.perf_counter()
r = simulate(RunSpec(load_maze(sys.argv[1]), sim=SimParams(max_time_s=0.01)))
t2 = time.perf_counter()
print(f"{t1 - t0:.4f} {t2 - t1:.4f}")
"""
# The loop for valgrind: the floor built, then a run of argv[2] simulated seconds.
_LOOP_CHILD = r"""
import sys
from linefollow_sim.track import load_maze
from linefollow_sim.track.raster import rasterise
from linefollow_sim.sim.loop import simulate
from linefollow_sim.spec import RunSpec, SimParams
maze = load_maze(sys.argv[1])
floor = rasterise(maze)
r = simulate(RunSpec(maze, sim=SimParams(max_time_s=float(sys.argv[2]))), floor=floor)
print("TICKS", r.steps // 2)
"""

# For `glue`: argv = mode maze sim_s recording. record: the run's frames and commands to
# the recording (pickle); replay: the run again, its firmware a replayer of the recorded
# commands; step1 / step2: one or two fresh built-in firmwares stepped over the recorded
# frames (the first second by both, the rest by one or both: the difference is one).
_GLUE_CHILD = r"""
import pickle, sys
from linefollow_sim.controller.contract import Command, Frame
from linefollow_sim.sim.firmware import open_link
from linefollow_sim.sim.loop import simulate
from linefollow_sim.sim.recording import FrameRecorder
from linefollow_sim.spec import RunSpec, SimParams
from linefollow_sim.track import load_maze
from linefollow_sim.track.raster import rasterise
mode, maze, sim_s, path = sys.argv[1], load_maze(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
spec = RunSpec(maze, sim=SimParams(max_time_s=sim_s))
if mode == "record":
    box = []
    simulate(spec, wrap=lambda fw: box.append(FrameRecorder(fw)) or box[0])
    with open(path, "wb") as f:
        pickle.dump(box[0].ticks, f)
    raise SystemExit
with open(path, "rb") as f:
    ticks = pickle.load(f)
floor = rasterise(maze)
n = round(sim_s * 500)
if mode == "sweep":  # the tick the calibration sweep ends at (its phase left)
    from linefollow_sim.controller.contract import Frame as F
    fw = open_link(spec.firmware, spec.firmware_geometry(), 0.002).fw
    for k, t in enumerate(ticks):
        fw.step(F(t[0], tuple(t[1]), t[2], t[3], t[4]))
        if fw.phase != "calibrate":
            break
    print("SWEEP", k + 1)
    raise SystemExit
if mode == "replay":
    commands = iter([Command(float(t[5]), float(t[6])) for t in ticks])
    class Replayer:
        done = waiting_for_start = False
        stage, phase, status, reason = "explore", "follow", "running", ""
        def step(self, frame):
            return next(commands)
        def pose_estimate(self):
            return (0.0, 0.0, 0.0)
    r = simulate(spec, floor=floor, wrap=lambda fw: Replayer())
    print("TICKS", r.steps // 2)
else:
    frames = [Frame(t[0], tuple(t[1]), t[2], t[3], t[4]) for t in ticks]
    steps = [open_link(spec.firmware, spec.firmware_geometry(), 0.002).fw.step for _ in (1, 2)]
    for step in steps:
        for frame in frames[:500]:
            step(frame)
    for step in steps[: 1 if mode == "step1" else 2]:
        for frame in frames[500:n]:
            step(frame)
    print("TICKS", 0 if mode == "step1" else n - 500)  # ticks stepped twice
"""

# For `big`: a whole run in a fresh process (start-up included), its raster budget raised.
_BIG_CHILD = r"""
import json, resource, sys, time
from linefollow_sim.evaluation.report import build_report
from linefollow_sim.sim.loop import simulate
from linefollow_sim.spec import RunSpec, SimParams
from linefollow_sim.track import load_maze
maze = load_maze(sys.argv[1])
result = simulate(RunSpec(maze, seed=1, sim=SimParams(max_raster_mb=float(sys.argv[2]))))
build_report(result)
print(json.dumps({
    "status": result.status, "reason": result.reason, "sim_s": result.sim_time_s,
    "loop_wall_s": result.wall_time_s, "points": len(maze.points),
    "max_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
}))
"""

_SCALING_CHILD = r"""
import json, resource, sys, time
from linefollow_sim.track.generate import generate, junction_count
from linefollow_sim.track.raster import rasterise
from linefollow_sim.sim.loop import simulate
from linefollow_sim.spec import RunSpec
cols, rows, loops = (float(v) for v in sys.argv[1:4])
maze = generate(int(cols), int(rows), loops, 1)
t0 = time.perf_counter()
floor = rasterise(maze)
result = simulate(RunSpec(maze, seed=1), floor=floor)
wall = time.perf_counter() - t0
print(json.dumps({
    "junctions": junction_count(maze), "points": len(maze.points), "status": result.status,
    "sim_s": result.sim_time_s, "wall_s": wall, "steps_per_s": result.steps / wall,
    "raster_mpx": floor.coverage.size / 1e6,
    "max_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
}))
"""


def _cores() -> list[str]:
    from linefollow_sim.robot.world import tick_core_available

    return ["python", "compiled"] if tick_core_available() else ["python"]


def _generated(tmp: Path, cols: int, rows: int, loops: float) -> Path:
    from linefollow_sim.track.generate import generate_mapping, write_maze_toml

    path = tmp / f"generated_{cols}x{rows}.toml"
    write_maze_toml(path, generate_mapping(cols, rows, loops, 1))
    return path


def _measured(
    argv: list[str], env: dict[str, str] | None = None, cwd: Path | None = None
) -> tuple[float, float, float, str]:
    """(wall s, CPU s, peak RSS MiB, stdout+stderr) of one child process, from its own
    resource usage (os.wait4: that child's, not every child's so far)."""
    with tempfile.TemporaryFile("w+") as out:
        t0 = time.perf_counter()
        proc = subprocess.Popen(argv, stdout=out, stderr=subprocess.STDOUT, env=env, cwd=cwd)
        _, status, usage = os.wait4(proc.pid, 0)
        wall = time.perf_counter() - t0
        proc.returncode = os.waitstatus_to_exitcode(status)
        out.seek(0)
        text = out.read()
    if proc.returncode not in (0, 1):
        raise SystemExit(f"bench: {' '.join(argv)} failed:\n{text}")
    return wall, usage.ru_utime + usage.ru_stime, usage.ru_maxrss / 1024, text


def _whole_run(maze: Path, core: str, out: Path) -> tuple[float, float, float, float, str]:
    """(wall s, CPU s, simulated s, peak RSS MiB, status) of one ``python -m
    linefollow_sim run --no-png`` process (as the script runs: its fast exit included). A
    run that ends without the goal (a large maze past mapping.max_points) is still a run
    of that many simulated seconds: its status is printed beside the figure."""
    env = dict(os.environ, **{CORE_ENV: core})
    argv = [sys.executable, "-m", "linefollow_sim", "run", str(maze), "--no-png", "--quiet"]
    # cwd: away from a source tree, whose package `-m` would run before PYTHONPATH's.
    wall, cpu, rss, _ = _measured(argv + ["--out", str(out)], env, cwd=out.parent)
    report = json.loads((out / "report.json").read_text())
    return wall, cpu, float(report["sim_time_s"]), rss, str(report["status"])


def bench_startup(repeat: int) -> None:
    print("== start-up: the interpreter, each import a run makes (cumulative ms), first tick ==")
    code = "import " + ", ".join(STARTUP_MODULES)
    best: dict[str, float] = {}
    bare = min(_measured([sys.executable, "-c", "pass"])[1] for _ in range(repeat))
    for _ in range(repeat):
        proc = subprocess.run(
            [sys.executable, "-X", "importtime", "-c", code], capture_output=True, text=True
        )
        for line in proc.stderr.splitlines():
            parts = [s.strip() for s in line.split("|")]
            if len(parts) == 3 and parts[2] in STARTUP_MODULES:
                ms = int(parts[1]) / 1000
                best[parts[2]] = min(best.get(parts[2], ms), ms)
    print(f"{'python -c pass (CPU)':<40} {bare * 1000:>8.1f}")
    for name in STARTUP_MODULES:  # each counted where it is first imported
        print(f"{'import ' + name:<40} {best.get(name, 0.0):>8.1f}")
    if shutil.which("valgrind") is not None:
        # The last two: what a mapping run imports after the command line, at its floor's
        # blur (OpenCV) and its report's map grading (networkx).
        for code in (
            "pass",
            "import numpy",
            "import numpy, pymunk",
            "import linefollow_sim.cli",
            "import linefollow_sim.cli, cv2",
            "import linefollow_sim.cli, cv2, networkx",
        ):
            argv = ["valgrind", "--tool=cachegrind", "--cache-sim=no"]
            argv += ["--cachegrind-out-file=/dev/null", sys.executable, "-c", code]
            proc = subprocess.run(
                argv, capture_output=True, text=True, env=dict(os.environ, **VALGRIND_ENV)
            )
            refs = [ln for ln in proc.stderr.splitlines() if "refs:" in ln]
            count = int(refs[-1].split()[-1].replace(",", "")) if refs else 0
            print(f"{'python -c ' + repr(code):<52} {count / 1e9:>6.3f} G instructions (valgrind)")
    # The child as the script sets its process up (numpy's OpenBLAS to one thread).
    env = dict(os.environ, OPENBLAS_NUM_THREADS=os.environ.get("OPENBLAS_NUM_THREADS", "1"))
    # The floor under the start-up: the interpreter and the libraries a mapping run needs
    # (numpy, pymunk, OpenCV for the blur, networkx for the grading), nothing of ours.
    libs = "import numpy, pymunk, cv2, networkx"
    wall, cpu = min(_measured([sys.executable, "-c", libs], env=env)[:2] for _ in range(repeat))
    print(f"{'python -c ' + repr(libs):<52} {wall:.3f} s wall, {cpu:.3f} CPU s (whole process)")
    for maze in ("paper_fig2.toml", "corners.toml"):
        runs = []
        for _ in range(repeat):
            _, cpu, _, text = _measured(
                [sys.executable, "-c", _FIRST_TICK, str(ROOT / "mazes" / maze)], env=env
            )
            imports, first = (float(v) for v in text.split()[-2:])
            runs.append((cpu, imports, first))
        cpu, imports, first = min(runs)
        print(
            f"{maze + ' to its first tick':<40} {cpu * 1000:>8.1f} CPU ms (imports "
            f"{imports * 1000:.0f} ms, maze + floor + world + firmware {first * 1000:.0f} ms)"
        )


def bench_process(repeat: int, quick: bool) -> None:
    print("== whole process: `linefollow-sim run MAZE --no-png` (start-up included) ==")
    print(
        f"{'maze':<28} {'core':<9} {'simulated s':>11} {'wall s':>7} {'x real time':>11} "
        f"{'CPU s':>6} {'x per CPU s':>11} {'peak RSS MiB':>12} status"
    )
    with tempfile.TemporaryDirectory() as tmp_s:
        tmp = Path(tmp_s)
        cases = [
            ("paper_fig2.toml", ROOT / "mazes" / "paper_fig2.toml"),
            ("generated 8x8, loops 0.3", _generated(tmp, 8, 8, 0.3)),
        ]
        if not quick:
            cases.append(("generated 24x24, loops 0.35", _generated(tmp, 24, 24, 0.35)))
        for name, maze in cases:
            for core in _cores():
                runs = [_whole_run(maze, core, tmp / "out") for _ in range(repeat)]
                wall, cpu = min(r[0] for r in runs), min(r[1] for r in runs)
                sim_s, rss = runs[0][2], min(r[3] for r in runs)
                print(
                    f"{name:<28} {core:<9} {sim_s:>11.1f} {wall:>7.2f} {sim_s / wall:>10.0f}x "
                    f"{cpu:>6.2f} {sim_s / cpu:>10.0f}x {rss:>12.0f} {runs[0][4]}",
                    flush=True,
                )


def bench_loop(repeat: int) -> None:
    from linefollow_sim.controller.mission import MissionParams
    from linefollow_sim.sim.loop import simulate
    from linefollow_sim.spec import FirmwareSpec, RunSpec
    from linefollow_sim.track import load_maze
    from linefollow_sim.track.generate import generate
    from linefollow_sim.track.raster import rasterise

    cases = [
        ("paper_fig2.toml, bang-bang", load_maze(ROOT / "mazes" / "paper_fig2.toml"), "bangbang"),
        ("paper_fig2.toml, pid", load_maze(ROOT / "mazes" / "paper_fig2.toml"), "pid"),
        ("generated 8x8 mapping, pid", generate(8, 8, 0.3, 1), "pid"),
    ]
    print("== in the loop (floor prebuilt; 1 ms physics step, 2 ms control tick) ==")
    print(f"{'run':<30} {'core':<9} {'simulated s':>11} {'us per tick':>11} {'x real time':>11}")
    for name, maze, follower in cases:
        floor = rasterise(maze)
        spec = RunSpec(maze, firmware=FirmwareSpec(params=MissionParams(follower=follower)))
        for core in _cores():
            os.environ[CORE_ENV] = core
            best = None
            for _ in range(repeat):
                r = simulate(spec, floor=floor)
                best = r.wall_time_s if best is None else min(best, r.wall_time_s)
            assert best is not None
            ticks = r.steps / 2
            print(
                f"{name:<30} {core:<9} {r.sim_time_s:>11.1f} {best / ticks * 1e6:>11.1f} "
                f"{r.sim_time_s / best:>10.0f}x",
                flush=True,
            )
        os.environ.pop(CORE_ENV, None)


def bench_instructions() -> None:
    """Instructions per control tick, valgrind's count: (long run - short run) / ticks."""
    print("== instructions per 2 ms control tick (valgrind cachegrind, floor prebuilt) ==")
    if shutil.which("valgrind") is None:
        print("valgrind not found (apt-get install valgrind): skipped")
        return
    print(f"{'run':<30} {'core':<9} {'ticks':>7} {'instructions per tick':>22}")
    for name, maze in (
        ("paper_fig2.toml, pid", ROOT / "mazes" / "paper_fig2.toml"),
        ("corners.toml, pid", ROOT / "mazes" / "corners.toml"),
    ):
        for core in _cores():
            counts = []
            for sim_s in (1.0, 5.0):
                argv = ["valgrind", "--tool=cachegrind", "--cache-sim=no"]
                argv += ["--cachegrind-out-file=/dev/null", sys.executable, "-c", _LOOP_CHILD]
                proc = subprocess.run(
                    argv + [str(maze), str(sim_s)],
                    capture_output=True,
                    text=True,
                    env=dict(os.environ, **VALGRIND_ENV, **{CORE_ENV: core}),
                )
                refs = [
                    ln for ln in proc.stderr.splitlines() if "I   refs:" in ln or "I refs:" in ln
                ]
                ticks = [ln for ln in proc.stdout.splitlines() if ln.startswith("TICKS ")]
                if not refs or not ticks:
                    raise SystemExit(f"bench: valgrind failed:\n{proc.stderr[-2000:]}")
                counts.append((int(refs[-1].split()[-1].replace(",", "")), int(ticks[-1][6:])))
            (i1, t1), (i2, t2) = counts
            print(f"{name:<30} {core:<9} {t2 - t1:>7} {(i2 - i1) / (t2 - t1):>22,.0f}", flush=True)
    # The whole process, as the script runs (OpenCV's worker threads may spin: +-a few %).
    with tempfile.TemporaryDirectory() as tmp_s:
        tmp = Path(tmp_s)
        for name, maze in (
            ("paper_fig2.toml", ROOT / "mazes" / "paper_fig2.toml"),
            ("generated 8x8, loops 0.3", _generated(tmp, 8, 8, 0.3)),
        ):
            argv = ["valgrind", "--tool=cachegrind", "--cache-sim=no"]
            argv += ["--cachegrind-out-file=/dev/null", sys.executable, "-m", "linefollow_sim"]
            argv += ["run", str(maze), "--no-png", "--quiet", "--out", str(tmp / "out")]
            env = dict(os.environ, **VALGRIND_ENV)
            proc = subprocess.run(argv, capture_output=True, text=True, cwd=tmp, env=env)
            refs = [ln for ln in proc.stderr.splitlines() if "refs:" in ln]
            count = int(refs[-1].split()[-1].replace(",", "")) if refs else 0
            print(f"whole run --no-png, {name:<24} {count / 1e9:>6.2f} G instructions", flush=True)


def _valgrind_run(argv: list[str], expect: str) -> tuple[int, str]:
    """(instructions, stdout) of ``python argv`` under cachegrind; its stdout must hold a
    line starting with ``expect`` (the child's figure)."""
    cmd = ["valgrind", "--tool=cachegrind", "--cache-sim=no", "--cachegrind-out-file=/dev/null"]
    env = dict(os.environ, **VALGRIND_ENV)
    proc = subprocess.run(cmd + [sys.executable, *argv], capture_output=True, text=True, env=env)
    refs = [ln for ln in proc.stderr.splitlines() if "I   refs:" in ln or "I refs:" in ln]
    if not refs or not any(ln.startswith(expect) for ln in proc.stdout.splitlines()):
        raise SystemExit(f"bench: valgrind failed:\n{proc.stderr[-2000:]}")
    return int(refs[-1].split()[-1].replace(",", "")), proc.stdout


def _valgrind_count(argv: list[str]) -> tuple[int, int]:
    """(instructions, TICKS printed) of ``python argv`` under cachegrind."""
    count, out = _valgrind_run(argv, "TICKS ")
    ticks = [ln for ln in out.splitlines() if ln.startswith("TICKS ")]
    return count, int(ticks[-1][6:])


def bench_glue() -> None:
    """A tick's instructions split: firmware step, the loop's glue with the tick core."""
    print("== where a tick goes (valgrind, compiled tick core, paper_fig2.toml, 1 s to 5 s;")
    print("   the whole run: to its end, less its first 0.01 s) ==")
    if shutil.which("valgrind") is None:
        print("valgrind not found (apt-get install valgrind): skipped")
        return
    maze = str(ROOT / "mazes" / "paper_fig2.toml")
    with tempfile.TemporaryDirectory() as tmp:
        rec = str(Path(tmp) / "ticks.pickle")
        subprocess.run([sys.executable, "-c", _GLUE_CHILD, "record", maze, "5", rec], check=True)
        for what, args in (
            ("whole tick, built-in firmware", [("loop", "1"), ("loop", "5")]),
            ("glue + tick core (replayed commands)", [("replay", "1"), ("replay", "5")]),
            ("the firmware's step", [("step1", "5"), ("step2", "5")]),
            # The whole run, its calibration sweep, junctions and fast run included: a run
            # to its end less a run of 0.01 s, 5 ticks (start-up and the end's work cancel).
            ("whole run, built-in firmware", [("loop", "0.01"), ("loop", "1800")]),
        ):
            counts = []
            for mode, sim_s in args:
                if mode == "loop":
                    counts.append(_valgrind_count(["-c", _LOOP_CHILD, maze, sim_s]))
                else:
                    counts.append(_valgrind_count(["-c", _GLUE_CHILD, mode, maze, sim_s, rec]))
            (i1, t1), (i2, t2) = counts
            print(f"{what:<40} {(i2 - i1) / (t2 - t1):>10,.0f} instructions per tick", flush=True)
        sweep = subprocess.run(
            [sys.executable, "-c", _GLUE_CHILD, "sweep", maze, "5", rec],
            capture_output=True,
            text=True,
            check=True,
        ).stdout.split()[-1]
        print(f"the whole run {t2:,} ticks; the calibration sweep its first {int(sweep):,}")


# For `breakdown`: (label, the compiled function whose inclusive count it is). Indented
# labels are parts of the line above them; the last line is what the loop does itself.
_PARTS = (
    ("whole tick (the loop's drive)", "CPyDef_loop____Run___drive"),
    ("  the link's tick, with the firmware's step", "CPyDef_instep___InProcessStep___step"),
    ("    the firmware's step (Mission.step)", "CPyDef_mission___Mission___step"),
    ("      the follow phase", "CPyDef_following___FollowPhase___step"),
    ("        the tape-end trace", "CPyDef_tape_end___TapeEndLocator___add"),
    ("        the line axis", "CPyDef_motion___LineAxis___add"),
    ("          the ring buffers' appends (both)", "CPyDef_window___RecentRows___append"),
    ("      the calibrate phase", "CPyDef_calibrate___CalibratePhase___step"),
    ("        the calibration's update", "CPyDef_calibration___SensorCalibration___update"),
    ("      the line sensor", "CPyDef_line_sensor___LineSensor___sense"),
    ("      odometry", "CPyDef_odometry___Odometry___update"),
    ("      the slew limit", "CPyDef_motion___SlewLimiter___limit"),
    ("  the tick core's C", "TickCore_tick"),
    ("    Chipmunk's steps", "cpSpaceStep"),
    ("  the log's rows", "CPyDef_runlog___RunLog___record"),
)


def _callgrind(maze: str, sim_s: str, tmp: Path) -> tuple[dict[str, int], int]:
    """Inclusive instructions per function of the compiled loop's drive, and the ticks."""
    out = tmp / f"callgrind.{sim_s}"
    cmd = ["valgrind", "--tool=callgrind", "--toggle-collect=*Run___drive*"]
    cmd += [f"--callgrind-out-file={out}", sys.executable, "-c", _LOOP_CHILD, maze, sim_s]
    env = dict(os.environ, **VALGRIND_ENV)
    proc = subprocess.run(cmd, capture_output=True, text=True, env=env)
    ticks = [ln for ln in proc.stdout.splitlines() if ln.startswith("TICKS ")]
    if proc.returncode != 0 or not ticks:
        raise SystemExit(f"bench: callgrind failed:\n{proc.stderr[-2000:]}")
    text = subprocess.run(
        ["callgrind_annotate", "--inclusive=yes", "--threshold=100", str(out)],
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    counts: dict[str, int] = {}
    for line in text.splitlines():
        head, _, rest = line.strip().partition(" ")
        name = rest.split(" [")[0].rsplit(":", 1)[-1]
        if head[:1].isdigit() and "(" in rest:
            ir = int(head.replace(",", ""))
            counts[name] = max(counts.get(name, 0), ir)  # the function's own file's entry
    return counts, int(ticks[-1][6:])


def bench_breakdown() -> None:
    """The tick's parts, from callgrind: instructions per tick of each (see _PARTS)."""
    print("== the tick's parts (callgrind, compiled tick core, paper_fig2.toml, 1 s to 5 s) ==")
    if shutil.which("valgrind") is None or shutil.which("callgrind_annotate") is None:
        print("valgrind's callgrind_annotate not found (apt-get install valgrind): skipped")
        return
    from linefollow_sim.controller_build import controller_build

    if controller_build() != "compiled":
        print("the loop is not compiled here (the parts are the compiled build's): skipped")
        return
    maze = str(ROOT / "mazes" / "paper_fig2.toml")
    with tempfile.TemporaryDirectory() as tmp:
        (c1, t1), (c5, t5) = (_callgrind(maze, s, Path(tmp)) for s in ("1", "5"))
    per = {fn: (c5.get(fn, 0) - c1.get(fn, 0)) / (t5 - t1) for _, fn in _PARTS}
    for label, fn in _PARTS:
        print(f"{label:<48} {per[fn]:>8,.0f} instructions per tick")
    top = [fn for label, fn in _PARTS if len(label) - len(label.lstrip()) == 2]
    own = per[_PARTS[0][1]] - sum(per[fn] for fn in top)
    print(f"{'  the loop itself (the rest)':<48} {own:>8,.0f} instructions per tick")


def bench_wall(repeat: int) -> None:
    """The cost of the process wall per tick: one firmware in process and behind it."""
    from linefollow_sim.sim.loop import simulate
    from linefollow_sim.spec import FirmwareSpec, RunSpec
    from linefollow_sim.track import load_maze
    from linefollow_sim.track.raster import rasterise

    maze = load_maze(ROOT / "mazes" / "corners.toml")
    floor = rasterise(maze)
    ref = f"{ROOT / 'examples' / 'line_follower.py'}:LineFollower"
    print("== firmware behind the wall (examples/line_follower.py on corners.toml) ==")
    print(
        f"{'isolation':<12} {'ticks':>7} {'wall s':>8} {'us per tick':>11} {'of which start s':>16}"
    )
    base = None
    for isolation in ("in-process", "process"):
        spec = RunSpec(maze, firmware=FirmwareSpec(ref, isolation=isolation))
        best = start = None
        for _ in range(repeat):
            r = simulate(spec, floor=floor)
            best = r.wall_time_s if best is None else min(best, r.wall_time_s)
            t0 = time.perf_counter()
            short = simulate(spec.replace(sim=spec.sim.__class__(max_time_s=0.01)), floor=floor)
            s = time.perf_counter() - t0
            start = s if start is None else min(start, s)
            assert short.steps <= 12
        assert best is not None and start is not None
        ticks = r.steps // 2
        per_tick = (best - start) / ticks * 1e6
        print(
            f"{isolation:<12} {ticks:>7} {best:>8.3f} {per_tick:>11.1f} {start:>16.3f}", flush=True
        )
        if base is None:
            base = per_tick
        else:
            print(f"the wall's cost: {per_tick - base:.1f} us per tick, {start:.3f} s to start")


def bench_big() -> None:
    """The 60x60 maze, whole: generated by the CLI, run in a fresh process."""
    print("== a generated 60x60 maze, loops 0.35, seed 1 (whole process, raster budget 2500 MB) ==")
    with tempfile.TemporaryDirectory() as tmp:
        maze = Path(tmp) / "generated_60x60.toml"
        gen = [sys.executable, "-m", "linefollow_sim", "generate", "--cols", "60", "--rows", "60"]
        gen += ["--loops", "0.35", "--seed", "1", "-o", str(maze)]
        subprocess.run(gen, check=True, capture_output=True, cwd=tmp)
        wall, cpu, rss, text = _measured([sys.executable, "-c", _BIG_CHILD, str(maze), "2500"])
    got = json.loads(text.splitlines()[-1])
    print(
        f"{got['points']} points; {got['status']} after {got['sim_s']:.1f} simulated s "
        f"({got['reason'] or 'ok'})"
    )
    print(
        f"wall {wall:.1f} s ({got['sim_s'] / wall:.0f}x real time), CPU {cpu:.1f} s "
        f"({got['sim_s'] / cpu:.0f}x), of which the loop {got['loop_wall_s']:.1f} s; "
        f"peak RSS {rss:.0f} MiB"
    )


def bench_batch(seeds: int) -> None:
    from linefollow_sim import batch
    from linefollow_sim.track import load_maze

    # The maze files (the race circuit is an image track: nothing to map on it).
    mazes = [p for p in sorted((ROOT / "mazes").glob("*.toml")) if load_maze(p).graph_known]
    jobs = batch.make_jobs(mazes, seeds, [])
    print(f"== batch over the {len(mazes)} bundled maze files x {seeds} seeds ==")
    rates = {}
    for workers in (1, 2):
        with tempfile.TemporaryDirectory() as tmp:
            c0 = _cpu_s()
            t0 = time.perf_counter()
            rows = batch.run_batch(jobs, Path(tmp), workers=workers, progress=False)
            wall = time.perf_counter() - t0
            cpu = _cpu_s() - c0  # the parent's and its (reaped) workers'
        robot_s = sum(float(r.get("sim_time_s") or 0) for r in rows)
        rates[workers] = robot_s / wall
        ok = sum(r.get("status") == "ok" for r in rows)
        print(
            f"{workers} worker(s): {len(rows)} runs ({ok} ok), {robot_s:.0f} robot-s in "
            f"{wall:.1f} s -> {rates[workers]:.0f} robot-seconds per wall second; "
            f"{cpu:.1f} CPU s -> {robot_s / cpu:.0f} per CPU second",
            flush=True,
        )
    print(f"2 workers / 1 worker: {rates[2] / rates[1]:.2f}x")


def bench_sweep(repeat: int) -> None:
    """The bundled mazes' sweep (docs/robustness.md's), whole process: every bundled maze
    file (the circuit too) x seeds 0-15 x the three followers, 2 workers."""
    cmd = [sys.executable, "-m", "linefollow_sim", "batch", str(ROOT / "mazes"), "--seeds"]
    cmd += ["16", "--set", "controller.follower=pid,bangbang,paper", "--workers", "2"]
    print("== the bundled sweep: mazes/ x 16 seeds x 3 followers, 2 workers, whole process ==")
    best = None
    for _ in range(repeat):
        with tempfile.TemporaryDirectory() as tmp:
            c0, t0 = _cpu_s(), time.perf_counter()
            subprocess.run([*cmd, "--no-progress", "--out", tmp], check=True, capture_output=True)
            wall, cpu = time.perf_counter() - t0, _cpu_s() - c0
            rows = json.loads((Path(tmp) / "summary.json").read_text())["runs"]
        robot_s = sum(float(r.get("sim_time_s") or 0) for r in rows)
        ok = sum(r.get("status") == "ok" for r in rows)
        if best is None or wall < best[0]:
            best = (wall, cpu, robot_s, ok, len(rows))
    wall, cpu, robot_s, ok, n = best
    print(
        f"{n} runs ({ok} ok), {robot_s:.0f} robot-s in {wall:.1f} s -> {robot_s / wall:.0f} "
        f"robot-seconds per wall second; {cpu:.1f} CPU s -> {robot_s / cpu:.0f} per CPU second",
        flush=True,
    )


# For `batchcount`: the batch of `batch` (3 seeds) with argv[1] workers, in this process.
_BATCH_CHILD = r"""
import sys, tempfile
from pathlib import Path
from linefollow_sim import batch
from linefollow_sim.track import load_maze
mazes = [p for p in sorted(Path(sys.argv[2]).glob("*.toml")) if load_maze(p).graph_known]
jobs = batch.make_jobs(mazes, 3, [])
with tempfile.TemporaryDirectory() as tmp:
    rows = batch.run_batch(jobs, Path(tmp), workers=int(sys.argv[1]), progress=False)
print("ROBOT_S", sum(float(r.get("sim_time_s") or 0) for r in rows))
"""


def bench_batchcount() -> None:
    """The batch's instructions, parent and workers (valgrind follows the forks)."""
    print("== batch over the bundled maze files x 3 seeds, 2 workers, under valgrind ==")
    if shutil.which("valgrind") is None:
        print("valgrind not found (apt-get install valgrind): skipped")
        return
    with tempfile.TemporaryDirectory() as tmp:
        cmd = ["valgrind", "--tool=cachegrind", "--cache-sim=no", "--trace-children=yes"]
        cmd += [f"--cachegrind-out-file={tmp}/cg.%p", sys.executable, "-c", _BATCH_CHILD]
        env = dict(os.environ, **VALGRIND_ENV)
        proc = subprocess.run(
            [*cmd, "2", str(ROOT / "mazes")], capture_output=True, text=True, env=env
        )
        robot = [ln for ln in proc.stdout.splitlines() if ln.startswith("ROBOT_S ")]
        files = list(Path(tmp).glob("cg.*"))
        total = 0
        for f in files:
            for line in f.read_text().splitlines():
                if line.startswith("summary:"):
                    total += int(line.split()[1])
    if not robot or not total:
        raise SystemExit(f"bench: valgrind failed:\n{proc.stderr[-2000:]}")
    robot_s = float(robot[-1].split()[1])
    print(
        f"{len(files)} processes: {total / 1e9:.2f} G instructions for {robot_s:.0f} robot-s, "
        f"{total / robot_s / 1e6:.1f} M instructions per robot-second"
    )


# For `sweepcount`: the sweep's jobs of one seed in this process, one at a time (argv[1]:
# 0 runs only the first, the warm-up both counts share).
_SWEEP_CHILD = r"""
import sys
from pathlib import Path
from linefollow_sim import batch
mazes = batch.expand_mazes([Path(sys.argv[2])])
sets = batch.parse_sets(["controller.follower=pid,bangbang,paper"])
jobs = batch.make_jobs(mazes, 1, sets)
batch._preload(jobs)
batch.run_jobs(jobs[:1])
rows = batch.run_jobs(jobs) if sys.argv[1] == "1" else []
print("ROBOT_S", sum(float(r.get("sim_time_s") or 0) for r in rows), len(rows))
"""


def bench_sweepcount() -> None:
    """The sweep's jobs' instructions per robot-second, start-up and floors aside: every
    bundled maze file x seed 0 x the three followers in one process (each maze's floor
    kept, as a worker does), less the same process running only its warm-up job."""
    print("== the sweep's jobs, seed 0 x 3 followers x mazes/, one process, under valgrind ==")
    if shutil.which("valgrind") is None:
        print("valgrind not found (apt-get install valgrind): skipped")
        return
    warm, _ = _valgrind_run(["-c", _SWEEP_CHILD, "0", str(ROOT / "mazes")], "ROBOT_S ")
    whole, out = _valgrind_run(["-c", _SWEEP_CHILD, "1", str(ROOT / "mazes")], "ROBOT_S ")
    line = [ln for ln in out.splitlines() if ln.startswith("ROBOT_S ")][-1].split()
    robot_s, runs = float(line[1]), int(line[2])
    jobs = whole - warm
    print(
        f"{runs} runs, {robot_s:.0f} robot-s: {jobs / 1e9:.2f} G instructions, "
        f"{jobs / robot_s / 1e6:.2f} M per robot-second"
    )


def _cpu_s() -> float:
    """CPU seconds of this process and its waited-for children so far."""
    me, kids = (
        resource.getrusage(resource.RUSAGE_SELF),
        resource.getrusage(resource.RUSAGE_CHILDREN),
    )
    return me.ru_utime + me.ru_stime + kids.ru_utime + kids.ru_stime


def bench_scaling(quick: bool) -> None:
    print("== scaling with maze size (mapping, one fresh process each) ==")
    print(
        f"{'target':>6} {'junct':>6} {'points':>6} {'sim s':>7} {'wall s':>7} "
        f"{'k steps/s':>9} {'raster Mpx':>10} {'max RSS MB':>10} status"
    )
    for target, (cols, rows, loops) in SIZES.items():
        if quick and target > 30:
            continue
        out = subprocess.run(
            [sys.executable, "-c", _SCALING_CHILD, str(cols), str(rows), str(loops)],
            capture_output=True,
            text=True,
            check=True,
        )
        d = json.loads(out.stdout.strip().splitlines()[-1])
        print(
            f"{target:>6} {d['junctions']:>6} {d['points']:>6} {d['sim_s']:>7.0f} "
            f"{d['wall_s']:>7.1f} {d['steps_per_s'] / 1000:>9.0f} {d['raster_mpx']:>10.1f} "
            f"{d['max_rss_mb']:>10.0f} {d['status']}",
            flush=True,
        )


def bench_validate(repeat: int) -> None:
    from linefollow_sim.track import load_maze

    with tempfile.TemporaryDirectory() as tmp:
        path = _generated(Path(tmp), 60, 60, 0.3)
        best = None
        for _ in range(repeat):
            t0 = time.perf_counter()
            maze = load_maze(path)
            wall = time.perf_counter() - t0
            best = wall if best is None else min(best, wall)
    print(
        f"== validation: generated 60x60 maze ({len(maze.points)} points, "
        f"{len(maze.edges)} edges) loaded and checked in {best:.3f} s =="
    )


def _comb_text(n: int) -> str:
    """A v2 maze: n T junctions 40 cm apart, each with a 15 cm curve up to a dead end."""
    points = {"S": (-20, 0)}
    edges, curves = [["S", "J0"]], []
    for i in range(n):
        points[f"J{i}"], points[f"D{i}"] = (40 * i, 0), (40 * i + 15, 15)
        curves.append([f"J{i}", f"D{i}", "north", "east"])
        if i:
            edges.append([f"J{i - 1}", f"J{i}"])
    points["F"] = (40 * n, 0)
    edges.append([f"J{n - 1}", "F"])
    lines = ["version = 2", f'name = "comb{n}"', 'start = "S"', 'goal = "F"']
    lines += [f"edges = {json.dumps(edges)}", f"curves = {json.dumps(curves)}", "[points]"]
    return "\n".join(lines + [f"{k} = [{x}, {y}]" for k, (x, y) in points.items()]) + "\n"


def _best(repeat: int, work) -> float:
    best = None
    for _ in range(repeat):
        t0 = time.perf_counter()
        work()
        wall = time.perf_counter() - t0
        best = wall if best is None else min(best, wall)
    return best or 0.0


def bench_curves(repeat: int) -> None:
    from linefollow_sim.track import load_maze

    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "comb100.toml"
        path.write_text(_comb_text(100))
        best = _best(repeat, lambda: load_maze(path))
    print(f"== curves: a v2 maze of 100 curves loaded and checked in {best:.3f} s ==")


PATCHES_MAZE = """name = "long"
start = "S"
goal = "F"
edges = [["S", "A"], ["A", "F"]]
[points]
S = [0, 0]
A = [1000, 0]
F = [1000, 50]
[imperfections]
patches_per_m2 = 100
"""


def bench_patches(repeat: int) -> None:
    from linefollow_sim.robot.params import RobotParams
    from linefollow_sim.track import load_maze
    from linefollow_sim.track.raster import rasterise

    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "long.toml"
        path.write_text(PATCHES_MAZE)
        maze = load_maze(path)
        sigma = RobotParams().ir.footprint_sigma_m
        floor = rasterise(maze)
        best = _best(repeat, lambda: rasterise(maze).blurred(sigma))
    print(
        f"== patches: 10 m maze, {len(floor.patches)} patches over "
        f"{floor.coverage.size / 1e6:.1f} Mpx: floor built in {best:.2f} s =="
    )


def _header() -> str:
    """What was measured: the package, its builds, the commit (and whether it is clean)."""
    from linefollow_sim import __version__
    from linefollow_sim.controller_build import controller_build

    git = ["git", "-C", str(ROOT)]
    rev = subprocess.run(git + ["rev-parse", "--short", "HEAD"], capture_output=True, text=True)
    dirty = subprocess.run(git + ["status", "--porcelain", "-uno"], capture_output=True, text=True)
    commit = rev.stdout.strip() or "unknown"
    if dirty.stdout.strip():
        commit += " with uncommitted changes"
    return (
        f"linefollow-sim {__version__}, commit {commit}; {controller_build()} controller; "
        f"tick cores: {', '.join(_cores())}; {os.cpu_count()} CPUs, load average "
        f"{os.getloadavg()[0]:.1f}"
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--only",
        default="startup,process,loop,instructions,glue,breakdown,wall,big,batch,sweep,scaling,"
        "validate,curves,patches",
    )
    ap.add_argument("--quick", action="store_true", help="one repeat, small mazes only")
    ap.add_argument("--repeat", type=int, default=3, help="runs per figure (the best is shown)")
    args = ap.parse_args()
    repeat = 1 if args.quick else args.repeat
    parts = args.only.split(",")
    print(_header(), flush=True)
    if "startup" in parts:
        bench_startup(repeat)
    if "process" in parts:
        bench_process(repeat, args.quick)
    if "loop" in parts:
        bench_loop(repeat)
    if "instructions" in parts:
        bench_instructions()
    if "glue" in parts:
        bench_glue()
    if "breakdown" in parts:
        bench_breakdown()
    if "wall" in parts:
        bench_wall(repeat)
    if "big" in parts:
        bench_big()
    if "batch" in parts:
        bench_batch(1 if args.quick else 3)
    if "sweep" in parts:
        bench_sweep(1 if args.quick else repeat)
    if "batchcount" in parts:
        bench_batchcount()
    if "sweepcount" in parts:
        bench_sweepcount()
    if "scaling" in parts:
        bench_scaling(args.quick)
    if "validate" in parts:
        bench_validate(repeat)
    if "curves" in parts:
        bench_curves(repeat)
    if "patches" in parts:
        bench_patches(repeat)


if __name__ == "__main__":
    main()
