"""The built-in firmware: :class:`Mission` and its parameters, phases in their own modules."""

from linefollow_sim.controller.mission.mission import Mission, navigator_for
from linefollow_sim.controller.mission.params import ALGORITHMS, FOLLOWERS, MissionParams

__all__ = ["ALGORITHMS", "FOLLOWERS", "Mission", "MissionParams", "navigator_for"]
