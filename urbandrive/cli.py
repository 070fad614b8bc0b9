"""The `urbandrive` command: a thin shell over library functions. Bad input exits 2 with a message."""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
from pathlib import Path

from urbandrive.errors import UrbanDriveError


def _towns_build(args) -> dict:
    from urbandrive.sim.town import build_town, shipped_towns

    names = args.towns or shipped_towns()
    return {"built": [str(build_town(n)) for n in names]}


def _towns_build_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument("towns", nargs="*", help="town names (default: all shipped towns)")


def _listed(text: str, cast=str) -> tuple:
    """The items of a comma list flag, stripped, empty ones left out, each through ``cast``."""
    return tuple(cast(v.strip()) for v in text.split(",") if v.strip())


def _town_specs(args) -> list:
    from urbandrive.benchmark.survey import town_set

    try:
        lanes, seeds = _listed(args.lanes, int), _listed(args.seeds, int)
    except ValueError as exc:
        raise UrbanDriveError(f"--lanes / --seeds take comma lists of integers ({exc})") from exc
    return town_set(_listed(args.layouts), _listed(args.junctions), lanes, seeds)


def _town_spec_flags(p: argparse.ArgumentParser, lanes: str) -> None:
    from urbandrive.sim.generate import JUNCTIONS, LAYOUTS

    p.add_argument("--layouts", default=",".join(LAYOUTS), help=f"comma list of {', '.join(LAYOUTS)} (default all)")
    p.add_argument("--junctions", default=",".join(JUNCTIONS),
                   help=f"comma list of {', '.join(JUNCTIONS)} (netgenerate's junction types; default all)")
    p.add_argument("--lanes", default=lanes, help=f"comma list of lanes per direction, 1..3 (default {lanes})")
    p.add_argument("--seeds", default="0", help="comma list of netgenerate seeds (default 0)")
    p.add_argument("--out", required=True, help="folder for the networks (and the survey's evaluations)")


def _towns_generate(args) -> dict:
    from urbandrive.sim.generate import generate_town

    return {"generated": [str(generate_town(spec, Path(args.out))) for spec in _town_specs(args)]}


def _towns_survey(args) -> dict:
    from urbandrive.benchmark.survey import SURVEY_FILE, survey

    table = survey(_town_specs(args), Path(args.out), density=args.density, routes=args.routes,
                   workers=args.workers, progress=not args.no_progress)
    for row in table.itertuples():
        print(f"{row.town}: refused: {row.refused}" if row.refused else
              f"{row.town}: success {row.success:.0%} of {row.episodes:.0f} ({row.density}); failures: vehicle "
              f"{row.failure_collision_vehicle:.0f}, pedestrian {row.failure_collision_pedestrian:.0f}, static "
              f"world {row.failure_collision_other:.0f}, timeout {row.failure_timeout:.0f}; sidewalk incursions "
              f"{row.sidewalk:.0f}")
    return {"survey": str(Path(args.out) / SURVEY_FILE)}


def _towns_generate_flags(p: argparse.ArgumentParser) -> None:
    _town_spec_flags(p, lanes="1")


def _towns_survey_flags(p: argparse.ArgumentParser) -> None:
    _town_spec_flags(p, lanes="1,2")
    p.add_argument("--density", default="regular", help="empty, regular or dense (default regular)")
    p.add_argument("--routes", type=int, default=25, help="benchmark routes per town (1..25; default 25)")
    p.add_argument("--workers", type=int, default=1, help="episodes driven in parallel processes (default 1)")
    p.add_argument("--no-progress", action="store_true")


def _routes_make(args) -> dict:
    from urbandrive.benchmark.protocol import ROUTE_SETS, route_set_routes, routes_file, write_routes
    from urbandrive.sim.town import load_town, shipped_towns

    out = {}
    for name in args.towns or shipped_towns():
        town = load_town(name)
        for route_set in ROUTE_SETS:
            routes = route_set_routes(town, route_set)
            write_routes(town, routes, routes_file(name, route_set), route_set)
            out[f"{name} {route_set}"] = len(routes)
    return {"routes": out}


def _routes_make_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument("towns", nargs="*", help="town names (default: all shipped towns)")


def _gained(driver: str, gain: float):
    """The factory of the policy driver ``driver`` (policy:RUN...) with the drive-time brake gain ``gain``."""
    from urbandrive.policy.config import check_brake_gain
    from urbandrive.policy.driver import PolicyFactory, driver_factory

    check_brake_gain(gain, "--brake-gain")
    factory = driver_factory(driver)
    if not isinstance(factory, PolicyFactory):
        raise UrbanDriveError(f"--brake-gain is a learned policy's drive-time rule; {driver} is not policy:RUN")
    return dataclasses.replace(factory, brake_gain=gain)


def _brake_gain_flag(p: argparse.ArgumentParser) -> None:
    p.add_argument("--brake-gain", type=float, default=None,
                   help="a policy's brake times this before CILRS's drive rules (default: the library's, "
                        "urbandrive/policy/config.py BRAKE_GAIN; 1: CILRS's agent)")


