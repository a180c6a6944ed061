"""The four closed loops of a study: each controller with its strategy, on each plant model.

The presets are the paper's experiments as scripts/experiment.py runs them: 5-1 (feedback
linearization, torque strategy, actuation = 1, 22.5 deg initial lean, 5 s) and 5-2 (adaptive
fuzzy, voltage strategy, actuation = 2, 11 deg initial lean, 10 V disturbance at pi rad/s, 10 s).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

PLANT = "UnicyclePlant"
STATE = ("theta", "psi", "beta", "xi", "theta_dot", "psi_dot", "beta_dot", "xi_dot")


@dataclass(frozen=True)
class LoopConfig:
    name: str  # e.g. "fl-printed"
    controller: str  # model identifier of the controller FMU
    model: int  # 1 printed, 2 consistent
    stop: float  # default horizon [s]
    plant_sets: tuple[tuple[str, float], ...]
    controller_sets: tuple[tuple[str, float], ...]
    commands: tuple[str, ...]  # controller outputs that drive the plant (same names on both)
    extra_outputs: tuple[str, ...]  # further controller outputs read every step

    @property
    def strategy(self) -> str:
        return "torque" if self.controller == "FeedbackLinearization" else "voltage"

    @property
    def short(self) -> str:
        return "FL" if self.controller == "FeedbackLinearization" else "AF"

    @property
    def model_name(self) -> str:
        return "printed" if self.model == 1 else "consistent"


def _fl(model: int) -> LoopConfig:
    b0 = math.radians(22.5)
    return LoopConfig(
        name=f"fl-{'printed' if model == 1 else 'consistent'}",
        controller="FeedbackLinearization",
        model=model,
        stop=5.0,
        plant_sets=(("actuation", 1), ("model", model), ("beta", b0), ("xi", b0)),
        controller_sets=(("kp1", 81.0), ("kd1", 18.0), ("kp2", 64.0), ("kd2", 16.0), ("model", model)),
        commands=("T_theta", "T_psi"),
        extra_outputs=(),
    )


def _af(model: int) -> LoopConfig:
    b0 = math.radians(11.0)
    return LoopConfig(
        name=f"af-{'printed' if model == 1 else 'consistent'}",
        controller="AdaptiveFuzzy",
        model=model,
        stop=10.0,
        plant_sets=(("actuation", 2), ("model", model), ("beta", b0), ("xi", b0),
                    ("d_amplitude", 10.0), ("d_omega", math.pi)),
        controller_sets=(("kp1", 400.0), ("kd1", 40.0), ("kp2", 400.0), ("kd2", 40.0),
                         ("gamma1", 1000.0), ("gamma2", 20.0), ("v_max", 50.0), ("model", model)),
        commands=("v1", "v2"),
        extra_outputs=("v1_unsat", "v2_unsat"),
    )


CONFIGS: dict[str, LoopConfig] = {c.name: c for c in (_fl(1), _fl(2), _af(1), _af(2))}
