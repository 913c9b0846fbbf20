#!/usr/bin/python3
"""The REMUS-100 gain study: from the paper's gains to the gains of data/scenarios/remus100/.

Each controller family keeps its law and the paper's gain ratios; one factor per axis scales the
gain(s) that set how fast the outermost error is asked to decay (OUTER_GAINS below). The factor
runs over FACTORS on the paper's Case 1 (no current) with REMUS-100 as the plant; depth first
(heading at the paper's gains), then heading (depth at its chosen factor). A factor is
admissible when the axis settles with it and with the next larger one (about sqrt(2) more: a gain
margin of 3 dB against the fin-limited limit cycle that larger gains fall into); of the
admissible factors the one with the smallest Case 1 IAE of that axis is chosen. Cases 2-4 (the
currents) are held out: they only evaluate the choice.

Settled (Case 1): depth -- over the last 20 s the pitch moves by less than 1 deg peak to peak and
the depth error stays below 0.5 m; heading -- over 110-120 s (20 s after the last heading step)
the heading error stays below 0.5 deg.

Writes the markdown to standard output; checks that the shipped files data/scenarios/remus100/
caseN.toml hold the chosen gains (exit 1, printing the TOML they should hold, when not).

Usage: /usr/bin/python3 scripts/remus100_gains.py AUVSIM_BINARY WORK_DIR > docs/remus100-gains.md
"""
import csv
import json
import subprocess
import sys
import tomllib
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
VEHICLE = "data/vehicles/remus100.toml"
FAMILIES = ["bc", "smc", "bismc"]
# 4 down to 1/32 in steps of about sqrt(2) (two significant digits).
FACTORS = [4, 2.8, 2, 1.4, 1, 0.71, 0.5, 0.35, 0.25, 0.18, 0.125, 0.088, 0.0625, 0.044, 0.031]
# The paper's values (Tables 2 and 3) of the gains each factor scales.
OUTER_GAINS = {
    ("heading", "bc"): {"k1": 2.0},
    ("heading", "smc"): {"c1": 1.0},
    ("heading", "bismc"): {"k1": 2.0},
    ("depth", "bc"): {"k1": 1.5},
    ("depth", "smc"): {"c1": 2.0},
    # The outer ISMC loop's rate is about E1/M1 + P1 + c1: all three scale together.
    ("depth", "bismc"): {"outer_c1": 1.0, "outer_E": 10.0, "outer_P": 3.0},
}
PITCH_PEAK_TO_PEAK_DEG = 1.0
DEPTH_ERROR_M = 0.5
HEADING_ERROR_DEG = 0.5


def gains_for(axis, family, factor):
    return {key: value * factor for key, value in OUTER_GAINS[(axis, family)].items()}


def sets_for(family, factors):
    sets = [f"heading.controller={family}", f"depth.controller={family}"]
    for axis, factor in factors.items():
        for key, value in gains_for(axis, family, factor).items():
            sets.append(f"{axis}.gains.{family}.{key}={value!r}")
    return sets


def run(work, case, family, factors, scenario=None):
    """One run; returns its metrics and settling measures."""
    name = f"case{case}-{family}-" + "-".join(f"{a}{f:g}" for a, f in factors.items())
    out = Path(work) / name
    if scenario is None:
        args = [f"data/scenarios/case{case}.toml", "--vehicle", VEHICLE]
        args += [f"--set={s}" for s in sets_for(family, factors)]
    else:
        args = [scenario, f"--set=heading.controller={family}", f"--set=depth.controller={family}"]
    proc = subprocess.run([BINARY, "run", *args, "--out", str(out)], cwd=ROOT,
                          capture_output=True, text=True)
    if proc.returncode != 0:
        return {"error": proc.stderr.strip().splitlines()[-1]}
    metrics = json.loads((out / "summary.json").read_text())["metrics"]
    pitch, depth_error, heading_error = [], [], []
    with (out / "trace.csv").open() as f:
        for row in csv.DictReader(f):
            t = float(row["time_s"])
            if t >= 180:
                pitch.append(float(row["theta_deg"]))
                depth_error.append(abs(float(row["z_m"]) - float(row["z_ref_m"])))
            if 110 <= t <= 120:
                heading_error.append(abs(float(row["psi_deg"]) - float(row["psi_ref_deg"])))
    (out / "trace.csv").unlink()
    return {
        "heading_IAE": metrics["heading"]["IAE"], "heading_ASSE": metrics["heading"]["ASSE"],
        "depth_IAE": metrics["depth"]["IAE"], "depth_ASSE": metrics["depth"]["ASSE"],
        "rudder_saturated": metrics["fins"]["rudder"]["saturated_fraction"],
        "elevator_saturated": metrics["fins"]["elevator"]["saturated_fraction"],
        "pitch_pp_deg": max(pitch) - min(pitch), "depth_error_m": max(depth_error),
        "heading_error_deg": max(heading_error),
    }


