#!/usr/bin/python3
"""Figures of a manoeuvre folder (`auvsim manoeuvre VEHICLE.toml --out DIR`).

Reads DIR/manoeuvres.json and the CSV traces it names, and writes into DIR/figures (or --out),
for each set of conditions present (reference, realistic), one file per figure and format:
  turning_circles_<cond>   tracks, east (y) across and north (x) up, equal aspect
  zigzags_<cond>           horizontal zig-zags: heading ψ and rudder δr against time
  vertical_zigzag_<cond>   vertical zig-zag: pitch θ and stern plane δs against time
  depth_change_<cond>      depth (down positive, axis inverted) and pitch θ / stern δs
  spiral_<cond>            steady yaw rate against rudder, decreasing and increasing sweeps
  turning_compare          largest-rudder track of each conditions overlaid (when both exist)
Rudder signs are as the simulator writes them (negative δr turns to starboard).
Use Debian's /usr/bin/python3 (numpy, matplotlib).

Usage: /usr/bin/python3 tools/auvsim_manoeuvre_plot.py DIR [--out FIGDIR] [--format png,svg]
"""
import argparse
import json
import sys
from functools import partial
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

plt.rcParams["svg.hashsalt"] = "auvsim_manoeuvre_plot"  # the same SVG ids on every run

PROG = "auvsim_manoeuvre_plot.py"
DPI = 150
FORMATS = ("png", "svg", "pdf")
COLUMNS = ("t_s", "x_m", "y_m", "z_m", "theta_deg", "psi_deg", "rudder_deg", "stern_deg")


class InputError(Exception):
    pass


def read_json(folder: Path) -> dict:
    path = folder / "manoeuvres.json"
    if not folder.is_dir():
        raise InputError(f"{folder} is not a folder: run `auvsim manoeuvre --out DIR` first")
    if not path.is_file():
        raise InputError(f"{path} is missing: run `auvsim manoeuvre --out {folder}` first")
    try:
        data = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, ValueError) as e:
        raise InputError(f"{path}: cannot parse: {e}") from e
    if not isinstance(data, dict) or not isinstance(data.get("conditions"), dict):
        raise InputError(f"{path}: no 'conditions' object (not a manoeuvre summary)")
    return data


def read_trace(folder: Path, rel: str) -> dict:
    """Columns of one CSV trace, {name: array}."""
    path = folder / rel
    try:
        with path.open() as f:
            header = f.readline().strip().split(",")
            table = np.loadtxt(f, delimiter=",", ndmin=2)
    except FileNotFoundError:
        raise InputError(f"{path} is missing (trace named in {folder / 'manoeuvres.json'})") \
            from None
    except (OSError, UnicodeDecodeError, ValueError) as e:
        raise InputError(f"{path}: cannot parse: {e}") from e
    missing = [c for c in COLUMNS if c not in header]
    if missing or table.shape[1] != len(header) or len(table) == 0:
        raise InputError(f"{path}: not a manoeuvre trace (missing {missing or 'rows'})")
    return {name: table[:, i] for i, name in enumerate(header)}


def trace_paths(conditions: dict) -> list:
    """Every trace the summary names, to check them all before drawing anything."""
    paths = []
    for cond in conditions.values():
        paths += [t["trace"] for t in cond.get("turning_circles", [])]
        paths += [z["trace"] for z in cond.get("zigzags", [])]
        if "depth_change" in cond:
            paths.append(cond["depth_change"]["trace"])
    return paths


