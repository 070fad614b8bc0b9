"""`urbandrive report RUN`: the study's tables and figures, side by side with the paper's numbers.

Writes ``reports/<name>/``: ``report.md``, every table as CSV, ``results.parquet`` (one row per
benchmark episode) and ``iterations.parquet``, and the PNG figures.
"""

from __future__ import annotations

import dataclasses
import json
import shutil
from pathlib import Path

import pandas as pd

from urbandrive.algorithms.layout import EXPERT
from urbandrive.algorithms.strategies.dagger import DAgger
from urbandrive.algorithms.variants import parse_variant
from urbandrive.benchmark.protocol import CONDITIONS, NOCRASH_CONDITIONS
from urbandrive.env.driving_env import INFRACTIONS, EnvConfig
from urbandrive.env.weather import weather_names
from urbandrive.errors import UrbanDriveError
from urbandrive.files import atomic_write, writable_folder
from urbandrive.reports import plots
from urbandrive.reports.seeds import detectable, pool, seed_pairs, seed_spread
from urbandrive.reports.tables import (
    EPISODE,
    PENALTIES,
    by_weather,
    cells,
    detectable_difference,
    final_iterations,
    holm,
    infractions,
    leaderboard,
    mcnemar_p,
    percent_of_expert,
    pivot,
    success_test,
)

#: the variants the paper's questions are about, by their names in Table 1 (parsed: a base the registry
#: no longer holds fails here)
BASELINE, DAGGER, DA_RB, DA_RB_E = (parse_variant(n).name for n in ("cilrs+", "dagger+", "da-rb+", "da-rb+(e)"))
#: success % on dense, Prakash et al. 2020: Table 3 (Train / NW / NT / NTW) and Table 2.
PAPER_TABLE3 = {"expert": (71, 72, 41, 43), "cilrs+": (45, 39, 23, 26), "dart": (50, 37, 26, 21),
                "da-rb+": (62, 60, 34, 25), "da-rb+(e)": (66, 56, 36, 35)}
PAPER_TABLE2 = {("dagger", "train"): (46, 46, 36), ("da-rb+", "train"): (47, 63, 63), ("da-rb+", "nw"): (31, 48, 60)}
PAPER_CONDITIONS = NOCRASH_CONDITIONS
PENALTY_NAMES = {"collision_pedestrian": "pedestrian", "collision_vehicle": "vehicle", "collision_other": "static",
                 "red_light": "red light"}  # the Leaderboard's names of PENALTIES' infractions


def _drive_rules(config: dict) -> str:
    """The drive-time rules every learner of a study config drove with, in words."""
    gain = config.get("brake_gain")
    rules = "then CILRS's agent's rules (brake < 0.05 -> 0; throttle > brake -> brake 0)"
    if gain is None:
        return ("Drive-time rules: not recorded (a study made before urbandrive recorded its brake gain); "
                f"every learner's controls clipped to the action box, {rules}.")
    return (f"Drive-time rules, the same for every learner, on-policy and in the benchmark: the network's brake "
            f"x {gain:g} (at most 1; `brake_gain`, 1 is CILRS's agent), {rules}. DA-CS's and DA-RB's brake-error "
            "criteria score this executed brake against the expert's.")


def _weathers(config: dict, conditions: list[str]) -> str:
    """Each condition's weathers and how many of them each route drove, from a study config."""
    lists = config.get("condition_weathers")
    per_route = config.get("weathers_per_route", 1)
    count = "every weather of its condition (NoCrash's count)" if per_route == 0 else (
        f"{per_route} of its condition's weathers (they rotate over the routes)")
    if lists is None:
        return (f"Weathers: those of the weather split of the urbandrive that ran this study (not recorded); each "
                f"route in {count} per repetition.")
    return ("Weathers: " + "; ".join(f"{c.upper()} {', '.join(lists[c])}" for c in conditions if c in lists)
            + f". Each route in {count} per repetition.")


