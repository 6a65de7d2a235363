"""Record every call that would evaluate text: eval, exec, sympify of a string and parse_expr
(student answers and exercise files are untrusted text; the tests assert the record stays empty)."""

from __future__ import annotations

import builtins

import sympy as sp
import sympy.parsing.sympy_parser as sympy_parser


def spy_on_evaluation(monkeypatch) -> list:
    """Replace eval, exec, sp.sympify (of strings) and parse_expr by recorders for the test; the list they fill."""
    calls: list = []
    real_sympify = sp.sympify

    def sympify(a, *args, **kwargs):
        if isinstance(a, str):
            calls.append(("sympify", a[:40]))
        return real_sympify(a, *args, **kwargs)

    monkeypatch.setattr(builtins, "eval", lambda *a, **k: calls.append("eval"))
    monkeypatch.setattr(builtins, "exec", lambda *a, **k: calls.append("exec"))
    monkeypatch.setattr(sp, "sympify", sympify)
    monkeypatch.setattr(sympy_parser, "parse_expr", lambda *a, **k: calls.append("parse_expr"))
    return calls
