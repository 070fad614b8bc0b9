"""The ego-centric top-down camera: a cropped, rotated map of the town plus the moving things.

The town's static layer (road, sidewalk, crossing stripes, lane markings) is rasterised once per town
into a class map; each frame warps the part around the ego (one ``cv2.warpAffine``), colours it with
the weather's palette, draws vehicles, pedestrians, the ego and the signals' stop bars, and applies the
weather's effects. The ego sits near the bottom of the frame, looking up.

Anti-aliasing: with ``supersample`` k > 1 the frame is drawn at k times the output size and
area-averaged down (``cv2.INTER_AREA``), so a thing narrower than an output pixel shows as a blend
and a pose shifted by a fraction of a pixel gives a different image. Nearest-neighbour sampling at
0.5 m/px (64 px over 32 m) loses the 0.2 m map pixels in between: the centre line vanished on
axis-aligned straights and lateral offsets 0.05-0.20 m gave byte-identical frames. The centre line
is painted MARKING_WIDTH wide, at least one output pixel of the default camera.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import cv2
import numpy as np

from urbandrive.env.route import arc_lengths, polyline_at
from urbandrive.env.weather import PALETTE_KEYS, Weather
from urbandrive.sim.town import Town

OFFROAD, ROAD, SIDEWALK, CROSSING, MARKING = 0, 1, 2, 3, 4
MAP_RES = 0.2  # [m/px] of the static class map
MARGIN = 40.0  # [m] of off-road around the town's bounding box
MARKING_WIDTH = 0.6  # [m] centre line: >= one output pixel at 64 px over 32 m (0.5 m/px)
DASH, DASH_GAP = 3.0, 3.0  # [m] painted / open lengths of the dashed divider between lanes of one direction
_COLOUR = {k: i for i, k in enumerate(PALETTE_KEYS)}
_SIGNAL_COLOUR = {"r": _COLOUR["red"], "y": _COLOUR["yellow"], "g": _COLOUR["green"]}


def offset_polyline(shape: np.ndarray, d: float) -> np.ndarray:
    """``shape`` shifted ``d`` [m] to its left (negative: right), with mitre-free averaged normals."""
    seg = np.diff(shape, axis=0)
    seg /= np.linalg.norm(seg, axis=1, keepdims=True) + 1e-12
    normals = np.stack([-seg[:, 1], seg[:, 0]], axis=1)
    vertex = np.concatenate([normals[:1], normals[:-1] + normals[1:], normals[-1:]])
    vertex /= np.linalg.norm(vertex, axis=1, keepdims=True) + 1e-12
    return shape + vertex * d


@dataclass(frozen=True)
class TownMap:
    """The static class map of one town and how to go from metres to its pixels."""

    classes: np.ndarray  # (H, W) uint8, OFFROAD..MARKING
    x0: float  # [m] world x of pixel column 0
    y1: float  # [m] world y of pixel row 0 (rows grow southwards)

    def to_px(self, xy: np.ndarray) -> np.ndarray:
        return np.stack([(xy[..., 0] - self.x0) / MAP_RES, (self.y1 - xy[..., 1]) / MAP_RES], axis=-1)

    @functools.cached_property
    def _index(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Constants of ``class_at``: origin [m], signed resolution [m/px], (width, height) [px],
        and the flat-index weights (1, width)."""
        h, w = self.classes.shape
        return (np.array([self.x0, self.y1]), np.array([MAP_RES, -MAP_RES]), np.array([w, h], np.uintp),
                np.array([1, w], np.intp))

    def class_at(self, xy: np.ndarray) -> np.ndarray:
        """Class of the map under each point of ``xy`` (..., 2) [m]; outside the map is OFFROAD."""
        origin, res, size, weights = self._index
        idx = np.floor((xy - origin) / res).astype(np.intp)  # (col, row); (y - y1) / -res = (y1 - y) / res
        inside = (idx.view(np.uintp) < size).all(axis=-1)  # negative indices wrap to huge
        flat = (idx * inside[..., None]) @ weights  # outside points read pixel (0, 0) ...
        return np.where(inside, self.classes.ravel().take(flat), OFFROAD)  # ... and get OFFROAD

    def class_of(self, x: float, y: float) -> int:
        """``class_at`` for one point [m], in plain floats (a few points cost less this way)."""
        col, row = math.floor((x - self.x0) / MAP_RES), math.floor((self.y1 - y) / MAP_RES)
        h, w = self.classes.shape
        return int(self.classes[row, col]) if 0 <= col < w and 0 <= row < h else OFFROAD