def paper_built(final: pd.DataFrame, conditions: list[str]) -> dict[str, str]:
    """Condition -> why it is not built as the paper's ('' where it is): one of the paper's four, in its
    town (town01 / town02, the stand-ins of CARLA's Town01 / Town02) and driven in every weather of its
    split, CARLA 0.8.4's (not a weather list of its own, not an older split)."""
    out = {}
    for cond in conditions:
        rows = final[final["condition"] == cond]
        town, split = CONDITIONS.get(cond, ("", ""))
        want, driven = set(weather_names(split)) if split else set(), set(rows["weather"])
        towns = sorted(set(rows["town"]))
        if cond not in PAPER_CONDITIONS:
            out[cond] = "not a condition of the paper (this project's hard weathers)"
        elif towns != [town]:
            out[cond] = f"drove {'/'.join(towns)}, not {town}"
        elif not driven <= want:
            out[cond] = f"drove weathers outside CARLA 0.8.4's {split} split ({', '.join(sorted(driven - want))})"
        elif driven != want:
            out[cond] = f"drove {len(driven)} of the {len(want)} weathers of its split"
        else:
            out[cond] = ""
    return out


def _d0_hours(data: dict) -> str:
    """D0 as driven, of a study config's ``data`` table (a CollectConfig)."""
    every = int(data["every"])
    hours = data["frames"] * every / 36000
    views = int(data["recovery_views"])
    densities = [d.strip() for d in str(data.get("density", "")).split(",") if d.strip()]
    return (f"{hours:.2f} h of driving at 10 fps" + (f", one step in {every} stored" if every > 1 else "")
            + (f", in {' and '.join(densities)} traffic in turn" if len(densities) > 1 else "")
            + (f"; up to {views} recovery views per stored frame (poses displaced up to "
               f"±{data['recovery_lateral']:g} m and ±{data['recovery_yaw']:g} rad"
               + (f" and ±{data['recovery_ahead']:g} m along the heading" if data.get("recovery_ahead") else "")
               + (f", at speeds drawn from 0-{data['recovery_speed']:g} m/s" if data.get("recovery_speed") else "")
               + ", labelled by the expert) in every variant's D0, as the paper's side cameras" if views else "")
            + (f"; other road users also drawn where they were {data['trail']:g} s before" if data.get("trail")
               else "")
            + (f"; walkers drawn as {data['walker_size']:g} m squares"
               if data.get("walker_size", EnvConfig.walker_size) != EnvConfig.walker_size else "")
            + (f"; signals painted {data['bar_depth']:g} m deep along their lanes"
               if data.get("bar_depth", EnvConfig.bar_depth) != EnvConfig.bar_depth else ""))


def _camera(data: dict) -> str:
    """What the top-down camera of a study config's ``data`` table covers."""
    ahead, behind = (data.get(k, getattr(EnvConfig, k)) for k in ("view_ahead", "view_behind"))
    return f"of the road {ahead:g} m ahead of the car to {behind:g} m behind it"


def _backbone(policy: dict) -> str:
    if policy["backbone"] != "resnet":
        return str(policy["backbone"])
    return f"resnet of width {policy['width']} and blocks {tuple(policy['blocks'])}"


def _md(table: pd.DataFrame) -> str:
    table = table.reset_index()
    head = "| " + " | ".join(str(c) for c in table.columns) + " |"
    rule = "|" + "---|" * len(table.columns)
    rows = ["| " + " | ".join("" if pd.isna(v) else str(v) for v in row) + " |" for row in table.itertuples(index=False)]
    return "\n".join([head, rule, *rows])


def _infraction_cells(t: pd.DataFrame) -> pd.DataFrame:
    """``tables.infractions`` for reading: 'count (per km)' cells, one row per variant and condition."""
    out = t[["variant", "condition", "episodes"]].assign(km=t["km"].round(1))
    for k in INFRACTIONS:
        rate = t[f"{k}_per_km"].map(lambda r: "-" if pd.isna(r) else f"{r:.2f}")
        out[k.replace("collision_", "collision: ").replace("_", " ")] = t[k].astype(str) + " (" + rate + ")"
    return out.set_index(["variant", "condition"])


