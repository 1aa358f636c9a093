"""The robot's firmware side: the run contract and the built-in firmware.

Nothing in this package may import the simulator, the maze, the floor raster or the
renderers, nor pymunk, cv2 or numpy (a test reads every import). It is plain Python with
``math``, ``collections`` and ``heapq``, and runs unchanged under MicroPython on a robot.

The contract (:mod:`.contract`): :class:`Frame` in, :class:`Command` out, the robot's
nominal :class:`RobotGeometry`, and :class:`Controller` (the shape a firmware has). The
built-in firmware is :class:`linefollow_sim.controller.mission.Mission`.
"""

from linefollow_sim.controller.contract import STOP, Command, Controller, Frame, RobotGeometry

__all__ = ["STOP", "Command", "Controller", "Frame", "RobotGeometry"]
