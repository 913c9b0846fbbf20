#!/usr/bin/env python3
"""Write a heading controller in Python (a PD law with the model's moment cancelled) and rank it
against the paper's BISMC on the four current cases.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/pd_heading.py

The law, on the heading model I_r ṙ = f_N(u, v, r) + τ_r (paper eq. 8):
    τ_r = I_r (ψ̈_d − kp ψ_e − kd (r − ψ̇_d)) − f_N(u, v, r),   ψ_e = wrap(ψ − ψ_d)
Under a current it keeps a steady heading error, and the ranking shows it. Not because the
current turns the vehicle: in this model (velocity synthesis) a uniform current puts no yaw
moment on it. The error comes from the model term f_N, which the law evaluates with the
measured over-ground velocities, while the hull feels the velocities through the water; the
difference is a constant moment the law does not cancel, and with no integral term nothing
removes it (BISMC's integral does; docs/controllers.md, C1).
"""
import argparse
import pathlib
import time

import auvsim

DATA = pathlib.Path(__file__).resolve().parents[2] / "data"


class PdHeading(auvsim.HeadingController):
    def __init__(self, vehicle, kp=4.0, kd=4.0):
        self.model = auvsim.YawModel.from_vehicle(vehicle)  # I_r and f_N of this vehicle
        self.kp, self.kd = kp, kd

    def update(self, m, ref, dt_s):
        psi_e = auvsim.wrap_angle(m.psi_rad - ref.value)
        accel = ref.accel - self.kp * psi_e - self.kd * (m.r_radps - ref.rate)
        return self.model.inertia * accel - self.model.moment(m.u_mps, m.v_mps, m.r_radps)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--kp", type=float, default=4.0, help="[1/s²]")
    parser.add_argument("--kd", type=float, default=4.0, help="[1/s]")
    args = parser.parse_args()

    print("case   heading IAE [deg·s]: PD (Python)   BISMC   rank   (PD run wall time)")
    for case in (1, 2, 3, 4):
        scenario = auvsim.load_scenario(DATA / "scenarios" / f"case{case}.toml")
        bismc = auvsim.simulate(scenario, keep_trace=False).metrics["heading"]["IAE"]
        start = time.perf_counter()
        pd = auvsim.simulate(scenario, keep_trace=False,
                             heading_controller=PdHeading(scenario.vehicle, args.kp, args.kd))
        wall = time.perf_counter() - start
        pd_iae = pd.metrics["heading"]["IAE"]
        best = "PD" if pd_iae < bismc else "BISMC"
        print(f"{case:4}   {pd_iae:27.3f}   {bismc:6.3f}   {best:>5}   ({wall * 1e3:.0f} ms)")


if __name__ == "__main__":
    main()
