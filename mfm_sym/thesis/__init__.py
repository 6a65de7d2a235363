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

import importlib

from . import parameters

__all__ = ["parameters", "appendix_d", "errata"]


def __getattr__(name: str):
    """appendix_d and errata (which need numpy) are imported on first use, so that the ready models'
    defaults (:mod:`.parameters`) load where numpy is absent (the book's in-page Python)."""
    if name in ("appendix_d", "errata"):
        return importlib.import_module(f".{name}", __name__)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
