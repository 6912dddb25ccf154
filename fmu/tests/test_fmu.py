"""The exported FMUs in a real importer, FMPy (docs/fmu.md): validation, the same outputs as
`gearsim run`, closed-loop torque vectoring at a 1 ms communication step, rollback with
get/set FMU state, a refused parameter value."""

from __future__ import annotations

import json
import subprocess

import numpy as np
import pytest
from fmpy import calloc, extract, free, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.validation import validate_fmu

from conftest import MODELS, read_csv


class Slave:
    """An instantiated Co-Simulation FMU (FMPy's FMU2Slave) whose log messages are kept."""

    def __init__(self, fmu, tmp_path, logging=True):
        self.md = read_model_description(str(fmu))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.messages: list[str] = []

        def log(_env, _name, status, category, message):
            self.messages.append(f"{status} {category.decode()}: {message.decode()}")

        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(log)
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        unzipped = extract(str(fmu), unzipdir=str(tmp_path / fmu.stem))
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=unzipped,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName="test",
        )
        self.fmu.instantiate(callbacks=self.callbacks, loggingOn=logging)

    def start(self):
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def get(self, *names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def set(self, name, value):
        self.fmu.setReal([self.vr[name]], [value])

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


@pytest.mark.parametrize("name", ["spur_gear", "tvd_rig", "tvd_car"])
def test_fmpy_validates(fmus, name):
    assert validate_fmu(str(fmus[name])) == []


def relative_deviations(fmu, model, gearsim, tmp_path):
    """FMPy's simulation of `fmu` (inputs 0: the file's own signals) against `gearsim run`
    of `model` at FMPy's communication points (the file's output interval): per output, the
    largest |FMU − run| relative to that output's largest magnitude."""
    spec = json.loads(model.read_text())
    end = spec["simulation"]["end_time"]
    dt = spec["simulation"]["output_interval"]
    result = simulate_fmu(str(fmu), stop_time=end, output_interval=dt)
    subprocess.run([gearsim, "run", str(model), "--out", str(tmp_path)], check=True)
    run = read_csv(tmp_path / f"{model.stem}.csv")
    # gearsim writes a row before and after each event: keep the last row at each time.
    times, last = np.unique(run["time"][::-1], return_index=True)
    last = len(run["time"]) - 1 - last
    index = np.searchsorted(times, result["time"])
    assert len(result["time"]) == round(end / dt) + 1
    assert np.allclose(times[index], result["time"], rtol=0, atol=1e-12)
    deviations = {}
    for name in spec["fmu"]["outputs"]:
        expected = run[name][last[index]]
        scale = np.max(np.abs(expected))
        deviations[name] = float(np.max(np.abs(result[name] - expected)) / scale)
    print(f"\n{model.stem}: FMU vs gearsim run, largest deviation / largest value:")
    for name, d in deviations.items():
        print(f"  {name:26s} {d:.2e}")
    return deviations


def test_spur_pair_equals_gearsim_run(fmus, gearsim, tmp_path):
    """The spur pair (rtol 1e-8): every output within 1e-9 of `gearsim run` — the FMU's
    integrator lives from one doStep to the next, so it takes the run's steps (measured:
    0 deviation, bit for bit)."""
    d = relative_deviations(fmus["spur_gear"], MODELS / "spur_gear.json", gearsim, tmp_path)
    assert max(d.values()) < 1e-9


def test_tvd_rig_equals_gearsim_run(fmus, gearsim, tmp_path):
    """The TVD rig (rtol 1e-6, *Fixed eta* with its power-flow events, some 2 000 in 3 s):
    every output within 1e-9 of `gearsim run` — the same steps and events (measured: speeds
    ≤ 3e-17, torques ≤ 1.3e-13 of their largest values)."""
    d = relative_deviations(fmus["tvd_rig"], MODELS / "tvd_rig.json", gearsim, tmp_path)
    assert max(d.values()) < 1e-9


def test_closed_loop_torque_vectoring(fmus, tmp_path):
    """FMPy's side runs a P controller at a 1 ms communication step: the differential
    motor's torque command u = T_ref / k_TV + K_p (T_ref − ΔT) makes the wheel torque
    difference ΔT = T_rr − T_rl follow a 20 N·m step of its reference at 0.2 s (k_TV = 2.8,
    the drive's torque amplification; K_p = 0.5)."""
    s = Slave(fmus["tvd_car"], tmp_path, logging=False)
    s.start()
    k_tv, k_p, dt = 2.8, 0.5, 1e-3
    reference = lambda t: 0.0 if t < 0.2 else 20.0  # noqa: E731
    rows = []
    for n in range(1000):
        t = n * dt
        left, right = s.get("driveshaft_rl.tau", "driveshaft_rr.tau")
        r = reference(t)
        s.set("diff_motor.tau_ref", r / k_tv + k_p * (r - (right - left)))
        s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=dt)
        left, right = s.get("driveshaft_rl.tau", "driveshaft_rr.tau")
        rows.append((t + dt, reference(t + dt), right - left))
    s.close()
    time, ref, dT = np.array(rows).T
    settled = time > 0.5
    error = ref[settled] - dT[settled]
    print(
        f"\nclosed loop: ΔT over 0.5–1 s {dT[settled].mean():.3f} N·m (reference 20), "
        f"mean error {error.mean():.3f}, RMS {np.sqrt(np.mean(error**2)):.3f}, "
        f"largest {np.max(np.abs(error)):.3f} N·m"
    )
    assert np.max(np.abs(error)) < 1.0
    before = time < 0.2
    assert np.max(np.abs(dT[before])) < 0.5


def test_rollback_repeats_bit_for_bit(fmus, tmp_path):
    """fmi2GetFMUstate before the differential motor's step at 2 s, ten steps across it
    (its events inside), fmi2SetFMUstate, the same ten steps: the same outputs, bit for bit."""
    s = Slave(fmus["tvd_rig"], tmp_path)
    s.start()
    outputs = [v.name for v in s.md.modelVariables if v.causality == "output"]
    dt, t = 1e-3, 0.0
    s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1.995)
    t = 1.995
    state = s.fmu.getFMUstate()

    def ten_steps():
        values = []
        for n in range(10):
            s.fmu.doStep(currentCommunicationPoint=t + n * dt, communicationStepSize=dt)
            values.append(s.get(*outputs))
        return np.array(values)

    first = ten_steps()
    s.fmu.setFMUstate(state)
    second = ten_steps()
    s.fmu.freeFMUstate(state)
    assert any("logEvents" in m for m in s.messages), "no event inside the ten steps"
    s.close()
    assert np.array_equal(first, second)
    assert not np.array_equal(first[0], first[-1])


def test_bad_parameter_is_refused_by_name(fmus, tmp_path):
    """A negative driveshaft stiffness set through fmi2SetReal: fmi2Error, a log message
    naming the parameter, the old value kept and the FMU still usable."""
    s = Slave(fmus["tvd_car"], tmp_path)
    with pytest.raises(FMICallException) as refused:
        s.set("driveshaft_stiffness", -1.0)
    assert refused.value.status == 3  # fmi2Error
    errors = [m for m in s.messages if "logStatusError" in m]
    assert errors and "driveshaft_stiffness" in errors[-1], s.messages
    print(f"\nthe FMU's log: {errors[-1]}")
    assert s.get("driveshaft_stiffness") == [1.0e4]
    s.set("driveshaft_stiffness", 2.0e4)
    s.start()
    s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)
    s.close()