POOLED = "all"  # the condition name of the NoCrash conditions' episodes together (the hard weathers apart)


def _weather_cells(t: pd.DataFrame) -> pd.DataFrame:
    cells = t.assign(cell=[f"{s} / {n} · {o} · {w}" for s, n, o, w in
                           zip(t["successes"], t["episodes"], t["collision_other"], t["sidewalk"])])
    return cells.pivot_table(index=["split", "weather"], columns="variant", values="cell", aggfunc="first",
                             sort=False)


def _towns(results: pd.DataFrame, conditions: list[str]) -> str:
    """'TRAIN town01, NT town03, ...': the town each condition drove."""
    towns = results.groupby("condition")["town"].unique()
    return ", ".join(f"{c.upper()} {'/'.join(sorted(towns[c]))}" for c in conditions if c in towns.index)


def _episodes(results: pd.DataFrame, variant: str, condition: str) -> pd.DataFrame:
    """The episodes of ``variant`` in ``condition`` (``POOLED``: in all NoCrash conditions; HW / HTW are
    never pooled with them)."""
    where = (results["condition"].isin(NOCRASH_CONDITIONS) if condition == POOLED
             else results["condition"] == condition)
    return results[(results["variant"] == variant) & where]


def _rate(results: pd.DataFrame, variant: str, condition: str) -> tuple[int, int]:
    """Successes and episodes of ``variant`` in ``condition`` (``POOLED``: in all NoCrash conditions)."""
    r = _episodes(results, variant, condition)
    return int(r["success"].sum()), len(r)


def _comparisons(final: pd.DataFrame, conditions: list[str]) -> dict[tuple, tuple[float, float, str]]:
    """Every comparison the report makes, (variant, other, condition) -> (p, Holm-corrected p over all of
    them, the test: ``success_test``'s McNemar on paired episodes or Fisher): each final policy against
    CILRS+ and the expert, and DA-RB+ against DAgger+, in each condition and over all conditions pooled."""
    variants = list(final["variant"].unique())
    conditions = [*conditions, POOLED] if len([c for c in conditions if c in NOCRASH_CONDITIONS]) > 1 else conditions
    pairs = [(v, other, cond) for other in (BASELINE, EXPERT) if other in variants
             for v in variants if v not in (EXPERT, other) for cond in conditions]
    if DA_RB in variants and DAGGER in variants:
        pairs += [(DA_RB, DAGGER, cond) for cond in conditions]
    sides = {(a, b, c): (_episodes(final, a, c), _episodes(final, b, c)) for a, b, c in pairs}
    sides = {k: ab for k, ab in sides.items() if len(ab[0]) and len(ab[1])}  # both sides have episodes
    tested = [success_test(*ab) for ab in sides.values()]
    corrected = holm([p for p, _ in tested])
    return {k: (p, c, test) for k, (p, test), c in zip(sides, tested, corrected, strict=True)}


def _supported(final: pd.DataFrame, a: str, b: str, conditions: list[str], tests: dict) -> list[str]:
    lines = []
    for cond in [*conditions, POOLED]:
        if (a, b, cond) not in tests:
            continue
        (sa, na), (sb, nb) = _rate(final, a, cond), _rate(final, b, cond)
        p, corrected, test = tests[(a, b, cond)]
        verdict = "a real difference" if corrected < 0.05 else "not distinguishable from noise"
        lines.append(f"- {cond.upper()}: {a} {sa}/{na} vs {b} {sb}/{nb} -> {verdict} ({test}; p = {p:.3f}, "
                     f"Holm-corrected {corrected:.3f})")
    return lines


