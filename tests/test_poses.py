"""Body poses and equivalent boxes for the live cells' 3D view (mfm_sym.poses), against closed forms."""

from __future__ import annotations

import math
import random

import pytest
import sympy as sp

from mfm_sym import Model, Revolute, derive, models
from mfm_sym.poses import DEGENERATE, BodyPoses, equivalent_box, scene


def _box_inertia(m: float, a: list[float]) -> list[float]:
    """J_i of a uniform box of half-sizes a (full sides 2 a_i): m ((2a_j)² + (2a_k)²) / 12."""
    return [m * (4 * a[(i + 1) % 3] ** 2 + 4 * a[(i + 2) % 3] ** 2) / 12 for i in range(3)]


def test_the_pendulum_bob_is_at_l_sin_theta_minus_l_cos_theta():
    dm = derive(models.planar_pendulum())
    rng = random.Random(3)
    parameters = {p: rng.uniform(0.5, 2.0) for p in dm.parameters}
    poses = BodyPoses(dm, parameters)
    l = parameters["l"]
    for theta in (0.0, 0.7, -2.1):
        (R, x), = poses.pose(0.0, [theta])
        c, s = math.cos(theta), math.sin(theta)
        assert x == pytest.approx([l * s, -l * c, 0.0], abs=1e-14)
        assert R == pytest.approx([c, -s, 0, s, c, 0, 0, 0, 1], abs=1e-14)


def test_a_prescribed_joint_follows_its_motion_and_a_child_composes_the_frames():
    m = Model("arm", dim=3)
    m.add_body("arm", mass="m1", inertia=("J1", "J2", "J3"), joint=Revolute("phi", axis=(0, 0, 1)),
               cm_offset=("l", 0, 0))
    m.add_body("hand", mass="m2", inertia=("K1", "K2", "K3"), parent="arm",
               joint=Revolute("psi", axis=(0, 1, 0), location=("L", 0, 0)), cm_offset=(0, 0, "c"))
    w = sp.Symbol("w", real=True)
    m.prescribe("phi", angle=w * sp.Symbol("t", real=True))
    dm = derive(m)
    parameters = {p: 1.0 + 0.1 * k for k, p in enumerate(dm.parameters)}
    poses = BodyPoses(dm, parameters)
    time, psi = 0.8, 0.4
    (R1, x1), (R2, x2) = poses.pose(time, [psi])
    phi = parameters["w"] * time
    l, L, c = parameters["l"], parameters["L"], parameters["c"]
    assert x1 == pytest.approx([l * math.cos(phi), l * math.sin(phi), 0], abs=1e-14)
    # the hand's CM: the joint at (l + L) along the arm, then c along the hand's e3 (turned by psi about e2)
    reach = l + L + c * math.sin(psi)
    assert x2 == pytest.approx([reach * math.cos(phi), reach * math.sin(phi), c * math.cos(psi)], abs=1e-14)
    assert R2[8] == pytest.approx(math.cos(psi), abs=1e-14)
    with pytest.raises(ValueError, match="q needs 1 values"):
        poses.pose(0.0, [0.1, 0.2])


def test_a_box_inertia_comes_back_from_its_half_sizes():
    rng = random.Random(7)
    for _ in range(5):
        m = rng.uniform(0.5, 5.0)
        a = [rng.uniform(0.1, 3.0) for _ in range(3)]
        J = _box_inertia(m, a)
        halves, axes = equivalent_box(m, [[J[0], 0, 0], [0, J[1], 0], [0, 0, J[2]]], 0.0)
        assert halves == pytest.approx(a, rel=1e-12)
        assert axes == [[1, 0, 0], [0, 1, 0], [0, 0, 1]]


def test_a_rotated_inertia_gives_the_box_and_its_principal_axes():
    m, a = 2.0, [1.5, 0.4, 0.9]
    J = sp.diag(*_box_inertia(m, a))
    Q = (sp.Matrix([[1, 0, 0], [0, sp.cos(0.5), -sp.sin(0.5)], [0, sp.sin(0.5), sp.cos(0.5)]])
         * sp.Matrix([[sp.cos(1.1), 0, sp.sin(1.1)], [0, 1, 0], [-sp.sin(1.1), 0, sp.cos(1.1)]])).evalf()
    rotated = Q * J * Q.T
    halves, axes = equivalent_box(m, [[float(rotated[i, j]) for j in range(3)] for i in range(3)], 0.0)
    A = sp.Matrix(axes)
    assert abs(A.det() - 1) < 1e-12
    D = sp.diag(*_box_inertia(m, halves))
    assert float((A * D * A.T - rotated).norm()) < 1e-12
    assert sorted(halves) == pytest.approx(sorted(a), rel=1e-10)


def test_degenerate_bodies_get_the_floor_size():
    assert equivalent_box(0.0, [[0, 0, 0], [0, 0, 0], [0, 0, 0]], 0.2)[0] == [0.2, 0.2, 0.2]
    # a flat plate: J3 = J1 + J2, so a3 = 0
    halves, _ = equivalent_box(1.0, [[1.0, 0, 0], [0, 2.0, 0], [0, 0, 3.0]], 0.05)
    assert halves[2] == 0.05 and halves[0] == pytest.approx(math.sqrt(1.5 * 4.0))
    # a planar body: a square plate with J = m (a² + a²) / 3
    halves, _ = equivalent_box(3.0, 2.0, 0.0)
    assert 3.0 * (halves[0] ** 2 + halves[1] ** 2) / 3 == pytest.approx(2.0) and halves[2] == halves[0] / 4


def test_the_scene_of_the_ship_crane_lists_its_bodies_and_joint_axes():
    dm = derive(models.ship_crane())
    parameters = {p: 1.0 for p in dm.parameters}
    parameters.update({"h3": 2.0, "m2": 0.0})
    drawn = scene(dm, parameters)
    assert [b["name"] for b in drawn["bodies"]] == ["ship", "crane", "boom"]
    assert [j["kind"] for j in drawn["joints"]] == ["free", "revolute", "revolute"]
    assert drawn["joints"][1]["location"] == [1.0, 1.0, 2.0] and drawn["joints"][1]["axis"] == [0, 0, 1]
    assert drawn["joints"][2]["axis"] == [0, 1, 0]
    assert drawn["bodies"][1]["half_sizes"] == [DEGENERATE * drawn["scale"]] * 3  # the massless crane
