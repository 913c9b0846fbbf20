#!/usr/bin/python3
"""The tables of docs/paths-campaign.md from the report folders scripts/paths_campaign.sh writes.

Usage: /usr/bin/python3 scripts/paths_campaign.py REPORT_DIR:VEHICLE_SPEED_MPS:TITLE [...]

Each REPORT_DIR is an `auvsim campaign report --out` folder (report.json, runs.csv) of a path
campaign whose arms are named LAW-FAMILY (los-bc, …, alos-bismc). Printed, per campaign:
  - the arms ranked by mean cross-track RMS, with the 95 % interval, the largest error and the
    completion time;
  - what each law buys over plain LOS, family by family: the paired difference of the
    cross-track RMS (mean, 95 % interval, share of samples it wins, Wilcoxon p);
  - where each law breaks down: the mean cross-track RMS by current speed (as a share of the
    vehicle's speed) and by the current's direction relative to the survey lines, which run
    north and south (|sin ψ_c|: along within 22.5°, across within 22.5°, oblique between).
"""
import csv
import json
import math
import sys
from pathlib import Path

LAWS = ("los", "ilos", "alos", "alos3d")
LAW_NAMES = {"los": "LOS", "ilos": "ILOS", "alos": "ALOS", "alos3d": "3-D ALOS"}
FAMILIES = ("bc", "smc", "bismc")
METRIC = "path_cross_track_RMS"


def fmt(x, digits=3):
    return "—" if x is None or (isinstance(x, float) and not math.isfinite(x)) else f"{x:.{digits}f}"


def summary(report, arm, metric):
    for s in report["summaries"]:
        if s["arm"] == arm and s["metric"] == metric:
            return s
    return None


def comparison(report, a, b, metric):
    for c in report["comparisons"]:
        if c["metric"] != metric:
            continue
        if (c["arm_a"], c["arm_b"]) == (a, b):
            return c["mean_difference"], c["difference_ci95"], c["win_rate_a"], c["wilcoxon_p"]
        if (c["arm_a"], c["arm_b"]) == (b, a):
            low, high = c["difference_ci95"]
            return -c["mean_difference"], [-high, -low], 1 - c["win_rate_a"], c["wilcoxon_p"]
    return None


def read_runs(folder):
    with open(folder / "runs.csv", newline="") as f:
        return [row for row in csv.DictReader(f) if row["status"] == "ok"]


