"""Shared fixtures of the FMU test suite: the built .fmu files (extracted once per session), a
thin driver around fmpy's FMU2Slave with variable access by name, and a logger callback that
records every message per instance.

The suite tests what `cargo run --release -p fmu-pack` built into target/fmu; it never builds
the FMUs itself and never skips one: a missing FMU is a failure that says how to build it (only
tests/test_platforms.py skips, with the reason, a platform fmu-pack could not build here or a
tool to run it that is missing).
"""

from __future__ import annotations

import ctypes
import subprocess
import sys
import threading
from pathlib import Path

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import (
    FMU2Model,
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2LastSuccessfulTime,
    fmi2Terminated,
    fmi2True,
)
from fmpy import calloc, free

# --------------------------------------------------------------------------------------------
# Locations


def _find_repo_root() -> Path:
    """The Cargo workspace that contains this tests/ folder."""
    for d in Path(__file__).resolve().parents:
        manifest = d / "Cargo.toml"
        if manifest.is_file() and "[workspace]" in manifest.read_text():
            return d
    raise RuntimeError(f"no Cargo workspace above {__file__}")


REPO_ROOT = _find_repo_root()
# The experiments' data package (experiments/) and the study import from the repository root.
if str(REPO_ROOT) not in sys.path:
    sys.path.insert(1, str(REPO_ROOT))
FMU_DIR = REPO_ROOT / "target" / "fmu"
MODEL_DESCRIPTION_DIR = REPO_ROOT / "export" / "model-description"
BUILD_HINT = "run `cargo run --release -p fmu-pack` in " + str(REPO_ROOT)

#: The FMUs every run of the suite needs.
REQUIRED_FMUS = ("UnicyclePlant", "FeedbackLinearization", "AdaptiveFuzzy")

# FMI 2.0 status codes.
OK, WARNING, DISCARD, ERROR, FATAL, PENDING = range(6)


def fmu_path(model_id: str) -> Path:
    path = FMU_DIR / f"{model_id}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: {BUILD_HINT}", pytrace=False)
    return path


def all_fmu_paths() -> list[Path]:
    """Every .fmu in target/fmu (at least the required ones, or the test fails)."""
    for model_id in REQUIRED_FMUS:
        fmu_path(model_id)
    return sorted(FMU_DIR.glob("*.fmu"))


# --------------------------------------------------------------------------------------------
# Logging: fmpy's native logger proxy formats the FMU's variadic message ("%s", text) but keeps
# a single global Python logger, so one dispatcher is registered for the whole session and routes
# each message by the componentEnvironment the FMU passes back (each instance gets its own).

_LOGS: dict[int, list[tuple[str, int, str, str]]] = {}
_LOG_LOCK = threading.Lock()
_NEXT_ENV = [1000]


def _dispatch(env, instance_name, status, category, message):
    record = (
        (instance_name or b"").decode("utf-8", "replace"),
        int(status),
        (category or b"").decode("utf-8", "replace"),
        (message or b"").decode("utf-8", "replace"),
    )
    with _LOG_LOCK:
        sink = _LOGS.get(env or 0)
        if sink is None:
            _LOGS.setdefault(0, []).append(record)
        else:
            sink.append(record)


# Module-level, so the ctypes thunk lives as long as the process (the proxy keeps a raw pointer).
_DISPATCH_CALLBACK = fmi2CallbackLoggerTYPE(_dispatch)
_CALLOC = fmi2CallbackAllocateMemoryTYPE(calloc)
_FREE = fmi2CallbackFreeMemoryTYPE(free)


def _callbacks_for(env: int) -> fmi2CallbackFunctions:
    from fmpy.logging import addLoggerProxy

    cb = fmi2CallbackFunctions()
    cb.logger = _DISPATCH_CALLBACK
    cb.allocateMemory = _CALLOC
    cb.freeMemory = _FREE
    cb.componentEnvironment = env
    addLoggerProxy(ctypes.byref(cb))
    return cb


# --------------------------------------------------------------------------------------------
# Driver