def finish_track(fig, ax, title):
    """Start marker, equal aspect, NED labels (east across, north up) of a track plot."""
    ax.plot([0], [0], "ko", ms=6, label="start (heading north)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("y, east [m]")
    ax.set_ylabel("x, north [m]")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    return fig


def figure_turning(folder, vehicle, cond_name, circles):
    fig, ax = plt.subplots(figsize=(7, 7))
    for c in circles:
        tr = read_trace(folder, c["trace"])
        acting = c.get("acting_rudder_deg", c["rudder_deg"])
        act = f", acting {acting:.1f}°" if abs(acting - c["rudder_deg"]) > 0.05 else ""
        ax.plot(tr["y_m"], tr["x_m"], lw=1.2,
                label=f"δr = {c['rudder_deg']:.0f}°{act}: TD {c['tactical_diameter_m']:.2f} m")
    return finish_track(fig, ax, f"{vehicle}\nturning circles ({cond_name})")


def figure_zigzag(folder, vehicle, cond_name, zigzags, vertical):
    state, fin = ("theta_deg", "stern_deg") if vertical else ("psi_deg", "rudder_deg")
    s_label, f_label = ("pitch θ [deg]", "stern plane δs [deg]") if vertical else \
        ("heading ψ [deg]", "rudder δr [deg]")
    fig, axes = plt.subplots(len(zigzags), 1, figsize=(10, 3.4 * len(zigzags)), squeeze=False)
    for ax, z in zip(axes[:, 0], zigzags):
        tr = read_trace(folder, z["trace"])
        angle = z["switch_angle_deg"]
        ax.plot(tr["t_s"], tr[state], "C0", lw=1.2, label=s_label.split(" [")[0])
        for sign in (1, -1):
            ax.axhline(sign * angle, color="C0", ls="--", lw=0.8)
        for k, t in enumerate(z.get("switch_times_s", [])):
            ax.axvline(t, color="0.6", ls=":", lw=0.7, label="switch" if k == 0 else None)
        ax.set_ylabel(s_label, color="C0")
        ax.set_xlabel("time [s]")
        ax.grid(alpha=0.3)
        fax = ax.twinx()
        fax.plot(tr["t_s"], tr[fin], "C3", lw=1.0, label=f_label.split(" [")[0])
        fax.set_ylabel(f_label, color="C3")
        lim = max(np.max(np.abs(tr[state])), np.max(np.abs(tr[fin])), angle)
        for a in (ax, fax):  # one scale on both axes, headroom for the legend
            a.set_ylim(-1.15 * lim, 1.6 * lim)
        ax.set_title(f"{z['fin_deg']:.0f}°/{angle:.0f}° zig-zag: 1st overshoot "
                     f"{z.get('first_overshoot_deg', float('nan')):.2f}°, 2nd "
                     f"{z.get('second_overshoot_deg', float('nan')):.2f}°", fontsize=10)
        h1, l1 = ax.get_legend_handles_labels()
        h2, l2 = fax.get_legend_handles_labels()
        ax.legend(h1 + h2, l1 + l2, loc="upper right", ncol=3, fontsize=8)
    kind = "vertical zig-zag" if vertical else "zig-zags"
    fig.suptitle(f"{vehicle}: {kind} ({cond_name})")
    fig.tight_layout()
    return fig


def figure_depth(folder, vehicle, cond_name, dc):
    tr = read_trace(folder, dc["trace"])
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True)
    ax1.plot(tr["t_s"], tr["z_m"], "C0", lw=1.2, label="depth z")
    ax1.axhline(dc["target_depth_m"], color="k", ls="--", lw=0.9,
                label=f"target {dc['target_depth_m']:.1f} m")
    ax1.invert_yaxis()
    ax1.set_ylabel("depth z, down [m]")
    ax1.legend(loc="best", fontsize=8)
    ax2.plot(tr["t_s"], tr["theta_deg"], "C0", lw=1.2, label="pitch θ")
    ax2.plot(tr["t_s"], tr["stern_deg"], "C3", lw=0.9, alpha=0.8, label="stern plane δs")
    ax2.set_ylabel("angle [deg]")
    ax2.set_xlabel("time [s]")
    ax2.legend(loc="best", fontsize=8)
    for ax in (ax1, ax2):
        ax.grid(alpha=0.3)
    ax1.set_title(f"{vehicle}\ndepth change {dc.get('start_depth_m', tr['z_m'][0]):.1f} → "
                  f"{dc['target_depth_m']:.1f} m ({cond_name})")
    fig.tight_layout()
    return fig


def figure_spiral(_folder, vehicle, cond_name, spiral):
    fig, ax = plt.subplots(figsize=(8, 6))
    styles = {"decreasing": ("C0", "-", "<", 9, "δr decreasing (sweep ←)"),
              "increasing": ("C3", "--", ">", 5, "δr increasing (sweep →)")}
    for direction, (color, ls, marker, ms, label) in styles.items():
        pts = [p for p in spiral["points"] if p["direction"] == direction]
        if pts:
            ax.plot([p["rudder_deg"] for p in pts], [p["yaw_rate_degps"] for p in pts],
                    color=color, ls=ls, marker=marker, ms=ms, lw=1.1, label=label)
    ax.axhline(0, color="k", lw=0.6)
    ax.axvline(0, color="k", lw=0.6)
    ax.set_xlabel("rudder δr [deg]")
    ax.set_ylabel("steady yaw rate r [deg/s]")
    ax.set_title(f"{vehicle}\nspiral ({cond_name}; {spiral.get('hold_s', float('nan')):.0f} s"
                 f" per angle)")
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    return fig


