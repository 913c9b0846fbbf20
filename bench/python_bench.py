#!/usr/bin/env python3
"""Speed of the Python bindings (docs/python.md, "Speed"): auvsim.simulate of Case 1 from Python
against the C++ library's simulate() timed in C++ in the same process, and the per-tick cost
of a controller written in Python.

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python_bench.py [--repetitions N] [--markdown]

Every figure is a median over N repetitions, the Python and C++ calls taken in alternation (a
shared machine drifts; alternating keeps the comparison fair).
"""
import argparse
import pathlib
import statistics
import time

import auvsim
from auvsim import _auvsim

DATA = pathlib.Path(__file__).resolve().parents[1] / "data"


class NullHeading(auvsim.HeadingController):
    """Demands no moment: the rudder stays at zero, as with no heading law at all."""

    def update(self, m, ref, dt_s):
        return 0.0


class PdHeading(auvsim.HeadingController):
    """The PD law of examples/python/pd_heading.py: a typical user's controller."""

    def __init__(self, vehicle):
        self.model = auvsim.YawModel.from_vehicle(vehicle)

    def update(self, m, ref, dt_s):
        psi_e = auvsim.wrap_angle(m.psi_rad - ref.value)
        accel = ref.accel - 4.0 * psi_e - 4.0 * (m.r_radps - ref.rate)
        return self.model.inertia * accel - self.model.moment(m.u_mps, m.v_mps, m.r_radps)


def python_s(scenario, keep_trace, heading=None):
    start = time.perf_counter()
    result = auvsim.simulate(scenario, keep_trace=keep_trace, heading_controller=heading)
    seconds = time.perf_counter() - start
    del result
    return seconds


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repetitions", type=int, default=15)
    parser.add_argument("--markdown", action="store_true", help="table rows only")
    args = parser.parse_args()
    n = args.repetitions

    case1 = auvsim.load_scenario(DATA / "scenarios" / "case1.toml")
    rows = []
    for keep_trace, what in ((True, "with its 20 001-row trace as numpy arrays"),
                             (False, "metrics only")):
        python_s(case1, keep_trace)  # warm
        py, cpp = [], []
        for _ in range(n):
            py.append(python_s(case1, keep_trace))
            cpp.append(_auvsim.time_native_simulate(case1, keep_trace, 1))
        p, c = statistics.median(py), statistics.median(cpp)
        rows.append((f"`auvsim.simulate` Case 1, BISMC, {what}", f"{c * 1e3:.2f} ms",
                     f"{p * 1e3:.2f} ms", f"{(p / c - 1) * 100:+.1f} %"))

    # A Python heading law against no heading law (same physics: a zero moment is a zero
    # rudder), metrics only; the difference over the run's ticks is the cost of one call.
    none = case1.copy()
    none.set("heading.controller", "none")
    ticks = round(none.get("timing.duration_s") / none.get("timing.control_period_s")) + 1
    for name, make in (("returning 0 (the call itself)", lambda: NullHeading()),
                       ("a PD law with the model term", lambda: PdHeading(none.vehicle))):
        base, own = [], []
        for _ in range(max(3, n // 3)):
            base.append(python_s(none, False))
            own.append(python_s(none, False, make()))
        per_tick_us = (statistics.median(own) - statistics.median(base)) / ticks * 1e6
        rows.append((f"a Python heading controller {name}, per control tick",
                     "—", f"{per_tick_us:.2f} µs", "—"))

    if not args.markdown:
        print(f"auvsim {auvsim.__version__}, median of {n}")
        print("| what | C++ simulate() | from Python | difference |")
        print("|---|---|---|---|")
    for row in rows:
        print("| " + " | ".join(row) + " |")


if __name__ == "__main__":
    main()
