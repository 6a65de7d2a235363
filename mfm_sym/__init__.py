"""mfm_sym: symbolic derivations of multibody dynamics with the Moving Frame Method.

Layout (one module per stage of the derivation):

* :mod:`mfm_sym.lie` — SO(2), SE(2), SO(3), SE(3): ω̃, rotations, E, exp/log (symbolic and numeric);
* :mod:`mfm_sym.model` — bodies, joints, loads, prescribed motions;
* :mod:`mfm_sym.kinematics` — E, Ω, ω, ẋ, {Ẋ}, [B], [Ḃ];
* :mod:`mfm_sym.variations` — δΠ, δπ, the restriction δω = d/dt δπ + ω̃ δπ, [D];
* :mod:`mfm_sym.kinetics` — [M], {Q}, {F*}, M*, N*, Hamilton's principle;
* :mod:`mfm_sym.derivation` — ``derive(model)`` and the step-by-step :class:`Derivation`;
* :mod:`mfm_sym.printing` — LaTeX and Markdown in the thesis's notation;
* :mod:`mfm_sym.numeric` — lambdified M*, forcing, rhs, energy, momenta;
* :mod:`mfm_sym.models` — ready models (pendulums, rigid body, heavy top, ship–crane).

The symbolic core (the modules above but :mod:`mfm_sym.numeric`, and :mod:`mfm_sym.codegen`)
needs sympy alone: numpy and scipy are imported when numbers are first asked for
(``DerivedModel.numeric``), with a clear message where they are missing, so the core also runs
in the online book's in-page Python, which has no numpy.
"""

from . import models
from .importers import urdf as _urdf  # noqa: F401  (registers Model.from_urdf)
from .derivation import Derivation, DerivedModel, Step, derive
from .model import Fixed, Free, Model, ModelError, Prismatic, Revolute, Spherical, t

__all__ = [
    "derive",
    "Derivation",
    "DerivedModel",
    "Step",
    "Model",
    "ModelError",
    "Revolute",
    "Prismatic",
    "Free",
    "Spherical",
    "Fixed",
    "t",
    "models",
]
__version__ = "0.1.0"
