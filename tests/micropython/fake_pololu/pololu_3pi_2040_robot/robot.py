"""A fake of Pololu's ``pololu_3pi_2040_robot`` library for the adapter's tests.

Modelled on the library as Pololu's 3pi+ 2040 MicroPython image of 2024-01-17 ships it
(MicroPython 1.22.1; pololu/micropython-build's default.nix pins the example code at
pololu/pololu-3pi-2040-robot 6ddb719), from these files of that repository, read for this:

- ``micropython_demo/pololu_3pi_2040_robot/ir_sensors.py``: ``LineSensors.start_read()``
  restarts the PIO program and returns at once; ``read()`` starts a reading if none is
  under way, then blocks until the PIO is done: ~32 us of charging, then a 1 us loop
  counting 1023 down to 0 (1024 us), so ~1.06 ms from the start; a sensor that never
  discharged reads ``TIMEOUT`` = 1024. It returns the same ``array('H')`` every time,
  overwritten by the next ``read()``.
- ``.../motors.py``: ``set_speeds`` rounds each speed (``round``) and clips it to
  -6000..6000 without a word; ``off()`` is ``set_speeds(0, 0)``.
- ``.../buttons.py`` (the 2024 version): ``check()`` returns True on a press and False on
  a release (None otherwise), 10 ms of debounce after each event, timed by
  ``t - self.last_t`` on raw ``ticks_us()`` values, which wrap at 2**30 us: after each
  wrap ``t - last_t`` is negative, and check() reports nothing until ``ticks_us`` has
  come round past ``last_t`` again, up to 17.9 minutes later. ``ButtonA.is_pressed``
  switches the pin to input for 1 us (``sleep_us(1)``).
- ``.../encoders.py``: ``get_counts()`` a pair of ints.

The world the parts sense is :data:`PLAYER`: a recorded simulator run (one row per
control tick: the frame the firmware saw and the duties it gave; ``Motors.set_speeds``
moves it to the next row), or, with no recording, a robot standing on white board. Time
is :data:`CLOCK`, MicroPython's ``ticks_*`` over a simulated microsecond count that moves
only when something sleeps or blocks (and by ``PLAYER.compute_us`` at each
``set_speeds``: the control code's time since the reading). Runs under MicroPython.
"""

import json
from array import array

MAX_SPEED = 6000
TIMEOUT = 1024
TICKS_PERIOD = 1 << 30  # MicroPython's rp2 port: ticks_us wraps at 2**30 us (17.9 min)
READ_US = 32 + 1024  # the PIO's charge time, then its 1024 one-microsecond counts
PRESS_US = 150000  # how long a finger holds a button down
START_PRESS_US = 300000  # the start press: this long after the fake is set up
WHITE = 170  # a sensor over white board, RC counts (the robot file's offset_counts)


