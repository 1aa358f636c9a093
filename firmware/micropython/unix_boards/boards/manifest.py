# The unix port has no board manifest: the robot's manifest includes this one in its place (scripts/build_micropython.py).
