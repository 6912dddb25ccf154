"""Shared fixtures of the FMU tests: `gearsim`, the FMUs it exports, result CSVs."""

from __future__ import annotations

import csv
import os
import pathlib
import subprocess

import numpy as np
import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
MODELS = REPO / "examples" / "models" / "fmu"


@pytest.fixture(scope="session")
def gearsim() -> str:
    """`$GEARSIM` where it exists, else the workspace's debug build (with the FMU binary
    beside it, built if needed)."""
    if os.path.isfile(os.environ.get("GEARSIM", "")):
        return os.environ["GEARSIM"]
    subprocess.run(
        ["cargo", "build", "-q", "-p", "gearsim", "-p", "gearsim-fmu"], cwd=REPO, check=True
    )
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    return str(target / "debug" / "gearsim")


@pytest.fixture(scope="session")
def fmus(gearsim, tmp_path_factory) -> dict[str, pathlib.Path]:
    """The FMU of every FMU-ready model file (examples/models/fmu/), by file stem."""
    out = tmp_path_factory.mktemp("fmus")
    made = {}
    for model in sorted(MODELS.glob("*.json")):
        fmu = out / f"{model.stem}.fmu"
        subprocess.run([gearsim, "fmu", str(model), "--out", str(fmu)], check=True)
        made[model.stem] = fmu
    return made


def read_csv(path: pathlib.Path) -> dict[str, np.ndarray]:
    """A result CSV: column name (unit stripped) → values."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names = [cell.split(" [")[0] for cell in rows[0]]
    values = np.array([[float(x) for x in r] for r in rows[1:]])
    return {name: values[:, i] for i, name in enumerate(names)}
