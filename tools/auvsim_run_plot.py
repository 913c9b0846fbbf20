#!/usr/bin/python3
"""Figures of any `auvsim run` folder, or of several overlaid (docs/figures.md, "Run figures").

Usage:
    /usr/bin/python3 tools/auvsim_run_plot.py RUN [RUN ...] [--out FIGDIR] [--only NAMES]
                                              [--animate] [--list]

Each RUN is a folder written by `auvsim run SCENARIO --out RUN` (summary.json and trace.csv).
The figures (PNG at 150 dpi and SVG; titles and legends from the runs' own summaries):
    plan           plan view, north up: each run's track, the path with its waypoints and its
                   switching rule drawn (circles of acceptance, or the along-track switch lines
                   across each leg), the current at the end of each run as an arrow
    cross_track    cross-track error y_e against time, each run's waypoint switches marked
    crab           the measured crab angle χ − ψ against time and, for adaptive LOS, its estimate
    heading_depth  heading and depth against their references
    mission        two projections of a 3-D mission: the plan view and depth against distance
                   along the path, with the path's depth
Figures that need a path (cross_track, crab, mission) are drawn only where some run followed
one. --animate adds plan.gif: the plan view drawn as the runs go (Matplotlib's Pillow writer,
headless). FIGDIR defaults to RUN/figures for one run; several runs need --out.

Exit status 0; 2 for a folder without the files, a file without the columns, or a bad command
line. Every file is written to a temporary name and renamed, so a failure leaves none half
written. Frames: NED ({I}: x north, y east, z down); depth axes point down.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import sys
import tempfile
from pathlib import Path
from typing import List, Optional

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (backend must be chosen first)
import numpy as np  # noqa: E402
from matplotlib import animation  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from auvsim_plot import _FILE_MODE, _save_atomically  # noqa: E402  (the same atomic writer)

# The paper figures' Okabe-Ito palette (tools/auvsim_plot.py): one colour per run, in order;
# the path in black.
PALETTE = ("#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442",
           "#000000")
FIGURES = ("plan", "cross_track", "crab", "heading_depth", "mission")


class InputProblem(Exception):
    """A run folder that cannot be drawn: what is missing, where."""


class Run:
    """One run folder: its summary, its trace columns, a title from the summary."""

    def __init__(self, folder: Path):
        self.folder = folder
        summary_path, trace_path = folder / "summary.json", folder / "trace.csv"
        for path in (summary_path, trace_path):
            if not path.is_file():
                raise InputProblem(f"{path}: missing (a folder written by `auvsim run --out`)")
        try:
            self.summary = json.loads(summary_path.read_text())
        except json.JSONDecodeError as error:
            raise InputProblem(f"{summary_path}: not JSON ({error})") from error
        with open(trace_path, newline="") as f:
            reader = csv.reader(f)
            try:
                header = next(reader)
            except StopIteration as error:
                raise InputProblem(f"{trace_path}: empty") from error
            rows = [row for row in reader if row]
        if not rows:
            raise InputProblem(f"{trace_path}: no rows")
        data = np.array(rows, dtype=float)
        self.columns = {name: data[:, i] for i, name in enumerate(header)}
        for name in ("time_s", "x_m", "y_m", "z_m", "psi_deg", "psi_ref_deg", "z_ref_m"):
            if name not in self.columns:
                raise InputProblem(f"{trace_path}: no column '{name}'")
        guidance = self.summary.get("guidance", {})
        self.law = guidance.get("law", "schedule")
        self.path = guidance.get("path")
        self.path_metrics = self.summary.get("metrics", {}).get("path")
        self.label = (f"{self.summary.get('scenario', folder.name)}: {self.law}, "
                      f"{self.summary.get('heading_controller', '?')}/"
                      f"{self.summary.get('depth_controller', '?')}")

    def column(self, name: str) -> Optional[np.ndarray]:
        return self.columns.get(name)


def _draw_path(ax, path: dict, color="black", plan=True) -> None:
    points = np.array(path["waypoints_m"], dtype=float)
    ax.plot(points[:, 1], points[:, 0], color=color, linestyle="--", linewidth=1.0,
            marker="o", markersize=3, label="path", gid="path")
    radius = path["acceptance_radius_m"]
    for k in range(1, len(points)):
        north, east = points[k, 0], points[k, 1]
        if path["switching"] == "circle":
            ax.add_patch(plt.Circle((east, north), radius, fill=False, color=color,
                                    linewidth=0.6, alpha=0.6, gid=f"acceptance:{k}"))
        else:
            # The along-track rule switches R before the waypoint, across the leg.
            d = points[k, :2] - points[k - 1, :2]
            d /= np.linalg.norm(d)
            at = points[k, :2] - radius * d
            across = np.array([-d[1], d[0]]) * radius
            ax.plot([at[1] - across[1], at[1] + across[1]], [at[0] - across[0], at[0] + across[0]],
                    color=color, linewidth=0.8, alpha=0.6, gid=f"switch_line:{k}")


def _legend(ax, ncol=1) -> None:
    handles, labels = ax.get_legend_handles_labels()
    unique = dict(zip(labels, handles))
    ax.legend(unique.values(), unique.keys(), fontsize=7, ncol=ncol, loc="best")


def _title(fig, runs: List[Run], what: str) -> None:
    if len(runs) == 1:
        fig.suptitle(f"{what}: {runs[0].label}", fontsize=9)
    else:
        names = sorted({r.summary.get("scenario", r.folder.name) for r in runs})
        fig.suptitle(f"{what}: {len(runs)} runs of {', '.join(names)}", fontsize=9)


def _finish(fig, ax, runs: List[Run], xlabel: str, ylabel: str, what: str):
    """Labels, grid, legend and title of a one-panel figure."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(True, linewidth=0.3)
    _legend(ax)
    _title(fig, runs, what)
    return fig


