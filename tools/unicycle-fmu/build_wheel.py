"""Builds the Python wheel that carries the built FMUs and SSP files as package data:

    .venv/bin/python tools/unicycle-fmu/build_wheel.py [--out target/wheels]

It packs what `cargo run --release -p fmu-pack [-- --all-platforms]` wrote (target/fmu/*.fmu,
target/fmu/aarch64-linux-fmi2/*.fmu, target/fmu/fmi3/*.fmu, target/ssp/*.ssp) with the package `unicycle_fmu` beside this
file into target/wheels/unicycle_fmu-<version>-py3-none-any.whl. A wheel is a zip file with a
.dist-info folder (PEP 427, PEP 376's RECORD); it is written here directly, so the build needs no
build backend, and with fixed timestamps, so the same files give the same bytes.
"""

from __future__ import annotations

import argparse
import base64
import hashlib
import sys
import tomllib
import zipfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent.parent
NAME = "unicycle_fmu"
REQUIRED = ("UnicyclePlant", "FeedbackLinearization", "AdaptiveFuzzy")
SYSTEMS = ("5-1-printed", "5-1-consistent", "5-2-printed", "5-2-consistent")
EPOCH = (1980, 1, 1, 0, 0, 0)


def version() -> str:
    cargo = tomllib.loads((REPO / "Cargo.toml").read_text())
    return cargo["workspace"]["package"]["version"]


def contents(target: Path) -> list[tuple[str, Path]]:
    """(path inside the wheel, file on disk); fails naming the first missing file."""
    fmu_dir, ssp_dir = target / "fmu", target / "ssp"
    files = [(f"{NAME}/__init__.py", HERE / NAME / "__init__.py")]
    files += [(f"{NAME}/data/fmi2/{m}.fmu", fmu_dir / f"{m}.fmu") for m in REQUIRED]
    files += [(f"{NAME}/data/fmi2/aarch64-linux/{p.name}", p)
              for p in sorted((fmu_dir / "aarch64-linux-fmi2").glob("*.fmu"))]
    files += [(f"{NAME}/data/fmi3/{m}.fmu", fmu_dir / "fmi3" / f"{m}.fmu") for m in REQUIRED]
    files += [(f"{NAME}/data/ssp/{s}.ssp", ssp_dir / f"{s}.ssp") for s in SYSTEMS]
    for _, path in files:
        if not path.is_file():
            raise SystemExit(f"build_wheel: {path} is missing: run `cargo run --release -p fmu-pack` first")
    return files


def digest(data: bytes) -> str:
    return "sha256=" + base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()


def build(target: Path, out: Path) -> Path:
    v = version()
    info = f"{NAME}-{v}.dist-info"
    entries = [(name, path.read_bytes()) for name, path in contents(target)]
    readme = ("The electrical single-wheel robot of Fateh and Keighobadi as FMI 2.0 and FMI 3.0 FMUs "
              "(Model Exchange and co-simulation; "
              "plant, feedback-linearization and adaptive fuzzy controllers) and the paper's "
              "experiments as SSP files. `unicycle_fmu.fmu_paths()` and `unicycle_fmu.ssp_paths()` "
              "return their paths.\n")
    entries.append((f"{info}/METADATA", (
        "Metadata-Version: 2.1\n"
        f"Name: unicycle-fmu\nVersion: {v}\n"
        "Summary: FMUs and SSP files of the electrical single-wheel robot\n"
        "License: MIT OR Apache-2.0\nRequires-Python: >=3.9\n"
        "Description-Content-Type: text/markdown\n\n" + readme).encode()))
    entries.append((f"{info}/WHEEL", (
        "Wheel-Version: 1.0\nGenerator: unicycle-fmu build_wheel.py\n"
        "Root-Is-Purelib: true\nTag: py3-none-any\n").encode()))
    entries.append((f"{info}/top_level.txt", f"{NAME}\n".encode()))
    record = "".join(f"{name},{digest(data)},{len(data)}\n" for name, data in entries)
    record += f"{info}/RECORD,,\n"
    entries.append((f"{info}/RECORD", record.encode()))

    out.mkdir(parents=True, exist_ok=True)
    wheel = out / f"{NAME}-{v}-py3-none-any.whl"
    partial = wheel.with_suffix(".whl.partial")
    with zipfile.ZipFile(partial, "w", zipfile.ZIP_DEFLATED) as z:
        for name, data in entries:
            zi = zipfile.ZipInfo(name, EPOCH)
            zi.external_attr = 0o644 << 16
            # The .fmu and .ssp files are zip archives already: stored, not compressed again.
            zi.compress_type = zipfile.ZIP_STORED if name.endswith((".fmu", ".ssp")) else zipfile.ZIP_DEFLATED
            z.writestr(zi, data)
    partial.replace(wheel)
    return wheel


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--target", type=Path, default=REPO / "target", help="cargo's target folder [target]")
    p.add_argument("--out", type=Path, default=REPO / "target" / "wheels", help="where the wheel goes [target/wheels]")
    a = p.parse_args(argv)
    wheel = build(a.target, a.out)
    print(f"build_wheel: {wheel} ({wheel.stat().st_size} bytes)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
