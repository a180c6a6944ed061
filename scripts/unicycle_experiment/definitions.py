"""The paper's two experiments (experiments/paper.json) as the master runs them: FMUs in
Gauss-Seidel order, grid and start values."""

from __future__ import annotations

from dataclasses import dataclass

from experiments import EXPERIMENTS, PLANT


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
    return [f"{instance}.{k}={v!r}" for k, v in values.items()]


def default_d_omega() -> float:
    """5-2's disturbance frequency [rad/s] (the default of --d-omega)."""
    return EXPERIMENTS["5-2"].plant["d_omega"]


def definition(name: str, d_omega: float) -> Experiment:
    """Experiment `name`; d_omega replaces the disturbance frequency where the plant has one."""
    e = EXPERIMENTS[name]
    plant = e.plant_values()
    if "d_omega" in plant:
        plant["d_omega"] = d_omega
    return Experiment(e.name, e.controller, e.step, e.stop,
                      _preset(PLANT, plant) + _preset(e.controller, e.controller_values()))
