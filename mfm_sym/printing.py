"""Printing in the thesis's notation: LaTeX and Markdown.

* symbols by their thesis names, from one rule set (:func:`symbol_latex`): ``x1_2`` → x^{(1)}_{2},
  ``xdot1_2`` → \\dot{x}^{(1)}_{2}, ``R1_23`` → R^{(1)}_{23}, ``omega1_2`` → \\omega^{(1)}_{2},
  ``theta1_dot`` → \\dot{\\theta}_{1}, ``m1`` → m^{(1)}, ``Fw1`` → F^{(w)}_{1}, ``Mc`` → M_{c},
  ``GMt`` → GM_{t};
* {·} for column matrices and [·] for matrices;
* block matrices by blocks.

>>> import sympy as sp
>>> a, b = sp.symbols("a b")
>>> latex_matrix(sp.Matrix([a, b]))
'\\\\left\\\\{\\\\begin{matrix}a\\\\\\\\b\\\\end{matrix}\\\\right\\\\}'
>>> latex(sp.Symbol("theta_dot") * sp.Symbol("m2"))
'm^{(2)} \\\\dot{\\\\theta}'
"""

from __future__ import annotations

import re
from typing import Mapping

import sympy as sp
from sympy.printing.latex import LatexPrinter

__all__ = ["latex", "latex_matrix", "latex_blocks", "equation", "symbol_latex", "NotationPrinter", "display_latex",
           "display_blocks", "aligned_blocks", "broken_lines", "tex_width", "width_of",
           "PRINT_NAMES"]

#: LaTeX names of symbols used by the variations derivation
PRINT_NAMES: dict[sp.Symbol, str] = {}
for _i in range(1, 4):
    PRINT_NAMES[sp.Symbol(f"omega_{_i}", real=True)] = f"\\omega_{{{_i}}}"
    PRINT_NAMES[sp.Symbol(f"deltapi_{_i}", real=True)] = f"\\delta\\pi_{{{_i}}}"
PRINT_NAMES[sp.Symbol("deltapi", real=True)] = "\\delta\\pi"

#: names that are not written by the rules below
_SPECIAL_NAMES = {"Mc": "M_{c}", "Mb": "M_{b}", "GMt": "GM_{t}", "GMl": "GM_{l}", "hs": "h_{s}"}

#: (pattern of a symbol's name, its LaTeX): the thesis's body superscripts (α) and load names (w)
_NAME_RULES = [
    (re.compile(r"x(\d)_(\d)"), r"x^{(\1)}_{\2}"),                  # x^(α)_i, free base position
    (re.compile(r"xdot(\d)_(\d)"), r"\\dot{x}^{(\1)}_{\2}"),
    (re.compile(r"R(\d)_(\d\d)"), r"R^{(\1)}_{\2}"),                # R^(α)_ik
    (re.compile(r"omega(\d)_(\d)"), r"\\omega^{(\1)}_{\2}"),
    (re.compile(r"omega(\d)"), r"\\omega^{(\1)}"),                  # planar ω^(α)
    (re.compile(r"m(\d)"), r"m^{(\1)}"),                            # mass of body α
    (re.compile(r"([FM])([a-z])(\d)"), r"\1^{(\2)}_{\3}"),           # Fw1 → F^(w)_1, Mw2 → M^(w)_2
]
_DOTS = (("_ddot", "\\ddot"), ("_dot", "\\dot"))


def symbol_latex(name: str) -> str:
    """LaTeX of a symbol called ``name`` in the thesis's notation (see the module docstring)."""
    return NotationPrinter()._print_Symbol(sp.Symbol(name))


