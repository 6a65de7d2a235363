"""The exercise bank: parametrised templates whose expected answers mfm_sym computes.

A *template* (one per exercise id, such as ``ch04.pendulum.B``) draws its parameters (geometry,
axes, which body, prescribed motions, numbers) from a seeded generator and builds the expected
answer with mfm_sym (``derive``, the kinematics, the Lie layer); no answer is stored by hand.
:func:`exercise` gives one *variant* (an :class:`Exercise`) for an id and a seed; the same
(id, seed) always gives the same variant, on any machine (the seed is hashed with SHA-256,
never with Python's ``hash()``).

Templates live in :mod:`mfm_sym.exercises.templates` (one module per book chapter) and are
registered with :func:`template`.

>>> from mfm_sym.exercises import exercise, list_exercises
>>> ex = exercise("ch04.pendulum.B", seed=1)
>>> ex.parts
['B']
>>> ex.check(ex.answer_text()).status            # the key, typed as text
'correct'
>>> ex.check("[0, 0, 1]").status
'incorrect'
>>> "ch04.pendulum.B" in list_exercises(prefix="ch04.")
True
"""

from __future__ import annotations

import hashlib
import re
from dataclasses import dataclass, field, replace
from functools import lru_cache, partial
from typing import Callable, Iterable, Mapping, Sequence

import numpy as np
import sympy as sp
from sympy.printing.str import StrPrinter

from .equivalence import (
    Verdict,
    check_equivalent,
    export_for_browser,
    with_stage,
)
from .equivalence import is_rotation as _is_rotation
from .equivalence import is_skew as _is_skew
from .equivalence import is_symmetric_positive_definite as _is_spd
from .safe_parse import (
    DEFAULT_LIMITS,
    AnswerError,
    Limits,
    Vocabulary,
    canonical_name,
    display_name,
    equivalent_names,
    parse_answer,
    spellings,
)
from .safe_parse import GREEK_LETTERS as _GREEK_LETTERS
from .safe_parse import _name_parts

_GREEK_NAMES = frozenset(_GREEK_LETTERS.values())

__all__ = [
    "Part",
    "WrongAnswer",
    "SymbolInfo",
    "Spec",
    "Draw",
    "Exercise",
    "Grade",
    "ExerciseTemplate",
    "template",
    "exercise",
    "list_exercises",
    "get_template",
    "answer_text",
    "variant_seed",
    "BankError",
    "STRUCTURES",
]

#: Structural checks a part may declare (run on the expected answer in the tests, and on a wrong
#: student answer to explain what is wrong with it).
STRUCTURES = ("rotation", "skew", "spd", "frame_connection", "omega_matrix")

_ID_PATTERN = re.compile(r"^ch(0[1-9]|1[0-9])\.[a-z][a-z0-9_]*(\.[A-Za-z][A-Za-z0-9_]*)+$")
_N_POINTS = 10
_POSITIVE_RANGE = (0.5, 2.0)


class BankError(ValueError):
    """An unknown exercise id or part, or a malformed template (the message names it)."""


# ------------------------------------------------------------------------------------ printing


class _AnswerPrinter(StrPrinter):
    """sympy's str printer, with the spellings the safe parser accepts (``abs``, ``exp(1)``,
    matrices as ``[[a, b], [c, d]]`` and column vectors as ``[a, b, c]``)."""

    def _print_Abs(self, expr):
        return f"abs({self._print(expr.args[0])})"

    def _print_Exp1(self, expr):
        return "exp(1)"

    def _print_MatrixBase(self, M):
        if M.cols == 1:
            return "[" + ", ".join(self._print(e) for e in M) + "]"
        rows = ("[" + ", ".join(self._print(M[i, j]) for j in range(M.cols)) + "]" for i in range(M.rows))
        return "[" + ", ".join(rows) + "]"

    _print_ImmutableDenseMatrix = _print_MatrixBase
    _print_MutableDenseMatrix = _print_MatrixBase
    _print_ImmutableMatrix = _print_MatrixBase
    _print_Matrix = _print_MatrixBase


