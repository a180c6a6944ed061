"""fmpy's validator finds no problem in any FMU of target/fmu."""

import zipfile

import pytest
from fmpy.validation import validate_fmu

from conftest import REQUIRED_FMUS, all_fmu_paths


def test_required_fmus_present():
    names = {p.stem for p in all_fmu_paths()}
    assert set(REQUIRED_FMUS) <= names, names


@pytest.mark.parametrize("path", all_fmu_paths(), ids=lambda p: p.stem)
def test_validate(path):
    problems = validate_fmu(str(path))
    assert problems == [], f"{path.name}: {problems}"
    # The archive holds the binary where fmpy and every importer look for it.
    with zipfile.ZipFile(path) as z:
        names = z.namelist()
    assert "modelDescription.xml" in names
    assert f"binaries/linux64/{path.stem}.so" in names, names