class NotationPrinter(LatexPrinter):
    """sympy's LaTeX printer with symbol names in the thesis's notation.

    ``symbol_names`` given to the printer win over the rules. A printer remembers what it printed
    (sub-expressions included), so printing the same parts again (a term, then its line, then its
    matrix) costs nothing.
    """

    def __init__(self, settings=None):
        super().__init__(settings)
        self._memo: dict = {}

    def _print(self, expr, **kwargs):
        if kwargs or not isinstance(expr, sp.Basic) or expr.is_Number:
            return super()._print(expr, **kwargs)
        out = self._memo.get(expr)
        if out is None:
            out = super()._print(expr)
            if len(self._memo) < _MEMO_SIZE:
                self._memo[expr] = out
        return out

    def _print_Symbol(self, expr, style="plain"):
        given = self._settings["symbol_names"].get(expr)
        if given is not None:
            return given
        return self._notation(expr.name, style)

    def _notation(self, name: str, style: str) -> str:
        if name in _SPECIAL_NAMES:
            return _SPECIAL_NAMES[name]
        for suffix, dot in _DOTS:
            if name.endswith(suffix) and len(name) > len(suffix):
                base = self._notation(name[: -len(suffix)], style)
                cut = min([i for i in (base.find("^"), base.find("_")) if i > 0] or [len(base)])
                return f"{dot}{{{base[:cut]}}}{base[cut:]}"
        for pattern, out in _NAME_RULES:
            if pattern.fullmatch(name):
                return pattern.sub(out, name)
        return self._deal_with_super_sub(name, style=style)


#: expressions a printer remembers; printers kept (one per set of names)
_MEMO_SIZE, _PRINTERS_KEPT = 50_000, 32
_PRINTERS: dict = {}


def _printer(names: Mapping[sp.Symbol, str]) -> NotationPrinter:
    key = tuple(names.items())
    printer = _PRINTERS.get(key)
    if printer is None:
        if len(_PRINTERS) >= _PRINTERS_KEPT:
            _PRINTERS.clear()
        printer = _PRINTERS[key] = NotationPrinter({"symbol_names": dict(names)})
    return printer


def _doprint(expr, names: Mapping[sp.Symbol, str]) -> str:
    return _printer(names).doprint(expr)


def latex(expr, names: Mapping[sp.Symbol, str] | None = None) -> str:
    """LaTeX of a scalar, matrix expression or matrix in the thesis's notation."""
    names = {**PRINT_NAMES, **(names or {})}
    if isinstance(expr, sp.MatrixBase):
        return latex_matrix(expr, names)
    return _doprint(expr, names)


def latex_matrix(M: sp.MatrixBase, names: Mapping[sp.Symbol, str] | None = None) -> str:
    """{·} for a column matrix, [·] otherwise; a 1×1 matrix (a 2D angular velocity) as its entry."""
    names = {**PRINT_NAMES, **(names or {})}
    if M.shape == (1, 1):
        return _doprint(M[0, 0], names)
    rows = [" & ".join(_doprint(M[i, j], names) for j in range(M.shape[1])) for i in range(M.shape[0])]
    body = "\\\\".join(rows)
    if M.shape[1] == 1 and M.shape[0] > 1:
        return f"\\left\\{{\\begin{{matrix}}{body}\\end{{matrix}}\\right\\}}"
    return f"\\left[\\begin{{matrix}}{body}\\end{{matrix}}\\right]"


def latex_blocks(blocks: list[list[sp.MatrixBase]], names: Mapping[sp.Symbol, str] | None = None) -> str:
    """A block matrix by blocks: each block as its own matrix, zero blocks as 0, identities as I."""
    def block(b: sp.MatrixBase) -> str:
        if all(v == 0 for v in b):
            return "0"
        if b.shape[0] == b.shape[1] and b == sp.eye(b.shape[0]):
            return f"I_{{{b.shape[0]}}}"
        if b.shape == (1, 1):
            return _doprint(b[0], {**PRINT_NAMES, **(names or {})})
        return latex_matrix(b, names)

    rows = [" & ".join(block(b) for b in row) for row in blocks]
    return "\\left[\\begin{array}{" + "c" * len(blocks[0]) + "}" + "\\\\[4pt]".join(rows) + "\\end{array}\\right]"


def equation(lhs: str, rhs: str) -> str:
    """``lhs = rhs``."""
    return f"{lhs} = {rhs}"


# ------------------------------------------------------------------------------------------
# Readable display: long results broken to fit a text column, by construction.

#: width of the book's text column in the units of :func:`tex_width` (the column is 676 px at a
#: 1280 px window, one unit typesets as about 18.4 px; the rest is a margin for the estimate)
COLUMN_EM = 33.0
CHECK = "\\;\\checkmark"


