"""What every phase of the mission is: a name, and one tick of behaviour."""

from linefollow_sim.controller.contract import STOP


class Phase:
    """A phase of :class:`Mission`; ``step`` runs one control tick while it is in charge.

    ``m`` is the mission (odometry, sensing, the other phases), ``t`` the time (s), ``s``
    the distance driven (m), ``mask`` the dark sensors (bit i: sensor i), ``offset`` the
    line's position across the array (m, left positive; None without tape). It returns
    a (left, right) pair of duties: a :class:`Command`, or a plain tuple where building
    one every tick would cost (a namedtuple's constructor is a Python function).
    """

    name = ""

    def step(self, m, t: float, s: float, mask: int, offset: float | None) -> tuple:
        raise NotImplementedError


class Idle(Phase):
    """``done`` and ``lost``: the robot stands still."""

    def __init__(self, name: str) -> None:
        self.name = name

    def step(self, m, t: float, s: float, mask: int, offset: float | None) -> tuple:
        return STOP
