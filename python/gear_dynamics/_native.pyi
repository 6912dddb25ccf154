"""Type hints of gear_dynamics' native module (the classes gear_dynamics re-exports)."""

from __future__ import annotations

import os
import pathlib
from typing import Any, Literal, Sequence

import numpy as np
import numpy.typing as npt

__version__: str

class GearDynamicsError(Exception):
    """The base of every gear_dynamics error."""

class ModelError(GearDynamicsError):
    """A model or study file that does not parse or describes no valid model, an unknown law
    or channel; ``file``, ``line``, ``column`` and ``field`` say where (None if unplaced)."""

    file: str | None
    line: int | None
    column: int | None
    field: str | None
    message: str

class SimulationError(GearDynamicsError):
    """A simulation that fails."""

class Model:
    """A model (docs/scenarios.md); fields by JSON pointer or dotted path."""

    @staticmethod
    def read(path: str | os.PathLike[str]) -> Model:
        """Reads a ``.json`` or ``.toml`` model file."""
    @staticmethod
    def from_dict(data: dict[str, Any], name: str = "<dict>") -> Model:
        """A model from a dict of the model-file format."""
    @staticmethod
    def from_text(text: str, format: Literal["json", "toml"] = "json", name: str = "<text>") -> Model:
        """A model from the text of a model file."""
    @property
    def name(self) -> str:
        """The name errors give."""
    @property
    def text(self) -> str:
        """The text the model was parsed from (the lines errors name)."""
    def to_dict(self) -> dict[str, Any]:
        """The model as a dict (``from_dict`` reads it back)."""
    def resolved(self) -> dict[str, Any]:
        """The model with every default written out."""
    def get(self, path: str) -> Any:
        """The value at ``path``; ``KeyError`` if there is no such field."""
    def set(self, path: str, value: Any) -> None:
        """Sets the field at ``path``; ``ModelError`` if the value does not fit."""
    def __getitem__(self, path: str) -> Any: ...
    def __setitem__(self, path: str, value: Any) -> None: ...
    def copy(self) -> Model:
        """A copy."""
    def __copy__(self) -> Model: ...
    def __deepcopy__(self, memo: Any) -> Model: ...
    def validate(self) -> None:
        """Builds the model; ``ModelError`` names the file, line, column and field."""
    def channels(self) -> list[tuple[str, str]]:
        """The channels the model records, ``(name, unit)``."""
    def run(self) -> Result:
        """Simulates the model (GIL released; Ctrl-C raises ``KeyboardInterrupt``)."""
    def modes(self, at: float = 0.0, rigid_below: float = 1e-3) -> dict[str, Any]:
        """The modes linearised at time ``at``: ``{"time", "modes": [{"kind",
        "natural_frequency", "damping_ratio", …}]}``."""
    def bode(
        self, input: str, output: str, frequencies: Sequence[float], at: float = 0.0
    ) -> dict[str, Any]:
        """The frequency response from an element input to a channel: ``{"input", "output",
        "frequency", "magnitude", "phase"}`` (numpy arrays; Hz, output/input unit, degrees)."""
    def campbell(
        self,
        channel: str,
        speeds: Sequence[float],
        max_frequency: float = 200.0,
        max_damping: float = 0.3,
        rigid_below: float = 1e-3,
    ) -> dict[str, Any]:
        """The Campbell diagram along the run: ``{"channel", "speeds", "times", "modes",
        "orders", "crossings"}`` (modes and orders in Hz at the times ``channel`` reaches
        ``speeds``; crossings of the modes damped less than ``max_damping``)."""
    def save(self, path: str | os.PathLike[str]) -> None:
        """Writes the model as a JSON model file."""

class Result:
    """A run: channels as read-only numpy arrays with units, events, statistics,
    provenance."""

    @property
    def time(self) -> npt.NDArray[np.float64]:
        """Time of each row, s."""
    @property
    def channels(self) -> list[str]:
        """Channel names in the run's order."""
    @property
    def units(self) -> dict[str, str]:
        """Unit of each channel."""
    def __getitem__(self, name: str) -> npt.NDArray[np.float64]: ...
    def __contains__(self, name: str) -> bool: ...
    def __len__(self) -> int: ...
    def unit(self, name: str) -> str:
        """The unit of channel ``name``."""
    @property
    def events(self) -> list[dict[str, Any]]:
        """Located events: ``{"time", "element", "mode"}``."""
    @property
    def statistics(self) -> dict[str, Any]:
        """The solver's work."""
    @property
    def provenance(self) -> dict[str, Any]:
        """What produced the result (the resolved model, crate versions, wall time)."""
    def to_pandas(self) -> Any:
        """A pandas DataFrame indexed by time; units in ``df.attrs["units"]``."""
    def write(
        self,
        dir: str | os.PathLike[str],
        stem: str = "result",
        format: Literal["csv", "mat"] = "csv",
    ) -> pathlib.Path:
        """Writes ``dir/<stem>.csv`` (+ provenance sidecar) or ``dir/<stem>.mat``; the path."""

class Study:
    """A design study (docs/sweeps.md); pickles as the texts of its two files."""

    @staticmethod
    def read(path: str | os.PathLike[str]) -> Study:
        """Reads a study file and its base model."""
    @property
    def name(self) -> str:
        """The study file as given."""
    @property
    def ids(self) -> list[str]:
        """Case ids, then baseline ids."""
    def __len__(self) -> int: ...
    def pending(self, out: str | os.PathLike[str]) -> list[str]:
        """Ids not yet in ``out/cases/``."""
    def run_case(self, id: str, quick: bool = False) -> str:
        """Runs one case; its result as JSON."""
    def failed_case(self, id: str, error: str) -> str:
        """The result (JSON) of a case that could not be run."""
    def record(self, out: str | os.PathLike[str], result: str) -> None:
        """Writes a case's result to ``out/cases/<id>.json``."""
    def run(self, out: str | os.PathLike[str], quick: bool = False) -> Table:
        """Runs the pending cases as ``gearsim sweep`` does; writes the table."""

class Table:
    """A study's table, cells as ``table.csv`` has them."""

    @property
    def columns(self) -> list[str]:
        """Column names."""
    @property
    def rows(self) -> list[list[str]]:
        """The rows, cells as text."""
    def __len__(self) -> int: ...
    def csv(self) -> str:
        """The table as CSV text (``table.csv``)."""
    def to_pandas(self) -> Any:
        """The table as a pandas DataFrame."""

def laws(kind: Literal["friction", "stiffness", "forcing", "tyre"] | None = None) -> list[dict[str, Any]]:
    """The law catalogue: ``{"kind", "name", "summary", "default"}`` per law."""

def _study_from_sources(
    name: str, text: str, format: str, base_name: str, base_text: str, base_format: str
) -> Study: ...
