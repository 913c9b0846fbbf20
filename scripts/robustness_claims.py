#!/usr/bin/python3
"""The claims table of docs/robustness.md, from `auvsim campaign report --out` folders.

For each of the paper's claims about BISMC that a campaign can test, and each campaign, says
whether it holds over the campaign's samples: BISMC has the lowest mean of the metric and beats
each other arm on most samples with a Wilcoxon p below 0.01 (paired.csv, summary.csv).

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


def verdict(folder: Path, metric: str) -> str:
    summary = {row["arm"]: float(row["mean"]) for row in read(folder / "summary.csv")
               if row["metric"] == metric and int(row["count"]) > 0}
    if "bismc" not in summary:
        return "not tested"
    lowest = min(summary, key=summary.get)
    wins = []
    for row in read(folder / "paired.csv"):
        if row["metric"] != metric or "bismc" not in (row["arm_a"], row["arm_b"]):
            continue
        rate = float(row["win_rate_a"])
        other = row["arm_b"] if row["arm_a"] == "bismc" else row["arm_a"]
        if row["arm_b"] == "bismc":
            rate = 1 - rate
        wins.append((other, rate, float(row["wilcoxon_p"])))
    detail = ", ".join(f"beats {o} on {100 * r:.0f} %" for o, r, _ in wins)
    holds = lowest == "bismc" and all(r > 0.5 and p < 0.01 for _, r, p in wins)
    if holds:
        return f"holds ({detail})"
    if lowest == "bismc":
        return f"fails: lowest mean, but BISMC {detail} (p ≥ 0.01 or ≤ 50 % somewhere)"
    return f"fails: {lowest} is lowest (BISMC {detail})"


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
