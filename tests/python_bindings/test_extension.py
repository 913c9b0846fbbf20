"""A controller family and a guidance law defined in this file only, registered from Python:
a scenario (as a file's dict), Scenario.set, a campaign variation and simulate() reach them by
name with nothing else changed."""

import math

import pytest

import auvsim
from conftest import SOURCE


class PdHeading:
    """tau_r = -I_r (k_p psi_e + k_d (r - psi_dot_d))."""

    def __init__(self, vehicle, gains):
        self.inertia = vehicle.yaw_inertia
        self.k_p, self.k_d = gains["k_p"], gains["k_d"]

    def update(self, m, ref, dt_s):
        psi_e = auvsim.wrap_angle(m.psi_rad - ref.value)
        return -self.inertia * (self.k_p * psi_e + self.k_d * (m.r_radps - ref.rate))


class Hold(auvsim.Guidance):
    """Hold heading_deg and depth_m; log the heading error."""

    log_fields = [("pyhold_error_deg", "deg", "psi - psi_d, wrapped")]

    def __init__(self, parameters):
        self.psi_d = math.radians(parameters["heading_deg"])
        self.z_d = parameters["depth_m"]

    def update(self, m, dt_s):
        ref = auvsim.ReferenceSample(self.psi_d, 0.0, 0.0)
        depth = auvsim.ReferenceSample(self.z_d, 0.0, 0.0)
        error = math.degrees(auvsim.wrap_angle(m.psi_rad - self.psi_d))
        return auvsim.GuidanceOutput(heading=ref, depth=depth, log=[error])


@pytest.fixture(scope="module")
def registered():
    auvsim.register_controller_family(
        "pytoy", heading=PdHeading,
        heading_gains={"k_p": {"default": 1.0, "unit": "1/s^2", "min": 0.0},
                       "k_d": {"default": 2.0, "unit": "1/s", "min": 0.0}})
    auvsim.register_guidance_law("pyhold", {"heading_deg": 30.0, "depth_m": 2.0}, Hold,
                                 description="hold a heading and a depth")
    return True


def _scenario_dict():
    return {
        "name": "pytoy",
        "vehicle": "data/vehicles/sprite200.toml",
        "timing": {"duration_s": 30.0, "log_period_s": 0.1},
        "heading": {"controller": "pytoy", "reference": {"kind": "steps", "times_s": [0],
                                                          "values_deg": [0]},
                    "gains": {"pytoy": {"k_p": 1.5}}},
        "depth": {"controller": "bismc", "reference": {"kind": "steps", "times_s": [0],
                                                        "values_m": [0]}},
        "guidance": {"law": "pyhold", "pyhold": {"heading_deg": 25.0}},
        "metrics": {"heading_window_s": [0, 30], "depth_window_s": [0, 30]},
    }


def test_a_registered_family_and_law_run_from_a_scenario(registered):
    names = [f["name"] for f in auvsim.controller_families()]
    assert names[:3] == ["bc", "smc", "bismc"] and "pytoy" in names
    assert "pyhold" in [law["name"] for law in auvsim.guidance_laws()]
    s = auvsim.scenario_from_dict(_scenario_dict(), base_dir=SOURCE)
    assert s.get("heading.gains.pytoy.k_p") == 1.5 and s.get("heading.gains.pytoy.k_d") == 2.0
    assert s.get("guidance.pyhold.heading_deg") == 25.0
    result = auvsim.simulate(s)
    assert abs(result.trace["pyhold_error_deg"][-1]) < 0.5
    assert math.degrees(result.trace["psi_ref_rad"][-1]) == pytest.approx(25.0)

    # By name: another gain and another heading change the run; a bad gain is refused.
    s.set("heading.gains.pytoy.k_p", 3.0)
    s.set("guidance.pyhold.heading_deg", -10.0)
    other = auvsim.simulate(s)
    assert math.degrees(other.trace["psi_rad"][-1]) == pytest.approx(-10.0, abs=0.5)
    s.set("heading.gains.pytoy.k_p", -1.0)
    with pytest.raises(auvsim.InputError) as error:
        s.validate()
    assert error.value.key == "heading.gains.pytoy.k_p"
    with pytest.raises(auvsim.InputError):
        auvsim.register_controller_family("bc", heading=PdHeading)


def test_a_campaign_varies_the_registered_parameters(registered, tmp_path):
    campaign = auvsim.campaign_from_dict({
        "name": "pytoy", "scenario": "scenario.toml", "samples": 3, "seed": 3,
        "arms": [{"name": "pytoy", "heading_controller": "pytoy", "depth_controller": "bismc"}],
        "vary": [{"parameter": "heading.gains.pytoy.k_p", "distribution": "uniform",
                  "min": 0.5, "max": 2.0},
                 {"parameter": "guidance.pyhold.heading_deg", "distribution": "uniform",
                  "min": 10.0, "max": 40.0}],
    }, base_dir=_write_scenario(tmp_path))
    done = auvsim.run_campaign(campaign, tmp_path / "s.sqlite", threads=2)
    assert done["ran"] == 3
    table = auvsim.read_store(tmp_path / "s.sqlite")
    assert set(table["status"]) == {"ok"}
    assert len(set(table["heading_IAE"])) == 3


def _write_scenario(folder):
    data = _scenario_dict()
    data["vehicle"] = str(SOURCE / "data" / "vehicles" / "sprite200.toml")
    (folder / "scenario.toml").write_text(auvsim._auvsim.toml_text(data))
    return folder
