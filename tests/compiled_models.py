"""Derived and compiled models shared by the compiled-backend tests (one library per model per session).

The libraries are built into a temporary cache folder of this test session (never the user's).
"""

from __future__ import annotations

import atexit
import shutil
import tempfile
from functools import lru_cache

import pytest

from mfm_sym import derive, models
from mfm_sym.codegen.checking import CHECK_MODELS
from mfm_sym.numeric.build import compiler_found

#: ready models and the code-generation check models: free bases (3D and 2D), spherical roots,
#: prescribed motions (a rate integrated to a Piecewise angle, a prescribed prismatic joint), motors
MODELS = {name: CHECK_MODELS[name] for name in (
    "planar_pendulum", "double_pendulum", "two_link_arm", "heavy_top", "rigid_body", "ship_crane",
    "simplified_ship_crane_boom_rate", "planar_free_arm", "top_with_rail")}
MODELS["ship_crane_at_sea"] = models.ship_crane_at_sea

CACHE = tempfile.mkdtemp(prefix="mfm-test-cache-")
atexit.register(shutil.rmtree, CACHE, ignore_errors=True)


needs_compiler = pytest.mark.skipif(not compiler_found(), reason="no C compiler: the compiled backend cannot be built")


@lru_cache(maxsize=None)
def derived(name: str):
    return derive(MODELS[name]())


@lru_cache(maxsize=None)
def compiled(name: str):
    """``compile()``: the path its rule picks (``.dynamics`` says which)."""
    return derived(name).compile(cache_dir=CACHE)


@lru_cache(maxsize=None)
def compiled_explicit(name: str):
    """The explicit Eq. 61 library (``compile(explicit=True)``), whichever path ``compile()`` takes."""
    return derived(name).compile(cache_dir=CACHE, explicit=True)


@lru_cache(maxsize=None)
def compiled_recursive(name: str):
    """The recursive library (``compile(explicit=False)``; for the models of ``TREE_MODELS``)."""
    return derived(name).compile(cache_dir=CACHE, explicit=False)


def _tree_models() -> list[str]:
    from mfm_sym.numeric.tree_compiled import tree_path_applies

    return [n for n in MODELS if tree_path_applies(MODELS[n]()) is None]


#: the models the recursive path can evaluate (no prescribed motion, no loads besides gravity and actuators)
TREE_MODELS = _tree_models()
