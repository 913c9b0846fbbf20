#!/usr/bin/python3
"""Figures of a campaign report folder (`auvsim campaign report STORE --out DIR`).

Reads DIR/runs.csv (every run with its sample's drawn parameters) and writes, as PNG (150 dpi)
and SVG into DIR/figures (or --out):
  ecdf        empirical CDF of each headline metric per arm
  box         box plots of the same (whiskers at p5 and p95, the worst run marked)
  paired      histograms of the paired differences (other arm − last arm) per sample, on bins
              shared by every arm of a metric
  parameters  each tracking IAE against each varied parameter (one colour per arm), the
              parameter's axis labelled with its unit from DIR/report.json
Only finished (status ok) runs are drawn. The arms bc, smc and bismc take the paper figures'
colours (tools/auvsim_plot.py); a metric spanning more than two decades is drawn on a log scale
(symmetric-log where it has zeros). Use Debian's /usr/bin/python3 (numpy, matplotlib).

Usage: /usr/bin/python3 tools/auvsim_campaign_plot.py DIR [--out FIGDIR]
"""
import argparse
import csv
import json
import math
import sys
from pathlib import Path
from typing import Dict, List

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from auvsim_plot import CONTROLLER_COLORS, CONTROLLER_LABELS  # noqa: E402  (one palette)
from auvsim_plot import _save_atomically  # noqa: E402  (the same atomic PNG + SVG writer)

# Arms that are not a paper controller: the rest of the Okabe–Ito palette.
OTHER_COLORS = ["#CC79A7", "#E69F00", "#56B4E9", "#000000", "#F0E442", "#999999"]