def _evaluate(args) -> dict:
    from urbandrive.benchmark.evaluate import evaluate
    from urbandrive.benchmark.protocol import NOCRASH_CONDITIONS, episodes, parse_condition_weathers
    from urbandrive.env.driving_env import EnvConfig

    # the flags left out take the library's defaults (written there only)
    density = args.density or EnvConfig.density
    conditions = list(NOCRASH_CONDITIONS) if args.conditions is None else list(_listed(args.conditions))
    routes = {"routes": args.routes} if args.routes is not None else {}
    weathers = parse_condition_weathers(args.weathers) if args.weathers else None
    specs = episodes(conditions, **routes, repetitions=args.repetitions, seed=_seed(args.seed), town=args.town,
                     new_town=args.new_town, weathers=weathers, per_route=args.weathers_per_route,
                     route_set=args.route_set)
    out = Path(args.out or f"runs/evaluate/{args.driver.replace(':', '_').replace('/', '_')}-{density}")
    given = {k: getattr(args, k) for k in ("workers", "envs", "timeout_cap", "blocked", "groups", "inference")
             if getattr(args, k) is not None}
    driver = args.driver if args.brake_gain is None else _gained(args.driver, args.brake_gain)
    summary = evaluate(driver, specs, density=density, out=out, resume=args.resume, backend=args.backend,
                       address=args.ray_address, progress=not args.no_progress, trace=args.trace, **given)
    summary["out"] = str(out)
    if not args.json:
        for cond, block in summary["conditions"].items():
            print(f"{cond:>5}: success {block['success_rate']:6.1%} of {block['episodes']} "
                  f"failures {block['failures']} red lights {block['infractions']['red_light']} "
                  f"sidewalk incursions {block['infractions']['sidewalk']}")
    return summary


def _evaluate_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument("--driver", default="expert", help="expert, expert+triangular, policy:RUN or policy:RUN1,RUN2")
    # defaults left out (None) are the library's own: evaluate(), EnvConfig, the protocol's NOCRASH_CONDITIONS
    p.add_argument("--workers", type=int, default=None, help="episodes driven in parallel processes (default 1)")
    p.add_argument("--envs", type=int, default=None,
                   help="a policy drives this many envs with one batched forward pass (default 8)")
    p.add_argument("--groups", type=int, default=None,
                   help="... taking turns in this many groups, so the network's work overlaps the simulations' "
                        "(default 1: all at once)")
    p.add_argument("--inference", default=None,
                   help="batched (default: --envs lockstep envs, one forward pass here) or worker (--workers "
                        "processes, each running the policy itself, one frame at a time)")
    p.add_argument("--conditions", default=None,
                   help="comma list of train, nw, nt, ntw, hw, htw (default the first four, NoCrash's; hw / htw: "
                        "town01 / the new town in the hard weathers, night, snow, fog)")
    p.add_argument("--density", default=None, help="empty, regular or dense (default dense)")
    p.add_argument("--town", default=None, help="replace the town of every condition (name or .net.xml)")
    p.add_argument("--new-town", default=None,
                   help="the town of nt, ntw and htw (default town02; town03 or a .net.xml)")
    p.add_argument("--routes", type=int, default=None, help="routes per condition (1..25; default 25)")
    p.add_argument("--route-set", default="benchmark",
                   help="benchmark (the test routes) or validation (disjoint routes for choosing settings)")
    p.add_argument("--weathers", default=None,
                   help="a condition's own weather list, e.g. nw:wet_sunset,soft_rain_sunset (NoCrash's two new "
                        "weathers); ';' between conditions (default: each condition's whole split)")
    p.add_argument("--weathers-per-route", default="1",
                   help="weathers of its condition each route is driven in: a count, or all (NoCrash; default 1)")
    p.add_argument("--repetitions", type=int, default=1, help="passes over the routes (weathers rotate)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--timeout-cap", type=float, default=None,
                   help="[s] > 0: end every episode after this long at most (quick checks, not NoCrash's timeout; "
                        "default 0: none)")
    p.add_argument("--blocked", type=float, default=None,
                   help="[s] > 0: an episode that stands this long where the expert would drive ends as failure "
                        "'blocked' (the CARLA Leaderboard's agent-blocked test; default 0: NoCrash's timeout only)")
    _brake_gain_flag(p)
    p.add_argument("--out", default=None, help="output folder (default runs/evaluate/DRIVER-DENSITY)")
    p.add_argument("--trace", action="store_true",
                   help="also write each episode's per-step trace to OUT/traces/ (a policy's with the expert's labels)")
    p.add_argument("--resume", action="store_true", help="continue an interrupted evaluation in --out")
    p.add_argument("--no-progress", action="store_true")
    p.add_argument("--json", action="store_true", help="end with one JSON line of the summary")
    _backend_args(p)


def _drive(args) -> dict:
    from urbandrive.benchmark.protocol import town_routes
    from urbandrive.env.driving_env import EnvConfig, UrbanDriveEnv
    from urbandrive.files import writable_folder
    from urbandrive.policy.driver import PolicyFactory, driver_factory
    from urbandrive.rollouts.video import record
    from urbandrive.sim.town import load_town

    if args.every < 1:
        raise UrbanDriveError(f"--every {args.every}: keep every N-th frame, N >= 1")
    _seed(args.seed)
    out = Path(args.out)
    writable_folder(out.parent, "--out")  # before the episode is driven, not after
    # the flags left out take EnvConfig's defaults (written there only); a policy sees its own camera
    config = EnvConfig(**{k: getattr(args, k) for k in ("town", "weather", "density") if getattr(args, k) is not None})
    routes = town_routes(load_town(config.town))
    if args.route is not None and not 0 <= args.route < len(routes):
        raise UrbanDriveError(f"--route {args.route}: town {config.town} has routes 0..{len(routes) - 1}")
    factory = driver_factory(args.driver) if args.brake_gain is None else _gained(args.driver, args.brake_gain)
    camera = factory.camera() if isinstance(factory, PolicyFactory) else {}
    env = UrbanDriveEnv(dataclasses.replace(config, **camera),
                        render_mode="rgb_array")
    options = {"route": routes[args.route]} if args.route is not None else None
    try:
        info = record(env, factory(), out, seed=args.seed, options=options, every=args.every)
    finally:
        env.close()
    return {"out": args.out, "success": info["success"], "failure": info["failure"], "t": info["t"]}


