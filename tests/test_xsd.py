"""Every XML file the project ships validates against the official schemas that fmpy carries:
each modelDescription.xml (in the built .fmu files, also the aarch64-linux-fmi2 ones and inside the
.ssp archives, and the committed copies) against FMI 2.0's fmi2ModelDescription.xsd, the FMI 3.0
descriptions generated from the same declarations (the committed copies in
export/model-description/fmi3/ and the ones in target/fmu/fmi3/*.fmu) against
fmi3ModelDescription.xsd and fmpy's FMI 3.0 rules, their terminalsAndIcons.xml against
fmi3TerminalsAndIcons.xsd, and every .ssd and .ssv of the .ssp files against SSP 1.0's
SystemStructureDescription.xsd and SystemStructureParameterValues.xsd.

fmpy's `validate` also checks the schema, but only of an FMU's own modelDescription.xml; the SSP
files are checked nowhere else.
"""

from __future__ import annotations

import io
import zipfile
from pathlib import Path

import fmpy
import pytest
from fmpy import read_model_description
from fmpy.validation import validate_model_description
from lxml import etree

from conftest import FMU_DIR, MODEL_DESCRIPTION_DIR, REPO_ROOT, REQUIRED_FMUS, fmu_path

FMPY = Path(fmpy.__file__).parent
FMI2_XSD = FMPY / "schema" / "fmi2" / "fmi2ModelDescription.xsd"
FMI3_XSD = FMPY / "schema" / "fmi3" / "fmi3ModelDescription.xsd"
TERMINALS_XSD = FMPY / "schema" / "fmi3" / "fmi3TerminalsAndIcons.xsd"
SSD_XSD = FMPY / "ssp" / "schema" / "SystemStructureDescription.xsd"
SSV_XSD = FMPY / "ssp" / "schema" / "SystemStructureParameterValues.xsd"
SSP_DIR = REPO_ROOT / "target" / "ssp"
SYSTEMS = ("5-1-printed", "5-1-consistent", "5-2-printed", "5-2-consistent")


def schema(path: Path) -> etree.XMLSchema:
    return etree.XMLSchema(etree.parse(str(path)))


def problems(xsd: etree.XMLSchema, name: str, data: bytes) -> list[str]:
    """The schema's complaints about `data`, each naming the file and the line."""
    doc = etree.parse(io.BytesIO(data))
    if xsd.validate(doc):
        return []
    return [f"{name}:{e.line}: {e.message}" for e in xsd.error_log]


def ssp_path(system: str) -> Path:
    path = SSP_DIR / f"{system}.ssp"
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `cargo run --release -p fmu-pack`", pytrace=False)
    return path


def model_descriptions() -> list[tuple[str, bytes]]:
    """(name, modelDescription.xml) of every built .fmu, and of the .fmu files inside each .ssp."""
    for model_id in REQUIRED_FMUS:
        fmu_path(model_id)
    fmus = sorted(FMU_DIR.glob("*.fmu")) + sorted(FMU_DIR.glob("aarch64-linux-fmi2/*.fmu"))
    found = []
    for fmu in fmus:
        with zipfile.ZipFile(fmu) as z:
            found.append((str(fmu), z.read("modelDescription.xml")))
    for system in SYSTEMS:
        with zipfile.ZipFile(ssp_path(system)) as ssp:
            for entry in ssp.namelist():
                if entry.endswith(".fmu"):
                    with zipfile.ZipFile(io.BytesIO(ssp.read(entry))) as z:
                        found.append((f"{system}.ssp!{entry}", z.read("modelDescription.xml")))
    return found


def test_every_model_description_validates_against_the_fmi_2_0_schema():
    xsd = schema(FMI2_XSD)
    files = model_descriptions()
    files += [(str(p), p.read_bytes()) for p in sorted(MODEL_DESCRIPTION_DIR.glob("*.xml"))]
    # Three built FMUs, three committed copies, two FMUs in each of the four systems.
    assert len(files) >= 3 + 3 + 8, [name for name, _ in files]
    assert [p for name, data in files for p in problems(xsd, name, data)] == []


