"""``check_controller``: does a firmware keep the run contract? (like Gymnasium's check_env)

Builds the firmware (from its class, with a nominal :class:`RobotGeometry`), feeds it a
few hundred synthetic frames (the line under the middle of the array, the wheels turning
slowly) and checks what comes back: ``step`` returns two numbers within -1..1 (not NaN),
``done`` is True or False, the optional members have the documented types, ``report()``
returns a dict. Returns the problems found, in words; an empty list means none.

Plain Python: it runs on the robot too (MicroPython), before the firmware drives.
"""

from linefollow_sim.controller.contract import Frame, RobotGeometry

_TEXT_MEMBERS = ("stage", "status", "reason", "phase")


def _number(v: object) -> bool:
    return v is not True and v is not False and isinstance(v, (int, float))


def _synthetic_frames(geometry: RobotGeometry, ticks: int, period_s: float) -> list:
    """The line under the middle of the array, the wheels creeping forward."""
    n = geometry.sensor_count
    dark = geometry.adc_max * 9 // 10
    light = geometry.adc_max // 10
    mid = (n - 1) / 2
    raw = tuple(dark if abs(i - mid) < 1 else light for i in range(n))
    frames = []
    for k in range(ticks):
        frames.append(Frame(k * period_s, raw, k // 4, k // 4, False))
    return frames


def check_controller(
    firmware: object,
    geometry: RobotGeometry | None = None,
    ticks: int = 300,
    period_s: float = 0.002,
) -> list:
    """Problems with ``firmware`` (a class, built with ``geometry``, or a fresh instance)."""
    geometry = geometry if geometry is not None else RobotGeometry()
    problems: list = []
    if isinstance(firmware, type):
        try:
            fw = firmware(geometry)
        except Exception as exc:
            return [f"{firmware.__name__}(geometry) raised {type(exc).__name__}: {exc}"]
    else:
        fw = firmware
    name = type(fw).__name__
    step = getattr(fw, "step", None)
    if step is None or not callable(step):
        return [f"{name} has no step(frame) method"]
    if not hasattr(fw, "done"):
        problems.append(f"{name} has no 'done' attribute (True once it has stopped for good)")
    for k, frame in enumerate(_synthetic_frames(geometry, ticks, period_s)):
        try:
            cmd = step(frame)
        except Exception as exc:
            problems.append(f"{name}.step raised {type(exc).__name__} at tick {k}: {exc}")
            break
        try:
            left, right = cmd
        except (TypeError, ValueError):
            problems.append(f"{name}.step must return (left_duty, right_duty), got {cmd!r}")
            break
        bad = [v for v in (left, right) if not _number(v) or not -1.0 <= v <= 1.0]
        if bad:
            problems.append(
                f"{name}.step returned {cmd!r} at tick {k}: duties are numbers within -1..1"
            )
            break
        done = getattr(fw, "done", False)
        if done is not True and done is not False:
            problems.append(f"{name}.done must be True or False, got {done!r}")
            break
        if done:
            break
    for member in _TEXT_MEMBERS:
        if hasattr(fw, member) and not isinstance(getattr(fw, member), str):
            problems.append(f"{name}.{member} must be a string, got {getattr(fw, member)!r}")
    waiting = getattr(fw, "waiting_for_start", False)
    if waiting is not True and waiting is not False:
        problems.append(f"{name}.waiting_for_start must be True or False, got {waiting!r}")
    estimate = getattr(fw, "pose_estimate", None)
    if estimate is not None:
        try:
            pose = estimate()
            if len(pose) != 3 or not all(_number(v) for v in pose):
                problems.append(f"{name}.pose_estimate() must return (x_m, y_m, heading_rad)")
        except Exception as exc:
            problems.append(f"{name}.pose_estimate() raised {type(exc).__name__}: {exc}")
    report = getattr(fw, "report", None)
    if report is not None:
        try:
            data = report()
            if not isinstance(data, dict):
                problems.append(f"{name}.report() must return a dict, got {type(data).__name__}")
        except Exception as exc:
            problems.append(f"{name}.report() raised {type(exc).__name__}: {exc}")
    return problems
