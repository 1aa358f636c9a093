"""Write the contest floors, mazes/contest/*.toml: a line-follower contest's course.

The rules' sizes: a 25 x 40 cm start box and stop box (outlines of tape), a line 15-25 mm
wide, 25 cm radius turns, a squiggle (two S-bends), gaps up to 40 mm and a dashed
stretch, a fork stub (a dead end of 7-8 cm leaving the line at 35 degrees) and a fake
parallel line 25-40 mm clear of the line; and contest_cross.toml, a line that loops back
over itself (a right-angle crossing, met twice) with a gap just past the crossing. Maze
format v2 with the contest extras (see docs/contest.md). Run:
``python scripts/make_contest.py`` (deterministic: no randomness).
"""

from __future__ import annotations

import math
from pathlib import Path

OUT = Path(__file__).resolve().parent.parent / "mazes" / "contest"

# (name, line width cm, the fake line's clear gap cm, the longest gap cm, the stub's
# length cm, description)
FLOORS = (
    ("contest_19mm", 1.9, 3.0, 4.0, 8.0, "19 mm line, a 3 cm clear fake line, a 4 cm gap"),
    ("contest_15mm", 1.5, 2.5, 4.0, 7.0, "15 mm line, a 2.5 cm clear fake line, a 4 cm gap"),
    ("contest_25mm", 2.5, 4.0, 3.0, 8.0, "25 mm line, a 4 cm clear fake line, a 3 cm gap"),
)

POINTS = {
    "S": (10, 30),
    "A": (90, 30),
    "B": (115, 55),
    "C": (115, 105),
    "D": (140, 130),
    "E": (190, 130),
    "F": (230, 145),
    "G": (270, 130),
    "H": (295, 105),
    "I": (295, 75),
    "J": (320, 50),
    "T": (450, 50),
}
EDGES = [("S", "A"), ("B", "C"), ("D", "E"), ("H", "I"), ("J", "T")]
CURVES = [
    ("A", "B", "east", "north"),  # 25 cm turns
    ("C", "D", "north", "east"),
    ("E", "F", "east", "east"),  # the squiggle: two S-bends, 15 cm sideways each
    ("F", "G", "east", "east"),
    ("G", "H", "east", "south"),
    ("I", "J", "south", "east"),
]


def boxes_toml(stop_cm: tuple[int, int]) -> str:
    """The start box (at the line's start) and the stop box, 25 x 40 cm, heading east."""
    return "\n".join(
        f'[[boxes]]\nrole = "{role}"\ncentre = [{x}, {y}]\nsize = [25, 40]\nheading = 0\n'
        for role, (x, y) in (("start", (20, 30)), ("stop", stop_cm))
    )


def floor_toml(name: str, width: float, fake_gap: float, gap: float, stub: float, text: str) -> str:
    """One floor's TOML text."""
    pts = "\n".join(f"{k} = [{x}, {y}]" for k, (x, y) in POINTS.items())
    edges = ", ".join(f'["{a}", "{b}"]' for a, b in EDGES)
    curves = ", ".join(f'["{a}", "{b}", "{u}", "{v}"]' for a, b, u, v in CURVES)
    # A dashed stretch on J-T (2 cm of floor every 5 cm), the long gap on S-A.
    gaps = [f'["S", "A", 55, {gap}]'] + [f'["J", "T", {at}, 2]' for at in (20, 25, 30, 35, 40)]
    # The fork stub: off B-C to the right (north-east) at 35 degrees, from the line's centre.
    a = math.radians(35)
    sx, sy = 115 + stub * math.sin(a), 72 + stub * math.cos(a)
    # The fake parallel line: beside D-E, on its right, fake_gap of floor between the tapes.
    fy = round(130 - width - fake_gap, 3)
    decoys = f"[[[115, 72], [{sx:.3f}, {sy:.3f}]], [[150, {fy}], [180, {fy}]]]"
    boxes = boxes_toml((440, 50))
    return f"""# A line-follower contest's floor (written by scripts/make_contest.py: do not edit).
# {text}. Run: linefollow-sim run mazes/contest/{name}.toml --algorithm follow --out runs/c
version = 2
name = "{name}"
description = "contest floor: {text}"
line_width = {width}
start = "S"
goal = "T"
edges = [{edges}]
curves = [{curves}]
gaps = [{", ".join(gaps)}]
decoys = {decoys}

{boxes}
[points]
{pts}
"""


# The crossing floor: the line loops back over itself at right angles (X, met twice:
# heading east, then south), with a 3 cm gap just past the second crossing.
CROSS_POINTS = {
    "S": (10, 30),
    "X": (100, 30),
    "P": (150, 30),
    "Q": (175, 55),
    "Q2": (175, 85),
    "R": (150, 110),
    "R2": (125, 110),
    "U": (100, 85),
    "V": (100, -15),
    "W": (125, -40),
    "T": (300, -40),
}
CROSS_EDGES = [("S", "X"), ("X", "P"), ("Q", "Q2"), ("R", "R2"), ("U", "X"), ("X", "V"), ("W", "T")]
CROSS_CURVES = [
    ("P", "Q", "east", "north"),  # 25 cm turns
    ("Q2", "R", "north", "west"),
    ("R2", "U", "west", "south"),
    ("V", "W", "south", "east"),
]


def crossing_toml() -> str:
    """The crossing floor's TOML text (19 mm line)."""
    pts = "\n".join(f"{k} = [{x}, {y}]" for k, (x, y) in CROSS_POINTS.items())
    edges = ", ".join(f'["{a}", "{b}"]' for a, b in CROSS_EDGES)
    curves = ", ".join(f'["{a}", "{b}", "{u}", "{v}"]' for a, b, u, v in CROSS_CURVES)
    text = "19 mm line crossing itself at right angles, a 3 cm gap past the crossing"
    boxes = boxes_toml((290, -40))
    return f"""# A line-follower contest's floor (written by scripts/make_contest.py: do not edit).
# {text}. Run: linefollow-sim run mazes/contest/contest_cross.toml --out runs/c
version = 2
name = "contest_cross"
description = "contest floor: {text}"
line_width = 1.9
start = "S"
goal = "T"
edges = [{edges}]
curves = [{curves}]
gaps = [["X", "V", 12, 3]]

{boxes}
[points]
{pts}
"""


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    for floor in FLOORS:
        path = OUT / f"{floor[0]}.toml"
        path.write_text(floor_toml(*floor))
        print(path)
    path = OUT / "contest_cross.toml"
    path.write_text(crossing_toml())
    print(path)


if __name__ == "__main__":
    main()
