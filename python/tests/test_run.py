"""Runs from Python: bit for bit those of `gearsim run`; results, files, GIL and Ctrl-C."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import gear_dynamics as gd
from conftest import REPO, read_csv

MODELS = [
    "spur_pair_coulomb.json",
    "two_stage_planetary.toml",
    "backlash.json",
    "figures/nominal_driveshafts/din3990_backlash.json",  # Fig. 11's DIN 3990 car
]


@pytest.mark.parametrize("name", MODELS)
def test_channels_equal_gearsim_run_bit_for_bit(tmp_path, gearsim, name):
    path = REPO / "examples/models" / name
    subprocess.run([gearsim, "run", str(path), "--out", str(tmp_path)], check=True)
    stem = path.stem
    expected = read_csv(tmp_path / f"{stem}.csv")
    result = gd.load(path).run()
    assert np.array_equal(result.time, expected["time"])
    assert list(expected)[1:] == result.channels
    for channel in result.channels:
        assert np.array_equal(result[channel], expected[channel]), channel
    # The file written from Python is gearsim's, byte for byte; so is the provenance but
    # for the wall time.
    written = result.write(tmp_path / "py", stem)
    assert written.read_bytes() == (tmp_path / f"{stem}.csv").read_bytes()
    ours = json.loads((tmp_path / "py" / f"{stem}.provenance.json").read_text())
    theirs = json.loads((tmp_path / f"{stem}.provenance.json").read_text())
    for record in (ours, theirs):
        record.pop("wall_time")
    assert ours == theirs


def test_a_result_has_units_events_statistics_provenance_and_pandas(tmp_path):
    result = gd.load(REPO / "examples/models/spur_pair_coulomb.json").run()
    assert result.units["a.w"] == "rad/s" and result.unit("mesh.tau_a") == "N.m"
    assert "a.w" in result and "nothing" not in result
    with pytest.raises(KeyError, match="no channel `nothing`.*a.w"):
        result["nothing"]
    w = result["a.w"]
    assert w.dtype == np.float64 and w.shape == result.time.shape
    assert not w.flags.writeable
    # The description's break-away at 0.0419 s is a located event of the mesh.
    events = result.events
    assert events and {"time", "element", "mode"} == set(events[0])
    assert any(e["element"] == "mesh" and abs(e["time"] - 0.0419) < 1e-3 for e in events)
    assert result.statistics["steps"] > 0
    assert result.provenance["rows"] == len(result)
    assert result.provenance["model"]["simulation"]["end_time"] == 0.5
    df = result.to_pandas()
    assert df.index.name == "time" and list(df.columns) == result.channels
    assert np.array_equal(df["a.w"].to_numpy(), w)
    assert df.attrs["units"]["a.w"] == "rad/s"
    mat = result.write(tmp_path, "spur", format="mat")
    assert mat.suffix == ".mat" and mat.stat().st_size > 8 * len(result)
    with pytest.raises(ValueError, match="format `xls`"):
        result.write(tmp_path, "spur", format="xls")


def long_car() -> gd.Model:
    """The car with a 1000 s run: minutes of work, to be interrupted."""
    model = gd.load(REPO / "examples/models/tvd_car_fixed_eta.json")
    model["simulation.end_time"] = 1000.0
    return model


def test_the_gil_is_released_while_a_model_runs():
    model = long_car()
    model["simulation.end_time"] = 30.0
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.01)

    thread = threading.Thread(target=count)
    thread.start()
    started = time.monotonic()
    model.run()
    elapsed = time.monotonic() - started
    stop.set()
    thread.join()
    during = [t for t in ticks if started < t < started + elapsed]
    assert elapsed > 0.2
    # The counting thread ran throughout (at a fifth of its rate at least, on a busy machine).
    assert len(during) > 0.2 * elapsed / 0.01


def test_ctrl_c_stops_a_run_with_keyboard_interrupt():
    model = long_car()
    # Python's own Ctrl-C handler, also where the test runner was started with SIGINT ignored
    # (a background job of a script).
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    try:
        started = time.monotonic()
        timer.start()
        with pytest.raises(KeyboardInterrupt):
            model.run()
        assert time.monotonic() - started < 5.0
    finally:
        timer.cancel()
        signal.signal(signal.SIGINT, previous)