def tex_width(tex: str) -> float:
    """Rough typeset width of a LaTeX string, in em (letters ≈ 0.55 em, scripts smaller).

    An estimate for breaking lines; the book's browser test measures the real width.
    """
    s = re.sub(r"\\(left|right|big|Big|bigg|Bigg|displaystyle|mathrm|text|operatorname)\b", "", tex)
    s = re.sub(r"\\begin\{[a-z]+\*?\}(\{[^}]*\})?|\\end\{[a-z]+\*?\}", "", s)
    s = re.sub(r"\\frac\{([^{}]*)\}\{([^{}]*)\}", lambda m: max(m.group(1), m.group(2), key=len), s)
    width, depth, script = 0.0, 0, []
    i = 0
    while i < len(s):
        c = s[i]
        if c in "^_":
            script.append(depth)
            i += 1
            if i < len(s) and s[i] != "{":      # a one-character script
                width += 0.4
                script.pop()
                i += 1
            continue
        if c == "{":
            depth += 1
        elif c == "}":
            depth -= 1
            if script and script[-1] == depth:
                script.pop()
        elif c == "\\":
            m = re.match(r"\\([A-Za-z]+|.)", s[i:])
            word = m.group(1)
            i += len(m.group(0))
            w = {"sin": 1.4, "cos": 1.5, "tan": 1.5, "quad": 1.0, "qquad": 2.0, ",": 0.17, ";": 0.28, "\\": 0.0,
                 "{": 0.5, "}": 0.5, "cdot": 0.8, "checkmark": 0.9}.get(word, 0.6)
            width += w * (0.7 if script else 1.0)
            continue
        elif c in "+-=":
            width += 1.3 * (0.7 if script else 1.0)
        elif c == "&":
            width += 1.0
        elif c not in " ":
            width += 0.55 * (0.7 if script else 1.0)
        i += 1
    return width


def _sum_terms(expr: sp.Expr, names: Mapping) -> list[str]:
    """The terms of a sum as LaTeX, each with its sign (``+ …`` / ``- …``; the first without ``+``)."""
    out = []
    for k, term in enumerate(sp.Add.make_args(expr)):
        neg = term.could_extract_minus_sign()
        body = _doprint(-term if neg else term, names)
        if isinstance(-term if neg else term, sp.Add):
            body = f"\\left({body}\\right)"
        out.append(("- " if neg else ("" if k == 0 else "+ ")) + body)
    return out


def _pieces(expr, names: Mapping, width: float) -> list[str]:
    """LaTeX pieces of ``expr`` with a line break allowed between any two of them.

    A sum breaks between its terms; a term wider than ``width`` that is a product with a sum as
    factor breaks inside that sum, between \\big( and \\big).
    """
    if not isinstance(expr, sp.Add):
        text = _doprint(expr, names)
        if tex_width(text) <= width or not isinstance(expr, (sp.Mul, sp.Pow)):
            return [text]
        factors = list(expr.args) if isinstance(expr, sp.Mul) else [expr]
        breakable = [f for f in factors if isinstance(f, sp.Add)
                     or (isinstance(f, sp.Pow) and isinstance(f.base, sp.Add) and f.exp.is_Integer and f.exp > 0)]
        if not breakable:
            return [text]
        inner = max(breakable, key=lambda f: tex_width(_doprint(f, names)))
        rest = sp.Mul(*[f for f in factors if f is not inner])
        neg = rest.could_extract_minus_sign()
        rest = -rest if neg else rest
        head = [] if rest == 1 else _coefficient_pieces(rest, names, width)
        power = "" if isinstance(inner, sp.Add) else f"^{{{inner.exp}}}"
        pieces = _pieces(inner if isinstance(inner, sp.Add) else inner.base, names, width)
        head = head or [""]
        head[0] = ("- " if neg else "") + head[0]
        pieces[-1] += "\\big)" + power
        opening = head[-1] + ("\\," if head[-1].strip("- ") else "") + "\\big("
        if head[-1].strip("- ") and tex_width(opening + pieces[0]) > width:    # a line may break after the opening
            return head[:-1] + [opening] + pieces
        pieces[0] = opening + pieces[0]
        return head[:-1] + pieces
    out = []
    for k, term in enumerate(sp.Add.make_args(expr)):
        neg = term.could_extract_minus_sign()
        sign = "- " if neg else ("" if k == 0 else "+ ")
        sub = _pieces(-term if neg else term, names, width)
        out.append(sign + sub[0])
        out.extend(sub[1:])
    return out


