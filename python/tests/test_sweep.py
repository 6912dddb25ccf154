"""Studies from Python, locally and on a Dask LocalCluster: the table of `gearsim sweep`."""

from __future__ import annotations

import os
import pickle
import signal
import subprocess
import threading

import pytest

import gear_dynamics as gd
from conftest import DATA, read_table, without_wall_time

STUDY = DATA / "spur_pair_map.json"


@pytest.fixture(scope="module")
def expected(tmp_path_factory, gearsim):
    """`gearsim sweep`'s table of the study, without the wall times."""
    out = tmp_path_factory.mktemp("gearsim")
    subprocess.run([gearsim, "sweep", str(STUDY), "--out", str(out)], check=True)
    return without_wall_time(read_table(out / "table.csv"))


def test_the_study_has_at_least_8_cases_and_failing_ones(expected):
    status = expected[0].index("status")
    rows = expected[1:]
    assert len(rows) == 12
    assert sum(r[status] == "failed" for r in rows) == 3
    assert sum(r[status] == "ok" for r in rows) == 9


def test_a_local_sweep_gives_the_table_of_gearsim_sweep(tmp_path, expected):
    table = gd.sweep(str(STUDY), out=tmp_path)
    assert without_wall_time(read_table(tmp_path / "table.csv")) == expected
    assert without_wall_time([table.columns] + table.rows) == expected
    assert (tmp_path / "table.csv").read_text() == table.csv()
    df = table.to_pandas()
    assert len(df) == 12 and df["case"].tolist() == [str(i) for i in range(12)]
    # Without an output folder the sweep works in a temporary one.
    table = gd.sweep(STUDY)
    assert without_wall_time([table.columns] + table.rows) == expected


def test_ctrl_c_stops_a_local_sweep_and_a_rerun_goes_on(tmp_path):
    study = DATA / "car_end_times.json"
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    # Ctrl-C while the first two cases run: they finish, no other starts.
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    try:
        timer.start()
        with pytest.raises(KeyboardInterrupt):
            gd.sweep(study, out=tmp_path)
    finally:
        timer.cancel()
        signal.signal(signal.SIGINT, previous)
    done = len(list((tmp_path / "cases").glob("*.json")))
    assert 0 < done < 8
    assert len(gd.Study.read(study).pending(tmp_path)) == 8 - done
    table = gd.sweep(study, out=tmp_path)
    assert len(table) == 8
    status = table.columns.index("status")
    assert all(row[status] == "ok" for row in table.rows)


def test_a_study_pickles_as_its_texts():
    study = gd.Study.read(STUDY)
    again = pickle.loads(pickle.dumps(study))
    assert again.ids == study.ids and again.name == study.name
    assert again.run_case("4") is not None


def test_a_bad_study_raises_with_file_line_and_field(tmp_path):
    path = tmp_path / "bad_study.json"
    text = STUDY.read_text().replace('"/elements/0/friction/mu"', '"/elements/0/friction/nu"')
    path.write_text(text.replace("../../../examples", str(DATA.parents[2] / "examples")))
    with pytest.raises(gd.ModelError) as e:
        gd.Study.read(path)
    assert e.value.file == str(path) and e.value.field == "axes[0].paths[0]"
    assert "/elements/0/friction/nu" in e.value.message


@pytest.fixture(scope="module")
def client():
    """A Dask cluster of 2 worker processes on loopback."""
    distributed = pytest.importorskip("dask.distributed")
    cluster = distributed.LocalCluster(
        n_workers=2,
        threads_per_worker=1,
        processes=True,
        host="127.0.0.1",
        dashboard_address=None,
    )
    client = distributed.Client(cluster)
    yield client
    client.close()
    cluster.close()


def test_a_sweep_on_dask_gives_the_table_of_gearsim_sweep(tmp_path, expected, client):
    assert len(client.scheduler_info()["workers"]) == 2
    table = gd.sweep(STUDY, client=client, out=tmp_path)
    assert without_wall_time([table.columns] + table.rows) == expected
    assert without_wall_time(read_table(tmp_path / "table.csv")) == expected
    # Each case's result is in its file, where a restarted sweep finds it.
    assert sorted(p.stem for p in (tmp_path / "cases").glob("*.json")) == sorted(
        gd.Study.read(STUDY).ids
    )


def test_a_case_whose_dask_task_fails_is_recorded_not_fatal(tmp_path, expected, client):
    def break_case_4():
        import gear_dynamics._sweep as sweep

        original = sweep._run_case

        def failing(study, case_id, quick):
            if case_id == "4":
                raise RuntimeError("the worker lost its disk")
            return original(study, case_id, quick)

        sweep._run_case = failing

    def repair():
        import importlib

        import gear_dynamics._sweep as sweep

        importlib.reload(sweep)

    client.run(break_case_4)
    try:
        table = gd.sweep(STUDY, client=client, out=tmp_path)
    finally:
        client.run(repair)
    rows = without_wall_time([table.columns] + table.rows)
    columns = rows[0]
    row = dict(zip(columns, rows[5]))
    assert row["case"] == "4" and row["status"] == "failed" and row["class"] == "failed"
    assert "the worker lost its disk" in row["error"]
    assert row["speed"] == "" and row["mu"] == "0.05" and row["load"] == "10"
    assert [r for k, r in enumerate(rows) if k != 5] == [
        r for k, r in enumerate(expected) if k != 5
    ]
