"""What the thesis's MATLAB (appendix D) computes, transcribed as printed.

Contents
--------
* :func:`f1`, :func:`f2`, :func:`f3`: the right-hand sides dω_k^(1)/dt of ``getOmegaRK4``;
* :func:`get_omega_rk4`: the ``getOmegaRK4`` loop, including its stage times;
* :func:`boom_angle_as_coded`, :func:`boom_rate_as_coded`: ``zeta2(t)`` and ``dzeta2(t)`` of
  ``craneOnShip``;
* MATLAB array semantics (:func:`mtimes`, :func:`times`, :func:`plus`, :func:`assign`,
  :func:`linear_index`) and the ``craneOnShip`` statements built on them
  (:func:`sym_skew_as_coded`, :func:`coded_omega2`, :func:`coded_omega3`, the ``coded_B_*``
  right-hand sides), so that what the listing does can be evaluated numerically.

>>> from mfm_sym.thesis import appendix_d as ad
>>> ad.time_vector().size            # 0.01:0.05:150 has floor(149.99/0.05) + 1 elements
3000
>>> round(ad.f3(1.0, 0.1, 0.2, 0.0), 12)   # -0.658*w1*w2
-0.01316
>>> ad.times([[1, 2], [3, 4]], [[10], [100]])   # MATLAB [1 2; 3 4].*[10; 100]
array([[ 10.,  20.],
       [300., 400.]])

Transcription judgements (the text comes from a PDF; line breaks split tokens)
------------------------------------------------------------------------------
1. ``f1`` as printed has 95 opening and 97 closing parentheses. Three closing parentheses
   are spurious, each right before ``^2`` or ``*sin``:
   ``3.09e43*w2*w3*cos((1.41*cos(0.314*t))/t))^2``, ``7.22e41*w2*w3*cos(…)^2*cos(0.15*t) )^2``
   and ``7.22e41*w1*w3*cos(…)^2*cos(0.15*t) )*sin(0.15*t)``. Read literally, each would close
   the whole numerator early and leave the rest of the line outside the fraction, which is
   not valid MATLAB. They are read as ``cos(…)^2``, ``cos(0.15*t)^2`` and
   ``cos(0.15*t)*sin(0.15*t)``; the symbolic listing (appendix C, and Dynamics.js in
   appendix E) has exactly these monomials (w2 w3 cos²ξ, w2 w3 cos²φ cos²ξ,
   w1 w3 cos φ sin φ cos²ξ), which confirms the reading. (GNU Octave rejects the literal
   text with a syntax error and evaluates the reading to the same values as :func:`f1`.)
2. ``f1`` and ``f2`` both lack one closing parenthesis at the end of the numerator: they
   print ``f = (c*(…)/(…);`` and ``f = -(c*(…)/(…);``. The missing parenthesis is restored
   right after the numerator, ``(c*(…))/(…)``; it has the same value wherever it is put.
   (The same parenthesis is missing from Dynamics.js, so this is likely an artefact of the
   document, not of the code that ran.)
3. The trigonometric arguments are kept exactly as printed by ``vpa(…, 3)``: φ = 0.15 t,
   ξ' = (1.41 cos(0.314 t))/t (the coded boom angle is −ξ', the sign being absorbed into
   the coefficients of the odd sin ξ' terms) and ξ̇ ∝ sin(0.314 t).
4. ``f3`` is ``-0.658*w1*w2``, i.e. (J11 − J12)/J13 with Eq. 63 as printed.

In ``craneOnShip``: ``syms phi3(t) dphi3(t) dphi3(t)`` declares ``dphi3`` twice (``ddphi3`` was
meant; the later assignment ``ddphi3(t) = 0`` creates it anyway); the comment "Boom from crane
(x-axis)" sits over R32, a rotation about e2 (Eq. 26).

MATLAB semantics implemented here
---------------------------------
* ``*`` is the matrix product (or scaling by a 1×1); ``.*`` and ``+`` are element-wise.
  Since R2016b, element-wise operators use *implicit expansion*: two sizes are compatible if,
  dimension by dimension, they are equal or one of them is 1, and a size-1 dimension is
  repeated to match. So a 3×3 ``.*`` a 3×1 column scales row i by the column's entry i (a
  3×3 result), and a 3×3 ``+`` a 3×1 column adds the column to every column of the matrix.
  Before R2016b such sizes raised "Matrix dimensions must agree" (``implicit_expansion=False``).
* ``*`` and ``.*`` have the same precedence and associate to the left; ``.'`` binds tighter;
  ``+`` binds looser. So ``R32.*dphi3(t)*e3`` is ``(R32.*dphi3)*e3`` (a 3×1 column).
* ``v(k)`` with one index is *linear* (column-major) indexing: for a 3×3 matrix ``v(1)``,
  ``v(2)``, ``v(3)`` are the first column.
* ``B(r, c) = X`` requires X to have the size of the block (or to be 1×1, which is spread);
  otherwise MATLAB raises a size-mismatch error ("Subscripted assignment dimension mismatch";
  recent releases: "Unable to perform assignment because the size of the left side is 3-by-1
  and the size of the right side is 3-by-3").
  These are MATLAB's documented rules for numeric arrays, and GNU Octave behaves the same
  (it reports "=: nonconformant arguments (op1 is 3x1, op2 is 3x3)"). The listing works on
  ``sym`` arrays; without the Symbolic Math Toolbox of 2017 we cannot confirm that it raised
  the same errors.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Literal, Union

import numpy as np

from .parameters import OMEGA_AS_CODED, THESIS

__all__ = [
    "A_CODED",
    "W_CODED",
    "PHI_RATE_CODED",
    "matlab_colon",
    "time_vector",
    "boom_angle_as_coded",
    "boom_rate_as_coded",
    "f1",
    "f2",
    "f3",
    "RK4Result",
    "get_omega_rk4",
    "MatlabSizeError",
    "mtimes",
    "times",
    "plus",
    "transpose",
    "linear_index",
    "assign",
    "sym_skew_as_coded",
    "coded_R21",
    "coded_R32",
    "coded_omega2",
    "coded_omega3",
    "coded_B_13_15_cols_4_6",
    "coded_B_13_15_col_7",
    "coded_B_13_15_col_8",
    "coded_B_16_18_col_7",
]

#: A time, a rate, … or an array of them (the functions below work element-wise).
Real = Union[float, np.ndarray]

#: ``A = 1.414`` (appendix D).
A_CODED: float = THESIS["A"].value
#: ``w = 2*3.1416*f`` (appendix D).
W_CODED: float = OMEGA_AS_CODED
#: ``dphi3(t) = 0.15`` (appendix D).
PHI_RATE_CODED: float = THESIS["phi_rate"].value


# --------------------------------------------------------------------------- time grid
def matlab_colon(start: float, step: float, stop: float) -> np.ndarray:
    """MATLAB's ``start:step:stop``: start + k·step for k = 0 … ⌊(stop − start)/step⌋.

    A relative tolerance of 1e-10 on the count guards against round-off in the quotient.
    """
    if not step > 0:
        raise ValueError(f"matlab_colon: step must be positive, got {step!r}")
    if stop < start:
        return np.empty(0)
    n = int(math.floor((stop - start) / step * (1 + 1e-10))) + 1
    return start + step * np.arange(n)


def time_vector(dt: float | None = None) -> np.ndarray:
    """``t = 0.01:dt:150`` of ``getOmegaRK4`` (default dt = 0.05 s: 3000 points, last 149.96 s)."""
    dt = THESIS["dt"].value if dt is None else dt
    return matlab_colon(THESIS["t_start"].value, dt, THESIS["t_end"].value)


# --------------------------------------------------------------------------- boom motion
def _nonzero_times(t: Real, where: str) -> np.ndarray:
    ta = np.asarray(t, dtype=float)
    if np.any(ta == 0):
        raise ValueError(f"{where}: t = 0 is not allowed; the coded boom angle -A*cos(w*t)/t is singular there")
    return ta


def boom_angle_as_coded(t: Real, A: float = A_CODED, w: float = W_CODED) -> Real:
    """``zeta2(t) = -A*cos(w*t)/t`` of ``craneOnShip`` (singular at t = 0, which is refused)."""
    ta = _nonzero_times(t, "boom_angle_as_coded")
    out = -A * np.cos(w * ta) / ta
    return float(out) if out.ndim == 0 else out


def boom_rate_as_coded(t: Real, A: float = A_CODED, w: float = W_CODED) -> Real:
    """``dzeta2(t) = A*sin(w*t)`` of ``craneOnShip`` and ``getOmegaRK4``."""
    out = A * np.sin(w * np.asarray(t, dtype=float))
    return float(out) if out.ndim == 0 else out


# --------------------------------------------------------------------------- f1, f2, f3
def _trig(*args) -> tuple[Callable, Callable]:
    """math.cos/sin for plain scalars (fast in the RK4 loop), numpy's otherwise."""
    if all(isinstance(a, (int, float)) for a in args):
        return math.cos, math.sin
    return np.cos, np.sin