def draw_plan(runs: List[Run], notes: List[str]):
    fig, ax = plt.subplots(figsize=(6.4, 6.0))
    paths_drawn = set()
    for i, run in enumerate(runs):
        color = PALETTE[i % len(PALETTE)]
        if run.path is not None:
            key = json.dumps(run.path, sort_keys=True)
            if key not in paths_drawn:
                _draw_path(ax, run.path)
                paths_drawn.add(key)
        ax.plot(run.columns["y_m"], run.columns["x_m"], color=color, linewidth=1.2,
                label=run.label, gid=f"track:{i}")
        east, north = run.column("current_east_mps"), run.column("current_north_mps")
        if east is not None and north is not None and math.hypot(east[-1], north[-1]) > 0:
            ax.quiver(run.columns["y_m"][-1], run.columns["x_m"][-1], east[-1], north[-1],
                      color=color, angles="xy", scale_units="inches", scale=1.0, width=0.004,
                      gid=f"current:{i}")
    if not paths_drawn:
        notes.append("plan: no run followed a path; tracks only")
    ax.set_aspect("equal", adjustable="datalim")
    return _finish(fig, ax, runs, "east y [m]", "north x [m]",
                   "Plan view (arrow: the current at the end)")


def _path_runs(runs: List[Run]) -> List[Run]:
    return [r for r in runs if r.path is not None and r.column("cross_track_m") is not None]


def draw_cross_track(runs: List[Run], notes: List[str]):
    fig, ax = plt.subplots(figsize=(7.0, 3.6))
    for i, run in enumerate(runs):
        if run not in _path_runs(runs):
            continue
        color = PALETTE[i % len(PALETTE)]
        ax.plot(run.columns["time_s"], run.columns["cross_track_m"], color=color, linewidth=1.0,
                label=run.label, gid=f"cross_track:{i}")
        for t in (run.path_metrics or {}).get("switch_times_s", []):
            ax.axvline(t, color=color, linestyle=":", linewidth=0.8, gid=f"switch:{i}")
    ax.axhline(0.0, color="black", linewidth=0.5)
    return _finish(fig, ax, runs, "time [s]", "cross-track error y_e [m] (+ starboard)",
                   "Cross-track error (dotted: waypoint switches)")


