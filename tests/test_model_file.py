"""Model files: the examples give the ready models' equations; every error names file, line,
table and key; expressions are parsed, never evaluated."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from mfm_sym import derive, models
from mfm_sym.model_file import ModelFileError, load_model_file, parse_model_file
from mfm_sym.simulation import initial_state

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def random_states(numeric, rng, n=10):
    """(t, q, u) with random rotations (by angles), joint angles and speeds."""
    rot = [f"{k}{b.index}" for b in numeric.model.bodies if b.R is not None for k in ("roll", "pitch", "yaw")]
    scalar = [c for c in numeric.coordinates if not c.startswith("R")]
    for _ in range(n):
        values = {name: float(rng.uniform(-1.2, 1.2)) for name in rot + scalar}
        values.update({name: float(rng.normal()) for name in numeric.speeds})
        q, u = initial_state(numeric, values)
        yield float(rng.uniform(0, 10)), q, u


def assert_same_equations(file_dm, ready_dm, p_file, p_ready, seed=0):
    nf, nr = file_dm.numeric, ready_dm.numeric
    assert nf.coordinates == nr.coordinates and nf.speeds == nr.speeds
    rng = np.random.default_rng(seed)
    for t, q, u in random_states(nf, rng):
        Mf, Mr = nf.mass_matrix(t, q, p_file), nr.mass_matrix(t, q, p_ready)
        ff, fr = nf.forcing(t, q, u, p_file), nr.forcing(t, q, u, p_ready)
        scale_M, scale_f = np.max(np.abs(Mr)), max(1.0, np.max(np.abs(fr)))
        assert np.max(np.abs(Mf - Mr)) <= 1e-12 * scale_M
        assert np.max(np.abs(ff - fr)) <= 1e-12 * scale_f
        assert np.allclose(nf.energy(t, q, u, p_file), nr.energy(t, q, u, p_ready), rtol=1e-12, atol=1e-12)


def perturbed(p, rng):
    return {k: (v * rng.uniform(0.5, 1.5) if v else v) for k, v in p.items()}


# ------------------------------------------------------------------------------------ examples


def test_double_pendulum_example_is_the_ready_model():
    mf = load_model_file(EXAMPLES / "double_pendulum.toml")
    assert mf.model.dim == 2 and [b.name for b in mf.model.bodies] == ["link1", "link2"]
    assert mf.parameters == {"m1": 1.0, "m2": 1.0, "L1": 1.0, "L2": 1.0, "l1": 0.5, "l2": 0.5, "g": 9.81}
    assert mf.units["l1"] == "m" and mf.initial == {"theta1": 1.0, "theta2": 0.5}
    assert mf.simulation == {"t_end": 10.0, "dt": 0.005, "method": "lie-rk4"} and mf.warnings == []
    # the rods' inertias are the expressions m L²/12, kept exact
    m1, L1 = sp.symbols("m1 L1", real=True)
    assert mf.model.bodies[0].inertia[0, 0] == m1 * L1**2 / 12
    rng = np.random.default_rng(3)
    p = perturbed(mf.parameters, rng)
    p_ready = {k: v for k, v in p.items() if k != "L2"}
    p_ready.update({"J1": p["m1"] * p["L1"] ** 2 / 12, "J2": p["m2"] * p["L2"] ** 2 / 12})
    assert_same_equations(derive(mf.model), derive(models.double_pendulum()), p, p_ready)


def ship_inertia_printed(p):
    m, w, h, d = p["m1"], p["ship_width"], p["ship_height"], p["ship_length"]
    return {"J11": m * (h * h + d * d) / 12, "J12": m * (w * w + d * d) / 12, "J13": m * (w * w + h * h) / 12}


def test_ship_crane_example_is_the_ready_model():
    mf = load_model_file(EXAMPLES / "ship_crane.toml")
    assert [type(b.joint).__name__ for b in mf.model.bodies] == ["Free", "Revolute", "Revolute"]
    ready = models.default_parameters("ship_crane")
    # the file's numbers are the thesis's (and the buoyancy balances the weight)
    p = dict(mf.parameters)
    assert ship_inertia_printed(p) == pytest.approx({k: ready[k] for k in ("J11", "J12", "J13")}, rel=1e-15)
    for k in ("m1", "m2", "m3", "J31", "J32", "J33", "g", "Fw3"):
        assert p[k] == pytest.approx(ready[k], rel=1e-12), k
    rng = np.random.default_rng(4)
    p = perturbed(p, rng)
    p.update({k: float(rng.normal()) for k in ("h1", "h2", "h3", "d1", "d2", "d3", "Mc", "Mb", "Mw1", "Fw2")})
    p["m2"], p["J21"] = 10.0, None
    p_file = {k: v for k, v in p.items() if k != "J21"}
    p_ready = {k: v for k, v in p_file.items() if not k.startswith("ship_")}
    p_ready.update(ship_inertia_printed(p_file))
    p_ready.update({"J21": 0.0, "J22": 0.0, "J23": 0.0})
    assert_same_equations(derive(mf.model), derive(models.ship_crane()), p_file, p_ready)


def test_simplified_ship_crane_example_is_the_ready_model():
    mf = load_model_file(EXAMPLES / "ship_crane_simplified.toml")
    assert sorted(s.name for s in mf.model.prescriptions) == ["phi", "xi"]
    assert mf.simulation == {"t_end": 150.0, "dt": 0.05, "method": "midpoint"}
    p = perturbed(mf.parameters, np.random.default_rng(5))
    p_ready = {k: v for k, v in p.items() if not k.startswith("ship_")}
    p_ready.update(ship_inertia_printed(p))
    dm_file, dm_ready = derive(mf.model), derive(models.simplified_ship_crane())
    assert_same_equations(dm_file, dm_ready, p, p_ready)
    for t in (0.0, 1.3, 7.7):
        assert np.allclose(dm_file.numeric.prescribed(t, p), dm_ready.numeric.prescribed(t, p_ready), atol=1e-14)


# ------------------------------------------------------------------------------------ errors

BASE = """\
[model]
name = "m"
dim = 3

