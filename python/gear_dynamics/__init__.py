"""gear_dynamics: gear-train and torque-vectoring-drive dynamics from Python.

The library of the `gearsim` command for Python (docs/python.md):

* :class:`Model` — a model file (JSON / TOML) or a dict; fields read and set by path
  (``model["simulation.end_time"] = 2.0``), ``validate()``, ``run()``;
* :class:`Result` — channels as read-only numpy arrays with units, ``to_pandas()``, events,
  statistics, provenance, ``write()`` (CSV / MAT as ``gearsim run`` writes them);
* :func:`laws` — the law catalogue (name, summary, default as a dict);
* :class:`Study` and :func:`sweep` — design studies, locally or on a
  ``dask.distributed.Client``; the table equals ``gearsim sweep``'s.

Errors: :class:`ModelError` (with ``file``, ``line``, ``column``, ``field``, ``message``),
:class:`SimulationError`, both :class:`GearDynamicsError`; ``OSError`` for files.
"""

from __future__ import annotations

import os
from typing import Any, Mapping, Union

from ._native import (
    GearDynamicsError,
    Model,
    ModelError,
    Result,
    SimulationError,
    Study,
    Table,
    __version__,
    laws,
)
from ._sweep import sweep

__all__ = [
    "GearDynamicsError",
    "Model",
    "ModelError",
    "Result",
    "SimulationError",
    "Study",
    "Table",
    "__version__",
    "laws",
    "load",
    "run",
    "sweep",
]


def load(model: Union[str, os.PathLike, Mapping[str, Any]]) -> Model:
    """A model from a file path (``.json`` / ``.toml``) or a dict of the model-file format.

    Raises :class:`ModelError` naming the file, line, column and field of what does not
    parse, ``FileNotFoundError`` for a missing file.
    """
    if isinstance(model, Mapping):
        return Model.from_dict(dict(model))
    return Model.read(os.fspath(model))


def run(model: Union[str, os.PathLike, Mapping[str, Any], Model]) -> Result:
    """Runs a model (a :class:`Model`, a path or a dict) and returns its :class:`Result`."""
    return (model if isinstance(model, Model) else load(model)).run()