def answer_text(expr: "sp.Expr | sp.MatrixBase", order: str | None = None) -> str:
    """``expr`` as text that :func:`~mfm_sym.exercises.safe_parse.parse_answer` reads back to the
    same value (``order`` is a sympy term order such as ``"rev-lex"``).

    >>> import sympy as sp
    >>> x = sp.Symbol("x")
    >>> answer_text(sp.Matrix([[abs(x), sp.E], [x**2 / 2, 1]]))
    '[[abs(x), exp(1)], [x**2/2, 1]]'
    >>> answer_text(sp.Matrix([x, 1]))
    '[x, 1]'
    """
    settings = {"order": order} if order else {}
    return _AnswerPrinter(settings).doprint(expr)


# ------------------------------------------------------------------------------------ the parts


@dataclass(frozen=True)
class Part:
    """One graded answer of an exercise: its ``name`` (such as ``"B"``), what to give
    (Markdown), the expected sympy answer and the checks that apply to it."""

    name: str
    expected: "sp.Expr | sp.ImmutableMatrix"
    ask: str = ""
    structure: str | None = None
    rtol: float = 1e-8
    points: float = 1.0
    #: hints (Markdown) shown on request, in order
    hints: tuple[str, ...] = ()
    #: named wrong answers: a student whose answer equals one is told its feedback
    wrong: tuple["WrongAnswer", ...] = ()


@dataclass(frozen=True)
class WrongAnswer:
    """A typical mistake of a part: its ``name`` (``"B transposed"``), the answer it gives (computed,
    never typed) and the ``feedback`` a student who gives it is told."""

    name: str
    answer: "sp.Expr | sp.ImmutableMatrix"
    feedback: str


@dataclass(frozen=True)
class SymbolInfo:
    """A name the student may type, the quantity it stands for and what it means."""

    name: str
    quantity: sp.Symbol
    meaning: str
    positive: bool = False
    range: tuple[float, float] | None = None
    aliases: tuple[str, ...] = ()
    #: (matrix name, row, column), 1-based, when the symbol is an entry of a rotation matrix: the
    #: checker then samples it with the matrix's other entries as a random rotation (on SO(3))
    rotation: tuple[str, int, int] | None = None


@dataclass
class Spec:
    """What a template builds for one variant."""

    prompt: str
    parts: list[Part]
    symbols: list[SymbolInfo]
    params: dict = field(default_factory=dict)
    title: str = ""


class Draw:
    """The seeded random choices of one variant (numpy's PCG64 from a SHA-256 of id and seed)."""

    def __init__(self, exercise_id: str, seed: int):
        digest = hashlib.sha256(f"mfm-exercise|{exercise_id}|{int(seed)}".encode()).digest()
        self.rng = np.random.default_rng(int.from_bytes(digest[:8], "little"))

    def choice(self, options: Sequence):
        """One of ``options`` (any objects)."""
        return options[int(self.rng.integers(len(options)))]

    def sample(self, options: Sequence, k: int) -> list:
        """``k`` distinct elements of ``options``, in random order."""
        idx = self.rng.choice(len(options), size=k, replace=False)
        return [options[int(i)] for i in idx]

    def integer(self, lo: int, hi: int, nonzero: bool = False) -> int:
        """An integer in [lo, hi] (not 0 when ``nonzero``)."""
        while True:
            v = int(self.rng.integers(lo, hi + 1))
            if v or not nonzero:
                return v

    def decimal(self, lo: float, hi: float, digits: int = 1) -> sp.Rational:
        """A number with ``digits`` decimals in [lo, hi], as an exact rational."""
        scale = 10**digits
        return sp.Rational(int(self.rng.integers(round(lo * scale), round(hi * scale) + 1)), scale)


# ------------------------------------------------------------------------------------ templates


@dataclass(frozen=True)
class ExerciseTemplate:
    """A registered template: its id, title, a one-line summary and the builder."""

    id: str
    title: str
    summary: str
    build: Callable[[Draw], Spec]

    @property
    def chapter(self) -> str:
        """``"ch04"`` for ``ch04.pendulum.B``."""
        return self.id.split(".", 1)[0]


_REGISTRY: dict[str, ExerciseTemplate] = {}


def template(exercise_id: str, title: str, summary: str = "") -> Callable:
    """Register the decorated ``build(draw) -> Spec`` as exercise ``exercise_id``."""
    if not _ID_PATTERN.match(exercise_id):
        raise BankError(f"exercise id {exercise_id!r} must look like 'ch04.topic.name' (chapter 01-19)")

    def register(build: Callable[[Draw], Spec]) -> Callable[[Draw], Spec]:
        build.mfm_template = ExerciseTemplate(exercise_id, title, summary or title, build)
        _add(build.mfm_template)
        return build

    return register


