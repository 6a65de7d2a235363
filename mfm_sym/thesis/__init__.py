"""The thesis itself: its numbers, what its own code computes, and its errata.

* :mod:`mfm_sym.thesis.parameters` — every number of the simplified model, with unit and source;
* :mod:`mfm_sym.thesis.appendix_d` — the MATLAB of appendix D as printed (f1, f2, f3, the
  ``getOmegaRK4`` loop, the coded boom motion) and MATLAB's array semantics for its statements;
* :mod:`mfm_sym.thesis.errata` — one function per erratum, each returning the evidence;
* :mod:`mfm_sym.thesis.reproduction` — section 4's model run with mfm_sym, Figures 4–6;
* :mod:`mfm_sym.thesis.chaos` — with the printed inertias the motion is chaotic: converged
  adaptive runs, departure times of fixed-step runs, nearby starts;
* :mod:`mfm_sym.thesis.beyond` — the full model afloat (the book's chapter 13 and the 3D view).
"""

from importlib import import_module

__all__ = ["parameters", "appendix_d", "errata"]

#: the submodules, imported when first used: the model layer reads ``parameters`` (no numpy),
#: so a ready model builds where numpy is not installed (the book's live cells)
_SUBMODULES = ("parameters", "appendix_d", "errata", "reproduction", "chaos", "beyond", "roll_mode", "least_roll")


def __getattr__(name: str):
    if name in _SUBMODULES:
        return import_module(f"{__name__}.{name}")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
