#!/usr/bin/env python3
"""Compare the paper's three controllers (BC, SMC, BISMC) on Case 2 and plot their heading and
depth against the references.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/compare_controllers.py --out DIR
"""
import argparse
import math
import pathlib

import matplotlib

matplotlib.use("Agg")  # files, no window
import matplotlib.pyplot as plt  # noqa: E402

import auvsim  # noqa: E402

DATA = pathlib.Path(__file__).resolve().parents[2] / "data"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=".", help="folder for compare_controllers.png")
    parser.add_argument("--case", type=int, default=2, choices=[1, 2, 3, 4])
    args = parser.parse_args()

    results = {}
    for family in ("bc", "smc", "bismc"):
        scenario = auvsim.load_scenario(DATA / "scenarios" / f"case{args.case}.toml")
        scenario.update({"heading.controller": family, "depth.controller": family})
        results[family] = auvsim.simulate(scenario)

    print(f"Case {args.case}   heading IAE [deg·s]   depth IAE [m·s]   rudder TV [deg/s]")
    for family, r in results.items():
        print(f"{family:>6}   {r.metrics['heading']['IAE']:19.3f}   "
              f"{r.metrics['depth']['IAE']:15.3f}   "
              f"{r.metrics['fins']['rudder']['total_variation_degps']:17.3f}")

    fig, (heading, depth) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    trace = next(iter(results.values())).trace
    heading.plot(trace["time_s"], [math.degrees(v) for v in trace["psi_ref_rad"]], "k--",
                 label="reference")
    depth.plot(trace["time_s"], trace["z_ref_m"], "k--", label="reference")
    for family, r in results.items():
        heading.plot(r.trace["time_s"], r.trace["psi_rad"] * 180 / math.pi, label=family)
        depth.plot(r.trace["time_s"], r.trace["z_m"], label=family)
    heading.set_ylabel("heading ψ [deg]")
    depth.set_ylabel("depth z [m, down]")
    depth.invert_yaxis()
    depth.set_xlabel("time [s]")
    heading.legend()
    heading.set_title(f"Case {args.case}")
    out = pathlib.Path(args.out) / "compare_controllers.png"
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
