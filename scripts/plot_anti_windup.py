#!/usr/bin/python3
"""The anti-windup figure of docs/controllers.md ("Inner-loop anti-windup").

Reads the BISMC traces of the paper-literal reproduction (results/runs) and of the experiment
profile bismc-anti-windup (results/experiments/profiles/bismc-anti-windup/runs), as
scripts/reproduce.sh and scripts/experiments.sh write them, and draws the elevator angle and the
depth of every case, paper law against conditional anti-windup. Writes
results/figures/anti_windup.png and .svg.

Usage: /usr/bin/python3 scripts/plot_anti_windup.py [RESULTS_DIR]
"""
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_columns(path: Path, names):
    if not path.is_file():
        sys.exit(f"plot_anti_windup: {path} is missing; run scripts/reproduce.sh and "
                 "scripts/experiments.sh first")
    with path.open() as f:
        header = f.readline().strip().split(",")
    missing = [n for n in names if n not in header]
    if missing:
        sys.exit(f"plot_anti_windup: {path} has no column {missing[0]}")
    data = np.loadtxt(path, delimiter=",", skiprows=1, usecols=[header.index(n) for n in names])
    return {n: data[:, i] for i, n in enumerate(names)}


def main() -> None:
    results = Path(sys.argv[1] if len(sys.argv) > 1 else "results")
    runs = {
        "paper law (no anti-windup)": results / "runs",
        "conditional anti-windup": results / "experiments/profiles/bismc-anti-windup/runs",
    }
    columns = ["time_s", "elevator_deg", "z_m", "z_ref_m"]
    fig, axes = plt.subplots(4, 2, figsize=(12, 11), sharex=True)
    for row, case in enumerate(range(1, 5)):
        for label, root in runs.items():
            t = read_columns(root / f"case{case}/bismc/trace.csv", columns)
            style = dict(lw=0.9) if label.startswith("paper") else dict(lw=0.9, ls="--")
            axes[row, 0].plot(t["time_s"], t["elevator_deg"], label=label, **style)
            axes[row, 1].plot(t["time_s"], t["z_m"], label=label, **style)
        axes[row, 1].plot(t["time_s"], t["z_ref_m"], color="0.6", lw=0.7, label="reference")
        axes[row, 0].set_ylabel(f"Case {case}\nelevator δ_q [deg]")
        axes[row, 1].set_ylabel("depth z [m] (NED, down)")
        axes[row, 1].invert_yaxis()
        for ax in axes[row]:
            ax.grid(True, lw=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    axes[0, 1].legend(loc="lower right", fontsize=8)
    axes[0, 0].legend(loc="upper right", fontsize=8)
    fig.suptitle("BISMC depth: elevator and depth without and with inner-loop anti-windup")
    fig.tight_layout()
    out = results / "figures"
    out.mkdir(parents=True, exist_ok=True)
    for ext in ("png", "svg"):
        fig.savefig(out / f"anti_windup.{ext}", dpi=110)
    print(f"wrote {out / 'anti_windup.png'}, .svg")


if __name__ == "__main__":
    main()