def _drive_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument("--driver", default="expert", help="expert or policy:RUN")
    p.add_argument("--town", default=None, help="(default town01)")
    p.add_argument("--weather", default=None, help="(default clear_noon)")
    p.add_argument("--density", default=None, help="empty, regular or dense (default dense)")
    p.add_argument("--route", type=int, default=None, help="benchmark route index (default: random)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--every", type=int, default=1, help="keep every N-th frame")
    _brake_gain_flag(p)
    p.add_argument("--out", default="episode.gif")
    p.add_argument("--json", action="store_true")


MAX_HOURS = 10_000.0  # [h] of driving one collection may ask for (--hours)


def _seed(seed: int, flag: str = "--seed") -> int:
    """``seed`` if it is a seed numpy and SUMO take (0..2**31-1), else an UrbanDriveError naming ``flag``."""
    if not 0 <= seed < 2**31:
        raise UrbanDriveError(f"{flag} {seed}: a whole number in 0..{2**31 - 1}")
    return seed


def _collect_config(args):
    """The CollectConfig of the collect flags."""
    from urbandrive.data.config import CollectConfig, resolve_weathers
    from urbandrive.data.store import FPS

    if (args.frames is None) == (args.hours is None):
        raise UrbanDriveError("give exactly one of --frames N or --hours H")
    # the flags left out take CollectConfig's defaults (written there only)
    given = {k: getattr(args, k) for k in ("town", "density", "every", "seed", "image_size", "view_ahead", "view_behind",
                                           "trail", "walker_size", "bar_depth",
                                           "min_route", "max_route", "recovery_views", "recovery_lateral",
                                           "recovery_yaw", "recovery_ahead", "recovery_speed")
             if getattr(args, k) is not None}
    if args.weathers is not None:
        given["weathers"] = resolve_weathers(args.weathers)
    every = given.get("every", CollectConfig.every)
    if args.hours is not None and not 0 < args.hours <= MAX_HOURS:
        raise UrbanDriveError(f"--hours {args.hours}: hours of driving, > 0 and at most {MAX_HOURS:g}")
    frames = args.frames if args.frames is not None else max(1, round(args.hours * 3600 * FPS / max(every, 1)))
    return CollectConfig(frames=frames, keep_failed=args.keep_failed, **given)


def _collect(args) -> dict:
    from urbandrive.data.collect import collect
    from urbandrive.rollouts.drivers import ExpertFactory

    config = _collect_config(args)
    factory = ExpertFactory.parse(args.driver)
    result = collect(config, factory, Path(args.out), workers=args.workers, resume=args.resume,
                     backend=args.backend, address=args.ray_address, progress=not args.no_progress,
                     driver_spec=args.driver)
    if not args.json:
        print(f"{result['out']}: {result['frames']} frames ({result['recovery_views']} of them recovery views, "
              f"{result['hours']:.2f} h driven) in {result['episodes']} episodes, {result['dropped']} dropped")
    return result


def _collect_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument("--driver", default="expert", help="expert, expert+triangular, expert+gaussian:s,t,b|FILE.json")
    # defaults left out (None) are CollectConfig's own (urbandrive/data/config.py)
    p.add_argument("--town", default=None, help="town name or .net.xml (default town01)")
    p.add_argument("--weathers", default=None,
                   help="train, new, hard, all or a comma list of weather names (default: train, the 4 training weathers)")
    p.add_argument("--density", default=None, help="empty, regular or dense (default dense)")
    p.add_argument("--frames", type=int, default=None, help="kept frames to collect (10 per second of driving / --every)")
    p.add_argument("--hours", type=float, default=None, help="... or hours of driving")
    p.add_argument("--every", type=int, default=None, help="store every N-th step (N x the driving per frame; default 1)")
    p.add_argument("--workers", type=int, default=2, help="rollout processes (one SUMO each)")
    p.add_argument("--seed", type=int, default=None, help="(default 0)")
    p.add_argument("--image-size", type=int, default=None, help="[px] square camera image (default 64)")
    p.add_argument("--view-ahead", type=float, default=None,
                   help="[m] the camera sees this far ahead of the car's centre (default 28)")
    p.add_argument("--view-behind", type=float, default=None, help="[m] ... and this far behind it (default 4)")
    p.add_argument("--trail", type=float, default=None,
                   help="[s] draw other road users also where they were this long ago, faded (default 0: no trail)")
    p.add_argument("--walker-size", type=float, default=None,
                   help="[m] side of the square each walker is drawn as (default 0.7)")
    p.add_argument("--bar-depth", type=float, default=None,
                   help="[m] paint each signal's stop bar this deep along its lane (default 0.8: a line)")
    p.add_argument("--min-route", type=float, default=None, help="[m] shortest random route (default 250)")
    p.add_argument("--max-route", type=float, default=None, help="[m] longest random route (default 600)")
    p.add_argument("--keep-failed", action="store_true", help="keep failed episodes (default: drop them)")
    p.add_argument("--recovery-views", type=int, default=None,
                   help="recovery views per stored step: poses displaced sideways and in yaw, labelled by the expert "
                        "(default 0)")
    p.add_argument("--recovery-lateral", type=float, default=None,
                   help="[m] their sideways displacement is drawn from [-M, M] (default 1.0)")
    p.add_argument("--recovery-yaw", type=float, default=None,
                   help="[rad] their yaw displacement is drawn from [-R, R] (default 0.25)")
    p.add_argument("--recovery-ahead", type=float, default=None,
                   help="[m] each view also moved forward or back by up to A m (default 0)")
    p.add_argument("--recovery-speed", type=float, default=None,
                   help="[m/s] each view labelled at a speed drawn from [0, S] instead of the ego's (default 0)")
    p.add_argument("--out", required=True, help="the store folder")
    p.add_argument("--resume", action="store_true", help="continue an interrupted collection in --out")
    p.add_argument("--no-progress", action="store_true")
    p.add_argument("--json", action="store_true", help="end with one JSON line of the summary")
    _backend_args(p)


