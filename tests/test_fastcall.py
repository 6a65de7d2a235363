"""Single-state calls of a bound library through the small CPython extension (mfm_sym.numeric.fastcall):
the same bits as the ctypes path at random states, for the explicit and the recursive library; anything it
does not take (lists, other dtypes and shapes, keywords, a state the C refuses) goes to the general path,
which checks and explains; threads calling at once get their own answers."""

from __future__ import annotations

import threading

import numpy as np
import pytest

from mfm_sym import derive, models
from mfm_sym.numeric import fastcall
from mfm_sym.numeric.interface import StateError

from .compiled_models import CACHE, needs_compiler

pytestmark = needs_compiler


@pytest.fixture(scope="module")
def extension():
    module = fastcall._extension()
    if module is None:
        pytest.skip("the extension cannot be built here (no Python or numpy headers, or MFM_NO_FASTCALL is set)")
    return module


def _bound(explicit: bool):
    dm = derive(models.double_pendulum())
    p = {n: v for n, v in zip(dm.parameters, np.linspace(0.7, 1.9, len(dm.parameters)))}
    cm = dm.compile(cache_dir=CACHE, explicit=explicit)
    return cm, cm.bind(p), p


@pytest.mark.parametrize("explicit", [True, False], ids=["explicit", "recursive"])
def test_the_same_bits_as_the_ctypes_path(extension, explicit):
    cm, b, p = _bound(explicit)
    assert b._fast_acc is not None and b._fast_rhs is not None
    rng = np.random.default_rng(3)
    for _ in range(20):
        t, q, u = float(rng.uniform(0, 5)), rng.normal(size=len(cm.coordinates)), rng.normal(size=len(cm.speeds))
        fast_a, fast_r = b.accelerations(t, q, u), b.rhs(t, np.concatenate([q, u]))
        assert b._fast_acc(t, q, u) is not None  # it was the fast path that answered
        assert np.array_equal(fast_a, cm.accelerations(t, q, u, p))
        assert np.array_equal(fast_r, cm.rhs(t, np.concatenate([q, u]), p))
        assert fast_a is not b.accelerations(t, q, u)  # a new array each call
    # a strided view and the time as an int or a numpy float are taken as given
    q2 = np.repeat(q, 2)[::2]
    assert np.array_equal(b.accelerations(np.float64(2), q2, u), cm.accelerations(2.0, q, u, p))
    assert np.array_equal(b.accelerations(2, q, u), cm.accelerations(2.0, q, u, p))


def test_what_the_extension_does_not_take_goes_to_the_general_path(extension):
    cm, b, p = _bound(True)
    f = b._fast_acc
    q, u = np.array([0.3, -0.2]), np.array([0.1, 0.4])
    want = cm.accelerations(0.0, q, u, p)
    for args in [(0.0, q.tolist(), u), (0.0, q.astype(np.float32), u), (0.0, q[:1], u), (0.0, q[None], u),
                 (True, q, u), ("0", q, u), (0.0, q.astype(">f8"), u), (0.0, q)]:
        assert f(*args) is None, args
    assert f(0.0, q, u=u) is None  # keywords
    assert np.allclose(b.accelerations(0.0, q.tolist(), u), want)
    assert np.allclose(b.accelerations(0.0, q.astype(np.float32), u), want, rtol=1e-6)
    with pytest.raises(StateError, match="finite|NaN"):
        b.accelerations(0.0, np.array([np.nan, 0.0]), u)
    with pytest.raises(Exception, match="q"):
        b.accelerations(0.0, q[:1], u)


def test_threads_calling_at_once_get_their_own_answers(extension):
    cm, b, p = _bound(False)
    rng = np.random.default_rng(8)
    states = [(rng.normal(size=2), rng.normal(size=2)) for _ in range(8)]
    want = [cm.accelerations(0.0, q, u, p) for q, u in states]
    bad = []

    def work(k: int) -> None:
        for _ in range(2000):
            if not np.array_equal(b.accelerations(0.0, *states[k]), want[k]):
                bad.append(k)
                return

    threads = [threading.Thread(target=work, args=(k,)) for k in range(len(states))]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    assert not bad


def test_unavailable_means_none(monkeypatch):
    monkeypatch.setattr(fastcall, "_MODULE", [])
    monkeypatch.setenv("MFM_NO_FASTCALL", "1")
    assert fastcall.single_caller(None, np.zeros(3), 0, (0, 1), [(0, 1)]) is None