class Instance:
    """One FMU2Slave (or, with model_exchange=True, FMU2Model) instance with access to variables
    by name and its own log."""

    def __init__(self, unpacked: "Unpacked", name: str, logging_on: bool = False,
                 model_exchange: bool = False):
        md = unpacked.model_description
        self.unpacked = unpacked
        self.name = name
        kind, interface = (FMU2Model, md.modelExchange) if model_exchange else (FMU2Slave, md.coSimulation)
        assert interface is not None, f"{md.modelName} declares no {'ModelExchange' if model_exchange else 'CoSimulation'}"
        self.fmu = kind(
            guid=md.guid,
            unzipDirectory=str(unpacked.directory),
            modelIdentifier=interface.modelIdentifier,
            instanceName=name,
        )
        _NEXT_ENV[0] += 1
        self.env = _NEXT_ENV[0]
        self.messages: list[tuple[str, int, str, str]] = []
        _LOGS[self.env] = self.messages
        self.callbacks = _callbacks_for(self.env)
        self.fmu.instantiate(callbacks=self.callbacks, loggingOn=logging_on)
        self.freed = False

    # variables -------------------------------------------------------------------------------
    def var(self, name: str):
        return self.unpacked.variables[name]

    def vr(self, *names: str) -> list[int]:
        return [self.var(n).valueReference for n in names]

    def set(self, **values) -> None:
        """Set Real, Integer or Boolean variables by name (one call per type)."""
        by_type: dict[str, tuple[list[int], list]] = {}
        for name, value in values.items():
            v = self.var(name)
            refs, vals = by_type.setdefault(v.type, ([], []))
            refs.append(v.valueReference)
            vals.append(value)
        for t, (refs, vals) in by_type.items():
            if t == "Real":
                self.fmu.setReal(refs, [float(x) for x in vals])
            elif t == "Integer":
                self.fmu.setInteger(refs, [int(x) for x in vals])
            elif t == "Boolean":
                self.fmu.setBoolean(refs, [bool(x) for x in vals])
            else:
                raise TypeError(f"{t} variables are not supported by this driver")

    def get(self, *names: str) -> list:
        out = []
        for name in names:
            v = self.var(name)
            if v.type == "Real":
                out.append(self.fmu.getReal([v.valueReference])[0])
            elif v.type == "Integer":
                out.append(self.fmu.getInteger([v.valueReference])[0])
            else:
                out.append(self.fmu.getBoolean([v.valueReference])[0])
        return out

    def get_reals(self, names) -> list[float]:
        return self.fmu.getReal(self.vr(*names))

    # life cycle --------------------------------------------------------------------------------
    def initialize(self, start_time: float = 0.0, tolerance=None, **values) -> None:
        """fmi2SetupExperiment .. fmi2ExitInitializationMode with the given start values."""
        if values:
            self.set(**values)
        self.fmu.setupExperiment(tolerance=tolerance, startTime=start_time)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    # Model Exchange -----------------------------------------------------------------------------
    def me_initialize(self, start_time: float = 0.0, **values) -> None:
        """Initialization of a Model Exchange instance, up to continuous-time mode."""
        if values:
            self.set(**values)
        self.fmu.setupExperiment(startTime=start_time)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        info = self.fmu.newDiscreteStates()
        assert not info[1], "terminateSimulation at the start"
        self.fmu.enterContinuousTimeMode()

    @property
    def nx(self) -> int:
        return len(self.unpacked.model_description.derivatives)

    def states(self) -> list[float]:
        x = (ctypes.c_double * self.nx)()
        assert self.fmu.getContinuousStates(x, self.nx) == OK
        return list(x)

    def set_states(self, x) -> None:
        assert self.fmu.setContinuousStates((ctypes.c_double * self.nx)(*x), self.nx) == OK

    def derivatives(self) -> list[float]:
        dx = (ctypes.c_double * self.nx)()
        assert self.fmu.getDerivatives(dx, self.nx) == OK, self.log_text()
        return list(dx)

    def event_indicators(self) -> list[float]:
        n = self.unpacked.model_description.numberOfEventIndicators
        z = (ctypes.c_double * n)()
        assert self.fmu.getEventIndicators(z, n) == OK
        return list(z)

    def directional_derivative(self, unknowns, knowns, seed) -> list[float]:
        """fmi2GetDirectionalDerivative by names."""
        return list(self.fmu.getDirectionalDerivative(self.vr(*unknowns), self.vr(*knowns), list(seed)))

    def do_step(self, t: float, h: float) -> int:
        """fmi2DoStep through the function fmpy loaded, returning the raw status (fmpy's
        FMU2Slave.doStep raises FMICallException for any status above fmi2Warning)."""
        return self.fmu.dll.fmi2DoStep(self.fmu.component, ctypes.c_double(t), ctypes.c_double(h), fmi2True)

    def step_ok(self, t: float, h: float) -> None:
        status = self.do_step(t, h)
        assert status == OK, f"fmi2DoStep({t!r}, {h!r}) returned {status}; log: {self.log_text()}"

    def last_successful_time(self) -> float:
        return self.fmu.getRealStatus(fmi2LastSuccessfulTime)

    def terminated(self) -> bool:
        return self.fmu.getBooleanStatus(fmi2Terminated)

    def log_text(self) -> str:
        return " | ".join(f"[{s}:{c}] {m}" for (_, s, c, m) in self.messages[-8:])

    def free(self) -> None:
        if not self.freed:
            self.freed = True
            self.fmu.freeInstance()


