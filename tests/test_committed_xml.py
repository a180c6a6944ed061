"""The committed export/model-description/<id>.xml is byte for byte the modelDescription.xml inside
each built FMU. The packer writes the XML that the FMU crate's `*-describe` program prints from
the same declarations as the library (tools/fmu-pack/src/describe.rs), so this catches a committed file
that lags behind the code, or FMUs built from another tree than the one checked out."""

import zipfile

import pytest

from conftest import MODEL_DESCRIPTION_DIR, all_fmu_paths


@pytest.mark.parametrize("path", all_fmu_paths(), ids=lambda p: p.stem)
def test_committed_xml_equals_packed_xml(path):
    committed = MODEL_DESCRIPTION_DIR / f"{path.stem}.xml"
    assert committed.is_file(), f"{committed} is missing for {path.name}"
    with zipfile.ZipFile(path) as z:
        packed = z.read("modelDescription.xml")
    expected = committed.read_bytes()
    if packed != expected:
        a, b = expected.decode(errors="replace").splitlines(), packed.decode(errors="replace").splitlines()
        line = next((i for i, (x, y) in enumerate(zip(a, b)) if x != y), min(len(a), len(b)))
        pytest.fail(
            f"{committed} differs from {path.name}!modelDescription.xml at line {line + 1}:\n"
            f"  committed: {a[line] if line < len(a) else '<end>'}\n"
            f"  packed:    {b[line] if line < len(b) else '<end>'}"
        )
    assert len(packed) > 1000
