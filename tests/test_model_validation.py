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
    with pytest.raises(ParameterError, match=r"missing parameter values for g \(needed by forcing\)"):
        dm.forcing(0.0, [0.1], [0.0], {"m": 1, "J": 1, "l": 1})


def test_each_function_asks_only_for_the_parameters_it_uses():
    dm = derive(models.two_link_arm())
    p = {n: 1.0 for n in dm.parameters if n not in ("tau1", "tau2", "g")}
    M = dm.mass_matrix(0.0, [0.1, 0.2], p)  # M* depends on neither the motor torques nor g
    assert M.shape == (2, 2)
    assert dm.numeric.parameters_of("mass_matrix") == [n for n in dm.parameters if n in p]  # model order
    with pytest.raises(ParameterError, match="missing parameter values for g, tau1, tau2"):
        dm.forcing(0.0, [0.1, 0.2], [0.0, 0.0], p)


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


# ----------------------------------------------------------------- the Model API without surprises (issue 12)
import sympy as sp  # noqa: E402

from mfm_sym import Fixed  # noqa: E402
from mfm_sym.model import NUMERIC_TOLERANCE  # noqa: E402


def _pendulum(**body):
    m = Model("p", dim=3)
    m.add_body("bob", **{"mass": "m", "inertia": ("J", "J", "J"), "joint": Revolute("theta", axis=(0, 1, 0)),
                         **body})
    m.set_gravity("g")
    return m


def test_a_name_means_one_symbol():
    """A user Symbol and a string of the same name are one parameter, whatever its assumptions."""
    m = _pendulum(cm_offset=("l", 0, -sp.Symbol("l") / 2), mass=sp.Symbol("m", positive=True))
    dm = derive(m)
    assert sorted(dm.parameters) == ["J", "g", "l", "m"]
    M = dm.mass_matrix(0.0, [0.3], {"m": 2.0, "J": 0.1, "l": 1.0, "g": 9.8})
    assert np.isclose(M[0, 0], 0.1 + 2.0 * (1.0 + 0.25))
    with pytest.raises(ModelError, match="Dummy"):
        _pendulum(cm_offset=(sp.Dummy("l"), 0, 0))


def test_strings_are_formulas_in_python_as_in_model_files():
    m = _pendulum(cm_offset=("L1 - c1", 0, "-l^2/2"), inertia=("m*L1^2/12", "m*L1^2/12", "J"))
    b = m.bodies[0]
    L1, c1, l, mm = (sp.Symbol(n, real=True) for n in ("L1", "c1", "l", "m"))
    assert list(b.cm_offset) == [L1 - c1, 0, -l**2 / 2] and b.inertia[0, 0] == mm * L1**2 / 12
    with pytest.raises(ModelError, match=r"cm_offset.*'L1 -'"):
        _pendulum(cm_offset=("L1 -", 0, 0))
    m.prescribe("theta", angle="A*sin(2*pi*f*t)")
    assert m.prescriptions[m.symbol("theta")].rate == sp.Symbol("A", real=True) * 2 * sp.pi * sp.Symbol(
        "f", real=True) * sp.cos(2 * sp.pi * sp.Symbol("f", real=True) * sp.Symbol("t", real=True))


def test_six_value_inertia_holds_matrix_entries():
    b = _pendulum(inertia=(3, 4, 5, "-a", "-b", "-c")).bodies[0]
    a, bb, c = (sp.Symbol(n, real=True) for n in "abc")
    assert b.inertia == sp.Matrix([[3, -a, -bb], [-a, 4, -c], [-bb, -c, 5]])
    with pytest.raises(ModelError, match="got 5 values"):
        _pendulum(inertia=(1, 2, 3, 4, 5))