def decline(results: pd.DataFrame, dagger: str) -> str:
    """The paper's decline question for ``dagger`` (Table 2: DAgger 46 / 46 / 36 on Train over iterations
    1-3, iteration 3 below 2): iteration 3 against 2 on the Train episodes both drove, paired episode by
    episode (McNemar's exact test); "yes" / "no" only where the test finds a difference (p < 0.05, one
    comparison of its own, outside the Holm family), "cannot tell" otherwise, a tie included."""
    train = results[(results["variant"] == dagger) & (results["condition"] == "train")]
    its = sorted(int(i) for i in train["iteration"].unique())
    ask = (f"- Does {dagger} decline from iteration 2 to 3 (paper: DAgger 46 / 46 / 36 on Train over iterations "
           "1-3)? ")
    if not {2, 3} <= set(its):
        return ask + f"Needs 3 iterations (this run's Train results have iterations {', '.join(map(str, its))})."
    keys = [k for k in EPISODE if k in train]
    two, three = (train[train["iteration"] == i].set_index(keys)["success"].astype(bool) for i in (2, 3))
    two, three = two.align(three, join="inner")  # the episodes both drove (an intermediate one drives fewer)
    wins, losses = int((three & ~two).sum()), int((two & ~three).sum())
    p = mcnemar_p(wins, losses)
    verdict = ("cannot tell" if p >= 0.05 or wins == losses else "yes" if losses > wins else "no, it improves")
    by_it = train[train.set_index(keys).index.isin(two.index)].groupby("iteration")["success"].mean()
    return (ask + f"Ours on the {len(two)} Train episodes iterations 2 and 3 both drove, by iteration: "
            f"{' / '.join(f'{100 * v:.0f}' for v in by_it.values)} % (iterations {', '.join(map(str, by_it.index))}); "
            f"iteration 3 against 2: {wins} won, {losses} lost (McNemar's exact test, p = {p:.3f}) -> {verdict}.")


def _questions(results: pd.DataFrame, final: pd.DataFrame, conditions: list[str], tests: dict) -> list[str]:
    out = []
    variants = set(results["variant"])
    daggers = [v for v in results["variant"].unique() if v != EXPERT and parse_variant(v).kind == DAgger.kind
               and not parse_variant(v).ensemble]
    out += [decline(results, dagger) for dagger in sorted(daggers, key=lambda v: parse_variant(v).plus)]
    if DA_RB in variants:
        for other in (DAGGER, BASELINE):
            if other in variants:
                for cond in ("nw", "nt", POOLED):
                    if (DA_RB, other, cond) in tests:
                        (s1, n1), (s2, n2) = _rate(final, DA_RB, cond), _rate(final, other, cond)
                        _, corrected, test = tests[(DA_RB, other, cond)]
                        beats = s1 / n1 > s2 / n2
                        verdict = ("cannot tell" if corrected >= 0.05 else
                                   "supported" if beats else "contradicted")
                        where = "all conditions pooled" if cond == POOLED else cond.upper()
                        out.append(f"- Does DA-RB+ beat {other} on {where} (paper: yes)? Ours: {s1}/{n1} vs "
                                   f"{s2}/{n2} -> {verdict} ({test}; Holm-corrected p = {corrected:.3f}).")
    ratio = percent_of_expert(final, NOCRASH_CONDITIONS)
    if DA_RB_E in ratio.index:
        pooled = [c for c in conditions if c in NOCRASH_CONDITIONS]
        out.append(f"- What share of the expert does DA-RB+(E) reach (paper: ~87 %)? Ours: "
                   f"{100 * ratio.loc[DA_RB_E, 'overall']:.1f} % over {', '.join(c.upper() for c in pooled)}.")
    return out


