"""The derivation, step by step: ``derive(model)`` → :class:`DerivedModel` with a :class:`Derivation`.

The steps follow thesis section 3 and appendix F: E^(α/p), E^(α) (Eq. 7–8), Ω^(α) (Eq. 11–12),
ω^(α) and ẋ^(α) (Eq. 15–30), {Ẋ} and {q̇} (Eq. 31), [B] (Eq. 32–33), [Ḃ], [M] (Eq. 40), δΠ
(Eq. 42–44), the restriction δω = d/dt δπ + ω̃ δπ (Eq. 46, derived), [D] (Eq. 49), {Q}
(Eq. 54), {F*} (Eq. 57), Hamilton's principle (Eq. 58–59) and M* q̈ + N* q̇ = F* (Eq. 61).

Each step keeps its title, thesis equation number, a one-line explanation and the sympy
object (``Step.obj``, as computed); it is shown simplified for reading (``Step.shown``: expanded,
tidied by cheap rewrites, grouped by products of velocities, cached; :mod:`mfm_sym.readable`) and
rendered as LaTeX blocks that fit a text column (``Step.blocks``), a compilable ``.tex``
document and Markdown. The last step writes Eq. (61) out row by row. Heavy objects (Ḃ, N*) are
computed only when a step is rendered.

>>> from mfm_sym import derive, models
>>> dm = derive(models.planar_pendulum())
>>> dm.speeds
['theta_dot']
>>> [s.eq for s in dm.derivation.steps][:3]
['6', '11', '15']
"""

from __future__ import annotations

from dataclasses import dataclass, field
import time
from functools import cached_property
from typing import Any, Callable, Sequence

import sympy as sp

from . import printing
from .kinematics import Kinematics
from .kinetics import Kinetics
from .model import Free, Model, ModelError, acceleration_symbol
from .progress import stage
from ._optional import numeric_layer
from .readable import readable
from .variations import derive_restriction

__all__ = ["Step", "Derivation", "DerivedModel", "derive"]



def _display(expr):
    """The form of ``expr`` shown to a reader (never used for numerics): see :mod:`mfm_sym.readable`.
    The raw form stays in ``Step.obj``."""
    return readable(expr)


@dataclass
class Step:
    """One step of a derivation: ``lhs = rhs`` with its thesis equation number."""

    title: str
    eq: str
    explanation: str
    lhs: str
    make: Callable[[], Any] = field(repr=False)
    render: Callable[[Any], str | list[str]] | None = field(default=None, repr=False)
    names: dict = field(default_factory=dict, repr=False)
    simplify: bool = True

    @cached_property
    def obj(self):
        """The sympy object of the step, as computed (on first use)."""
        return self.make()

    @cached_property
    def shown(self):
        """The object as shown: :attr:`obj` simplified for reading (:mod:`mfm_sym.readable`)."""
        return _display(self.obj) if self.simplify else self.obj

    @cached_property
    def blocks(self) -> list[str]:
        """The step as LaTeX blocks that fit a text column (see :func:`mfm_sym.printing.display_blocks`)."""
        if self.render:
            out = self.render(self.shown)
            if isinstance(out, list):
                return out
            return [printing.equation(self.lhs, out) if self.lhs else out]
        return printing.display_blocks(self.lhs, self.shown, self.names)

    @property
    def rhs(self) -> str:
        """LaTeX of the right-hand side, unbroken (the raw form: :attr:`obj`)."""
        out = self.render(self.shown) if self.render else printing.latex(self.shown, self.names)
        return "\\\\ ".join(out) if isinstance(out, list) else out

    @property
    def latex(self) -> str:
        """The step as one LaTeX string: its blocks one below the other."""
        return self.blocks[0] if len(self.blocks) == 1 else \
            "\\begin{gathered}" + " \\\\[4pt] ".join(self.blocks) + "\\end{gathered}"

    def to_markdown(self) -> str:
        """The step as a Markdown section with display math."""
        eq = f" (Eq. {self.eq})" if self.eq else ""
        math = "".join(f"$$\n{b}\n$$\n\n" for b in self.blocks)
        return f"### {self.title}{eq}\n\n{self.explanation}\n\n{math}"

    def _repr_markdown_(self) -> str:
        return self.to_markdown()


