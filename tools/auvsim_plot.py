#!/usr/bin/python3
"""Figures of the paper's Section 4 (Figs. 8-15) from an `auvsim reproduce` results folder.

Usage:
    /usr/bin/python3 tools/auvsim_plot.py DIR [--out FIGDIR] [--only NAME[,NAME...]] [--list]

DIR is the folder written by `auvsim reproduce --out DIR` (layout in docs/output-format.md).
Every figure is written as FIGDIR/NAME.png (150 dpi) and FIGDIR/NAME.svg; FIGDIR defaults to
DIR/figures. What each figure shows is described in docs/figures.md.

Exit status: 0 on success, 2 when the results folder is missing a file, a column or a value a
selected figure needs (or the command line is wrong). All inputs of all selected figures are
read and checked before the first figure is drawn, and each file is written to a temporary
name in FIGDIR and then renamed, so a failed run leaves no half-written figure behind.

The module is importable: `build_figure(name, results_dir)` returns the matplotlib Figure, so
tests can read back what was plotted (lines carry gids such as "heading:bismc").

Conventions: positions are NED ({I}: x north, y east, z down). Depth plots show z literally
(z positive down) with the axis inverted so that down is down: the paper's depth reference
"-10 m" is 10 m *above* the start.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import re
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Dict, List, Optional, Sequence, Tuple

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (backend must be chosen first)
import numpy as np  # noqa: E402

# --------------------------------------------------------------------------------------------
# Fixed choices (documented in docs/figures.md)
# --------------------------------------------------------------------------------------------

DPI = 150

CASES = (1, 2, 3, 4)
CONTROLLERS = ("bc", "smc", "bismc")  # folder names under runs/caseN/
CONTROLLER_LABELS = {"bc": "BC", "smc": "SMC", "bismc": "BISMC"}
# Okabe-Ito colour-blind-safe palette; one colour per controller in every figure.
CONTROLLER_COLORS = {"bc": "#0072B2", "smc": "#D55E00", "bismc": "#009E73"}
# SMC, whose fins chatter, is drawn underneath so that it does not hide the other two.
CONTROLLER_ZORDER = {"smc": 2.0, "bc": 2.1, "bismc": 2.2}
# Trajectory figures: where the paths overlap, the wide solid, dashed and dotted lines still
# show all three.
CONTROLLER_PATH_STYLE = {"bc": {"linestyle": "-", "linewidth": 3.0, "alpha": 0.55},
                         "smc": {"linestyle": "--", "linewidth": 1.6},
                         "bismc": {"linestyle": ":", "linewidth": 1.8}}
REFERENCE_STYLE = {"color": "black", "linestyle": "--", "linewidth": 1.2, "zorder": 2.5}
# Turning-test angles get colours no controller uses.
TURN_COLORS = ("#CC79A7", "#E69F00", "#56B4E9", "#000000", "#999999", "#F0E442")
TURN_LINESTYLES = ("-", "--", "-.", ":")

CASE_DESCRIPTIONS = {
    1: "no current",
    2: r"constant current: $U_C$ = 0.3 m/s, $\psi_c = \theta_c$ = 45°",
    3: r"slowly turning current: $U_C$ = 0.3 m/s, $\psi_c = \theta_c$ = 10°·sin(0.2 t) + 45°",
    4: r"random current: Gaussian $U_C$, $\psi_c = \theta_c$ = 10°·sin(0.2 t) + 45°",
}

# Zoom windows of the Case 1 fin figures [s]. Fig. 11 (vertical fin): the paper's caption
# names 32-36 s (SMC chattering) and 71-73 s (the fin still working after the heading has
# settled, its inset axis reads 71-73 s). Fig. 12 (horizontal fin): the caption names SMC's
# chattering at 54-62 s and 102-110 s.
RUDDER_INSETS_CASE1 = ((32.0, 36.0), (71.0, 73.0))
ELEVATOR_INSETS_CASE1 = ((54.0, 62.0), (102.0, 110.0))

# Figure sizes in inches; PNG size in pixels is size * DPI.
SIZE_TURN = (6.4, 6.0)
SIZE_CURRENT = (8.0, 3.6)
SIZE_TRACKING = (8.0, 6.4)
SIZE_FIN = (8.0, 4.8)
SIZE_TRAJECTORY = (11.2, 5.2)

# Labels: unit and frame convention on every axis.
LABEL_TIME = "time t [s]"
LABEL_HEADING = r"heading $\psi$ [deg] (from north, + toward east)"
LABEL_DEPTH = "depth z (NED, +down) [m]"
LABEL_RUDDER = "vertical fin $\\delta_r$ [deg]\n(+ = starboard yaw moment)"
LABEL_ELEVATOR = "horizontal fin $\\delta_q$ [deg]\n(+ = nose-up pitch moment)"
LABEL_CURRENT = r"current speed $U_C$ [m/s]"
LABEL_NORTH = "north x (NED) [m]"
LABEL_EAST = "east y (NED) [m]"
DEPTH_NOTE = "z is NED (+down), axis inverted: z = −10 m is 10 m above the start"

# Columns each kind of figure reads from a trace.
COLS_TRACKING = ("time_s", "psi_deg", "psi_ref_deg", "z_m", "z_ref_m")
COLS_RUDDER = ("time_s", "rudder_deg")
COLS_ELEVATOR = ("time_s", "elevator_deg")
COLS_CURRENT = ("time_s", "current_speed_mps")
COLS_TRAJECTORY = ("time_s", "x_m", "y_m", "z_m")
COLS_TURN = ("time_s", "x_m", "y_m")

plt.rcParams.update(
    {
        "svg.hashsalt": "auvsim",  # deterministic SVG ids
        "font.size": 9.5,
        "axes.titlesize": 10,
        "figure.titlesize": 11.5,
        "legend.fontsize": 9,
        "axes.grid": True,
        "grid.alpha": 0.3,
        "lines.linewidth": 1.1,
    }
)


class InputError(Exception):
    """A results folder lacks something a figure needs; the message names it."""


# --------------------------------------------------------------------------------------------
# Reading the results folder
# --------------------------------------------------------------------------------------------


@dataclass
class _Table:
    path: Path
    header: List[str]
    rows: List[List[str]]
    first_line: List[int]  # source line number of each row, for messages
    columns: Dict[str, np.ndarray] = field(default_factory=dict)


def _read_table(path: Path) -> _Table:
    if not path.is_file():
        raise InputError(f"missing file: {path}")
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.reader(f)
            header = next(reader, None)
            if header is None:
                raise InputError(f"{path}: empty file (no header row)")
            header = [h.strip() for h in header]
            rows, lines = [], []
            for row in reader:
                if not row or all(not c.strip() for c in row):
                    continue
                if len(row) != len(header):
                    raise InputError(
                        f"{path}:{reader.line_num}: {len(row)} fields, header has {len(header)}"
                    )
                rows.append(row)
                lines.append(reader.line_num)
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise InputError(f"{path}: cannot read: {e}") from e
    if len(rows) < 2:
        raise InputError(f"{path}: fewer than 2 data rows")
    return _Table(path, header, rows, lines)


def _column(table: _Table, name: str) -> np.ndarray:
    if name in table.columns:
        return table.columns[name]
    if name not in table.header:
        raise InputError(f"{table.path}: missing column '{name}'")
    i = table.header.index(name)
    values = np.empty(len(table.rows))
    for k, row in enumerate(table.rows):
        s = row[i].strip()
        try:
            v = float(s)
        except ValueError:
            what = "empty value" if not s else f"non-numeric value '{s}'"
            raise InputError(f"{table.path}:{table.first_line[k]}: {what} in column '{name}'") from None
        if not math.isfinite(v):
            raise InputError(f"{table.path}:{table.first_line[k]}: non-finite value '{s}' in column '{name}'")
        values[k] = v
    if name == "time_s" and np.any(np.diff(values) < 0):
        k = int(np.argmax(np.diff(values) < 0)) + 1
        raise InputError(f"{table.path}:{table.first_line[k]}: time_s decreases")
    table.columns[name] = values
    return values


def _read_json(path: Path):
    if not path.is_file():
        raise InputError(f"missing file: {path}")
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise InputError(f"{path}: not valid JSON: {e}") from e


@dataclass
class TurnRun:
    rudder_deg: float
    data: Dict[str, np.ndarray]
    summary: dict


class Results:
    """Lazy, caching reader of one results folder. Every accessor raises InputError naming the
    missing file or column."""

    def __init__(self, root) -> None:
        self.root = Path(root)
        self._tables: Dict[Path, _Table] = {}
        self._turn: Optional[Tuple[float, List[TurnRun]]] = None

    def trace_path(self, case: int, controller: str) -> Path:
        return self.root / "runs" / f"case{case}" / controller / "trace.csv"

    def _columns(self, path: Path, columns: Sequence[str]) -> Dict[str, np.ndarray]:
        if path not in self._tables:
            self._tables[path] = _read_table(path)
        table = self._tables[path]
        missing = [c for c in columns if c not in table.header]
        if missing:
            names = ", ".join(f"'{c}'" for c in missing)
            raise InputError(f"{path}: missing column{'s' if len(missing) > 1 else ''} {names}")
        return {c: _column(table, c) for c in columns}

    def trace(self, case: int, controller: str, columns: Sequence[str]) -> Dict[str, np.ndarray]:
        return self._columns(self.trace_path(case, controller), columns)

    def traces(self, case: int, columns: Sequence[str]) -> Dict[str, Dict[str, np.ndarray]]:
        return {c: self.trace(case, c, columns) for c in CONTROLLERS}

    def fin_limit_deg(self, case: int) -> Optional[float]:
        """The fins' angle limit of the case's runs (summary.json `fin_limit_deg`), or None
        where the summaries do not give one."""
        path = self.trace_path(case, CONTROLLERS[0]).with_name("summary.json")
        try:
            value = _read_json(path).get("fin_limit_deg")
        except InputError:
            return None
        return float(value) if isinstance(value, (int, float)) and math.isfinite(value) else None

    def turn(self) -> Tuple[float, List[TurnRun]]:
        """(vehicle length L [m], one TurnRun per rudder angle listed in turn_summary.json)."""
        if self._turn is None:
            self._turn = self._load_turn()
        return self._turn

    def _load_turn(self) -> Tuple[float, List[TurnRun]]:
        turn_dir = self.root / "turn"
        summary_path = turn_dir / "turn_summary.json"
        summary = _read_json(summary_path)
        entries = _turn_entries(summary)
        if not entries:
            raise InputError(f"{summary_path}: no per-angle entries with 'rudder_deg'")
        length = _turn_length(summary, entries)
        if length is None:
            raise InputError(f"{summary_path}: missing 'length_m'")
        if not (isinstance(length, (int, float)) and math.isfinite(length) and length > 0):
            raise InputError(f"{summary_path}: 'length_m' must be a positive number, got {length!r}")
        runs = []
        for entry in entries:
            angle = entry["rudder_deg"]
            if not isinstance(angle, (int, float)) or not math.isfinite(angle):
                raise InputError(f"{summary_path}: 'rudder_deg' must be a number, got {angle!r}")
            path = _turn_csv_path(turn_dir, float(angle))
            runs.append(TurnRun(float(angle), self._columns(path, COLS_TURN), entry))
        runs.sort(key=lambda r: abs(r.rudder_deg))
        return float(length), runs


def _turn_entries(summary) -> List[dict]:
    """The per-angle objects of turn_summary.json. Accepted shapes: a list of objects; an object
    holding such a list (under any key, e.g. "turns"); or an object mapping keys to objects."""

    def per_angle(items):
        return [e for e in items if isinstance(e, dict) and "rudder_deg" in e]

    if isinstance(summary, list):
        return per_angle(summary)
    if isinstance(summary, dict):
        for value in summary.values():
            if isinstance(value, list) and per_angle(value):
                return per_angle(value)
        return per_angle(summary.values())
    return []


def _turn_length(summary, entries):
    if isinstance(summary, dict):
        if "length_m" in summary:
            return summary["length_m"]
        vehicle = summary.get("vehicle")
        if isinstance(vehicle, dict) and "length_m" in vehicle:
            return vehicle["length_m"]
    for e in entries:
        if "length_m" in e:
            return e["length_m"]
    return None


def _format_angle(angle: float) -> str:
    return f"{angle:g}"


def _turn_csv_path(turn_dir: Path, angle: float) -> Path:
    expected = turn_dir / f"turn_{_format_angle(angle)}deg.csv"
    if expected.is_file():
        return expected
    # Accept other spellings of the same number (turn_10.0deg.csv, turn_010deg.csv).
    pattern = re.compile(r"turn_(-?[0-9.]+)deg\.csv$")
    if turn_dir.is_dir():
        for p in sorted(turn_dir.iterdir()):
            m = pattern.match(p.name)
            if m:
                try:
                    if float(m.group(1)) == angle:
                        return p
                except ValueError:
                    pass
    raise InputError(
        f"missing file: {expected} (turn_summary.json lists rudder_deg {_format_angle(angle)})"
    )


# --------------------------------------------------------------------------------------------
# Drawing helpers
# --------------------------------------------------------------------------------------------


def _new_figure(size, nrows=1, ncols=1, **kw):
    fig, axes = plt.subplots(nrows, ncols, figsize=size, dpi=DPI, layout="constrained", **kw)
    return fig, axes


def _legend_above(ax, handles=None, ncol=4):
    kw = {} if handles is None else {"handles": handles}
    ax.legend(loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=ncol, frameon=False,
              borderaxespad=0.3, **kw)


def _plot_controllers(ax, traces, ycol, gid_prefix, xcol="time_s"):
    for c in CONTROLLERS:
        d = traces[c]
        ax.plot(d[xcol], d[ycol], color=CONTROLLER_COLORS[c], label=CONTROLLER_LABELS[c],
                zorder=CONTROLLER_ZORDER[c], gid=f"{gid_prefix}:{c}")


def _data_range(arrays):
    lo = min(float(np.min(a)) for a in arrays)
    hi = max(float(np.max(a)) for a in arrays)
    if hi - lo < 1e-9:
        lo, hi = lo - 1.0, hi + 1.0
    return lo, hi


def _add_zoom_insets(ax, traces, ycol, windows, notes):
    """Zoom insets of `ycol` over each time window, drawn in head-room above the data."""
    t_all = [traces[c]["time_s"] for c in CONTROLLERS]
    t_lo = max(float(t[0]) for t in t_all)
    t_hi = min(float(t[-1]) for t in t_all)
    usable = []
    for w in windows:
        if w[0] >= t_lo and w[1] <= t_hi:
            usable.append(w)
        else:
            notes.append(f"inset {w[0]:g}-{w[1]:g} s skipped: outside the traces' time range")
    if not usable:
        return []
    lo, hi = _data_range([traces[c][ycol] for c in CONTROLLERS])
    span = hi - lo
    # Data in the lower ~52 % of the axes, insets in the upper part.
    ax.set_ylim(lo - 0.04 * span, hi + 0.92 * span)
    # No tick labels in the head-room: the axis reads only where there are data.
    ax.set_yticks([v for v in ax.get_yticks() if lo - 0.05 * span <= v <= hi + 0.05 * span])
    n = len(usable)
    gap, margin = 0.06, 0.04
    width = (1.0 - 2 * margin - (n - 1) * gap) / n
    insets = []
    for k, (t0, t1) in enumerate(usable):
        ins = ax.inset_axes([margin + k * (width + gap), 0.60, width, 0.30])
        ys = []
        for c in CONTROLLERS:
            t, y = traces[c]["time_s"], traces[c][ycol]
            i0 = max(int(np.searchsorted(t, t0, side="left")) - 1, 0)
            i1 = min(int(np.searchsorted(t, t1, side="right")) + 1, len(t))
            ins.plot(t[i0:i1], y[i0:i1], color=CONTROLLER_COLORS[c], linewidth=1.0,
                     zorder=CONTROLLER_ZORDER[c], gid=f"inset{k}:{c}")
            inside = (t >= t0) & (t <= t1)
            if np.any(inside):
                ys.append(y[inside])
        ylo, yhi = _data_range(ys) if ys else (lo, hi)
        pad = 0.08 * (yhi - ylo)
        ins.set_xlim(t0, t1)
        # Within the main axes' data band, so that the box marking the window stays inside
        # the frame.
        ins.set_ylim(max(ylo - pad, lo - 0.035 * span), min(yhi + pad, hi + 0.035 * span))
        ins.tick_params(labelsize=7, pad=1.5)
        ins.grid(True, alpha=0.3)
        ins.set_title(f"{k + 1}: zoom {t0:g}–{t1:g} s [deg]", fontsize=7.5, pad=2)
        ins.set_facecolor("white")
        # The window is marked by a numbered box; no connector lines, which would cross the
        # data and the axis.
        _, connectors = ax.indicate_inset_zoom(ins, edgecolor="0.35", alpha=0.9)
        for line in connectors:
            line.set_visible(False)
        y_top = ins.get_ylim()[1]
        ax.annotate(f"{k + 1}", (t0, y_top), xytext=(1, 1), textcoords="offset points",
                    fontsize=7.5, color="0.25", va="bottom", ha="left")
        insets.append(ins)
    return insets


def _set_case_title(fig, case: int, what: str) -> None:
    """Figure title naming the case, with the case's current on a second line."""
    fig.suptitle(f"Case {case}: {what}\n" + CASE_DESCRIPTIONS[case], fontsize=10.5)