def campaign_section(folder, speed_mps, title):
    report = json.loads((folder / "report.json").read_text())
    arms = report["arms"]
    print(f"## {title}\n")
    print(f"Campaign `{report['campaign']}`: {report['samples']} samples × {len(arms)} arms, "
          f"report in `{folder}/report.md` (every metric, the sensitivities).\n")
    print("### Which pair holds the line best\n")
    print("| rank | arm | cross-track RMS [m] mean [95 % CI] | median | p95 | largest error [m], "
          "mean | completion [s], mean | rudder TV [deg/s], mean | finished |")
    print("|---|---|---|---|---|---|---|---|---|")
    ranked = sorted(arms, key=lambda a: summary(report, a, METRIC)["mean"])
    for i, arm in enumerate(ranked, 1):
        s = summary(report, arm, METRIC)
        largest = summary(report, arm, "path_cross_track_max")
        done = summary(report, arm, "path_completion_time")
        rudder = summary(report, arm, "rudder_TV")
        low, high = s["mean_ci95"]
        print(f"| {i} | {arm} | {fmt(s['mean'])} [{fmt(low)}, {fmt(high)}] | {fmt(s['median'])} | "
              f"{fmt(s['p95'])} | {fmt(largest['mean'] if largest else None)} | "
              f"{fmt(done['mean'] if done else None, 1)} | "
              f"{fmt(rudder['mean'] if rudder else None, 2)} | {done['count'] if done else 0}"
              f"/{report['samples']} |")
    # The verdict, from the numbers above.
    best = ranked[0]
    calm_limit = 10 * min(summary(report, a, "rudder_TV")["mean"] for a in arms)
    calm = [a for a in ranked if summary(report, a, "rudder_TV")["mean"] <= calm_limit]
    print(f"\n**Verdict.** Lowest mean cross-track RMS: **{best}** "
          f"({fmt(summary(report, best, METRIC)['mean'])} m).", end="")
    if calm and calm[0] != best:
        print(f" It moves its rudder {summary(report, best, 'rudder_TV')['mean'] / summary(report, calm[0], 'rudder_TV')['mean']:.0f} times "
              f"as much as the best pair whose rudder stays within ten times the calmest arm's "
              f"activity, **{calm[0]}** ({fmt(summary(report, calm[0], METRIC)['mean'])} m): "
              f"its sliding-mode rudder chatters.", end="")
    better = []
    for family in FAMILIES:
        c = comparison(report, f"alos-{family}", f"ilos-{family}", METRIC)
        if c is not None:
            better.append(f"{family.upper()} {c[0]:+.3f} m ({100 * c[2]:.0f} % of samples, "
                          f"p = {c[3]:.2g})")
    print(" ALOS against ILOS, same heading family, paired: " + "; ".join(better) + ".")
    print("\n### What the integral and the crab-angle estimate buy over LOS\n")
    print("Paired over the samples (the same current for both arms): the difference of the "
          "cross-track RMS, law − LOS with the same heading family (negative: the law is "
          "better), its 95 % interval, the share of samples on which the law is better, and "
          "the Wilcoxon p.\n")
    print("| heading family | law | mean difference [m] [95 % CI] | law better on | p |")
    print("|---|---|---|---|---|")
    for family in FAMILIES:
        for law in ("ilos", "alos", "alos3d"):
            c = comparison(report, f"{law}-{family}", f"los-{family}", METRIC)
            if c is None:
                continue
            mean, (low, high), wins, p = c
            print(f"| {family.upper()} | {LAW_NAMES[law]} | {mean:+.3f} [{low:+.3f}, {high:+.3f}] | "
                  f"{100 * wins:.0f} % | {p:.2g} |")
    runs = read_runs(folder)
    print("\n### Where each breaks down\n")
    bins = [(0.0, 0.1), (0.1, 0.2), (0.2, 0.3), (0.3, 0.4)]
    print(f"Mean cross-track RMS [m] by the current's speed, as a share of the vehicle's "
          f"{speed_mps} m/s:\n")
    print("| arm | " + " | ".join(f"{int(100 * a)}–{int(100 * b)} %" for a, b in bins) + " |")
    print("|---|" + "---|" * len(bins))
    for arm in ranked:
        cells = []
        for a, b in bins:
            values = [float(r[METRIC]) for r in runs if r["arm"] == arm
                      and a <= float(r["current.speed_mps"]) / speed_mps < b]
            cells.append(fmt(sum(values) / len(values)) if values else "—")
        print(f"| {arm} | " + " | ".join(cells) + " |")
    sectors = [("along the lines", 0.0, math.sin(math.radians(22.5))),
               ("oblique", math.sin(math.radians(22.5)), math.sin(math.radians(67.5))),
               ("across the lines", math.sin(math.radians(67.5)), 1.01)]
    print("\nMean cross-track RMS [m] by the current's direction relative to the survey lines "
          "(north–south), current speeds above 20 % of the vehicle's only:\n")
    print("| arm | " + " | ".join(name for name, _, _ in sectors) + " |")
    print("|---|" + "---|" * len(sectors))
    for arm in ranked:
        cells = []
        for _, lo, hi in sectors:
            values = [float(r[METRIC]) for r in runs if r["arm"] == arm
                      and float(r["current.speed_mps"]) / speed_mps >= 0.2
                      and lo <= abs(math.sin(math.radians(float(r["current.heading_deg"])))) < hi]
            cells.append(fmt(sum(values) / len(values)) if values else "—")
        print(f"| {arm} | " + " | ".join(cells) + " |")
    print()


def main(args):
    for spec in args:
        folder, speed, title = spec.split(":", 2)
        campaign_section(Path(folder), float(speed), title)


if __name__ == "__main__":
    main(sys.argv[1:])