def _data_info(args) -> dict:
    from urbandrive.data.inspect import info

    result = info(Path(args.store))
    if not args.json:
        print(f"{result['store']}: {result['frames']} frames ({result['hours']:.2f} h) in {result['episodes']} "
              f"episodes ({result['dropped_episodes']} dropped), driver {result['driver']}")
        skipped = result["skipped"]["empty_index_files"]
        if skipped or result["bad_label_frames"]:
            print(f"  skipped: {skipped} index file(s) without rows; {result['bad_label_frames']} frames with labels "
                  f"out of range - run `urbandrive data check {result['store']}`")
        for key in ("by_town", "by_weather", "by_command", "outcomes"):
            print(f"  {key.removeprefix('by_')}: {result[key]}")
    return result


def _data_info_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument("store")
    p.add_argument("--json", action="store_true")


def _data_check(args) -> dict:
    from urbandrive.data.inspect import check

    result = check(Path(args.store), repair=args.repair)
    if not args.json:
        print(f"{result['store']}: {'ok' if result['ok'] else 'BAD'} ({result['episodes']} episodes)")
        for ep, why in result["problems"].items():
            print(f"  bad episode {ep}: {why}" + ("  -> removed" if args.repair else ""))
        if result["problems"] and not args.repair:
            print("  run again with --repair to drop only these episodes")
        if args.repair:
            print(f"  removed {result['removed']} episode(s); {result['episodes']} good ones remain")
    args.exit_code = 0 if result["ok"] or args.repair else 1
    return result


def _data_check_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument("store")
    p.add_argument("--repair", action="store_true", help="remove the bad episodes (only those)")
    p.add_argument("--json", action="store_true")


def _backbone_size(args) -> dict:
    """PolicyConfig's width / blocks from --width / --blocks (only those given; only for --backbone resnet)."""
    size = {}
    if args.width is not None:
        size["width"] = args.width
    if args.blocks is not None:
        try:
            size["blocks"] = tuple(int(b) for b in args.blocks.split(","))
        except ValueError:
            raise UrbanDriveError(f"--blocks {args.blocks}: give 4 whole numbers separated by commas, "
                                  "e.g. 1,1,1,1") from None
    if size and args.backbone != "resnet":
        raise UrbanDriveError(f"--width / --blocks size --backbone resnet; {args.backbone} has a fixed size")
    return size


def _numbers(text: str, n: int, flag: str) -> tuple:
    """``n`` comma-separated numbers of ``flag``."""
    try:
        values = tuple(float(v) for v in text.split(","))
    except ValueError:
        values = ()
    if len(values) != n:
        raise UrbanDriveError(f"{flag} {text!r}: give {n} numbers separated by commas")
    return values


def _stores(text: str) -> list[Path]:
    """The store folders of ``--data`` (comma list; a folder whose own name holds a comma is one), each once."""
    if "," in text and Path(text).is_dir():
        return [Path(text)]
    roots = [Path(d.strip()) for d in text.split(",") if d.strip()]
    if not roots:
        raise UrbanDriveError(f"--data {text!r}: give one or more store folders, separated by commas")
    seen = {r.resolve() for r in roots}
    if len(seen) < len(roots):
        raise UrbanDriveError(f"--data {text!r} names a store twice; each store's frames would count twice")
    return roots


def _outside_stores(out: Path) -> None:
    """A run folder must not lie inside an episode store (its files would mix with the store's)."""
    for folder in (out.resolve(), *out.resolve().parents):
        if (folder / "store.json").is_file():
            raise UrbanDriveError(f"--out {out} lies inside the episode store {folder}; give a folder outside it")


def _training_setup(args) -> tuple:
    """(frame table, TrainConfig, PolicyConfig, camera env) of the training flags (``_training_args``)."""
    from urbandrive.data.frames import frame_table
    from urbandrive.policy.config import PolicyConfig, TrainConfig
    from urbandrive.policy.train import camera_config

    roots = _stores(args.data)
    _outside_stores(Path(args.out))
    env = camera_config(roots)
    config = TrainConfig(epochs=args.epochs, steps=args.steps, batch_size=args.batch_size, lr=args.lr, keep=args.keep,
                         schedule=args.schedule,
                         control_weights=_numbers(args.control_weights, 3, "--control-weights"),
                         brake_loss=args.brake_loss,
                         standstill_keep=args.standstill_keep, augment=args.augment,
                         braking_weight=args.braking_weight, turning_weight=args.turning_weight,
                         start_weight=args.start_weight, unseen_foe_weight=args.unseen_foe_weight, ema=args.ema,
                         seed=args.seed,
                         command_balance=args.command_balance, recovery=not args.no_recovery, device=args.device,
                         checkpoint_every=getattr(args, "checkpoint_every", 0))
    policy = PolicyConfig(backbone=args.backbone, **_backbone_size(args), image_size=int(env["image_size"]),
                          pretrained=args.pretrained or "", speed_input=not args.no_speed_input, pool=args.pool)
    return frame_table(roots), config, policy, env