def arm_colors(arms):
    """A colour per arm: the paper figures' for bc, smc, bismc, then the others in turn."""
    others = iter(OTHER_COLORS * (len(arms) // len(OTHER_COLORS) + 1))
    return {arm: CONTROLLER_COLORS.get(arm) or next(others) for arm in arms}


def arm_label(arm: str) -> str:
    return CONTROLLER_LABELS.get(arm, arm)


def set_scale(ax, axis: str, values) -> None:
    """Log where the finite values span more than two decades (symlog if any is ≤ 0)."""
    v = np.concatenate([np.asarray(x, dtype=float) for x in values]) if values else np.array([])
    v = v[np.isfinite(v)]
    if v.size == 0:
        return
    positive = v[v > 0]
    if positive.size == 0 or positive.max() / positive.min() <= 100:
        return
    setter = ax.set_xscale if axis == "x" else ax.set_yscale
    if positive.size == v.size:
        setter("log")
    else:
        setter("symlog", linthresh=float(positive.min()))


def parameter_labels(folder: Path, parameters):
    """"name [unit]" of each varied parameter, from report.json where it is there."""
    labels = {p: p for p in parameters}
    try:
        report = json.loads((folder / "report.json").read_text())
    except (OSError, ValueError):
        return labels
    for entry in report.get("parameters", []):
        name, unit = entry.get("name"), entry.get("unit")
        if name in labels and unit and unit not in ("-", "—"):
            labels[name] = f"{name} [{unit}]"
    return labels

HEADLINE = [
    ("heading_IAE", "heading IAE [deg·s]"),
    ("depth_IAE", "depth IAE [m·s]"),
    ("heading_ASSE", "heading ASSE [deg]"),
    ("depth_ASSE", "depth ASSE [m]"),
    ("rudder_TV", "rudder TV [deg/s]"),
    ("elevator_TV", "elevator TV [deg/s]"),
]
METRIC_NAMES = {"heading_IAE", "heading_AVE", "heading_ITAE", "heading_ASSE", "depth_IAE",
                "depth_AVE", "depth_ITAE", "depth_ASSE", "rudder_TV", "rudder_saturated",
                "rudder_hf_share", "elevator_TV", "elevator_saturated", "elevator_hf_share"}


class InputError(Exception):
    pass


def read_runs(path: Path):
    """Columns of the finished runs: {arm: {column: array}}, the parameter names, the arms."""
    if not path.is_file():
        raise InputError(f"{path} is missing: run `auvsim campaign report STORE --out DIR` first")
    with path.open() as f:
        reader = csv.DictReader(f)
        header = reader.fieldnames or []
        for needed in ("sample", "arm", "status"):
            if needed not in header:
                raise InputError(f"{path}: no column '{needed}' (not a campaign runs.csv)")
        parameters = [c for c in header[3:] if c not in METRIC_NAMES]
        metrics = [c for c in header[3:] if c in METRIC_NAMES]
        rows: Dict[str, List[dict]] = {}
        arms: List[str] = []
        for row in reader:
            if row["arm"] not in arms:
                arms.append(row["arm"])
            if row["status"] == "ok":
                rows.setdefault(row["arm"], []).append(row)
    if not rows:
        raise InputError(f"{path}: no finished run to draw")

    def number(text: str) -> float:
        return float(text) if text != "" else math.nan

    data = {arm: {c: np.array([number(r[c]) for r in rs]) for c in ["sample"] + parameters + metrics}
            for arm, rs in rows.items()}
    return data, parameters, [a for a in arms if a in data], metrics


def figure_ecdf(data, arms, metrics):
    shown = [(m, label) for m, label in HEADLINE if m in metrics]
    colors = arm_colors(arms)
    fig, axes = plt.subplots(2, 3, figsize=(13, 7.5), squeeze=False)
    for ax, (metric, label) in zip(axes.flat, shown):
        for arm in arms:
            x = np.sort(data[arm][metric][np.isfinite(data[arm][metric])])
            if x.size:
                ax.step(x, np.arange(1, x.size + 1) / x.size, where="post", label=arm_label(arm),
                        color=colors[arm])
        ax.set_xlabel(label)
        ax.set_ylabel("share of samples ≤ x")
        set_scale(ax, "x", [data[arm][metric] for arm in arms])
        ax.grid(True, lw=0.3)
    for ax in list(axes.flat)[len(shown):]:
        ax.set_visible(False)
    axes[0, 0].legend(fontsize=8)
    fig.suptitle("Empirical CDF per arm (lower is better)")
    fig.tight_layout()
    return fig


def figure_box(data, arms, metrics):
    shown = [(m, label) for m, label in HEADLINE if m in metrics]
    fig, axes = plt.subplots(2, 3, figsize=(13, 7.5), squeeze=False)
    for ax, (metric, label) in zip(axes.flat, shown):
        values = [data[arm][metric][np.isfinite(data[arm][metric])] for arm in arms]
        colors = arm_colors(arms)
        boxes = ax.boxplot(values, whis=(5, 95), showfliers=False, patch_artist=True,
                           labels=[arm_label(a) for a in arms], widths=0.55)
        for patch, arm in zip(boxes["boxes"], arms):
            patch.set_facecolor(colors[arm])
            patch.set_alpha(0.45)
        for median in boxes["medians"]:
            median.set_color("black")
        for k, v in enumerate(values, 1):
            if v.size:
                ax.plot(k, v.max(), "kx", ms=5)
        ax.set_ylabel(label)
        # On a log scale the boxes keep their shape (the minor grid reads the decades).
        set_scale(ax, "y", values)
        ax.grid(True, axis="y", which="both", lw=0.3)
    for ax in list(axes.flat)[len(shown):]:
        ax.set_visible(False)
    fig.suptitle("Per arm: median, quartiles, whiskers at p5/p95, × the worst run")
    fig.tight_layout()
    return fig


def figure_paired(data, arms, metrics):
    reference = arms[-1]
    others = arms[:-1] or arms
    shown = [(m, label) for m, label in HEADLINE[:4] if m in metrics]
    fig, axes = plt.subplots(1, max(1, len(shown)), figsize=(4 * max(1, len(shown)), 3.8),
                             squeeze=False)
    colors = arm_colors(arms)
    for ax, (metric, label) in zip(axes.flat, shown):
        ref = dict(zip(data[reference]["sample"], data[reference][metric]))
        differences = {}
        for arm in others:
            if arm == reference:
                continue
            d = np.array([v - ref[s] for s, v in zip(data[arm]["sample"], data[arm][metric])
                          if s in ref and math.isfinite(v) and math.isfinite(ref[s])])
            if d.size:
                differences[arm] = d
        if differences:
            # One set of bins for every arm, so that their bars compare.
            bins = np.histogram_bin_edges(np.concatenate(list(differences.values())), bins=40)
            for arm, d in differences.items():
                ax.hist(d, bins=bins, alpha=0.55, color=colors[arm],
                        label=f"{arm_label(arm)} − {arm_label(reference)}")
        ax.axvline(0, color="k", lw=0.8)
        ax.set_xlabel(f"paired difference, {label}")
        ax.set_ylabel("samples")
        ax.legend(fontsize=8)
        ax.grid(True, lw=0.3)
    fig.suptitle(f"Paired differences per sample (> 0: {arm_label(reference)} is better)")
    fig.tight_layout()
    return fig


def figure_parameters(data, parameters, arms, metrics, labels=None):
    shown = [m for m in ("heading_IAE", "depth_IAE") if m in metrics]
    params = parameters[:4]
    fig, axes = plt.subplots(len(shown), len(params), figsize=(4 * len(params), 3.4 * len(shown)),
                             squeeze=False)
    for row, metric in enumerate(shown):
        for col, p in enumerate(params):
            ax = axes[row, col]
            colors = arm_colors(arms)
            for arm in arms:
                ax.plot(data[arm][p], data[arm][metric], ".", ms=2.5, alpha=0.6,
                        label=arm_label(arm), color=colors[arm])
            ax.set_xlabel((labels or {}).get(p, p))
            ax.set_ylabel(dict(HEADLINE)[metric])
            ax.grid(True, lw=0.3)
    axes[0, 0].legend(fontsize=8, markerscale=4)
    fig.suptitle("Tracking error against the varied parameters")
    fig.tight_layout()
    return fig


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="auvsim_campaign_plot.py",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("report_dir", metavar="DIR", help="folder of `campaign report --out DIR`")
    parser.add_argument("--out", metavar="FIGDIR", help="where to write (default: DIR/figures)")
    args = parser.parse_args(argv)
    try:
        folder = Path(args.report_dir)
        data, parameters, arms, metrics = read_runs(folder / "runs.csv")
        out = Path(args.out) if args.out else folder / "figures"
        try:
            out.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise InputError(f"cannot create output folder {out}: {e}") from e
    except InputError as e:
        print(f"auvsim_campaign_plot.py: error: {e}", file=sys.stderr)
        return 2
    figures = [("ecdf", lambda: figure_ecdf(data, arms, metrics)),
               ("box", lambda: figure_box(data, arms, metrics)),
               ("paired", lambda: figure_paired(data, arms, metrics))]
    if parameters:
        labels = parameter_labels(folder, parameters)
        figures.append(("parameters",
                        lambda: figure_parameters(data, parameters, arms, metrics, labels)))
    for k, (name, draw) in enumerate(figures, 1):
        fig = draw()
        try:
            _save_atomically(fig, out, name)
        finally:
            plt.close(fig)
        print(f"[{k}/{len(figures)}] {name}: wrote {out / name}.png, .svg", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