@functools.lru_cache(maxsize=8)
def town_map(town: Town) -> TownMap:
    """Rasterise ``town`` once per process."""
    x0, y0, x1, y1 = town.bbox
    x0, y0, x1, y1 = x0 - MARGIN, y0 - MARGIN, x1 + MARGIN, y1 + MARGIN
    w, h = int(np.ceil((x1 - x0) / MAP_RES)), int(np.ceil((y1 - y0) / MAP_RES))
    classes = np.zeros((h, w), np.uint8)
    tmap = TownMap(classes, x0, y1)

    def px(pts: np.ndarray) -> np.ndarray:
        return np.round(tmap.to_px(pts) * 8).astype(np.int32)  # 3 bits of sub-pixel precision

    def fill(poly: np.ndarray, value: int) -> None:
        cv2.fillPoly(classes, [px(poly)], value, lineType=cv2.LINE_8, shift=3)

    def band(shape: np.ndarray, width: float) -> np.ndarray:
        return np.concatenate([offset_polyline(shape, width / 2), offset_polyline(shape, -width / 2)[::-1]])

    for poly in town.junctions:
        fill(poly, ROAD)
    lanes = town.lanes
    for ln in lanes:
        if ln.kind == "walkingarea":
            fill(ln.shape, SIDEWALK)
    for ln in lanes:
        if ln.kind == "sidewalk" and len(ln.shape) >= 2:
            fill(band(ln.shape, ln.width), SIDEWALK)
    for ln in lanes:
        if ln.kind in ("road", "internal") and len(ln.shape) >= 2:
            fill(band(ln.shape, ln.width), ROAD)
    for ln in lanes:  # zebra stripes: 0.5 m paint, 0.5 m gap, across the crossing
        if ln.kind == "crossing" and len(ln.shape) >= 2:
            a, b = ln.shape[0], ln.shape[-1]
            length = float(np.linalg.norm(b - a))
            for t in np.arange(0.25, length - 0.25, 1.0):
                p, q = a + (b - a) * t / length, a + (b - a) * min(t + 0.5, length) / length
                fill(band(np.stack([p, q]), ln.width), CROSSING)
    thickness = max(1, round(MARKING_WIDTH / MAP_RES))
    for ln in lanes:  # centre line between the directions, dashed dividers between lanes of one
        if ln.kind == "road" and (ln.leftmost or ln.divider) and len(ln.shape) >= 2:
            line = offset_polyline(ln.shape, ln.width / 2)
            cv2.polylines(classes, [px(p) for p in (_dashes(line) if ln.divider else [line])], False, MARKING,
                          shift=3, thickness=thickness)
    return tmap


def _dashes(line: np.ndarray) -> list[np.ndarray]:
    """``line`` cut into DASH-long pieces DASH_GAP apart, from its start."""
    arc = arc_lengths(line)
    out = []
    for a in np.arange(0.0, arc[-1], DASH + DASH_GAP):
        at = np.concatenate([[a], arc[(arc > a) & (arc < a + DASH)], [min(a + DASH, arc[-1])]])
        out.append(polyline_at(line, arc, at))
    return out


BAR_LINE = 0.8  # [m] depth of a stop bar drawn as a line (the default)


@dataclass(frozen=True)
class StopBar:
    """Where a signal's state is painted: across the end of the incoming lane."""

    tls: str
    link: int  # index into the light's state string
    a: np.ndarray  # (2,) one end [m]
    b: np.ndarray  # (2,) other end [m]
    lane: str
    back: np.ndarray  # (2,) unit vector from the bar back along its lane, against the direction of travel

    @functools.cached_property
    def ends(self) -> tuple[tuple[float, float], tuple[float, float]]:
        """``a`` and ``b`` as plain floats [m]."""
        return (float(self.a[0]), float(self.a[1])), (float(self.b[0]), float(self.b[1]))


@functools.lru_cache(maxsize=8)
def stop_bars(town: Town) -> tuple[StopBar, ...]:
    """One bar per signalised incoming car lane, showing its straight link (else its first)."""
    best: dict[str, tuple[int, str, int]] = {}
    for eid in town.road_edges:
        for conns in town.net.getEdge(eid).getOutgoing().values():
            for c in conns:
                lane = c.getFromLane()
                if not c.getTLSID() or not lane.allows("passenger"):
                    continue
                rank = 0 if c.getDirection() == "s" else 1
                key = lane.getID()
                if key not in best or rank < best[key][0]:
                    best[key] = (rank, c.getTLSID(), c.getTLLinkIndex())
    bars = []
    for lane_id, (_, tls, link) in sorted(best.items()):
        lane = town.net.getLane(lane_id)
        shape = np.asarray(lane.getShape())
        d = shape[-1] - shape[-2]
        d /= np.linalg.norm(d) + 1e-12
        n = np.array([-d[1], d[0]]) * lane.getWidth() / 2
        end = shape[-1] - d * 0.3
        bars.append(StopBar(tls, link, end + n, end - n, lane_id, -d))
    return tuple(bars)


