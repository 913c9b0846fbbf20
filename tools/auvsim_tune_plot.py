#!/usr/bin/python3
"""Figures of a tuning report folder (`auvsim tune report STORE --out DIR`).

Reads DIR/evaluations.csv and writes, as PNG (150 dpi) and SVG into DIR/figures (or --out):
  convergence  J of every training evaluation against its index (search and polish marked
               apart) and the best J so far; a log axis where J spans more than two decades
  variables    each variable's value at every training evaluation, the best point marked; a log
               axis for a variable whose values are positive and span more than a decade
Use Debian's /usr/bin/python3 (numpy, matplotlib).

Usage: /usr/bin/python3 tools/auvsim_tune_plot.py DIR [--out FIGDIR]
"""
import argparse
import csv
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from auvsim_plot import _save_atomically  # noqa: E402  (the same atomic PNG + SVG writer)

TRAINING = ("search", "polish", "train-start")
COLORS = {"search": "#0072B2", "polish": "#D55E00", "train-start": "#009E73"}


def read(path: Path):
    with path.open(newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"error: {path}: no evaluations")
    return rows


def number(text: str) -> float:
    return float(text) if text != "" else math.nan


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder", type=Path, help="a folder written by auvsim tune report --out")
    parser.add_argument("--out", type=Path, help="figure folder (default: FOLDER/figures)")
    args = parser.parse_args()
    csv_path = args.folder / "evaluations.csv"
    if not csv_path.is_file():
        sys.exit(f"error: {csv_path}: not found (write it with auvsim tune report STORE --out DIR)")
    rows = [r for r in read(csv_path) if r["phase"] in TRAINING]
    header = list(csv.DictReader(csv_path.open(newline="")).fieldnames)
    fixed = ["evaluation", "phase", "objective", "best_so_far", "diverged", "wall_s", "same_as"]
    variables = [h for h in header[len(fixed):] if "(" not in h]
    out = args.out or args.folder / "figures"
    out.mkdir(parents=True, exist_ok=True)
    index = [int(r["evaluation"]) for r in rows]
    objective = [number(r["objective"]) for r in rows]
    best = [number(r["best_so_far"]) for r in rows]
    best_at = index[min(range(len(rows)), key=lambda i: objective[i])]

    fig, ax = plt.subplots(figsize=(7, 4), constrained_layout=True)
    for phase in TRAINING:
        xs = [i for i, r in zip(index, rows) if r["phase"] == phase]
        ys = [j for j, r in zip(objective, rows) if r["phase"] == phase]
        if xs:
            ax.plot(xs, ys, "o", ms=3, color=COLORS[phase], label=phase)
    ax.step(index, best, where="post", color="black", lw=1.2, label="best so far")
    positive = [j for j in objective if j > 0]
    if positive and max(positive) / min(positive) > 100:
        ax.set_yscale("log")
    ax.set_xlabel("evaluation")
    ax.set_ylabel("objective J")
    ax.set_title(f"convergence ({args.folder.name})")
    ax.legend(fontsize=8)
    _save_atomically(fig, out, "convergence")
    plt.close(fig)

    fig, axes = plt.subplots(len(variables), 1, figsize=(7, 1.8 * len(variables) + 0.6),
                             sharex=True, constrained_layout=True, squeeze=False)
    for ax, name in zip(axes[:, 0], variables):
        values = [number(r[name]) for r in rows]
        for phase in TRAINING:
            xs = [i for i, r in zip(index, rows) if r["phase"] == phase]
            ys = [v for v, r in zip(values, rows) if r["phase"] == phase]
            if xs:
                ax.plot(xs, ys, "o", ms=3, color=COLORS[phase])
        ax.axvline(best_at, color="black", lw=0.8, ls="--")
        if min(values) > 0 and max(values) / min(values) > 10:
            ax.set_yscale("log")
        ax.set_ylabel(name.split(".")[-1])
        ax.set_title(name, fontsize=8, loc="left")
    axes[-1, 0].set_xlabel("evaluation (dashed: the best)")
    _save_atomically(fig, out, "variables")
    plt.close(fig)
    print(f"wrote {out}/convergence.png, variables.png (and .svg)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
