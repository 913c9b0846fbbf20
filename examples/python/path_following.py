#!/usr/bin/env python3
"""Fly a lawnmower survey under a current with each guidance law and compare how well each holds
the lines, then plot the tracks (path_following.png).

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/path_following.py --out DIR
"""
import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import auvsim  # noqa: E402

DATA = pathlib.Path(__file__).resolve().parents[2] / "data"
COLORS = {"los": "#0072B2", "ilos": "#D55E00", "alos": "#009E73", "alos3d": "#CC79A7"}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=".", help="folder for path_following.png")
    parser.add_argument("--current", type=float, default=0.5, help="current speed [m/s]")
    parser.add_argument("--direction", type=float, default=90.0,
                        help="where the current sets toward [deg from north]")
    args = parser.parse_args()

    scenario = auvsim.load_scenario(DATA / "scenarios" / "paths" / "sprite200-line-cross-current.toml")
    # A survey of three 200 m lines, 40 m apart, at 10 m depth (NED: x north, y east, z down).
    scenario.set_path(auvsim.lawnmower_path((0, 0, 10), 0, 3, 200, 40, "starboard"),
                      "along_track", 10)
    scenario.set("current.speed_mps", args.current)
    scenario.set("current.heading_deg", args.direction)
    scenario.set("timing.duration_s", 450.0)

    fig, ax = plt.subplots(figsize=(6, 6))
    waypoints = scenario.path()["waypoints_m"]
    ax.plot([w[1] for w in waypoints], [w[0] for w in waypoints], "k--o", markersize=3,
            label="path")
    print(f"{'law':8} {'cross-track RMS [m]':>20} {'largest [m]':>12} {'completed [s]':>14}")
    for law in ("los", "ilos", "alos", "alos3d"):
        scenario.set("guidance.law", law)
        result = auvsim.simulate(scenario)
        p = result.path
        done = "—" if p["completion_time_s"] is None else f"{p['completion_time_s']:.1f}"
        print(f"{law:8} {p['cross_track_rms_m']:>20.3f} {p['cross_track_max_m']:>12.3f} "
              f"{done:>14}")
        ax.plot(result.trace["y_m"], result.trace["x_m"], color=COLORS[law], label=law)
    ax.set_xlabel("east y [m]")
    ax.set_ylabel("north x [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend()
    ax.set_title(f"Sprite 200, current {args.current} m/s toward {args.direction:g}°")
    out = pathlib.Path(args.out) / "path_following.png"
    fig.savefig(out, dpi=120, bbox_inches="tight")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
