# A test a CI can copy: `pip install unicycle_fmu-*.whl fmpy pytest`, then `pytest`.
import math

from fmpy import simulate_fmu
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import read_ssv

import unicycle_fmu


def test_the_uncontrolled_robot_falls():
    plant = unicycle_fmu.fmu_paths()["UnicyclePlant"]
    result = simulate_fmu(plant, stop_time=1.0, output_interval=0.01)
    assert abs(result["xi"][-1]) >= math.pi / 2  # the FMU stops the run at the fall


def test_feedback_linearization_brings_the_robot_upright():
    system = unicycle_fmu.ssp_paths()["5-1-printed"]
    sets = read_ssv(system, resource="parameters/fmpy.ssv")
    result = simulate_ssp(system, stop_time=2.0, step_size=1e-3, parameter_set=sets)
    assert math.degrees(abs(result["Plant.beta"][0])) > 20
    assert math.degrees(abs(result["Plant.beta"][-1])) < 0.1


def test_the_fmi3_plant_returns_early_at_the_fall():
    plant = unicycle_fmu.fmu_paths(version=3)["UnicyclePlant"]
    result = simulate_fmu(plant, stop_time=1.0, output_interval=0.5, early_return_allowed=True)
    assert result["time"][-1] < 0.5  # one 0.5 s step, returned early at the fall
    assert abs(abs(result["xi"][-1]) - math.pi / 2) < 1e-6
