"""Shared fixtures: the repository, the `gearsim` command to compare with, result CSVs."""

from __future__ import annotations

import csv
import os
import pathlib
import subprocess

import numpy as np
import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
DATA = pathlib.Path(__file__).resolve().parent / "data"


@pytest.fixture(scope="session")
def gearsim() -> str:
    """The `gearsim` command: `$GEARSIM` where it exists, else the workspace's debug build
    (built if needed)."""
    if os.path.isfile(os.environ.get("GEARSIM", "")):
        return os.environ["GEARSIM"]
    subprocess.run(["cargo", "build", "-q", "-p", "gearsim"], cwd=REPO, check=True)
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    return str(target / "debug" / "gearsim")


def read_csv(path: pathlib.Path) -> dict[str, np.ndarray]:
    """A result CSV: column name (unit stripped) → values, parsed as Python floats (exact for
    the shortest round-trip form gearsim writes)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names = [cell.split(" [")[0] for cell in rows[0]]
    values = np.array([[float(x) for x in r] for r in rows[1:]])
    return {name: values[:, i] for i, name in enumerate(names)}


def read_table(path: pathlib.Path) -> list[list[str]]:
    """A study table's rows (header first), cells as written."""
    with open(path, newline="") as f:
        return list(csv.reader(f))


def without_wall_time(rows: list[list[str]]) -> list[list[str]]:
    """The table without its `wall_time` column (the one value that differs between runs)."""
    k = rows[0].index("wall_time")
    return [r[:k] + r[k + 1 :] for r in rows]