[parameters]
m1 = 1.0
m2 = 2.0
J = 0.1
l = { value = 0.5, unit = "m" }
g = 9.81

[gravity]
magnitude = "g"

[[body]]
name = "base"
mass = "m1"
inertia = ["J", "J", "J"]
joint = { type = "revolute", coordinate = "theta1", axis = [0, 1, 0] }

[[body]]
name = "boom"
parent = "base"
mass = "m2"
inertia = ["J", "J", "J"]
cm_offset = [0, 0, "-l"]
joint = { type = "revolute", coordinate = "theta2", axis = [1, 0, 0], location = [0, 0, "-l"] }
"""


def line_of(text: str, needle: str, occurrence: int = 1) -> int:
    lines = [i for i, line in enumerate(text.splitlines(), 1) if needle in line]
    return lines[occurrence - 1]


def error_of(text: str) -> str:
    with pytest.raises(ModelFileError) as info:
        parse_model_file(text, "model.toml")
    return str(info.value)


def test_base_text_is_valid():
    mf = parse_model_file(BASE, "model.toml")
    assert [b.name for b in mf.model.bodies] == ["base", "boom"]
    assert sorted(mf.parameters) == ["J", "g", "l", "m1", "m2"]


def test_axis_not_unit_vector_names_line_table_and_key():
    text = BASE.replace("axis = [1, 0, 0]", "axis = [1, 1, 0]")
    msg = error_of(text)
    n = line_of(text, "axis = [1, 1, 0]")
    assert msg == (f"model.toml:{n}: [[body]] #2 'boom', key 'joint.axis': [1, 1, 0] is not a unit vector "
                   f"(length 1.41421)")


def test_axis_in_a_joint_subtable_is_located():
    text = BASE.replace(
        'joint = { type = "revolute", coordinate = "theta2", axis = [1, 0, 0], location = [0, 0, "-l"] }',
        '[body.joint]\ntype = "revolute"\ncoordinate = "theta2"\naxis = [0, 0, 2]\n')
    msg = error_of(text)
    assert msg.startswith(f"model.toml:{line_of(text, 'axis = [0, 0, 2]')}: [[body]] #2 'boom', key 'joint.axis'")


def test_toml_syntax_error_names_the_line():
    text = BASE.replace('mass = "m2"', 'mass = "m2')
    msg = error_of(text)
    n = line_of(text, 'mass = "m2')
    assert msg.startswith(f"model.toml:{n}: TOML syntax error")


@pytest.mark.parametrize("old,new,needle,expected", [
    ('mass = "m2"', 'mass = "m_2"', 'mass = "m_2"', "[[body]] #2 'boom', key 'mass': 'm_2': unknown name 'm_2'"),
    ('mass = "m2"', 'mas = "m2"', 'mas = "m2"', "[[body]] #2 'boom', key 'mas': unknown key (did you mean 'mass'?)"),
    ('mass = "m2"', 'mass = true', 'mass = true', "key 'mass': expected a number or an expression, got a boolean"),
    ('inertia = ["J", "J", "J"]\ncm_offset', 'inertia = ["J", "J"]\ncm_offset', 'inertia = ["J", "J"]',
     "key 'inertia': in 3D give three principal moments"),
    ('cm_offset = [0, 0, "-l"]', 'cm_offset = [0, "-l"]', 'cm_offset = [0, "-l"]',
     "key 'cm_offset': expected 3 components (dim 3), got 2"),
    ('parent = "base"', 'parent = "bsae"', 'parent = "bsae"',
     "key 'parent': unknown parent 'bsae' (did you mean 'base'?); bodies before it: base"),
    ('coordinate = "theta2"', 'coordinate = "theta1"', 'coordinate = "theta1", axis = [1',
     "key 'joint.coordinate': 'theta1' is already a coordinate or speed of the model"),
    ('coordinate = "theta2"', 'coordinate = "g"', 'coordinate = "g"', "'g' is already a parameter"),
    ('type = "revolute", coordinate = "theta2"', 'type = "hinge", coordinate = "theta2"', '"hinge"',
     "key 'joint.type': unknown joint type 'hinge'"),
    ('m1 = 1.0', 'm1 = "heavy"', 'm1 = "heavy"', "[parameters], key 'm1': expected a number, got a string"),
    ('m1 = 1.0', 't = 1.0', 't = 1.0', "[parameters], key 't': this name is reserved"),
    ('magnitude = "g"', 'magnitude = "g*"', 'magnitude = "g*"', "[gravity], key 'magnitude': 'g*': the expression ends"),
])
def test_semantic_errors(old, new, needle, expected):
    assert old in BASE
    text = BASE.replace(old, new)
    msg = error_of(text)
    assert msg.startswith(f"model.toml:{line_of(text, needle)}: "), msg
    assert expected in msg, msg


def test_unknown_top_level_key_and_missing_body():
    msg = error_of(BASE + "\n[sim]\nt_end = 3\n")
    assert msg.startswith(f"model.toml:{line_of(BASE + chr(10) + '[sim]', '[sim]')}: top level, key 'sim': unknown key")
    assert "did you mean 'simulation'" in msg
    assert "needs at least one [[body]]" in error_of("[model]\nname = 'x'\n")


def test_typo_in_expression_gets_a_suggestion():
    msg = error_of(BASE.replace('cm_offset = [0, 0, "-l"]', 'cm_offset = [0, 0, "-ll"]'))
    assert "key 'cm_offset': '-ll': unknown name 'll' (did you mean l*l?)" in msg


def test_initial_and_simulation_tables_are_checked():
    text = BASE + "\n[initial]\ntheta3 = 0.1\n"
    msg = error_of(text)
    assert msg.startswith(f"model.toml:{line_of(text, 'theta3')}: [initial], key 'theta3': not a free coordinate")
    assert "did you mean 'theta1'" in msg or "did you mean 'theta2'" in msg
    assert "choose one of rk4" in error_of(BASE + "\n[simulation]\nmethod = 'euler'\n")
    assert "key 'dt': must be positive" in error_of(BASE + "\n[simulation]\ndt = 0\n")
    mf = parse_model_file(BASE + "\n[initial]\ntheta2_dot = 0.5\n[simulation]\nt_end = 3\n", "m.toml")
    assert mf.initial == {"theta2_dot": 0.5} and mf.simulation == {"t_end": 3.0}


def test_loads_actuators_and_prescriptions():
    text = BASE + """
