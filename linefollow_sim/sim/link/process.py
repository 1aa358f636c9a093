"""A firmware in a process of its own, behind the wall: frames and commands over pipes.

The child speaks :mod:`linefollow_sim.wire.protocol` on its standard input and output
(a Python firmware through :mod:`linefollow_sim.wire.host`; any program with ``cmd:``).
It starts in a session of its own, confined (:func:`linefollow_sim.wire.host.confine`),
and while it lives the simulator's process is not dumpable, so nothing of the
simulator's memory (the maze, the true pose, the grader) is within its reach.

Every wait has a budget: the constructor (until the ready message), each tick (from the
frame written to the command read), the report. Over budget, the child's whole process
group is killed and the run ends ``firmware_timeout``; a child that exits, dies on a
signal or writes what the protocol does not allow ends it ``firmware_error``, with its
exit status and the last of what it wrote on standard error.
"""

from __future__ import annotations

import contextlib
import os
import select
import signal
import struct
import subprocess
import sys
import threading
import time
from collections import deque
from typing import Any

from linefollow_sim.controller.vocab import FIRMWARE_TIMEOUT
from linefollow_sim.sim.link.base import FirmwareFault, Link, check_duties
from linefollow_sim.sim.link.payload import (
    WallError,
    parse_json,
    pose_value,
    report_from_json,
    text_member,
)
from linefollow_sim.wire import protocol as P

STDERR_KEEP = 8192  # bytes of the child's standard error kept for the report
KILL_ROUNDS = 200  # killpg rounds (a fork bomb's children are killed as they appear)
PR_GET_DUMPABLE, PR_SET_DUMPABLE = 3, 4


class _StderrTail:
    """Drains a pipe on a thread (a child that floods it never blocks); keeps the tail."""

    def __init__(self, pipe: Any) -> None:
        self._pipe = pipe
        self._tail: deque[bytes] = deque()
        self._kept = 0
        self.total = 0
        self._thread = threading.Thread(target=self._drain, daemon=True)
        self._thread.start()

    def _drain(self) -> None:
        fd = self._pipe.fileno()
        while True:
            try:
                chunk = os.read(fd, 65536)
            except OSError:
                return
            if not chunk:
                return
            self.total += len(chunk)
            self._tail.append(chunk)
            self._kept += len(chunk)
            while self._kept - len(self._tail[0]) >= STDERR_KEEP:
                self._kept -= len(self._tail.popleft())

    def ended(self, wait_s: float) -> bool:
        """Whether the pipe has reached its end (no process holds its write end)."""
        self._thread.join(wait_s)
        return not self._thread.is_alive()

    def text(self, wait_s: float = 0.2, marker: bool = True) -> str:
        """The tail as text; ``marker``: headed by how many bytes came before it."""
        self._thread.join(wait_s)
        data = b"".join(self._tail)[-STDERR_KEEP:]
        text = data.decode("utf-8", "replace").strip()
        if marker and self.total > len(data):
            text = f"[... {self.total - len(data)} earlier bytes]\n" + text
        return text


class _NotDumpable:
    """Linux: this process is not dumpable while a child lives (no /proc/PID/mem, no
    ptrace for a process without CAP_SYS_PTRACE); the old setting comes back after."""

    def __init__(self) -> None:
        self._libc: Any = None
        self._old = 1
        if sys.platform.startswith("linux"):
            try:
                import ctypes

                self._libc = ctypes.CDLL(None, use_errno=True)
                self._old = self._libc.prctl(PR_GET_DUMPABLE, 0, 0, 0, 0)
                self._libc.prctl(PR_SET_DUMPABLE, 0, 0, 0, 0)
            except (OSError, AttributeError):
                self._libc = None

    def restore(self) -> None:
        if self._libc is not None and self._old > 0:
            self._libc.prctl(PR_SET_DUMPABLE, self._old, 0, 0, 0)
            self._libc = None


def _pipe_names(pipes: tuple[Any, ...]) -> set[str]:
    """``pipe:[inode]`` of each open pipe, as ``/proc/PID/fd`` links name them."""
    names = set()
    for pipe in pipes:
        try:
            if pipe is not None and not pipe.closed:
                names.add(f"pipe:[{os.fstat(pipe.fileno()).st_ino}]")
        except (OSError, ValueError):
            pass
    return names


def _holders(names: set[str]) -> list[int]:
    """Processes other than this one holding one of the pipes ``names`` (Linux /proc)."""
    me, found = os.getpid(), []
    try:
        pids = [int(p) for p in os.listdir("/proc") if p.isdigit()]
    except OSError:
        return []
    for pid in pids:
        if pid == me:
            continue
        try:
            fds = os.listdir(f"/proc/{pid}/fd")
            if any(os.readlink(f"/proc/{pid}/fd/{fd}") in names for fd in fds):
                found.append(pid)
        except OSError:
            continue  # gone, or not ours to look at
    return found


