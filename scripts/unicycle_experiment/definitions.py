"""The paper's two experiments: FMUs in Gauss-Seidel order, grid and start values."""

from __future__ import annotations

import math
from dataclasses import dataclass

PLANT = "UnicyclePlant"


@dataclass
class Experiment:
    name: str
    controller: str
    step: float
    stop: float
    sets: list[str]  # INSTANCE.VAR=VALUE, passed to the master as they are

    @property
    def fmus(self) -> list[str]:
        """File stems in --fmu-dir, in Gauss-Seidel order."""
        return [self.controller, PLANT]


def _preset(instance: str, values: dict[str, object]) -> list[str]:
    return [f"{instance}.{k}={v}" for k, v in values.items()]


def experiment_5_1() -> Experiment:
    b0 = repr(math.radians(22.5))
    return Experiment(
        "5-1", "FeedbackLinearization", 1e-3, 5.0,
        _preset(PLANT, {"actuation": 1, "beta": b0, "xi": b0})
        + _preset("FeedbackLinearization", {"kp1": 81, "kd1": 18, "kp2": 64, "kd2": 16}))


def experiment_5_2(d_omega: float) -> Experiment:
    b0 = repr(math.radians(11.0))
    return Experiment(
        "5-2", "AdaptiveFuzzy", 1e-3, 10.0,
        _preset(PLANT, {"actuation": 2, "beta": b0, "xi": b0, "d_amplitude": 10,
                        "d_omega": repr(d_omega)})
        + _preset("AdaptiveFuzzy", {"kp1": 400, "kd1": 40, "kp2": 400, "kd2": 40,
                                    "gamma1": 1000, "gamma2": 20, "v_max": 50}))


def definition(name: str, d_omega: float) -> Experiment:
    return experiment_5_1() if name == "5-1" else experiment_5_2(d_omega)