def _train(args) -> dict:
    from urbandrive.policy.train import train

    table, config, policy, env = _training_setup(args)
    return train(table, Path(args.out), config=config, policy=policy, env=env,
                 init=Path(args.init) if args.init else None, resume=args.resume, progress=not args.no_progress)


def _train_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument("--data", required=True, help="comma list of store folders")
    p.add_argument("--out", required=True, help="run folder (policy.pt, last.pt, metrics.csv, tb/)")
    p.add_argument("--init", default=None, help="start from this policy (run folder or .pt)")
    _training_args(p)
    p.add_argument("--resume", action="store_true", help="continue an interrupted run in --out")
    p.add_argument("--no-progress", action="store_true")
    p.add_argument("--json", action="store_true")


def _curves(args) -> dict:
    from urbandrive.algorithms.curves import CURVES_FILE, CurvesConfig, learning_curves
    from urbandrive.reports.plots import learning_curves as plot_curves

    table, config, policy, env = _training_setup(args)
    curves = CurvesConfig(densities=_listed(args.densities),
                          condition=args.condition, route_set=args.route_set, routes=args.routes,
                          timeout_cap=args.timeout_cap, envs=args.envs,
                          seed=args.eval_seed,
                          **({} if args.brake_gain is None else {"brake_gain": args.brake_gain}))
    out = Path(args.out)
    result = learning_curves(table, out, train_config=config, policy=policy, env=env, config=curves,
                             progress=not args.no_progress,
                             after_checkpoint=lambda so_far: plot_curves(so_far, out / "curves.png"))
    if not args.json:
        print(result[["step", "samples", "density", "success", "route_completion", "steer_slope"]].to_string(index=False))
    return {"out": str(out), "table": str(out / CURVES_FILE), "plot": str(out / "curves.png"),
            "rows": result.to_dict(orient="records")}


def _curves_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument("--data", required=True, help="comma list of store folders")
    p.add_argument("--out", required=True, help="folder: run/, evals/, curves.csv, curves.png")
    _training_args(p)
    p.add_argument("--checkpoint-every", type=int, required=True, help="optimiser steps between measured checkpoints")
    p.add_argument("--densities", default="empty,regular,dense", help="comma list of traffic densities to drive")
    p.add_argument("--condition", default="train", help="benchmark condition whose town and weathers are driven")
    p.add_argument("--route-set", default="validation",
                   help="validation (default: choices are not made on the test routes) or benchmark")
    p.add_argument("--routes", type=int, default=25, help="routes per density and checkpoint")
    p.add_argument("--timeout-cap", type=float, default=0.0, help="[s] > 0: shorter episodes (0: NoCrash's timeout)")
    p.add_argument("--envs", type=int, default=8, help="envs driven at once by one batched policy")
    p.add_argument("--eval-seed", type=int, default=0, help="seed of the benchmark episodes")
    _brake_gain_flag(p)
    p.add_argument("--no-progress", action="store_true")
    p.add_argument("--json", action="store_true")


def _study_list() -> dict:
    from urbandrive.algorithms.criteria import CRITERIA
    from urbandrive.algorithms.preset import load_preset, preset_names
    from urbandrive.algorithms.strategies.registry import bases

    presets = {n: load_preset(n) for n in preset_names()}
    print("presets:")
    for name, p in presets.items():
        print(f"  {name:11} {', '.join(p.variants)} | {p.iterations} iterations, {p.seeds} seed(s) - {p.description}")
    print("variants (add + for triangular-perturbed expert data, (e) for the ensemble of all iterations):")
    for base, cls in bases().items():
        print(f"  {base:11} {cls.bases[base]}")
    print(f"criteria of da-cs / da-rb (as da-rb+/NAME): {', '.join(CRITERIA)} (default ae_b)")
    return {"presets": list(presets), "variants": list(bases()), "criteria": list(CRITERIA)}


def _study_estimate(config, args) -> dict:
    from urbandrive.algorithms.cost import Rates, estimate
    from urbandrive.config import assignments, from_dict

    result = estimate(config, from_dict(Rates, assignments(args.rate, "--rate", Rates), "--rate"), cores=args.cores)
    if not args.json:
        print(f"{config.name}: {result['sim_core_hours']} simulation core-hours, {result['network_hours']} hours of "
              f"network work (training + inference; a GPU shortens these), about {result['wall_hours_on_cores']} h "
              f"on {args.cores} cores at {result['rates']}")
    return result


def _study(args, variants=None) -> dict:
    from urbandrive.algorithms.preset import load_preset

    if getattr(args, "list", False):
        return _study_list()
    config = load_preset(args.preset, args.set)
    if getattr(args, "estimate", False):
        return _study_estimate(config, args)
    from urbandrive.algorithms.study import Study  # the simulator and torch: only to run the study
    from urbandrive.reports.report import write_report

    root = Path(args.out or f"runs/study/{config.name}")
    study = Study(config, root, resume=args.resume, progress=not args.no_progress, backend=args.backend,
                  address=args.ray_address)
    try:
        result = study.run(variants)
    finally:
        study.close()
    if variants is None:
        result["report"] = str(write_report(root, args.report_dir))
        print(f"report: {result['report']}")
    return result


def _preset_args(p: argparse.ArgumentParser) -> None:
    """The flags of ``study`` and ``iterate``."""
    p.add_argument("--preset", default="quick", help="preset name in scenarios/presets or a .toml path")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="override a preset key")
    p.add_argument("--out", default=None, help="study folder (default runs/study/PRESET)")
    p.add_argument("--resume", action="store_true", help="continue the study in --out; finished stages are kept")
    p.add_argument("--no-progress", action="store_true")
    p.add_argument("--json", action="store_true")
    _backend_args(p)


