"""The unicycle-fmu FMUs and SSP files, installed as package data.

    pip install unicycle_fmu-*.whl
    >>> import unicycle_fmu
    >>> unicycle_fmu.fmu_paths()["UnicyclePlant"]     # FMI 2.0, every platform
    >>> unicycle_fmu.fmu_paths(version=3)["UnicyclePlant"]   # FMI 3.0, the same libraries
    >>> unicycle_fmu.ssp_paths()["5-1-printed"]       # experiment 5-1 as an SSP 1.0 system
"""

from __future__ import annotations

from pathlib import Path

__all__ = ["fmu_paths", "ssp_paths", "DATA"]

#: Where the wheel put the files.
DATA = Path(__file__).resolve().parent / "data"


def _files(folder: Path, suffix: str) -> dict[str, Path]:
    found = {p.stem: p for p in sorted(folder.glob(f"*{suffix}"))}
    if not found:
        raise FileNotFoundError(f"{folder}: no {suffix} files; the unicycle_fmu installation is incomplete")
    return found


def fmu_paths(platform: str | None = None, version: int = 2) -> dict[str, Path]:
    """modelIdentifier -> path of its FMI 2.0 .fmu (`version=3`: its FMI 3.0 .fmu, whose
    binaries/<arch>-<os> folders name every platform). `platform="aarch64-linux"` gives the FMI 2.0
    variant whose binaries/linux64 holds the aarch64 library, for FMI 2.0 importers on aarch64
    Linux."""
    if version not in (2, 3):
        raise ValueError(f"version={version!r}: the archives are FMI 2.0 (2) or FMI 3.0 (3)")
    if version == 3:
        if platform is not None:
            raise ValueError(f"platform={platform!r}: the FMI 3.0 archives need no variant")
        return _files(DATA / "fmi3", ".fmu")
    if platform is None:
        return _files(DATA / "fmi2", ".fmu")
    if platform == "aarch64-linux":
        return _files(DATA / "fmi2" / "aarch64-linux", ".fmu")
    raise ValueError(f"platform={platform!r}: the archives carry every platform; only 'aarch64-linux' has a variant")


def ssp_paths() -> dict[str, Path]:
    """System name (e.g. '5-1-printed') -> path of its .ssp file."""
    return _files(DATA / "ssp", ".ssp")