def settled(axis, r):
    if "error" in r:
        return False
    if axis == "depth":
        return r["pitch_pp_deg"] < PITCH_PEAK_TO_PEAK_DEG and r["depth_error_m"] < DEPTH_ERROR_M
    return r["heading_error_deg"] < HEADING_ERROR_DEG


def parallel(jobs):
    with ThreadPoolExecutor(2) as pool:
        return list(pool.map(lambda job: run(*job), jobs))


def fmt_factor(f):
    return f"{f:.4g}"


def study(work):
    chosen = {family: {} for family in FAMILIES}
    grids = {}
    for axis in ["depth", "heading"]:
        jobs = []
        for family in FAMILIES:
            for factor in FACTORS:
                factors = dict(chosen[family])
                factors[axis] = factor
                jobs.append((work, 1, family, factors))
        results = parallel(jobs)
        for family in FAMILIES:
            rows = results[:len(FACTORS)]
            results = results[len(FACTORS):]
            ok = [settled(axis, r) for r in rows]
            admissible = [i for i in range(1, len(FACTORS)) if ok[i] and ok[i - 1]]
            if not admissible:
                sys.exit(f"remus100_gains: no admissible factor for {family} {axis}")
            best = min(admissible, key=lambda i: rows[i][f"{axis}_IAE"])
            chosen[family][axis] = FACTORS[best]
            grids[(axis, family)] = (rows, ok, admissible, best)
    return chosen, grids


def shipped_gains(case):
    data = tomllib.loads((ROOT / f"data/scenarios/remus100/case{case}.toml").read_text())
    return {(axis, family): data[axis].get("gains", {}).get(family, {})
            for axis in ["heading", "depth"] for family in FAMILIES}


def check_shipped(chosen):
    expected = {(axis, family): gains_for(axis, family, chosen[family][axis])
                for axis in ["heading", "depth"] for family in FAMILIES}
    wrong = []
    for case in [1, 2, 3, 4]:
        have = shipped_gains(case)
        for key, gains in expected.items():
            for gain, value in gains.items():
                if gain not in have[key] or abs(have[key][gain] - value) > 1e-9 * abs(value):
                    wrong.append(f"case{case}.toml {key[0]}.gains.{key[1]}.{gain}")
    if wrong:
        lines = []
        for (axis, family), gains in expected.items():
            lines.append(f"[{axis}.gains.{family}]")
            lines += [f"{gain} = {value:.6g}" for gain, value in gains.items()]
        sys.exit("remus100_gains: the shipped REMUS-100 scenarios do not hold the chosen gains ("
                 + ", ".join(wrong) + "); they should hold:\n" + "\n".join(lines))