def _coefficient_pieces(coeff, names: Mapping, width: float) -> list[str]:
    """Pieces of the factor before a broken sum: one piece if it takes at most half a line, else
    broken too (a sum in \\big( \\big), a product with a sum as factor as in :func:`_pieces`)."""
    text = _doprint(coeff, names)
    if tex_width(text) <= width / 2:
        return [text]
    if isinstance(coeff, sp.Add):
        pieces = _pieces(coeff, names, width)
        return ["\\big(" + pieces[0]] + pieces[1:-1] + [pieces[-1] + "\\big)"] if len(pieces) > 1 \
            else ["\\left(" + text + "\\right)"]
    return _pieces(coeff, names, width)


def _fill(pieces: list[str], width: float) -> list[str]:
    """Greedy lines of pieces no wider than ``width`` (a piece wider than that is a line alone)."""
    lines, cur = [], ""
    for p in pieces:
        if cur and tex_width(cur + " " + p) > width:
            lines.append(cur)
            cur = p
        else:
            cur = f"{cur} {p}".strip()
    if cur:
        lines.append(cur)
    return lines


def broken_lines(lhs: str, expr, names: Mapping | None = None, width: float = COLUMN_EM) -> list[str]:
    """``lhs = expr`` as rows of an ``aligned`` block (``lhs &= …`` then ``&\\quad + …``), each fitting ``width``."""
    names = {**PRINT_NAMES, **(names or {})}
    head = f"{lhs} &= " if lhs else "&"
    avail = width - tex_width(lhs) - 1.5
    if avail < width / 2:                   # a long left-hand side: the result starts below it
        rows = [f"&{lhs} = {{}}"] if lhs else []          # in the second column, so that lines start at the left
        lines = _fill(_pieces(expr, names, width - 2), width - 2)
        return rows + ["&\\quad " + ln for ln in lines]
    lines = _fill(_pieces(expr, names, avail), avail)
    return [head + lines[0]] + ["&\\quad " + ln for ln in lines[1:]]


def _aligned(rows: list[str]) -> str:
    return "\\begin{aligned}" + " \\\\ ".join(rows) + "\\end{aligned}"


def width_of(expr, tex: str, names: Mapping) -> float:
    """Estimated width of ``expr`` typeset as ``tex``: a matrix by its widest entry in each column."""
    if not isinstance(expr, sp.MatrixBase) or expr.shape == (1, 1):
        return tex_width(tex)
    cols = [max(tex_width(_doprint(expr[i, j], names)) for i in range(expr.rows)) for j in range(expr.cols)]
    return sum(cols) + 1.0 * (expr.cols - 1) + 1.5


def _entry_name(lhs: str, index: str) -> str:
    """``\\{Q\\}`` → ``Q_{3}``, ``[M^{*}]`` → ``M^{*}_{77}``, anything else → ``(lhs)_{3}``."""
    m = re.fullmatch(r"\\\{(.*)\\\}|\[(.*)\]", lhs.strip())
    if m and "\\" not in (m.group(1) or m.group(2)).replace("\\dot", "").replace("\\omega", ""):
        return f"{m.group(1) or m.group(2)}_{{{index}}}"
    return f"\\left({lhs}\\right)_{{{index}}}" if lhs else f"({index})"


#: a column of more rows than this is listed entry by entry (short entries several to a line)
TALL_ROWS = 9

#: characters of LaTeX per displayed block (MathJax stops at 5 kB of input per formula)
BLOCK_CHARS = 4000