def f1(t: Real, w1: Real, w2: Real, w3: Real) -> Real:
    """dω1/dt as printed in ``getOmegaRK4`` (appendix D), transcription judgements 1–3."""
    cos, sin = _trig(t, w1, w2, w3)
    return (1.16e-16*(1.71e42*w2*w3
        + 6.38e41*cos(0.15*t)*sin(0.314*t)
        - 1.1e39*w2*cos(0.15*t)**2
        + 3.09e43*w2*w3*cos((1.41*cos(0.314*t))/t)**2  # printed "/t))^2": one ')' dropped
        + 1.07e41*w2*w3*cos(0.15*t)**2
        - 1.53e41*cos((1.41*cos(0.314*t))/t)**2*cos(0.15*t)*sin(0.314*t)
        - 1.08e41*w2*cos((1.41*cos(0.314*t))/t)**2*cos(0.15*t)**2
        + 1.1e39*w1*cos(0.15*t)*sin(0.15*t)
        + 4.25e42*w3*cos(0.15*t)*sin(0.314*t)
        - 7.22e41*w2*w3*cos((1.41*cos(0.314*t))/t)**2*cos(0.15*t)**2  # printed "cos(0.15*t) )^2"
        - 1.82e41*w1*w3*cos(0.15*t)*sin(0.15*t)
        + 1.08e41*w1*cos((1.41*cos(0.314*t))/t)**2*cos(0.15*t)*sin(0.15*t)
        - 1.02e42*w3*cos((1.41*cos(0.314*t))/t)**2*cos(0.15*t)*sin(0.314*t)
        + 1.44e42*w1*w2*cos((1.41*cos(0.314*t))/t)*cos(0.15*t)**3*sin((1.41*cos(0.314*t))/t)
        + 7.22e41*w1*w3*cos((1.41*cos(0.314*t))/t)**2*cos(0.15*t)*sin(0.15*t)  # printed "cos(0.15*t) )*sin"
        + 1.02e42*w1*cos((1.41*cos(0.314*t))/t)*cos(0.15*t)**2*sin((1.41*cos(0.314*t))/t)*sin(0.314*t)
        - 7.22e41*w1**2*cos((1.41*cos(0.314*t))/t)*cos(0.15*t)**2*sin((1.41*cos(0.314*t))/t)*sin(0.15*t)
        + 7.22e41*w2**2*cos((1.41*cos(0.314*t))/t)*cos(0.15*t)**2*sin((1.41*cos(0.314*t))/t)*sin(0.15*t)
        - 7.22e41*w1*w2*cos((1.41*cos(0.314*t))/t)*cos(0.15*t)*sin((1.41*cos(0.314*t))/t)
        + 1.02e42*w2*cos((1.41*cos(0.314*t))/t)*cos(0.15*t)*sin((1.41*cos(0.314*t))/t)*sin(0.15*t)*sin(0.314*t)
        ))/(3.7e27*cos((1.41*cos(0.314*t))/t)**2  # ')' restored (judgement 2)
        + 8.75e24*cos(0.15*t)**2
        + 2.04e26)


