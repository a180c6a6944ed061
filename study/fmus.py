"""FMU files as a worker sees them, and the fmpy instances of the oracle loop (closed_loop.py).

An FMU handle never crosses a process: a task carries an `FmuRef` (the model identifier, the
SHA-256 of the archive and either a path every worker can read or the archive's bytes, which the
client scatters to the workers once), and each worker process extracts and instantiates the FMUs
itself, once, then reuses them with fmi2Reset between runs (the production loop's instances
are kept by rust_loop.py; `archive` gives both the checked .fmu file).
"""

from __future__ import annotations

import ctypes
import hashlib
import tempfile
import zipfile
from dataclasses import dataclass
from pathlib import Path

from fmpy import calloc, free, read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.logging import addLoggerProxy


@dataclass(frozen=True)
class FmuRef:
    model_id: str
    sha256: str
    path: str | None = None  # a path on a file system the workers share


def sha256_of(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def ref_for(path: Path) -> FmuRef:
    path = Path(path).resolve()
    return FmuRef(model_id=path.stem, sha256=sha256_of(path), path=str(path))


# --------------------------------------------------------------------------------------------
# Logging: one process-wide sink; a worker runs one closed loop at a time.

LOG: list[tuple[str, int, str, str]] = []


def _log(env, instance_name, status, category, message):
    LOG.append(((instance_name or b"").decode("utf-8", "replace"), int(status),
                (category or b"").decode("utf-8", "replace"),
                (message or b"").decode("utf-8", "replace")))


_LOGGER = fmi2CallbackLoggerTYPE(_log)
_CALLOC = fmi2CallbackAllocateMemoryTYPE(calloc)
_FREE = fmi2CallbackFreeMemoryTYPE(free)


class Slave:
    """One instantiated FMU with its value references by name and raw fmi2 functions (fmpy has
    set their ctypes signatures; calling them directly returns the status instead of raising)."""

    def __init__(self, directory: Path, instance_name: str):
        md = read_model_description(str(directory))
        self.model_id = md.coSimulation.modelIdentifier
        self.variables = {v.name: v for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=str(directory),
                             modelIdentifier=self.model_id, instanceName=instance_name)
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = _LOGGER
        self.callbacks.allocateMemory = _CALLOC
        self.callbacks.freeMemory = _FREE
        self.callbacks.componentEnvironment = None
        addLoggerProxy(ctypes.byref(self.callbacks))
        self.fmu.instantiate(callbacks=self.callbacks, loggingOn=False)
        self.c = self.fmu.component
        dll = self.fmu.dll
        self.set_real, self.get_real = dll.fmi2SetReal, dll.fmi2GetReal
        self.set_integer, self.set_boolean = dll.fmi2SetInteger, dll.fmi2SetBoolean
        self.do_step = dll.fmi2DoStep
        self.fresh = True

    def refs(self, names) -> ctypes.Array:
        return (ctypes.c_uint * len(names))(*[self.variables[n].valueReference for n in names])

    def type_of(self, name: str) -> str:
        return self.variables[name].type


def archive(model_id: str, data: bytes | None, path: str | None, sha: str) -> Path:
    """The .fmu file to load, after checking its hash (so a worker never runs an FMU other than
    the one the study was launched with): the shared path itself, or the scattered bytes written
    to a fresh temporary directory."""
    if data is None:
        if path is None or not Path(path).is_file():
            raise FileNotFoundError(f"{model_id}: {path} is not readable on this worker "
                                    "(use a shared path or --upload-fmus)")
        data = Path(path).read_bytes()
    got = hashlib.sha256(data).hexdigest()
    if got != sha:
        raise RuntimeError(f"{model_id}: the archive on this worker has SHA-256 {got[:12]}, "
                           f"the study was launched with {sha[:12]}")
    if path is not None:
        return Path(path)
    target = Path(tempfile.mkdtemp(prefix=f"study-{model_id}-"))
    out = target / f"{model_id}.fmu"
    out.write_bytes(data)
    return out


def extract(model_id: str, data: bytes | None, path: str | None, sha: str) -> Path:
    """Extract the checked archive into a fresh temporary directory (the fmpy oracle's loop)."""
    fmu = archive(model_id, data, path, sha)
    target = Path(tempfile.mkdtemp(prefix=f"study-{model_id}-"))
    with zipfile.ZipFile(fmu) as z:
        z.extractall(target / "unzipped")
    return target / "unzipped"


_SLAVES: dict[str, Slave] = {}


def slave(ref: FmuRef, data: bytes | None = None) -> Slave:
    """The process's instance of this FMU, created on first use."""
    key = ref.sha256
    s = _SLAVES.get(key)
    if s is None:
        directory = extract(ref.model_id, data, ref.path, ref.sha256)
        s = Slave(directory, ref.model_id)
        _SLAVES[key] = s
    return s


def drop(ref: FmuRef) -> None:
    """Forget an instance that could not be reset (the next run instantiates a new one)."""
    s = _SLAVES.pop(ref.sha256, None)
    if s is not None:
        try:
            s.fmu.freeInstance()
        except Exception:  # noqa: BLE001 - a broken instance is dropped either way
            pass
