"""Design studies locally or on Dask's distributed scheduler (docs/python.md)."""

from __future__ import annotations

import os
import tempfile
from typing import Any, Optional, Union

from ._native import Study, Table


def _run_case(study: Study, case_id: str, quick: bool) -> str:
    """Runs one case on a worker; its result as JSON (the text of ``cases/<id>.json``)."""
    return study.run_case(case_id, quick)


def sweep(
    study: Union[str, os.PathLike, Study],
    client: Optional[Any] = None,
    out: Union[str, os.PathLike, None] = None,
    quick: bool = False,
) -> Table:
    """Runs the cases of a study and returns its table — the table ``gearsim sweep`` writes.

    ``study`` is a study file (or a :class:`Study`). Without ``client`` the cases run here,
    in parallel, exactly as ``gearsim sweep STUDY --out OUT`` runs them. With a
    ``dask.distributed.Client`` each case is a task on the cluster: the study travels as the
    texts of its two files (no shared file system needed), each result is written to
    ``out/cases/<id>.json`` as it arrives, and a case whose task fails (its worker raised or
    died) is recorded as failed with the reason, not raised. Either way the table, its
    ``table.csv`` and the study's figures are written to ``out`` (a temporary folder if
    None); cases already in ``out/cases/`` are not run again, so an interrupted sweep goes on
    where it stopped, and ``gearsim sweep merge`` joins such folders. ``quick`` runs every
    case to the study's ``quick_end_time``.
    """
    if not isinstance(study, Study):
        study = Study.read(os.fspath(study))
    if out is None:
        with tempfile.TemporaryDirectory(prefix="gear_dynamics_sweep_") as tmp:
            return _sweep_into(study, client, tmp, quick)
    return _sweep_into(study, client, os.fspath(out), quick)


def _sweep_into(study: Study, client: Optional[Any], out: str, quick: bool) -> Table:
    if client is not None:
        _run_on(client, study, out, quick)
    return study.run(out, quick)


def _run_on(client: Any, study: Study, out: str, quick: bool) -> None:
    """Runs the pending cases of ``study`` on the Dask ``client``, recording each result."""
    from dask.distributed import as_completed

    pending = study.pending(out)
    if not pending:
        return
    [shared] = client.scatter([study], broadcast=True, hash=False)
    futures = {
        client.submit(_run_case, shared, case_id, quick, pure=False): case_id
        for case_id in pending
    }
    try:
        for future in as_completed(futures):
            case_id = futures[future]
            try:
                result = future.result()
            except Exception as e:  # the task raised, or its worker died
                result = study.failed_case(case_id, f"on a Dask worker: {type(e).__name__}: {e}")
            study.record(out, result)
    finally:
        client.cancel(list(futures))