class Derivation:
    """The ordered steps of a model's derivation, renderable as LaTeX, ``.tex`` or Markdown."""

    def __init__(self, title: str, steps: list[Step], names: dict | None = None):
        self.title = title
        self.steps = steps
        self.names = names or {}

    def __iter__(self):
        return iter(self.steps)

    def __len__(self) -> int:
        return len(self.steps)

    def find(self, text: str) -> Step:
        """The first step whose title contains ``text``."""
        for s in self.steps:
            if text in s.title:
                return s
        raise KeyError(f"no step titled like {text!r}; steps: {[s.title for s in self.steps]}")

    def to_latex(self) -> list[str]:
        """Each step as one LaTeX equation string."""
        return [s.latex for s in self.steps]

    def to_markdown(self) -> str:
        """The whole derivation as Markdown with display math."""
        return f"## {self.title}\n\n" + "\n".join(s.to_markdown() for s in self.steps)

    def to_tex_document(self) -> str:
        """A compilable LaTeX document (amsmath, graphicx, geometry) with the steps as the book shows them.

        Long results are broken as in :func:`mfm_sym.printing.display_blocks` (sums over aligned
        lines, a "where" list of repeated parts, large matrices entry by entry), each aligned block an
        ``align*`` that may break across pages; nothing runs past the right margin.
        """
        out = [
            "\\documentclass[10pt]{article}",
            "\\usepackage[a4paper,margin=2cm]{geometry}",
            "\\usepackage{amsmath,amssymb,graphicx}",
            "\\setcounter{MaxMatrixCols}{64}",
            "\\allowdisplaybreaks",
            f"\\title{{{_tex_escape(self.title)}}}",
            "\\date{}",
            "\\begin{document}",
            "\\maketitle",
        ]
        for s in self.steps:
            eq = f" (Eq.~{s.eq})" if s.eq else ""
            out.append(f"\\subsection*{{{_tex_escape(s.title)}{eq}}}")
            out.append(_tex_escape(s.explanation))
            out.extend(_tex_step(s))
        out.append("\\end{document}")
        return "\n".join(out) + "\n"

    def _repr_markdown_(self) -> str:
        return self.to_markdown()


def _shrink(body: str) -> str:
    """One display, scaled down to the line width if it is wider (a block matrix that fits the book's column)."""
    return ("\\begin{equation*}\\resizebox{\\ifdim\\width>\\linewidth\\linewidth\\else\\width\\fi}{!}"
            "{$\\displaystyle " + body + "$}\\end{equation*}")


def _tex_step(step: Step) -> list[str]:
    """The step's blocks (those of the book: aligned sums, "where" lists, entry by entry) for the ``.tex``
    document: an aligned block as an ``align*`` (its rows may break across pages), any other block as one
    display."""
    out = []
    for block in step.blocks:
        body = block.removeprefix("\\begin{aligned}")
        if body != block and body.endswith("\\end{aligned}") and "\\begin{aligned}" not in body:
            rows = body.removesuffix("\\end{aligned}").split(" \\\\ ")
            out.append("\\begin{align*}" + " \\\\\n".join(rows) + "\n\\end{align*}")
        else:
            out.append(_shrink(block))
    return out


def _render_blocks(name: str, blocks: list[list[sp.MatrixBase]], names: dict) -> str | list[str]:
    """A block matrix by blocks (Eq. 33); when it is too wide for a column, each block on its own."""
    shown = [[_display(b) for b in row] for row in blocks]
    full = sp.Matrix.vstack(*[sp.Matrix.hstack(*row) for row in shown])
    if printing.width_of(full, "", names) + 3 <= printing.COLUMN_EM:
        return printing.latex_blocks(shown, names)
    out, zero = [], False
    for i, row in enumerate(shown):
        for j, b in enumerate(row):
            if all(v == 0 for v in b):
                zero = True
                continue
            label = f"{name}_{{{i + 1}{j + 1}}}"
            if b.is_square and b == sp.eye(b.rows):
                out.append(f"{label} = I_{{{b.rows}}}")
            else:
                out += printing.display_blocks(label, b, names)
    return out + (["\\text{all other blocks are } 0"] if zero else [])


