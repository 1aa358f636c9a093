"""A simulator firmware on a Pololu 3pi+ 2040, unchanged: the built-in one or any other.

On the robot's flash (Pololu's MicroPython image with its ``pololu_3pi_2040_robot``
library, as the 3pi+ 2040 ships), beside Pololu's own ``main.py`` menu::

    linefollow.py                   this file (any name but main.py: Pololu's menu lists it)
    linefollow.json                 which firmware to run (below); optional
    linefollow_sim/__init__.py      empty
    linefollow_sim/controller/...   the simulator's, as .py, as .mpy (build_mpy.py), or
                                    frozen into the firmware image (manifest.py)

``linefollow.json`` names the firmware as the simulator's ``--firmware`` does::

    {"firmware": "builtin", "params": {"records": false}}       the built-in Mission
    {"firmware": "left_hand_maze.py:LeftHandSolver"}            a file on the flash
    {"firmware": "mypkg.solver:Solver", "params": {...}}        a module on sys.path

``params`` go to the built-in firmware's ``MissionParams`` (``records`` false unless
said: a robot has no use for the report's records, and they fill the heap), or as the
second argument to another firmware's class; without ``params`` it gets the geometry
only. Without the file, the built-in firmware runs.

Press button A with the robot on the start: the firmware starts (the built-in one
calibrates, explores and stops in the end zone; put it back on the start and press A
again for the fast run). Button B (BOOTSEL) stops the motors for good.

The adapter maps Pololu's library onto the run contract at a fixed 2 ms period:

- time: ``Frame.t_s`` is the sum of ``ticks_diff`` of successive ``ticks_us`` readings,
  kept in whole seconds and microseconds (small ints, no heap): ``ticks_us`` wraps
  every 2**30 us (17.9 min) and ``ticks_diff`` is right only within half of that, so a
  difference from the start would jump after 536.9 s;
- IR: ``LineSensors.read()`` (five RC discharge times in us, 0..1024, 1024 a timeout,
  dark high) is ``Frame.ir_raw`` as it is (the firmware is told ``sensor_kind = "rc"``
  and ``adc_max = 1024``: it linearises the times itself); the next reading is
  started (``start_read()``) as soon as one is read, as Pololu's own line follower does,
  so the PIO reads (about 1.06 ms) while the control code runs and ``read()`` returns at
  once: the control code has its whole tick;
- counts: ``Encoders.get_counts()``;
- button: button A's press edges (``is_pressed()``, 10 ms of debounce as Pololu's
  ``Button.check()``, timed by ``ticks_diff``: the 2024 image's ``check()`` compares raw
  ``ticks_us`` and misses presses for minutes after each wrap);
- duties -1..1 become ``Motors.set_speeds`` in -6000..6000 (rounded here, so that the
  library's own rounding and clipping never act).

``GEOMETRY`` holds the nominal figures of ``robots/pololu-3pi-2040.toml`` (a test keeps
the two equal). See docs/hardware.md for installing it.
"""

import json
import sys
import time

from linefollow_sim.controller.contract import Frame, RobotGeometry

CONTROL_PERIOD_US = 2000  # the simulator's 500 Hz control tick
MAX_SPEED = 6000  # Motors.set_speeds range (Pololu: MAX_SPEED = 6000)
IR_MAX = 1024  # an RC read's timeout (Pololu's ir_sensors.py TIMEOUT): the largest reading
DEBOUNCE_US = 10000  # Pololu's Button.debounce_ms = 10
CONFIG = "linefollow.json"  # beside this file, in the robot's working directory

GEOMETRY = RobotGeometry(
    wheel_diameter_m=0.032,
    counts_per_wheel_rev=358.32,
    wheel_base_m=0.085,
    sensor_count=5,
    sensor_pitch_m=0.012,
    sensor_offset_m=0.04,
    adc_max=IR_MAX,
    # The board's layout (robots/pololu-3pi-2040.toml's [ir]): the outer pair 26 mm ahead
    # of the axle, the middle three 40 mm; sensor 0 (DN1) leftmost.
    sensor_x_m=(0.026, 0.040, 0.040, 0.040, 0.026),
    sensor_y_m=(0.035, 0.012, 0.0, -0.012, -0.035),
    sensor_kind="rc",
)
# The built-in firmware's parameters unless the config says otherwise: no per-junction
# records for a report (about 100 kB at 60 junctions on MicroPython's heap); it drives
# exactly the same without them.
BUILTIN_PARAMS = {"records": False}


def duty_to_speed(duty):
    """A duty in -1..1 as a Motors.set_speeds value in -6000..6000."""
    v = int(round(duty * MAX_SPEED))
    return -MAX_SPEED if v < -MAX_SPEED else (MAX_SPEED if v > MAX_SPEED else v)


class RunTime:
    """Seconds since the start, from ``ticks_diff`` of successive ``ticks_us`` readings
    (each a few ms apart, far inside its +-2**29 us range), summed in whole seconds and
    microseconds: small ints that neither wrap nor allocate."""

    def __init__(self, clock):
        self.clock = clock
        self.last = clock.ticks_us()
        self.s = 0
        self.us = 0

    def now_s(self):
        now = self.clock.ticks_us()
        us = self.us + self.clock.ticks_diff(now, self.last)
        self.last = now
        if us >= 1000000:
            more, us = divmod(us, 1000000)
            self.s += more
        self.us = us
        return self.s + us * 1e-6


