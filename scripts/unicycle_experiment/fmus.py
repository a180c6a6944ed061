"""What the scripts know of an FMU: its modelDescription.xml as read by fmpy (the oracle the
tests already use), never a parser of our own."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from fmpy import read_model_description


@dataclass
class Fmu:
    path: Path
    model_identifier: str
    variables: dict  # name -> fmpy ScalarVariable

    def has(self, name: str, causality: str | None = None) -> bool:
        v = self.variables.get(name)
        return v is not None and (causality is None or v.causality == causality)

    def unit(self, name: str) -> str | None:
        v = self.variables.get(name)
        return v.unit if v is not None else None


def read_fmu(path: Path) -> Fmu:
    md = read_model_description(str(path))
    if md.coSimulation is None:
        raise SystemExit(f"error: {path}: no <CoSimulation> element")
    return Fmu(path=path, model_identifier=md.coSimulation.modelIdentifier,
               variables={v.name: v for v in md.modelVariables})