def _render_equations(rows: list[tuple[list, sp.Expr, sp.Expr]], names: dict) -> list[str]:
    """Eq. (61) written out, one equation per row, broken to fit a column.

    A row is ([(M*_ij, q̈_j), …], (N* q̇)_i, F*_i); an entry too long to read inside a sum is
    written by its name (M^*_{ij}, (N^*\\dot q)_i, F^*_i), given in full by the earlier steps.
    """
    short = float("inf") if len(rows) <= 3 else printing.COLUMN_EM / 3

    def term(value, name: str):
        return value if printing.tex_width(printing.latex(value, names)) <= short else sp.Symbol(name)

    out = []
    sep = "," if len(rows) >= 10 else ""
    for i, (inertia, nq, f) in enumerate(rows, 1):
        terms = [term(m, f"M^*_{{{i}{sep}{j}}}") * a for j, (m, a) in enumerate(inertia, 1) if m != 0]
        lhs = sp.Add(*terms, term(nq, f"([N^*]\\{{\\dot q\\}})_{{{i}}}"), evaluate=False)
        left = printing.broken_lines("", lhs, names)
        right = printing.broken_lines("", term(f, f"F^*_{{{i}}}"), names, printing.COLUMN_EM - 2)
        if len(left) == len(right) == 1 and \
                printing.tex_width(left[0]) + printing.tex_width(right[0]) + 1.5 <= printing.COLUMN_EM:
            out.append(f"{left[0]} = {right[0][1:]}")
            continue
        out += left + ["&\\qquad = " + right[0][1:]] + right[1:]
    return printing.aligned_blocks(out)


_acceleration = acceleration_symbol  # (the symbol of u̇; defined with the model)


def _tex_escape(text: str) -> str:
    """Explanations are text with $-delimited LaTeX math: escape text specials outside math."""
    parts = text.split("$")
    for i in range(0, len(parts), 2):
        for a, b in (("&", "\\&"), ("%", "\\%"), ("#", "\\#"), ("_", "\\_"), ("^", "\\^{}")):
            parts[i] = parts[i].replace(a, b)
    return "$".join(parts)


