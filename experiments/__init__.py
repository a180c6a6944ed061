"""The paper's experiments 5-1 and 5-2 as data: experiments/paper.json, the one place their numbers
are written. scripts/experiment.py, the study, the tests (and, in Rust, the SSP writer
export/model-description/src/ssp/experiments.rs) all read it.

    from experiments import EXPERIMENTS, MODELS, PLANT
    e = EXPERIMENTS["5-1"]
    e.plant_values(equations=1)   # {"actuation": 1, "equations": 1, "beta": 0.392..., "xi": 0.392...}
    e.gains                   # {"kp1": 81, ...}, in the file's order

Import it with the repository root on sys.path (tests/conftest.py and scripts/experiment.py put
it there; scripts/run-study.sh sets PYTHONPATH).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

DATA = Path(__file__).with_name("paper.json")


class DataError(ValueError):
    """paper.json lacks a key or holds a value of the wrong kind."""


@dataclass(frozen=True)
class Model:
    name: str  # "printed" or "consistent"
    equations: int  # the FMUs' `equations` parameter: 1 as printed, 2 consistent
    text: str


@dataclass(frozen=True)
class Experiment:
    name: str  # "5-1"
    short: str  # "fl": the study's prefix
    description: str
    controller: str  # modelIdentifier of the controller FMU
    commands: tuple[str, ...]  # controller outputs that drive the plant (same names on both)
    step: float  # communication step [s]
    stop: float  # stop time [s]
    lean_deg: float  # initial roll beta and pitch xi [deg]
    plant: dict[str, int | float]  # the plant's set-up, in the file's order
    gains: dict[str, int | float]  # the controller's parameters, in the file's order

    @property
    def lean(self) -> float:
        """The initial lean in rad (math.radians: the bits of Rust's f64::to_radians)."""
        return math.radians(self.lean_deg)

    def plant_values(self, equations: int | None = None, lean: tuple[str, str] = ("beta", "xi")
                     ) -> dict[str, int | float]:
        """The plant's start values: set-up, the `equations` switch when given, the lean on the
        variables `lean` (the state outputs beta, xi; or the parameters beta_0, xi_0)."""
        out = dict(self.plant)
        if equations is not None:
            out["equations"] = equations
        out.update({v: self.lean for v in lean})
        return out

    def controller_values(self, equations: int | None = None) -> dict[str, int | float]:
        """The gains, then the `equations` switch when given."""
        return dict(self.gains) | ({} if equations is None else {"equations": equations})


_KINDS = {str: "a string", int: "an integer", list: "a list", dict: "an object",
          (int, float): "a number"}


class _Reader:
    """Typed look-ups in the parsed file; errors name the file and the key."""

    def __init__(self, path: Path):
        self.path = path

    def get(self, d: dict, key: str, kind, where: str):
        if not isinstance(d, dict) or key not in d:
            raise DataError(f"{self.path}: {where} has no '{key}'")
        value = d[key]
        if isinstance(value, bool) or not isinstance(value, kind):
            raise DataError(f"{self.path}: {where}.{key} = {value!r} is not {_KINDS[kind]}")
        return value

    def numbers(self, d: dict, key: str, where: str) -> dict[str, int | float]:
        values = self.get(d, key, dict, where)
        for k in values:
            self.get(values, k, (int, float), f"{where}.{key}")
        return dict(values)


def load(path: Path = DATA) -> tuple[str, dict[str, Model], dict[str, Experiment]]:
    """(plant modelIdentifier, models by name, experiments by name) from `path`."""
    try:
        d = json.loads(path.read_text())
    except (OSError, ValueError) as e:
        raise DataError(f"{path}: {e}") from None
    r = _Reader(path)
    plant = r.get(d, "plant", str, "the file")
    step = float(r.get(d, "step", (int, float), "the file"))
    models = {}
    for i, m in enumerate(r.get(d, "models", list, "the file")):
        where = f"models[{i}]"
        name = r.get(m, "name", str, where)
        models[name] = Model(name, r.get(m, "equations", int, where), r.get(m, "text", str, where))
    experiments = {}
    for i, e in enumerate(r.get(d, "experiments", list, "the file")):
        where = f"experiments[{i}]"
        name = r.get(e, "name", str, where)
        experiments[name] = Experiment(
            name=name,
            short=r.get(e, "short", str, where),
            description=r.get(e, "description", str, where),
            controller=r.get(e, "controller", str, where),
            commands=tuple(r.get(e, "commands", list, where)),
            step=step,
            stop=float(r.get(e, "stop", (int, float), where)),
            lean_deg=float(r.get(e, "initial_lean_deg", (int, float), where)),
            plant=r.numbers(e, "plant", where),
            gains=r.numbers(e, "gains", where),
        )
    return plant, models, experiments


PLANT, MODELS, EXPERIMENTS = load()
#: The model names by the value of the `equations` parameter.
MODEL_NAMES: dict[int, str] = {m.equations: m.name for m in MODELS.values()}
