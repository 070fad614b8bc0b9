"""The report's figures (matplotlib, written as PNG without a screen)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import pandas as pd
from matplotlib.ticker import MaxNLocator

from urbandrive.algorithms.layout import EXPERT
from urbandrive.algorithms.variants import parse_variant
from urbandrive.env.driving_env import FAILURES
from urbandrive.files import atomic_write
from urbandrive.sim.town import load_town

COLOURS = {"collision_vehicle": "tab:red", "collision_pedestrian": "tab:orange", "collision_other": "tab:purple",
           "timeout": "tab:gray", "blocked": "tab:brown"}


def _save(fig, path: Path) -> Path:
    atomic_write(path, lambda p: fig.savefig(p, dpi=110, bbox_inches="tight"))
    plt.close(fig)
    return path


def success_vs_iteration(results: pd.DataFrame, conditions: list[str], path: Path, metric: str = "success") -> Path:
    """Fig. 2 of the paper: success rate (or another per-episode ``metric`` in [0, 1]) per iteration, one
    panel per condition, one line per variant."""
    iterative = results[results["variant"].map(lambda v: v != EXPERT and not parse_variant(v).ensemble)]
    fig, axes = plt.subplots(1, len(conditions), figsize=(3.2 * len(conditions), 3.0), sharey=True, squeeze=False)
    expert = results[results["variant"] == EXPERT].groupby("condition")[metric].mean()
    for ax, cond in zip(axes[0], conditions):
        data = iterative[iterative["condition"] == cond]
        for variant, g in data.groupby("variant", sort=False):
            rate = g.groupby("iteration")[metric].mean() * 100
            ax.plot(rate.index, rate.values, marker="o", label=variant)
        if cond in expert:
            ax.axhline(expert[cond] * 100, color="k", ls="--", lw=1, label="expert")
        ax.set_title(cond.upper())
        ax.set_xlabel("iteration")
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        ax.set_ylim(-5, 105)
    axes[0][0].set_ylabel(f"{metric.replace('_', ' ')} [%]")
    axes[0][-1].legend(fontsize=7, loc="best")
    return _save(fig, path)


def failure_causes(final: pd.DataFrame, condition: str, path: Path) -> Path:
    """Fig. 3: episodes ending in each failure, per method, on one condition (NTW in the paper)."""
    data = final[final["condition"] == condition]
    counts = (data[data["failure"] != ""].groupby(["variant", "failure"], sort=False).size().unstack(fill_value=0)
              .reindex(columns=list(FAILURES), fill_value=0))
    share = counts.div(data.groupby("variant", sort=False).size(), axis=0).fillna(0) * 100
    fig, ax = plt.subplots(figsize=(1.2 * max(len(share), 3) + 2, 3.2))
    bottom = None
    for kind in FAILURES:
        if kind in share:
            ax.bar(share.index, share[kind], bottom=bottom, label=kind.replace("collision_", "collision: "),
                   color=COLOURS[kind])
            bottom = share[kind] if bottom is None else bottom + share[kind]
    ax.set_ylabel(f"episodes on {condition.upper()} [%]")
    ax.set_ylim(0, 100)
    ax.legend(fontsize=7)
    ax.tick_params(axis="x", rotation=30)
    return _save(fig, path)


def infraction_map(final: pd.DataFrame, town: str, path: Path) -> Path:
    """The town's roads with where each method's failed episodes ended, marked by failure kind."""
    net = load_town(town).net
    fig, ax = plt.subplots(figsize=(6.5, 6.5))
    for edge in net.getEdges():
        if edge.getFunction() == "internal":
            continue
        for lane in edge.getLanes():
            xs, ys = zip(*lane.getShape())
            ax.plot(xs, ys, color="0.8", lw=1.0, zorder=1)
    data = final[(final["town"] == town) & (final["failure"] != "")]
    markers = "osD^vP*Xh"
    for i, (variant, g) in enumerate(data.groupby("variant", sort=False)):
        for kind, k in g.groupby("failure"):
            ax.scatter(k["end_x"], k["end_y"], marker=markers[i % len(markers)], color=COLOURS.get(kind, "k"),
                       s=28, zorder=2, label=f"{variant}: {kind.replace('collision_', '')}")
    ax.set_aspect("equal")
    ax.set_title(f"where episodes failed in {town}")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    if len(data):
        ax.legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    return _save(fig, path)


def kept_share(iterations: pd.DataFrame, path: Path) -> Path:
    """The share of on-policy frames kept as critical, per iteration (critical-state variants)."""
    data = iterations[(iterations["iteration"] > 0) & iterations["alpha"].notna()]
    fig, ax = plt.subplots(figsize=(4.5, 3.0))
    for variant, g in data.groupby("variant", sort=False):
        g = g.groupby("iteration")["kept_share"].mean() * 100
        ax.plot(g.index, g.values, marker="o", label=variant)
    ax.set_xlabel("iteration")
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_ylabel("on-policy frames kept [%]")
    ax.set_ylim(bottom=0)
    if len(data):
        ax.legend(fontsize=7)
    return _save(fig, path)


def learning_curves(curves: pd.DataFrame, path: Path) -> Path:
    """Closed-loop success and route completion per density, and the open-loop steer slope on held-out
    recovery views, against training samples (``urbandrive.algorithms.curves``)."""
    fig, (ax, ax_slope) = plt.subplots(1, 2, figsize=(8.4, 3.0))
    for density, g in curves.groupby("density", sort=False):
        line, = ax.plot(g["samples"] / 1e3, g["success"] * 100, marker="o", label=f"{density} success")
        ax.plot(g["samples"] / 1e3, g["route_completion"] * 100, ls=":", marker="x", color=line.get_color(),
                label=f"{density} route completion")
    ax.set_xlabel("training samples [thousands]")
    ax.set_ylabel("[%]")
    ax.set_ylim(-5, 105)
    ax.legend(fontsize=6, loc="best")
    slope = curves.drop_duplicates("step")
    ax_slope.plot(slope["samples"] / 1e3, slope["steer_slope"], marker="o", color="k")
    ax_slope.axhspan(0.8, 1.2, color="tab:green", alpha=0.15, lw=0)
    ax_slope.set_xlabel("training samples [thousands]")
    ax_slope.set_ylabel("steer slope on held-out recovery views")
    return _save(fig, path)