class Unpacked:
    """An FMU extracted once per session, with its model description."""

    def __init__(self, model_id: str, path: Path, directory: Path):
        self.model_id = model_id
        self.path = path
        self.directory = directory
        self.model_description = read_model_description(str(directory))
        self.variables = {v.name: v for v in self.model_description.modelVariables}

    def start(self, name: str) -> float:
        v = self.variables[name]
        return float(v.start) if v.type == "Real" else int(v.start)


@pytest.fixture(scope="session")
def fmus(tmp_path_factory) -> dict[str, Unpacked]:
    """Every required FMU, extracted once (fails, never skips, when one is missing)."""
    out = {}
    for model_id in REQUIRED_FMUS:
        path = fmu_path(model_id)
        directory = Path(extract(str(path), unzipdir=str(tmp_path_factory.mktemp(model_id))))
        out[model_id] = Unpacked(model_id, path, directory)
    return out


@pytest.fixture
def instance(fmus):
    """Factory: instance("UnicyclePlant") -> a fresh, instantiated Instance, freed after the test
    (instance(..., model_exchange=True) for Model Exchange)."""
    made: list[Instance] = []
    counter = [0]

    def make(model_id: str, logging_on: bool = False, model_exchange: bool = False) -> Instance:
        counter[0] += 1
        inst = Instance(fmus[model_id], f"{model_id}_{counter[0]}", logging_on=logging_on,
                        model_exchange=model_exchange)
        made.append(inst)
        return inst

    yield make
    for inst in reversed(made):
        inst.free()
        _LOGS.pop(inst.env, None)


# --------------------------------------------------------------------------------------------
# The Rust side


STATE_NAMES = ("theta", "psi", "beta", "xi", "theta_dot", "psi_dot", "beta_dot", "xi_dot")


@pytest.fixture(scope="session")
def rust_open_loop():
    """Runs export/unicycle-plant/examples/open_loop.rs (built once) and returns its CSV rows as float lists."""
    build = subprocess.run(
        ["cargo", "build", "--release", "-q", "-p", "unicycle-plant", "--example", "open_loop"],
        cwd=REPO_ROOT,
        capture_output=True,
        text=True,
    )
    if build.returncode != 0:
        pytest.fail(f"cargo build of the open_loop example failed:\n{build.stderr}", pytrace=False)

    def run(**options) -> list[list[float]]:
        args = ["cargo", "run", "--release", "-q", "-p", "unicycle-plant", "--example", "open_loop", "--"]
        for key, value in options.items():
            args += ["--" + key.replace("_", "-"), repr(value)]
        res = subprocess.run(args, cwd=REPO_ROOT, capture_output=True, text=True)
        assert res.returncode == 0, f"{' '.join(args)} failed ({res.returncode}):\n{res.stderr}"
        lines = res.stdout.strip().splitlines()
        assert lines[0] == "time," + ",".join(STATE_NAMES), lines[0]
        return [[float(x) for x in line.split(",")] for line in lines[1:]]

    return run