# --------------------------------------------------------------------------------------------
# The figures. Each has a data step (reads and checks inputs, may raise InputError) and a
# draw step (no I/O, no input errors).
# --------------------------------------------------------------------------------------------


@dataclass
class FigureSpec:
    name: str
    size: Tuple[float, float]
    description: str
    load: Callable[[Results], dict]
    # draw(data, notes) -> Figure; appends remarks for the progress line to notes.
    draw: Callable[[dict, List[str]], "plt.Figure"]


def _load_turning(res: Results) -> dict:
    length, runs = res.turn()
    return {"length": length, "runs": runs}


def _draw_turning(d: dict, notes: List[str]):
    fig, ax = _new_figure(SIZE_TURN)
    L = d["length"]
    for k, run in enumerate(d["runs"]):
        x, y = run.data["x_m"] / L, run.data["y_m"] / L
        label = rf"$\delta_r$ = {_format_angle(run.rudder_deg)}°"
        td = run.summary.get("tactical_diameter_m")
        if isinstance(td, (int, float)) and math.isfinite(td):
            label += f" (tactical diameter {td / L:.2f} L)"
        ax.plot(y, x, color=TURN_COLORS[k % len(TURN_COLORS)],
                linestyle=TURN_LINESTYLES[(k // len(TURN_COLORS)) % len(TURN_LINESTYLES)],
                label=label, gid=f"turn:{_format_angle(run.rudder_deg)}")
    ax.plot([0.0], [0.0], marker="o", color="black", linestyle="none", markersize=4,
            label="start")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("Y/L: east y (NED) / L [–]")
    ax.set_ylabel("X/L: north x (NED) / L [–]")
    ax.set_title(f"Turning test at fixed rudder angles (L = {L:g} m)", pad=48)
    # Above the axes: inside it would cover a circle.
    _legend_above(ax, ncol=2)
    return fig


def _load_current(res: Results) -> dict:
    return {"traces": res.traces(4, COLS_CURRENT)}


def _draw_current(d: dict, notes: List[str]):
    fig, ax = _new_figure(SIZE_CURRENT)
    tr = d["traces"]
    ref = tr[CONTROLLERS[0]]
    same = all(
        len(tr[c]["time_s"]) == len(ref["time_s"])
        and np.allclose(tr[c]["time_s"], ref["time_s"])
        and np.allclose(tr[c]["current_speed_mps"], ref["current_speed_mps"], atol=1e-9)
        for c in CONTROLLERS
    )
    if same:
        ax.plot(ref["time_s"], ref["current_speed_mps"], color="black",
                label=r"$U_C$ (identical in the BC, SMC and BISMC runs)", gid="current:all")
    else:
        _plot_controllers(ax, tr, "current_speed_mps", "current")
    ax.set_xlabel(LABEL_TIME)
    ax.set_ylabel(LABEL_CURRENT)
    fig.suptitle("Case 4: ocean current speed\n" + CASE_DESCRIPTIONS[4], fontsize=10.5)
    _legend_above(ax)
    return fig


def _load_tracking(case: int):
    return lambda res: {"case": case, "traces": res.traces(case, COLS_TRACKING)}


def _check_same_reference(traces, columns, notes):
    """The reference is drawn from the BC run; say so if another run's reference differs."""
    ref = traces[CONTROLLERS[0]]
    for c in CONTROLLERS[1:]:
        t = traces[c]
        for col in columns:
            same = len(t["time_s"]) == len(ref["time_s"]) and np.allclose(t[col], ref[col])
            if not same:
                notes.append(f"{col} of {CONTROLLER_LABELS[c]} differs from BC's (BC's drawn)")


def _draw_tracking(d: dict, notes: List[str]):
    fig, (ax_h, ax_z) = _new_figure(SIZE_TRACKING, 2, 1, sharex=True)
    tr = d["traces"]
    ref = tr[CONTROLLERS[0]]
    _check_same_reference(tr, ("psi_ref_deg", "z_ref_m"), notes)
    ax_h.plot(ref["time_s"], ref["psi_ref_deg"], label="reference", gid="heading:ref",
              **REFERENCE_STYLE)
    _plot_controllers(ax_h, tr, "psi_deg", "heading")
    ax_h.set_ylabel(LABEL_HEADING)
    _legend_above(ax_h)
    ax_z.plot(ref["time_s"], ref["z_ref_m"], label="reference", gid="depth:ref",
              **REFERENCE_STYLE)
    _plot_controllers(ax_z, tr, "z_m", "depth")
    ax_z.invert_yaxis()
    ax_z.set_ylabel(LABEL_DEPTH)
    ax_z.set_xlabel(LABEL_TIME)
    ax_z.set_title(DEPTH_NOTE, fontsize=8, loc="right", color="0.3")
    _set_case_title(fig, d["case"], "heading (top) and depth (bottom) tracking")
    return fig


def _load_fin(case: int, column: str, windows):
    cols = ("time_s", column)
    return lambda res: {"case": case, "column": column, "windows": windows,
                        "traces": res.traces(case, cols), "limit_deg": res.fin_limit_deg(case)}


def _fin_figure(name_word: str, label: str):
    def draw(d: dict, notes: List[str]):
        fig, ax = _new_figure(SIZE_FIN)
        gid = "rudder" if d["column"] == "rudder_deg" else "elevator"
        _plot_controllers(ax, d["traces"], d["column"], gid)
        limit = d.get("limit_deg")
        if limit is not None:
            for sign in (1, -1):
                ax.axhline(sign * limit, color="0.45", linestyle=":", linewidth=1.0, zorder=1.5,
                           gid=f"saturation:{'+' if sign > 0 else '-'}",
                           label=f"saturation ±{limit:g}°" if sign > 0 else None)
        else:
            notes.append("no fin_limit_deg in the runs' summary.json: no saturation lines")
        if d["windows"]:
            _add_zoom_insets(ax, d["traces"], d["column"], d["windows"], notes)
        ax.set_xlabel(LABEL_TIME)
        ax.set_ylabel(label)
        _legend_above(ax, ncol=4)
        _set_case_title(fig, d["case"], name_word)
        return fig

    return draw


def _load_trajectory(case: int):
    return lambda res: {"case": case, "traces": res.traces(case, COLS_TRAJECTORY)}


def _draw_trajectory(d: dict, notes: List[str]):
    fig, (ax_p, ax_s) = _new_figure(SIZE_TRAJECTORY, 1, 2,
                                    gridspec_kw={"width_ratios": [1.0, 1.9]})
    tr = d["traces"]
    for c in CONTROLLERS:
        t = tr[c]
        # Line styles as well as colours: the three paths often lie on one another.
        style = {"color": CONTROLLER_COLORS[c], "label": CONTROLLER_LABELS[c],
                 "zorder": CONTROLLER_ZORDER[c], **CONTROLLER_PATH_STYLE[c]}
        ax_p.plot(t["y_m"], t["x_m"], gid=f"plan:{c}", **style)
        ax_s.plot(t["x_m"], t["z_m"], gid=f"side:{c}", **style)
    start = tr[CONTROLLERS[0]]
    ax_p.plot([start["y_m"][0]], [start["x_m"][0]], marker="o", color="black",
              linestyle="none", markersize=4, label="start")
    ax_s.plot([start["x_m"][0]], [start["z_m"][0]], marker="o", color="black",
              linestyle="none", markersize=4, label="start")
    ax_p.set_aspect("equal", adjustable="datalim")
    ax_p.set_xlabel(LABEL_EAST)
    ax_p.set_ylabel(LABEL_NORTH)
    ax_p.set_title("plan view (north up)")
    ax_s.invert_yaxis()
    ax_s.set_xlabel(LABEL_NORTH)
    ax_s.set_ylabel(LABEL_DEPTH)
    ax_s.set_title("side view (north-down plane); " + DEPTH_NOTE, fontsize=8.5)
    ax_p.legend(loc="best", framealpha=0.9)
    _set_case_title(fig, d["case"], "trajectories, plan and side view")
    return fig


def _specs() -> List[FigureSpec]:
    specs = [
        FigureSpec("fig08_turning", SIZE_TURN,
                   "turning trajectories (X/L, Y/L) at each rudder angle of turn/",
                   _load_turning, _draw_turning),
        FigureSpec("fig09_current_speed", SIZE_CURRENT,
                   "Case 4 current speed U_C over time",
                   _load_current, _draw_current),
    ]
    for case in (1, 2, 3):
        specs.append(FigureSpec(f"fig10_tracking_case{case}", SIZE_TRACKING,
                                f"Case {case} heading and depth tracking",
                                _load_tracking(case), _draw_tracking))
    for name, case, col, label, word, windows in (
        ("fig11_rudder_case1", 1, "rudder_deg", LABEL_RUDDER, "vertical fin (rudder) angle",
         RUDDER_INSETS_CASE1),
        ("fig12_elevator_case1", 1, "elevator_deg", LABEL_ELEVATOR,
         "horizontal fin (elevator) angle", ELEVATOR_INSETS_CASE1),
    ):
        specs.append(FigureSpec(name, SIZE_FIN, f"Case {case} {word} with zoom insets",
                                _load_fin(case, col, windows), _fin_figure(word, label)))
    specs.append(FigureSpec("fig13_tracking_case4", SIZE_TRACKING,
                            "Case 4 heading and depth tracking",
                            _load_tracking(4), _draw_tracking))
    for name, col, label, word in (
        ("fig14_rudder_case4", "rudder_deg", LABEL_RUDDER, "vertical fin (rudder) angle"),
        ("fig15_elevator_case4", "elevator_deg", LABEL_ELEVATOR,
         "horizontal fin (elevator) angle"),
    ):
        specs.append(FigureSpec(name, SIZE_FIN, f"Case 4 {word}", _load_fin(4, col, ()),
                                _fin_figure(word, label)))
    for case in CASES:
        specs.append(FigureSpec(f"trajectory_case{case}", SIZE_TRAJECTORY,
                                f"Case {case} plan and side view of the trajectories",
                                _load_trajectory(case), _draw_trajectory))
    return specs


FIGURES: Dict[str, FigureSpec] = {s.name: s for s in _specs()}
FIGURE_NAMES: Tuple[str, ...] = tuple(FIGURES)


def figure_pixel_size(name: str) -> Tuple[int, int]:
    """(width, height) in pixels of the PNG written for figure `name`."""
    w, h = FIGURES[name].size
    return int(round(w * DPI)), int(round(h * DPI))


def build_figure(name: str, results, notes: Optional[List[str]] = None) -> "plt.Figure":
    """Reads what figure `name` needs from `results` (a Results or a folder path) and returns
    the drawn matplotlib Figure (the caller closes it). Remarks (a skipped inset, differing
    references) are appended to `notes` if given. Raises InputError or KeyError."""
    spec = FIGURES[name]
    res = results if isinstance(results, Results) else Results(results)
    return spec.draw(spec.load(res), notes if notes is not None else [])


# --------------------------------------------------------------------------------------------
# Writing
# --------------------------------------------------------------------------------------------


def _umask_file_mode() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return 0o666 & ~mask


_FILE_MODE = _umask_file_mode()


def _save_atomically(fig, out_dir: Path, name: str) -> List[Path]:
    """Writes NAME.png and NAME.svg via temporary files in out_dir, then renames both."""
    targets = []
    tmps = []
    try:
        for ext in ("png", "svg"):
            fd, tmp = tempfile.mkstemp(dir=out_dir, prefix=f".{name}.", suffix=f".{ext}.tmp")
            tmps.append(tmp)
            metadata = {"Date": None} if ext == "svg" else {"Software": None}
            with os.fdopen(fd, "wb") as f:
                fig.savefig(f, format=ext, dpi=DPI, metadata=metadata)
            os.chmod(tmp, _FILE_MODE)  # mkstemp makes 0600; give the usual umask-based mode
            targets.append(out_dir / f"{name}.{ext}")
        for tmp, target in zip(tmps, targets):
            os.replace(tmp, target)
        tmps = []
        return targets
    finally:
        for tmp in tmps:
            try:
                os.unlink(tmp)
            except FileNotFoundError:
                pass


def _parse_only(values: Optional[List[str]]) -> List[str]:
    if not values:
        return list(FIGURE_NAMES)
    names = []
    for v in values:
        for n in v.split(","):
            n = n.strip()
            if n and n not in names:
                names.append(n)
    unknown = [n for n in names if n not in FIGURES]
    if unknown:
        raise InputError(
            f"unknown figure name{'s' if len(unknown) > 1 else ''}: {', '.join(unknown)} "
            f"(known: {', '.join(FIGURE_NAMES)})"
        )
    if not names:
        raise InputError("--only: no figure names given")
    return [n for n in FIGURE_NAMES if n in names]


def main(argv: Optional[Sequence[str]] = None) -> int:
    parser = argparse.ArgumentParser(
        prog="auvsim_plot.py",
        description="Draws the paper's Figs. 8-15 and the trajectory figures from an "
        "`auvsim reproduce` results folder (PNG at 150 dpi and SVG).",
    )
    parser.add_argument("results_dir", metavar="DIR", nargs="?",
                        help="results folder written by `auvsim reproduce --out DIR`")
    parser.add_argument("--out", metavar="FIGDIR",
                        help="where to write the figures (default: DIR/figures)")
    parser.add_argument("--only", metavar="NAME[,NAME...]", action="append",
                        help="render only these figures (repeatable); see --list")
    parser.add_argument("--list", action="store_true",
                        help="print the figure names and what each needs, then exit")
    args = parser.parse_args(argv)

    if args.list:
        for s in FIGURES.values():
            print(f"{s.name}: {s.description}")
        return 0
    if args.results_dir is None:
        parser.print_usage(sys.stderr)
        print("auvsim_plot.py: error: the results folder DIR is required", file=sys.stderr)
        return 2

    try:
        names = _parse_only(args.only)
        root = Path(args.results_dir)
        if not root.is_dir():
            raise InputError(f"missing results folder: {root}")
        res = Results(root)
        # Read and check every input before drawing anything.
        data = {n: FIGURES[n].load(res) for n in names}
        out_dir = Path(args.out) if args.out else root / "figures"
        try:
            out_dir.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise InputError(f"cannot create output folder {out_dir}: {e}") from e
    except InputError as e:
        print(f"auvsim_plot.py: error: {e}", file=sys.stderr)
        return 2

    for i, n in enumerate(names, 1):
        notes: List[str] = []
        fig = FIGURES[n].draw(data[n], notes)
        try:
            _save_atomically(fig, out_dir, n)
        finally:
            plt.close(fig)
        note = f" ({'; '.join(notes)})" if notes else ""
        print(f"[{i}/{len(names)}] {n}: wrote {out_dir / n}.png, .svg{note}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