def _study_flags(p: argparse.ArgumentParser) -> None:
    _preset_args(p)
    p.add_argument("--list", action="store_true", help="show presets, variants and criteria")
    p.add_argument("--estimate", action="store_true",
                   help="print the preset's work and machine-hours (measured rates) instead of running it")
    p.add_argument("--rate", action="append", default=[], metavar="KEY=VALUE",
                   help="with --estimate: a throughput of your machine (see urbandrive/algorithms/cost.py)")
    p.add_argument("--cores", type=int, default=2, help="with --estimate: CPU cores running simulations")
    p.add_argument("--report-dir", default=None, help="where the report goes (default reports/PRESET)")


def _iterate(args) -> dict:
    return _study(args, variants=[args.variant])


def _iterate_flags(p: argparse.ArgumentParser) -> None:
    _preset_args(p)
    p.add_argument("--variant", required=True, help="e.g. da-rb+, dagger, da-rb+/unc")


def _readable_study(run: Path) -> None:
    """The files ``report`` reads from a study folder are readable, else one line naming the damaged one."""
    from urbandrive.files import read_json, read_parquet

    fix = f"rerun `urbandrive study --resume --out {run}` (with its preset), which writes them again"
    if (run / "study.json").is_file():
        config = read_json(run / "study.json", "the study's settings", fix)
        if "name" not in config or not isinstance(config.get("conditions"), list):
            raise UrbanDriveError(f"{run / 'study.json'} lacks its name or conditions; {fix}")
    for name in ("results.parquet", "iterations.parquet"):
        if (run / name).is_file():
            table = read_parquet(run / name, "the study's table", fix)
            if name == "results.parquet" and not {"variant", "condition", "success"} <= set(table):
                raise UrbanDriveError(f"{run / name} is not a study's results table; {fix}")


def _report(args) -> dict:
    from urbandrive.reports.report import write_report

    _readable_study(Path(args.study_dir))
    path = write_report(Path(args.study_dir), Path(args.out) if args.out else None)
    print(f"report: {path}")
    return {"report": str(path)}


def _report_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument("study_dir", metavar="RUN", help="study folder")
    p.add_argument("--out", default=None, help="report folder (default reports/<preset name>)")
    p.add_argument("--json", action="store_true")


def _compare(args) -> dict:
    from urbandrive.reports.compare import compare, markdown

    print(markdown(compare(args.arms)))
    return {"arms": args.arms}


def _compare_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument("arms", nargs="+", metavar="EVAL[,EVAL...]",
                   help="an evaluation folder (evaluate --out), or folders joined by commas: one arm, its members "
                        "paired member by member with another arm of as many")


def _bench_collect(args) -> dict:
    from urbandrive.bench.collect_bench import bench_collect

    return bench_collect(args.frames, args.town, args.density, args.read_gb, backend=args.backend,
                         address=args.ray_address)


def _bench_collect_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument("--frames", type=int, default=6000)
    p.add_argument("--town", default="town01")
    p.add_argument("--density", default="dense")
    p.add_argument("--read-gb", type=float, default=10.0, help="size of the store the memory test reads")
    _backend_args(p)


def _bench_train(args) -> dict:
    from urbandrive.bench.train_bench import CANDIDATES, bench_train

    return bench_train(args.steps, args.frames, args.backbone, args.image_size, args.batch_size, args.device,
                       args.loader_workers, size=_backbone_size(args),
                       candidates=CANDIDATES if args.candidates is None else tuple(args.candidates))


def _bench_train_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument("--steps", type=int, default=30)
    p.add_argument("--frames", type=int, default=3000, help="size of the store collected for the loop")
    p.add_argument("--backbone", default="resnet", help="the backbone of the loop's figures (as train's)")
    p.add_argument("--width", type=int, default=None, help="with --backbone resnet (as train's)")
    p.add_argument("--blocks", default=None, help="with --backbone resnet (as train's)")
    p.add_argument("--candidates", nargs="*", default=None, metavar="SPEC",
                   help="backbones timed side by side (model alone, interleaved): resnet18, resnet34 or "
                        "resnet:WIDTH:B1,B2,B3,B4 (default resnet18 and three small resnets; none: skip)")
    p.add_argument("--image-size", type=int, default=64)
    p.add_argument("--batch-size", type=int, default=120)
    p.add_argument("--device", default="auto")
    p.add_argument("--loader-workers", type=int, default=0)


def _bench_drive(args) -> dict:
    from urbandrive.bench.drive_bench import bench_drive

    return bench_drive(args.steps, args.town, args.density, args.image_size, args.backbone)


def _bench_drive_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument("--steps", type=int, default=1600, help="env steps per measurement")
    p.add_argument("--town", default="town01")
    p.add_argument("--density", default="dense")
    p.add_argument("--image-size", type=int, default=64)
    p.add_argument("--backbone", default="resnet", help="resnet (width 16, blocks 1,1,1,1), resnet18 or resnet34")


def _bench_eval(args) -> dict:
    from urbandrive.bench.eval_bench import bench_eval

    try:
        groups = _listed(args.groups, int)
    except ValueError:
        raise UrbanDriveError(f"--groups {args.groups}: a comma list of whole numbers (e.g. 1,2)") from None
    return bench_eval(args.routes, args.policy, args.condition, args.density, args.workers, args.envs,
                      args.timeout_cap, groups, args.in_worker)


