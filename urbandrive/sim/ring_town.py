"""town03, the ring town: its plain-XML sources, written by ``urbandrive towns build town03`` before
netconvert builds the network from them (``build.toml``'s ``sources = "ring"``; after changing the
geometry, also ``urbandrive routes make town03``).

Layout, centre (250, 250) m: an outer ring of straight roads (an octagon of radius 230 m: its roads
meet at 135 degrees, its corners without a junction are rounded, the radial roads meet it at 67.5 /
112.5 degrees), an inner ring road (a circle of radius 100 m), six radial roads between them (none at
45 and 225 degrees: T-junctions on both rings) and four spokes from the inner ring to an X-junction at
the centre. One lane per direction, 40 km/h.
"""

from __future__ import annotations

import math
from pathlib import Path

from urbandrive.files import atomic_write

WRITTEN_BY = "written by urbandrive/sim/ring_town.py (urbandrive towns build town03)"
CX = CY = 250.0  # [m] centre
R_OUT, R_IN = 230.0, 100.0  # [m] ring radii
RADIALS = (0, 2, 3, 4, 6, 7)  # octants (x 45 degrees) with a radial road
SPOKES = (0, 2, 4, 6)  # octants with a spoke to the centre
BEND_RADIUS = 30.0  # [m] the outer ring's corners without a junction are arcs of this radius


def point(r: float, deg: float) -> tuple[float, float]:
    return CX + r * math.cos(math.radians(deg)), CY + r * math.sin(math.radians(deg))


def rounded(points: list, radius: float = BEND_RADIUS) -> list:
    """The polyline with each inner corner replaced by a circular arc of ``radius`` [m] (points every 5 degrees)."""
    out = [points[0]]
    for (ax, ay), (px, py), (bx, by) in zip(points, points[1:], points[2:]):
        h1, h2 = math.atan2(py - ay, px - ax), math.atan2(by - py, bx - px)
        turn = (h2 - h1 + math.pi) % (2 * math.pi) - math.pi  # [rad] > 0: left
        d = radius * math.tan(abs(turn) / 2)  # corner to tangent point
        side = math.copysign(1.0, turn)
        sx, sy = px - d * math.cos(h1), py - d * math.sin(h1)  # where the arc starts
        ox, oy = sx - side * radius * math.sin(h1), sy + side * radius * math.cos(h1)  # its centre
        n = max(2, round(math.degrees(abs(turn)) / 5))
        for j in range(n + 1):
            h = h1 + turn * j / n
            out.append((ox + side * radius * math.sin(h), oy - side * radius * math.cos(h)))
    return out + [points[-1]]


def fmt(points) -> str:
    return " ".join(f"{x:.2f},{y:.2f}" for x, y in points)


def write_sources(folder: Path) -> tuple[Path, Path]:
    """Write town03's ``town03.nod.xml`` and ``town03.edg.xml`` into ``folder``; their paths."""
    nodes = {"c": (CX, CY)}
    nodes |= {f"o{k}": point(R_OUT, 45 * k) for k in RADIALS}
    nodes |= {f"i{k}": point(R_IN, 45 * k) for k in sorted(set(RADIALS) | set(SPOKES))}
    roads = []  # (from, to, shape points or None)
    ring = sorted(k for k in RADIALS)
    for a, b in zip(ring, ring[1:] + ring[:1]):
        span = (b - a) % 8
        corners = [point(R_OUT, 45 * ((a + j) % 8)) for j in range(span + 1)]  # octagon corners on the way
        roads.append((f"o{a}", f"o{b}", rounded(corners) if span > 1 else None))
    inner = sorted(set(RADIALS) | set(SPOKES))
    for a, b in zip(inner, inner[1:] + inner[:1]):
        span = ((b - a) % 8) * 45
        arc = [point(R_IN, 45 * a + span * j / (span // 5)) for j in range(span // 5 + 1)]  # every 5 degrees
        roads.append((f"i{a}", f"i{b}", arc))
    roads += [(f"i{k}", f"o{k}", None) for k in RADIALS]
    roads += [("c", f"i{k}", None) for k in SPOKES]
    nod = ['<?xml version="1.0" encoding="UTF-8"?>', f"<!-- town03 junctions [m]: {WRITTEN_BY} -->", "<nodes>"]
    nod += [f'    <node id="{n}" x="{x:.2f}" y="{y:.2f}"/>' for n, (x, y) in nodes.items()]
    edg = ['<?xml version="1.0" encoding="UTF-8"?>',
           f"<!-- town03 roads, one lane per direction, 40 km/h: {WRITTEN_BY} -->", "<edges>"]
    for u, v, shape in roads:
        for a, b, pts in ((u, v, shape), (v, u, shape[::-1] if shape else None)):
            extra = f' shape="{fmt(pts)}"' if pts else ""
            edg.append(f'    <edge id="{a}to{b}" from="{a}" to="{b}" numLanes="1" speed="11.11"{extra}/>')
    folder.mkdir(parents=True, exist_ok=True)
    written = []
    for name, lines in (("town03.nod.xml", nod + ["</nodes>", ""]), ("town03.edg.xml", edg + ["</edges>", ""])):
        text = "\n".join(lines)
        written.append(atomic_write(folder / name, lambda tmp, text=text: tmp.write_text(text)))
    return written[0], written[1]
