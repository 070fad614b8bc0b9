"""The `urbandrive` command: a thin shell over library functions. Bad input exits 2 with a message."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from urbandrive.errors import UrbanDriveError


def _towns_build(args) -> dict:
    from urbandrive.sim.town import build_town, shipped_towns

    names = args.towns or shipped_towns()
    return {"built": [str(build_town(n)) for n in names]}


def _routes_make(args) -> dict:
    from urbandrive.benchmark.protocol import make_routes, write_routes
    from urbandrive.paths import ROUTES
    from urbandrive.sim.town import load_town, shipped_towns

    out = {}
    for name in args.towns or shipped_towns():
        town = load_town(name)
        routes = make_routes(town)
        write_routes(town, routes, ROUTES / f"{name}.toml")
        out[name] = len(routes)
    return {"routes": out}


def _evaluate(args) -> dict:
    from urbandrive.benchmark.evaluate import evaluate
    from urbandrive.benchmark.protocol import episodes

    conditions = [c.strip() for c in args.conditions.split(",") if c.strip()]
    specs = episodes(conditions, routes=args.routes, repetitions=args.repetitions, seed=args.seed,
                     town=args.town)
    out = Path(args.out or f"runs/evaluate/{args.driver.replace(':', '_').replace('/', '_')}-{args.density}")
    summary = evaluate(args.driver, specs, density=args.density, out=out, resume=args.resume,
                       progress=not args.no_progress)
    summary["out"] = str(out)
    if not args.json:
        for cond, block in summary["conditions"].items():
            print(f"{cond:>5}: success {block['success_rate']:6.1%} of {block['episodes']} "
                  f"failures {block['failures']}")
    return summary


def _drive(args) -> dict:
    from urbandrive.benchmark.protocol import town_routes
    from urbandrive.env.driving_env import EnvConfig, UrbanDriveEnv
    from urbandrive.rollouts.drivers import make_driver
    from urbandrive.rollouts.video import record
    from urbandrive.sim.town import load_town

    env = UrbanDriveEnv(EnvConfig(town=args.town, weather=args.weather, density=args.density),
                        render_mode="rgb_array")
    options = {"route": town_routes(load_town(args.town))[args.route]} if args.route is not None else None
    try:
        info = record(env, make_driver(args.driver), Path(args.out), seed=args.seed, options=options,
                      every=args.every)
    finally:
        env.close()
    return {"out": args.out, "success": info["success"], "failure": info["failure"], "t": info["t"]}


def _bench_env(args) -> dict:
    from urbandrive.bench.env_bench import bench_env

    return bench_env(args.town, args.density, args.steps, args.image_size)


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="urbandrive", description=__doc__)
    sub = p.add_subparsers(dest="command", required=True)

    towns = sub.add_parser("towns", help="shipped SUMO towns").add_subparsers(dest="what", required=True)
    b = towns.add_parser("build", help="rebuild town networks from their sources (netconvert)")
    b.add_argument("towns", nargs="*", help="town names (default: all shipped towns)")
    b.set_defaults(run=_towns_build)

    routes = sub.add_parser("routes", help="benchmark routes").add_subparsers(dest="what", required=True)
    r = routes.add_parser("make", help="(re)make the seeded route lists in scenarios/routes/")
    r.add_argument("towns", nargs="*", help="town names (default: all shipped towns)")
    r.set_defaults(run=_routes_make)

    e = sub.add_parser("evaluate", help="drive the NoCrash-like benchmark")
    e.add_argument("--driver", default="expert", help="expert (more kinds come with the policy)")
    e.add_argument("--conditions", default="train,nw,nt,ntw", help="comma list of train, nw, nt, ntw")
    e.add_argument("--density", default="dense", help="empty, regular or dense")
    e.add_argument("--town", default=None, help="replace the town of every condition (name or .net.xml)")
    e.add_argument("--routes", type=int, default=25, help="routes per condition (1..25)")
    e.add_argument("--repetitions", type=int, default=1, help="passes over the routes (weathers rotate)")
    e.add_argument("--seed", type=int, default=0)
    e.add_argument("--out", default=None, help="output folder (default runs/evaluate/DRIVER-DENSITY)")
    e.add_argument("--resume", action="store_true", help="continue an interrupted evaluation in --out")
    e.add_argument("--no-progress", action="store_true")
    e.add_argument("--json", action="store_true", help="end with one JSON line of the summary")
    e.set_defaults(run=_evaluate)

    d = sub.add_parser("drive", help="drive one episode and write a video (.gif / .mp4)")
    d.add_argument("--driver", default="expert")
    d.add_argument("--town", default="town01")
    d.add_argument("--weather", default="clear_noon")
    d.add_argument("--density", default="dense")
    d.add_argument("--route", type=int, default=None, help="benchmark route index (default: random)")
    d.add_argument("--seed", type=int, default=0)
    d.add_argument("--every", type=int, default=1, help="keep every N-th frame")
    d.add_argument("--out", default="episode.gif")
    d.add_argument("--json", action="store_true")
    d.set_defaults(run=_drive)

    bench = sub.add_parser("bench", help="speed benchmarks (JSON figures)").add_subparsers(dest="what",
                                                                                          required=True)
    be = bench.add_parser("env", help="env steps/s against bare SUMO and highway-env")
    be.add_argument("--town", default="town01")
    be.add_argument("--density", default="dense")
    be.add_argument("--steps", type=int, default=3000)
    be.add_argument("--image-size", type=int, default=64)
    be.set_defaults(run=_bench_env, json=True)
    return p


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    try:
        result = args.run(args)
    except UrbanDriveError as exc:
        print(f"urbandrive: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("urbandrive: interrupted; finished work is on disk (rerun with --resume)", file=sys.stderr)
        return 130
    if getattr(args, "json", False) or args.command in ("towns", "routes"):
        print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