def draw_crab(runs: List[Run], notes: List[str]):
    fig, ax = plt.subplots(figsize=(7.0, 3.6))
    for i, run in enumerate(runs):
        crab = run.column("crab_angle_deg")
        if crab is None:
            continue
        color = PALETTE[i % len(PALETTE)]
        ax.plot(run.columns["time_s"], crab, color=color, linewidth=0.8, alpha=0.6,
                label=f"{run.label}: measured χ − ψ", gid=f"crab:{i}")
        estimate = run.column("crab_estimate_deg")
        if estimate is not None:
            ax.plot(run.columns["time_s"], estimate, color=color, linewidth=1.4, linestyle="--",
                    label=f"{run.label}: ALOS estimate β̂", gid=f"crab_estimate:{i}")
    if not any(r.column("crab_estimate_deg") is not None for r in runs):
        notes.append("crab: no adaptive-LOS run; the measured crab angle only")
    return _finish(fig, ax, runs, "time [s]", "crab angle [deg]",
                   "Crab angle: measured and estimated")


def draw_heading_depth(runs: List[Run], notes: List[str]):
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7.0, 5.4), sharex=True)
    for i, run in enumerate(runs):
        color = PALETTE[i % len(PALETTE)]
        t = run.columns["time_s"]
        top.plot(t, run.columns["psi_deg"], color=color, linewidth=1.0, label=run.label,
                 gid=f"psi:{i}")
        top.plot(t, run.columns["psi_ref_deg"], color=color, linewidth=0.8, linestyle="--",
                 gid=f"psi_ref:{i}")
        bottom.plot(t, run.columns["z_m"], color=color, linewidth=1.0, gid=f"z:{i}")
        bottom.plot(t, run.columns["z_ref_m"], color=color, linewidth=0.8, linestyle="--",
                    gid=f"z_ref:{i}")
    top.set_ylabel("heading ψ [deg] (dashed: ψ_d)")
    bottom.set_ylabel("depth z [m] (dashed: z_d)")
    bottom.invert_yaxis()
    bottom.set_xlabel("time [s]")
    for ax in (top, bottom):
        ax.grid(True, linewidth=0.3)
    _legend(top)
    _title(fig, runs, "Heading and depth")
    return fig


def _distance_along_path(run: Run) -> np.ndarray:
    """The along-track position measured from the path's start: the lengths of the legs before
    the active one plus s on it."""
    points = np.array(run.path["waypoints_m"], dtype=float)
    lengths = np.hypot(np.diff(points[:, 0]), np.diff(points[:, 1]))
    before = np.concatenate(([0.0], np.cumsum(lengths)))
    leg = np.clip(run.columns["leg"].astype(int), 0, len(lengths) - 1)
    return before[leg] + run.columns["along_track_m"]


def draw_mission(runs: List[Run], notes: List[str]):
    fig, (plan, profile) = plt.subplots(1, 2, figsize=(11.0, 4.6),
                                        gridspec_kw={"width_ratios": [1, 1.3]})
    drawn = set()
    for i, run in enumerate(runs):
        if run not in _path_runs(runs):
            continue
        color = PALETTE[i % len(PALETTE)]
        key = json.dumps(run.path, sort_keys=True)
        points = np.array(run.path["waypoints_m"], dtype=float)
        if key not in drawn:
            _draw_path(plan, run.path)
            lengths = np.hypot(np.diff(points[:, 0]), np.diff(points[:, 1]))
            profile.plot(np.concatenate(([0.0], np.cumsum(lengths))), points[:, 2],
                         color="black", linestyle="--", marker="o", markersize=3,
                         linewidth=1.0, label="path", gid="path_profile")
            drawn.add(key)
        plan.plot(run.columns["y_m"], run.columns["x_m"], color=color, linewidth=1.2,
                  label=run.label, gid=f"track:{i}")
        profile.plot(_distance_along_path(run), run.columns["z_m"], color=color, linewidth=1.2,
                     label=run.label, gid=f"profile:{i}")
    plan.set_xlabel("east y [m]")
    plan.set_ylabel("north x [m]")
    plan.set_aspect("equal", adjustable="datalim")
    profile.set_xlabel("distance along the path [m]")
    profile.set_ylabel("depth z [m]")
    profile.invert_yaxis()
    for ax in (plan, profile):
        ax.grid(True, linewidth=0.3)
    _legend(profile)
    _title(fig, runs, "Mission in two projections")
    return fig


