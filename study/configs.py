"""The four closed loops of a study: each controller with its strategy, on each plant model.

The presets are the paper's experiments as experiments/paper.json defines them (and
scripts/experiment.py runs them): 5-1 (feedback linearization, torque strategy) and 5-2 (adaptive
fuzzy, voltage strategy), each on the printed and the consistent model.
"""

from __future__ import annotations

from dataclasses import dataclass

from experiments import EXPERIMENTS, MODEL_NAMES, MODELS, PLANT, Experiment

STATE = ("theta", "psi", "beta", "xi", "theta_dot", "psi_dot", "beta_dot", "xi_dot")

#: Further controller outputs the study reads every step (beside the commands).
EXTRA_OUTPUTS = {"AdaptiveFuzzy": ("v1_unsat", "v2_unsat")}


@dataclass(frozen=True)
class LoopConfig:
    name: str  # e.g. "fl-printed"
    controller: str  # model identifier of the controller FMU
    equations: int  # the FMUs' `equations` parameter: 1 printed, 2 consistent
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
        return MODEL_NAMES[self.equations]


def _loop(e: Experiment, equations: int) -> LoopConfig:
    """Experiment `e` on one plant model: both FMUs get `equations`, the plant starts leaning in
    roll and pitch."""
    return LoopConfig(
        name=f"{e.short}-{MODEL_NAMES[equations]}",
        controller=e.controller,
        equations=equations,
        stop=e.stop,
        plant_sets=tuple(e.plant_values(equations).items()),
        controller_sets=tuple(e.controller_values(equations).items()),
        commands=e.commands,
        extra_outputs=EXTRA_OUTPUTS.get(e.controller, ()),
    )


CONFIGS: dict[str, LoopConfig] = {
    c.name: c for e in EXPERIMENTS.values() for c in (_loop(e, m.equations) for m in MODELS.values())
}