def f2(t: Real, w1: Real, w2: Real, w3: Real) -> Real:
    """dω2/dt as printed in ``getOmegaRK4`` (appendix D), transcription judgements 2–3."""
    cos, sin = _trig(t, w1, w2, w3)
    return -(2.91e-15*(6.83e40*w1*w3
        - 4.17e37*w1
        - 2.43e40*sin(0.15*t)*sin(0.314*t)
        - 4.12e39*w1*cos((1.41*cos(0.314*t))/t)**2
        + 4.17e37*w1*cos(0.15*t)**2
        - 1.62e41*w3*sin(0.15*t)*sin(0.314*t)
        + 1.08e42*w1*w3*cos((1.41*cos(0.314*t))/t)**2
        - 4.29e39*w1*w3*cos(0.15*t)**2
        + 5.82e39*cos((1.41*cos(0.314*t))/t)**2*sin(0.15*t)*sin(0.314*t)
        + 4.12e39*w1*cos((1.41*cos(0.314*t))/t)**2*cos(0.15*t)**2
        + 4.17e37*w2*cos(0.15*t)*sin(0.15*t)
        + 2.75e40*w1*w3*cos((1.41*cos(0.314*t))/t)**2*cos(0.15*t)**2
        - 2.75e40*w1**2*cos((1.41*cos(0.314*t))/t)*cos(0.15*t)**3*sin((1.41*cos(0.314*t))/t)
        + 2.75e40*w2**2*cos((1.41*cos(0.314*t))/t)*cos(0.15*t)**3*sin((1.41*cos(0.314*t))/t)
        - 1.29e39*w2*w3*cos(0.15*t)*sin(0.15*t)
        - 3.88e40*w2*cos((1.41*cos(0.314*t))/t)*sin((1.41*cos(0.314*t))/t)*sin(0.314*t)
        + 2.75e40*w1**2*cos((1.41*cos(0.314*t))/t)*cos(0.15*t)*sin((1.41*cos(0.314*t))/t)
        - 2.75e40*w2**2*cos((1.41*cos(0.314*t))/t)*cos(0.15*t)*sin((1.41*cos(0.314*t))/t)
        + 4.12e39*w2*cos((1.41*cos(0.314*t))/t)**2*cos(0.15*t)*sin(0.15*t)
        + 3.88e40*w3*cos((1.41*cos(0.314*t))/t)**2*sin(0.15*t)*sin(0.314*t)
        + 2.75e40*w2*w3*cos((1.41*cos(0.314*t))/t)**2*cos(0.15*t)*sin(0.15*t)
        + 3.88e40*w2*cos((1.41*cos(0.314*t))/t)*cos(0.15*t)**2*sin((1.41*cos(0.314*t))/t)*sin(0.314*t)
        + 2.75e40*w1*w2*cos((1.41*cos(0.314*t))/t)*sin((1.41*cos(0.314*t))/t)*sin(0.15*t)
        - 3.88e40*w1*cos((1.41*cos(0.314*t))/t)*cos(0.15*t)*sin((1.41*cos(0.314*t))/t)*sin(0.15*t)*sin(0.314*t)
        - 5.49e40*w1*w2*cos((1.41*cos(0.314*t))/t)*cos(0.15*t)**2*sin((1.41*cos(0.314*t))/t)*sin(0.15*t)
        ))/(3.7e27*cos((1.41*cos(0.314*t))/t)**2  # ')' restored (judgement 2)
        + 8.75e24*cos(0.15*t)**2
        + 2.04e26)


