"""Draw the race circuits of ``mazes/circuits/``: tight corners, S-bends, a figure-eight.

    python scripts/make_race_circuits.py

Each is a closed centre line of straights and tangent-continuous arcs, drawn through
``linefollow_sim.track.importer`` (19 mm tape, 1 mm per pixel) as `linefollow-sim import`
would, with three laps:

- ``tight``: a 1.2 x 0.7 m rectangle with 8 cm corners and one 10 cm (long straights).
- ``sbends``: straights, 10 cm corners and two S-bends of 10 cm radius, with robotrace
  side markers (start/goal on the right, a curvature change on the left).
- ``figure8``: two 0.6 m squares with 8 cm corners meeting at one corner, the line
  crossing itself there at right angles (1.2 m straights through the crossing).
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from linefollow_sim.track.centreline import CentreLine
from linefollow_sim.track.importer import ImportOptions, write_track

ROOT = Path(__file__).resolve().parent.parent
STEP_M = 0.002

# (kind, value, radius m): "line" length m; "arc" turn degrees (+ left).
TIGHT = [
    ("line", 1.04, 0),
    ("arc", 90, 0.08),
    ("line", 0.52, 0),
    ("arc", 90, 0.08),
    ("line", 1.02, 0),
    ("arc", 90, 0.10),
    ("line", 0.50, 0),
    ("arc", 90, 0.08),
]
R_S = 0.10  # the S-bends' radius
SBENDS = [
    ("line", 1.0, 0),
    ("arc", 90, R_S),
    ("line", 0.3, 0),
    ("arc", 90, R_S),
    ("line", 0.5, 0),
    ("arc", -90, R_S),  # an S-bend
    ("arc", 90, R_S),
    ("line", 0.5, 0),
    ("arc", 90, R_S),
    ("line", 0.15, 0),
    ("arc", 90, R_S),  # another
    ("arc", -90, R_S),
    ("line", 0.15, 0),
    ("arc", 90, R_S),
]
SQUARE_M, CORNER_M = 0.6, 0.08
FIGURE8 = [
    ("line", SQUARE_M - CORNER_M, 0),  # from the crossing, east
    ("arc", 90, CORNER_M),
    ("line", SQUARE_M - 2 * CORNER_M, 0),
    ("arc", 90, CORNER_M),
    ("line", SQUARE_M - 2 * CORNER_M, 0),
    ("arc", 90, CORNER_M),
    ("line", 2 * (SQUARE_M - CORNER_M), 0),  # south, through the crossing
    ("arc", -90, CORNER_M),
    ("line", SQUARE_M - 2 * CORNER_M, 0),
    ("arc", -90, CORNER_M),
    ("line", SQUARE_M - 2 * CORNER_M, 0),
    ("arc", -90, CORNER_M),
    ("line", SQUARE_M - CORNER_M, 0),  # east, back to the crossing
]


def centre_line(path: list, x: float = 0.0, y: float = 0.0, h: float = 0.0) -> list:
    """The points of ``path`` from (x, y) heading ``h`` (rad)."""
    pts = [(x, y)]
    for kind, value, radius in path:
        if kind == "line":
            n = max(1, math.ceil(value / STEP_M))
            for _ in range(n):
                x += value / n * math.cos(h)
                y += value / n * math.sin(h)
                pts.append((x, y))
            continue
        turn = math.radians(value)
        side = 1 if turn > 0 else -1
        cx, cy = x - side * radius * math.sin(h), y + side * radius * math.cos(h)
        a0 = math.atan2(y - cy, x - cx)
        n = max(2, math.ceil(abs(turn) * radius / STEP_M))
        for k in range(1, n + 1):
            a = a0 + turn * k / n
            pts.append((cx + radius * math.cos(a), cy + radius * math.sin(a)))
        x, y = pts[-1]
        h += turn
    return pts


def closed(name: str, path: list, start_m: float) -> CentreLine:
    """The closed line of ``path``, its first point ``start_m`` along the first straight."""
    pts = centre_line(path)
    gap = math.dist(pts[0], pts[-1])
    if gap > 0.002:
        raise SystemExit(f"{name}: the circuit does not close ({gap * 100:.2f} cm off)")
    k = round(start_m / STEP_M)
    ring = pts[:-1]
    return CentreLine(tuple(ring[k:] + ring[:k]), True, f"make_race_circuits.py:{name}")


def length_m(path: list) -> float:
    return sum(v if kind == "line" else math.radians(abs(v)) * r for kind, v, r in path)


CIRCUITS = {
    # name: (path, start along its first straight m, markers, description)
    "tight": (TIGHT, 0.2, (), "8 cm corners (and one of 10 cm) between long straights"),
    "sbends": (
        SBENDS,
        0.2,
        (("right", 0.25), ("left", 0.78)),
        "10 cm S-bends and corners, robotrace side markers",
    ),
    "figure8": (FIGURE8, 0.1, (), "a figure-eight crossing itself at right angles, 8 cm corners"),
}


def main() -> None:
    argparse.ArgumentParser(description=__doc__.splitlines()[0]).parse_args()
    for name, (path, start_m, markers, text) in CIRCUITS.items():
        line = closed(name, path, start_m)
        opt = ImportOptions(laps=3, finish_ahead_m=0.3, markers=markers)
        out = ROOT / "mazes" / "circuits" / f"{name}.toml"
        png, track = write_track(line, out, opt, name=name)
        body = [t for t in out.read_text().splitlines() if not t.startswith("#")]
        body = [
            f"description = {text!r}".replace("'", '"') if t.startswith("description") else t
            for t in body
        ]
        head = [f"# A race circuit (written by scripts/make_race_circuits.py): {text}."]
        out.write_text("\n".join(head + body) + "\n")
        rows, cols = track.floor.shape
        print(f"{png}: {cols} x {rows} px, lap {length_m(path) * 100:.0f} cm")


if __name__ == "__main__":
    main()