def signal_class(ch: str) -> str:
    """SUMO signal character -> 'r' / 'y' / 'g'."""
    if ch in "Gg":
        return "g"
    if ch in "yY":
        return "y"
    return "g" if ch in "oO" else "r"


class Camera:
    """Renders square frames of ``size`` px showing ``ahead`` m in front of the ego, ``behind`` m behind,
    drawn at ``supersample`` x the size and area-averaged down (1: drawn at the size itself), walkers
    as squares ``walker_size`` [m] wide, a signal's stop bar ``bar_depth`` [m] deep along its lane
    (BAR_LINE: a line across the lane's end; deeper, painted in the signal's colour from the same rear
    edge forward, over the crossing)."""

    def __init__(self, town: Town, size: int, ahead: float, behind: float, supersample: int = 1, *,
                 walker_size: float, bar_depth: float = BAR_LINE):
        if supersample < 1:
            raise ValueError(f"supersample {supersample}: an integer >= 1")
        self.size = size
        self.supersample = supersample
        self.ppm = size / (ahead + behind)  # [px/m] of the output frame
        self.ego_px = np.array([size / 2, size - behind * self.ppm])
        self._draw_size = size * supersample  # [px] side of the frame as drawn
        self._draw_ppm = self.ppm * supersample  # [px/m] as drawn
        self._draw_ego = self.ego_px * supersample
        self.map = town_map(town)
        self.bars = stop_bars(town)
        self.bar_depth = bar_depth
        self.bar_mid = np.array([(b.a + b.b) / 2 for b in self.bars]).reshape(-1, 2)
        self.radius = float(np.hypot(size / 2, size) / self.ppm)  # [m] farther than anything in view
        v, u = np.mgrid[0:size, 0:size].astype(np.float64) + 0.5
        fwd, right = (self.ego_px[1] - v) / self.ppm, (u - self.ego_px[0]) / self.ppm
        self.dist = np.hypot(fwd, right).astype(np.float32)  # [m] per pixel, for fog and night
        self.ahead = (fwd / (self.dist + 1e-6)).astype(np.float32)  # cos of the bearing
        self._light_maps: dict[str, tuple[np.ndarray, np.ndarray] | None] = {}  # per weather name
        half = max(1.0, walker_size / 2 * self._draw_ppm)  # [px as drawn] half side of a walker's square
        self._walker_square = np.array([[-half, -half], [half, -half], [half, half], [-half, half]])

    def in_frame(self, xy: np.ndarray, pos: np.ndarray, heading: float) -> np.ndarray:
        """(N,) bool: which points ``xy`` (N, 2) [m] lie inside the frame seen from ``pos`` / ``heading``."""
        px = self._world_to_px(xy, pos, heading)
        return ((px >= 0) & (px < self._draw_size)).all(-1)

    def _world_to_px(self, xy: np.ndarray, pos: np.ndarray, heading: float) -> np.ndarray:
        c, s = math.cos(heading), math.sin(heading)
        dx, dy = xy[..., 0] - pos[0], xy[..., 1] - pos[1]
        out = np.empty(xy.shape)
        out[..., 0] = self._draw_ego[0] + (dx * s - dy * c) * self._draw_ppm  # right of the ego
        out[..., 1] = self._draw_ego[1] - (dx * c + dy * s) * self._draw_ppm  # ahead of the ego
        return out

    def render(self, *, pos: np.ndarray, heading: float, corners: dict[str, np.ndarray],
               pedestrians: np.ndarray, bars: list[tuple[StopBar, str]], weather: Weather,
               rng: np.random.Generator, ghosts: tuple[np.ndarray, np.ndarray] | None = None) -> np.ndarray:
        """One frame. ``corners``: 'ego' (4, 2) and 'vehicles' (N, 4, 2) [m]; ``pedestrians`` (M, 2)
        [m]; ``bars``: the stop bars in view (``bars_in_view``) with their state 'r' / 'y' / 'g';
        ``ghosts``: (vehicle corners (K, 4, 2), walker points (L, 2)) [m] of an earlier step, drawn
        under the present ones in colours halfway to the road's (a thing that stood still hides its own)."""
        colours = weather.colours
        c, s = math.cos(heading), math.sin(heading)
        # output pixel (u, v) -> world pos + (c, s)(ego_v - v)/ppm + (s, -c)(u - ego_u)/ppm -> map px
        ppm, side = self._draw_ppm, self._draw_size
        k = 1.0 / (ppm * MAP_RES)
        (a, b), (d, e) = (s * k, -c * k), (c * k, s * k)
        u, v = self._draw_ego.tolist()
        x, y = float(pos[0]), float(pos[1])
        m = np.array([[a, b, (x - self.map.x0) / MAP_RES - (a * u + b * v)],
                      [d, e, (self.map.y1 - y) / MAP_RES - (d * u + e * v)]])
        classes = cv2.warpAffine(self.map.classes, m, (side, side), flags=cv2.INTER_NEAREST | cv2.WARP_INVERSE_MAP,
                                 borderMode=cv2.BORDER_CONSTANT, borderValue=OFFROAD)
        img = cv2.applyColorMap(classes, weather.colour_lut)  # the palette lookup, RGB order kept
        if bars and self.bar_depth == BAR_LINE:
            width = max(1, round(BAR_LINE * ppm))
            for bar, state in bars:  # a few bars: plain floats beat tiny arrays
                ends = []
                for ex, ey in bar.ends:
                    dx, dy = ex - x, ey - y
                    ends.append((round(u + (dx * s - dy * c) * ppm), round(v - (dx * c + dy * s) * ppm)))
                cv2.line(img, ends[0], ends[1], colours[_SIGNAL_COLOUR[state]].tolist(), width)
        elif bars:  # from the line's rear edge (BAR_LINE / 2 before its centre) bar_depth forward, over the
            # crossing: in front of a car standing at the line, not under it
            front, rear = BAR_LINE / 2 - self.bar_depth, BAR_LINE / 2
            for bar, state in bars:
                quad = np.array([bar.a + front * bar.back, bar.b + front * bar.back,
                                 bar.b + rear * bar.back, bar.a + rear * bar.back])
                px = np.round(self._world_to_px(quad, pos, heading) * (1 << 3)).astype(np.int32)
                cv2.fillPoly(img, [px], colours[_SIGNAL_COLOUR[state]].tolist(), shift=3)
        shift = 3
        if ghosts is not None:
            road = colours[_COLOUR["road"]].astype(np.int32)
            for polys, key in zip(self._polygons(ghosts[0], ghosts[1], pos, heading), ("vehicle", "pedestrian"),
                                  strict=True):
                if len(polys):
                    faded = (colours[_COLOUR[key]].astype(np.int32) + road) // 2
                    cv2.fillPoly(img, polys, faded.tolist(), shift=shift)
        n_veh = len(corners["vehicles"])
        polys = np.concatenate(self._polygons(np.concatenate([corners["ego"][None], corners["vehicles"]]),
                                              pedestrians, pos, heading))
        if n_veh:
            cv2.fillPoly(img, polys[1:1 + n_veh], colours[_COLOUR["vehicle"]].tolist(), shift=shift)
        if len(pedestrians):
            cv2.fillPoly(img, polys[1 + n_veh:], colours[_COLOUR["pedestrian"]].tolist(), shift=shift)
        cv2.fillPoly(img, polys[:1], colours[_COLOUR["ego"]].tolist(), shift=shift)
        if self.supersample > 1:
            img = cv2.resize(img, (self.size, self.size), interpolation=cv2.INTER_AREA)
        if weather.name not in self._light_maps:
            self._light_maps[weather.name] = weather.light_maps(self.dist, self.ahead)
        return weather.apply(img, self._light_maps[weather.name], rng)

    def _polygons(self, boxes: np.ndarray, walkers: np.ndarray, pos: np.ndarray, heading: float
                  ) -> tuple[np.ndarray, np.ndarray]:
        """The pixel polygons (in 1/8 px, ``fillPoly``'s shift 3) of ``boxes`` (N, 4, 2) [m] as they are
        and of each of ``walkers`` (M, 2) [m] as a small square around its point, in one transform."""
        n = 4 * len(boxes)
        px = self._world_to_px(np.concatenate([boxes.reshape(-1, 2), walkers.reshape(-1, 2)]), pos, heading)
        polys = np.concatenate([px[:n].reshape(-1, 4, 2), px[n:, None, :] + self._walker_square])
        polys = (polys * 8).round().astype(np.int32)  # 3 bits of sub-pixel
        return polys[:len(boxes)], polys[len(boxes):]

    def bars_in_view(self, pos: np.ndarray) -> list[StopBar]:
        """The stop bars close enough to the ego to be in its frame."""
        if not len(self.bars):
            return []
        near = (np.hypot(self.bar_mid[:, 0] - pos[0], self.bar_mid[:, 1] - pos[1]) < self.radius).nonzero()[0]
        return [self.bars[i] for i in near]