def f3(t: Real, w1: Real, w2: Real, w3: Real) -> Real:
    """dω3/dt as printed in ``getOmegaRK4``: ``-0.658*w1*w2`` (t and w3 unused)."""
    return -0.658*w1*w2


# --------------------------------------------------------------------------- getOmegaRK4
@dataclass(frozen=True)
class RK4Result:
    """Output of :func:`get_omega_rk4`: the time vector, ω1, ω2, ω3 and the dashed curve."""

    t: np.ndarray
    w1: np.ndarray
    w2: np.ndarray
    w3: np.ndarray
    #: ``dzeta2/20`` with ``dzeta2 = A*sin(w*t)``, the dashed line of Figures 4–6.
    boom_rate_over_20: np.ndarray
    stage_times: str


def get_omega_rk4(
    stage_times: Literal["as_printed", "classical"] = "as_printed",
    dt: float | None = None,
    t: np.ndarray | None = None,
    w_initial: tuple[float, float, float] = (0.0, 0.0, 0.0),
) -> RK4Result:
    """The ``getOmegaRK4`` loop of appendix D.

    With ``stage_times="as_printed"`` every stage K1…K4 (L…, M…) is evaluated at t(i−1), as the
    listing does; ``"classical"`` uses t(i−1), t(i−1) + Δt/2, t(i−1) + Δt/2, t(i−1) + Δt, i.e.
    the Runge–Kutta method the text names. ``t`` (a 1-D grid of uniform step) replaces the
    default ``0.01:dt:150``; ω starts from ``w_initial`` (the listing: zeros).
    """
    if stage_times not in ("as_printed", "classical"):
        raise ValueError(f"get_omega_rk4: stage_times must be 'as_printed' or 'classical', got {stage_times!r}")
    if t is None:
        if dt is not None and not dt > 0:
            raise ValueError(f"get_omega_rk4: dt must be positive, got {dt!r}")
        tt = time_vector(dt)
    else:
        tt = np.asarray(t, dtype=float)
        if tt.ndim != 1 or tt.size < 2:
            raise ValueError("get_omega_rk4: t must be a 1-D grid of at least two times")
        steps = np.diff(tt)
        if not np.all(steps > 0) or np.ptp(steps) > 1e-9 * abs(steps[0]):
            raise ValueError("get_omega_rk4: t must increase with a uniform step, as t0:dt:t1 does")
        if np.any(tt == 0):
            raise ValueError("get_omega_rk4: t must not contain 0 (the coded boom angle is singular there)")
        if dt is not None:
            raise ValueError("get_omega_rk4: give dt or t, not both")
    if len(w_initial) != 3:
        raise ValueError(f"get_omega_rk4: w_initial needs 3 components (ω1, ω2, ω3), got {len(w_initial)}")
    h = float(tt[1] - tt[0])
    half, full = (0.0, 0.0) if stage_times == "as_printed" else (h / 2, h)
    n = tt.size
    w1 = np.zeros(n)
    w2 = np.zeros(n)
    w3 = np.zeros(n)
    w1[0], w2[0], w3[0] = (float(v) for v in w_initial)
    for i in range(1, n):
        ti = float(tt[i - 1])
        a, b, c = float(w1[i - 1]), float(w2[i - 1]), float(w3[i - 1])
        K1 = f1(ti, a, b, c) * h
        L1 = f2(ti, a, b, c) * h
        M1 = f3(ti, a, b, c) * h
        K2 = f1(ti + half, a + K1 / 2, b + L1 / 2, c + M1 / 2) * h
        L2 = f2(ti + half, a + K1 / 2, b + L1 / 2, c + M1 / 2) * h
        M2 = f3(ti + half, a + K1 / 2, b + L1 / 2, c + M1 / 2) * h
        K3 = f1(ti + half, a + K2 / 2, b + L2 / 2, c + M2 / 2) * h
        L3 = f2(ti + half, a + K2 / 2, b + L2 / 2, c + M2 / 2) * h
        M3 = f3(ti + half, a + K2 / 2, b + L2 / 2, c + M2 / 2) * h
        K4 = f1(ti + full, a + K3, b + L3, c + M3) * h
        L4 = f2(ti + full, a + K3, b + L3, c + M3) * h
        M4 = f3(ti + full, a + K3, b + L3, c + M3) * h
        w1[i] = a + (K1 + 2 * K2 + 2 * K3 + K4) / 6
        w2[i] = b + (L1 + 2 * L2 + 2 * L3 + L4) / 6
        w3[i] = c + (M1 + 2 * M2 + 2 * M3 + M4) / 6
    rate = A_CODED * np.sin(W_CODED * tt)
    return RK4Result(tt, w1, w2, w3, rate / 20, stage_times)