def _add(tmpl: ExerciseTemplate) -> None:
    known = _REGISTRY.get(tmpl.id)
    if known is not None and known.build.__qualname__ != tmpl.build.__qualname__:
        raise BankError(f"exercise id {tmpl.id!r} is registered twice ({known.build.__qualname__}, "
                        f"{tmpl.build.__qualname__})")
    _REGISTRY[tmpl.id] = tmpl


def _load_templates() -> None:
    """Import the template modules and collect their templates (found by the attribute the
    decorator sets, so the registry is complete even if this module was imported twice)."""
    import sys

    from . import templates

    for name in templates.CHAPTER_MODULES:
        module = sys.modules.get(f"{templates.__name__}.{name}")
        for obj in vars(module).values() if module is not None else ():
            tmpl = getattr(obj, "mfm_template", None)
            if isinstance(getattr(tmpl, "id", None), str) and callable(getattr(tmpl, "build", None)):
                _REGISTRY.setdefault(tmpl.id, ExerciseTemplate(tmpl.id, tmpl.title, tmpl.summary, tmpl.build))
    _load_builtin_files()


_BUILTIN_FILES: list[str] = []


def _load_builtin_files() -> None:
    """Register the bank's exercises written as exercise files (``mfm_sym/exercises/builtin``), once."""
    if _BUILTIN_FILES:
        return
    _BUILTIN_FILES.append("loading")
    from pathlib import Path

    from .authoring.banks import register_bank

    _BUILTIN_FILES.extend(register_bank(Path(__file__).with_name("builtin"), builtin=True))


def list_exercises(prefix: str = "") -> list[str]:
    """The ids of every exercise whose id starts with ``prefix``, in book order."""
    _load_templates()
    return sorted(i for i in _REGISTRY if i.startswith(prefix))


def get_template(exercise_id: str) -> ExerciseTemplate:
    """The template of ``exercise_id``; :class:`BankError` with suggestions if there is none."""
    _load_templates()
    if not isinstance(exercise_id, str):
        raise BankError(f"an exercise id is a string such as 'ch04.pendulum.B', not {exercise_id!r}")
    try:
        return _REGISTRY[exercise_id]
    except KeyError:
        near = [i for i in _REGISTRY if i.split(".")[:2] == exercise_id.split(".")[:2]] or [
            i for i in _REGISTRY if i.startswith(exercise_id.split(".")[0] + ".")
        ]
        hint = f"; in that chapter: {', '.join(sorted(near))}" if near else "; see list_exercises()"
        raise BankError(f"no exercise {exercise_id!r}{hint}") from None


def variant_seed(seed: int, student: str, exercise_id: str) -> int:
    """The variant of ``exercise_id`` for ``student`` in an assignment generated with ``seed``:
    a 32-bit number from SHA-256 (stable across machines and Python versions).

    >>> variant_seed(7, "s001", "ch04.pendulum.B") == variant_seed(7, "s001", "ch04.pendulum.B")
    True
    """
    digest = hashlib.sha256(f"mfm-assignment|{int(seed)}|{student}|{exercise_id}".encode()).digest()
    return int.from_bytes(digest[:4], "little")


# ------------------------------------------------------------------------------------ verdicts


@dataclass(frozen=True)
class Grade:
    """The verdicts of every part of one exercise, and the score."""

    exercise_id: str
    seed: int
    verdicts: dict[str, Verdict]
    points: dict[str, float]

    @property
    def score(self) -> float:
        """Points earned: a part's points when it is correct, else 0."""
        return sum(self.points[p] for p, v in self.verdicts.items() if v.status == "correct")

    @property
    def max_score(self) -> float:
        return sum(self.points.values())


