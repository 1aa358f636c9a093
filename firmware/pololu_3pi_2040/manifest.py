# Freezes the simulator's controller into Pololu's MicroPython image for the 3pi+ 2040.
#
# A MicroPython manifest (docs.micropython.org/en/v1.22.0/reference/manifest.html), read
# by the firmware build of Pololu's micropython-build (MicroPython 1.22.1, board
# POLOLU_3PI_2040_ROBOT: the rp2 port). Frozen, the modules' bytecode and constants stay in
# flash: the robot's 190 kB heap keeps only the firmware's data (docs/hardware.md).
#
# Build: in Pololu's micropython-build, add to the cmake flags of its default.nix
#     -DMICROPY_FROZEN_MANIFEST=/abs/path/to/firmware/pololu_3pi_2040/manifest.py
# or, building by hand as its README says (ports/rp2 of MicroPython 1.22.1):
#     make BOARD=POLOLU_3PI_2040_ROBOT USER_C_MODULES=../../../ulab/code/micropython.cmake \
#          FROZEN_MANIFEST=/abs/path/to/firmware/pololu_3pi_2040/manifest.py
# then flash the firmware.uf2 it makes. main.py (the adapter) and its linefollow.json stay
# on the robot's file system; nothing of linefollow_sim/ is copied there.
#
# Relative paths here are the manifest's own directory's (MicroPython resolves them so).
# tests/test_firmware_freeze.py keeps the list below equal to every .py file of
# linefollow_sim/controller/ and checks that it holds every module main.py imports.

# What the board freezes without a manifest of its own (the rp2 port's: rp2, asyncio,
# neopixel, ...): this manifest adds to it, and replaces nothing.
include("$(PORT_DIR)/boards/manifest.py")

# The robot's linefollow_sim/__init__.py: empty (the simulator's own imports the simulator).
package("linefollow_sim", files=["__init__.py"], base_path="package")

# The controller, as it is in the simulator.
package(
    "linefollow_sim",
    files=[
        "controller/__init__.py",
        "controller/calibration.py",
        "controller/check.py",
        "controller/contract.py",
        "controller/directions.py",
        "controller/distance.py",
        "controller/follow.py",
        "controller/follow_params.py",
        "controller/hand_rule.py",
        "controller/kalman.py",
        "controller/line_sensor.py",
        "controller/mapping.py",
        "controller/mission/__init__.py",
        "controller/mission/angled.py",
        "controller/mission/calibrate.py",
        "controller/mission/contest.py",
        "controller/mission/crossing.py",
        "controller/mission/end_zone.py",
        "controller/mission/events.py",
        "controller/mission/following.py",
        "controller/mission/mission.py",
        "controller/mission/motion.py",
        "controller/mission/params.py",
        "controller/mission/phase.py",
        "controller/mission/race.py",
        "controller/mission/race_profile.py",
        "controller/mission/skew.py",
        "controller/mission/stop_box.py",
        "controller/mission/stub_back_out.py",
        "controller/mission/turning.py",
        "controller/navigation.py",
        "controller/odometry.py",
        "controller/params.py",
        "controller/planning.py",
        "controller/preference.py",
        "controller/segments.py",
        "controller/tape_end.py",
        "controller/vocab.py",
        "controller/way_angles.py",
        "controller/window.py",
    ],
    base_path="../..",
)