[parameters.tau]
value = 0.0

[[load]]
type = "moment"
body = "boom"
vector = ["-0.1*theta2_dot", 0, "0.2*sin(t)"]

[[load]]
type = "force"
body = "boom"
vector = [0, 0, "m2*g"]
point = [0, 0, "l"]

[[actuator]]
body = "boom"
name = "tau"

[[prescribed]]
coordinate = "theta1"
angle = "0.3*sin(2*pi*t)"
"""
    mf = parse_model_file(text, "m.toml")
    m = mf.model
    assert [ld.kind for ld in m.loads] == ["moment", "force"] and len(m.actuators) == 1
    th2d, t = sp.Symbol("theta2_dot", real=True), sp.Symbol("t", real=True)
    assert m.loads[0].vector[0] == -th2d / 10 and m.loads[0].vector[2] == sp.sin(t) / 5
    assert [s.name for s in m.free_speeds] == ["theta2_dot"]
    assert mf.parameters["tau"] == 0.0
    bad = [
        (text.replace('angle = "0.3*sin(2*pi*t)"', 'angle = "0.3*sin(2*pi*t)"\nrate = "1"'), "exactly one of 'angle' or 'rate'"),
        (text.replace('angle = "0.3*sin(2*pi*t)"', 'angle = "theta2"'), "unknown name 'theta2'"),
        (text.replace('name = "tau"', 'name = "torque"'), "'torque' is not declared in [parameters]"),
        (text.replace('type = "moment"', 'type = "torque"'), "'torque': choose 'force' or 'moment'"),
        (text.replace('point = [0, 0, "l"]', 'point = [0, 0, "theta2"]'), "unknown name 'theta2'"),
        (text.replace('body = "boom"\nvector = [0', 'body = "mast"\nvector = [0'), "no body named 'mast'"),
    ]
    for t_bad, expected in bad:
        assert expected in error_of(t_bad), expected


def test_unused_parameter_is_a_warning():
    mf = parse_model_file(BASE.replace("g = 9.81", "g = 9.81\nspare = 3.0"), "m.toml")
    assert mf.warnings == ["m.toml: [parameters] 'spare' is declared but not used by the model"]
    assert "spare" not in mf.parameters


def test_two_dimensional_file():
    text = """