@dataclasses.dataclass
class Tables:
    """The report's first stage: a study's results and every table computed from them."""

    config: dict  # study.json
    results: pd.DataFrame  # one row per benchmark episode
    iterations: pd.DataFrame  # one row per variant iteration
    conditions: list[str]  # the study's conditions that have results, in its order
    final: pd.DataFrame  # the episodes of each variant's final iteration (and the expert's)
    t2: pd.DataFrame  # success per variant and iteration (Table 2)
    t3: pd.DataFrame  # ... of the final policies (Table 3)
    ratio: pd.DataFrame  # % of the expert
    completion: pd.DataFrame  # route completion per variant, iteration and condition
    infractions: pd.DataFrame
    weather: pd.DataFrame
    board: pd.DataFrame  # the CARLA Leaderboard's figures
    seeds: pd.DataFrame | None  # seed variance (Table 4), with more than one training seed
    criteria: pd.DataFrame | None  # the critical-state variants (Table 5), with more than one criterion run

    def files(self) -> dict[str, pd.DataFrame]:
        """CSV name -> table."""
        out = {"table2_success_by_iteration.csv": self.t2, "table3_final.csv": self.t3,
               "route_completion_by_iteration.csv": self.completion.reset_index(),
               "table3_percent_of_expert.csv": self.ratio.reset_index(), "infractions_final.csv": self.infractions,
               "weather_final.csv": self.weather, "leaderboard_final.csv": self.board}
        if self.seeds is not None:
            out["table4_seed_variance.csv"] = self.seeds
        if self.criteria is not None:
            out["table5_criteria.csv"] = self.criteria
        return out


def report_tables(run: Path) -> Tables:
    """The tables of the study in ``run``."""
    if not (run / "results.parquet").is_file():
        raise UrbanDriveError(f"{run} has no results.parquet: run `urbandrive study --out {run}` (or --resume it) first")
    config = json.loads((run / "study.json").read_text())
    results = pd.read_parquet(run / "results.parquet")
    conditions = [c for c in config["conditions"] if c in set(results["condition"])]
    final = final_iterations(results)
    learners = results[results["variant"] != EXPERT]
    completion = (results.groupby(["variant", "iteration", "condition"], sort=False)["route_completion"].mean()
                  .unstack().reindex(columns=conditions) * 100).round(1)
    seeds = seed_spread(learners, ["variant", "iteration"]) if learners["seed"].nunique() > 1 else None
    critical = [v for v in config["variants"] if parse_variant(v).criterion and not parse_variant(v).ensemble]
    many = len({parse_variant(v).criterion for v in critical}) > 1
    return Tables(config, results, pd.read_parquet(run / "iterations.parquet"), conditions, final,
                  cells(learners, ["variant", "iteration"]), cells(final, ["variant"]),
                  percent_of_expert(final, NOCRASH_CONDITIONS), completion, infractions(final, ["variant", "condition"]),
                  by_weather(final), leaderboard(final, ["variant", "condition"]), seeds,
                  cells(final[final["variant"].isin(critical)], ["variant"]) if many else None)


def write_files(t: Tables, run: Path, out: Path) -> list[Path]:
    """The second stage: every table as CSV, the study's tables copied, the figures; the figures' paths."""
    for name, table in t.files().items():
        atomic_write(out / name, lambda p, table=table: table.to_csv(p, index=False))
    for name in ("results.parquet", "iterations.parquet"):
        shutil.copy(run / name, out / name)
    results, final, conditions = t.results, t.final, t.conditions
    figs = [plots.success_vs_iteration(results, conditions, out / "fig2_success_vs_iteration.png"),
            plots.success_vs_iteration(results, conditions, out / "route_completion_vs_iteration.png",
                                       metric="route_completion"),
            plots.failure_causes(final, "ntw" if "ntw" in conditions else conditions[-1], out / "fig3_failures.png"),
            plots.kept_share(t.iterations, out / "kept_share.png")]
    return figs + [plots.infraction_map(final, town, out / f"map_{town}.png") for town in sorted(set(results["town"]))]