def figure_compare(folder, vehicle, conditions):
    fig, ax = plt.subplots(figsize=(7, 7))
    for i, (name, cond) in enumerate(conditions.items()):
        c = max(cond["turning_circles"], key=lambda t: abs(t["rudder_deg"]))
        tr = read_trace(folder, c["trace"])
        acting = c.get("acting_rudder_deg", c["rudder_deg"])
        ax.plot(tr["y_m"], tr["x_m"], f"C{i}", ls=("-", "--")[i % 2], lw=1.2,
                label=f"{name}: δr = {c['rudder_deg']:.0f}° (acting {acting:.1f}°), "
                      f"TD {c['tactical_diameter_m']:.2f} m")
    return finish_track(fig, ax,
                        f"{vehicle}\nlargest-rudder turning circle: {' vs '.join(conditions)}")


def figures(folder: Path, data: dict):
    """(name, draw) for every figure the summary supports."""
    vehicle = data.get("vehicle", "vehicle")
    conds = dict(sorted(data["conditions"].items(), key=lambda kv: kv[0] != "reference"))
    out = []
    for name, c in conds.items():
        zigzags = c.get("zigzags", [])
        parts = [("turning_circles", figure_turning, c.get("turning_circles")),
                 ("zigzags", partial(figure_zigzag, vertical=False),
                  [z for z in zigzags if z.get("plane") == "horizontal"]),
                 ("vertical_zigzag", partial(figure_zigzag, vertical=True),
                  [z for z in zigzags if z.get("plane") == "vertical"]),
                 ("depth_change", figure_depth, c.get("depth_change")),
                 ("spiral", figure_spiral, c.get("spiral") if c.get("spiral", {}).get("points")
                  else None)]
        out += [(f"{stem}_{name}", partial(draw, folder, vehicle, name, part))
                for stem, draw, part in parts if part]
    with_turns = {n: c for n, c in conds.items() if c.get("turning_circles")}
    if len(with_turns) >= 2:
        out.append(("turning_compare", lambda: figure_compare(folder, vehicle, with_turns)))
    return out


def save(fig, out: Path, name: str, formats) -> str:
    """Writes NAME.<format> for each format; returns the paths written, comma-separated."""
    paths = [out / f"{name}.{ext}" for ext in formats]
    try:
        for path, ext in zip(paths, formats):
            meta = {"Date": None} if ext in ("svg", "pdf") else {"Software": None}
            fig.savefig(path, format=ext, dpi=DPI, metadata=meta)
    except OSError as e:
        raise InputError(f"cannot write {path}: {e}") from e
    finally:
        plt.close(fig)
    return ", ".join(map(str, paths))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.splitlines()[0])
    parser.add_argument("folder", metavar="DIR", help="folder of `auvsim manoeuvre --out DIR`")
    parser.add_argument("--out", metavar="FIGDIR", help="where to write (default: DIR/figures)")
    parser.add_argument("--format", default="png,svg",
                        help=f"comma-separated formats out of {','.join(FORMATS)} (png,svg)")
    args = parser.parse_args(argv)
    formats = [f.strip().lower() for f in args.format.split(",") if f.strip()]
    if not formats or any(f not in FORMATS for f in formats):
        parser.error(f"--format: choose from {','.join(FORMATS)}, got '{args.format}'")
    folder = Path(args.folder)
    summary = folder / "manoeuvres.json"
    try:
        data = read_json(folder)
        to_draw = figures(folder, data)
        for rel in trace_paths(data["conditions"]):
            if not (folder / rel).is_file():
                raise InputError(f"{folder / rel} is missing (trace named in {summary})")
        out = Path(args.out) if args.out else folder / "figures"
        try:
            out.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise InputError(f"cannot create output folder {out}: {e}") from e
        for k, (name, draw) in enumerate(to_draw, 1):
            print(f"[{k}/{len(to_draw)}] {name}: wrote {save(draw(), out, name, formats)}",
                  flush=True)
    except InputError as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 2
    except (KeyError, TypeError, AttributeError) as e:  # a summary of another layout
        print(f"{PROG}: error: {summary}: unexpected layout ({e!r})", file=sys.stderr)
        return 2
    return 0

if __name__ == "__main__":
    sys.exit(main())
