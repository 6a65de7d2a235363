"""Progress of slow steps: ``derive()`` is lazy, so the symbolic work lands on first use.

``with stage("M* (Eq. 61)"):`` says nothing if the step ends within a second; otherwise it reports
the step once it has run for a second and again when it ends, with its duration — on stderr in
a terminal (the ``mfm`` command), as one updating line of text in Jupyter. Set the environment
variable ``MFM_PROGRESS=0`` (or call :func:`set_progress`) to silence it.
"""

from __future__ import annotations

import os
import sys
import threading
import time
from contextlib import contextmanager
from typing import Iterator

__all__ = ["stage", "set_progress", "DELAY"]

#: steps shorter than this (seconds) are not reported
DELAY = 1.0
_enabled: bool | None = None
_depth = threading.local()


def set_progress(enabled: bool | None) -> None:
    """Turn progress reports on or off (``None``: follow ``MFM_PROGRESS``, default on)."""
    global _enabled
    _enabled = enabled


def _on() -> bool:
    if _enabled is not None:
        return _enabled
    return os.environ.get("MFM_PROGRESS", "1").strip().lower() not in ("0", "false", "no", "off")


def _in_jupyter() -> bool:
    shell = sys.modules.get("IPython")
    try:
        return shell is not None and shell.get_ipython().__class__.__name__ == "ZMQInteractiveShell"
    except Exception:  # pragma: no cover - any IPython oddity: fall back to stderr
        return False


class _Reporter:
    def __init__(self, what: str):
        self.what = what
        self.shown = False
        self.handle = None
        self.lock = threading.Lock()

    def show(self, text: str) -> None:
        with self.lock:
            if _in_jupyter():
                from IPython.display import display

                if self.handle is None:
                    self.handle = display({"text/plain": text}, raw=True, display_id=True)
                else:
                    self.handle.update({"text/plain": text}, raw=True)
            else:
                print(text, file=sys.stderr, flush=True)
            self.shown = True


@contextmanager
def stage(what: str) -> Iterator[None]:
    """Report ``what`` if it takes longer than :data:`DELAY` (nested stages report only the outermost)."""
    depth = getattr(_depth, "n", 0)
    if depth or not _on():
        _depth.n = depth + 1
        try:
            yield
        finally:
            _depth.n = depth
        return
    rep = _Reporter(what)
    start = time.perf_counter()
    timer: threading.Timer | None = threading.Timer(DELAY, lambda: rep.show(f"mfm: {what} …"))
    timer.daemon = True
    try:
        timer.start()
    except RuntimeError:  # no threads (Python in WebAssembly, the book's live cells): no report
        timer = None
    _depth.n = 1
    try:
        yield
    finally:
        _depth.n = 0
        if timer is not None:
            timer.cancel()
        if rep.shown:
            rep.show(f"mfm: {what} — done in {time.perf_counter() - start:.1f} s")
