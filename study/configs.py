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
        return MODEL_NAMES[self.model]


MODEL_NAMES = {1: "printed", 2: "consistent"}


def _loop(short: str, controller: str, model: int, *, stop: float, actuation: int, lean_deg: float,
          plant_extra: tuple = (), gains: tuple, commands: tuple[str, ...],
          extra_outputs: tuple[str, ...] = ()) -> LoopConfig:
    """One preset on one plant model: both FMUs get `model`, the plant starts leaning lean_deg
    in roll and pitch."""
    lean = math.radians(lean_deg)
    return LoopConfig(
        name=f"{short}-{MODEL_NAMES[model]}",
        controller=controller,
        model=model,
        stop=stop,
        plant_sets=(("actuation", actuation), ("model", model), ("beta", lean), ("xi", lean))
        + plant_extra,
        controller_sets=gains + (("model", model),),
        commands=commands,
        extra_outputs=extra_outputs,
    )


def _fl(model: int) -> LoopConfig:
    return _loop("fl", "FeedbackLinearization", model, stop=5.0, actuation=1, lean_deg=22.5,
                 gains=(("kp1", 81.0), ("kd1", 18.0), ("kp2", 64.0), ("kd2", 16.0)),
                 commands=("T_theta", "T_psi"))


def _af(model: int) -> LoopConfig:
    return _loop("af", "AdaptiveFuzzy", model, stop=10.0, actuation=2, lean_deg=11.0,
                 plant_extra=(("d_amplitude", 10.0), ("d_omega", math.pi)),
                 gains=(("kp1", 400.0), ("kd1", 40.0), ("kp2", 400.0), ("kd2", 40.0),
                        ("gamma1", 1000.0), ("gamma2", 20.0), ("v_max", 50.0)),
                 commands=("v1", "v2"), extra_outputs=("v1_unsat", "v2_unsat"))


CONFIGS: dict[str, LoopConfig] = {c.name: c for c in (_fl(1), _fl(2), _af(1), _af(2))}