# --------------------------------------------------------------------------- MATLAB semantics
class MatlabSizeError(ValueError):
    """An operation that MATLAB refuses because of the operands' sizes."""


def _arr(x, where: str) -> np.ndarray:
    """A MATLAB value: a scalar becomes 1×1; a 2-D array is kept; 1-D arrays are refused."""
    a = np.asarray(x, dtype=float)
    if a.ndim == 0:
        return a.reshape(1, 1)
    if a.ndim != 2:
        raise ValueError(
            f"{where}: MATLAB values are 2-D; got an array of shape {a.shape} "
            "(pass a column as shape (n, 1) or a row as shape (1, n))"
        )
    return a


def _size(a: np.ndarray) -> str:
    return f"{a.shape[0]}-by-{a.shape[1]}"


def mtimes(A: Real, B: Real) -> np.ndarray:
    """MATLAB ``A*B``: the matrix product, or element-wise scaling when either is 1×1."""
    a, b = _arr(A, "mtimes"), _arr(B, "mtimes")
    if a.shape == (1, 1) or b.shape == (1, 1):
        return a * b
    if a.shape[1] != b.shape[0]:
        raise MatlabSizeError(
            f"mtimes: inner matrix dimensions must agree ({_size(a)} * {_size(b)})"
        )
    return a @ b


