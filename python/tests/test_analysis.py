"""Linear analysis from Python: modes and Bode of a flywheel on a torsion spring-damper, the
Campbell diagram of a spur pair run up through its mesh order."""

from __future__ import annotations

import math

import numpy as np
import pytest

import gear_dynamics as gd
from conftest import REPO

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


def spur_pair_run_up() -> gd.Model:
    """The PlanarMechanics spur pair (100 : 100 teeth, base radius cos 20° m) with a soft,
    lightly damped mesh, gearA run up at 4 rad/s² by its prescribed speed, gearB free."""
    model = gd.load(REPO / "examples/models/spur_gear.json")
    model["bodies[0].motion[0].signal"] = {"signal": "ramp", "height": 40.0, "duration": 10.0}
    model["bodies[1].initial_speed"] = [0.0]
    model["elements[0].stiffness.stiffness_per_width"] = 5e3
    model["elements[0].stiffness.damping_per_width"] = 1.0
    model["elements[1].torque.value"] = 0.0
    return model


def test_campbell_crosses_the_mesh_order_where_z_omega_meets_the_mesh_mode():
    # gearA's speed is prescribed, so the one mode is gearB's on the mesh spring:
    # ω² = k r_b² / J_B, k = stiffness per width × face width. The mesh order is z Ω / 2π.
    k, r_b, j_b, teeth = 5e3 * 0.02, math.cos(math.radians(20.0)), 1e-3, 100
    f_mode = math.sqrt(k * r_b**2 / j_b) / (2 * math.pi)
    speeds = [1.0 + 0.5 * i for i in range(11)]
    campbell = spur_pair_run_up().campbell("gearA.w", speeds, max_frequency=100.0)
    assert campbell["channel"] == ("gearA.w", "rad/s")
    assert campbell["times"] == pytest.approx([s / 4.0 for s in speeds], rel=1e-3)
    for point in campbell["modes"]:
        [mode] = point
        assert mode["frequency"] == pytest.approx(f_mode, rel=1e-6)
        assert mode["lives_in"] == "gearwheelExternal"
    orders = dict(campbell["orders"])
    mesh_speeds = [f * 2 * math.pi / teeth for f in orders["gearwheelExternal.mesh"]]
    assert mesh_speeds == pytest.approx(speeds, rel=1e-6)
    [crossing] = campbell["crossings"]
    assert crossing["order"] == "gearwheelExternal.mesh"
    assert crossing["speed"] == pytest.approx(2 * math.pi * f_mode / teeth, rel=1e-6)


def test_campbell_names_an_unknown_channel():
    with pytest.raises(gd.GearDynamicsError, match="nothing"):
        spur_pair_run_up().campbell("nothing", [1.0, 2.0])