def display_blocks(lhs: str, expr, names: Mapping | None = None, width: float = COLUMN_EM,
                   where: bool = True) -> list[str]:
    """``lhs = expr`` as one or more LaTeX blocks that fit a text column of ``width``, by construction.

    * a zero result of a difference (``lhs`` holds a minus sign) reads ``lhs = 0 ✓``;
    * a result that fits is printed whole (matrices in {·} / [·]);
    * a longer scalar is broken between its terms over aligned lines;
    * a matrix too wide is printed entry by entry (upper triangle of a symmetric one), its zero
      entries in one line, each entry broken over lines;
    * sub-expressions repeated in a long result are named κ₁, κ₂, … in a "where" list;
    * the lines are cut into blocks of at most ``BLOCK_CHARS`` characters.
    """
    names = {**PRINT_NAMES, **(names or {})}
    if isinstance(expr, str):
        return [f"{lhs} = {expr}" if lhs else expr]
    if isinstance(expr, sp.MatrixBase) and expr.shape == (1, 1):
        expr = expr[0, 0]
    if isinstance(expr, sp.MatrixBase) and all(v == 0 for v in expr) or (isinstance(expr, sp.Basic) and expr == 0):
        tail = CHECK if "-" in lhs else ""
        return [f"{lhs} = 0{tail}" if lhs else "0"]
    whole = latex(expr, names)
    tall = isinstance(expr, sp.MatrixBase) and expr.rows > TALL_ROWS
    if not tall and width_of(expr, whole, names) + tex_width(lhs) + 1.5 <= width:
        return [f"{lhs} = {whole}" if lhs else whole]
    listing, defs = expr, []
    if where:
        listing, defs = _named_repeats(expr)
    rows = _rows(lhs, listing, names, width)
    for _ in range(4):      # a piece that cannot break (a sum under a root, in a denominator): name that sum
        if all(tex_width(r) <= width + 1 for r in rows):
            break
        inner = _unbreakable_sums(listing, names, width)
        if not inner:
            break
        kappa = sp.Symbol(f"kappa_{len(defs) + 1}")
        defs.append((kappa, inner))
        listing = listing.xreplace({inner: kappa})
        rows = _rows(lhs, listing, names, width)
    where = ["&\\text{where}"] if defs else []
    for sym, value in defs:
        where.extend(broken_lines(_doprint(sym, names), value, names, width))
    if tex_width(lhs) > width / 4:          # a long left-hand side: the list aligned on its own
        return aligned_blocks(rows) + aligned_blocks(where)
    return aligned_blocks(rows + where)


def aligned_blocks(rows: list[str]) -> list[str]:
    """Rows of an ``aligned`` environment cut into blocks of at most ``BLOCK_CHARS`` characters."""
    blocks, cur = [], []
    for row in rows:
        if cur and sum(len(r) + 4 for r in cur) + len(row) > BLOCK_CHARS:
            blocks.append(_aligned(cur))
            cur = []
        cur.append(row)
    return blocks + [_aligned(cur)] if cur else blocks


def display_latex(lhs: str, expr, names: Mapping | None = None, width: float = COLUMN_EM,
                  where: bool = True) -> str:
    """:func:`display_blocks` as one LaTeX string (the blocks one below the other)."""
    blocks = display_blocks(lhs, expr, names, width, where)
    return blocks[0] if len(blocks) == 1 else "\\begin{gathered}" + " \\\\[4pt] ".join(blocks) + "\\end{gathered}"