def write_report(run: Path, out: Path | None = None) -> Path:
    """``report.md`` and its files of the study in ``run``: tables -> files -> markdown."""
    run = Path(run)
    t = report_tables(run)
    out = Path(out) if out else Path("reports") / t.config["name"]
    writable_folder(out, "--out")
    figs = write_files(t, run, out)
    discussion = run / "discussion.md"
    text = markdown(t, figs, discussion.read_text() if discussion.is_file() else None)
    report = out / "report.md"
    atomic_write(report, lambda p: p.write_text(text))
    return report


def markdown(t: Tables, figs: list[Path], discussion: str | None) -> str:
    """The third stage: the report's text, its sections in order."""
    tests = _comparisons(t.final, t.conditions)
    lines = [*_header(t), *_results_md(t), *_leaderboard_md(t), *_per_policy_md(t), *_extra_tables_md(t),
             "## The paper's questions, answered by this run", "",
             *_questions(t.results, t.final, t.conditions, tests), "", *_differences_md(t, tests),
             "", "## Figures", "", *(f"![{f.stem}]({f.name})" for f in figs), ""]
    if discussion is not None:
        lines += ["## Discussion", "", discussion.strip(), ""]
    return "\n".join(lines)


def _more_seeds(config: dict) -> str:
    """' (cilrs+ 3, da-rb+ 3)': the variants with their own number of training seeds."""
    own = config.get("variant_seeds") or {}
    return f" ({', '.join(f'{v} {n}' for v, n in own.items())})" if own else ""


def _header(t: Tables) -> list[str]:
    """Title, what the study ran, its weathers and drive rules, and how to read a cell."""
    config, conditions = t.config, t.conditions
    n_per_cell = int(t.t3["n"].median()) if len(t.t3) else 0
    return [
        f"# Study report: {config['name']}",
        "",
        f"{config.get('description', '')}",
        "",
        (f"Variants: {', '.join(config['variants'])}; {config['iterations']} iterations; {config['seeds']} training "
         f"seed(s){_more_seeds(config)}; D0 = {config['data']['frames']} frames ({_d0_hours(config['data'])}), "
         f"{config['onpolicy_frames']} on-policy frames per iteration; {config['data']['image_size']} px images "
         f"{_camera(config['data'])}, "
         f"{_backbone(config['policy'])}; benchmark {', '.join(c.upper() for c in conditions)} on {config['eval_density']} "
         f"with {config.get('final_routes', config['routes'])} routes per condition for final policies and the "
         f"expert, {config['routes']} for intermediate iterations, x {config['repetitions']} repetition(s) "
         f"(evaluation runs); towns: {_towns(t.results, conditions)}."),
        "",
        _weathers(config, conditions),
        "",
        _drive_rules(config),
        "",
        ("Cells are success % as mean ± std over evaluation repetitions (and seeds) with the 95 % Wilson interval "
         f"in brackets. With about {n_per_cell} episodes per cell an interval is roughly "
         f"±{100 * 1.96 * (0.25 / max(n_per_cell, 1)) ** 0.5:.0f} points wide: only large differences are real."),
        "",
    ]


def _side_by_side(t: Tables) -> list[str]:
    """Table 3 beside the paper's, for the conditions built as the paper's."""
    paper = pd.DataFrame({k: v for k, v in PAPER_TABLE3.items()}, index=list(PAPER_CONDITIONS)).T
    ours = t.t3.pivot_table(index="variant", columns="condition", values="mean", sort=False) * 100
    built = paper_built(t.final, t.conditions)
    like = [c for c in t.conditions if not built[c]]
    side = pd.DataFrame({f"{c} ours / paper": [
        f"{ours.loc[v, c]:.0f} / {paper.loc[v, c] if v in paper.index else '-'}" if c in ours.columns and v in ours.index
        else "" for v in ours.index] for c in like}, index=ours.index)
    unlike = "; ".join(f"{c.upper()}: {why}" for c, why in built.items() if why)
    lines = (["Side by side with the paper (CARLA 0.8.4, Table 3; '-' where the paper has no such row), only for "
              "the conditions built as the paper's:", "", _md(side)] if like else
             ["No condition of this run is built as the paper's, so none is set beside the paper's numbers."])
    return lines + (["", f"Not beside the paper (built otherwise): {unlike}."] if unlike else [])