class Clock:
    """MicroPython's ``time.ticks_*`` over a simulated count of microseconds."""

    def __init__(self, start_us=0):
        self.now = 0  # microseconds since the fake was set up (unbounded)
        self.start = start_us  # ticks_us() at that moment (put it near a wrap)

    def ticks_us(self):
        return (self.start + self.now) % TICKS_PERIOD

    def ticks_diff(self, a, b):
        return (a - b + TICKS_PERIOD // 2) % TICKS_PERIOD - TICKS_PERIOD // 2

    def ticks_add(self, a, b):
        return (a + b) % TICKS_PERIOD

    def sleep_us(self, us):
        if us > 0:
            self.now += us

    def sleep_ms(self, ms):
        self.sleep_us(1000 * ms)

    def run_until(self, t_us):
        """Block until ``now`` is ``t_us`` (a busy wait on hardware); the time waited."""
        waited = t_us - self.now
        if waited <= 0:
            return 0
        self.now = t_us
        return waited


CLOCK = Clock()


class Player:
    """The world: a recording, a row at a time, or white board with no recording."""

    def __init__(self):
        self.rows = []
        self.i = 0
        self.speeds = []  # (left, right) per tick, as the motors got them
        self.errors = []  # calls the real library would have rounded or clipped
        self.offs = 0
        self.compute_us = 0  # charged at each set_speeds: the control code's time
        self.blocked_us = 0  # time read() blocked, waiting for the PIO
        self.reads = 0
        self.presses = [(START_PRESS_US, START_PRESS_US + PRESS_US)]  # (from, to) us
        self._pressed_row = -1

    def reset(self, start_us=0):
        """A fresh world and clock (``start_us``: ticks_us at the start)."""
        self.__init__()
        CLOCK.__init__(start_us)

    def load(self, path):
        with open(path) as f:
            f.readline()  # header
            for line in f:
                self.rows.append(json.loads(line))

    def row(self):
        return self.rows[self.i] if self.i < len(self.rows) else None

    def next_row(self):
        self.i += 1
        row = self.row()
        if row is not None and row[4] and self._pressed_row != self.i:
            # The recorded press edge: the finger goes down as this tick begins.
            self._pressed_row = self.i
            self.presses.append((CLOCK.now, CLOCK.now + PRESS_US))

    def button_a_down(self):
        now = CLOCK.now
        return any(t0 <= now < t1 for t0, t1 in self.presses)

    def ir(self):
        """The five sensors' RC counts now (the recorded ones, or white board)."""
        row = self.row()
        return _WHITE if row is None else row[1]


PLAYER = Player()
_WHITE = (WHITE,) * 5


class Motors:
    MAX_SPEED = MAX_SPEED

    def __init__(self):
        self.applied = (0, 0)

    def _speed(self, v):
        if not isinstance(v, int) or v < -MAX_SPEED or v > MAX_SPEED:
            PLAYER.errors.append("set_speeds(" + repr(v) + ")")
        v = round(v)  # Pololu's _set_dir_left/_set_dir_right
        return -MAX_SPEED if v < -MAX_SPEED else (MAX_SPEED if v > MAX_SPEED else v)

    def set_speeds(self, left, right):
        CLOCK.sleep_us(PLAYER.compute_us)
        self.applied = (self._speed(left), self._speed(right))
        if PLAYER.row() is not None:
            PLAYER.speeds.append(self.applied)
            PLAYER.next_row()

    def off(self):
        # Pololu's off() is set_speeds(0, 0); counted apart so as not to move the world.
        self.applied = (0, 0)
        PLAYER.offs += 1


class Encoders:
    def get_counts(self, reset=False):
        row = PLAYER.row()
        return (0, 0) if row is None else (row[2], row[3])


_DONE = 0
_READ_LINE = 1


class LineSensors:
    def __init__(self):
        self._data = array("H", [0] * 5)
        self._state = _DONE
        self._started = 0

    def start_read(self, emitters_on=True):
        self._state = _READ_LINE
        self._started = CLOCK.now

    def read(self):
        if self._state != _READ_LINE:
            self.start_read()
        PLAYER.blocked_us += CLOCK.run_until(self._started + READ_US)
        PLAYER.reads += 1
        ir = PLAYER.ir()
        for k in range(5):  # read_line(): every value rewritten, in the same array
            v = ir[k]
            self._data[k] = TIMEOUT if v >= TIMEOUT else v  # the RC model's own 1024: timed out
        self._state = _DONE
        return self._data


class Button:
    """The 2024 image's Button: check() from raw ticks_us differences (see above)."""

    def __init__(self):
        self.last_event = False
        self.last_t = CLOCK.ticks_us() - 10 * 1000 * 1000
        self.debounce_ms = 10

    def check(self):
        s = self.is_pressed()
        t = CLOCK.ticks_us()
        if s != self.last_event and t - self.last_t > self.debounce_ms * 1000:
            self.last_event = s
            self.last_t = t
            return s
        return None


class ButtonA(Button):
    def is_pressed(self):
        CLOCK.sleep_us(1)  # the pin is an input for 1 us while it is read
        return PLAYER.button_a_down()


class ButtonB(Button):
    def is_pressed(self):
        return False