def _combined(verdicts: Mapping[str, Verdict]) -> Verdict:
    wrong = [p for p, v in verdicts.items() if v.status != "correct"]
    if not wrong:
        return with_stage(Verdict("correct", f"all {len(verdicts)} parts are correct", method="parts"))
    status = "invalid" if all(verdicts[p].status == "invalid" for p in wrong) else "incorrect"
    if any(verdicts[p].status == "undecided" for p in wrong) and status != "invalid":
        status = "undecided" if all(verdicts[p].status in ("undecided", "correct") for p in verdicts) else status
    listed = "; ".join(f"{p}: {verdicts[p].message}" for p in wrong)
    right = len(verdicts) - len(wrong)
    return with_stage(Verdict(status, f"{right} of {len(verdicts)} parts correct ({listed})", kind="parts",
                              method="parts"))


# ------------------------------------------------------------------------------------ exercises


class Exercise:
    """One variant of an exercise: prompt, parts, allowed symbols, and the checker.

    ``prompt`` is Markdown with LaTeX math; ``parts`` the part names; ``symbols`` maps each name
    the student may type to its meaning; ``params`` holds the variant's random choices.
    """

    def __init__(self, tmpl: ExerciseTemplate, seed: int):
        if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
            raise BankError(f"exercise {tmpl.id!r}: the seed must be a whole number >= 0, not {seed!r}")
        self.id = tmpl.id
        self.seed = int(seed)
        self.template = tmpl
        spec = tmpl.build(Draw(tmpl.id, self.seed))
        self.title = spec.title or tmpl.title
        self.params = dict(spec.params)
        self._parts = {p.name: p for p in spec.parts}
        if len(self._parts) != len(spec.parts) or not spec.parts:
            raise BankError(f"exercise {tmpl.id!r}: parts must be named uniquely, got {[p.name for p in spec.parts]}")
        self._symbol_info = list(spec.symbols)
        mapping: dict[str, sp.Basic] = {}
        for info in spec.symbols:
            for name in (info.name, *info.aliases):
                mapping.setdefault(canonical_name(name), info.quantity)
        for info in spec.symbols:  # then every spelling of those names (J_2, J₂ for J2), unless taken
            for name in (info.name, *info.aliases):
                for other in equivalent_names(name):
                    mapping.setdefault(other, info.quantity)
        self.vocabulary = Vocabulary.build(mapping, limits=_limits_for(spec.parts))
        #: the rotation matrices whose entries are symbols, as arrays of those (None where an entry
        #: is not a symbol of the exercise); sampled on SO(3) (or SO(2))
        self.rotations = _rotation_groups(spec.symbols)
        self.ranges = {
            info.quantity: info.range or _POSITIVE_RANGE
            for info in spec.symbols
            if info.positive or info.range is not None
        }
        for part in spec.parts:
            if part.structure is not None and part.structure not in STRUCTURES:
                raise BankError(f"exercise {tmpl.id!r}, part {part.name!r}: unknown structure {part.structure!r}")
            # the expected answer uses only allowed symbols (raises ValueError naming the others)
            export_for_browser(part.expected, self.vocabulary, n_points=1, seed=0, ranges=self.ranges, rotations=self.rotations)
        #: the problem as the template wrote it (Markdown), without the parts and names appended
        self.body = spec.prompt.strip()
        self.statement = self._statement(spec.prompt)
        #: Markdown + LaTeX: a title line naming the id and the variant, then :attr:`statement`
        self.prompt = f"**{self.title}** (`{self.id}`, variant {self.seed})\n\n{self.statement}"

    # ------------------------------------------------------------------ description
    @property
    def chapter(self) -> str:
        return self.template.chapter

    @property
    def parts(self) -> list[str]:
        """Names of the parts, in order."""
        return list(self._parts)

    @property
    def symbols(self) -> dict[str, str]:
        """The names the student may type → their meaning (aliases listed in the meaning)."""
        out = {}
        for info in self._symbol_info:
            extra = f" (also {', '.join(info.aliases)})" if info.aliases else ""
            out[info.name] = info.meaning + extra
        return out

    def part(self, name: str | None = None) -> Part:
        """The :class:`Part` called ``name`` (the only one when ``None``)."""
        if name is None:
            if len(self._parts) > 1:
                raise BankError(f"exercise {self.id!r} has parts {self.parts}: name one (part=...)")
            return next(iter(self._parts.values()))
        try:
            return self._parts[name]
        except (KeyError, TypeError):
            raise BankError(f"exercise {self.id!r} has no part {name!r}; its parts are {self.parts}") from None

    def expected(self, part: str | None = None):
        """The expected answer (sympy) of ``part``."""
        return self.part(part).expected

    def answer_text(self, part: str | None = None) -> str:
        """The expected answer of ``part`` as text the checker accepts (for answer keys)."""
        return answer_text(self.part(part).expected)

    def answer_latex(self, part: str | None = None) -> str:
        """The expected answer of ``part`` as LaTeX in the book's notation (``\\dot{\\theta}_{1}``,
        ``J_{2}``; never ``\\theta_{dot}``), for answer keys and revealed answers."""
        return self.latex(self.part(part).expected)

    def latex(self, expr) -> str:
        """``expr`` (a key, or a parsed student answer) as LaTeX in the book's notation."""
        names = {q: latex_name(self.vocabulary.name_of(q)) for q in self.vocabulary.quantities}
        return sp.latex(expr, symbol_names=names, mat_delim="[")

    def _statement(self, body: str) -> str:
        """The problem, the parts to give, the names allowed and the answer syntax (Markdown)."""
        lines = [body.strip(), ""]
        if len(self._parts) > 1:
            lines.append("Give each part:")
            lines.append("")
            lines += [f"* **{p.name}**: {p.ask}" for p in self._parts.values()]
            lines.append("")
        elif next(iter(self._parts.values())).ask:
            lines += [f"Give {next(iter(self._parts.values())).ask}.", ""]
        if self._symbol_info:
            names = ", ".join(f"`{i.name}` ({i.meaning})" for i in self._symbol_info)
            lines.append(f"Names you may use: {names}.")
        else:
            lines.append("The answer is a number: no names are needed.")
        lines.append("")
        lines.append(
            "Write products with `*` or a space, powers with `^`, matrices as `[[a, b], [c, d]]` "
            "and column vectors as `[a, b, c]` or `{a, b, c}`; subscripts as `J2`, `J_2` or `J₂`, rates as "
            "`theta_dot` or `θ̇`."
        )
        return "\n".join(lines)

    def _repr_markdown_(self) -> str:
        return self.prompt

    def __repr__(self) -> str:
        return f"Exercise({self.id!r}, seed={self.seed}, parts={self.parts})"

    # ------------------------------------------------------------------ checking
    def check_seed(self, part: str | None = None) -> int:
        """The seed of the sample points of ``part`` (the browser export uses the same)."""
        name = self.part(part).name
        digest = hashlib.sha256(f"mfm-points|{self.id}|{self.seed}|{name}".encode()).digest()
        return int.from_bytes(digest[:4], "little")

    def check(self, answer, part: str | None = None, *, timeout: float = 3.0) -> Verdict:
        """Check ``answer`` (untrusted text or a sympy object) against ``part``.

        For an exercise with several parts and ``part=None``, ``answer`` must map part names to
        answers; the verdict is then correct only when every part is (see :meth:`grade` for the
        per-part verdicts).  Text is parsed by the safe parser, never evaluated.
        """
        if part is None and len(self._parts) > 1:
            if isinstance(answer, Mapping):
                return _combined(self.grade(answer, timeout=timeout).verdicts)
            raise BankError(
                f"exercise {self.id!r} has parts {self.parts}: pass part=... or a mapping part -> answer"
            )
        p = self.part(part)
        verdict = check_equivalent(
            answer,
            p.expected,
            self.vocabulary,
            rtol=p.rtol,
            n_points=_N_POINTS,
            seed=self.check_seed(p.name),
            ranges=self.ranges, rotations=self.rotations,
            timeout=timeout,
        )
        if verdict.status == "incorrect" and p.structure and verdict.kind != "shape":
            hint = self._structure_hint(answer, p)
            if hint:
                verdict = replace(verdict, hints=verdict.hints + (hint,))
        if verdict.status == "incorrect" and p.wrong:
            verdict = self._named_mistake(answer, p, verdict, timeout)
        return verdict

    def _named_mistake(self, answer, p: Part, verdict: Verdict, timeout: float) -> Verdict:
        """``verdict`` with the feedback of the first named wrong answer that ``answer`` equals."""
        for wrong in p.wrong:
            same = check_equivalent(answer, wrong.answer, self.vocabulary, rtol=p.rtol, n_points=_N_POINTS,
                                    seed=self.check_seed(p.name), ranges=self.ranges, rotations=self.rotations,
                                    timeout=timeout)
            if same.status == "correct":
                return replace(verdict, message=f"{wrong.feedback} ({verdict.message})")
        return verdict

    def _structure_hint(self, answer, p: Part) -> str | None:
        try:
            student = parse_answer(answer, self.vocabulary)
        except AnswerError:
            return None
        if not isinstance(student, sp.MatrixBase):
            return None
        try:
            ok, what = structure_check(student, p.structure, self.vocabulary, self.ranges, self.rotations)
        except (ValueError, TypeError, ArithmeticError):
            return None
        return None if ok else f"your answer is not {what}"

    def grade(self, answers: Mapping[str, object], *, timeout: float = 3.0) -> Grade:
        """Check every part; a missing part is an invalid answer."""
        if not isinstance(answers, Mapping):
            raise BankError(f"exercise {self.id!r}: grade() needs a mapping part -> answer")
        unknown = [k for k in answers if k not in self._parts]
        if unknown:
            raise BankError(f"exercise {self.id!r} has no part(s) {unknown}; its parts are {self.parts}")
        verdicts = {}
        for name in self._parts:
            if name not in answers or answers[name] is None or (
                isinstance(answers[name], str) and not answers[name].strip()
            ):
                verdicts[name] = with_stage(Verdict("invalid", "no answer was given", code="empty", method="parse"))
            else:
                verdicts[name] = self.check(answers[name], name, timeout=timeout)
        return Grade(self.id, self.seed, verdicts, {n: p.points for n, p in self._parts.items()})

    def export(self, part: str | None = None, answer=None) -> dict:
        """The JSON-able data the browser checker needs for ``part`` (expected values at the
        same points as :meth:`check` uses; never the formula); with ``answer`` (a named wrong
        answer), that answer's values instead."""
        p = self.part(part)
        return export_for_browser(
            p.expected if answer is None else answer, self.vocabulary, n_points=_N_POINTS, seed=self.check_seed(p.name), rtol=p.rtol, ranges=self.ranges, rotations=self.rotations
        )


