"""A firmware for the adapter's long run: it drives nothing and watches the frames' time.

Built by main.py from ``{"firmware": "hour_probe.py:HourProbe", "params": {"ticks": N}}``
(a user's file on the flash, as a robot would have it); done after N ticks. Keeps the
first and last ``t_s``, the smallest and largest step between two frames, and how many
frames carried a button press. Runs under MicroPython.
"""


class HourProbe:
    def __init__(self, geometry, params):
        self.ticks = params["ticks"]
        self.n = 0
        self.first = None
        self.last = None
        self.min_dt = 1e9
        self.max_dt = -1e9
        self.presses = 0
        self.bad_ir = 0
        self.done = False
        self.status = "running"
        self.reason = ""
        self.phase = "probe"

    def step(self, frame):
        t = frame[0]
        if self.last is None:
            self.first = t
        else:
            dt = t - self.last
            if dt < self.min_dt:
                self.min_dt = dt
            if dt > self.max_dt:
                self.max_dt = dt
        self.last = t
        if frame[4]:
            self.presses += 1
        for v in frame[1]:
            if v < 0 or v > 1024:  # RC times, 1024 a timeout
                self.bad_ir += 1
        self.n += 1
        if self.n >= self.ticks:
            self.done = True
            self.status = "finished"
        return (0.25, -0.25)
