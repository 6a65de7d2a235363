"""Chapter 14, generated code: the order of the arguments q, u, p of the generated functions and
the value of the generated mass_matrix and forcing at a state."""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import sympy as sp

from ...derivation import derive
from ... import models
from ..bank import Draw, Part, Spec, template

_MODELS = ("planar_pendulum", "double_pendulum", "heavy_top", "rigid_body", "simplified_ship_crane", "chain3")


@lru_cache(maxsize=8)
def derived(name: str):
    return derive(models.ready_model(name))


_CALLS = ("The generated functions take `mass_matrix(t, q, p)` and `forcing(t, q, u, p)`: `q` holds the free "
          "configuration (`DerivedModel.coordinates`: a free or spherical base gives its position, then $R$ row by "
          "row), `u` the free essential velocities (`DerivedModel.speeds`) and `p` the parameters in the model's order "
          "(`DerivedModel.parameters`). The state is `y = [q, u]`.")


@template("ch14.codegen.state_index", "Where is a coordinate in the state vector?", "the 0-based index of a name in y = [q, u]")
def state_index(d: Draw) -> Spec:
    name = d.choice(_MODELS)
    dm = derived(name)
    order = dm.coordinates + dm.speeds
    asked = d.choice(order)
    prompt = (f"Code is generated for the ready model `{name}` (`mfm codegen {name} --lang python`). {_CALLS}\n\n"
              f"At which 0-based index of `y` is `{asked}`?")
    return Spec(prompt, [Part("index", sp.Integer(order.index(asked)), "the index (a whole number)")], [],
                {"model": name, "name": asked})


@template("ch14.codegen.parameter_index", "Where is a parameter in p?", "the 0-based index of a parameter in p")
def parameter_index(d: Draw) -> Spec:
    name = d.choice(_MODELS)
    dm = derived(name)
    asked = d.choice(dm.parameters)
    prompt = f"Code is generated for the ready model `{name}`. {_CALLS}\n\nAt which 0-based index of `p` is `{asked}`?"
    return Spec(prompt, [Part("index", sp.Integer(dm.parameters.index(asked)), "the index (a whole number)")], [],
                {"model": name, "name": asked})


def _state(d: Draw, dm) -> tuple[list, list, list]:
    q = [float(d.decimal(-1.5, 1.5, 2)) for _ in dm.coordinates]
    u = [float(d.decimal(-2.0, 2.0, 2)) for _ in dm.speeds]
    p = [float(d.decimal(0.5, 2.0, 2)) for _ in dm.parameters]
    return q, u, p


def _numbers(values) -> sp.ImmutableMatrix:
    arr = np.atleast_2d(np.asarray(values, dtype=float))
    return sp.ImmutableMatrix([[sp.Float(float(v), 17) for v in row] for row in arr])


@template("ch14.codegen.mass_matrix_value", "The generated mass matrix at a state", "mass_matrix(t, q, p) for given numbers")
def mass_matrix_value(d: Draw) -> Spec:
    name = d.choice(("planar_pendulum", "double_pendulum"))
    dm = derived(name)
    q, u, p = _state(d, dm)
    value = _numbers(dm.mass_matrix(0.0, q, dict(zip(dm.parameters, p))))
    prompt = (f"Generate code for the ready model `{name}` and evaluate `mass_matrix(t, q, p)` at `t = 0`, `q = {q}`, "
              f"`p = {p}` (parameters {dm.parameters}). {_CALLS}\n\nGive the matrix with at least 10 significant digits.")
    return Spec(prompt, [Part("M", value, f"the {value.rows}×{value.cols} matrix", rtol=1e-8)], [],
                {"model": name, "q": q, "p": p})


@template("ch14.codegen.forcing_value", "The generated forcing at a state", "forcing(t, q, u, p) for given numbers")
def forcing_value(d: Draw) -> Spec:
    name = d.choice(("planar_pendulum", "double_pendulum", "heavy_top"))
    dm = derived(name)
    q, u, p = _state(d, dm)
    if name == "heavy_top":
        q = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]  # R = I
    value = _numbers(np.asarray(dm.forcing(0.0, q, u, dict(zip(dm.parameters, p))), dtype=float).reshape(-1, 1))
    prompt = (f"Generate code for the ready model `{name}` and evaluate `forcing(t, q, u, p)` at `t = 0`, `q = {q}`, "
              f"`u = {u}`, `p = {p}` (parameters {dm.parameters}). {_CALLS}\n\nGive the column with at least 10 "
              "significant digits.")
    return Spec(prompt, [Part("forcing", value, f"the column ({value.rows}×1)", rtol=1e-8)], [],
                {"model": name, "q": q, "u": u, "p": p})
