"""The plant without its autopilot, driven from Python: the built-in Autopilot stepping it by
hand retraces simulate() bit for bit, and a snapshot restored gives the same future."""
import numpy as np
import pytest

import auvsim
from conftest import short


def test_an_autopilot_driving_the_plant_by_hand_retraces_simulate(case):
    s = short(case(2), 30.0)
    s.set("heading.controller", "bismc")
    s.set("depth.controller", "bismc")
    expected = auvsim.simulate(s).trace
    plant = auvsim.Plant(s)
    autopilot = auvsim.Autopilot(s)
    z = []
    while True:
        m = plant.measure()
        z.append(m.z_m)
        out = autopilot.update(plant.sensed(m))
        if plant.done:
            break
        plant.step(out.command)
    assert plant.tick == plant.ticks
    np.testing.assert_array_equal(np.array(z), expected["z_m"])
    with pytest.raises(RuntimeError, match="end"):
        plant.step(auvsim.ActuatorCommand())


def test_a_snapshot_restored_gives_the_same_steps_twice(case):
    s = case(4)
    plant = auvsim.Plant(s)
    command = auvsim.ActuatorCommand(rudder_rad=0.1, elevator_rad=-0.05, propeller_rpm=1200.0)
    for _ in range(50):
        plant.step(command)
    snapshot = plant.snapshot()
    assert snapshot.tick == 50

    def run():
        out = []
        for _ in range(100):
            plant.step(command)
            out.append(plant.state.copy())
        return np.array(out)

    first = run()
    plant.restore(snapshot)
    np.testing.assert_array_equal(run(), first)


def test_the_state_can_be_set_and_is_checked(case):
    plant = auvsim.Plant(case(1))
    state = plant.state
    state[2] = 7.5  # z
    plant.state = state
    assert plant.measure().z_m == 7.5
    with pytest.raises(auvsim.InputError, match="entries"):
        plant.state = np.zeros(3)