def _results_md(t: Tables) -> list[str]:
    """Tables 2 and 3, route completion, % of the expert and the paper's numbers beside ours."""
    return [
        "## Success per iteration (Table 2)",
        "",
        _md(pivot(t.t2, ["variant", "iteration"], t.conditions)),
        "",
        "Route completion (mean % of the route driven before the episode ended; not a table of the paper, but it",
        "shows progress where success rates are all near zero):",
        "",
        _md(t.completion),
        "",
        "## Final comparison with the expert (Table 3)",
        "",
        _md(pivot(t.t3, ["variant"], t.conditions)),
        "",
        "Share of the expert's success (mean success of the method / the expert's, %; overall: the NoCrash "
        "conditions pooled, the hard weathers apart):",
        "",
        _md((t.ratio * 100).round(1)) if len(t.ratio) else "(no expert results)",
        "",
        *_side_by_side(t),
        "",
    ]


def _leaderboard_md(t: Tables) -> list[str]:
    board = t.board.assign(cell=[f"{rc:.1f} · {ip:.1f} · {ds:.1f}" for rc, ip, ds in
                                 zip(t.board["route_completion"], t.board["infraction_penalty"],
                                     t.board["driving_score"])])
    board = board.pivot_table(index="variant", columns="condition", values="cell", aggfunc="first", sort=False)
    board = board.reindex(columns=[c for c in t.conditions if c in board.columns])
    return [
        "## CARLA Leaderboard figures of the final policies",
        "",
        ("Per condition: route completion · infraction penalty · driving score, each the mean over episodes in %. "
         "An episode's penalty is the product of the Leaderboard's factor per infraction ("
         + ", ".join(f"{PENALTY_NAMES[k]} {f:.2f}" for k, f in PENALTIES.items())
         + "; static: the town's static world), its driving score its route completion x its penalty. NoCrash's "
         "episodes end at the first collision, so route completion stops there too (the Leaderboard drives on); "
         "sidewalk incursions carry no penalty (`leaderboard_final.csv`)."),
        "",
        _md(board),
        "",
    ]


def _per_policy_md(t: Tables) -> list[str]:
    """The final policies' infractions and their results weather by weather."""
    return [
        "## Infractions of the final policies",
        "",
        ("Each counter summed over the episodes, with its rate per km driven in brackets. Collisions end an "
         "episode (other = the town's static world: the car's centre or a footprint corner beyond road and "
         "sidewalk); red lights run and sidewalk incursions (a footprint corner mounting the sidewalk, once "
         "per incursion) are counted and the episode goes on."),
        "",
        _md(_infraction_cells(t.infractions)),
        "",
        "## The final policies weather by weather",
        "",
        ("Per weather (training weathers first, then the new ones, then the hard ones) and final policy: goals / episodes · "
         "static-world collisions · sidewalk incursions, over every condition driven in that weather "
         "(`weather_final.csv` has route completion and km too)."),
        "",
        _md(_weather_cells(t.weather)),
        "",
    ]


