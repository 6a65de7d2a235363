"""Display forms computed beforehand (mfm_sym.readable's shipped table, the book's display.json).

The book build runs every chapter's live cell in CPython and ships the display form of each
expression shown, keyed by a hash of the expression; the page looks forms up instead of simplifying
again. These tests check that what is looked up is what would be computed: every shipped form equals
a fresh simplification of its expression, the steps' LaTeX is the same with and without the table,
the key tells apart expressions that differ only in a symbol's assumptions, an expression that is
not in the table (an edited model) is simplified as usual, and the table the build writes (in another
process, another hash seed) is the same table.
"""

from __future__ import annotations

import importlib.util
import json
import os
import subprocess
import sys
from pathlib import Path

import sympy as sp

from mfm_sym import readable

REPO = Path(__file__).resolve().parents[1]
LIVE = REPO / "book" / "live"


def _load(name: str, path: Path):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


_CHECK = r"""
import importlib.util, json, sys
from sympy.core.cache import clear_cache
spec = importlib.util.spec_from_file_location("mfm_live_runner", sys.argv[1])
runner = importlib.util.module_from_spec(spec); spec.loader.exec_module(runner)
from mfm_sym import readable
cells = json.loads(open(sys.argv[2], encoding="utf8").read())
plain = [runner.run_cell(source)["steps"] for source in cells]
table = readable.shipped_table()
exprs = list(readable._SHOWN)
# every shipped form is a fresh simplification of its expression (not the cached one)
def shipped_form(e):
    tree = table[readable.expression_key(e)]
    return e if tree == ["="] else readable._from_tree(tree)
mismatch = [str(e)[:80] for e in exprs if readable.expression_key(e) in table and shipped_form(e) != readable._tidy(e)]
readable._SHOWN.clear(); readable._GROUPS.clear(); clear_cache()
readable.load_shipped(table)
shipped = [runner.run_cell(source)["steps"] for source in cells]
print(json.dumps({"table": table, "n_exprs": len(exprs), "mismatch": mismatch,
                  "same_steps": plain == shipped, "n_steps": sum(map(len, plain))}))
"""


def test_shipped_forms_equal_fresh_ones_and_the_build_writes_the_same_table(tmp_path):
    assets = _load("mfm_live_assets_for_test", LIVE / "assets.py")
    sources = assets.live_cell_sources()
    assert len(sources) >= 8, "a live cell per deriving chapter"
    built = json.loads(assets.display_table(tmp_path / "display.json").read_text(encoding="utf8"))
    cells = tmp_path / "cells.json"
    cells.write_text(json.dumps(sources), encoding="utf8")
    env = {**os.environ, "PYTHONPATH": str(REPO), "PYTHONHASHSEED": "12345"}
    proc = subprocess.run([sys.executable, "-c", _CHECK, str(LIVE / "runner.py"), str(cells)],
                          capture_output=True, text=True, env=env, cwd=tmp_path, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    out = json.loads(proc.stdout.splitlines()[-1])
    assert out["n_steps"] > 100
    assert out["mismatch"] == []
    assert out["same_steps"], "the steps' LaTeX differs with the shipped table"
    # nearly every expression shown is shipped (a form outside the serializer's vocabulary is computed)
    assert len(out["table"]) >= 0.95 * out["n_exprs"] > 100
    assert any(form != ["="] for form in out["table"].values())
    assert out["table"] == built, "display.json depends on the process that computed it"


def test_the_key_tells_apart_assumptions_and_structure_and_a_miss_is_computed():
    m, mp = sp.Symbol("m", real=True), sp.Symbol("m", positive=True)
    a, w = sp.symbols("a omega_1", real=True)
    assert readable.expression_key(m * sp.sin(a)) != readable.expression_key(mp * sp.sin(a))
    assert readable.expression_key(sp.sin(a) * w) != readable.expression_key(sp.cos(a) * w)
    assert readable.expression_key(m * sp.sin(a)) == readable.expression_key(sp.sin(a) * m)
    shown = sp.sin(a) ** 2 * w + sp.cos(a) ** 2 * w
    edited = sp.sin(a) ** 2 * w * m + sp.cos(a) ** 2 * w * m
    saved = dict(readable._SHIPPED), dict(readable._SHOWN)
    try:
        readable._SHOWN.clear()
        # a table that (wrongly) says the edited entry's form is "a": only its own key may use it
        readable.load_shipped({readable.expression_key(shown): readable._to_tree(a)})
        assert readable.readable_scalar(shown) == a
        assert readable.readable_scalar(edited) == m * w          # not in the table: simplified here
    finally:
        readable._SHIPPED.clear(), readable._SHOWN.clear()
        readable._SHIPPED.update(saved[0]), readable._SHOWN.update(saved[1])


def test_a_form_rebuilds_node_for_node():
    a, b, w = sp.symbols("a b omega_1", real=True)
    unevaluated = sp.Mul(-1, sp.Add(a, w), evaluate=False)       # -(a + ω): would distribute if evaluated
    for form in (unevaluated, sp.Rational(1, 2) * sp.sin(a + b) * w**2 - sp.pi * sp.cos(a) / 3, sp.Integer(-7)):
        tree = json.loads(json.dumps(readable._to_tree(form)))
        rebuilt = readable._from_tree(tree)
        assert rebuilt == form and sp.srepr(rebuilt) == sp.srepr(form)