def structure_check(M, structure: str, symbols, ranges: Mapping | None = None, rotations=()) -> tuple[bool, str]:
    """(ok, description) of a structural property of the matrix ``M``, checked at random values
    (rotation-matrix entries among them at random rotations)."""
    M = sp.ImmutableMatrix(M)
    ranges = dict(ranges or {})
    is_rotation = partial(_is_rotation, rotations=rotations)
    is_skew = partial(_is_skew, rotations=rotations)
    is_symmetric_positive_definite = partial(_is_spd, rotations=rotations)
    if structure == "rotation":
        return bool(is_rotation(M, symbols, ranges=ranges)), "a rotation matrix (RᵀR = I, det R = 1)"
    if structure == "skew":
        return bool(is_skew(M, symbols, ranges=ranges)), "skew-symmetric"
    if structure == "spd":
        return bool(is_symmetric_positive_definite(M, symbols, ranges=ranges)), "symmetric positive definite"
    n = M.rows - 1
    if M.rows != M.cols or n not in (2, 3):
        return False, "a 3×3 or 4×4 matrix"
    bottom = list(M[n, :])
    if structure == "frame_connection":
        ok = all(sp.simplify(e) == 0 for e in bottom[:n]) and sp.simplify(bottom[n] - 1) == 0
        return ok and bool(is_rotation(M[:n, :n], symbols, ranges=ranges)), "of the form [[R, x], [0ᵀ, 1]] with R a rotation"
    if structure == "omega_matrix":
        ok = all(sp.simplify(e) == 0 for e in bottom)
        return ok and bool(is_skew(M[:n, :n], symbols, ranges=ranges)), "of the form [[ω̃, v], [0ᵀ, 0]] with ω̃ skew"
    raise BankError(f"unknown structure {structure!r}; choose from {STRUCTURES}")