class PressEdges:
    """A button's press edges from ``is_pressed()``: True once per press. A change of
    state is taken only ``DEBOUNCE_US`` after the last (Pololu's debounce), the time
    summed from ``ticks_diff`` of successive readings, so that it holds across a wrap. A
    button held when this starts is not a press; its release is not one either."""

    def __init__(self, button, clock):
        self.button = button
        self.clock = clock
        self.down = bool(button.is_pressed())
        self.since_us = DEBOUNCE_US  # since the last change (counted up to DEBOUNCE_US)
        self.last = clock.ticks_us()

    def pressed(self):
        now = self.clock.ticks_us()
        if self.since_us < DEBOUNCE_US:
            self.since_us += self.clock.ticks_diff(now, self.last)
        self.last = now
        if self.since_us < DEBOUNCE_US:
            return False
        down = bool(self.button.is_pressed())
        if down == self.down:
            return False
        self.down = down
        self.since_us = 0
        return down


class Hardware:
    """The 3pi+ 2040's parts, read and driven through Pololu's library (``robot``)."""

    def __init__(self, robot, clock):
        self.motors = robot.Motors()
        self.encoders = robot.Encoders()
        self.line = robot.LineSensors()
        self.start = PressEdges(robot.ButtonA(), clock)
        self.button_b = robot.ButtonB()

    def frame(self, t_s):
        """This tick's frame: the reading started a tick ago (done: read() returns at
        once), then the next reading started, to run while the control code does."""
        # Copied out first: the next read() overwrites the library's array.
        a, b, c, d, e = self.line.read()
        self.line.start_read()
        left, right = self.encoders.get_counts()
        ir = (
            a if a < IR_MAX else IR_MAX,
            b if b < IR_MAX else IR_MAX,
            c if c < IR_MAX else IR_MAX,
            d if d < IR_MAX else IR_MAX,
            e if e < IR_MAX else IR_MAX,
        )
        return Frame(t_s, ir, left, right, self.start.pressed())

    def drive(self, cmd):
        self.motors.set_speeds(duty_to_speed(cmd[0]), duty_to_speed(cmd[1]))

    def stop(self):
        self.motors.off()

    def abort_pressed(self):
        return self.button_b.is_pressed()


def wait_for_start(hw, clock):
    """Motors off until button A is pressed (the robot is put on the start first);
    False if button B is pressed instead."""
    hw.stop()
    while not hw.start.pressed():
        if hw.abort_pressed():
            return False
        clock.sleep_us(CONTROL_PERIOD_US)
    return True


def run(firmware, hw, clock, max_ticks=-1):
    """Step ``firmware`` every ``CONTROL_PERIOD_US`` until it is done; motors off after.

    ``clock`` has MicroPython's ``ticks_us``, ``ticks_diff``, ``ticks_add`` and
    ``sleep_us``. Returns (ticks run, ticks that overran their period).
    """
    hw.line.start_read()  # the first tick's reading, given a tick of its own
    clock.sleep_us(CONTROL_PERIOD_US)
    timer = RunTime(clock)
    deadline = timer.last
    ticks = overruns = 0
    try:
        while not firmware.done and ticks != max_ticks:
            frame = hw.frame(timer.now_s())
            hw.drive(firmware.step(frame))
            ticks += 1
            if hw.abort_pressed():
                break
            deadline = clock.ticks_add(deadline, CONTROL_PERIOD_US)
            wait = clock.ticks_diff(deadline, clock.ticks_us())
            if wait >= 0:
                clock.sleep_us(wait)
            else:
                overruns += 1
                deadline = clock.ticks_us()  # start the next period now
    finally:
        hw.stop()
    return ticks, overruns


def load_config(path=CONFIG):
    """The config file's dictionary; the built-in firmware's without the file."""
    try:
        with open(path) as f:
            config = json.load(f)
    except OSError:  # no such file
        return {"firmware": "builtin"}
    if not isinstance(config, dict):
        raise ValueError(path + ': expected an object, e.g. {"firmware": "builtin"}')
    for key in config:
        if key not in ("firmware", "params"):
            raise ValueError(path + ": unknown key " + repr(key) + " (firmware, params)")
    if not isinstance(config.get("firmware", "builtin"), str):
        raise ValueError(path + ': firmware: expected a string such as "builtin"')
    if not isinstance(config.get("params", {}), dict):
        raise ValueError(path + ": params: expected an object")
    return config


def build_firmware(config, geometry=GEOMETRY):
    """The firmware ``config`` names, built for ``geometry``."""
    ref = config.get("firmware", "builtin")
    params = config.get("params")
    if ref == "builtin":
        from linefollow_sim.controller.mission import Mission, MissionParams

        values = dict(BUILTIN_PARAMS)
        values.update(params or {})
        return Mission(geometry, MissionParams.from_dict(values))
    target, sep, name = ref.rpartition(":")
    if not sep or not target or not name:
        raise ValueError(
            CONFIG + ": firmware: expected builtin, file.py:Class or module:Class, got " + ref
        )
    if target.endswith(".py"):  # a file on the flash: its module, from the flash's root
        target = target[:-3].replace("/", ".")
    module = __import__(target, None, None, (name,))
    cls = getattr(module, name)
    return cls(geometry) if params is None else cls(geometry, params)


def main(robot=None, clock=time, config=None):
    """Build the configured firmware, wait for button A, run it. Returns (firmware,
    ticks run, ticks that overran)."""
    if robot is None:
        from pololu_3pi_2040_robot import robot  # only on the 3pi+
    firmware = build_firmware(load_config() if config is None else config)
    hw = Hardware(robot, clock)
    if not wait_for_start(hw, clock):
        return firmware, 0, 0
    ticks, overruns = run(firmware, hw, clock)
    return firmware, ticks, overruns


# Run as the robot's main.py, or imported by Pololu's menu (its run_file() imports the
# file it runs): on the robot, always; elsewhere (the tests) only when run as a script.
if __name__ == "__main__" or sys.platform == "rp2":
    main()
