"""The thesis itself: its numbers, what its own code computes, and its errata.

* :mod:`mfm_sym.thesis.parameters` — every number of the simplified model, with unit and source;
* :mod:`mfm_sym.thesis.appendix_d` — the MATLAB of appendix D as printed (f1, f2, f3, the
  ``getOmegaRK4`` loop, the coded boom motion) and MATLAB's array semantics for its statements;
* :mod:`mfm_sym.thesis.errata` — one function per erratum, each returning the evidence.
"""

from . import appendix_d, errata, parameters

__all__ = ["parameters", "appendix_d", "errata"]