def latex_name(name: str) -> str:
    """LaTeX of a symbol name as the book writes it: ``theta1_dot`` → ``\\dot{\\theta}_{1}``,
    ``J2`` → ``J_{2}``; other names (``R1_32``) as sympy prints them.

    >>> print(latex_name("theta1_dot"), latex_name("J2"), latex_name("x_ddot"), latex_name("Omega_0"))
    \\dot{\\theta}_{1} J_{2} \\ddot{x} \\Omega_{0}
    """
    parts = _name_parts(name)
    if parts is None:
        return sp.latex(sp.Symbol(name))
    head, digits, dot = parts
    base = sp.latex(sp.Symbol(head)) if head in _GREEK_NAMES else head
    if dot:
        base = f"\\{dot[1:]}{{{base}}}"
    return base + (f"_{{{digits}}}" if digits else "")


def _rotation_groups(symbols: Sequence[SymbolInfo]) -> tuple:
    groups: dict[str, dict[tuple[int, int], sp.Basic]] = {}
    for s in symbols:
        if s.rotation is not None:
            name, i, j = s.rotation
            groups.setdefault(name, {})[(i, j)] = s.quantity
    out = []
    for name, entries in groups.items():
        n = max(max(i, j) for i, j in entries)
        if n not in (2, 3):
            raise BankError(f"rotation {name!r}: entries must be indexed 1..2 or 1..3")
        out.append(tuple(tuple(entries.get((i, j)) for j in range(1, n + 1)) for i in range(1, n + 1)))
    return tuple(out)


