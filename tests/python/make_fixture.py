#!/usr/bin/python3
"""Writes a small synthetic `auvsim reproduce` results folder for the figure tool's tests.

Layout and columns follow docs/output-format.md exactly:
    DIR/runs/case{1,2,3,4}/{bc,smc,bismc}/trace.csv + summary.json
    DIR/metrics.json
    DIR/turn/turn_{10,20,30}deg.csv + turn_summary.json

The signals come from a crude closed-loop toy (heading and pitch as damped second-order
systems driven by saturated fins, the current as in the paper's cases) so that the figures
look like the real thing; the numbers mean nothing physically.

Usage: /usr/bin/python3 tests/python/make_fixture.py DIR [--duration S] [--dt S]
"""

from __future__ import annotations

import argparse
import csv
import json
import math
from pathlib import Path

import numpy as np

TRACE_COLUMNS = (
    "time_s", "x_m", "y_m", "z_m", "theta_deg", "psi_deg",
    "u_mps", "v_mps", "w_mps", "q_degps", "r_degps",
    "u_r_mps", "v_r_mps", "w_r_mps",
    "psi_ref_deg", "z_ref_m", "theta_ref_deg",
    "rudder_cmd_deg", "rudder_deg", "elevator_cmd_deg", "elevator_deg",
    "thrust_N",
    "current_north_mps", "current_east_mps", "current_down_mps", "current_speed_mps",
)
CONTROLLERS = ("bc", "smc", "bismc")
TURN_ANGLES = (10, 20, 30)
LENGTH_M = 1.2
FIN_MAX_DEG = 30.0
SPEED = 2.5


def heading_ref(t):
    return 0.0 if t < 30 else 20.0 if t < 60 else 40.0 if t < 90 else 10.0


def depth_ref(t):
    return 0.0 if t < 50 else -10.0 if t < 100 else -30.0 if t < 150 else -20.0


def current(case, t, rng_speed):
    """(north, east, down, speed) in m/s; switched on at 30 s as in the paper's reading."""
    if case == 1 or t < 30:
        return 0.0, 0.0, 0.0, 0.0
    if case == 2:
        psi_c = theta_c = math.radians(45)
        speed = 0.3
    else:
        psi_c = theta_c = math.radians(10 * math.sin(0.2 * t) + 45)
        speed = 0.3 if case == 3 else rng_speed(t)
    return (speed * math.cos(theta_c) * math.cos(psi_c), speed * math.cos(theta_c) * math.sin(psi_c),
            speed * math.sin(theta_c), speed)


def _sat(v, lim):
    return max(-lim, min(lim, v))


def simulate(case, controller, duration, dt, seed=7):
    """Returns a list of rows (dicts keyed by TRACE_COLUMNS), logged every dt."""
    rng = np.random.default_rng(seed + case)  # same current for all three controllers
    n_knots = int(duration) + 2
    knots = np.clip(0.3 + 0.08 * rng.standard_normal(n_knots), 0.0, None)

    def rng_speed(t):  # Gaussian samples once a second, linearly interpolated
        return float(np.interp(t, np.arange(n_knots), knots))

    sub = 10
    h = dt / sub
    x = y = z = 0.0
    psi = r = theta = q = 0.0
    rud = elev = 0.0
    int_psi = int_z = 0.0
    chatter = controller == "smc"
    k_fast = {"bc": 0.8, "smc": 0.9, "bismc": 1.0}[controller]
    rows = []
    steps = int(round(duration / dt))
    for k in range(steps + 1):
        t = k * dt
        cn, ce, cd, cs = current(case, t, rng_speed)
        psi_d, z_d = heading_ref(t), depth_ref(t)
        # Heading autopilot (degrees). The current gives a yaw disturbance only BISMC's
        # integral removes.
        e_psi = psi - psi_d
        cmd_r = -k_fast * 1.2 * e_psi - 1.5 * r
        if controller == "bismc":
            cmd_r -= 0.15 * int_psi
        if chatter:
            cmd_r += -2.0 * math.copysign(1.0, e_psi + 0.5 * r) if abs(e_psi) > 0.05 else 0.0
        cmd_r = _sat(cmd_r, FIN_MAX_DEG)
        # Depth double loop: z error -> pitch reference -> elevator.
        e_z = z - z_d
        theta_d = _sat(3.0 * k_fast * e_z + (0.1 * int_z if controller == "bismc" else 0.0), 30.0)
        e_th = theta - theta_d
        cmd_e = -1.0 * e_th - 0.8 * q
        if chatter:
            cmd_e += -1.5 * math.copysign(1.0, e_th + 0.3 * q) if abs(e_th) > 0.05 else 0.0
        if controller != "bismc":
            cmd_e *= 1.6  # BC and SMC push the horizontal fin into saturation
        cmd_e = _sat(cmd_e, FIN_MAX_DEG)
        u_r = SPEED
        rows.append({
            "time_s": t, "x_m": x, "y_m": y, "z_m": z, "theta_deg": theta,
            "psi_deg": ((psi + 180.0) % 360.0) - 180.0 if psi != 180.0 else 180.0,
            "u_mps": u_r + cn * math.cos(math.radians(psi)) + ce * math.sin(math.radians(psi)),
            "v_mps": -cn * math.sin(math.radians(psi)) + ce * math.cos(math.radians(psi)),
            "w_mps": cd, "q_degps": q, "r_degps": r,
            "u_r_mps": u_r, "v_r_mps": 0.0, "w_r_mps": 0.0,
            "psi_ref_deg": psi_d, "z_ref_m": z_d,
            "theta_ref_deg": "" if controller == "bc" else theta_d,
            "rudder_cmd_deg": cmd_r, "rudder_deg": rud,
            "elevator_cmd_deg": cmd_e, "elevator_deg": elev,
            "thrust_N": 8.9,
            "current_north_mps": cn, "current_east_mps": ce, "current_down_mps": cd,
            "current_speed_mps": cs,
        })
        yaw_dist = 0.0 if case == 1 or t < 30 else -1.5 * (1.0 + 0.3 * math.sin(0.2 * t))
        pitch_dist = 0.0 if case == 1 or t < 30 else 0.6
        for _ in range(sub):
            rud += (cmd_r - rud) / 0.1 * h
            elev += (cmd_e - elev) / 0.1 * h
            r += (0.9 * rud - 0.9 * r + yaw_dist) * h
            psi += r * h
            q += (0.7 * elev - 1.2 * q - 0.3 * theta + pitch_dist) * h
            theta += q * h
            cps, sps = math.cos(math.radians(psi)), math.sin(math.radians(psi))
            cth, sth = math.cos(math.radians(theta)), math.sin(math.radians(theta))
            x += (u_r * cps * cth + cn) * h
            y += (u_r * sps * cth + ce) * h
            z += (-u_r * sth + cd) * h
            int_psi += (psi - psi_d) * h
            int_z += (z - z_d) * h
    return rows


