#!/usr/bin/python3
"""The claims table of docs/robustness.md, from `auvsim campaign report --out` folders.

For each of the paper's claims about BISMC that a campaign can test, and each campaign, says
whether it holds over the campaign's samples (paired.csv, summary.csv): BISMC has the lowest
mean of the metric, and against each other arm it wins on most samples, with a Wilcoxon p below
0.01, and an effect of the same sign: a rank-biserial r > 0 (BISMC better) and a mean paired
difference below 0. Each comparison shows its effect size beside p, r labelled negligible
(|r| < 0.1), small (< 0.3), medium (< 0.5) or large, and the mean difference relative to the
other arm's mean, so that a significant but negligible difference reads as such.

Usage: /usr/bin/python3 scripts/robustness_claims.py DIR [DIR ...]   (prints markdown)
"""
import csv
import sys
from pathlib import Path

# (claim, metric, whether BISMC should be lowest): all metrics are errors or efforts.
CLAIMS = [
    ("BISMC converges fastest in heading (lowest heading IAE)", "heading_IAE"),
    ("BISMC converges fastest in depth (lowest depth IAE)", "depth_IAE"),
    ("BISMC removes the steady heading error (lowest heading ASSE)", "heading_ASSE"),
    ("BISMC removes the steady depth error (lowest depth ASSE)", "depth_ASSE"),
    ("BISMC's rudder does not chatter (lowest rudder TV)", "rudder_TV"),
    ("BISMC's elevator does not chatter (lowest elevator TV)", "elevator_TV"),
    ("BISMC saturates the elevator least", "elevator_saturated"),
]


def read(path: Path):
    if not path.is_file():
        sys.exit(f"robustness_claims: {path} is missing; run `auvsim campaign report STORE --out DIR`")
    with path.open() as f:
        return list(csv.DictReader(f))


def effect_label(r: float) -> str:
    size = abs(r)
    if size < 0.1:
        return "negligible"
    if size < 0.3:
        return "small"
    if size < 0.5:
        return "medium"
    return "large"


def number(text: str) -> float:
    return float(text) if text != "" else float("nan")


def verdict(folder: Path, metric: str) -> str:
    summary = {row["arm"]: number(row["mean"]) for row in read(folder / "summary.csv")
               if row["metric"] == metric and int(row["count"]) > 0}
    if "bismc" not in summary:
        return "not tested"
    lowest = min(summary, key=summary.get)
    comparisons = []  # (other, win rate, p, r, mean difference), all from BISMC's side
    for row in read(folder / "paired.csv"):
        if row["metric"] != metric or "bismc" not in (row["arm_a"], row["arm_b"]):
            continue
        if int(row["pairs"]) == 0:
            continue
        rate, p = number(row["win_rate_a"]), number(row["wilcoxon_p"])
        r, difference = number(row["rank_biserial"]), number(row["mean_difference"])
        other = row["arm_b"] if row["arm_a"] == "bismc" else row["arm_a"]
        if row["arm_b"] == "bismc":  # the row is other − bismc: turn it round
            rate, r, difference = 1 - rate, -r, -difference
        comparisons.append((other, rate, p, r, difference))
    if not comparisons:
        return "not tested (no sample where BISMC and another arm both finished)"

    def shown(c):
        other, rate, p, r, difference = c
        relative = difference / summary[other] if summary.get(other) else float("nan")
        return (f"beats {other} on {100 * rate:.0f} %, p = {p:.2g}, "
                f"r = {r:+.2f} ({effect_label(r)}), Δmean = {100 * relative:+.1f} %")

    def agrees(c):
        _, rate, p, r, difference = c
        return rate > 0.5 and p < 0.01 and r > 0 and difference < 0

    detail = "; ".join(shown(c) for c in comparisons)
    if lowest == "bismc" and all(agrees(c) for c in comparisons):
        negligible = [c[0] for c in comparisons if abs(c[3]) < 0.1]
        note = f" — negligible against {', '.join(negligible)}" if negligible else ""
        return f"holds{note} ({detail})"
    if lowest == "bismc":
        return (f"fails: lowest mean, but not a significant win of the same sign against every "
                f"arm ({detail})")
    return f"fails: {lowest} is lowest ({detail})"


def main() -> None:
    folders = [Path(a) for a in sys.argv[1:]]
    if not folders:
        sys.exit(__doc__)
    print("| claim | " + " | ".join(f.name for f in folders) + " |")
    print("|---|" + "---|" * len(folders))
    for claim, metric in CLAIMS:
        print(f"| {claim} | " + " | ".join(verdict(f, metric) for f in folders) + " |")


if __name__ == "__main__":
    main()