def _bench_eval_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument("--routes", type=int, default=16, help="routes of the condition, each in its weather (1..25)")
    p.add_argument("--policy", default=None,
                   help="policy:RUN to drive (default: an untrained CILRS riding along the expert, so both arms "
                        "drive the same trajectories)")
    p.add_argument("--condition", default="train", help="the benchmark condition whose episodes are driven")
    p.add_argument("--density", default="dense")
    p.add_argument("--workers", type=int, default=2, help="the expert's processes (as a study's workers)")
    p.add_argument("--envs", type=int, default=8, help="the policy's lockstep envs (as a study's eval_envs)")
    p.add_argument("--timeout-cap", type=float, default=0.0, help="[s] > 0: cap every episode (quick runs)")
    p.add_argument("--groups", default="1",
                   help="the policy's envs take turns in this many groups (a comma list drives one learner arm "
                        "each, side by side; the first is 'learner')")
    p.add_argument("--in-worker", action="store_true",
                   help="one more arm: the policy run in each of --workers processes itself (evaluate --inference worker)")


def _bench_env(args) -> dict:
    from urbandrive.bench.env_bench import bench_env

    return bench_env(args.town, args.density, args.steps, args.image_size)


def _bench_env_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument("--town", default="town01")
    p.add_argument("--density", default="dense")
    p.add_argument("--steps", type=int, default=3000)
    p.add_argument("--image-size", type=int, default=64)


def _training_args(p: argparse.ArgumentParser) -> None:
    """The flags of a training run (``train`` and ``curves``); their defaults are the configs' own."""
    from urbandrive.policy.config import PolicyConfig, TrainConfig

    pol, tr = PolicyConfig(), TrainConfig()
    p.add_argument("--pretrained", default=None, help="torchvision state dict of the backbone (e.g. ImageNet)")
    p.add_argument("--backbone", default=pol.backbone,
                   help="resnet (sized by --width and --blocks), or torchvision's resnet18 or resnet34")
    p.add_argument("--width", type=int, default=None,
                   help=f"with --backbone resnet: channels of the first stage (stages w, 2w, 4w, 8w; default "
                        f"{pol.width})")
    p.add_argument("--blocks", default=None,
                   help=f"with --backbone resnet: BasicBlocks per stage, 4 numbers (default "
                        f"{','.join(map(str, pol.blocks))}; 2,2,2,2 at width 64 is resnet18)")
    p.add_argument("--epochs", type=int, default=tr.epochs)
    p.add_argument("--steps", type=int, default=tr.steps, help="stop after N optimiser steps (overrides --epochs)")
    p.add_argument("--batch-size", type=int, default=tr.batch_size)
    p.add_argument("--lr", type=float, default=tr.lr)
    p.add_argument("--control-weights", default=",".join(map(str, tr.control_weights)),
                   help="loss weights of steer, throttle, brake (CILRS's 0.5,0.45,0.05)")
    p.add_argument("--brake-loss", default=tr.brake_loss,
                   help="the brake's error: l1 (CILRS's, fits the labels' median) or l2 (squared, their mean)")
    p.add_argument("--schedule", default=tr.schedule,
                   help="learning rate: plateau (cut after epochs without improvement) or cosine (down to 0 "
                        "over the run's steps)")
    p.add_argument("--ema", type=float, default=tr.ema,
                   help="> 0: policy.pt holds a moving average of the weights with this decay per step (e.g. "
                        "0.999), the last weights go to raw.pt; 0: the weights as trained")
    p.add_argument("--keep", default=tr.keep, help="policy.pt: best (validation loss, early stopping) or last epoch")
    p.add_argument("--standstill-keep", type=float, default=tr.standstill_keep,
                   help="share of standing frames drawn into each epoch (0.25: a quarter, fewer 'stay stopped' frames)")
    p.add_argument("--braking-weight", type=float, default=tr.braking_weight,
                   help="loss weight of frames in which the expert brakes while moving (1: as every frame)")
    p.add_argument("--turning-weight", type=float, default=tr.turning_weight,
                   help="loss weight of frames in which the expert steers harder than 0.3 while moving")
    p.add_argument("--start-weight", type=float, default=tr.start_weight,
                   help="loss weight of frames in which the expert sets off (throttle > 0.3 below 1 m/s)")
    p.add_argument("--unseen-foe-weight", type=float, default=tr.unseen_foe_weight,
                   help="loss weight of frames whose expert label waits for a foe the image does not show "
                        "(the store's unseen_foe column; 0: leave them out)")
    p.add_argument("--pool", default=pol.pool,
                   help="how the backbone's last feature map reaches the heads: avg (CILRS's global "
                        "average) or flatten (kept whole, so the heads know where a thing is in the frame)")
    p.add_argument("--no-speed-input", action="store_true",
                   help="withhold the measured speed from the policy (an ablation of CILRS's speed input)")
    p.add_argument("--command-balance", type=float, default=tr.command_balance,
                   help="0: frames as they come; 1: each command an equal share of every epoch; between: a mix")
    p.add_argument("--no-recovery", action="store_true", help="leave the data's recovery views out")
    p.add_argument("--augment", action="store_true",
                   help="photometric augmentation of the training images (brightness, contrast, tint, noise)")
    p.add_argument("--seed", type=int, default=tr.seed)
    p.add_argument("--device", default=tr.device, help="auto (CUDA when present), cpu or cuda")


def _backend_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--backend", default="local",
                   help="local (processes on this machine) or ray (actors on a Ray cluster; pip install -e '.[cluster]')")
    p.add_argument("--ray-address", default=None,
                   help="Ray cluster to join: auto or HOST:PORT (default: start a local one)")


