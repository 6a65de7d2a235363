"""Statements of a :class:`~mfm_sym.codegen.system.Block` in one target language.

A block's inputs are read from arrays, its cse definitions become constants, and a
``Piecewise`` definition becomes an if / else-if / else chain that ends in NaN when no
condition holds. :class:`StatementWriter` does this once; a target only states its syntax
(a subclass per language in ``python.py``, ``c.py``, ``javascript.py``, ``octave.py``).
"""

from __future__ import annotations

import sympy as sp

from ..model import t
from .naming import RESERVED, NameTable
from .printers import printer
from .system import Block, CodegenError, System

__all__ = ["StatementWriter"]


class StatementWriter:
    """Names every symbol of ``system`` for ``language`` and writes blocks of statements.

    Subclasses set ``language`` (the printer and reserved-word key), ``title`` (for error
    messages), ``pad`` (the indentation of a function body), ``step`` (one more level),
    ``nan`` and the syntax methods below.
    """

    language = ""
    title = ""
    pad = "    "
    step = "    "
    nan = "NAN"

    def __init__(self, system: System, template_names: set[str], **name_options):
        self.s = system
        self.names = NameTable(RESERVED[self.language] | template_names, **name_options)
        self.names.fix(t, "t")
        for sym in system.all_symbols:
            self.names.add(sym, system.base_name(sym))
        self.pr = printer(self.language, self.names.mapping)

    # -- syntax of the target ------------------------------------------------------
    def read(self, name: str, array: str, i: int) -> str:
        """The statement that reads input ``array[i]`` (0-based) into ``name``."""
        raise NotImplementedError

    def constant(self, name: str, code: str) -> str:
        raise NotImplementedError

    def assign(self, name: str, code: str) -> str:
        raise NotImplementedError

    def declare(self, name: str) -> str | None:
        """A declaration before a piecewise definition assigns ``name``, if the target needs one."""
        return None

    def branch(self, first: bool, condition: str) -> str:
        """``if (condition) {`` or its else-if form (``first`` False)."""
        raise NotImplementedError

    otherwise = "else"
    #: closes each if / else-if branch (C's braces), or None
    branch_end: str | None = None
    #: closes the final else branch, or None
    chain_end: str | None = None

    # -- writing -------------------------------------------------------------------
    def expr(self, e) -> str:
        try:
            return self.pr.doprint(sp.sympify(e))
        except Exception as exc:  # a function the target has no equivalent for
            raise CodegenError(f"model {self.s.name!r}: cannot write {e} in {self.title}: {exc}") from None

    def array(self, exprs) -> str:
        """``[e1, e2, …]``: a list literal of the expressions."""
        return "[" + ", ".join(self.expr(e) for e in exprs) + "]"

    def body(self, block: Block) -> list[str]:
        """Statements that read the inputs and evaluate the definitions of ``block``."""
        pad = self.pad
        out = [pad + self.read(self.names[sym], array, i) for array, i, sym in block.inputs]
        for d in block.definitions:
            name = self.names[d.symbol]
            if d.kind == "piecewise":
                declaration = self.declare(name)
                if declaration is not None:
                    out.append(pad + declaration)
                out += self.piecewise(name, d.expr)
            else:
                out.append(pad + self.constant(name, self.expr(d.expr)))
        return out

    def piecewise(self, name: str, pw: sp.Piecewise) -> list[str]:
        """``name`` assigned by the first branch whose condition holds; NaN if none does."""
        pad, inner = self.pad, self.pad + self.step
        out: list[str] = []
        for k, (e, c) in enumerate(pw.args):
            if c == sp.true:
                if k == 0:
                    return [pad + self.assign(name, self.expr(e))]
                return out + self._last(name, self.expr(e))
            out += [pad + self.branch(k == 0, self.expr(c)), inner + self.assign(name, self.expr(e))]
            if self.branch_end is not None:
                out.append(pad + self.branch_end)
        return out + self._last(name, self.nan)

    def _last(self, name: str, code: str) -> list[str]:
        out = [self.pad + self.otherwise, self.pad + self.step + self.assign(name, code)]
        return out + ([self.pad + self.chain_end] if self.chain_end is not None else [])