[model]
dim = 2
[parameters]
m = 1.0
[[body]]
name = "bob"
mass = "m"
inertia = "m/12"
cm_offset = [0, -1]
joint = { type = "revolute", coordinate = "theta" }
"""
    mf = parse_model_file(text, "pend.toml")
    assert mf.model.name == "pend" and mf.model.dim == 2
    assert "in 2D a revolute axis is e3" in error_of(text.replace('coordinate = "theta"', 'coordinate = "theta", axis = [1, 0, 0]'))
    assert "in 2D the inertia is one value" in error_of(text.replace('inertia = "m/12"', 'inertia = ["m", "m"]'))


# ------------------------------------------------------------------------------------ untrusted text


@pytest.mark.parametrize("payload", [
    "__import__('os').system('touch pwned')",
    "m1.__class__",
    "open('pwned', 'w')",
    "lambda: 0",
    "exec('1')",
    "m1; import os",
    "9^9^9^9",
    "10^100000",
    "1e999999",
    "(" * 500 + "1" + ")" * 500,
    "m1 " * 3000,
])
def test_malicious_expressions_are_rejected_without_running(tmp_path, monkeypatch, payload):
    monkeypatch.chdir(tmp_path)
    text = BASE.replace('mass = "m2"', "mass = " + repr(payload).replace("\\'", "'"))
    with pytest.raises(ModelFileError, match=r"\[\[body\]\] #2 'boom', key 'mass'"):
        parse_model_file(text, "model.toml")
    assert not (tmp_path / "pwned").exists()


def test_file_errors(tmp_path):
    with pytest.raises(ModelFileError, match="no such file"):
        load_model_file(tmp_path / "missing.toml")
    bad = tmp_path / "bad.toml"
    bad.write_bytes(b"\xff\xfe[model]")
    with pytest.raises(ModelFileError, match="not UTF-8"):
        load_model_file(bad)


def test_numbers_are_exact():
    mf = parse_model_file(BASE.replace('mass = "m2"', 'mass = 0.1'), "m.toml")
    assert mf.model.bodies[1].mass == sp.Rational(1, 10)
    assert math.isclose(float(mf.model.bodies[1].mass), 0.1)


def test_joint_orientation_and_spherical_inside_the_tree():
    text = """
[parameters]
m = 1.0
[[body]]
name = "base"
mass = "m"
inertia = [1, 1, 1]
joint = { type = "revolute", coordinate = "q1", orientation = [[1, 0, 0], [0, 0, -1], [0, 1, 0]] }
[[body]]
name = "ball"
parent = "base"
mass = "m"
inertia = [1, 1, 1]
joint = { type = "spherical", location = [0, 0, 1] }
"""
    m = parse_model_file(text, "m.toml").model
    assert m.bodies[0].orientation == sp.Matrix([[1, 0, 0], [0, 0, -1], [0, 1, 0]])
    assert m.bodies[1].R is not None and m.bodies[1].parent == "base"
    bad = text.replace("[0, 1, 0]] }", "[0, 1, 1]] }")
    assert "not a rotation matrix" in error_of(bad)
