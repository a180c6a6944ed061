"""Each .fmu carries its icon, FMI 2.0's optional `model.png` at the archive's root: the committed
drawing of its crate (export/<crate>/doc/model.png, made by scripts/icons.py), a PNG that names
its size in the header."""

from __future__ import annotations

import struct
import zipfile

from conftest import REPO_ROOT, REQUIRED_FMUS, fmu_path

CRATES = {"UnicyclePlant": "unicycle-plant", "FeedbackLinearization": "feedback-linearization",
          "AdaptiveFuzzy": "adaptive-fuzzy"}


def png_size(data: bytes) -> tuple[int, int]:
    assert data[:8] == b"\x89PNG\r\n\x1a\n", data[:8]
    length, kind = struct.unpack_from(">I4s", data, 8)
    assert kind == b"IHDR" and length == 13
    return struct.unpack_from(">II", data, 16)


def test_every_fmu_carries_its_icon():
    assert set(CRATES) == set(REQUIRED_FMUS)
    icons = {}
    for model_id in REQUIRED_FMUS:
        with zipfile.ZipFile(fmu_path(model_id)) as z:
            icon = z.read("model.png")
        committed = (REPO_ROOT / "export" / CRATES[model_id] / "doc" / "model.png").read_bytes()
        assert icon == committed, model_id
        assert png_size(icon) == (200, 200), model_id
        icons[model_id] = icon
    assert len(set(icons.values())) == 3, "each FMU has a drawing of its own"