def turn(angle, duration, dt):
    rate_degps = 4.0 * angle  # toy steady turn rate
    radius = SPEED / math.radians(rate_degps)
    rows = []
    steps = int(round(duration / dt))
    for k in range(steps + 1):
        t = k * dt
        # Spin-up over the first 3 s, then a steady turn to starboard.
        psi_deg = rate_degps * (t - 3.0 * (1 - math.exp(-t / 3.0)))
        rows.append((t, psi_deg))
    out = []
    x = y = 0.0
    for i, (t, psi_deg) in enumerate(rows):
        p = math.radians(psi_deg)
        if i:
            x += SPEED * math.cos(p) * dt
            y += SPEED * math.sin(p) * dt
        r = rate_degps * (1 - math.exp(-t / 3.0))
        out.append({c: 0.0 for c in TRACE_COLUMNS} | {
            "time_s": t, "x_m": x, "y_m": y, "psi_deg": ((psi_deg + 180.0) % 360.0) - 180.0,
            "u_mps": SPEED, "u_r_mps": SPEED, "r_degps": r, "psi_ref_deg": "",
            "theta_ref_deg": "", "rudder_cmd_deg": angle, "rudder_deg": angle, "thrust_N": 8.9,
        })
    summary = {
        "rudder_deg": angle, "steady_turn_rate_degps": rate_degps,
        "turning_radius_m": radius, "tactical_diameter_m": 2 * radius + 0.3,
        "advance_m": radius + 1.0, "transfer_m": radius, "length_m": LENGTH_M,
    }
    return out, summary


def _fmt(v):
    if isinstance(v, str):
        return v
    return f"{v:.6g}"


def write_csv(path: Path, rows, columns=TRACE_COLUMNS):
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(columns)
        for row in rows:
            w.writerow([_fmt(row[c]) for c in columns])


def make_fixture(root, duration=200.0, dt=0.1, turn_duration=60.0):
    """Writes the fixture folder `root` and returns its Path."""
    root = Path(root)
    metrics = {"cases": {}}
    for case in (1, 2, 3, 4):
        metrics["cases"][f"case{case}"] = {}
        for c in CONTROLLERS:
            rows = simulate(case, c, duration, dt)
            run_dir = root / "runs" / f"case{case}" / c
            write_csv(run_dir / "trace.csv", rows)
            m = {
                "heading": {"IAE": 200.0, "AVE": 1.7, "ITAE": 1.4e4, "ASSE": 0.1},
                "depth": {"IAE": 240.0, "AVE": 1.2, "ITAE": 2.5e4, "ASSE": 0.1},
                "fins": {},
            }
            (run_dir / "summary.json").write_text(json.dumps({
                "scenario": f"case{case}_{c}", "vehicle": "sprite200", "fin_limit_deg": 30.0,
                "seed": 7,
                "timing": {"duration_s": duration, "log_dt_s": dt}, "metrics": m,
            }, indent=1))
            metrics["cases"][f"case{case}"][c.upper()] = {"ours": m, "paper": {}}
    (root / "metrics.json").write_text(json.dumps(metrics, indent=1))
    summaries = []
    for angle in TURN_ANGLES:
        rows, s = turn(angle, turn_duration, dt)
        write_csv(root / "turn" / f"turn_{angle}deg.csv", rows)
        summaries.append(s)
    (root / "turn" / "turn_summary.json").write_text(json.dumps(
        {"vehicle": "sprite200", "length_m": LENGTH_M, "turns": summaries}, indent=1))
    return root


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("dir")
    p.add_argument("--duration", type=float, default=200.0)
    p.add_argument("--dt", type=float, default=0.1)
    a = p.parse_args()
    make_fixture(a.dir, a.duration, a.dt)
    print(a.dir)


if __name__ == "__main__":
    main()