class DerivedModel:
    """A model with its kinematics, kinetics, derivation steps and numeric functions.

    Nothing heavy happens in ``derive()``: the kinematics (E^(α), ω^(α), ẋ^(α)), B, M*, N* q̇ and F*
    are built on first use, the lambdified functions on the first numeric call and the C library by
    :meth:`compile` (whose recursive path needs none of the symbolic results); a step that takes
    more than a second reports itself (:mod:`mfm_sym.progress`).
    """

    def __init__(self, model: Model):
        if not model.bodies:
            raise ModelError(f"model {model.name!r} has no bodies")
        self.model = model
        self.names = dict(model.latex_names)

    @cached_property
    def kinematics(self) -> Kinematics:
        """E^(α), ω^(α), ẋ^(α), [B] (Eq. 6–33), built on first use: the compiled path by the tree
        (:meth:`compile`) never needs them, and a deep chain's nested rotation products take minutes."""
        with stage(f"model {self.model.name!r}: symbolic kinematics"):
            return Kinematics(self.model)

    @cached_property
    def kinetics(self) -> Kinetics:
        """[M], {Q}, M*, N* q̇, F* (Eq. 40–61), on first use."""
        return Kinetics(self.kinematics)

    # ------------------------------------------------------------------ symbolic results
    @property
    def B(self) -> sp.Matrix:
        """[B] (Eq. 32–33)."""
        return self.kinematics.B

    @property
    def M(self) -> sp.Matrix:
        """[M] (Eq. 40)."""
        return self.kinetics.M

    @property
    def D(self) -> sp.Matrix:
        """[D] (Eq. 49)."""
        return self.kinetics.D

    @property
    def Q(self) -> sp.Matrix:
        """{Q} (Eq. 54)."""
        return self.kinetics.Q

    @property
    def M_star(self) -> sp.Matrix:
        """[M*] = [B]ᵀ[M][B] (Eq. 61)."""
        return self.kinetics.M_star

    @property
    def N_star(self) -> sp.Matrix:
        """[N*] = [B]ᵀ([M][Ḃ] + [D][M][B]) (Eq. 61)."""
        return self.kinetics.N_star

    @property
    def N_star_qdot(self) -> sp.Matrix:
        """{N* q̇} (Eq. 61)."""
        return self.kinetics.N_star_qdot

    @property
    def F_star(self) -> sp.Matrix:
        """{F*} = [B]ᵀ{Q} (Eq. 57)."""
        return self.kinetics.F_star

    def latex(self, expr) -> str:
        """LaTeX of any expression of this model, in the thesis's notation."""
        return printing.latex(expr, self.names)

    def free_equations(self) -> tuple[sp.Matrix, sp.Matrix, sp.Matrix]:
        """(M*_ff, rhs_f, q̈_f) with M*_ff q̈_f = rhs_f for the free coordinates.

        rhs_f = (F* − N* q̇)_f − M*_fp q̈_p, where the prescribed accelerations q̈_p appear as the
        symbols ``<name>_ddot`` (their values are the prescriptions' second derivatives).
        """
        m = self.model
        speeds = m.speeds
        free = [speeds.index(u) for u in m.free_speeds]
        pres = [speeds.index(u) for u in m.prescribed_speeds]
        Ms, h = self.M_star, self.F_star - self.N_star_qdot
        qdd_p = sp.Matrix([sp.Symbol(speeds[i].name.replace("_dot", "_ddot"), real=True) for i in pres])
        rhs = h.extract(free, [0])
        if pres:
            rhs -= Ms.extract(free, pres) * qdd_p
        qdd_f = sp.Matrix([sp.Symbol(speeds[i].name.replace("_dot", "_ddot") if speeds[i].name.endswith("_dot")
                                     else f"{speeds[i].name}_dot", real=True) for i in free])
        return Ms.extract(free, free), rhs, qdd_f

    def equations_of_motion(self) -> list[tuple[list, sp.Expr, sp.Expr]]:
        """Eq. (61) row by row, as shown to a reader: ([(M*_ij, q̈_j) for each j], (N* q̇)_i, F*_i).

        The entries are simplified for reading (:mod:`mfm_sym.readable`); the raw forms are
        :attr:`M_star`, :attr:`N_star_qdot` and :attr:`F_star`.
        """
        qdd = [_acceleration(u) for u in self.model.speeds]
        Ms, Nq, F = self.M_star, self.N_star_qdot, self.F_star
        rows = []
        for i in range(Ms.rows):
            inertia = [(_display(Ms[i, j]), qdd[j]) for j in range(Ms.cols)]
            rows.append((inertia, _display(Nq[i]), _display(F[i])))
        return rows

    def _repr_markdown_(self) -> str:
        m = self.model
        lines = [f"**{m.name}** ({m.dim}D, {len(m.bodies)} bodies): {m.description}", "",
                 "| α | body | parent | joint |", "|---|---|---|---|"]
        for b in m.bodies:
            lines.append(f"| {b.index} | {b.name} | {b.parent or 'inertial'} | {type(b.joint).__name__} |")
        lines += ["", "Essential velocities: $" + self.latex(self.kinematics.qdot.T) + "^T$"]
        return "\n".join(lines)

    # ------------------------------------------------------------------ numeric interface
    # The derivation is lazy: B, M*, N* and F* are built on first use, and the numeric functions
    # on the first numeric call (``dm.numeric``) or by ``dm.compile()``; steps over a second are
    # reported (mfm_sym.progress).
    @cached_property
    def numeric_equations(self):
        """The expressions the numeric backends evaluate (:class:`mfm_sym.numeric.Equations`)."""
        from .numeric.equations import Equations

        return Equations(self.model, lambda: self.kinematics, lambda: self.kinetics)

    @cached_property
    def numeric(self):
        """The lambdified functions (:class:`mfm_sym.numeric.LambdifiedModel`, built on first use)."""
        LambdifiedModel = numeric_layer("numeric.lambdified", "DerivedModel.numeric").LambdifiedModel
        return LambdifiedModel(self.model, self.kinematics, self.kinetics, self.numeric_equations)

    def compile(self, *, cache_dir=None, opt: str = "-O2", explicit: bool | None = None):
        """The model built into a shared library: the same numeric interface as :attr:`numeric`,
        batches looped in C, whole simulations in C. Needs a C compiler.

        Two paths (the object's ``dynamics`` says which): ``"recursive"``, the passes that follow the
        tree (:class:`mfm_sym.numeric.tree_compiled.TreeCompiledModel`: u̇ by the articulated-body
        recursion, code and build linear in the bodies, no symbolic M* needed), and ``"explicit"``,
        the generated C of Eq. 61 (:class:`mfm_sym.numeric.CompiledModel`). By default the recursive
        path is taken for a model it can evaluate (no prescribed motion, no loads besides gravity and
        actuators) with at least ``RECURSIVE_FROM_SPEEDS`` (7) speeds: below, the explicit library's
        single calls run as fast or faster and it builds in about a second (``benchmarks/bench_compile_paths.py``).
        ``explicit=True`` forces Eq. 61; ``explicit=False`` the recursive path (an error names why a
        model cannot take it).

        The library is cached on disk (``cache_dir``, else ``$MFM_CACHE_DIR``, else
        ``~/.cache/mfm_sym``), keyed by a hash of the source, compiler and flags; one object per
        derived model, cache folder and path is kept.
        """
        from .numeric.compiled import CompiledModel
        from .numeric.recursive import RecursiveError
        from .numeric.tree_compiled import RECURSIVE_FROM_SPEEDS, TreeCompiledModel, tree_path_applies

        if explicit:
            tree = False
        else:
            why = tree_path_applies(self.model)
            if explicit is False and why is not None:
                raise RecursiveError(f"model {self.model.name!r}: compile(explicit=False): the recursive path "
                                     f"cannot evaluate it ({why})")
            tree = why is None and (explicit is False or len(self.model.speeds) >= RECURSIVE_FROM_SPEEDS)
        key = (str(cache_dir) if cache_dir is not None else None, opt, tree)
        cache = self.__dict__.setdefault("_compiled", {})
        if key not in cache:
            cls = TreeCompiledModel if tree else CompiledModel
            cache[key] = cls(self, cache_dir=cache_dir, opt=opt)
        return cache[key]

    @property
    def coordinates(self) -> list[str]:
        """Names of the free configuration q, in order (free base: x, then R row-major)."""
        return [s.name for s in self.model.free_coordinates]

    @property
    def speeds(self) -> list[str]:
        """Names of the free essential velocities u, in order."""
        return [s.name for s in self.model.free_speeds]

    @property
    def parameters(self) -> list[str]:
        """Names of the parameters p, in model order (see :attr:`Model.parameters`)."""
        return [s.name for s in self.model.parameters]

    @property
    def default_parameters(self) -> dict[str, float]:
        """Default values by name that the model carries (a URDF's masses and inertias, say)."""
        return {n: self.model.default_parameters[n] for n in self.parameters if n in self.model.default_parameters}

    # ------------------------------------------------------------------ inputs and linearisation
    # (mfm_sym.linearization: exact Jacobians in tangent coordinates on SO(3), equilibria)
    @property
    def inputs(self) -> list[str]:
        """Names of the inputs w, in order (:attr:`Model.inputs`: the actuators unless
        :meth:`Model.set_inputs` names others). They are parameters too: the numeric functions take
        them by name in ``p``; :meth:`linearize` and generated code take them as a vector in this order."""
        return [s.name for s in self.model.inputs]

    @property
    def tangent_coordinates(self) -> list[str]:
        """Names of the configuration part of the linearised state: the free coordinates, each rotation
        matrix replaced by its δθ^(α) (3 body components; see :mod:`mfm_sym.linearization`)."""
        return list(self.linear.layout.names)

    @cached_property
    def linear(self):
        """The symbolic Jacobians (:class:`mfm_sym.linearization.Jacobians`, derived on first use)."""
        from .linearization import Jacobians

        return Jacobians(self)

    def linearize(self, q, u, p, inputs=None, t=0.0, *, locked: Sequence[str] = (), backend=None):
        """(A, B) with δẏ ≈ A δy + B δw at (t, q, u): y = (δq, δu) in tangent coordinates
        (:attr:`tangent_coordinates`, then :attr:`speeds`; a rotation R^(α) perturbed as
        R^(α) exp(δθ̃), see :mod:`mfm_sym.linearization`), w = :attr:`inputs`.

        ``inputs``: a vector in :attr:`inputs` order or a dict by name (else their values are taken
        from ``p``). ``locked``: joint coordinates held still by their brakes (their rows and
        columns are left out and M* is restricted to the others; their speeds must be 0).
        A state that is not an equilibrium is allowed: A, B are then the Jacobians there.
        ``backend``: evaluates M* and the forcing (default :attr:`numeric`; ``self.compile()`` works too).
        """
        from .linearization import input_parameters

        pv = input_parameters(self, p, inputs)
        return self.linear.evaluate(t, q, u, pv, backend=backend, locked=locked)

    def jacobians(self, t, q, u, p, inputs=None, *, backend=None):
        """(∂ẏ/∂y, ∂ẏ/∂w) in tangent coordinates: :meth:`linearize` with the time first."""
        return self.linearize(q, u, p, inputs, t, backend=backend)

    def equilibrium(self, p, inputs=None, *, q0=None, t=0.0, fixed: Sequence[str] = (),
                    solve_inputs: Sequence[str] = (), unbalanced: Sequence[str] = (), tol: float = 1e-9,
                    max_iter: int = 50, backend=None):
        """A static equilibrium (u = 0, u̇ = 0) near ``q0`` (default: zero coordinates, R = I), by Newton's
        method with the exact Jacobians (:class:`mfm_sym.linearization.Equilibrium`).

        ``fixed``: coordinates kept at their ``q0`` values (a crane at a chosen slew angle);
        ``solve_inputs``: inputs solved for too (the torque that holds the boom); ``unbalanced``: speeds
        whose accelerations may stay (the yaw of the ship afloat, which has no restoring, while its
        small-angle righting moment has a vertical part R31 R32 Δ g (GMl − GMt) at heel and trim together). Neutral directions
        (position, heading of a floating ship) keep their start values. No convergence raises
        :class:`mfm_sym.linearization.EquilibriumError` with the residual.
        """
        from .linearization import input_parameters

        pv = input_parameters(self, p, inputs)
        return self.linear.equilibrium(pv, q0, t_val=t, fixed=fixed, solve_inputs=solve_inputs,
                                       unbalanced=unbalanced, tol=tol,
                                       max_iter=max_iter, backend=backend)

    def to_casadi(self):
        """The equations and their exact Jacobians as ``casadi.Function`` objects with named arguments t, q, u,
        p (parameters that are not inputs), w (inputs) (:mod:`mfm_sym.codegen.casadi`; needs casadi)."""
        cache = self.__dict__.get("_casadi")
        if cache is None:
            from .codegen.casadi import to_casadi

            cache = self.__dict__["_casadi"] = to_casadi(self)
        return cache

    # Every numeric function below also takes ``inputs=``: the input values as a vector in :attr:`inputs`
    # order (or a dict by name), put into ``p`` (which then need not hold them).
    def _with_inputs(self, p, inputs):
        """``p`` with the ``inputs`` (a vector in :attr:`inputs` order or a dict) put in; ``p`` itself without."""
        if inputs is None:
            return p
        from .linearization import input_parameters

        return input_parameters(self, p, inputs)

    def mass_matrix(self, t, q, p, inputs=None):
        """M*(t, q, p) over the free essential velocities."""
        return self.numeric.mass_matrix(t, q, self._with_inputs(p, inputs))

    def forcing(self, t, q, u, p, inputs=None):
        """forcing(t, q, u, p) with mass_matrix · u̇ = forcing."""
        return self.numeric.forcing(t, q, u, self._with_inputs(p, inputs))

    def mass_matrix_and_forcing(self, t, q, u, p, inputs=None):
        """(mass_matrix, forcing) from one evaluation (M* computed once)."""
        return self.numeric.mass_matrix_and_forcing(t, q, u, self._with_inputs(p, inputs))

    def inverse_dynamics(self, t, q, u, u_dot, p, inputs=None):
        """Generalized forces M* u̇ − forcing the free speeds need for the accelerations ``u_dot``."""
        return self.numeric.inverse_dynamics(t, q, u, u_dot, self._with_inputs(p, inputs))

    def rhs(self, t, y, p, inputs=None):
        """d/dt [q, u] for solve_ivp."""
        return self.numeric.rhs(t, y, self._with_inputs(p, inputs))

    def qdot(self, t, q, u, p, inputs=None):
        """Rates of the configuration (Ṙ = R ω̃ row-major for a free base)."""
        return self.numeric.qdot(t, q, u, self._with_inputs(p, inputs))

    def accelerations(self, t, q, u, p, inputs=None):
        """u̇, solved numerically."""
        return self.numeric.accelerations(t, q, u, self._with_inputs(p, inputs))

    def energy(self, t, q, u, p, inputs=None):
        """(K, U)."""
        return self.numeric.energy(t, q, u, self._with_inputs(p, inputs))

    def momenta(self, t, q, u, p, inputs=None):
        """(total linear momentum, angular momentum about the origin), inertial components."""
        return self.numeric.momenta(t, q, u, self._with_inputs(p, inputs))

    def joint_forces(self, t, q, u, p, inputs=None):
        """Generalized forces the prescribed joints need (inverse dynamics)."""
        return self.numeric.joint_forces(t, q, u, self._with_inputs(p, inputs))

    # ------------------------------------------------------------------ the derivation
    @cached_property
    def derivation(self) -> Derivation:
        """The ordered steps (see the module docstring)."""
        return Derivation(f"Derivation of the equations of motion: {self.model.name}", self._steps(), self.names)

    def _steps(self) -> list[Step]:
        kin, kn, m, names = self.kinematics, self.kinetics, self.model, self.names
        L = dict(render=None, names=names, simplify=False)      # printed as computed
        LD = dict(render=None, names=names, simplify=True)      # simplified for reading
        steps: list[Step] = []
        for bk in kin.bodies:
            b = bk.body
            a = b.index
            p = m.body(b.parent).index if b.parent else None
            rel = f"{a}/{p}" if p else f"{a}"
            if isinstance(b.joint, Free) or p is None:
                steps.append(Step(f"Frame connection of body {a} ({b.name})", "6" if p is None else "7",
                                  "Position and orientation of the body frame seen from the inertial frame.",
                                  f"E^{{({a})}}", lambda bk=bk: bk.E, **LD))
            else:
                steps.append(Step(f"Relative frame connection of body {a} ({b.name})", "7",
                                  f"The {type(b.joint).__name__.lower()} joint: rotation $R^{{({rel})}}$ and position $s^{{({rel})}}$ "
                                  f"of body {a}'s centre of mass in the frame of body {p}.",
                                  f"E^{{({rel})}}", lambda bk=bk: bk.E_rel, **LD))
                steps.append(Step(f"Frame connection of body {a} ({b.name})", "8",
                                  "Composition along the tree.",
                                  f"E^{{({a})}} = E^{{({p})}} E^{{({rel})}}", lambda bk=bk: bk.E, **LD))
            steps.append(Step(f"Time rate of the frame connection of body {a}", "11",
                              r"$\Omega = E^{-1}\dot{E}$: the angular velocity matrix $\tilde{\omega}$ and the velocity in body components.",
                              f"\\Omega^{{({a})}} = \\left(E^{{({a})}}\\right)^{{-1}} \\dot{{E}}^{{({a})}}",
                              lambda bk=bk: bk.Omega, **LD))
            depth = len(m.path_to_root(b.name)) - 1  # 0: from the inertial frame, 1: crane-like, 2+: boom-like
            eq_w, eq_x = (("15", "16"), ("22", "23"))[depth] if depth < 2 else ("28", "30")
            steps.append(Step(f"Angular velocity of body {a}", eq_w,
                              "Body components; written linearly in the essential velocities.",
                              f"\\omega^{{({a})}}", lambda bk=bk: bk.omega, **LD))
            steps.append(Step(f"Velocity of the centre of mass of body {a}", eq_x,
                              "Inertial components.", f"\\dot{{x}}^{{({a})}}_{{C}}", lambda bk=bk: bk.xdot, **LD))
        steps.append(Step("Essential generalized velocities", "31",
                          "The independent velocities of the model, in order.", "\\{\\dot{q}\\}",
                          lambda: kin.qdot, **L))
        steps.append(Step("The B matrix", "32",
                          r"$\{\dot{X}\} = [B]\{\dot{q}\}$: $B$ is the Jacobian of the velocity list in the essential velocities, "
                          r"shown by blocks (rows: $\dot{x}^{(\alpha)}$, $\omega^{(\alpha)}$; columns: the joints).",
                          "[B]", lambda: kin.B_blocks(), lambda blocks: _render_blocks("B", blocks, names)))
        steps.append(Step("Time derivative of B", "",
                          r"$\dot{B}$ (used in Eq. 61) by the chain rule, with $\dot{R} = R\tilde{\omega}$ for a free base and joint rates for joint angles.",
                          "[\\dot{B}]", lambda: kin.B_dot, **LD))
        steps.append(Step("The mass matrix", "40",
                          "Masses for the translations, inertia about the centre of mass in body axes.",
                          "[M]", lambda: kn.M, **L))
        steps.append(Step("Variation of the frame connection", "42",
                          r"$\delta\Pi^{(\alpha)} = (E^{(\alpha)})^{-1}\delta E^{(\alpha)}$: the virtual rotation $\delta\tilde{\pi}$ and the virtual displacement.",
                          "\\delta\\Pi^{(\\alpha)}", lambda: sp.Matrix([[sp.Symbol("\\delta\\tilde{\\pi}^{(\\alpha)}"),
                                                                         sp.Symbol("R^{(\\alpha)T}\\delta x^{(\\alpha)}")],
                                                                        [0, 0]]), **L))
        restr = derive_restriction(m.dim)
        for i, (label, expr) in enumerate(restr.lines):
            steps.append(Step(f"Restricted variation, line {i + 1}", "46",
                              r"Commuting $\delta$ and $d/dt$ on a family $R(t, \epsilon)$ and using $R^T R = I$.", label,
                              lambda expr=expr: expr, **L))
        steps.append(Step("Restricted variation, result", "46",
                          r"$\delta\omega - \frac{d}{dt}\delta\pi = A\,\delta\pi$, with $A$ read off by sympy.",
                          "A", lambda: restr.A, **L))
        steps.append(Step("The D matrix", "49",
                          r"Block-diagonal, with $A = \tilde{\omega}^{(\alpha)}$ on the rotational blocks.",
                          "[D]", lambda: kn.D, **L))
        steps.append(Step("Applied forces and moments", "54",
                          "Forces in inertial components, moments in body components, actuator pairs.",
                          "\\{Q\\}", lambda: kn.Q, **LD))
        steps.append(Step("Generalized forces", "57", r"$\{F^*\} = [B]^T\{Q\}$.", "\\{F^{*}\\}", lambda: kn.F_star, **LD))
        steps.append(Step("Hamilton's principle", "59",
                          r"Integrating $\delta\int (K - U)\,dt + \int \delta W\,dt = 0$ by parts with the restriction (Eq. 46):",
                          "", lambda: None,
                          lambda _: "\\{\\delta\\tilde{X}\\}^{T}\\left(\\{\\dot{H}\\} + [D]\\{H\\} - \\{Q\\}\\right) = 0,"
                                    "\\quad \\{H\\} = [M][B]\\{\\dot{q}\\}"))
        steps.append(Step("Reduced mass matrix", "61", r"$[M^*] = [B]^T[M][B]$.", "[M^{*}]", lambda: kn.M_star, **LD))
        steps.append(Step("Velocity term", "61", r"$[N^*]\{\dot{q}\} = [B]^T([M][\dot{B}] + [D][M][B])\{\dot{q}\}$.", "[N^{*}]\\{\\dot{q}\\}",
                          lambda: kn.N_star_qdot, **LD))
        steps.append(Step("Equations of motion", "61",
                          r"$[M^*]\{\ddot{q}\} + [N^*]\{\dot{q}\} = \{F^*\}$, row by row: one equation for each essential velocity.",
                          "", lambda: self.equations_of_motion(),
                          lambda rows: _render_equations(rows, names)))
        if m.prescriptions:
            steps.append(Step("Prescribed motions", "64",
                              "Coordinates given as functions of time: their rows give the joint torques needed.",
                              "", lambda: [sp.Eq(q, pr.angle) for q, pr in m.prescriptions.items()],
                              lambda e: ",\\quad ".join(printing.latex(x, names) for x in e)))
        return steps

    # ------------------------------------------------------------------ joint reactions
    def reaction_forces(self, t, q, u, p, u_dot=None):
        """Each joint's force and moment on its child body, by body name (:mod:`mfm_sym.reactions`)."""
        from .reactions import reaction_forces

        return reaction_forces(self, t, q, u, p, u_dot)


def derive(model: Model) -> DerivedModel:
    """Derive the MFM equations of motion of ``model`` (see :class:`DerivedModel`)."""
    if not isinstance(model, Model):
        raise TypeError(f"derive needs a mfm_sym Model, got {type(model).__name__}")
    return DerivedModel(model)