def _limits_for(parts: Sequence[Part]) -> Limits:
    """The parser's limits, raised for exercises whose typed key is long (a student may write a
    rearranged form several times as long as the key)."""
    longest = max(len(answer_text(p.expected)) for p in parts)
    base = DEFAULT_LIMITS
    if 4 * longest <= base.max_length:
        return base
    return replace(base, max_length=8 * longest, max_tokens=4 * longest, max_size=max(base.max_size, 40 * longest))


@lru_cache(maxsize=512)
def _exercise(exercise_id: str, seed: int) -> Exercise:
    return Exercise(get_template(exercise_id), seed)


def exercise(exercise_id: str, seed: int = 0) -> Exercise:
    """The variant ``seed`` of exercise ``exercise_id`` (cached: the same object for the same pair)."""
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise BankError(f"exercise {exercise_id!r}: the seed must be a whole number >= 0, not {seed!r}")
    return _exercise(exercise_id, int(seed))


# ------------------------------------------------------------------------------------ helpers for templates


def symbol(name: str) -> sp.Symbol:
    """The real symbol ``name`` (the same object mfm_sym's models use)."""
    return sp.Symbol(name, real=True)


def info(name: str, meaning: str, positive: bool = False, aliases: Iterable[str] = (), range=None,
         rotation: tuple[str, int, int] | None = None) -> SymbolInfo:
    """A :class:`SymbolInfo` for the real symbol ``name`` (``aliases`` such as ``R32`` for ``R1_32``;
    the subscript, Unicode and LaTeX spellings of every name are accepted without listing them)."""
    return SymbolInfo(name, symbol(name), meaning, positive, range, tuple(aliases), rotation)


def rotation_entries(prefix: str, meaning: str = "R_{ij}", matrix: str = "R") -> list[SymbolInfo]:
    """The nine entries ``{prefix}{i}{j}`` of a rotation matrix, known also as ``R{i}{j}`` (so
    ``R_32``, ``R₃₂``), sampled together as a random rotation by the checker."""
    return [info(f"{prefix}{i}{j}", meaning.replace("{ij}", f"{i}{j}"), aliases=(f"R{i}{j}",), rotation=(matrix, i, j))
            for i in (1, 2, 3) for j in (1, 2, 3)]


#: ids of exercises registered by :func:`register_external` that are not the package's own
_EXTERNAL: set[str] = set()


def register_external(tmpl: ExerciseTemplate, *, shipped: bool = False) -> None:
    """Register (or replace) an exercise that is not one of the package's templates, such as one read
    from a course's exercise file (:mod:`mfm_sym.exercises.authoring`); cached variants are dropped.
    ``shipped``: the exercise is one of the package's own exercise files (``mfm_sym/exercises/builtin``)."""
    _load_templates()
    _REGISTRY[tmpl.id] = tmpl
    (_EXTERNAL.discard if shipped else _EXTERNAL.add)(tmpl.id)
    _exercise.cache_clear()


def is_shipped(exercise_id: str) -> bool:
    """Whether ``exercise_id`` is one of the package's own exercises (a template or a built-in file),
    so that everything about it is determined by the installed package."""
    _load_templates()
    return exercise_id in _REGISTRY and exercise_id not in _EXTERNAL
