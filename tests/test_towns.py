"""Towns: the shipped ones load, differ, rebuild from source; other networks work or fail clearly."""

from __future__ import annotations

import math
import subprocess
from collections import Counter

import numpy as np
import pytest
import sumolib

from urbandrive.errors import UrbanDriveError
from urbandrive.paths import TOWNS
from urbandrive.sim.town import Town, build_town, load_town, resolve_town, shipped_towns


def arms(town: Town) -> Counter:
    """How many junctions have 3 and 4 road arms."""
    counts = Counter()
    for node in town.net.getNodes():
        roads = {e.getID() for e in node.getIncoming() + node.getOutgoing() if e.getID() in town.road_edges}
        counts[len(roads) // 2] += 1
    return counts


def test_shipped_towns_have_what_the_env_needs():
    assert {"town01", "town02", "town03"} <= set(shipped_towns())
    for name in ("town01", "town02", "town03"):
        town = load_town(name)
        kinds = Counter(ln.kind for ln in town.lanes)
        assert kinds["sidewalk"] > 0 and kinds["crossing"] > 0 and kinds["road"] > 0
        assert len(town.tls_ids) >= 10


def test_towns_differ_in_layout_and_size():
    a, b = load_town("town01"), load_town("town02")
    assert arms(a)[4] > arms(b)[4]  # town02 trades X-junctions for T-junctions
    assert arms(b)[3] > arms(a)[3]
    assert 0.5 < b.road_length / a.road_length < 0.8  # NoCrash's second town is smaller
    assert a.bbox != b.bbox


def junction_angles(town: Town) -> list[float]:
    """[deg] the angle between each two neighbouring road arms of each junction, at the junction."""
    angles = []
    for node in town.net.getNodes():
        centre = np.array(node.getCoord())
        bearings = set()
        for edge in node.getOutgoing():
            if edge.getID() in town.road_edges:
                x, y = np.array(edge.getShape()[1]) - centre  # the arm's first shape point past the junction
                bearings.add(round(math.degrees(math.atan2(y, x)) % 360, 1))
        if len(bearings) >= 3:
            b = sorted(bearings)
            angles += [(later - earlier) % 360 for earlier, later in zip(b, b[1:] + b[:1])]
    return angles


def test_town03_is_a_ring_town_not_a_lattice():
    """town03's roads meet at other angles than town01's / town02's right angles, and it is smaller."""
    lattice = junction_angles(load_town("town01")) + junction_angles(load_town("town02"))
    ring = junction_angles(load_town("town03"))
    off_right = [a for a in ring if min(abs(a - 90), abs(a - 180)) > 10]
    assert all(min(abs(a - 90), abs(a - 180)) < 2 for a in lattice)
    assert len(off_right) >= 12 and min(off_right) < 70  # the outer ring's T-junctions: 67.5 / 112.5 degrees
    assert 0.4 < load_town("town03").road_length / load_town("town01").road_length < 0.8


@pytest.mark.parametrize("name", ["town02", "town03"])
def test_rebuild_reproduces_the_committed_network(tmp_path, name):
    built = build_town(name, dest=tmp_path)
    fresh = sumolib.net.readNet(str(built))
    shipped = load_town(name).net
    assert sorted(e.getID() for e in fresh.getEdges()) == sorted(e.getID() for e in shipped.getEdges(withInternal=False))
    assert len(fresh.getTrafficLights()) == len(shipped.getTrafficLights())
    written = sorted(p.name for p in tmp_path.glob("*.xml") if p != built)  # town03's sources are code's
    assert written == (["town03.edg.xml", "town03.nod.xml"] if name == "town03" else [])
    for source in written:  # the shipped sources are what the code writes, to the byte
        assert (tmp_path / source).read_bytes() == (TOWNS / name / source).read_bytes()


def _netconvert(tmp_path, *extra) -> str:
    nod = tmp_path / "t.nod.xml"
    edg = tmp_path / "t.edg.xml"
    nod.write_text('<nodes><node id="a" x="0" y="0"/><node id="b" x="120" y="0"/>'
                   '<node id="c" x="120" y="120"/><node id="d" x="0" y="120"/></nodes>')
    edg.write_text("<edges>" + "".join(
        f'<edge id="{u}{v}" from="{u}" to="{v}" numLanes="1" speed="11.11"/>'
        for u, v in ("ab", "ba", "bc", "cb", "cd", "dc", "da", "ad")) + "</edges>")
    out = tmp_path / "t.net.xml"
    subprocess.run([sumolib.checkBinary("netconvert"), "-n", str(nod), "-e", str(edg), "--no-turnarounds",
                    "true", *extra, "-o", str(out)], check=True, capture_output=True)
    return str(out)


def test_network_without_sidewalks_is_refused_with_the_fix(tmp_path):
    path = _netconvert(tmp_path)
    with pytest.raises(UrbanDriveError, match="sidewalks.*--sidewalks.guess"):
        Town(resolve_town(path))


def test_corrupt_network_and_unknown_town_are_named(tmp_path):
    bad = tmp_path / "bad.net.xml"
    bad.write_text("<net><edge id=")
    with pytest.raises(UrbanDriveError, match="bad.net.xml"):
        Town(resolve_town(str(bad)))
    with pytest.raises(UrbanDriveError, match="unknown town 'town99'.*town01"):
        resolve_town("town99")


def test_any_network_with_sidewalks_is_a_town(tmp_path, make_env, expert):
    path = _netconvert(tmp_path, "--sidewalks.guess", "true", "--crossings.guess", "true",
                       "--tls.guess", "true", "--default-junction-type", "traffic_light")
    env = make_env(town=path, density="regular", min_route=100.0, max_route=400.0, warmup_s=5.0)
    obs, info = env.reset(seed=1)
    assert env.observation_space.contains(obs)
    for _ in range(50):
        obs, _, term, trunc, info = env.step(expert.act(env.world_view()))
        if term or trunc:
            break
    assert info["distance"] > 5.0


@pytest.mark.slow
def test_a_survey_drives_the_expert_on_generated_towns_of_every_layout_and_two_lanes(tmp_path, capsys):
    """netgenerate's grid, spider and random layouts with one lane per direction, and a grid with two,
    drive: the expert reaches the goals of their first two routes, and the table says so."""
    import pandas as pd

    from urbandrive.benchmark.survey import survey, town_set
    from urbandrive.cli import main
    from urbandrive.sim.generate import TownSpec

    specs = (town_set(layouts=("grid", "spider", "random"), junctions=("traffic_light",), lanes=(1,))
             + town_set(layouts=("grid",), junctions=("priority",), lanes=(2,)))
    table = survey(specs, tmp_path, density="empty", routes=2, progress=False)
    rows = table.to_dict("records")
    assert [(r["town"], r["refused"], r["episodes"], r["success"]) for r in rows] == [
        *((f"{layout}-traffic_light-1lane-s0", "", 2, 1.0) for layout in ("grid", "spider", "random")),
        ("grid-priority-2lane-s0", "", 2, 1.0)]
    assert all(Town(tmp_path / "towns" / f"{r['town']}.net.xml").walk_edges for r in rows)  # sidewalks guessed
    assert sorted(p.name for p in (tmp_path / "evals").iterdir()) == sorted(f"{r['town']}-empty-2routes"
                                                                            for r in rows)
    assert pd.read_csv(tmp_path / "survey.csv")["town"].tolist() == [r["town"] for r in rows]
    with pytest.raises(UrbanDriveError, match="unknown layout 'hex'"):
        TownSpec(layout="hex")
    assert main(["towns", "generate", "--layouts", "spider", "--junctions", "priority", "--out",
                 str(tmp_path / "gen")]) == 0
    assert Town(tmp_path / "gen" / "spider-priority-1lane-s0.net.xml").road_edges
    assert main(["towns", "generate", "--lanes", "x", "--out", str(tmp_path)]) == 2
    assert "--lanes" in capsys.readouterr().err


def test_random_routes_leave_out_right_turns_too_tight_for_the_car(tmp_path):
    """netgenerate's spider bends some right-turn lanes tighter than ``TIGHTEST_RIGHT_TURN``, which the car
    cannot drive without its left side in the oncoming lane of a one-lane road it turns into. A route given by its edges
    may take such a turn; the random route maker (the benchmark routes of a town given by path) never
    does, and its routes still turn right elsewhere. With two lanes a direction the same turns stay
    (the car swings into a lane going its way). town01 / town02 have none: their routes are as shipped."""
    from urbandrive.benchmark.protocol import make_routes, town_routes
    from urbandrive.env.route import RIGHT, TIGHTEST_RIGHT_TURN, build_route, random_route, tight_right_turns
    from urbandrive.sim.generate import TownSpec, generate_town

    found = {}
    for lanes in (1, 2):
        town = load_town(str(generate_town(TownSpec(layout="spider", junctions="priority", lanes=lanes), tmp_path)))
        sharp = refused = 0
        for eid in town.road_edges:
            for to, conns in town.net.getEdge(eid).getOutgoing().items():
                if to.getID() in town.road_edges and any(c.getDirection() == "r" for c in conns):
                    route = build_route(town, [eid, to.getID()])
                    sharp += bool(route.junctions) and float(route.smooth_bend.min()) < -1.0 / TIGHTEST_RIGHT_TURN
                    refused += len(tight_right_turns(town, route))
        found[lanes] = (sharp, refused)
        if lanes == 1:
            routes = [random_route(town, np.random.default_rng(seed), 150.0, 600.0) for seed in range(30)]
            assert not any(tight_right_turns(town, r) for r in routes)
            assert any(j.command == RIGHT for r in routes for j in r.junctions)
    assert found[1][0] > 0 and found[1][1] == found[1][0], found  # every sharp turn refused on one lane
    assert found[2][0] > 0 and found[2][1] == 0, found  # ... none on two
    for name in ("town01", "town02"):
        shipped, drawn = town_routes(load_town(name)), make_routes(load_town(name))
        assert [r.edges for r in shipped] == [r.edges for r in drawn]