def _expand(a: np.ndarray, b: np.ndarray, op: str, implicit_expansion: bool) -> tuple[np.ndarray, np.ndarray]:
    if a.shape == b.shape or a.shape == (1, 1) or b.shape == (1, 1):
        return a, b
    if not implicit_expansion:
        raise MatlabSizeError(f"{op}: matrix dimensions must agree ({_size(a)} and {_size(b)}; before R2016b)")
    for k in range(2):
        if a.shape[k] != b.shape[k] and 1 not in (a.shape[k], b.shape[k]):
            raise MatlabSizeError(f"{op}: arrays have incompatible sizes for this operation ({_size(a)} and {_size(b)})")
    shape = (max(a.shape[0], b.shape[0]), max(a.shape[1], b.shape[1]))
    return np.broadcast_to(a, shape), np.broadcast_to(b, shape)


def times(A: Real, B: Real, implicit_expansion: bool = True) -> np.ndarray:
    """MATLAB ``A.*B``: element-wise, with implicit expansion of size-1 dimensions (R2016b+)."""
    a, b = _expand(_arr(A, "times"), _arr(B, "times"), "times", implicit_expansion)
    return np.array(a * b)


def plus(A: Real, B: Real, implicit_expansion: bool = True) -> np.ndarray:
    """MATLAB ``A+B``: element-wise, with implicit expansion of size-1 dimensions (R2016b+)."""
    a, b = _expand(_arr(A, "plus"), _arr(B, "plus"), "plus", implicit_expansion)
    return np.array(a + b)


def transpose(A: Real) -> np.ndarray:
    """MATLAB ``A.'``."""
    return _arr(A, "transpose").T.copy()


def linear_index(A: Real, k: int) -> float:
    """MATLAB ``A(k)`` with a single (1-based, column-major) index."""
    a = _arr(A, "linear_index")
    if not (isinstance(k, int) and 1 <= k <= a.size):
        raise MatlabSizeError(f"linear_index: index {k!r} exceeds the {a.size} elements of a {_size(a)} array")
    return float(a.flatten(order="F")[k - 1])


def assign(target: np.ndarray, rows: slice, cols: slice | int, value: Real) -> None:
    """MATLAB ``target(rows, cols) = value`` in place (0-based Python slices).

    The value must have the block's size, or be 1×1; otherwise :class:`MatlabSizeError`.
    """
    block = target[rows, cols]
    block_shape = block.shape if block.ndim == 2 else (block.shape[0], 1)
    v = _arr(value, "assign")
    if v.shape == (1, 1):
        target[rows, cols] = v[0, 0]
        return
    if v.shape != block_shape:
        raise MatlabSizeError(
            "assign: unable to perform assignment because the size of the left side is "
            f"{block_shape[0]}-by-{block_shape[1]} and the size of the right side is {_size(v)}"
        )
    target[rows, cols] = v if block.ndim == 2 else v[:, 0]