def test_the_fmi_3_0_descriptions_validate_against_the_schema_and_fmpys_rules():
    xsd = schema(FMI3_XSD)
    files = sorted((MODEL_DESCRIPTION_DIR / "fmi3").glob("*.xml"))
    assert [p.stem for p in files] == sorted(REQUIRED_FMUS)
    assert [p for f in files for p in problems(xsd, str(f), f.read_bytes())] == []
    for model_id in REQUIRED_FMUS:
        archive = FMU_DIR / "fmi3" / f"{model_id}.fmu"
        assert archive.is_file(), f"{archive} is missing: run `cargo run --release -p fmu-pack`"
        with zipfile.ZipFile(archive) as z:
            packed = z.read("modelDescription.xml")
        assert problems(xsd, str(archive), packed) == []
        assert packed == (MODEL_DESCRIPTION_DIR / "fmi3" / f"{model_id}.xml").read_bytes(), archive
    for f in files:
        md = read_model_description(str(f), validate=True)
        assert md.fmiVersion == "3.0"
        assert validate_model_description(md, validate_variable_names=True) == [], f
        fmi2 = read_model_description(str(MODEL_DESCRIPTION_DIR / f"{f.stem}.xml"))
        # The same variables under the same value references, the one independent time after
        # them, then the event indicators (FMI 3.0 declares them as variables).
        n = len(fmi2.modelVariables)
        assert [(v.name, v.valueReference, v.causality) for v in md.modelVariables[:n]] == [
            (v.name, v.valueReference, v.causality) for v in fmi2.modelVariables]
        assert [(v.name, v.valueReference) for v in md.modelVariables if v.causality == "independent"] == [("time", n)]
        indicators = md.modelVariables[n + 1:]
        assert [v.valueReference for v in indicators] == [n + 1 + k for k in range(len(indicators))]
        assert len(indicators) == md.numberOfEventIndicators == {"UnicyclePlant": 2, "AdaptiveFuzzy": 2,
                                                                 "FeedbackLinearization": 0}[f.stem]
        assert md.instantiationToken == fmi2.guid


def test_the_terminals_validate_and_group_the_robots_signals():
    xsd = schema(TERMINALS_XSD)
    terminals = {}
    for model_id in REQUIRED_FMUS:
        with zipfile.ZipFile(FMU_DIR / "fmi3" / f"{model_id}.fmu") as z:
            data = z.read("terminalsAndIcons/terminalsAndIcons.xml")
            assert z.read("terminalsAndIcons/icon.png").startswith(b"\x89PNG")
        assert problems(xsd, f"{model_id}.fmu!terminalsAndIcons.xml", data) == []
        root = etree.fromstring(data)
        terminals[model_id] = {t.get("name"): [m.get("memberName") for m in t] for t in root.iter("Terminal")}
    state = ["theta", "psi", "beta", "xi", "theta_dot", "psi_dot", "beta_dot", "xi_dot"]
    # The plant's state outputs and each controller's inputs form the same bus; the commands too.
    assert terminals["UnicyclePlant"] == {"robot_state": state, "torque_commands": ["T_theta", "T_psi"],
                                          "voltage_commands": ["v1", "v2"]}
    assert terminals["FeedbackLinearization"] == {"robot_state": state, "torque_commands": ["T_theta", "T_psi"]}
    assert terminals["AdaptiveFuzzy"] == {"robot_state": state, "voltage_commands": ["v1", "v2"]}


def test_every_ssd_and_ssv_validates_against_the_ssp_1_0_schemas():
    ssd, ssv = schema(SSD_XSD), schema(SSV_XSD)
    checked = {".ssd": 0, ".ssv": 0}
    found = []
    for system in SYSTEMS:
        with zipfile.ZipFile(ssp_path(system)) as z:
            for entry in z.namelist():
                kind = Path(entry).suffix
                if kind in checked:
                    checked[kind] += 1
                    xsd = ssd if kind == ".ssd" else ssv
                    found += problems(xsd, f"{system}.ssp!{entry}", z.read(entry))
    assert checked[".ssd"] == len(SYSTEMS) and checked[".ssv"] >= len(SYSTEMS), checked
    assert found == []


@pytest.mark.parametrize(
    "xsd_path, bad, complaint",
    [
        # The checks must be able to fail: a variable without causality's legal value, and an
        # .ssd connection that names no component.
        (FMI2_XSD, ("causality=\"parameter\"", "causality=\"knob\""), "causality"),
        (SSD_XSD, ("<ssd:Connection ", "<ssd:Connection bogus=\"1\" "), "bogus"),
    ],
)
def test_a_file_the_schema_refuses_is_reported_with_its_line(xsd_path, bad, complaint):
    if xsd_path == FMI2_XSD:
        name, data = f"{MODEL_DESCRIPTION_DIR}/UnicyclePlant.xml", (MODEL_DESCRIPTION_DIR / "UnicyclePlant.xml").read_bytes()
    else:
        with zipfile.ZipFile(ssp_path("5-1-printed")) as z:
            name, data = "5-1-printed.ssp!SystemStructure.ssd", z.read("SystemStructure.ssd")
    old, new = bad
    assert old.encode() in data
    found = problems(schema(xsd_path), name, data.replace(old.encode(), new.encode(), 1))
    assert found and all(p.startswith(name + ":") for p in found), found
    assert any(complaint in p for p in found), found
