#!/usr/bin/env python3
"""Run a small campaign (the paper's Case 4 over 20 seeds of the random current, three
controllers) and plot the empirical CDF of each controller's heading IAE.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/small_campaign.py --out DIR
"""
import argparse
import pathlib
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import auvsim  # noqa: E402

DATA = pathlib.Path(__file__).resolve().parents[2] / "data"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=".", help="folder for campaign_ecdf.png")
    parser.add_argument("--samples", type=int, default=20)
    parser.add_argument("--threads", type=int, default=0, help="0: every core")
    args = parser.parse_args()

    campaign = auvsim.load_campaign(DATA / "campaigns" / "case4-seeds.toml")
    campaign.samples = args.samples
    with tempfile.TemporaryDirectory() as folder:
        store = pathlib.Path(folder) / "case4.sqlite"
        counts = auvsim.run_campaign(campaign, store, threads=args.threads)
        print(f"{counts['ran']} runs into {store.name}")
        table = auvsim.read_store(store)

    fig, ax = plt.subplots(figsize=(7, 4))
    print("arm     heading IAE [deg·s]: median   p95")
    for arm in campaign.arms:
        values = np.sort(table["heading_IAE"][table["arm"] == arm])
        ax.step(values, np.arange(1, len(values) + 1) / len(values), where="post", label=arm)
        print(f"{arm:6}   {np.median(values):27.3f}   {np.percentile(values, 95):.3f}")
    ax.set_xlabel("heading IAE [deg·s]")
    ax.set_ylabel("fraction of samples ≤")
    ax.set_title(f"Case 4 over {args.samples} current seeds")
    ax.legend()
    out = pathlib.Path(args.out) / "campaign_ecdf.png"
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