def test_numbers_as_users_have_them():
    """numpy arrays, float R·J·Rᵀ (asymmetric at 1e-16), a float rotation: accepted and made exact."""
    rng = np.random.default_rng(0)
    A = np.linalg.qr(rng.normal(size=(3, 3)))[0]
    R = A * np.sign(np.linalg.det(A))
    J = R @ np.diag([1.0, 2.0, 2.5]) @ R.T
    J[0, 1] += 2e-16  # the round-off asymmetry of a float R·J·Rᵀ
    m = _pendulum(inertia=J, cm_offset=np.array([0.0, 0.0, -0.5]))
    b = m.bodies[0]
    assert b.inertia == b.inertia.T and all(isinstance(v, sp.Rational) for v in b.inertia)
    assert np.allclose(np.array(b.inertia, dtype=float), J, atol=1e-15)
    assert list(b.cm_offset) == [0, 0, sp.Rational(-1, 2)]
    m.add_body("weld", mass=1.5, inertia=np.diag([1.0, 1.0, 1.0]), parent="bob", joint=Fixed(rotation=R))
    assert np.allclose(np.array(m.bodies[1].fixed_rotation, dtype=float), R, atol=1e-15)
    with pytest.raises(ModelError, match="not a rotation matrix"):
        _pendulum().add_body("w", mass=1, inertia=(1, 1, 1), parent="bob", joint=Fixed(rotation=R * (1 + 1e-6)))
    with pytest.raises(ModelError, match="not symmetric"):
        _pendulum(inertia=J + np.array([[0, 1e-6, 0], [0, 0, 0], [0, 0, 0]]))
    with pytest.raises(ModelError, match="not positive definite"):
        _pendulum(inertia=np.diag([1.0, 1.0, -1e-3]))
    assert NUMERIC_TOLERANCE == 1e-10


def test_float_axes_become_exact():
    dm = derive(_pendulum(cm_offset=(0.0, 0.0, -0.5)))
    assert list(dm.model.bodies[0].axis) == [0, 1, 0]
    assert not dm.M_star.atoms(sp.Float) and not dm.F_star.atoms(sp.Float)
    kept = Model("f", exact=False)
    kept.add_body("bob", mass=1.5, inertia=(1, 1, 1), joint=Revolute("q", axis=(0.0, 1.0, 0.0)), cm_offset=(0, 0, -0.25))
    assert kept.bodies[0].mass == sp.Float(1.5) and list(kept.bodies[0].axis) == [0, 1, 0]


def test_free_location_refused_at_add_body():
    with pytest.raises(ModelError, match="Free joint's position.*no location"):
        Model("m").add_body("a", mass=1, inertia=(1, 1, 1), joint=Free(location=(0, 0, 1)))
    with pytest.raises(ModelError, match="Free joint's position"):
        Model("m").add_body("a", mass=1, inertia=(1, 1, 1), joint=Free(), cm_offset=(1, 0, 0))


def test_parameters_in_model_order_and_in_generated_c():
    from mfm_sym.codegen import generate_source

    m = Model("arm", dim=2)
    m.add_body("l1", mass="m1", inertia="J1", joint=Revolute("q1"), cm_offset=(0, "-l1"))
    m.add_body("l2", mass="m2", inertia="J2", parent="l1", joint=Revolute("q2", location=(0, "-L1")),
               cm_offset=(0, "-l2"))
    m.add_actuator("l1", "tau2")
    m.add_actuator("l2", "tau10")
    assert [s.name for s in m.parameters] == ["m1", "J1", "l1", "m2", "J2", "L1", "l2", "tau2", "tau10"]
    header = generate_source(derive(m), "c")["mfm_arm.h"]
    assert header.index("p[7]  tau2") < header.index("p[8]  tau10")


def test_actuator_name_is_an_identifier():
    with pytest.raises(ModelError, match="identifier"):
        _pendulum().add_actuator("bob", "tau 1")


def test_reserved_coordinate_names_and_state_in_gravity():
    with pytest.raises(ModelError, match="'t' cannot name a joint coordinate"):
        Model("m").add_body("a", mass=1, inertia=(1, 1, 1), joint=Revolute("t"))
    m = Model("m")
    m.add_body("a", mass=1, inertia=(1, 1, 1), joint=Revolute("g"))
    with pytest.raises(ModelError, match="gravity g uses the coordinates or speeds"):
        m.set_gravity("g")


def test_a_symbol_keeps_its_assumptions_and_a_name_means_one_symbol():
    a, l = sp.symbols("a l", positive=True)
    m = Model("p", dim=2)
    m.add_body("b", mass="m", inertia="J", joint=Revolute("theta"), cm_offset=(a, -l))
    m.add_body("c", parent="b", mass="m", inertia="J", joint=Revolute("q"), cm_offset=("l", sp.Symbol("a")))
    assert [s.name for s in m.parameters].count("l") == 1
    assert all(s.is_positive for s in m.parameters if s.name in ("a", "l"))
    with pytest.raises(ModelError, match=r"the name 'a' means two different symbols .*nonnegative=True"):
        m.add_body("d", parent="c", mass="m", inertia="J", joint=Revolute("r"),
                   cm_offset=(sp.Symbol("a", nonnegative=True), 0))
