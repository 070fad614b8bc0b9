"""The gymnasium env: API, observations, weathers, determinism and bad input, on real SUMO."""

from __future__ import annotations

import math
import subprocess
import sys

import gymnasium as gym
import libsumo
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from urbandrive import ENV_IDS
from urbandrive.env.config import EnvConfig
from urbandrive.env.vehicle import EgoCar
from urbandrive.env.weather import load_weather, weather_names
from urbandrive.errors import UrbanDriveError


@pytest.mark.parametrize("env_id", sorted(ENV_IDS))
def test_check_env_on_every_registered_id(env_id):
    env = gym.make(env_id, density="regular", warmup_s=2.0)
    try:
        check_env(env.unwrapped)
        obs, _ = env.reset(seed=0)
        assert env.observation_space.contains(obs)
        obs, *_ = env.step(env.action_space.sample())
        assert env.observation_space.contains(obs)
    finally:
        env.close()


def test_import_urbandrive_registers_every_id_in_a_fresh_process():
    code = ("import gymnasium as gym, urbandrive\n"
            "print(sorted(k for k in gym.registry if k.startswith('UrbanDrive')))\n"
            "env = gym.make('UrbanDrive-Town02-v0', density='empty', warmup_s=1.0)\n"
            "obs, _ = env.reset(seed=0)\n"
            "print(obs['image'].shape)\n"
            "env.close()\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    ids, shape = done.stdout.strip().splitlines()[-2:]
    assert ids == str(sorted(ENV_IDS))
    assert shape.startswith("(64, 64, 3")


def _drive(env, expert, seed: int, steps: int):
    obs, info = env.reset(seed=seed)
    images, infos = [obs["image"]], [info]
    for _ in range(steps):
        obs, _, term, trunc, info = env.step(expert.act(env.world_view()))
        images.append(obs["image"])
        infos.append(info)
        if term or trunc:
            break
    return np.stack(images), infos


def test_same_seed_same_observations_and_expert_results(make_env, expert):
    env = make_env(density="dense", weather="soft_rain_sunset")
    a_img, a_info = _drive(env, expert, seed=5, steps=150)
    b_img, b_info = _drive(env, expert, seed=5, steps=150)
    assert np.array_equal(a_img, b_img)
    assert a_info == b_info
    c_img, _ = _drive(env, expert, seed=6, steps=150)
    assert not np.array_equal(a_img[: len(c_img)], c_img[: len(a_img)])


def test_observation_shows_the_ego_and_the_image_size_is_configurable(make_env):
    env = make_env(density="empty", image_size=48)
    obs, _ = env.reset(seed=0)
    img = obs["image"]
    assert img.shape == (48, 48, 3) and img.dtype == np.uint8
    ego_colour = np.array([250, 250, 250])
    rows = np.flatnonzero((img == ego_colour).all(axis=2).any(axis=1))
    assert rows.min() > 48 * 0.6  # the ego sits in the lower part of the frame, looking up


def test_a_longer_view_shows_a_car_the_default_view_does_not_and_senses_all_it_shows(make_env):
    """``view_ahead``: a car standing 33 m ahead on the ego's lane is beyond the default frame and inside
    a 36 m one, drawn there and in the world view; the world view reaches the frame's corners."""
    import libsumo

    from urbandrive.benchmark.protocol import town_routes
    from urbandrive.env.weather import PALETTE_KEYS
    from urbandrive.sim.town import load_town

    route = town_routes(load_town("town01"))[0]  # its first edge is a straight 78 m lane
    default = EnvConfig().view_ahead
    assert default < 33.0 < 36.0  # the parked car's centre: outside the default frame, inside the longer one
    seen = {}
    for ahead in (default, 36.0):
        env = make_env(density="empty", weather="clear_noon", supersample=1, view_ahead=ahead)
        env.reset(seed=0, options={"route": route})
        libsumo.vehicle.add("parked", "ego_route", departPos=str(route.start_s + 33.0 + 2.25), departSpeed="0")
        libsumo.vehicle.setSpeed("parked", 0.0)
        obs, *_ = env.step([0.0, 0.0, 1.0])
        view = env.world_view()
        assert len(view.vehicles) == 1  # sensed either way (40 m) ...
        seen[ahead] = bool(env.in_frame(view.vehicles[:, :2], view)[0])
        vehicle = env.weather.colours[PALETTE_KEYS.index("vehicle")]
        drawn = int((obs["image"] == vehicle).all(axis=2).sum())
        assert (drawn > 0) == seen[ahead]  # ... drawn only where the frame reaches
        corner = np.hypot(ahead, (ahead + env.config.view_behind) / 2)
        assert env.reach == max(env.config.sense_radius, corner)
    assert seen == {default: False, 36.0: True}
    with pytest.raises(UrbanDriveError, match="view_behind < view_ahead"):
        make_env(view_ahead=4.0, view_behind=4.0)


def test_a_trail_draws_where_others_were_and_changes_nothing_else(make_env, expert):
    """``trail``: the same episode (seed, actions) with and without it; the first frame (no past yet)
    is the same, later ones differ where someone moved, never where someone is now, and the
    simulation does not change."""
    common = {"density": "dense", "weather": "clear_noon", "supersample": 1}
    env = make_env(trail=1.0, **common)
    obs, _ = env.reset(seed=3)
    trailed, actions, views = [obs["image"]], [], []
    for _ in range(60):
        actions.append(expert.act(env.world_view()))
        obs, *_ = env.step(actions[-1])
        trailed.append(obs["image"])
        views.append(env.world_view())
    env = make_env(trail=0.0, **common)
    obs, _ = env.reset(seed=3)
    plain = [obs["image"]]
    for action, view in zip(actions, views, strict=True):
        obs, *_ = env.step(action)
        plain.append(obs["image"])
        np.testing.assert_array_equal(env.world_view().vehicles, view.vehicles)
    assert np.array_equal(trailed[0], plain[0])
    changed = [int((a != b).any(axis=2).sum()) for a, b in zip(trailed, plain, strict=True)]
    assert sum(changed[11:]) > 0, "dense traffic moved within 1 s of the ego and left no trail"
    colours = env.weather.colours
    from urbandrive.env.weather import PALETTE_KEYS

    present = [colours[PALETTE_KEYS.index(k)] for k in ("vehicle", "pedestrian", "ego")]
    others = 0
    for a, b in zip(trailed, plain, strict=True):
        someone = np.zeros(b.shape[:2], bool)
        for colour in present:
            someone |= (b == colour).all(axis=2)
        assert np.array_equal(a[someone], b[someone]), "a trail drawn over a road user"
        others += int(someone.sum()) - int((b == present[2]).all(axis=2).sum())
    assert others > 0, "no vehicle or walker in view: the check above tested only the ego"
    with pytest.raises(UrbanDriveError, match="trail"):
        make_env(trail=-1.0)


def test_walker_size_draws_larger_walkers_and_changes_nothing_else(make_env, expert):
    """``walker_size``: the same dense episode drawn with the default walker squares and 2.0 m ones;
    the larger squares cover more pixels in the walkers' colour, and every pixel neither draws a walker
    on is the same."""
    from urbandrive.env.weather import PALETTE_KEYS

    default = EnvConfig().walker_size
    frames = {}
    for size in (default, 2.0):
        env = make_env(density="dense", weather="clear_noon", supersample=1, walker_size=size)
        obs, _ = env.reset(seed=3)
        frames[size] = [obs["image"]]
        for _ in range(40):
            obs, *_ = env.step(expert.act(env.world_view()))
            frames[size].append(obs["image"])
    walker = env.weather.colours[PALETTE_KEYS.index("pedestrian")]
    counts = {}
    for size, images in frames.items():
        counts[size] = sum(int((im == walker).all(axis=2).sum()) for im in images)
    assert counts[default] > 0, "no walker in view: the episode tests nothing"
    assert counts[2.0] > 2 * counts[default]
    for small, large in zip(frames[default], frames[2.0], strict=True):
        free = ~(small == walker).all(axis=2) & ~(large == walker).all(axis=2)
        assert np.array_equal(small[free], large[free])
    with pytest.raises(UrbanDriveError, match="walker_size"):
        make_env(walker_size=0.0)


def test_a_deeper_stop_bar_paints_more_of_the_signal_in_front_of_a_waiting_car(make_env, expert):
    """``bar_depth``: the same empty-road episode drawn with the default line and a 3 m bar; stopped at
    its first red light, the car sees the red over at least twice the pixels, all of them ahead of
    its nose, and the frames differ nowhere but in the signals' colours."""
    from urbandrive.env.weather import PALETTE_KEYS

    line = EnvConfig().bar_depth
    frames = {}
    for depth in (line, 3.0):
        env = make_env(density="empty", weather="clear_noon", supersample=1, bar_depth=depth,
                       min_route=100.0, max_route=160.0)
        env.reset(seed=7)
        for _ in range(140):  # the expert stands at a red light from step ~130 on (test_recovery's route)
            obs, *_ = env.step(expert.act(env.world_view()))
        assert env.world_view().ego_speed < 0.1 and env.world_view().signal.state == "r"
        frames[depth] = obs["image"]
    colours = env.weather.colours
    red = colours[PALETTE_KEYS.index("red")]
    lit = {d: (im == red).all(axis=2) for d, im in frames.items()}
    assert lit[3.0].sum() >= 2 * lit[line].sum() > 0
    rows = np.flatnonzero(lit[3.0].any(axis=1))
    assert rows.max() < env.camera.ego_px[1] - 2.25 * env.camera.ppm  # ahead of the nose (half a 4.5 m car)
    signals = np.zeros_like(lit[line])
    for key in ("red", "yellow", "green"):
        for im in frames.values():
            signals |= (im == colours[PALETTE_KEYS.index(key)]).all(axis=2)
    assert np.array_equal(frames[line][~signals], frames[3.0][~signals])
    with pytest.raises(UrbanDriveError, match="bar_depth"):
        make_env(bar_depth=0.1)


def test_an_ego_that_stands_past_sumos_teleport_time_on_its_last_edge_stays(make_env):
    """SUMO teleports a vehicle that stood 60 s in front of a junction to its route's next edge, and
    removes one with no edge left; the ego, standing 65 s on a one-edge route, stays in the episode
    where it stood (its SUMO route goes on past the goal)."""
    env = make_env(density="empty", warmup_s=1.0)
    env.reset(seed=0, options={"route": {"edges": ["n01ton02"], "goal_pos": 1000.0}})
    start = env.car.position.copy()
    assert env.timeout > 65.0
    for _ in range(650):
        env.world_view()
        *_, terminated, truncated, _ = env.step(np.array([0.0, 0.0, 1.0]))
        assert not (terminated or truncated)
    np.testing.assert_allclose(env.car.position, start)
    assert env.world_view().ego_speed == 0.0


def test_render_gives_a_larger_frame(make_env):
    env = make_env(density="empty", render_mode="rgb_array", render_size=200)
    env.reset(seed=0)
    assert env.render().shape == (200, 200, 3)


def test_the_weather_split_is_carla_0_8_4s_and_the_hard_weathers_apart():
    """NoCrash and Prakash et al. 2020 train on CARLA 0.8.4's weathers 1, 3, 6, 8 and test on its 10
    others; night, snow and fog (not in CARLA 0.8.4) are this project's third split."""
    assert weather_names("train") == ["clear_noon", "wet_noon", "hard_rain_noon", "clear_sunset"]
    assert sorted(weather_names("new")) == sorted([
        "cloudy_noon", "wet_cloudy_noon", "mid_rainy_noon", "soft_rain_noon", "cloudy_sunset", "wet_sunset",
        "wet_cloudy_sunset", "mid_rain_sunset", "hard_rain_sunset", "soft_rain_sunset"])
    assert sorted(weather_names("hard")) == ["fog_morning", "night", "snow"]
    splits = [set(weather_names(s)) for s in ("train", "new", "hard")]
    assert sum(map(len, splits)) == len(set().union(*splits)) == len(weather_names()) == 17  # no name in two
    friction = {w: load_weather(w).friction for w in weather_names()}
    for family, grip in (("wet", 0.75), ("soft_rain", 0.7), ("mid_rain", 0.65), ("hard_rain", 0.55)):
        assert all(f == grip for w, f in friction.items() if w.startswith(family)), family
    assert all(friction[w] == 1.0 for w in ("clear_noon", "clear_sunset", "cloudy_noon", "cloudy_sunset"))
    with pytest.raises(UrbanDriveError, match="unknown weather split 'rain'"):
        weather_names("rain")


def test_each_weather_has_its_own_look_and_the_hard_ones_are_far_from_training(make_env):
    env = make_env(density="regular")
    frames = {}
    for name in weather_names():
        obs, _ = env.reset(seed=2, options={"weather": name})
        frames[name] = obs["image"].astype(np.float64)
    # grey levels of mean difference to the closest training weather: CARLA's new weathers recombine the
    # training ones' elements (cloud, wet road, rain, sunset), so they are near (6-17 here); the hard ones far
    for split, least in (("new", 5.0), ("hard", 30.0)):
        for name in weather_names(split):
            gap = min(np.abs(frames[name] - frames[t]).mean() for t in weather_names("train"))
            assert gap > least, name


def test_rain_streaks_are_the_lines_drawn_one_by_one():
    """One cv2.polylines call draws every streak (the render is on the hot path, and a rain weather is
    a training weather now): the same pixels as a cv2.line per streak."""
    import cv2

    from urbandrive.env.weather import Weather

    rain = Weather(name="streaks", split="train", rain=40)
    for size in (64, 88):
        image = np.zeros((size, size, 3), np.uint8)
        got = rain.apply(image, None, np.random.default_rng(size))
        rng, n = np.random.default_rng(size), round(40 * size * size / 4096)
        x0, y0, length = rng.uniform(0, size, n), rng.uniform(-size * 0.1, size, n), rng.uniform(0.05, 0.12, n) * size
        lines = np.zeros((size, size), np.uint8)
        for a, b, ln in zip(x0, y0, length, strict=True):
            cv2.line(lines, (int(a), int(b)), (int(a - ln * 0.25), int(b + ln)), 255, 1)
        assert (lines > 0).sum() > 5 * n
        np.testing.assert_array_equal(got, np.where(lines[..., None] > 0, 110, 0).astype(np.uint8).repeat(3, axis=2))


def test_friction_scales_braking_distance():
    def stop_distance(friction: float) -> float:
        car = EgoCar(np.zeros(2), 0.0, speed=10.0, friction=friction)
        while car.speed > 0:
            car.apply(0.0, 0.0, 1.0, 0.1)
        return float(car.position[0])

    dry, snow = stop_distance(load_weather("clear_noon").friction), stop_distance(load_weather("snow").friction)
    assert snow > 1.8 * dry


@pytest.mark.parametrize("speed", [0.8226208708599726, 0.8045280623989782, 0.8013761324180212])
def test_a_car_braked_to_a_stop_stands_at_zero_speed_not_below(speed):
    # speeds where v + (-v / dt) dt rounds below zero (found by search); a stored speed < 0 fails `data check`
    car = EgoCar(np.zeros(2), 0.0, speed=speed)
    car.apply(0.0, 0.0, 1.0, 0.1)
    assert car.speed == 0.0


def test_world_view_matches_the_simulation(make_env):
    import libsumo

    env = make_env(density="dense")
    env.reset(seed=3)
    view = env.world_view()
    assert len(view.vehicles) > 0 and len(view.pedestrians) > 0
    vid = env._vehicle_ids[0]
    front = np.array(libsumo.vehicle.getPosition(vid))
    centre, heading, length = view.vehicles[0, :2], view.vehicles[0, 2], view.vehicles[0, 4]
    assert np.allclose(centre + length / 2 * np.array([np.cos(heading), np.sin(heading)]), front, atol=1e-6)
    view.vehicles[:] = 0  # a copy: the env's own state is untouched
    assert np.any(env.world_view().vehicles != 0)


def test_jaywalkers_in_the_world_view_walk_as_their_velocity_says(make_env):
    from urbandrive.sim.sumo import STEP_LENGTH

    env = make_env(density="regular", jaywalk_share=1.0, warmup_s=2.0)
    env.reset(seed=1)
    jay = env.traffic.jaywalkers
    seen_walking = 0
    for _ in range(120):  # the ego stands; the jaywalkers wait 1-8 s, then cross
        rows = jay.near(env.car.position, 1e6)  # all of them: (x, y, vx, vy)
        walking = jay.crossing.copy()
        assert np.array_equal(rows[:, :2], jay.pos)
        assert not rows[~walking, 2:].any()  # waiting on the sidewalk: standing
        to_goal = jay.goal[walking] - jay.pos[walking]
        towards = np.sum(rows[walking, 2:] * to_goal, axis=1) / np.linalg.norm(to_goal, axis=1)
        assert np.allclose(towards, jay.speed[walking])  # straight at the goal, at walking speed
        assert np.allclose(np.linalg.norm(rows[walking, 2:], axis=1), jay.speed[walking])
        env.step([0.0, 0.0, 1.0])
        on = walking & jay.crossing  # walked on (not arrived and respawned)
        assert np.allclose(jay.pos[on], rows[on, :2] + rows[on, 2:] * STEP_LENGTH)
        seen_walking += int(on.sum())
        near, peds = jay.near(env.car.position, env.config.sense_radius), env.world_view().pedestrians
        assert np.array_equal(peds[len(peds) - len(near):], near)  # the world view ends with them
    assert seen_walking > 50


def test_npcs_whose_way_the_ego_blocks_brake_and_one_held_too_long_is_replaced(make_env):
    import libsumo

    from urbandrive.env.infractions import boxes_overlap
    from urbandrive.env.vehicle import box_corners
    from urbandrive.sim.traffic import HOLD_LIMIT, YIELD_GAP, YIELD_TIME, Traffic

    env = make_env(density="regular", warmup_s=10.0)
    env.reset(seed=2)
    traffic: Traffic = env.traffic
    vid = next(v for v in sorted(traffic._vehicles)
               if v in libsumo.vehicle.getIDList() and libsumo.vehicle.getSpeed(v) > 2.0)  # a moving NPC
    heading, speed = np.radians(90.0 - libsumo.vehicle.getAngle(vid)), libsumo.vehicle.getSpeed(vid)
    along, left = np.array([np.cos(heading), np.sin(heading)]), np.array([-np.sin(heading), np.cos(heading)])
    length, width = 4.5, 1.8
    x, y = np.array(libsumo.vehicle.getPosition(vid)) - length / 2 * along  # SUMO gives the front bumper
    row = np.array([[x, y, heading, speed, length, width]])  # urbandrive.env.world.VEHICLE_COLUMNS

    def ego_at(ahead: float, aside: float = 0.0) -> np.ndarray:  # the ego's box, parallel to the NPC
        return box_corners(np.array([x, y]) + ahead * along + aside * left, heading, 4.5, 1.8)

    in_front = length / 2 + YIELD_GAP  # [m] the ego's rear corners are within the NPC's reach
    for where, brakes in (((in_front,), True), ((-in_front,), False), ((in_front, 6.0), False),
                          ((length / 2 + YIELD_GAP + speed * 1.5 + 4.0,), False)):
        traffic.yield_to_ego([vid], row, ego_at(*where))
        assert (vid in traffic._braking) == brakes, where
    # crossing its way (no corner of the ego inside the NPC's band, the box across it): it brakes too
    across = box_corners(np.array([x, y]) + in_front * along, heading + np.pi / 2, 4.5, 1.8)
    traffic.yield_to_ego([vid], row, across)
    assert vid in traffic._braking
    # any ego box: it brakes exactly when the box overlaps the band ahead of it (reach long, width + 0.6 wide)
    reach = length / 2 + YIELD_GAP + speed * YIELD_TIME
    band = box_corners(np.array([x, y]) + reach / 2 * along, heading, reach, width + 0.6)
    rng = np.random.default_rng(0)
    for _ in range(300):
        centre = np.array([x, y]) + rng.uniform(-12, 12, 2) + reach / 2 * along
        ego = box_corners(centre, rng.uniform(-np.pi, np.pi), 4.5, 1.8)
        traffic._held.clear()
        traffic.yield_to_ego([vid], row, ego)
        assert (vid in traffic._braking) == bool(boxes_overlap(ego, band[None])[0])
    traffic.yield_to_ego([vid], row, ego_at(in_front))
    libsumo.simulationStep()
    assert libsumo.vehicle.getSpeed(vid) < speed  # SUMO drives it at the lower speed it was given
    for _ in range(round(HOLD_LIMIT / 0.1) + 1):  # held for the ego that long: a deadlock
        traffic.yield_to_ego([vid], row, ego_at(in_front))
    assert vid not in traffic._vehicles and vid in traffic.removed
    assert traffic.vehicle_count() == env.density.vehicles  # respawned elsewhere


@pytest.mark.parametrize("kwargs, match", [
    ({"town": "atlantis"}, "unknown town 'atlantis'"),
    ({"weather": "monsoon"}, "unknown weather 'monsoon'.*clear_noon"),
    ({"density": "rush"}, "unknown density 'rush'.*dense"),
    ({"image_sise": 64}, "unknown key.*image_sise.*image_size"),
])
def test_bad_config_is_named(kwargs, match):
    from urbandrive.env.driving_env import UrbanDriveEnv

    with pytest.raises(UrbanDriveError, match=match):
        UrbanDriveEnv(**kwargs)


def test_bad_actions_and_options_are_refused(make_env):
    env = make_env(density="empty")
    with pytest.raises(UrbanDriveError, match="reset"):
        env.step([0, 0, 0])
    env.reset(seed=0)
    with pytest.raises(UrbanDriveError, match="NaN"):
        env.step([np.nan, 0.5, 0.0])
    *_, info = env.step([0.0, 0.5, 0.0])
    assert info["clipped_actions"] == 0
    *_, info = env.step([-2.0, 1.5, 0.0])  # clipped to the box and counted, as highway-env clips
    assert info["clipped_actions"] == 1


def test_an_out_of_range_action_drives_as_its_clipped_value(make_env):
    env = make_env(density="empty")
    ends = []
    for action in ([-3.0, 1.7, -0.4], [-1.0, 1.0, 0.0]):
        env.reset(seed=3)
        for _ in range(8):
            *_, info = env.step(action)
        ends.append((info["x"], info["y"], info["speed"], info["clipped_actions"]))
    assert ends[0][:3] == ends[1][:3]
    assert (ends[0][3], ends[1][3]) == (8, 0)
    with pytest.raises(UrbanDriveError, match="shape"):
        env.step([0.0, 1.0])
    with pytest.raises(UrbanDriveError, match="unknown reset option"):
        env.reset(seed=0, options={"wether": "snow"})


def test_one_simulation_per_process(make_env):
    from urbandrive.env.driving_env import UrbanDriveEnv

    env = make_env(density="empty")
    env.reset(seed=0)
    other = UrbanDriveEnv(density="empty")
    other.reset(seed=0)  # the env that reset last owns the process's simulation
    with pytest.raises(UrbanDriveError, match="taken over"):
        env.step([0.0, 0.0, 0.0])
    other.close()
    env.reset(seed=0)
    env.step([0.0, 0.0, 0.0])


def test_a_turn_command_spans_the_approach_the_junction_and_a_little_past_it():
    from urbandrive.env.route import COMMAND_AFTER, COMMAND_AHEAD, FOLLOW, random_route
    from urbandrive.sim.town import load_town

    route = random_route(load_town("town01"), np.random.default_rng(3), 250.0, 600.0)
    first = route.junctions[0]
    assert route.command_at(first.s_enter - COMMAND_AHEAD - 1.0) == FOLLOW
    for s in (first.s_enter - COMMAND_AHEAD + 1.0, (first.s_enter + first.s_exit) / 2,
              first.s_exit + COMMAND_AFTER - 1.0):
        assert route.command_at(s) == first.command
    after = first.s_exit + COMMAND_AFTER + 1.0  # town01's blocks are long: the next approach is further
    assert len(route.junctions) == 1 or route.junctions[1].s_enter - COMMAND_AHEAD > after
    assert route.command_at(after) == FOLLOW


def test_no_npc_behind_the_start_is_too_close_to_stop_for_the_standing_ego(make_env, tmp_path):
    """netgenerate's random town, dense: on this route's start edge an NPC at 14.7 m/s came up 25 m
    behind the standing ego and hit it 2.4 s in. At reset every NPC going the ego's way behind it is
    farther than its braking distance plus a margin (or taken out), and the start is safe."""
    from urbandrive.benchmark.evaluate import benchmark_options
    from urbandrive.benchmark.protocol import episodes
    from urbandrive.sim.generate import TownSpec, generate_town
    from urbandrive.sim.traffic import CLOSING_MARGIN, NPC_DECEL

    net = str(generate_town(TownSpec("random", "traffic_light"), tmp_path))
    spec = episodes(["train"], town=net)[7]
    env = make_env(town=net, density="dense")
    env.reset(seed=spec.seed, options=benchmark_options(spec))
    x0, y0, h0 = *env.car.position, env.car.heading
    for vid in libsumo.vehicle.getIDList():
        if vid == "ego":
            continue
        x, y = libsumo.vehicle.getPosition(vid)
        h = math.radians(90.0 - libsumo.vehicle.getAngle(vid))
        ahead = (x0 - x) * math.cos(h) + (y0 - y) * math.sin(h)
        beside = abs(-(x0 - x) * math.sin(h) + (y0 - y) * math.cos(h))
        if math.cos(h - h0) > 0.87 and beside < 2.0 and ahead > 0.0:
            assert ahead >= libsumo.vehicle.getSpeed(vid) ** 2 / (2 * NPC_DECEL) + CLOSING_MARGIN, vid
    for _ in range(50):  # 5 s standing: nobody drives into it
        *_, info = env.step(np.array([0.0, 0.0, 1.0]))
        assert info["collision_vehicle"] == 0
