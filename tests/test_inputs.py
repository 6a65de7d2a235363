"""Inputs in model files: ``inputs = [...]`` of [model] (mfm_sym.model_file) and their order."""

from __future__ import annotations

import pytest

from mfm_sym import derive
from mfm_sym.model_file import ModelFileError, parse_model_file

_FILE = """
[model]
name = "cart_pendulum"
dim = 2
{inputs}

[parameters]
m = 1.0
M = 2.0
l = 0.5
g = 9.81
F = 0.0
tau = 0.0

[gravity]
magnitude = "g"

[[body]]
name = "cart"
mass = "M"
inertia = 0.1
joint = {{ type = "prismatic", coordinate = "s", axis = [1, 0] }}

[[body]]
name = "bob"
parent = "cart"
mass = "m"
inertia = 0.01
cm_offset = [0, "-l"]
joint = {{ type = "revolute", coordinate = "theta" }}

[[load]]
type = "force"
body = "cart"
vector = ["F", 0]

[[actuator]]
body = "bob"
name = "tau"
"""


def test_default_inputs_are_the_actuators():
    mf = parse_model_file(_FILE.format(inputs=""))
    assert derive(mf.model).inputs == ["tau"]


def test_inputs_key_sets_the_inputs_in_its_order():
    mf = parse_model_file(_FILE.format(inputs='inputs = ["F", "tau"]'))
    dm = derive(mf.model)
    assert dm.inputs == ["F", "tau"]
    # B's columns follow that order: F pushes the cart, not the pendulum joint directly
    import numpy as np

    A, B = dm.linearize(np.zeros(2), np.zeros(2), mf.parameters, inputs=[1.0, 0.0])
    assert B.shape == (4, 2)
    M = np.array([[3.0, 0.5], [0.5, 0.01 + 0.25]])  # (M + m, m l; m l, J + m l²) at θ = 0
    assert np.allclose(B[2:, 0], np.linalg.solve(M, [1.0, 0.0]), rtol=1e-12)
    assert np.allclose(B[2:, 1], np.linalg.solve(M, [0.0, 1.0]), rtol=1e-12)


@pytest.mark.parametrize("line, message", [
    ('inputs = ["F", "G"]', r"\[model\], key 'inputs': unknown input 'G'"),
    ('inputs = ["theta"]', r"'theta' is a coordinate or a speed"),
    ('inputs = "F"', r"a list of parameter names"),
    ('inputs = ["F", "F"]', r"'F' is named twice"),
])
def test_bad_inputs_are_refused_by_name(line, message):
    with pytest.raises(ModelFileError, match=message):
        parse_model_file(_FILE.format(inputs=line))


def test_linearisation_exercises_against_closed_forms():
    """The bank's linearisation and roll-period exercises, checked with the textbook forms as answers."""
    from mfm_sym.exercises import exercise

    seen = set()
    for seed in range(1, 7):
        ex = exercise("ch13.linearize.pendulum", seed=seed)
        up = ex.params["inverted"]
        seen.add(up)
        sign = "" if up else "-"
        assert ex.check(f"[[0, 1], [{sign}m*g*l/(J + m*l^2), 0]]", part="A")
        assert not ex.check(f"[[0, 1], [{'-' if up else ''}m*g*l/(J + m*l^2), 0]]", part="A")
        assert ex.check("[0, 1/(J + m*l^2)]", part="B")
    assert seen == {True, False}
    for seed in range(1, 5):
        ex = exercise("ch13.roll.period", seed=seed)
        J, GM = ("J1", "GMt") if ex.params["axis"] == 1 else ("J2", "GMl")
        assert ex.check(f"2*pi*sqrt({J}/(m*g*{GM}))")
        assert not ex.check("2*pi*sqrt(J3/(m*g*GMt))")


def test_numeric_functions_take_an_input_vector():
    import numpy as np

    from mfm_sym import models
    from mfm_sym.model import ModelError

    dm = derive(models.two_link_arm())
    p = models.default_parameters("two_link_arm")
    consts = {k: v for k, v in p.items() if k not in dm.inputs}
    q, u, w = np.array([0.3, -0.2]), np.array([0.1, 0.4]), [0.7, -1.1]
    by_name = {**consts, "tau1": 0.7, "tau2": -1.1}
    assert np.array_equal(dm.rhs(0.0, np.concatenate([q, u]), consts, inputs=w),
                          dm.rhs(0.0, np.concatenate([q, u]), by_name))
    assert np.array_equal(dm.accelerations(0.0, q, u, consts, inputs=w), dm.accelerations(0.0, q, u, by_name))
    assert np.array_equal(dm.forcing(0.0, q, u, p, inputs={"tau2": -1.1, "tau1": 0.7}), dm.forcing(0.0, q, u, by_name))
    with pytest.raises(ModelError, match="unknown input 'tau9'"):
        dm.forcing(0.0, q, u, p, inputs={"tau9": 1.0})