def _end_holders(names: set[str], tail: _StderrTail) -> None:
    """Kill what still holds the firmware's pipes once its process group is dead: a
    process that left the group (setsid) would otherwise live on, and keep the stderr
    thread and descriptors of this process with it. Nothing to do (no /proc scan) when
    the stderr pipe has reached its end."""
    for _ in range(KILL_ROUNDS):
        if tail.ended(0.05):
            return
        pids = _holders(names)
        if not pids:
            return
        for pid in pids:
            with contextlib.suppress(ProcessLookupError, PermissionError):
                os.kill(pid, signal.SIGKILL)


class ProcessLink(Link):
    """One child process per run; see the module docstring."""

    transport = "process"

    def __init__(
        self,
        argv: list[str],
        hello: bytes,
        sensor_count: int,
        tick_budget_s: float,
        start_budget_s: float,
        env: dict[str, str] | None = None,
    ) -> None:
        self.argv = argv
        self.tick_budget_s = tick_budget_s
        self.start_budget_s = start_budget_s
        self._frame = struct.Struct(P.frame_format(sensor_count))
        self._kind_head = struct.pack("<I", self._frame.size + 1) + P.FRAME
        self._buf = bytearray()
        self._tick = 0
        self.name = os.path.basename(argv[-1]) if argv else "firmware"
        self.exit_code: int | None = None
        self._guard = _NotDumpable()
        try:
            self.proc = subprocess.Popen(
                argv,
                stdin=subprocess.PIPE,
                stdout=subprocess.PIPE,
                stderr=subprocess.PIPE,
                start_new_session=True,
                close_fds=True,
                env=env,
            )
        except OSError as exc:
            self._guard.restore()
            raise FirmwareFault(f"cannot start the firmware {argv[0]!r}: {exc}") from None
        self._in = self.proc.stdin.fileno()  # type: ignore[union-attr]
        self._out = self.proc.stdout.fileno()  # type: ignore[union-attr]
        os.set_blocking(self._in, False)
        os.set_blocking(self._out, False)
        self._stderr = _StderrTail(self.proc.stderr)
        self._poll_in = select.poll()
        self._poll_in.register(self._out, select.POLLIN)
        self._poll_out = select.poll()
        self._poll_out.register(self._in, select.POLLOUT)
        self._handshake(hello)

    # -- the stream ------------------------------------------------------------------

    def _died(self, what: str) -> FirmwareFault:
        """The stream ended: the child exited (or closed its end, and is ended now)."""
        try:
            code = self.proc.wait(timeout=1.0)
            how = f"was killed by signal {-code}" if code < 0 else f"exited with status {code}"
        except subprocess.TimeoutExpired:
            self.close()
            how = "closed the protocol's stream"
        self.exit_code = self.proc.returncode
        return FirmwareFault(f"the firmware process {how} ({what})", detail=self._stderr.text())

    def _over(self, what: str, budget_s: float) -> FirmwareFault:
        self.close()
        return FirmwareFault(
            f"the firmware gave no answer within its budget of {budget_s * 1000:g} ms ({what})",
            status=FIRMWARE_TIMEOUT,
            detail=self._stderr.text(),
        )

    def _write(self, data: bytes, deadline: float, what: str, budget_s: float) -> None:
        view = memoryview(data)
        while view:
            try:
                view = view[os.write(self._in, view) :]
                continue
            except BlockingIOError:
                pass
            except BrokenPipeError:
                raise self._died(what) from None
            left = deadline - time.monotonic()
            if left <= 0 or not self._poll_out.poll(left * 1000):
                raise self._over(what, budget_s)

    def _read(self, deadline: float, what: str, budget_s: float) -> tuple[bytes, bytes]:
        buf = self._buf
        while True:
            if len(buf) >= 4:
                (n,) = struct.unpack_from("<I", buf, 0)
                if n < 1 or n > P.MAX_MESSAGE + 1:
                    raise FirmwareFault(
                        f"protocol: a message of {n} bytes {what} (did the firmware write "
                        "text to its standard output?)",
                        detail=self._stderr.text(),
                    )
                if len(buf) >= 4 + n:
                    kind, body = bytes(buf[4:5]), bytes(buf[5 : 4 + n])
                    del buf[: 4 + n]
                    return kind, body
            left = deadline - time.monotonic()
            if left <= 0 or not self._poll_in.poll(max(left * 1000, 0)):
                if self.proc.poll() is not None:
                    raise self._died(what)
                raise self._over(what, budget_s)
            try:
                chunk = os.read(self._out, 1 << 16)
            except BlockingIOError:
                continue
            if not chunk:
                raise self._died(what)
            buf += chunk

    def _expect(self, kind: bytes, body: bytes, want: bytes, what: str) -> bytes:
        if kind == P.ERROR:
            text = body.decode("utf-8", "replace")
            head, _, rest = text.partition("\n")
            raise FirmwareFault(
                f"{head.strip()[:500] or 'the firmware failed'} ({what})",
                detail=(rest[-STDERR_KEEP:] + "\n" + self._stderr.text()).strip(),
            )
        if kind != want:
            raise FirmwareFault(f"protocol: message kind {kind!r} {what}, expected {want!r}")
        return body

    def _handshake(self, hello: bytes) -> None:
        what = "while starting"
        deadline = time.monotonic() + self.start_budget_s
        try:
            self._write(hello, deadline, what, self.start_budget_s)
            body = self._expect(*self._read(deadline, what, self.start_budget_s), P.READY, what)
            info = parse_json(P.unpack_ready(body), "the ready message")
            name = info.get("name") if isinstance(info, dict) else None
            if isinstance(name, str) and name:
                self.name = text_member("name", name)
        except (P.ProtocolError, ValueError, WallError) as exc:
            self.close()
            raise FirmwareFault(f"protocol: {exc}") from None
        except FirmwareFault:
            self.close()
            raise

    # -- the link ----------------------------------------------------------------------

    def step(
        self, t_s: float, ir: tuple[int, ...], left: int, right: int, button: bool, log: bool
    ) -> tuple[float, float]:
        tick = self._tick
        self._tick = tick + 1
        flags = (P.BUTTON if button else 0) | (P.WANT_POSE if log else 0)
        what = f"at tick {tick}, t = {t_s:.3f} s"
        deadline = time.monotonic() + self.tick_budget_s
        try:
            frame = self._frame.pack(tick, t_s, left, right, flags, *ir)
        except struct.error as exc:
            raise FirmwareFault(f"a frame does not fit the protocol {what}: {exc}") from None
        self._write(self._kind_head + frame, deadline, what, self.tick_budget_s)
        kind, body = self._read(deadline, what, self.tick_budget_s)
        body = self._expect(kind, body, P.COMMAND, what)
        try:
            echo, l_duty, r_duty, cflags, pose, state = P.unpack_command(body)
            if echo != tick:
                raise P.ProtocolError(f"the command answers tick {echo}, not {tick}")
            check_duties(l_duty, r_duty)
            self.done = bool(cflags & P.DONE)
            self.waiting = bool(cflags & P.WAITING)
            if pose is not None:
                self.pose = pose_value(pose)
            if state is not None:
                self._state(state)
        except (P.ProtocolError, WallError, FirmwareFault) as exc:
            raise FirmwareFault(f"the firmware broke the protocol {what}: {exc}") from None
        return l_duty, r_duty

    def _state(self, text: bytes) -> None:
        if len(text) > 4 * (P.MAX_SENSORS + 4096):
            raise WallError(f"a state of {len(text)} bytes")
        state = parse_json(text, "the state")
        if not isinstance(state, dict):
            raise WallError("the state is not a JSON object")
        for key, value in state.items():
            if key not in ("stage", "phase", "status", "reason"):
                raise WallError(f"unknown state member {key!r:.40}")
            value = text_member(key, value)
            if key == "stage":
                self.has_stage = True
                if value != self.stage:
                    self.new_stage(value)
            else:
                setattr(self, key, value)

    def finish(self) -> dict[str, Any]:
        what = "at the end of the run, for its report"
        deadline = time.monotonic() + self.start_budget_s
        self._write(P.message(P.END, b""), deadline, what, self.start_budget_s)
        kind, body = self._read(deadline, what, self.start_budget_s)
        body = self._expect(kind, body, P.REPORT, what)
        try:
            return report_from_json(body)
        except WallError as exc:
            raise FirmwareFault(str(exc)) from None

    def output(self) -> tuple[int, str] | None:
        return self._stderr.total, self._stderr.text(0.2, marker=False)

    def close(self) -> None:
        """Kill the child's whole process group, whatever it is doing, and reap it."""
        proc = self.proc if hasattr(self, "proc") else None
        if proc is not None:
            for _ in range(KILL_ROUNDS):
                try:
                    os.killpg(proc.pid, signal.SIGKILL)
                except (ProcessLookupError, PermissionError):
                    break
                if proc.poll() is None:
                    time.sleep(0.001)
                else:
                    time.sleep(0.0005)
            if proc.poll() is None:
                proc.wait()
            if self.exit_code is None:
                self.exit_code = proc.returncode
            _end_holders(_pipe_names((proc.stdin, proc.stdout, proc.stderr)), self._stderr)
            pipes: tuple[Any, ...] = (proc.stdin, proc.stdout)
            if self._stderr.ended(0.0):
                pipes += (proc.stderr,)  # the drain thread is done with it
            for pipe in pipes:
                try:
                    if pipe is not None:
                        pipe.close()
                except OSError:
                    pass
        self._guard.restore()