def main():
    global BINARY
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    BINARY = str(Path(sys.argv[1]).resolve())
    work = Path(sys.argv[2]).resolve()
    work.mkdir(parents=True, exist_ok=True)
    chosen, grids = study(work)
    check_shipped(chosen)

    print("# REMUS-100 gains (generated)")
    print()
    print("Generated by `scripts/remus100.sh` (`scripts/remus100_gains.py`); do not edit by hand. "
          "The method and what the numbers mean: [remus100.md](remus100.md#gains-for-remus-100).")
    print()
    print("Each family keeps its law and the paper's gain ratios; one factor per axis scales the "
          "gains that set the outermost error's decay rate (heading: BC k1, SMC c1, BISMC k1; "
          "depth: BC k1, SMC c1, BISMC outer_c1, outer_E and outer_P together). Case 1 (no "
          "current) on REMUS-100, both axes the same family; depth searched first with the "
          "paper's heading gains, then heading with the chosen depth gains. *Settled*: depth — "
          f"pitch within {PITCH_PEAK_TO_PEAK_DEG:g}° peak to peak and depth error below "
          f"{DEPTH_ERROR_M:g} m over the last 20 s; heading — error below {HEADING_ERROR_DEG:g}° "
          "over 110–120 s. *Admissible*: settled with the factor and with the next larger one (√2 "
          "more gain: a 3 dB margin). Chosen: the admissible factor of least IAE (**bold**).")
    for axis in ["depth", "heading"]:
        print()
        print(f"## {axis.capitalize()} factor (Case 1)")
        print()
        print(f"| family | factor | gains | {axis} IAE | settled | admissible | pitch p-p, last "
              "20 s [°] | depth error, last 20 s [m] | heading error 110–120 s [°] | "
              "elevator saturated |")
        print("|---|---|---|---|---|---|---|---|---|---|")
        for family in FAMILIES:
            rows, ok, admissible, best = grids[(axis, family)]
            for i, (factor, r) in enumerate(zip(FACTORS, rows)):
                gains = ", ".join(f"{k} {v:g}" for k, v in gains_for(axis, family, factor).items())
                mark = "**" if i == best else ""
                if "error" in r:
                    print(f"| {family.upper()} | {fmt_factor(factor)} | {gains} | stopped: "
                          f"{r['error']} | no | no | | | | |")
                    continue
                print(f"| {family.upper()} | {mark}{fmt_factor(factor)}{mark} | {gains} | "
                      f"{mark}{r[f'{axis}_IAE']:.2f}{mark} | {'yes' if ok[i] else 'no'} | "
                      f"{'yes' if i in admissible else 'no'} | {r['pitch_pp_deg']:.2f} | "
                      f"{r['depth_error_m']:.3f} | {r['heading_error_deg']:.3f} | "
                      f"{r['elevator_saturated']:.3f} |")

    print()
    print("## Chosen gains")
    print()
    print("Held by `data/scenarios/remus100/case1.toml` … `case4.toml` (this script checks).")
    print()
    print("| family | heading factor | heading gains | depth factor | depth gains |")
    print("|---|---|---|---|---|")
    for family in FAMILIES:
        f = chosen[family]
        print(f"| {family.upper()} | {fmt_factor(f['heading'])} | " +
              ", ".join(f"{k} {v:g}" for k, v in gains_for("heading", family, f["heading"]).items())
              + f" | {fmt_factor(f['depth'])} | " +
              ", ".join(f"{k} {v:g}" for k, v in gains_for("depth", family, f["depth"]).items())
              + " |")

    # The four cases, paper gains against REMUS gains; Cases 2-4 were not used to choose.
    jobs, labels = [], []
    for case in [1, 2, 3, 4]:
        for family in FAMILIES:
            jobs.append((work, case, family, {"heading": 1, "depth": 1}))
            labels.append((case, family, "paper"))
            jobs.append((work, case, family, {}, f"data/scenarios/remus100/case{case}.toml"))
            labels.append((case, family, "REMUS"))
    results = parallel(jobs)
    print()
    print("## The four cases with the paper's and the REMUS-100 gains")
    print()
    print("Paper gains: `auvsim run data/scenarios/caseN.toml --vehicle data/vehicles/remus100.toml "
          "--set heading.controller=F --set depth.controller=F`; REMUS gains: `auvsim run "
          "data/scenarios/remus100/caseN.toml --set heading.controller=F --set "
          "depth.controller=F`. Cases 2–4 were not used to choose the gains. Settling measures "
          "as above (in Cases 2–4 the current moves the pitch too).")
    print()
    print("| case | family | gains | heading IAE [°·s] | heading ASSE [°] | depth IAE [m·s] | "
          "depth ASSE [m] | pitch p-p, last 20 s [°] | elevator saturated | rudder saturated |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for (case, family, gains), r in zip(labels, results):
        if "error" in r:
            print(f"| {case} | {family.upper()} | {gains} | stopped: {r['error']} | | | | | | |")
            continue
        print(f"| {case} | {family.upper()} | {gains} | {r['heading_IAE']:.2f} | "
              f"{r['heading_ASSE']:.4f} | {r['depth_IAE']:.2f} | {r['depth_ASSE']:.3f} | "
              f"{r['pitch_pp_deg']:.2f} | {r['elevator_saturated']:.3f} | "
              f"{r['rudder_saturated']:.3f} |")


BINARY = ""
if __name__ == "__main__":
    main()
