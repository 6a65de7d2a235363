"""The Lie-group layer: SO(2), SE(2), SO(3), SE(3), symbolic and numeric.

Two modules share one vocabulary (``tilde``, ``untilde``, ``rot1``, ``rot2``, ``rot3``,
``rot_axis``, ``rot2d``, ``frame_connection``, ``frame_connection_inverse``, ``exp_so3``,
``log_so3``):

* :mod:`mfm_sym.lie.symbolic` works on sympy matrices (used by the derivation);
* :mod:`mfm_sym.lie.numeric` works on numpy arrays (used by simulation).
"""
