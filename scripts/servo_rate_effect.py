#!/usr/bin/python3
"""The effect of a servo rate limit on each family (docs/reproduction.md, "A rate-limited
servo"): heading and depth IAE and each fin's total variation, paper-literal against the
`servo-rate-40degps` side experiment, per case, as a markdown table.

Usage (after scripts/reproduce.sh and scripts/experiments.sh):
    /usr/bin/python3 scripts/servo_rate_effect.py results/metrics.json \\
        results/experiments/profiles/servo-rate-40degps/metrics.json
"""
import json
import sys

ROWS = [("heading IAE [deg·s]", ("heading", "IAE")), ("depth IAE [m·s]", ("depth", "IAE")),
        ("rudder TV [deg/s]", ("fins", "rudder", "total_variation_degps")),
        ("elevator TV [deg/s]", ("fins", "elevator", "total_variation_degps"))]
FAMILIES = ["BC", "SMC", "BISMC"]


def value(metrics, path):
    for key in path:
        metrics = metrics[key]
    return metrics


def main() -> None:
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    base, limited = (json.load(open(p))["cases"] for p in sys.argv[1:])
    print("| case | metric | " + " | ".join(f"{f}: free → 40°/s" for f in FAMILIES) + " |")
    print("|---|---|" + "---|" * len(FAMILIES))
    for case in sorted(base):
        for label, path in ROWS:
            cells = []
            for family in FAMILIES:
                a = value(base[case][family]["ours"], path)
                b = value(limited[case][family]["ours"], path)
                change = f"{100 * (b - a) / a:+.0f} %" if a else "—"
                cells.append(f"{a:.4g} → {b:.4g} ({change})")
            print(f"| {case[-1]} | {label} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