#: Every command: (name or (group, name), help, flags function, handler, set_defaults).
COMMANDS = (
    (('towns', 'build'), "rebuild town networks from their sources (netconvert)",
     _towns_build_flags, _towns_build, {}),
    (('towns', 'generate'), "make towns with SUMO's netgenerate (grid, spider, random layouts; sidewalks and "
                            "crossings guessed)", _towns_generate_flags, _towns_generate, {}),
    (('towns', 'survey'), "generate towns and drive the expert on each; a table of success and failures per town",
     _towns_survey_flags, _towns_survey, {"local_workers": True}),
    (('routes', 'make'), "(re)make the seeded route lists in scenarios/routes/",
     _routes_make_flags, _routes_make, {}),
    ('evaluate', "drive the NoCrash-like benchmark",
     _evaluate_flags, _evaluate, {"local_workers": True}),
    ('drive', "drive one episode and write a video (.gif / .mp4)",
     _drive_flags, _drive, {}),
    ('collect', "collect a dataset of driven episodes into an episode store",
     _collect_flags, _collect, {"local_workers": True}),
    (('data', 'info'), "frames, hours, breakdown by town / weather / command, outcomes",
     _data_info_flags, _data_info, {}),
    (('data', 'check'), "verify every shard against the index and its checksum",
     _data_check_flags, _data_check, {}),
    ('train', "train the conditional ResNet policy on episode stores",
     _train_flags, _train, {}),
    ('curves', "learning curves: train BC for a budget, drive and probe it at checkpoints",
     _curves_flags, _curves, {"local_workers": True}),
    ('study', "run a data-aggregation study end to end and write its report",
     _study_flags, _study, {"local_workers": True}),
    ('iterate', "run one variant's iterations (and the shared stages it needs)",
     _iterate_flags, _iterate, {"local_workers": True}),
    ('report', "write the report of a study folder",
     _report_flags, _report, {}),
    ('compare', "benchmark evaluations side by side: success, failures, collisions per km, red lights, and "
                "against the first: Fisher's p and the paired episodes' wins, losses and McNemar's p",
     _compare_flags, _compare, {}),
    (('bench', 'env'), "env steps/s against bare SUMO and highway-env",
     _bench_env_flags, _bench_env, {"json": True}),
    (('bench', 'collect'), "collection frames/s with 1 and 2 workers; Dataset read rate and memory; "
                           "--backend ray: the same on Ray, beside local",
     _bench_collect_flags, _bench_collect, {"json": True, "local_workers": True}),
    (('bench', 'train'), "training samples/s from the store against the model alone",
     _bench_train_flags, _bench_train, {"json": True, "local_workers": True}),
    (('bench', 'drive'), "policy steps/s driving 1 and 8 envs with one batched policy",
     _bench_drive_flags, _bench_drive, {"json": True, "local_workers": True}),
    (('bench', 'eval'), "the benchmark's episodes by the expert and by a policy side by side: steps/s, "
                        "episodes/min and where a step's CPU time goes",
     _bench_eval_flags, _bench_eval, {"json": True, "local_workers": True}),
)
GROUPS = {"towns": "SUMO towns: shipped and generated", "routes": "benchmark routes", "data": "inspect episode stores",
          "bench": "speed benchmarks (JSON figures)"}  # help of each command group


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="urbandrive", description=__doc__)
    sub = p.add_subparsers(dest="command", required=True)
    groups = {}
    for name, help_text, flags, run, defaults in COMMANDS:
        where = sub
        if isinstance(name, tuple):
            if name[0] not in groups:
                groups[name[0]] = sub.add_parser(name[0], help=GROUPS[name[0]]).add_subparsers(dest="what",
                                                                                               required=True)
            where, name = groups[name[0]], name[1]
        command = where.add_parser(name, help=help_text)
        flags(command)
        command.set_defaults(run=run, **defaults)
    return p


def _starts_local_workers(args) -> bool:
    """Will this command start worker processes on this machine?"""
    if not getattr(args, "local_workers", False) or getattr(args, "backend", "local") != "local":
        return False
    return not (getattr(args, "list", False) or getattr(args, "estimate", False))


class Terminated(KeyboardInterrupt):
    """SIGTERM (``kill PID``, a scheduler's stop): unwound like Ctrl-C, so every ``finally`` runs."""


def _terminate(signum, frame) -> None:
    """On SIGTERM: end this process's local workers at once (Ctrl-C reaches them through the terminal,
    SIGTERM only this process; a pool's close would otherwise wait for their episodes), then unwind."""
    import multiprocessing

    for child in multiprocessing.active_children():
        child.terminate()
    raise Terminated


def _on_sigterm(handler):
    """Install ``handler`` for SIGTERM where this thread may (the main thread); the one it replaces."""
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread():
        return None
    return signal.signal(signal.SIGTERM, handler)


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    if _starts_local_workers(args):
        from urbandrive.rollouts.forkserver import launch_fork_server

        launch_fork_server()  # it imports the workers' libraries on another core while this one imports its own
    before = _on_sigterm(_terminate)
    try:
        result = args.run(args)
    except UrbanDriveError as exc:
        print(f"urbandrive: error: {exc}", file=sys.stderr)
        return 2
    except Terminated:
        print("urbandrive: terminated (SIGTERM); finished work is on disk (rerun with --resume)", file=sys.stderr)
        return 143
    except KeyboardInterrupt:
        print("urbandrive: interrupted; finished work is on disk (rerun with --resume)", file=sys.stderr)
        return 130
    except OSError as exc:
        from urbandrive.files import NO_SPACE, no_space

        if exc.errno not in NO_SPACE:
            raise
        print(f"urbandrive: error: {no_space(exc.filename)}", file=sys.stderr)
        return 1
    finally:
        if before is not None:
            _on_sigterm(before)
    if getattr(args, "json", False) or args.command in ("towns", "routes"):
        print(json.dumps(result))
    return getattr(args, "exit_code", 0)


if __name__ == "__main__":
    sys.exit(main())