DRAW = {"plan": draw_plan, "cross_track": draw_cross_track, "crab": draw_crab,
        "heading_depth": draw_heading_depth, "mission": draw_mission}
NEEDS_PATH = {"cross_track", "crab", "mission"}


def build_figure(name: str, runs: List[Run], notes: Optional[List[str]] = None):
    """The figure `name` of the runs (for tests: lines carry gids such as "track:0")."""
    return DRAW[name](runs, notes if notes is not None else [])


def _save(fig, out_dir: Path, name: str) -> List[Path]:
    written = _save_atomically(fig, out_dir, name)
    plt.close(fig)
    return written


def animate_plan(runs: List[Run], out_dir: Path, frames: int = 80) -> Path:
    """plan.gif: the tracks drawn as the runs go, the vehicles as dots."""
    fig = draw_plan(runs, [])
    ax = fig.axes[0]
    tracks = [line for line in ax.lines if (line.get_gid() or "").startswith("track:")]
    full = [(line.get_xdata().copy(), line.get_ydata().copy()) for line in tracks]
    dots = [ax.plot([], [], "o", color=line.get_color(), markersize=5)[0] for line in tracks]
    t_end = max(run.columns["time_s"][-1] for run in runs)

    def frame(k):
        t = t_end * (k + 1) / frames
        for run, line, dot, (xs, ys) in zip(runs, tracks, dots, full):
            n = max(1, int(np.searchsorted(run.columns["time_s"], t, side="right")))
            line.set_data(xs[:n], ys[:n])
            dot.set_data([xs[n - 1]], [ys[n - 1]])
        return tracks + dots

    movie = animation.FuncAnimation(fig, frame, frames=frames, blit=False)
    # Written under a temporary name and renamed, as _save_atomically writes the figures.
    final = out_dir / "plan.gif"
    fd, tmp = tempfile.mkstemp(prefix=".plan.", suffix=".gif", dir=out_dir)  # Pillow reads the format from it
    os.close(fd)
    try:
        movie.save(tmp, writer=animation.PillowWriter(fps=10), dpi=80)
        os.chmod(tmp, _FILE_MODE)
        os.replace(tmp, final)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    plt.close(fig)
    return final


def main(argv: Optional[List[str]] = None) -> int:
    parser = argparse.ArgumentParser(
        description="Figures of auvsim run folders, one or several overlaid.")
    parser.add_argument("runs", nargs="*", help="folders written by `auvsim run --out`")
    parser.add_argument("--out", help="figure folder (default RUN/figures for one run)")
    parser.add_argument("--only", help="comma-separated figure names")
    parser.add_argument("--animate", action="store_true", help="also plan.gif")
    parser.add_argument("--list", action="store_true", help="list the figures and exit")
    args = parser.parse_args(argv)
    if args.list:
        for name in FIGURES:
            print(name)
        return 0
    if not args.runs:
        parser.print_usage(sys.stderr)
        print("error: give at least one run folder", file=sys.stderr)
        return 2
    names = list(FIGURES)
    if args.only:
        names = [n.strip() for n in args.only.split(",") if n.strip()]
        unknown = [n for n in names if n not in FIGURES]
        if unknown:
            print(f"error: --only: no figure {', '.join(unknown)}; valid: {', '.join(FIGURES)}",
                  file=sys.stderr)
            return 2
    if len(args.runs) > 1 and not args.out:
        print("error: several runs need --out FIGDIR (where the overlaid figures go)",
              file=sys.stderr)
        return 2
    try:
        runs = [Run(Path(folder)) for folder in args.runs]
    except InputProblem as problem:
        print(f"error: {problem}", file=sys.stderr)
        return 2
    out_dir = Path(args.out) if args.out else Path(args.runs[0]) / "figures"
    out_dir.mkdir(parents=True, exist_ok=True)
    notes: List[str] = []
    written: List[Path] = []
    any_path = bool(_path_runs(runs))
    for name in names:
        if name in NEEDS_PATH and not any_path:
            notes.append(f"{name}: skipped, no run followed a path")
            continue
        written += _save(build_figure(name, runs, notes), out_dir, name)
    if args.animate:
        written.append(animate_plan(runs, out_dir))
    for note in notes:
        print(f"note: {note}")
    print(f"wrote {len(written)} files to {out_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
