"""fmi2SetupExperiment's tolerance reaches the plant's integrator: fmpy's
relative_tolerance (the CLI's --relative-tolerance) sets rtol, and atol = rtol/100. A printed-model
robot leaning 0.3 rad, over 0.25 s (it falls at about 0.33 s) in 50 ms communication steps: 1e-4
gives a measurably different trajectory than 1e-10, and a less accurate one against a 1e-13
reference (measured: 2.3e-7 rad against 8.7e-13 rad). With 10 ms steps one Dormand-Prince step per
interval is already accurate to 2e-11 rad, so even rtol = 1e-4 hardly changes anything there."""

import numpy as np
from fmpy import simulate_fmu

from conftest import fmu_path

START = {"beta": 0.3, "xi": -0.1}
ANGLES = ("theta", "psi", "beta", "xi")


def trajectory(tolerance: float) -> np.ndarray:
    result = simulate_fmu(
        str(fmu_path("UnicyclePlant")),
        start_values=START,
        stop_time=0.25,
        output_interval=0.05,
        relative_tolerance=tolerance,
        output=list(ANGLES),
    )
    return np.column_stack([result[n] for n in ANGLES])


def test_the_masters_tolerance_changes_the_plant_trajectory():
    reference = trajectory(1e-13)
    loose, tight = trajectory(1e-4), trajectory(1e-10)
    assert reference.shape == loose.shape == tight.shape == (6, 4)
    err_loose = np.max(np.abs(loose - reference))
    err_tight = np.max(np.abs(tight - reference))
    gap = np.max(np.abs(loose - tight))
    print(
        f"max angle error vs 1e-13: tolerance 1e-4 {err_loose:.3g} rad, "
        f"1e-10 {err_tight:.3g} rad; 1e-4 vs 1e-10 {gap:.3g} rad"
    )
    assert gap > 1e-8, "the tolerance had no measurable effect"
    assert err_loose > 1000 * err_tight
    assert err_tight < 1e-10
