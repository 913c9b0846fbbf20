"""The 6-DOF manoeuvre report from Python: the same figures as `auvsim manoeuvre`, as data."""
import json
import os
import subprocess

import pytest

import auvsim
from conftest import SOURCE

VEHICLE = SOURCE / "data" / "vehicles" / "remus100.toml"


def test_the_manoeuvre_report_is_data_and_matches_the_command(tmp_path):
    vehicle = auvsim.load_six_dof_vehicle(str(VEHICLE))
    report = auvsim.manoeuvre_report(vehicle, turning_rudders_deg=[20], zigzag_angles_deg=[20],
                                     conditions=["reference"])
    turn = report["data"]["conditions"]["reference"]["turning_circles"][0]
    assert turn["rudder_deg"] == pytest.approx(20.0)  # a starboard turn, as on the command line
    assert turn["turning_radius_m"] > 0 and turn["tactical_diameter_m"] > turn["turning_radius_m"]
    assert "reference/turn_20deg.csv" in report["traces"]
    assert report["traces"]["reference/turn_20deg.csv"].startswith("t_s,x_m,")
    assert "### Turning circles" in report["markdown"]
    # The command, given the same options, writes the same figures (CTest names the binary).
    binary = os.environ.get("AUVSIM_CLI")
    if binary:
        subprocess.run([binary, "manoeuvre", str(VEHICLE), "--conditions", "reference",
                        "--rudder", "20", "--zigzag", "20", "--out", str(tmp_path)],
                       check=True, capture_output=True)
        written = json.loads((tmp_path / "manoeuvres.json").read_text())
        assert written["conditions"] == report["data"]["conditions"]


def test_bad_options_are_refused_by_name():
    vehicle = auvsim.load_six_dof_vehicle(str(VEHICLE))
    with pytest.raises(auvsim.InputError, match="must divide the 0.01 s control period"):
        auvsim.manoeuvre_report(vehicle, step_s=0.003)
    with pytest.raises(auvsim.InputError, match="not one of reference, realistic"):
        auvsim.manoeuvre_report(vehicle, conditions=["stormy"])