def _extra_tables_md(t: Tables) -> list[str]:
    """Tables 4 and 5 when run, and the iterations' collections and training sets."""
    lines = []
    if t.seeds is not None:
        t4 = t.seeds
        t4f = t4.assign(cell=[f"{100 * r.mean:.0f} ± {100 * r.std:.1f} [{100 * r.std_low:.1f}, {100 * r.std_high:.1f}]"
                              for r in t4.itertuples()])
        lines += ["## Seed variance (Table 4)", "",
                  ("Success % as the mean ± standard deviation over training seeds, the standard deviation's 95 % "
                   "chi-square interval in brackets (each seed's rate is in `table4_seed_variance.csv`)."), "",
                  _md(t4f.pivot_table(index=["variant", "iteration"], columns="condition", values="cell",
                                      aggfunc="first")), ""]
    if t.criteria is not None:
        lines += ["## Critical-state variants and criteria (Table 5)", "", _md(pivot(t.criteria, ["variant"], t.conditions)),
                  ""]
    its = t.iterations[t.iterations["iteration"] > 0]
    if len(its):
        cols = [c for c in ("variant", "seed", "iteration", "frames", "collection_episodes", "collection_crashes",
                            "expert_share", "kept_share", "alpha", "train_frames", "stopped") if c in its]
        lines += ["## Iterations: on-policy collection and training sets", "",
                  ("Per iteration: the frames driven, the collection's episodes and those that ended in a "
                   "collision (the cost of letting the learner drive), the share of frames the expert drove "
                   "(HG-DAgger's takeovers), the share of frames kept and the threshold that kept them, and "
                   "the training set's size."), "",
                  _md(its[cols].round(4).set_index("variant")), ""]
    return lines


def pooled_detectable(final: pd.DataFrame, a: str, b: str, tests: int) -> float | None:
    """The smallest difference of ``a`` against ``b`` (all conditions pooled, paired, seeds pooled) found
    with 80 % power at Holm's strictest step over ``tests`` comparisons; None where they do not pair."""
    sides = _episodes(final, a, POOLED), _episodes(final, b, POOLED)
    pairs = seed_pairs(*sides) if all(len(s) for s in sides) else None
    return detectable(pool(pairs), tests) if pairs else None


def _differences_md(t: Tables, tests: dict) -> list[str]:
    """Which differences the data supports: the tests, Holm-corrected, and the smallest one they can tell."""
    final, conditions = t.final, t.conditions
    per_cell = int(final.groupby(["variant", "condition"]).size().min()) if len(final) else 0
    pooled = int(final.groupby("variant").size().min()) if len(final) else 0

    def smallest_at(n: int) -> str:
        d = detectable_difference(n)
        return f"about {100 * d:.0f} points" if d <= 1 else "more than 100 points: no difference can be told"
    smallest = smallest_at(per_cell)
    if len(conditions) > 1:
        smallest += f" per condition and {smallest_at(pooled)} over the {pooled} episodes of all conditions pooled"
    lines = ["## Which differences the data supports", "",
             (f"The final policies against CILRS+ (the paper's baseline) and the expert, and DA-RB+ against "
              f"DAgger+, with Holm's correction over all {len(tests)} comparisons of this report (a difference is "
              f"real when its corrected p < 0.05). Two learners of one training seed drove the same episodes, so "
              f"they are compared pair by pair: McNemar's exact test on the episodes only one of the two finished "
              f"(won: only the first; lost: only the second). Against the expert, whose episodes carry no "
              f"training seed, Fisher's exact test compares the two rates. With {per_cell} episodes per policy "
              f"and condition, the smallest difference Fisher's test finds with 80 % power at alpha 0.05 is "
              f"{smallest} (near 50 % success, before the correction); the paired test finds smaller ones where "
              f"the two policies agree on most episodes. With several training seeds, each seed pair's paired "
              f"difference is one estimate and the seeds are pooled by random effects (DerSimonian and Laird), "
              f"so the spread between seeds widens the interval."),
             ""]
    minimum = pooled_detectable(final, DA_RB, BASELINE, len(tests))
    if minimum is not None:
        lines += [f"The smallest true difference of {DA_RB} against {BASELINE} over all conditions pooled that this "
                  f"design finds with 80 % power after Holm's correction over the {len(tests)} comparisons (paired, "
                  f"seeds pooled, at the discordance this run measured): {100 * minimum:.0f} points.", ""]
    for other in (BASELINE, EXPERT, DAGGER):
        for v in [v for v in final["variant"].unique() if v not in (EXPERT, other)]:
            lines += _supported(final, v, other, conditions, tests)
    return lines
