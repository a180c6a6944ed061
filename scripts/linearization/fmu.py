"""The plant FMU for Model Exchange through fmpy: its variables by name and kind, one instance in
continuous-time mode whose refusals become one-line errors naming the option (scripts/linearize.py).
"""

from __future__ import annotations

import ctypes
import difflib
import tempfile
import zipfile
from pathlib import Path

import numpy as np
from fmpy import calloc, extract, free, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (FMU2Model, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                       fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
from fmpy.logging import addLoggerProxy

BUILD_HINT = "build it with `cargo run --release -p fmu-pack`"


class UsageError(Exception):
    """Bad input: printed as one line, exit status 2."""


class TrimFailed(Exception):
    """The trim has no solution: printed, exit status 1."""


# ---------------------------------------------------------------------------------------------
# The FMU

class Plant:
    """The FMU's model description: states, inputs, Real outputs, parameters, by name."""

    def __init__(self, path: Path):
        if not path.is_file():
            raise UsageError(f"--fmu {path}: no such file ({BUILD_HINT})")
        if not zipfile.is_zipfile(path):
            raise UsageError(f"--fmu {path}: not an FMU (an FMU is a zip archive)")
        try:
            self.md = read_model_description(str(path))
        except Exception as e:  # noqa: BLE001 - any unreadable description is the file's fault
            raise UsageError(f"--fmu {path}: unreadable modelDescription.xml ({e})") from None
        if self.md.modelExchange is None or not self.md.modelExchange.providesDirectionalDerivative:
            raise UsageError(f"--fmu {path}: the FMU offers no Model Exchange with directional "
                             f"derivatives")
        self.path = path
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.derivatives = [d.variable.name for d in self.md.derivatives]
        self.states = [d.variable.derivative.name for d in self.md.derivatives]
        self.inputs = [v.name for v in self.md.modelVariables if v.causality == "input" and v.type == "Real"]
        self.outputs = [o.variable.name for o in self.md.outputs if o.variable.type == "Real"]
        self.skipped_outputs = [o.variable.name for o in self.md.outputs if o.variable.type != "Real"]
        self.parameters = [v.name for v in self.md.modelVariables if v.causality == "parameter"]

    def vr(self, names) -> list[int]:
        return [self.variables[n].valueReference for n in names]

    def kind(self, name: str) -> str:
        if name in self.states:
            return "state"
        if name in self.inputs:
            return "input"
        if name in self.parameters:
            return "parameter"
        if name in self.derivatives:
            return "derivative"
        if name in self.variables:
            return self.variables[name].causality
        return "unknown"

    def check(self, option: str, name: str, shown: str, wanted: tuple[str, ...]) -> None:
        """Refuse `name` unless it is one of the `wanted` kinds, saying what it is."""
        kind = self.kind(name)
        if kind in wanted:
            return
        where = {"state": "--state", "input": "--input", "parameter": "--set"}
        if kind == "unknown":
            pool = [n for n in self.variables if self.kind(n) in wanted]
            close = difflib.get_close_matches(name, pool, n=3)
            hint = f"; did you mean {', '.join(close)}?" if close else f" ({', '.join(wanted)}s: {', '.join(pool)})"
            raise UsageError(f"{option} {shown}: the FMU has no variable {name}{hint}")
        extra = ""
        if kind == "parameter" and name.endswith("_0") and name[:-2] in self.states:
            extra = f" (the initial value of the state {name[:-2]})"
        advice = f"; give it with {where[kind]}" if kind in where and where[kind] != option else ""
        wanted_text = " or ".join(wanted)
        article = "an" if wanted_text[0] in "aeiou" else "a"
        raise UsageError(f"{option} {shown}: {name} is a {kind}{extra}, not {article} {wanted_text}{advice}")


class Session:
    """One Model Exchange instance in continuous-time mode; its log collected for refusals."""

    def __init__(self, plant: Plant, parameters: dict, given: dict | None = None):
        """`given`: the text of each parameter's value as the user wrote it, for messages."""
        given = given or {}
        self.plant = plant
        self.messages: list[str] = []
        self._dir = tempfile.TemporaryDirectory(prefix="linearize-")
        extract(str(plant.path), unzipdir=self._dir.name)

        def log(env, instance, status, category, message):
            self.messages.append((message or b"").decode("utf-8", "replace"))

        self._callbacks = cb = fmi2CallbackFunctions()
        self._keep = (fmi2CallbackLoggerTYPE(log), fmi2CallbackAllocateMemoryTYPE(calloc),
                      fmi2CallbackFreeMemoryTYPE(free))
        cb.logger, cb.allocateMemory, cb.freeMemory = self._keep
        addLoggerProxy(ctypes.byref(cb))
        self.fmu = FMU2Model(guid=plant.md.guid, unzipDirectory=self._dir.name,
                             modelIdentifier=plant.md.modelExchange.modelIdentifier, instanceName="linearize")
        self.fmu.instantiate(callbacks=cb)
        for name, value in parameters.items():
            self.call(f"--set {name}={given.get(name, value)}", self.set, name, value)
        self.call("the parameters (" + (", ".join(f"{k}={given.get(k, v)}" for k, v in parameters.items())
                                        or "start values")
                  + ") at initialization", self._initialize)
        self.nx = len(plant.states)

    def close(self):
        self.fmu.freeInstance()
        self._dir.cleanup()

    def call(self, what: str, function, *args):
        """Run an FMI call; a refusal becomes a UsageError naming `what` and the FMU's message."""
        before = len(self.messages)
        try:
            return function(*args)
        except FMICallException as e:
            said = " ".join(m.strip() for m in self.messages[before:]) or f"{e.function} returned status {e.status}"
            raise UsageError(f"{what}: the FMU refused it: {said}") from None

    def _initialize(self):
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.fmu.newDiscreteStates()
        self.fmu.enterContinuousTimeMode()

    def set(self, name: str, value) -> None:
        var, vr = self.plant.variables[name], [self.plant.variables[name].valueReference]
        {"Real": self.fmu.setReal, "Integer": self.fmu.setInteger,
         "Boolean": self.fmu.setBoolean}[var.type](vr, [value])

    def get_integer(self, name: str) -> int:
        return self.fmu.getInteger(self.plant.vr([name]))[0]

    def reals(self, names) -> np.ndarray:
        return np.array(self.fmu.getReal(self.plant.vr(names)), dtype=float)

    def states(self) -> np.ndarray:
        x = (ctypes.c_double * self.nx)()
        self.fmu.getContinuousStates(x, self.nx)
        return np.array(x, dtype=float)

    def set_states(self, x) -> None:
        self.fmu.setContinuousStates((ctypes.c_double * self.nx)(*x), self.nx)

    def derivatives(self) -> np.ndarray:
        dx = (ctypes.c_double * self.nx)()
        self.fmu.getDerivatives(dx, self.nx)
        return np.array(dx, dtype=float)

    def jacobian(self, unknowns, knowns) -> np.ndarray:
        """d unknowns / d knowns, one fmi2GetDirectionalDerivative per known (a column)."""
        out = np.zeros((len(unknowns), len(knowns)))
        vu = self.plant.vr(unknowns)
        for j, known in enumerate(knowns):
            out[:, j] = self.fmu.getDirectionalDerivative(vu, self.plant.vr([known]), [1.0])
        return out


