"""Widget variants kept in ``$MFM_EXERCISE_CACHE`` (mfm_sym.exercises.web) are the computed ones.

A widget built from kept variants is the very HTML computed without them; a kept file that is
broken is computed again; a course's own exercises and the variants of another version of the
package are never read from the folder.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from mfm_sym.exercises import bank, web
from mfm_sym.exercises.authoring import register_bank

ROOT = Path(__file__).resolve().parents[1]
TEMPLATE, FILE = "ch03.planar.Omega", "ch04.pendulum.B"  # a Python template and a built-in file
CART = "course.incline_cart.steps"


@pytest.fixture(autouse=True)
def _own_registry(own_exercise_registry, monkeypatch):
    monkeypatch.delenv(web.CACHE_VARIABLE, raising=False)


def _no_computing(*args, **kwargs):
    raise AssertionError("a variant was computed, not read from the folder")


@pytest.mark.parametrize("reveal", [None, 2])
def test_widgets_from_kept_variants_are_the_computed_widgets(tmp_path, monkeypatch, reveal):
    assert TEMPLATE in bank.list_exercises() and bank.is_shipped(TEMPLATE) and bank.is_shipped(FILE)
    computed = {i: web.widget_html(i, seed=1, reveal_after=reveal) for i in (TEMPLATE, FILE)}
    monkeypatch.setenv(web.CACHE_VARIABLE, str(tmp_path))
    first = {i: web.widget_html(i, seed=1, reveal_after=reveal) for i in (TEMPLATE, FILE)}
    assert len(list(tmp_path.glob("variant-*.json"))) == 6 and not list(tmp_path.glob("*.tmp"))
    monkeypatch.setattr(web, "exercise", _no_computing)
    kept = {i: web.widget_html(i, seed=1, reveal_after=reveal) for i in (TEMPLATE, FILE)}
    assert computed == first == kept
    assert ('class="mfm-reveal"' in kept[TEMPLATE]) == (reveal is not None)


def test_a_broken_kept_variant_is_computed_again(tmp_path, monkeypatch):
    monkeypatch.setenv(web.CACHE_VARIABLE, str(tmp_path))
    computed = web.widget_html(FILE, seed=2, variants=1)
    (kept,) = tmp_path.glob("variant-*.json")
    kept.write_text('{"data": {"seed"', encoding="utf-8")  # cut short
    assert web.widget_html(FILE, seed=2, variants=1) == computed
    kept.write_text('{"data": [], "hints": 3}', encoding="utf-8")  # JSON, but not a variant
    assert web.widget_html(FILE, seed=2, variants=1) == computed
    monkeypatch.setattr(web, "exercise", _no_computing)
    assert web.widget_html(FILE, seed=2, variants=1) == computed  # and written whole again


def test_course_exercises_and_other_versions_are_not_read_from_the_folder(tmp_path, monkeypatch):
    register_bank(ROOT / "exercises" / "bank")
    assert not bank.is_shipped(CART)
    monkeypatch.setenv(web.CACHE_VARIABLE, str(tmp_path))
    web.widget_html(CART, seed=0, variants=2)
    assert not list(tmp_path.iterdir())  # a course's exercise can change without the package changing
    web.widget_html(TEMPLATE, seed=0, variants=1)
    assert len(list(tmp_path.iterdir())) == 1
    monkeypatch.setattr(web, "package_fingerprint", lambda: "another version of mfm_sym")
    calls = []
    real = web.exercise
    monkeypatch.setattr(web, "exercise", lambda *a: calls.append(a) or real(*a))
    web.widget_html(TEMPLATE, seed=0, variants=1)
    assert calls and len(list(tmp_path.iterdir())) == 2


def test_the_fingerprint_follows_the_package_sources(monkeypatch):
    import sympy

    fingerprint = web.package_fingerprint()
    assert len(fingerprint) == 64 and web.package_fingerprint() == fingerprint
    web.package_fingerprint.cache_clear()
    monkeypatch.setattr(sympy, "__version__", "0.0.0")
    try:
        assert web.package_fingerprint() != fingerprint
    finally:
        web.package_fingerprint.cache_clear()


def test_the_book_build_names_the_same_variable():
    source = (ROOT / "book" / "execute_parallel.py").read_text(encoding="utf-8")
    assert f'EXERCISE_CACHE_VARIABLE = "{web.CACHE_VARIABLE}"' in source