def _rows(lhs: str, expr, names: Mapping, width: float) -> list[str]:
    if not isinstance(expr, sp.MatrixBase):
        return broken_lines(lhs, expr, names, width)
    whole = latex_matrix(expr, names)
    if expr.rows <= TALL_ROWS and width_of(expr, whole, names) + tex_width(lhs) + 1.5 <= width:
        return [f"{lhs} &= {whole}"]
    vector = 1 in expr.shape
    symmetric = expr.is_square and expr == expr.T
    rows, zeros, packed = [], [], []
    first = lhs.split(" = ")[0]
    if first != lhs or tex_width(first) > 8:       # a chain or a long name: say what is listed, then name entries briefly
        rows.append(f"&{lhs}\\ \\text{{entry by entry:}}" if tex_width(lhs) < width - 8 else "&\\text{entry by entry:}")
        lhs = first if tex_width(first) <= 8 else ""
    for i in range(expr.shape[0]):
        for j in range(expr.shape[1]):
            if symmetric and j < i:
                continue
            index = str(max(i, j) + 1) if vector else f"{i + 1}{j + 1}" if max(expr.shape) < 10 else f"{i + 1},{j + 1}"
            if expr[i, j] == 0:
                zeros.append(index)
                continue
            short = f"{_entry_name(lhs, index)} = {_doprint(expr[i, j], names)}"
            if tex_width(short) <= 0.4 * width:              # short entries share a line
                packed.append(short)
                continue
            rows.extend(_pack(packed, width))
            packed = []
            rows.extend(broken_lines(_entry_name(lhs, index), expr[i, j], names, width))
    rows.extend(_pack(packed, width))
    if symmetric:
        rows.insert(0, f"&\\text{{symmetric; entries on and above the diagonal:}}")
    if zeros:
        if len(zeros) > 8:
            rows.append("&\\text{all other entries are } 0")
        else:
            rows.append(f"&{_entry_name(lhs, 'i')} = 0\\ \\text{{for}}\\ i = {', '.join(zeros)}")
    return rows


def _unbreakable_sums(expr, names: Mapping, width: float):
    """The widest sum that sits where a line cannot break (under a root, in a denominator, in a function)."""
    found = []
    for node in sp.preorder_traversal(expr):
        if isinstance(node, sp.Pow) and not (node.exp.is_Integer and node.exp > 0):
            found += [node.base] if isinstance(node.base, sp.Add) else []
        elif isinstance(node, sp.Function):
            found += [a for a in node.args if isinstance(a, sp.Add)]
    found = [f for f in found if tex_width(_doprint(f, names)) > width / 3]
    return max(found, key=lambda f: tex_width(_doprint(f, names))) if found else None


def _pack(entries: list[str], width: float) -> list[str]:
    """Short ``name = value`` entries, several to a line, separated by commas."""
    lines, cur = [], ""
    for e in entries:
        if cur and tex_width(cur + ",\\quad " + e) > 0.9 * width:
            lines.append(cur + ",")
            cur = e
        else:
            cur = f"{cur},\\quad {e}" if cur else e
    return ["&" + ln for ln in lines + ([cur] if cur else [])]


#: sub-expressions repeated in a long result are named when at least this large (operations)
_NAMED_MIN_OPS = 6


def _named_repeats(expr):
    """(expr with repeated sub-expressions replaced by κ₁, κ₂, …, [(κ_k, value)]).

    Only sums that occur at least twice in the result and have ``_NAMED_MIN_OPS`` operations or
    more are named (products are cheap to repeat), so that the "where" list is short.
    """
    entries = list(expr) if isinstance(expr, sp.MatrixBase) else [expr]
    kappa = (sp.Symbol(f"cse_{k}") for k in range(1, 10000))
    replacements, reduced = sp.cse(entries, symbols=kappa, optimizations=None, order="none")
    counts: dict = {}
    for e in [r for _, r in replacements] + list(reduced):
        for s in sp.preorder_traversal(e):
            if isinstance(s, sp.Symbol):
                counts[s] = counts.get(s, 0) + 1
    keep, inline = [], {}
    for sym, value in replacements:
        value = value.xreplace(inline)
        is_sum = isinstance(value, sp.Add) or (isinstance(value, sp.Pow) and isinstance(value.base, sp.Add))
        if counts.get(sym, 0) >= 2 and is_sum and sp.count_ops(value) >= _NAMED_MIN_OPS:
            keep.append((sym, value))
        else:
            inline[sym] = value
    if not keep:
        return expr, []
    rename = {sym: sp.Symbol(f"kappa_{k + 1}") for k, (sym, _) in enumerate(keep)}
    keep = [(rename[s], v.xreplace(rename)) for s, v in keep]
    reduced = [r.xreplace(inline).xreplace(inline).xreplace(rename) for r in reduced]
    out = sp.Matrix(expr.shape[0], expr.shape[1], reduced) if isinstance(expr, sp.MatrixBase) else reduced[0]
    return out, keep
