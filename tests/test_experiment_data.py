"""experiments/paper.json is the one definition of experiments 5-1 and 5-2: the loader reads it
(and refuses a damaged file by key), and no source of the SSP writer, the scripts, the study or
the tests writes the experiments' numbers again (initial lean, gains, disturbance)."""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import pytest

from conftest import REPO_ROOT
from experiments import DATA, EXPERIMENTS, MODELS, PLANT, DataError, load

#: Where the experiments were once written out: every consumer of the data.
SOURCES = (
    [REPO_ROOT / "export" / "model-description" / "src" / "ssp", REPO_ROOT / "tools" / "fmu-pack" / "src"],
    [REPO_ROOT / "scripts", REPO_ROOT / "study", REPO_ROOT / "tests"],
)


def sources() -> list[Path]:
    rust, python = SOURCES
    files = [f for d in rust for f in d.rglob("*.rs")]
    files += [f for d in python for f in d.rglob("*.py")]
    return sorted(f for f in files if f.resolve() != Path(__file__).resolve())


def copies_of_the_numbers() -> list[re.Pattern]:
    """Patterns of the data's numbers written as code: a lean converted from a literal, a gain
    or disturbance given a literal value."""
    number = lambda x: re.escape(f"{x:g}") + r"(\.0*)?(_?f64)?\b"  # noqa: E731
    value = r"\W{1,6}(Value::\w+\()?"  # `"kp1": 81`, `kp1=81`, `("kp1", Value::Real(81.0)`
    out = []
    for e in EXPERIMENTS.values():
        out.append(re.compile(r"(radians|lean\w*)\(\s*" + number(e.lean_deg) + r"\s*\)"))
        out.append(re.compile(r"(?<![\w.])" + number(e.lean_deg) + r"\s*\.to_radians\(\)"))
        for name, v in e.gains.items():
            out.append(re.compile(rf"\b{name}\b" + value + number(v)))
        for name, v in e.plant.items():
            if name == "actuation":
                continue  # 1 and 2 are every open-loop test's switch
            if v == math.pi:
                out.append(re.compile(rf"\b{name}\b" + value + r"(std::f64::)?(math\.|consts::)?(pi|PI)\b"))
            out.append(re.compile(rf"\b{name}\b" + value + number(v)))
    return out


def test_the_numbers_are_written_only_in_the_data():
    patterns = copies_of_the_numbers()
    found = []
    for f in sources():
        for k, line in enumerate(f.read_text().splitlines(), 1):
            if any(p.search(line) for p in patterns):
                found.append(f"{f.relative_to(REPO_ROOT)}:{k}: {line.strip()}")
    assert not found, "experiment numbers outside experiments/paper.json:\n" + "\n".join(found)


def test_the_check_finds_a_copy(tmp_path):
    """The patterns match the ways the numbers used to be written."""
    patterns = copies_of_the_numbers()
    for line in ['b0 = repr(math.radians(22.5))', 'fl_plant.extend(lean(22.5));', '11f64.to_radians()',
                 '("d_omega", Value::Real(std::f64::consts::PI)),', '("d_amplitude", Value::Real(10.0)),',
                 '"FeedbackLinearization.kp1": "81"', '("gamma1", 1000.0)', 'Q22 = 398',
                 '"UnicyclePlant.d_omega": math.pi', 'd_amplitude=10']:
        assert any(p.search(line) for p in patterns), line


def test_the_data_as_loaded():
    assert PLANT == "UnicyclePlant"
    assert [m.equations for m in MODELS.values()] == [1, 2]
    assert list(EXPERIMENTS) == ["5-1", "5-2"]
    for e in EXPERIMENTS.values():
        assert e.step == 1e-3
        assert e.lean == math.radians(e.lean_deg)
        # The description states the lean the numbers give.
        assert f"initial lean {e.lean_deg:g} deg" in e.description, e.description
        values = e.plant_values(2)
        assert values["equations"] == 2 and values["beta"] == values["xi"] == e.lean
        assert list(e.controller_values(1))[-1] == "equations"
    assert EXPERIMENTS["5-2"].plant["d_omega"] == math.pi
    assert {e.stop for e in EXPERIMENTS.values()} == {5.0, 10.0}


@pytest.mark.parametrize("damage, message", [
    (lambda d: d.pop("step"), "the file has no 'step'"),
    (lambda d: d["experiments"][0].pop("gains"), "experiments[0] has no 'gains'"),
    (lambda d: d["experiments"][1]["plant"].update(d_omega="pi"), "experiments[1].plant.d_omega = 'pi' is not a number"),
    (lambda d: d["models"][0].update(equations="1"), "models[0].equations = '1' is not an integer"),
])
def test_a_damaged_file_is_refused_by_key(tmp_path, damage, message):
    d = json.loads(DATA.read_text())
    damage(d)
    path = tmp_path / "paper.json"
    path.write_text(json.dumps(d))
    with pytest.raises(DataError) as e:
        load(path)
    assert str(e.value) == f"{path}: {message}"


def test_a_file_that_is_not_json_is_refused(tmp_path):
    path = tmp_path / "paper.json"
    path.write_text("{")
    with pytest.raises(DataError, match=str(path)):
        load(path)