# --------------------------------------------------------------------------- craneOnShip statements
def sym_skew_as_coded(vec: np.ndarray) -> np.ndarray:
    """``symSkew(vec)`` of appendix D, with MATLAB's linear indexing of ``vec``.

    Mat(1,2) = −vec(3), Mat(1,3) = vec(2), Mat(2,3) = −vec(1) and the lower triangle their
    negatives: the correct ω̃ for a 3-vector; for a 3×3 argument it uses the first column.
    """
    v1, v2, v3 = (linear_index(vec, k) for k in (1, 2, 3))
    M = np.zeros((3, 3))
    M[0, 1] = -v3
    M[0, 2] = v2
    M[1, 2] = -v1
    M[1, 0] = -M[0, 1]
    M[2, 0] = -M[0, 2]
    M[2, 1] = -M[1, 2]
    return M


def coded_R21(phi: float) -> np.ndarray:
    """``R21`` as coded: rotation by φ about e3 (Eq. 19)."""
    R = np.zeros((3, 3))
    R[0, 0] = math.cos(phi)
    R[0, 1] = -math.sin(phi)
    R[1, 0] = math.sin(phi)
    R[1, 1] = math.cos(phi)
    R[2, 2] = 1.0
    return R


def coded_R32(zeta: float) -> np.ndarray:
    """``R32`` as coded: rotation by ξ about e2 (Eq. 26; the comment says "x-axis")."""
    R = np.zeros((3, 3))
    R[0, 0] = math.cos(zeta)
    R[0, 2] = math.sin(zeta)
    R[1, 1] = 1.0
    R[2, 0] = -math.sin(zeta)
    R[2, 2] = math.cos(zeta)
    return R


_E2 = np.array([[0.0], [1.0], [0.0]])
_E3 = np.array([[0.0], [0.0], [1.0]])


def coded_omega2(R21: np.ndarray, w1b: np.ndarray, dphi: float) -> np.ndarray:
    """``O2 = R21.*w1b+dphi3(t)*e3`` exactly as MATLAB evaluates it (a 3×3 array)."""
    return plus(times(R21, w1b), mtimes(dphi, _E3))


def coded_omega3(R31: np.ndarray, R32: np.ndarray, w1b: np.ndarray, dphi: float, dzeta: float) -> np.ndarray:
    """``O3 = R31.*w1b+R32.*dphi3(t)*e3+dzeta2(t)*e2`` as MATLAB evaluates it (a 3×3 array)."""
    return plus(plus(times(R31, w1b), mtimes(times(R32, dphi), _E3)), mtimes(dzeta, _E2))


def coded_B_13_15_cols_4_6(
    R1: np.ndarray, R21: np.ndarray, R31: np.ndarray, s21Skew: np.ndarray, s32Skew: np.ndarray
) -> np.ndarray:
    """RHS of ``B(13:15, 4:6) = R1*R31*s32Skew.*R31.' + R1*R21*s21Skew.*R21.' + R1*s21Skew.'``."""
    first = times(mtimes(mtimes(R1, R31), s32Skew), transpose(R31))
    second = times(mtimes(mtimes(R1, R21), s21Skew), transpose(R21))
    return plus(plus(first, second), mtimes(R1, transpose(s21Skew)))


def coded_B_13_15_col_7(
    R1: np.ndarray, R21: np.ndarray, R31: np.ndarray, R32: np.ndarray, s21Skew: np.ndarray, s32Skew: np.ndarray
) -> np.ndarray:
    """RHS of ``B(13:15, 7) = R1*R31*s32Skew.*R32.*e3 + R1*R21*s21Skew.*e3`` (3×3 with expansion)."""
    first = times(times(mtimes(mtimes(R1, R31), s32Skew), R32), _E3)
    second = times(mtimes(mtimes(R1, R21), s21Skew), _E3)
    return plus(first, second)


def coded_B_13_15_col_8(R1: np.ndarray, R31: np.ndarray, s32Skew: np.ndarray) -> np.ndarray:
    """RHS of ``B(13:15, 8) = R1*R31*s32Skew.*e2`` (3×3 with expansion)."""
    return times(mtimes(mtimes(R1, R31), s32Skew), _E2)


def coded_B_16_18_col_7(R32: np.ndarray) -> np.ndarray:
    """RHS of ``B(16:18, 7) = R32.*e3`` (3×3 with expansion: only the third row survives)."""
    return times(R32, _E3)
