"""Numeric functions of a derived model: one interface, two backends tested against each other.

* :mod:`mfm_sym.numeric.lambdified` — ``sympy.lambdify`` with cse (``dm.numeric``; works everywhere);
* :mod:`mfm_sym.numeric.compiled` — the generated C of Eq. 61 built into a shared library (``dm.compile()``;
  needs a C compiler), with batch kernels and whole simulations in C.

Eq. 61 can also be evaluated by following the tree, at a cost linear in the bodies (real robots):
:mod:`mfm_sym.numeric.recursive` (``RecursiveModel(model)``, floats) and
:mod:`mfm_sym.numeric.recursive_compiled` (``compile_recursive(model)``, the robot's C with its
constants folded), tested against the explicit Eq. 61; ``dm.compile()`` takes it from 7 speeds on
(:mod:`mfm_sym.numeric.tree_compiled`, the same interface with the parameters as inputs).

Both implement :class:`mfm_sym.numeric.interface.NumericBackend` (the stable interface):

* ``q``: the free configuration, body by body — a free base gives x^(α) (3, inertial) then
  R^(α) as 9 numbers row-major; a spherical root gives R^(α) (9); a revolute or prismatic
  joint gives its coordinate; prescribed coordinates are left out (they are functions of t);
* ``u``: the free essential velocities in the model's order (see ``speeds``);
* ``p``: a dict of parameter values by name; a value may also be a callable of t; each function
  asks only for the parameters it uses (``parameters_of("mass_matrix")``);
* ``mass_matrix(t, q, p) @ u̇ = forcing(t, q, u, p)``;
* a batch: ``q`` of shape (N, n_q), ``u`` (N, n_u), ``t`` a number or (N,) → outputs with a leading N;
* ``bind(p)``: the same functions with the parameters fixed (``b.accelerations(t, q, u)``), the
  fastest way to call the compiled backend one state at a time.

The symbolic expressions both backends evaluate are in :mod:`mfm_sym.numeric.equations`.
"""

from .equations import Equations
from .interface import BoundParameters, NumericBackend, ParameterError, SingularMassMatrixError, StateError
from .lambdified import LambdifiedModel, NumericModel

__all__ = ["NumericModel", "LambdifiedModel", "CompiledModel", "NumericBackend", "BoundParameters", "Equations",
           "SingularMassMatrixError", "ParameterError", "StateError", "BuildError", "CompilerNotFoundError",
           "compile_model", "RecursiveModel", "compile_recursive"]


def __getattr__(name: str):
    # the compiled backend (ctypes, the C build) is imported on first use
    if name in ("CompiledModel", "compile_model"):
        from . import compiled

        return getattr(compiled, name)
    if name == "RecursiveModel":
        from .recursive import RecursiveModel

        return RecursiveModel
    if name == "compile_recursive":
        from .recursive_compiled import compile_recursive

        return compile_recursive
    if name in ("BuildError", "CompilerNotFoundError"):
        from . import build

        return getattr(build, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
