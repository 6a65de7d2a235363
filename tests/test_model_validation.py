"""Bad input gets a clear error that names the body or joint."""

import numpy as np
import pytest

from mfm_sym import Free, Model, ModelError, Prismatic, Revolute, Spherical, derive, models
from mfm_sym.numeric import ParameterError, SingularMassMatrixError


def base():
    m = Model("m", dim=3)
    m.add_body("a", mass="m1", inertia=("J1", "J2", "J3"), joint=Free())
    return m


def test_non_unit_axis_names_body_and_joint():
    m = base()
    with pytest.raises(ModelError, match=r"body 'b'.*joint 'q'.*not a unit vector"):
        m.add_body("b", mass=1, inertia=(1, 1, 1), parent="a", joint=Revolute("q", axis=(0, 1, 1)))


def test_non_symmetric_inertia():
    with pytest.raises(ModelError, match=r"body 'b'.*not symmetric"):
        base().add_body("b", mass=1, inertia=[[1, 0.1, 0], [0, 1, 0], [0, 0, 1]], parent="a", joint=Revolute("q"))


def test_non_positive_definite_inertia():
    with pytest.raises(ModelError, match=r"body 'b'.*not positive definite"):
        base().add_body("b", mass=1, inertia=(1, -2, 1), parent="a", joint=Revolute("q"))


def test_triangle_inequality():
    with pytest.raises(ModelError, match=r"body 'b'.*triangle inequality"):
        base().add_body("b", mass=1, inertia=(1, 1, 5), parent="a", joint=Revolute("q"))


def test_negative_mass():
    with pytest.raises(ModelError, match=r"body 'b'.*negative mass"):
        base().add_body("b", mass=-1, inertia=(1, 1, 1), parent="a", joint=Revolute("q"))


def test_unknown_parent_and_self_cycle():
    with pytest.raises(ModelError, match=r"body 'b'.*unknown parent 'zzz'"):
        base().add_body("b", mass=1, inertia=(1, 1, 1), parent="zzz", joint=Revolute("q"))
    with pytest.raises(ModelError, match=r"cycle"):
        base().add_body("b", mass=1, inertia=(1, 1, 1), parent="b", joint=Revolute("q"))


def test_duplicate_names():
    m = base()
    with pytest.raises(ModelError, match="duplicate body name"):
        m.add_body("a", mass=1, inertia=(1, 1, 1), parent="a", joint=Revolute("q"))
    m.add_body("b", mass=1, inertia=(1, 1, 1), parent="a", joint=Revolute("q"))
    with pytest.raises(ModelError, match="duplicate coordinate name 'q'"):
        m.add_body("c", mass=1, inertia=(1, 1, 1), parent="b", joint=Revolute("q"))


def test_free_joint_only_at_root_and_spherical_needs_3d():
    with pytest.raises(ModelError, match="only for a root body"):
        base().add_body("b", mass=1, inertia=(1, 1, 1), parent="a", joint=Free())
    m2 = Model("p", dim=2)
    with pytest.raises(ModelError, match="3D"):
        m2.add_body("s", mass=1, inertia=1, joint=Spherical())


def test_formula_strings_are_parsed_without_eval():
    with pytest.raises(ModelError, match="__import__"):
        base().add_body("b", mass="__import__('os')", inertia=(1, 1, 1), parent="a", joint=Revolute("q"))
    with pytest.raises(ModelError, match="mass"):
        base().add_body("b", mass="m1.__class__", inertia=(1, 1, 1), parent="a", joint=Revolute("q"))


def test_prismatic_axis_dimension():
    m = Model("p", dim=2)
    with pytest.raises(ModelError, match="axis needs 2 components|2 or 3 components|not a unit"):
        m.add_body("s", mass=1, inertia=1, joint=Prismatic("s", axis=(1, 0, 0)))


def test_prescribe_errors():
    m = models.double_pendulum()
    with pytest.raises(ModelError, match="no revolute or prismatic coordinate named 'nope'"):
        m.prescribe("nope", angle=0)
    with pytest.raises(ModelError, match="exactly one"):
        m.prescribe("theta1", angle=0, rate=1)
    with pytest.raises(ModelError, match="t and parameters only"):
        m.prescribe("theta1", angle=m.symbol("theta2"))


def test_missing_parameter_named():
    dm = derive(models.planar_pendulum())
    with pytest.raises(ParameterError, match="missing parameter values for g"):
        dm.mass_matrix(0.0, [0.1], {"m": 1, "J": 1, "l": 1})


def test_wrong_state_size():
    dm = derive(models.planar_pendulum())
    with pytest.raises(ValueError, match="q needs 1 values"):
        dm.mass_matrix(0.0, [0.1, 0.2], {"m": 1, "J": 1, "l": 1, "g": 1})


def test_singular_mass_matrix_says_which_and_why():
    """The thesis's massless crane with nothing attached: φ̇ moves no inertia."""
    m = Model("massless", dim=3)
    m.add_body("ship", mass="m1", inertia=("J11", "J12", "J13"), joint=Spherical())
    m.add_body("crane", mass=0, inertia=(0, 0, 0), parent="ship", joint=Revolute("phi"))
    dm = derive(m)
    p = {"m1": 4100.0, "J11": 3.0, "J12": 4.0, "J13": 5.0}
    q = np.concatenate([np.eye(3).reshape(-1), [0.2]])
    with pytest.raises(SingularMassMatrixError, match=r"phi_dot.*crane"):
        dm.accelerations(0.0, q, np.zeros(4), p)
