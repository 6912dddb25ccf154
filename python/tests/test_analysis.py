"""Linear analysis from Python: modes and Bode of a flywheel on a torsion spring-damper."""

from __future__ import annotations

import math

import numpy as np
import pytest

import gear_dynamics as gd

J, K, C = 0.5, 2000.0, 10.0  # kg·m², N·m/rad, N·m·s/rad
FLYWHEEL = {
    "bodies": [
        {
            "name": "flywheel",
            "mass": 0.0,
            "inertia": J,
            "parent": "housing",
            "joint": {"joint": "revolute", "offset": [0.0, 0.0]},
        }
    ],
    "elements": [
        {
            "element": "rotational_spring_damper",
            "name": "spring",
            "a": "flywheel",
            "b": "housing",
            "stiffness": K,
            "damping": C,
        },
        {
            "element": "applied_torque",
            "name": "drive",
            "body": "flywheel",
            "torque": {"signal": "constant", "value": 0.0},
        },
    ],
    "simulation": {"end_time": 1.0},
}
OMEGA_N = math.sqrt(K / J)
ZETA = C / (2.0 * math.sqrt(K * J))


def test_the_mode_is_that_of_the_single_degree_of_freedom_oscillator():
    modes = gd.load(FLYWHEEL).modes()
    assert modes["time"] == 0.0
    [mode] = modes["modes"]
    assert mode["kind"] == "oscillatory"
    assert mode["natural_frequency"] == pytest.approx(OMEGA_N / (2 * math.pi), rel=1e-9)
    assert mode["damping_ratio"] == pytest.approx(ZETA, rel=1e-9)
    assert mode["kinetic_energy"] == [("flywheel", 1.0)]


def test_bode_has_the_static_gain_and_the_resonance_of_the_oscillator():
    f_n = OMEGA_N / (2 * math.pi)
    response = gd.load(FLYWHEEL).bode("drive.tau", "flywheel.phi", [1e-3, f_n])
    assert response["input"] == ("drive.tau", "N.m")
    assert response["output"] == ("flywheel.phi", "rad")
    assert isinstance(response["magnitude"], np.ndarray)
    # |G(0)| = 1/k; at ω_n, G = 1/(j c ω_n): magnitude 1/(c ω_n), phase −90°.
    assert response["magnitude"][0] == pytest.approx(1.0 / K, rel=1e-6)
    assert response["magnitude"][1] == pytest.approx(1.0 / (C * OMEGA_N), rel=1e-6)
    assert response["phase"][1] == pytest.approx(-90.0, abs=1e-4)


def test_an_unknown_input_raises_naming_it():
    with pytest.raises(gd.GearDynamicsError, match="unknown input `nothing`"):
        gd.load(FLYWHEEL).bode("nothing", "flywheel.phi", [1.0])
